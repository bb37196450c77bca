//! What the planner knows of the problem (OMPL's `SpaceInformation`): the
//! task, the goal region, the motion validator, the metric, the pushers it
//! may use, the rule that makes a push valid, and the straight lower bound
//! on the switches (the deeper one: [`super::switch_bound`]).

use super::pad_distance::PadDistance;
use super::pad_links::PadFields;
use super::settings::MarginSettings;
use super::switch_bound::{straight_switch_bound, switch_lower_bound};
use crate::contact::Pusher;
use crate::error::Error;
use crate::model::Propagation;
use crate::model::{edge_cost, GoalRegion, MotionValidator, PushModel, Task};
use crate::se2::{Metric, Pose, Twist};
use std::sync::Arc;

/// The planning problem, owned (`Send + Sync + 'static`).
#[derive(Debug, Clone)]
pub(crate) struct Space {
    pub task: Arc<Task>,
    pub goal: GoalRegion,
    pub validator: MotionValidator,
    pub metric: Metric,
    /// Indices of the pushers the propagation may use.
    pub usable: Vec<usize>,
    /// The task's pushers as the planner holds them: each held to the
    /// settings' `cone_margin` ([`Pusher::with_margin`]), in task order.
    pub pushers: Arc<[Pusher]>,
    /// What makes a push valid.
    pub model: PushModel,
    /// A proven lower bound on the pusher switches of any plan (0 or 1).
    pub min_switches: usize,
    /// The pad's fields towards the goal ([`PadFields`]), built at first
    /// use and shared by the clones of this space (every round and
    /// preferred margin of a solve); a new goal needs new ones.
    pub pad_field: PadFields,
}

impl Space {
    /// The space of `task` under the propagation `mode`: its usable
    /// pushers (balanced ones for robust cones, every provided one for the
    /// models that check eq. (7)), the push model, the proven switch bound,
    /// the goal region, the validator and the pushers held to the cone
    /// margin. A propagation the task cannot support is an error naming the
    /// task file's missing field.
    pub fn new(
        task: Arc<Task>,
        mode: Propagation,
        margins: &MarginSettings,
    ) -> Result<Space, Error> {
        let (usable, model) = match mode {
            Propagation::RobustCones => (task.usable_pushers(), PushModel::RobustCone),
            Propagation::SampledDynamics => {
                let missing = [
                    ("object.mass", task.object.mass.is_none()),
                    ("fingers.grasp_force", task.fingers.grasp_force.is_none()),
                    ("fingers.friction", task.fingers.friction.is_none()),
                ];
                if let Some((field, _)) = missing.iter().find(|m| m.1) {
                    return Err(Error::task(
                        &task.source,
                        *field,
                        "is required by the sampled-dynamics propagation (it checks eq. (7) with the task's mass, grasp force and finger friction)",
                    ));
                }
                let params = task
                    .physical_parameters()
                    .expect("all three parameters were checked");
                (task.provided_pushers(), PushModel::StablePush(params))
            }
            Propagation::BoxCones => {
                let b = task.uncertainty.parameter_box().map_err(|field| {
                    Error::task(
                        &task.source,
                        field,
                        "is required by the box-cones propagation (its pushes hold over the [uncertainty] box of mass, grasp force and finger friction)",
                    )
                })?;
                crate::model::check_start_is_carried(&task, &b)?;
                (task.provided_pushers(), PushModel::BoxCones(b))
            }
        };
        let min_switches = match model {
            PushModel::RobustCone => {
                super::switch_bound::straight_switch_bound(&task, &task.goal_region(), &usable)
            }
            PushModel::StablePush(_) | PushModel::BoxCones(_) => 0,
        };
        let validator = MotionValidator::new(&task);
        let tol = 1e-6 * task.object.polygon.diameter();
        let usable = super::dominance::undominated(&task.pushers, &usable, &validator, tol);
        Ok(Space {
            min_switches,
            goal: task.goal_region(),
            validator,
            pushers: task
                .pushers
                .iter()
                .map(|p| p.with_margin(margins.cone_margin))
                .collect(),
            metric: task.metric(),
            usable,
            model,
            task,
            pad_field: PadFields::default(),
        })
    }

    /// The pad's geodesic distance field to the goal's pad position over the
    /// object ([`PadDistance`]), the fewest-switch search's heuristic: built
    /// once per goal (each round and margin building its own was 11 % of a
    /// square's plan).
    pub fn pad_distance(&self) -> &PadDistance {
        self.pad_field.distance.get_or_init(|| {
            let t = &self.task;
            let goal = self.goal.pose.finger_center();
            PadDistance::new(&t.object.polygon, t.fingers.radius, goal)
        })
    }

    /// Pusher `j` as planned with: held to the cone margin.
    #[inline]
    pub fn pusher(&self, j: usize) -> &Pusher {
        &self.pushers[j]
    }

    /// The goal poses a straight push from `q` may aim at: the goal
    /// region's pose nearest `q`, then the goal pose (one pose for a point
    /// goal).
    pub fn goal_targets(&self, q: Pose) -> impl Iterator<Item = Pose> {
        let aim = self.goal.aim(q);
        let pose = self.goal.pose;
        std::iter::once(aim).chain((aim != pose).then_some(pose))
    }

