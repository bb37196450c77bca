//! One planning run's state and its iteration: sample, nearest node, unit
//! step, transition test, propagation, RRT*'s parent choice and rewiring,
//! the goal (the paper's Alg. 1, with the direct connections of
//! docs/design.md §6).

use super::propagation::UnitStep;
use super::settings::Objective;
use super::simplify::shortcut;
use super::status::{PlannerOutcome, PlannerStatus};
use super::termination::Watch;
use super::transition::TransitionTest;
use super::tree::Tree;
use super::TrrtStar;
use crate::model::{edge_cost, plan_cost, pusher_switches, Plan, PlanStep, SAME_PUSHER_COST};
use crate::se2::{Pose, Twist};
use rand::RngCore;
use std::time::Instant;

pub(crate) struct Search<'p, 'w> {
    pub planner: &'p TrrtStar,
    pub tree: Tree,
    goal_nodes: Vec<usize>,
    /// The cheapest plan found so far and its cost.
    pub best: Option<(Vec<PlanStep>, f64)>,
    /// Its robot time, s, under the robot-time objective.
    best_time: f64,
    transition: TransitionTest,
    /// Scratch buffer of neighbour indices.
    scratch: Vec<usize>,
    /// Fans of the long-push search so far (they count as iterations).
    pub fans: u64,
    pub watch: Watch<'w>,
}

impl<'p, 'w> Search<'p, 'w> {
    pub fn new(planner: &'p TrrtStar, tree: Tree, watch: Watch<'w>) -> Self {
        let s = &planner.settings;
        Search {
            planner,
            tree,
            goal_nodes: Vec::new(),
            best: None,
            best_time: f64::INFINITY,
            transition: TransitionTest::new(
                s.initial_temperature,
                s.temperature_factor,
                s.max_failures,
            ),
            scratch: Vec::new(),
            fans: 0,
            watch,
        }
    }

    fn goal_distance(&self, q: Pose) -> f64 {
        let space = &self.planner.space;
        space.goal.distance(&space.metric, q)
    }

    /// The root is the goal.
    pub fn solved_at_root(&mut self) {
        self.goal_nodes.push(0);
        self.best = Some((Vec::new(), 0.0));
    }

