//! T-RRT* over robust motion cones: the paper's Algorithm 1 (Chavan-Dafle &
//! Rodriguez, "Regrasping by Fixtureless Fixturing", CASE 2018, §V), with
//!
//! - the transition test of T-RRT (L. Jaillet, J. Cortés, T. Siméon,
//!   "Sampling-Based Path Planning on Configuration-Space Costmaps", IEEE
//!   T-RO 26(4), 2010, Alg. 2): downhill moves always pass, an uphill move
//!   of cost slope `σ = Δc / d` passes with probability `exp(−σ / T)`; the
//!   temperature `T` falls by `temperature_factor` after an accepted uphill
//!   move and rises by it after `max_failures` rejected ones;
//! - RRT*'s choice of the cheapest parent and rewiring (S. Karaman and
//!   E. Frazzoli, "Sampling-based algorithms for optimal motion planning",
//!   IJRR 30(7), 2011), with the paper's edge cost (0.1 for the parent's
//!   pusher, 1 for a change; the first edge counts as a change);
//! - `robust_push`: the twist towards the sample if some usable pusher's
//!   robust motion cone contains it, else its weighted projection on the
//!   nearest cone;
//! - once a plan exists, samples near its intermediate poses with
//!   probability `beacon_bias` (the beacons of RRT*-Smart: J. Nasir et al.,
//!   "RRT*-SMART: A Rapid Convergence Implementation of RRT*", IJARS 10,
//!   2013), which finds plans with fewer pusher changes;
//! - beyond the paper (DESIGN §6): straight single-pusher pushes ("direct
//!   connections") from every new node to the goal and from the start to
//!   every new node, and shortcutting of each solution into straight pushes.
//!
//! Every edge is checked by the exact [`MotionValidator`]: the twist stays in
//! the pusher's cone and the pad on the object all along the edge.

use super::settings::{PlannerSettings, Propagation};
use super::status::{plan_cost, PlanStep, PlannerOutcome, PlannerStatus, TreeNode};
use super::validity::{GravityOrientation, MotionValidator};
use crate::dynamics::PhysicalParameters;
use crate::se2::{Metric, Pose, Twist};
use crate::task::Task;
use rand::Rng;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::time::Instant;

/// Cost of an edge that keeps the parent's pusher.
pub const SAME_PUSHER_COST: f64 = 0.1;
/// Cost of an edge that changes pusher (or is the first).
pub const SWITCH_COST: f64 = 1.0;

#[derive(Debug, Clone)]
struct Node {
    q: Pose,
    parent: Option<usize>,
    pusher: Option<usize>,
    twist: Twist,
    cost: f64,
    goal_distance: f64,
    children: Vec<usize>,
}

/// The T-RRT* regrasp planner for one task.
#[derive(Debug, Clone)]
pub struct TrrtStar<'a> {
    task: &'a Task,
    settings: PlannerSettings,
    validator: MotionValidator<'a>,
    metric: Metric,
    usable: Vec<usize>,
    /// The parameters the sampled-dynamics propagation assumes.
    parameters: Option<PhysicalParameters>,
}

/// Why a planner cannot be set up for a task (invalid input, not an
/// algorithmic outcome).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{field}: {problem}")]
pub struct SetupError {
    /// The missing or invalid field, as a task-file path.
    pub field: String,
    /// What is wrong.
    pub problem: String,
}

#[inline]
fn edge_cost(parent_pusher: Option<usize>, pusher: usize) -> f64 {
    if parent_pusher == Some(pusher) {
        SAME_PUSHER_COST
    } else {
        SWITCH_COST
    }
}

struct Search<'p, 'a> {
    planner: &'p TrrtStar<'a>,
    nodes: Vec<Node>,
    goal_nodes: Vec<usize>,
    best: Option<(Vec<PlanStep>, f64)>,
    temperature: f64,
    failures: u32,
    /// Scratch buffer of neighbour indices.
    scratch: Vec<usize>,
}