    /// Whether the grasp alone can carry the object at `q` through a
    /// transfer: for box-cones plans, at the box's worst
    /// ([`crate::model::box_carry_margin`]); the other modes know no box
    /// (`execute` reports their transfers' margins).
    #[inline]
    pub fn carry_ok(&self, q: Pose) -> bool {
        match self.model {
            PushModel::BoxCones(b) => crate::model::box_carry_margin(&self.task, &b, q) >= 0.0,
            _ => true,
        }
    }

    /// Whether a push of pusher `j` may follow one of `parent` at `q`: the
    /// same pusher, or a transfer the grasp can carry ([`Space::carry_ok`]).
    #[inline]
    pub fn may_switch(&self, q: Pose, parent: Option<usize>, j: usize) -> bool {
        parent.is_none() || parent == Some(j) || self.carry_ok(q)
    }

    /// Whether every transfer of `steps` (each change of pusher) can be
    /// carried by the grasp alone ([`Space::carry_ok`] where it starts).
    pub fn transfers_carried(&self, steps: &[crate::model::PlanStep]) -> bool {
        steps
            .windows(2)
            .all(|w| w[0].pusher == w[1].pusher || self.carry_ok(w[1].from))
    }

    /// The straight push `from → to` with the best pusher for a parent whose
    /// own pusher is `parent_pusher` (it first, then the others in order):
    /// its pusher, twist and edge cost.
    pub fn connect(
        &self,
        from: Pose,
        parent_pusher: Option<usize>,
        to: Pose,
    ) -> Option<(usize, Twist, f64)> {
        let switch_ok = parent_pusher.is_none() || self.carry_ok(from);
        // Under robust cones a pusher whose Coulomb cone does not hold the
        // pads' displacement cannot hold the push (`pad_cone_admits`):
        // most pushes tried are refused so, before any twist is computed.
        let pads = (self.model == PushModel::RobustCone)
            .then(|| (from.finger_center(), to.finger_center()));
        let turn = crate::se2::wrap_angle(to.theta - from.theta);
        let admits = |j: usize| pads.is_none_or(|(a, b)| self.pad_cone_admits(j, a, b, turn));
        let mut order = parent_pusher
            .into_iter()
            .chain(
                self.usable
                    .iter()
                    .copied()
                    .filter(|&j| Some(j) != parent_pusher && switch_ok),
            )
            .filter(|&j| admits(j))
            .peekable();
        order.peek()?;
        let w = from.twist_to(to);
        // The pad's path does not depend on the pusher: check it once, for
        // the first pusher whose cone holds the motion.
        let probe = match pads {
            Some((pad, _)) => self.validator.probe_from_pad(from, pad, w),
            None => self.validator.probe(from, w),
        };
        let j = order.find(|&j| {
            self.validator
                .check_push_probed(&probe, self.pusher(j), self.model)
                .is_ok()
        })?;
        self.validator.check_pad_probed(&probe).ok()?;
        Some((j, w, edge_cost(parent_pusher, j)))
    }
}

/// Whether any robust plan, with any number of switches, could carry the
/// pad from its start to its goal position using only `pushers`: the pad's
/// displacement must lie in the conic hull of their cones (each push moves
/// it inside its pusher's cone, and sums of such moves fill the hull), within
/// the goal's slack. A necessary condition: `false` proves that no plan
/// exists with these pushers.
pub fn pad_can_reach(task: &Task, goal: &GoalRegion, pushers: &[usize]) -> bool {
    let p0 = task.start.finger_center();
    let p1 = goal.pose.finger_center();
    let d = [p1[0] - p0[0], p1[1] - p0[1]];
    let q = goal.pose;
    let slack = goal_slack(goal, q);
    if d[0].hypot(d[1]) <= slack {
        return true;
    }
    let mut angles: Vec<f64> = Vec::new();
    for &j in pushers {
        let p = &task.pushers[j];
        let (n, t, mu) = (p.normal(), p.tangent(), p.friction());
        for sgn in [1.0, -1.0] {
            let r = [-(n[0] + sgn * mu * t[0]), -(n[1] + sgn * mu * t[1])];
            angles.push(r[1].atan2(r[0]));
        }
    }
    if angles.is_empty() {
        return false;
    }
    angles.sort_by(f64::total_cmp);
    // The largest angular gap between consecutive rays: the hull is the
    // rest of the circle.
    let tau = std::f64::consts::TAU;
    let (mut gap, mut after) = (angles[0] + tau - angles[angles.len() - 1], angles[0]);
    for w in angles.windows(2) {
        if w[1] - w[0] > gap {
            (gap, after) = (w[1] - w[0], w[1]);
        }
    }
    if gap < std::f64::consts::PI - 1e-12 {
        return true; // the rays positively span the plane
    }
    let span = tau - gap;
    let ray = |a: f64| [a.cos(), a.sin()];
    if span >= std::f64::consts::PI - 1e-12 {
        // A half-plane, counter-clockwise from `after`.
        let b = ray(after);
        return b[0] * d[1] - b[1] * d[0] >= -slack;
    }
    distance_to_cone(d, [ray(after), ray(after + span)]) <= slack
}