    pub fn iterate(&mut self, rng: &mut dyn RngCore) {
        let pl = self.planner;
        let space = &pl.space;
        let beacon = match &self.best {
            Some((steps, _)) => pl.sampler.beacon(steps, rng),
            None => None,
        };
        let q_rand = match beacon {
            Some(q) => q,
            None => pl.sampler.sample(&space.task.object.polygon, rng),
        };
        let near = self.tree.nearest(q_rand);
        let q_near = self.tree.node(near).q;
        if pl.direct() && self.extend_directly(near, q_rand, rng) {
            return;
        }
        // Unit step towards the sample.
        let mut v = q_near.twist_to(q_rand);
        let len = space.metric.twist_norm(v);
        if len < 1e-12 {
            return;
        }
        if len > pl.settings.step {
            v = v.scale(pl.settings.step / len);
        }
        let q_sample = q_near.step(v);
        if !self.transition_test(near, q_sample, space.metric.twist_norm(v), rng) {
            return;
        }
        let parent_pusher = self.tree.node(near).pusher;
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
        let cost = self.tree.node(near).cost + edge_cost(parent_pusher, j);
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
        self.tree.near(
            q_new,
            pl.settings.neighbour_radius,
            pl.settings.max_neighbours,
            &mut neighbours,
        );
        // The start joins the candidates through a direct connection.
        let start = pl.direct().then_some(0);
        for &n in neighbours.iter().chain(start.iter()) {
            if n == near {
                continue;
            }
            let node = self.tree.node(n);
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
            .tree
            .add(parent.0, parent.1, q_new, parent.2, parent.3, gd);
        for &n in &neighbours {
            if n == parent.0 || n == 0 {
                continue;
            }
            let cost_new = self.tree.node(new).cost;
            if cost_new + SAME_PUSHER_COST >= self.tree.node(n).cost {
                continue;
            }
            let (new_pusher, qn) = (self.tree.node(new).pusher, self.tree.node(n).q);
            if let Some((jn, w, c)) = space.connect(q_new, new_pusher, qn) {
                if cost_new + c < self.tree.node(n).cost {
                    self.tree.reparent(n, new, jn, w, cost_new + c);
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
            let node = self.tree.node(from);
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
        let c_parent = self.tree.node(parent).goal_distance;
        let c_child = self.goal_distance(child);
        self.transition.accept(c_parent, c_child, d, rng)
    }

    /// A straight push from node `i` to the goal, if one pusher allows it.
    pub fn connect_goal(&mut self, i: usize) {
        let space = &self.planner.space;
        let node = self.tree.node(i);
        let found = space
            .goal_targets(node.q)
            .find_map(|goal| Some((goal, space.connect(node.q, node.pusher, goal)?)));
        if let Some((goal, (j, w, c))) = found {
            let cost = node.cost + c;
            let gd = self.goal_distance(goal);
            let g = self.tree.add(i, j, goal, w, cost, gd);
            self.record_goal(g);
        }
    }

    pub(crate) fn record_goal(&mut self, g: usize) {
        self.goal_nodes.push(g);
        let steps = self.tree.path_to(g);
        let pl = self.planner;
        let steps = if pl.settings.shortcut && pl.propagator.straight_pushes() {
            shortcut(&pl.space, &steps, &mut self.watch)
        } else {
            steps
        };
        // A box plan's transfers must be carried at the box's worst
        // (rewiring can move a switch to where they cannot).
        if !pl.space.transfers_carried(&steps) {
            return;
        }
        self.offer(steps);
    }

    /// Keeps `steps` if it beats the best plan. Under the switches
    /// objective: fewer pusher switches, or as many and a lower cost
    /// (switches first, so the best plan's switch count never rises during
    /// a run: docs/design.md §6, "anytime"). Under the robot-time
    /// objective: fewer seconds of robot motion
    /// ([`Space::robot_time`](super::space::Space::robot_time)).
    fn offer(&mut self, steps: Vec<PlanStep>) {
        let cost = plan_cost(steps.iter().map(|s| s.pusher));
        let better = match self.planner.settings.objective {
            Objective::Switches => {
                let switches = pusher_switches(steps.iter().map(|s| s.pusher));
                self.best.as_ref().is_none_or(|(b, c)| {
                    let bs = pusher_switches(b.iter().map(|s| s.pusher));
                    switches < bs || (switches == bs && cost < *c)
                })
            }
            Objective::RobotTime => {
                let pl = self.planner;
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
    pub fn refresh_best(&mut self) {
        for k in 0..self.goal_nodes.len() {
            let g = self.goal_nodes[k];
            if let Some((_, c)) = &self.best {
                if self.tree.node(g).cost >= *c {
                    continue;
                }
            }
            let steps = self.tree.path_to(g);
            self.offer(steps);
        }
    }

    /// The outcome: the best plan when solved, else the pushes to the node
    /// nearest the goal.
    pub fn outcome(
        mut self,
        status: PlannerStatus,
        iterations: u64,
        started: Instant,
    ) -> PlannerOutcome {
        let pl = self.planner;
        let space = &pl.space;
        let closest = self.tree.closest_to_goal();
        let (steps, cost) = match self.best.take() {
            Some(b) if status.is_solved() => b,
            _ => {
                let s = self.tree.path_to(closest);
                let c = plan_cost(s.iter().map(|x| x.pusher));
                (s, c)
            }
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
            switch_lower_bound: space.min_switches,
            cone_margin: pl.settings.cone_margin,
            closest_distance: space.goal.distance(&space.metric, closest_q),
            closest: closest_q,
            iterations,
            nodes: self.tree.len(),
            plan_time_s: started.elapsed().as_secs_f64(),
            tree: self.tree.export(),
        }
    }
}
