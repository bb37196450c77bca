//! What one planning stage hands to the next (docs/design.md §6): the tree
//! of every pose kept so far, the nodes that reach the goal and the best
//! plan among them under the settings' objective. The fewest-switch search
//! ([`super::long_pushes::SegmentSearch`]) grows a roadmap and returns it;
//! T-RRT* ([`super::search::Search`]) takes it and goes on from it.

use super::settings::Objective;
use super::simplify::shortcut;
use super::status::{PlannerOutcome, PlannerStatus};
use super::termination::Watch;
use super::tree::Tree;
use super::TrrtStar;
use crate::model::{plan_cost, pusher_switches, Plan, PlanStep};
use std::time::Instant;

/// Where a straight push to the goal may end ([`Roadmap::connect_goal`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum GoalReach {
    /// On the goal pose ([`Space::connect_goal_pose`](super::space::Space::connect_goal_pose)):
    /// T-RRT*'s try from each new node, whose unit steps reach into the
    /// tolerances themselves.
    Pose,
    /// Anywhere within the tolerances
    /// ([`Space::connect_goal`](super::space::Space::connect_goal)): from
    /// the start.
    Tolerances,
}

/// The tree, its goal nodes and the best plan (module docs).
pub(crate) struct Roadmap {
    /// Every kept pose, rooted at the start.
    pub tree: Tree,
    goal_nodes: Vec<usize>,
    /// The best plan found so far and its cost.
    pub best: Option<(Vec<PlanStep>, f64)>,
    /// Its robot time, s, under the robot-time objective.
    best_time: f64,
    /// Fans of the fewest-switch search so far (they count as iterations).
    pub fans: u64,
}

impl Roadmap {
    /// A roadmap of `tree` alone, no plan yet.
    pub fn new(tree: Tree) -> Self {
        Roadmap {
            tree,
            goal_nodes: Vec::new(),
            best: None,
            best_time: f64::INFINITY,
            fans: 0,
        }
    }

    /// The root is the goal.
    pub fn solved_at_root(&mut self) {
        self.goal_nodes.push(0);
        self.best = Some((Vec::new(), 0.0));
    }

    /// A straight push from node `i` to the goal, if one pusher allows it:
    /// onto the goal pose, or anywhere within the tolerances
    /// ([`GoalReach`]).
    pub fn connect_goal(
        &mut self,
        pl: &TrrtStar,
        i: usize,
        reach: GoalReach,
        watch: &mut Watch<'_>,
    ) {
        let space = &pl.space;
        let node = self.tree.node(i);
        let found = match reach {
            GoalReach::Pose => space.connect_goal_pose(node.q, node.pusher),
            GoalReach::Tolerances => space.connect_goal(node.q, node.pusher),
        };
        if let Some((goal, (j, w, c))) = found {
            let cost = node.cost + c;
            let gd = space.goal.distance(&space.metric, goal);
            let g = self.tree.add(i, j, goal, w, cost, gd);
            self.record_goal(pl, g, watch);
        }
    }

    /// Node `g` reaches the goal: its plan (shortcut under robust cones)
    /// is offered as the best.
    pub fn record_goal(&mut self, pl: &TrrtStar, g: usize, watch: &mut Watch<'_>) {
        self.goal_nodes.push(g);
        let steps = self.tree.path_to(g);
        let steps = if pl.parts.rrt_star.shortcut && pl.propagator.straight_pushes() {
            shortcut(&pl.space, &steps, watch)
        } else {
            steps
        };
        self.offer(pl, steps);
    }