impl<'a> TrrtStar<'a> {
    /// A planner for `task` with `settings` (validated by the caller, e.g.
    /// by [`Task`] loading). The sampled-dynamics propagation needs the
    /// task's mass, grasp force and finger friction: without them this is
    /// an error naming the missing field.
    pub fn new(task: &'a Task, settings: PlannerSettings) -> Result<Self, SetupError> {
        let (usable, parameters) = match settings.propagation {
            Propagation::RobustCones => (task.usable_pushers(), None),
            Propagation::SampledDynamics => {
                let missing = [
                    ("object.mass", task.object.mass.is_none()),
                    ("fingers.grasp_force", task.fingers.grasp_force.is_none()),
                    ("fingers.friction", task.fingers.friction.is_none()),
                ];
                if let Some((field, _)) = missing.iter().find(|m| m.1) {
                    return Err(SetupError {
                        field: field.to_string(),
                        problem: "is required by the sampled-dynamics propagation (it checks eq. (7) with the task's mass, grasp force and finger friction)".to_string(),
                    });
                }
                (
                    (0..task.pushers.len()).collect(),
                    task.physical_parameters(),
                )
            }
        };
        Ok(TrrtStar {
            task,
            validator: MotionValidator::new(task).with_cone_margin(settings.cone_margin),
            metric: task.metric(),
            usable,
            parameters,
            settings,
        })
    }

    fn robust(&self) -> bool {
        self.parameters.is_none()
    }

    /// Direct connections and shortcuts rely on exact validation along
    /// straight pushes: a feature of the robust-cone planner only (the prior
    /// planners have neither).
    fn direct(&self) -> bool {
        self.robust() && self.settings.direct_connection
    }

    /// Whether pusher `j` holds the motion `from · exp(s w)`, `s ∈ [0, 1]`:
    /// its robust cone, or eq. (7) with the gripper upright.
    fn holds(&self, from: Pose, w: Twist, j: usize) -> bool {
        let pusher = &self.task.pushers[j];
        match self.parameters {
            None => self.validator.check_cone(from, w, pusher).is_ok(),
            Some(params) => self
                .validator
                .check_stable_push(from, w, pusher, params, GravityOrientation::Upright)
                .is_ok(),
        }
    }

    /// The settings in use.
    pub fn settings(&self) -> &PlannerSettings {
        &self.settings
    }

    /// Plans with a random number generator seeded from `settings.seed`.
    pub fn solve(&self) -> PlannerOutcome {
        let mut rng = ChaCha8Rng::seed_from_u64(self.settings.seed);
        self.solve_with_rng(&mut rng)
    }

    /// Plans drawing every random number from `rng`.
    pub fn solve_with_rng<R: Rng>(&self, rng: &mut R) -> PlannerOutcome {
        let started = Instant::now();
        let task = self.task;
        let start = task.start;
        let goal = task.goal;
        let mut search = Search {
            planner: self,
            nodes: vec![Node {
                q: start,
                parent: None,
                pusher: None,
                twist: Twist::ZERO,
                cost: 0.0,
                goal_distance: self.metric.distance(start, goal),
                children: Vec::new(),
            }],
            goal_nodes: Vec::new(),
            best: None,
            temperature: self.settings.initial_temperature,
            failures: 0,
            scratch: Vec::new(),
        };
        let early = if !self.validator.state_valid(start) {
            Some(PlannerStatus::InvalidStart)
        } else if !self.validator.state_valid(goal) {
            Some(PlannerStatus::InvalidGoal)
        } else if self.usable.is_empty() {
            Some(PlannerStatus::NoUsablePusher)
        } else {
            None
        };
        if let Some(status) = early {
            return search.outcome(status, 0, started);
        }
        if self.reached(start) {
            search.goal_nodes.push(0);
            search.best = Some((Vec::new(), 0.0));
            return search.outcome(PlannerStatus::Solved, 0, started);
        }
        if self.direct() {
            search.connect_goal(0);
        }
        let mut iterations = 0;
        let mut status = PlannerStatus::IterationBudgetSpent;
        // (iteration of the first solution, iteration of the last improvement, cost)
        let mut progress: Option<(u64, u64, f64)> = search.best.as_ref().map(|b| (0, 0, b.1));
        while iterations < self.settings.max_iterations {
            if let Some((_, c)) = &search.best {
                let c = *c;
                if c <= self.settings.cost_threshold {
                    break;
                }
                let (first, last, best) = progress.get_or_insert((iterations, iterations, c));
                if c < *best {
                    (*last, *best) = (iterations, c);
                }
                // More pusher changes, more room to improve: the patience
                // grows with the plan's switch count.
                let switches = search.best.as_ref().map_or(0, |(steps, _)| {
                    super::pusher_switches(steps.iter().map(|s| s.pusher))
                });
                let patience =
                    self.settings.improvement_iterations.max(*first) * (1 + switches as u64);
                if iterations - *last >= patience {
                    break;
                }
            }
            if started.elapsed().as_secs_f64() > self.settings.time_limit {
                status = PlannerStatus::TimeBudgetSpent;
                break;
            }
            iterations += 1;
            search.iterate(rng);
        }
        search.refresh_best();
        if search.best.is_some() {
            status = PlannerStatus::Solved;
        }
        search.outcome(status, iterations, started)
    }

