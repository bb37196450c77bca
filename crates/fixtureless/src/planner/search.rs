//! One planning run's state and its iteration: sample, nearest node, unit
//! step, transition test, propagation, RRT*'s parent choice and rewiring,
//! the goal (the paper's Alg. 1, with the direct connections of
//! docs/design.md §6).

use super::propagation::UnitStep;
use super::roadmap::{GoalReach, Roadmap};
use super::status::{PlannerOutcome, PlannerStatus};
use super::termination::Watch;
use super::transition::TransitionTest;
use super::TrrtStar;
use crate::model::{edge_cost, SAME_PUSHER_COST};
use crate::se2::{Pose, Twist};
use rand::RngCore;
use std::time::Instant;

/// T-RRT*'s run: the roadmap it grows (taken from the fewest-switch
/// search), its transition test and its termination watch.
pub(crate) struct Search<'p, 'w> {
    pub planner: &'p TrrtStar,
    /// The tree and the best plan, handed over by the stage before.
    pub map: Roadmap,
    transition: TransitionTest,
    /// Scratch buffer of neighbour indices.
    scratch: Vec<usize>,
    pub watch: Watch<'w>,
}

impl<'p, 'w> Search<'p, 'w> {
    /// T-RRT* going on from `map`.
    pub fn new(planner: &'p TrrtStar, map: Roadmap, watch: Watch<'w>) -> Self {
        Search {
            planner,
            map,
            transition: TransitionTest::new(&planner.parts.transition),
            scratch: Vec::new(),
            watch,
        }
    }

    /// Node `g` reaches the goal ([`Roadmap::record_goal`]).
    fn record_goal(&mut self, g: usize) {
        self.map.record_goal(self.planner, g, &mut self.watch);
    }

    /// A straight push from node `i` to the goal ([`Roadmap::connect_goal`]).
    fn connect_goal(&mut self, i: usize) {
        self.map
            .connect_goal(self.planner, i, GoalReach::Pose, &mut self.watch);
    }

    /// The outcome of the run ([`Roadmap::outcome`]).
    pub fn outcome(
        self,
        status: PlannerStatus,
        iterations: u64,
        started: Instant,
    ) -> PlannerOutcome {
        self.map.outcome(self.planner, status, iterations, started)
    }

    fn goal_distance(&self, q: Pose) -> f64 {
        let space = &self.planner.space;
        space.goal.distance(&space.metric, q)
    }

    pub fn iterate(&mut self, rng: &mut dyn RngCore) {
        let pl = self.planner;
        let space = &pl.space;
        let beacon = match &self.map.best {
            Some((steps, _)) => pl.sampler.beacon(steps, rng),
            None => None,
        };
        let q_rand = match beacon {
            Some(q) => q,
            None => pl.sampler.sample(&space.task.object.polygon, rng),
        };
        let near = self.map.tree.nearest(q_rand);
        let q_near = self.map.tree.node(near).q;
        if pl.direct() && self.extend_directly(near, q_rand, rng) {
            return;
        }
        // Unit step towards the sample.
        let mut v = q_near.twist_to(q_rand);
        let len = space.metric.twist_norm(v);
        if len < 1e-12 {
            return;
        }
        let step = pl.parts.rrt_star.step;
        if len > step {
            v = v.scale(step / len);
        }
        let q_sample = q_near.step(v);
        if !self.transition_test(near, q_sample, space.metric.twist_norm(v), rng) {
            return;
        }
        let parent_pusher = self.map.tree.node(near).pusher;
        let step = UnitStep {
            q: q_near,
            parent_pusher,
            v,
            q_sample,
        };
        let propagated = pl.propagator.propagate(space, step, rng, &mut self.watch);
        let Some((j, v_new)) = propagated else {
            return;
        };
        let q_new = q_near.step(v_new);
        let cost = self.map.tree.node(near).cost + edge_cost(parent_pusher, j);
        self.insert(near, j, q_new, v_new, cost);
    }

