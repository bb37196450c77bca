//! The planner's outcome: a status (OMPL's `PlannerStatus`), never an error
//! or a panic for an algorithmic result.

use crate::model::Plan;
use crate::se2::Pose;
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
    /// The caller cancelled the run (a [`super::CancelToken`]) before the
    /// goal was reached.
    Cancelled,
    /// Proven before planning: the usable pushers' Coulomb cones cannot
    /// slide the pad from its start to its goal position, so no robust plan
    /// exists ([`super::pad_can_reach`]).
    GoalUnreachable,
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
            PlannerStatus::Cancelled => "cancelled",
            PlannerStatus::GoalUnreachable => "goal_unreachable",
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
            PlannerStatus::Cancelled => "cancelled before reaching the goal",
            PlannerStatus::GoalUnreachable => {
                "goal unreachable: the usable pushers' friction cones cannot slide the pad from its start to its goal position, so no robust plan exists"
            }
        };
        f.write_str(s)
    }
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

/// What a planning run returns; it owns all its data.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerOutcome {
    /// How it ended.
    pub status: PlannerStatus,
    /// The plan when solved; otherwise the pushes to the closest pose. It
    /// records the propagation and the parameters it assumes.
    pub plan: Plan,
    /// The plan's cost ([`crate::model::plan_cost`]).
    pub cost: f64,
    /// The fewest pusher switches any plan to this goal needs, as proven
    /// ([`crate::planner::switch_lower_bound`]: the straight bound, 1 when
    /// no usable pusher's Coulomb cone carries the pad from start to goal,
    /// or the segments the pad needs on the object, less one; 0 when
    /// nothing is proven, and under the box-cones and sampled-dynamics
    /// propagations).
    pub switch_lower_bound: usize,
    /// The cone margin every push of the plan keeps: the settings'
    /// `cone_margin`, to which the planner held each pusher.
    pub cone_margin: f64,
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