    fn reached(&self, q: Pose) -> bool {
        let g = self.task.goal;
        let dp = ((q.x - g.x).powi(2) + (q.z - g.z).powi(2)).sqrt();
        let dt = crate::se2::wrap_angle(q.theta - g.theta).abs();
        dp <= self.task.position_tolerance && dt <= self.task.angle_tolerance
    }

    fn sample<R: Rng>(&self, rng: &mut R) -> Pose {
        if rng.gen::<f64>() < self.settings.goal_bias {
            return self.task.goal;
        }
        let polygon = &self.task.object.polygon;
        let (lo, hi) = polygon.bounding_box();
        let mut p = [0.0; 2];
        for _ in 0..16 {
            p = [rng.gen_range(lo[0]..=hi[0]), rng.gen_range(lo[1]..=hi[1])];
            if polygon.contains(p) {
                break;
            }
        }
        let [mut a, mut b] = self.settings.theta_range;
        if rng.gen::<f64>() < self.settings.theta_band_probability {
            let (ts, tg) = (
                self.task.start.theta.to_degrees(),
                self.task.goal.theta.to_degrees(),
            );
            let lo = (ts.min(tg) - self.settings.theta_band).max(a);
            let hi = (ts.max(tg) + self.settings.theta_band).min(b);
            if lo < hi {
                (a, b) = (lo, hi);
            }
        }
        let theta = rng.gen_range(a..=b).to_radians();
        // p = −R(θ)ᵀ (x, z)  ⇔  (x, z) = −R(θ) p.
        let (s, c) = theta.sin_cos();
        let t = crate::se2::rotate(c, s, p);
        Pose::new(-t[0], -t[1], theta)
    }

    /// The straight push `from → to` with the best pusher for a parent whose
    /// own pusher is `parent_pusher`: its twist, pusher and edge cost.
    fn connect(
        &self,
        from: Pose,
        parent_pusher: Option<usize>,
        to: Pose,
    ) -> Option<(usize, Twist, f64)> {
        let w = from.twist_to(to);
        let order = parent_pusher.into_iter().chain(
            self.usable
                .iter()
                .copied()
                .filter(|&j| Some(j) != parent_pusher),
        );
        // The pad's path does not depend on the pusher: check it once, for
        // the first pusher whose cone holds the motion.
        let j = order.into_iter().find(|&j| self.holds(from, w, j))?;
        self.validator.check_pad(from, w).ok()?;
        Some((j, w, edge_cost(parent_pusher, j)))
    }