    /// Adds `q_new`, reached from `near` by twist `v` with pusher `j` at
    /// `cost`, under the cheapest valid parent among its neighbours and the
    /// start (RRT*: Karaman & Frazzoli 2011); rewires the neighbours through
    /// it; records or tries the goal.
    fn insert(&mut self, near: usize, j: usize, q_new: Pose, v: Twist, cost: f64) {
        let pl = self.planner;
        let space = &pl.space;
        let mut parent = (near, j, v, cost);
        let mut neighbours = std::mem::take(&mut self.scratch);
        self.map.tree.near(
            q_new,
            pl.parts.rrt_star.neighbour_radius,
            pl.parts.rrt_star.max_neighbours,
            &mut neighbours,
        );
        // The start joins the candidates through a direct connection.
        let start = pl.direct().then_some(0);
        for &n in neighbours.iter().chain(start.iter()) {
            if n == near {
                continue;
            }
            let node = self.map.tree.node(n);
            if node.cost + SAME_PUSHER_COST >= parent.3 {
                continue;
            }
            if let Some((jn, w, c)) = space.connect(node.q, node.pusher, q_new) {
                if node.cost + c < parent.3 {
                    parent = (n, jn, w, node.cost + c);
                }
            }
        }
        let gd = self.goal_distance(q_new);
        let new = self
            .map
            .tree
            .add(parent.0, parent.1, q_new, parent.2, parent.3, gd);
        for &n in &neighbours {
            if n == parent.0 || n == 0 {
                continue;
            }
            let cost_new = self.map.tree.node(new).cost;
            if cost_new + SAME_PUSHER_COST >= self.map.tree.node(n).cost {
                continue;
            }
            let (new_pusher, qn) = (self.map.tree.node(new).pusher, self.map.tree.node(n).q);
            if let Some((jn, w, c)) = space.connect(q_new, new_pusher, qn) {
                // A new pusher for `n` is a switch at `qn` for its children
                // that kept its old one: a transfer the grasp must carry
                // there (box cones).
                let old_pusher = self.map.tree.node(n).pusher;
                if Some(jn) != old_pusher && !space.carry_ok(qn) {
                    continue;
                }
                if cost_new + c < self.map.tree.node(n).cost {
                    self.map.tree.reparent(n, new, jn, w, cost_new + c);
                }
            }
        }
        self.scratch = neighbours;
        if space.goal.reached(q_new) {
            self.record_goal(new);
        } else if pl.direct() {
            self.connect_goal(new);
        }
    }

    /// Beyond the paper (docs/design.md §6): a straight push all the way to
    /// the sample, from the nearest node or else from the start, passing the
    /// same transition test; then RRT* parent choice, rewiring and the goal.
    fn extend_directly(&mut self, near: usize, q_rand: Pose, rng: &mut dyn RngCore) -> bool {
        let space = &self.planner.space;
        if !space.validator.state_valid(q_rand) {
            return false;
        }
        let mut found = None;
        for from in [near, 0] {
            let node = self.map.tree.node(from);
            if let Some((j, w, c)) = space.connect(node.q, node.pusher, q_rand) {
                found = Some((from, j, w, node.cost + c));
                break;
            }
            if near == 0 {
                break;
            }
        }
        let Some((from, j, w, cost)) = found else {
            return false;
        };
        let d = space.metric.twist_norm(w);
        if !self.transition_test(from, q_rand, d, rng) {
            return false;
        }
        self.insert(from, j, q_rand, w, cost);
        true
    }

    fn transition_test(
        &mut self,
        parent: usize,
        child: Pose,
        d: f64,
        rng: &mut dyn RngCore,
    ) -> bool {
        let c_parent = self.map.tree.node(parent).goal_distance;
        let c_child = self.goal_distance(child);
        self.transition.accept(c_parent, c_child, d, rng)
    }
}
