//! The planner's outcome: a status (OMPL's `PlannerStatus`), never an error
//! or a panic for an algorithmic result.

use crate::se2::{Pose, Twist};
use std::fmt;

/// How a planning run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlannerStatus {
    /// A plan reaches the goal within tolerance.
    Solved,
    /// The iteration budget was spent without reaching the goal.
    IterationBudgetSpent,
    /// The time budget was spent without reaching the goal.
    TimeBudgetSpent,
    /// No pusher is gravity-balanced, so none can be used robustly.
    NoUsablePusher,
    /// The pad does not fit on the object at the start.
    InvalidStart,
    /// The pad does not fit on the object at the goal.
    InvalidGoal,
}

impl PlannerStatus {
    /// A stable machine-readable name (`solved`, `iteration_budget_spent`, …).
    pub fn as_str(&self) -> &'static str {
        match self {
            PlannerStatus::Solved => "solved",
            PlannerStatus::IterationBudgetSpent => "iteration_budget_spent",
            PlannerStatus::TimeBudgetSpent => "time_budget_spent",
            PlannerStatus::NoUsablePusher => "no_usable_pusher",
            PlannerStatus::InvalidStart => "invalid_start",
            PlannerStatus::InvalidGoal => "invalid_goal",
        }
    }

    /// Whether the run produced a plan to the goal.
    pub fn is_solved(&self) -> bool {
        matches!(self, PlannerStatus::Solved)
    }
}

impl fmt::Display for PlannerStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            PlannerStatus::Solved => "solved",
            PlannerStatus::IterationBudgetSpent => {
                "iteration budget spent before reaching the goal"
            }
            PlannerStatus::TimeBudgetSpent => "time budget spent before reaching the goal",
            PlannerStatus::NoUsablePusher => {
                "no usable pusher: none is gravity-balanced, so none can be used robustly"
            }
            PlannerStatus::InvalidStart => {
                "invalid start: the finger pad does not fit on the object"
            }
            PlannerStatus::InvalidGoal => "invalid goal: the finger pad does not fit on the object",
        };
        f.write_str(s)
    }
}

/// One push of a plan: a constant body twist with one pusher.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanStep {
    /// Index of the pusher in the task.
    pub pusher: usize,
    /// Configuration before the push.
    pub from: Pose,
    /// Configuration after it, `from · exp(twist)`.
    pub to: Pose,
    /// The body twist `log(from⁻¹ · to)`.
    pub twist: Twist,
}

/// A node of the search tree, for pictures of the search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TreeNode {
    /// Its configuration.
    pub q: Pose,
    /// Its parent's index (`None` for the root).
    pub parent: Option<usize>,
    /// The pusher of the edge from its parent.
    pub pusher: Option<usize>,
}

/// What a planning run returns.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerOutcome {
    /// How it ended.
    pub status: PlannerStatus,
    /// The propagation used.
    pub propagation: super::Propagation,
    /// The mass, grasp force and finger friction the plan assumes
    /// (sampled dynamics only; robust plans assume none).
    pub parameters: Option<crate::dynamics::PhysicalParameters>,
    /// The plan when solved; otherwise the pushes to the closest pose.
    pub steps: Vec<PlanStep>,
    /// The plan's cost (DESIGN §6: 1 per pusher change, the first push
    /// included, 0.1 per push with the same pusher).
    pub cost: f64,
    /// The configuration reached nearest the goal.
    pub closest: Pose,
    /// Its distance to the goal in the task's metric, mm.
    pub closest_distance: f64,
    /// Iterations run.
    pub iterations: u64,
    /// Nodes in the tree.
    pub nodes: usize,
    /// Wall-clock planning time, seconds.
    pub plan_time_s: f64,
    /// The search tree.
    pub tree: Vec<TreeNode>,
}

/// Cost of a sequence of pushes (DESIGN §6).
pub fn plan_cost(pushers: impl IntoIterator<Item = usize>) -> f64 {
    let mut cost = 0.0;
    let mut prev = None;
    for j in pushers {
        cost += if prev == Some(j) { 0.1 } else { 1.0 };
        prev = Some(j);
    }
    cost
}

/// Number of changes between consecutive pushes.
pub fn pusher_switches(pushers: impl IntoIterator<Item = usize>) -> usize {
    let mut n = 0;
    let mut prev = None;
    for j in pushers {
        if prev.is_some_and(|p| p != j) {
            n += 1;
        }
        prev = Some(j);
    }
    n
}