    /// Merges pushes into straight pushes where one pusher's cone allows it
    /// (greedy, farthest first); keeps the result only when it is cheaper.
    fn shortcut(&self, steps: &[PlanStep]) -> Vec<PlanStep> {
        if steps.len() < 2 {
            return steps.to_vec();
        }
        let poses: Vec<Pose> = std::iter::once(steps[0].from)
            .chain(steps.iter().map(|s| s.to))
            .collect();
        let k = poses.len() - 1;
        let mut out: Vec<PlanStep> = Vec::new();
        let mut i = 0;
        while i < k {
            let prev = out.last().map(|s| s.pusher);
            let mut taken = None;
            for m in ((i + 1)..=k).rev() {
                if m == i + 1 {
                    break; // keep the original step
                }
                if let Some((j, w, _)) =
                    self.connect(poses[i], prev.or(Some(steps[i].pusher)), poses[m])
                {
                    taken = Some((m, j, w));
                    break;
                }
            }
            match taken {
                Some((m, j, w)) => {
                    out.push(PlanStep {
                        pusher: j,
                        from: poses[i],
                        to: poses[m],
                        twist: w,
                    });
                    i = m;
                }
                None => {
                    out.push(steps[i]);
                    i += 1;
                }
            }
        }
        let old = plan_cost(steps.iter().map(|s| s.pusher));
        let new = plan_cost(out.iter().map(|s| s.pusher));
        if new < old {
            out
        } else {
            steps.to_vec()
        }
    }
}

impl<'p, 'a> Search<'p, 'a> {
    fn iterate<R: Rng>(&mut self, rng: &mut R) {
        let pl = self.planner;
        let settings = &pl.settings;
        let q_rand = match self.beacon(rng) {
            Some(q) => q,
            None => pl.sample(rng),
        };
        let near = self.nearest(q_rand);
        let q_near = self.nodes[near].q;
        if pl.direct() && self.extend_directly(near, q_rand, rng) {
            return;
        }
        // Unit step towards the sample.
        let mut v = q_near.twist_to(q_rand);
        let len = pl.metric.twist_norm(v);
        if len < 1e-12 {
            return;
        }
        if len > settings.step {
            v = v.scale(settings.step / len);
        }
        let q_sample = q_near.step(v);
        if !self.transition_test(near, q_sample, pl.metric.twist_norm(v), rng) {
            return;
        }
        let propagated = if pl.robust() {
            self.robust_push(near, v)
        } else {
            self.sampled_push(near, v, q_sample, rng)
        };
        let Some((j, v_new)) = propagated else {
            return;
        };
        let q_new = q_near.step(v_new);
        let cost = self.nodes[near].cost + edge_cost(self.nodes[near].pusher, j);
        self.insert(near, j, q_new, v_new, cost);
    }

    /// Adds `q_new`, reached from `near` by twist `v` with pusher `j` at
    /// `cost`, under the cheapest valid parent among its neighbours and the
    /// start (RRT*); rewires the neighbours through it; records or tries the
    /// goal.
    fn insert(&mut self, near: usize, j: usize, q_new: Pose, v: Twist, cost: f64) {
        let pl = self.planner;
        let mut parent = (near, j, v, cost);
        let mut neighbours = std::mem::take(&mut self.scratch);
        self.near(q_new, &mut neighbours);
        // The start joins the candidates through a direct connection.
        let start = pl.direct().then_some(0);
        for &n in neighbours.iter().chain(start.iter()) {
            if n == near {
                continue;
            }
            let node = &self.nodes[n];
            if node.cost + SAME_PUSHER_COST >= parent.3 {
                continue;
            }
            if let Some((jn, w, c)) = pl.connect(node.q, node.pusher, q_new) {
                if node.cost + c < parent.3 {
                    parent = (n, jn, w, node.cost + c);
                }
            }
        }
        let new = self.add_node(parent.0, parent.1, q_new, parent.2, parent.3);
        for &n in &neighbours {
            if n == parent.0 || n == 0 {
                continue;
            }
            let cost_new = self.nodes[new].cost;
            if cost_new + SAME_PUSHER_COST >= self.nodes[n].cost {
                continue;
            }
            if let Some((jn, w, c)) = pl.connect(q_new, self.nodes[new].pusher, self.nodes[n].q) {
                if cost_new + c < self.nodes[n].cost {
                    self.reparent(n, new, jn, w, cost_new + c);
                }
            }
        }
        self.scratch = neighbours;
        if pl.reached(q_new) {
            self.record_goal(new);
        } else if pl.direct() {
            self.connect_goal(new);
        }
    }