    /// Keeps `steps` if it beats the best plan. Under the switches
    /// objective: fewer pusher switches, or as many and a lower cost
    /// (switches first, so the best plan's switch count never rises during
    /// a run: docs/design.md §6, "anytime"). Under the robot-time
    /// objective: fewer seconds of robot motion
    /// ([`Space::robot_time`](super::space::Space::robot_time)).
    ///
    /// A box plan's transfers must be carried at the box's worst, whatever
    /// offers it: rewiring can move a switch to where they cannot, both
    /// before a goal node is recorded and after
    /// ([`Roadmap::refresh_best`]).
    fn offer(&mut self, pl: &TrrtStar, steps: Vec<PlanStep>) {
        if !pl.space.transfers_carried(&steps) {
            return;
        }
        let cost = plan_cost(steps.iter().map(|s| s.pusher));
        let better = match pl.parts.run.objective {
            Objective::Switches => {
                let switches = pusher_switches(steps.iter().map(|s| s.pusher));
                self.best.as_ref().is_none_or(|(b, c)| {
                    let bs = pusher_switches(b.iter().map(|s| s.pusher));
                    switches < bs || (switches == bs && cost < *c)
                })
            }
            Objective::RobotTime => {
                let t = pl.space.robot_time(&steps, pl.plan_record());
                let better = self.best.is_none() || t < self.best_time;
                if better {
                    self.best_time = t;
                }
                better
            }
        };
        if better {
            self.best = Some((steps, cost));
        }
    }

    /// The best plan's robot time, s, under the robot-time objective
    /// (infinite before a plan, and under the switches objective).
    pub fn best_time(&self) -> f64 {
        self.best_time
    }

    /// The best plan's pusher switches.
    pub fn best_switches(&self) -> Option<usize> {
        self.best
            .as_ref()
            .map(|(b, _)| pusher_switches(b.iter().map(|s| s.pusher)))
    }

    /// Rewiring may have lowered goal nodes' costs since they were recorded.
    pub fn refresh_best(&mut self, pl: &TrrtStar) {
        for k in 0..self.goal_nodes.len() {
            let g = self.goal_nodes[k];
            if let Some((_, c)) = &self.best {
                if self.tree.node(g).cost >= *c {
                    continue;
                }
            }
            let steps = self.tree.path_to(g);
            self.offer(pl, steps);
        }
    }

    /// The outcome: the best plan when solved, else the pushes to the node
    /// nearest the goal.
    pub fn outcome(
        mut self,
        pl: &TrrtStar,
        status: PlannerStatus,
        iterations: u64,
        started: Instant,
    ) -> PlannerOutcome {
        let space = &pl.space;
        let closest = self.tree.closest_to_goal();
        let (mut steps, cost) = match self.best.take() {
            Some(b) if status.is_solved() => b,
            _ => {
                let s = self.tree.path_to(closest);
                let c = plan_cost(s.iter().map(|x| x.pusher));
                (s, c)
            }
        };
        // The tree's poses keep the angles they were made with (a push onto
        // the goal takes the goal's): the plan's run on from its start.
        crate::model::continuous_angles(&mut steps);
        // The deeper bound costs a grid search: asked for only where the
        // straight one leaves a gap of two or more.
        let switches = pusher_switches(steps.iter().map(|s| s.pusher));
        // (A run that ends without a plan asks for it at its end,
        // [`TrrtStar::solve_with_rng_until`].)
        let switch_lower_bound = if status.is_solved() && space.seeks_deeper(switches) {
            space.switches_proven()
        } else {
            space.min_switches
        };
        let closest_q = if status.is_solved() {
            steps.last().map(|s| s.to).unwrap_or(space.task.start)
        } else {
            self.tree.node(closest).q
        };
        PlannerOutcome {
            status,
            plan: Plan {
                solved: status.is_solved(),
                steps,
                ..pl.plan_record()
            },
            cost,
            switch_lower_bound,
            cone_margin: pl.parts.margins.cone_margin,
            closest_distance: space.goal.distance(&space.metric, closest_q),
            closest: closest_q,
            iterations,
            nodes: self.tree.len(),
            plan_time_s: started.elapsed().as_secs_f64(),
            tree: self.tree.export(),
        }
    }
}