/// How far (mm) the pad may end from `q`'s pad position and still reach
/// the goal: the tolerances (the angle's moves the pad by up to
/// `angle_tolerance · |q|`, `|q|` the pose's distance from the grasp) and,
/// for a goal region, the spread of its pad positions
/// ([`crate::model::GoalBox::pad_spread`], measured from the region's
/// centre, to which `q`'s pad position adds its distance).
pub(crate) fn goal_slack(goal: &GoalRegion, q: Pose) -> f64 {
    let tolerances = goal.position_tolerance + goal.angle_tolerance * q.x.hypot(q.z) + 1e-9;
    match &goal.bounds {
        None => tolerances,
        Some(b) => {
            let c = b.centre().finger_center();
            let p = q.finger_center();
            let far = b.centre().x.hypot(b.centre().z) + b.pad_spread();
            goal.position_tolerance
                + goal.angle_tolerance * far
                + b.pad_spread()
                + (p[0] - c[0]).hypot(p[1] - c[1])
                + 1e-9
        }
    }
}

/// Distance from `x` to the planar cone spanned by `rays` (at most a
/// half-plane: the rays are less than π apart).
pub(super) fn distance_to_cone(x: [f64; 2], rays: [[f64; 2]; 2]) -> f64 {
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let (a, b) = (rays[0], rays[1]);
    let ab = cross(a, b);
    // Inside when x is between a and b (on the same side as the cone).
    let inside = if ab.abs() < 1e-15 {
        cross(a, x).abs() < 1e-15 && a[0] * x[0] + a[1] * x[1] >= 0.0
    } else {
        cross(a, x) * ab >= 0.0 && cross(x, b) * ab >= 0.0
    };
    if inside {
        return 0.0;
    }
    rays.iter()
        .map(|r| {
            let l = r[0].hypot(r[1]);
            let u = [r[0] / l, r[1] / l];
            let s = (x[0] * u[0] + x[1] * u[1]).max(0.0);
            (x[0] - s * u[0]).hypot(x[1] - s * u[1])
        })
        .fold(f64::INFINITY, f64::min)
}

/// What is wrong with a plan's recorded switch lower bound `bound`, if
/// anything: more than can be proven for the task's goal (robust plans:
/// [`switch_lower_bound`]; other propagations prove none), or more than
/// the `switches` of the solved plan itself.
pub fn switch_bound_fault(
    task: &Task,
    robust: bool,
    bound: usize,
    switches: Option<usize>,
) -> Option<String> {
    let usable = task.usable_pushers();
    let goal = task.goal_region();
    // The straight bound first: the grid's is sought only for a claim
    // above it.
    let proven = match robust && !usable.is_empty() {
        true if bound <= straight_switch_bound(task, &goal, &usable) => bound,
        true => switch_lower_bound(task, &goal, &usable),
        false => 0,
    };
    if bound > proven {
        return Some(format!(
            "switch_lower_bound is {bound}, but only {proven} can be proven for this goal"
        ));
    }
    match switches {
        Some(s) if bound > s => Some(format!(
            "switch_lower_bound is {bound}, but the plan needs only {s}"
        )),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cone_distance_is_zero_inside_and_euclidean_outside() {
        let rays = [[-1.0, -0.5], [-1.0, 0.5]]; // around −x, μ = 0.5
        assert_eq!(distance_to_cone([-10.0, 3.0], rays), 0.0);
        assert!(distance_to_cone([10.0, 0.0], rays) > 9.99);
        // 45° off the axis, 18.43° outside the 26.57° half-angle.
        let d = distance_to_cone([-10.0, 10.0], rays);
        let want = 200.0f64.sqrt() * (45.0f64.to_radians() - 0.5f64.atan()).sin();
        assert!((d - want).abs() < 1e-9, "{d} vs {want}");
    }

    #[test]
    fn the_l_brackets_usable_faces_cannot_carry_the_pad_up_the_arm() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tasks/hard/l-bracket.toml");
        let t = crate::io::load_task(std::path::Path::new(path)).unwrap();
        let g = t.goal_region();
        assert!(!pad_can_reach(&t, &g, &t.usable_pushers()));
        // With every face (the ones that cannot be used included) it could.
        let all: Vec<usize> = (0..t.pushers.len()).collect();
        assert!(pad_can_reach(&t, &g, &all));
        // The paper's T can, with its usable pushers.
        let t = crate::examples::EXAMPLES[2].task().unwrap();
        assert!(pad_can_reach(&t, &t.goal_region(), &t.usable_pushers()));
    }

    #[test]
    fn the_papers_t_needs_a_switch_and_the_square_does_not() {
        use crate::examples::EXAMPLES;
        for (k, want) in [(0, 0), (2, 1)] {
            let t = EXAMPLES[k].task().unwrap();
            let g = t.goal_region();
            assert_eq!(
                switch_lower_bound(&t, &g, &t.usable_pushers()),
                want,
                "{}",
                t.name
            );
        }
    }
}