    /// With probability `beacon_bias` once a plan exists, a pose near one of
    /// its intermediate poses.
    fn beacon<R: Rng>(&self, rng: &mut R) -> Option<Pose> {
        let pl = self.planner;
        let (steps, _) = self.best.as_ref()?;
        if steps.len() < 2 || rng.gen::<f64>() >= pl.settings.beacon_bias {
            return None;
        }
        let b = steps[rng.gen_range(0..steps.len() - 1)].to;
        let r = pl.settings.beacon_radius;
        let rt = r / pl.metric.length;
        Some(Pose::new(
            b.x + rng.gen_range(-r..=r),
            b.z + rng.gen_range(-r..=r),
            b.theta + rng.gen_range(-rt..=rt),
        ))
    }

    /// Beyond the paper (DESIGN §6): a straight push all the way to the
    /// sample, from the nearest node or else from the start, passing the same
    /// transition test; then RRT* parent choice, rewiring and the goal.
    fn extend_directly<R: Rng>(&mut self, near: usize, q_rand: Pose, rng: &mut R) -> bool {
        let pl = self.planner;
        if !pl.validator.state_valid(q_rand) {
            return false;
        }
        let mut found = None;
        for from in [near, 0] {
            let node = &self.nodes[from];
            if let Some((j, w, c)) = pl.connect(node.q, node.pusher, q_rand) {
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
        let d = pl.metric.twist_norm(w);
        if !self.transition_test(from, q_rand, d, rng) {
            return false;
        }
        self.insert(from, j, q_rand, w, cost);
        true
    }

    /// T-RRT's transition test (Jaillet et al. 2010, Alg. 2) with
    /// configuration cost = distance to the goal.
    fn transition_test<R: Rng>(&mut self, parent: usize, child: Pose, d: f64, rng: &mut R) -> bool {
        let pl = self.planner;
        let c_parent = self.nodes[parent].goal_distance;
        let c_child = pl.metric.distance(child, pl.task.goal);
        if c_child <= c_parent {
            return true;
        }
        let slope = (c_child - c_parent) / d.max(1e-12);
        let p = (-slope / self.temperature).exp();
        if rng.gen::<f64>() < p {
            self.temperature /= pl.settings.temperature_factor;
            self.failures = 0;
            true
        } else {
            self.failures += 1;
            if self.failures > pl.settings.max_failures {
                self.temperature *= pl.settings.temperature_factor;
                self.failures = 0;
            }
            false
        }
    }

    /// `robust_push`: the twist to the sample if a usable pusher's cone holds
    /// it, else its projection onto the nearest cone (ties towards the
    /// parent's pusher); then pulled into the cone until the whole step is
    /// valid.
    fn robust_push(&self, near: usize, v: Twist) -> Option<(usize, Twist)> {
        let pl = self.planner;
        let q = self.nodes[near].q;
        let parent_pusher = self.nodes[near].pusher;
        let min_len = pl.settings.min_step_fraction * pl.metric.twist_norm(v);
        let mut best: Option<(usize, Twist, f64)> = None;
        for &j in &pl.usable {
            let cone = pl.validator.cone(&pl.task.pushers[j], q);
            let pr = cone.project(v, &pl.metric);
            if pl.metric.twist_norm(pr.twist) < min_len {
                continue;
            }
            let tie = 1e-9 * pl.settings.step;
            let better = match best {
                None => true,
                Some((bj, _, bd)) => {
                    pr.distance < bd - tie
                        || (pr.distance <= bd + tie
                            && Some(j) == parent_pusher
                            && Some(bj) != parent_pusher)
                }
            };
            if better {
                best = Some((j, pr.twist, pr.distance));
            }
        }
        let (j, twist, _) = best?;
        let pusher = &pl.task.pushers[j];
        let cone = pl.validator.cone(pusher, q);
        // Interior direction: the sum of the metric-unit generators.
        let mut axis = [0.0; 3];
        for g in cone.generators() {
            let n = pl.metric.twist_norm(Twist::from_array(*g));
            for k in 0..3 {
                axis[k] += g[k] / n;
            }
        }
        let axis = Twist::from_array(axis);
        let axis_len = pl.metric.twist_norm(axis);
        let len = pl.metric.twist_norm(twist);
        for blend in [0.0, 0.05, 0.2, 0.5] {
            let cand = if blend == 0.0 {
                twist
            } else {
                let a = axis.scale(len / axis_len);
                Twist::new(
                    (1.0 - blend) * twist.vx + blend * a.vx,
                    (1.0 - blend) * twist.vz + blend * a.vz,
                    (1.0 - blend) * twist.omega + blend * a.omega,
                )
            };
            if pl.validator.check_motion(q, cand, pusher).is_ok() {
                return Some((j, cand));
            }
        }
        None
    }

    /// The prior planners' propagation: `samples_per_pusher` twists per
    /// pusher drawn around the desired one (the desired twist itself
    /// first), kept when eq. (7) holds at the parent with the gripper
    /// upright; the one whose end pose is nearest `q_sample` wins, once it
    /// holds all along the step with the pad on the object.
    fn sampled_push<R: Rng>(
        &self,
        near: usize,
        v: Twist,
        q_sample: Pose,
        rng: &mut R,
    ) -> Option<(usize, Twist)> {
        let pl = self.planner;
        let params = pl.parameters?;
        let q = self.nodes[near].q;
        let len = pl.metric.twist_norm(v);
        let spread = pl.settings.sample_spread * len;
        let spread_w = spread / pl.metric.length;
        let mut passing: Vec<(f64, usize, Twist)> = Vec::new();
        for &j in &pl.usable {
            let pusher = &pl.task.pushers[j];
            for k in 0..pl.settings.samples_per_pusher {
                let cand = if k == 0 {
                    v
                } else {
                    Twist::new(
                        v.vx + rng.gen_range(-spread..=spread),
                        v.vz + rng.gen_range(-spread..=spread),
                        v.omega + rng.gen_range(-spread_w..=spread_w),
                    )
                };
                let m = pl.validator.push_margin_at(
                    q,
                    cand,
                    0.0,
                    pusher,
                    params,
                    GravityOrientation::Upright,
                );
                if m >= -crate::cone::MEMBERSHIP_TOLERANCE {
                    passing.push((pl.metric.distance(q.step(cand), q_sample), j, cand));
                }
            }
        }
        passing.sort_by(|a, b| a.0.total_cmp(&b.0));
        passing.into_iter().take(3).find_map(|(_, j, cand)| {
            let ok = pl
                .validator
                .check_stable_push(
                    q,
                    cand,
                    &pl.task.pushers[j],
                    params,
                    GravityOrientation::Upright,
                )
                .is_ok()
                && pl.validator.check_pad(q, cand).is_ok();
            ok.then_some((j, cand))
        })
    }

    fn nearest(&self, q: Pose) -> usize {
        let m = &self.planner.metric;
        let mut best = (f64::INFINITY, 0);
        for (i, n) in self.nodes.iter().enumerate() {
            let d = m.distance_squared(n.q, q);
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    fn near(&self, q: Pose, out: &mut Vec<usize>) {
        let m = &self.planner.metric;
        let r2 = self.planner.settings.neighbour_radius.powi(2);
        let k = self.planner.settings.max_neighbours;
        let mut within: Vec<(f64, usize)> = (0..self.nodes.len())
            .filter_map(|i| {
                let d = m.distance_squared(self.nodes[i].q, q);
                (d <= r2).then_some((d, i))
            })
            .collect();
        if within.len() > k {
            within.select_nth_unstable_by(k, |a, b| a.0.total_cmp(&b.0));
            within.truncate(k);
        }
        within.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        out.clear();
        out.extend(within.into_iter().map(|(_, i)| i));
    }

    fn add_node(
        &mut self,
        parent: usize,
        pusher: usize,
        q: Pose,
        twist: Twist,
        cost: f64,
    ) -> usize {
        let idx = self.nodes.len();
        self.nodes.push(Node {
            q,
            parent: Some(parent),
            pusher: Some(pusher),
            twist,
            cost,
            goal_distance: self.planner.metric.distance(q, self.planner.task.goal),
            children: Vec::new(),
        });
        self.nodes[parent].children.push(idx);
        idx
    }

    fn reparent(&mut self, n: usize, new_parent: usize, pusher: usize, twist: Twist, cost: f64) {
        if let Some(old) = self.nodes[n].parent {
            self.nodes[old].children.retain(|&c| c != n);
        }
        let node = &mut self.nodes[n];
        node.parent = Some(new_parent);
        node.pusher = Some(pusher);
        node.twist = twist;
        node.cost = cost;
        self.nodes[new_parent].children.push(n);
        // Propagate: a child's edge cost depends on its parent's pusher.
        let mut stack = vec![n];
        while let Some(i) = stack.pop() {
            let (c, p) = (self.nodes[i].cost, self.nodes[i].pusher);
            for k in 0..self.nodes[i].children.len() {
                let ch = self.nodes[i].children[k];
                let jc = self.nodes[ch].pusher.expect("non-root nodes have a pusher");
                self.nodes[ch].cost = c + edge_cost(p, jc);
                stack.push(ch);
            }
        }
    }

    /// A straight push from node `i` to the goal, if one pusher allows it.
    fn connect_goal(&mut self, i: usize) {
        let pl = self.planner;
        let node = &self.nodes[i];
        if let Some((j, w, c)) = pl.connect(node.q, node.pusher, pl.task.goal) {
            let cost = node.cost + c;
            let g = self.add_node(i, j, pl.task.goal, w, cost);
            self.record_goal(g);
        }
    }

    fn record_goal(&mut self, g: usize) {
        self.goal_nodes.push(g);
        let steps = self.path_to(g);
        let steps = if self.planner.settings.shortcut && self.planner.robust() {
            self.planner.shortcut(&steps)
        } else {
            steps
        };
        let cost = plan_cost(steps.iter().map(|s| s.pusher));
        if self.best.as_ref().is_none_or(|(_, c)| cost < *c) {
            self.best = Some((steps, cost));
        }
    }

    /// Rewiring may have lowered goal nodes' costs since they were recorded.
    fn refresh_best(&mut self) {
        for k in 0..self.goal_nodes.len() {
            let g = self.goal_nodes[k];
            if let Some((_, c)) = &self.best {
                if self.nodes[g].cost >= *c {
                    continue;
                }
            }
            let steps = self.path_to(g);
            let cost = plan_cost(steps.iter().map(|s| s.pusher));
            if self.best.as_ref().is_none_or(|(_, c)| cost < *c) {
                self.best = Some((steps, cost));
            }
        }
    }

    fn path_to(&self, mut i: usize) -> Vec<PlanStep> {
        let mut steps = Vec::new();
        while let Some(p) = self.nodes[i].parent {
            let n = &self.nodes[i];
            steps.push(PlanStep {
                pusher: n.pusher.expect("non-root nodes have a pusher"),
                from: self.nodes[p].q,
                to: n.q,
                twist: n.twist,
            });
            i = p;
        }
        steps.reverse();
        steps
    }

    fn outcome(
        mut self,
        status: PlannerStatus,
        iterations: u64,
        started: Instant,
    ) -> PlannerOutcome {
        let closest = (0..self.nodes.len())
            .min_by(|&a, &b| {
                self.nodes[a]
                    .goal_distance
                    .total_cmp(&self.nodes[b].goal_distance)
            })
            .unwrap_or(0);
        let (steps, cost) = match self.best.take() {
            Some(b) if status.is_solved() => b,
            _ => {
                let s = self.path_to(closest);
                let c = plan_cost(s.iter().map(|x| x.pusher));
                (s, c)
            }
        };
        let closest_q = if status.is_solved() {
            steps
                .last()
                .map(|s| s.to)
                .unwrap_or(self.planner.task.start)
        } else {
            self.nodes[closest].q
        };
        PlannerOutcome {
            status,
            propagation: self.planner.settings.propagation,
            parameters: self.planner.parameters,
            cost,
            closest_distance: self
                .planner
                .metric
                .distance(closest_q, self.planner.task.goal),
            closest: closest_q,
            steps,
            iterations,
            nodes: self.nodes.len(),
            plan_time_s: started.elapsed().as_secs_f64(),
            tree: self
                .nodes
                .iter()
                .map(|n| TreeNode {
                    q: n.q,
                    parent: n.parent,
                    pusher: n.pusher,
                })
                .collect(),
        }
    }
}
