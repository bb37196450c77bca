//! The last push of a plan: a straight push into the goal's tolerances,
//! not only onto the goal pose (docs/design.md §6, "The last push ends
//! anywhere within the tolerances").
//!
//! A push of one pusher from `q` reaches the poses `q · exp(v)` for the
//! twists `v` that hold all along; the goal is reached by any of them that
//! ends within the position and angle tolerances. The twist to the goal
//! pose itself is one of them, and often leaves the pusher's cone on the
//! way where a neighbour ending a fraction of a millimetre away holds: the
//! cone moves with the pads. So when no pusher holds the push onto the goal
//! pose, each pusher whose Coulomb cone can carry the pads there, and whose
//! motion cones at both ends come within reach of the twist, scores end
//! poses inside the tolerances by the smaller of the twist's margins in the
//! cones at the two ends (a fixed spread, then a compass search from its
//! best, on the twist to first order in the offset); the deepest goes to
//! the exact validator, which decides.

use super::goal_centre::{toward_centre, NEARER_DEPTHS};
use super::pad_cone::coulomb_cone_near;
use super::space::{goal_slack, Space};
use crate::model::{edge_cost, PushModel};
use crate::se2::{Pose, Twist};

/// The end poses tried, as fractions of the tolerances: `(x, z, θ)`
/// offsets, the position disc's centre and a ring of eight, each at three
/// angles.
fn offsets() -> impl Iterator<Item = [f64; 3]> {
    const RINGS: [f64; 2] = [0.0, 0.9];
    const ANGLES: [f64; 3] = [0.0, -0.9, 0.9];
    RINGS.into_iter().flat_map(|r| {
        let spokes = if r == 0.0 { 1 } else { 8 };
        (0..spokes).flat_map(move |k| {
            let a = std::f64::consts::TAU * k as f64 / 8.0;
            ANGLES.map(|t| [r * a.cos(), r * a.sin(), t])
        })
    })
}

/// The largest offset searched, as a fraction of each tolerance (the end
/// pose stays inside them, rounding included).
const INSIDE: f64 = 0.98;

/// How far (as a fraction of the tolerances) a pose of the tolerances
/// lies at most from the nearest of [`offsets`]: the ring at 90 % and the
/// angles at 0 and ±90 % leave gaps of about half.
const COVER: f64 = 0.5;

/// The compass search's first and last steps, as fractions of the
/// tolerances.
pub(super) const FIRST_STEP: f64 = 0.2;
pub(super) const LAST_STEP: f64 = 0.02;

/// The twist from a pose and the pads' position at its end, as functions
/// of the end pose's offset `o` (fractions of the tolerances), to first
/// order: `w(o) ≈ w₀ + J o`, `p(o) ≈ p₀ + P o` (finite differences of
/// [`LINEAR_STEP`]).
#[derive(Debug, Clone, Copy)]
struct Linear {
    w0: [f64; 3],
    dw: [[f64; 3]; 3],
    p0: [f64; 2],
    dp: [[f64; 2]; 3],
}

/// The finite-difference step of [`Linear`], as a fraction of the
/// tolerances.
const LINEAR_STEP: f64 = 0.5;

impl Linear {
    fn new(from: Pose, end: impl Fn([f64; 3]) -> Pose) -> Self {
        let exact = |o: [f64; 3]| {
            let to = end(o);
            (from.twist_to(to).to_array(), to.finger_center())
        };
        let (w0, p0) = exact([0.0; 3]);
        let mut dw = [[0.0; 3]; 3];
        let mut dp = [[0.0; 2]; 3];
        for k in 0..3 {
            let mut o = [0.0; 3];
            o[k] = LINEAR_STEP;
            let (w, p) = exact(o);
            dw[k] = std::array::from_fn(|i| (w[i] - w0[i]) / LINEAR_STEP);
            dp[k] = std::array::from_fn(|i| (p[i] - p0[i]) / LINEAR_STEP);
        }
        Linear { w0, dw, p0, dp }
    }

    /// The first-order bound on `|w(o) − w₀|` over the offsets searched,
    /// in `metric`.
    fn reach(&self, metric: &crate::se2::Metric) -> f64 {
        let norm = |k: usize| metric.twist_norm(Twist::from_array(self.dw[k]));
        INSIDE * (norm(0).hypot(norm(1)) + norm(2))
    }

    /// The twist and the end pad position at offset `o`, to first order.
    #[inline]
    fn at(&self, o: [f64; 3]) -> (Twist, [f64; 2]) {
        let w = std::array::from_fn(|i| {
            self.w0[i] + self.dw[0][i] * o[0] + self.dw[1][i] * o[1] + self.dw[2][i] * o[2]
        });
        let p = std::array::from_fn(|i| {
            self.p0[i] + self.dp[0][i] * o[0] + self.dp[1][i] * o[1] + self.dp[2][i] * o[2]
        });
        (Twist::from_array(w), p)
    }
}

impl Space {
    /// A straight push from `from` (reached by a push of `parent`) that
    /// ends where the goal is reached: onto the goal pose
    /// ([`Space::goal_targets`], [`Space::connect`]) or, under robust cones,
    /// anywhere within its tolerances (the module docs). Returns the pose it
    /// ends at, its pusher, its twist and its edge cost.
    pub fn connect_goal(
        &self,
        from: Pose,
        parent: Option<usize>,
    ) -> Option<(Pose, (usize, Twist, f64))> {
        self.connect_goal_pose(from, parent).or_else(|| {
            (self.model == PushModel::RobustCone)
                .then(|| self.connect_within_tolerance(from, parent))
                .flatten()
        })
    }

    /// A straight push from `from` onto the goal pose (the region's pose
    /// nearest `from`, then the goal pose): what T-RRT* tries from each new
    /// node, whose unit steps reach into the tolerances themselves.
    pub fn connect_goal_pose(
        &self,
        from: Pose,
        parent: Option<usize>,
    ) -> Option<(Pose, (usize, Twist, f64))> {
        self.goal_targets(from)
            .find_map(|goal| Some((goal, self.connect(from, parent, goal)?)))
    }

    /// The pushes into the tolerances of [`Space::connect_goal`], robust
    /// cones only: a pusher is tried only when the pads' displacement to
    /// the goal comes within the goal's slack of its Coulomb cone (a
    /// necessary condition, as in [`super::switch_bound::switch_lower_bound`]).
    fn connect_within_tolerance(
        &self,
        from: Pose,
        parent: Option<usize>,
    ) -> Option<(Pose, (usize, Twist, f64))> {
        let aim = self.goal.aim(from);
        let (a, b) = (from.finger_center(), aim.finger_center());
        let d = [b[0] - a[0], b[1] - a[1]];
        let slack = goal_slack(&self.goal, aim);
        let switch_ok = parent.is_none() || self.carry_ok(from);
        let order = parent.into_iter().chain(
            self.usable
                .iter()
                .copied()
                .filter(|&j| Some(j) != parent && switch_ok),
        );
        let (tp, ta) = (self.goal.position_tolerance, self.goal.angle_tolerance);
        let end =
            |o: [f64; 3]| Pose::new(aim.x + o[0] * tp, aim.z + o[1] * tp, aim.theta + o[2] * ta);
        let mut lin: Option<Linear> = None;
        for j in order {
            let pusher = self.pusher(j);
            if !coulomb_cone_near(pusher, d, slack) {
                continue;
            }
            let lin = *lin.get_or_insert_with(|| Linear::new(from, end));
            // The twists ending within the tolerances lie within `reach` of
            // the twist `w₀` onto the aim (to first order): a pusher whose
            // cone at either end lies farther from `w₀` holds none of them.
            let (w0, reach) = (Twist::from_array(lin.w0), lin.reach(&self.metric));
            if [from, aim].iter().any(|&q| {
                self.validator
                    .cone(pusher, q)
                    .project(w0, &self.metric)
                    .distance
                    > reach
            }) {
                continue;
            }
            // The end pose whose twist lies deepest inside the cones at
            // both ends: the best of a fixed spread over the tolerances,
            // then a compass search from it, both on the twist and the end
            // pad position linear in the offset (the push found is checked
            // exactly).
            let depth = |o: [f64; 3]| {
                if o[0] * o[0] + o[1] * o[1] > INSIDE * INSIDE || o[2].abs() > INSIDE {
                    return f64::NEG_INFINITY;
                }
                let (w, pad) = lin.at(o);
                self.validator
                    .cone_margin(pusher, a, w)
                    .min(self.validator.cone_margin(pusher, pad, w))
            };
            // The spread's best, and its steepest slope from the centre:
            // with the best more than a cover's width of that slope below
            // zero, no pose of the tolerances is likely to hold.
            let m0 = depth([0.0; 3]);
            let (mut o, mut m, mut slope) = ([0.0; 3], m0, 0.0f64);
            for c in offsets().skip(1) {
                let mc = depth(c);
                if mc > m {
                    (o, m) = (c, mc);
                }
                if mc.is_finite() {
                    let span = c[0].hypot(c[1]).max(c[2].abs());
                    slope = slope.max((mc - m0).abs() / span);
                }
            }
            if m + slope * COVER < 0.0 {
                continue;
            }
            let mut step = FIRST_STEP;
            while m < 0.0 && step >= LAST_STEP {
                let moved = (0..6)
                    .map(|k| {
                        let mut c = o;
                        c[k / 2] += if k % 2 == 0 { step } else { -step };
                        (c, depth(c))
                    })
                    .fold((o, m), |b, c| if c.1 > b.1 { c } else { b });
                if moved.1 > m {
                    (o, m) = moved;
                } else {
                    step *= 0.5;
                }
            }
            // A twist outside either end's cone fails the exact check.
            if m < -crate::cone::MEMBERSHIP_TOLERANCE {
                continue;
            }
            // End poses nearer the goal's centre that hold with a quarter,
            // then half of the depth of `o` (first order; the cone also
            // moves between the two ends), then `o` itself: the exact
            // validator decides.
            let nearer = NEARER_DEPTHS.map(|f| toward_centre(o, |c| depth(c) - f * m.max(0.0)));
            let mut tried: Vec<[f64; 3]> = Vec::with_capacity(3);
            for o in nearer.into_iter().chain([o]) {
                if tried.contains(&o) {
                    continue;
                }
                tried.push(o);
                let to = end(o);
                if !self.goal.reached(to) {
                    continue;
                }
                let w = from.twist_to(to);
                let probe = self.validator.probe(from, w);
                if self
                    .validator
                    .check_push_probed(&probe, pusher, self.model)
                    .is_ok()
                    && self.validator.check_pad_probed(&probe).is_ok()
                {
                    return Some((to, (j, w, edge_cost(parent, j))));
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::{PlannerSettings, TrrtStar};
    use rand::{Rng, SeedableRng};

    /// A slotted plate of the seeded part families (seed 2, part 46), whose
    /// goal one push from the start reaches within the tolerances but not
    /// exactly. (It was the key of part 3, whose push of face 10 rested
    /// with the key's head flush beside the ledge, before the features'
    /// side clearance.)
    fn slotted() -> Space {
        let text = crate::examples::family_task(2, 46, None).unwrap();
        let task = crate::io::task_from_toml(&text, "key.toml").unwrap();
        TrrtStar::new(task, PlannerSettings::default())
            .unwrap()
            .space
    }

    #[test]
    fn a_push_into_the_tolerances_ends_there_and_holds_all_along() {
        let s = slotted();
        let goal = s.goal.pose;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let (mut exact, mut within) = (0, 0);
        for _ in 0..400 {
            // Poses a push of some pusher's cone back from near the goal.
            let j = s.usable[rng.gen_range(0..s.usable.len())];
            let near = Pose::new(
                goal.x + rng.gen_range(-0.4..0.4),
                goal.z + rng.gen_range(-0.4..0.4),
                goal.theta + rng.gen_range(-0.006..0.006),
            );
            let cone = s.validator.cone(s.pusher(j), near);
            let g = cone.generators();
            let mut v = [0.0; 3];
            for gi in g {
                let l: f64 = rng.gen_range(0.0..1.0);
                for k in 0..3 {
                    v[k] -= l * gi[k];
                }
            }
            let len = rng.gen_range(0.5..15.0) / s.metric.twist_norm(Twist::from_array(v));
            let from = near.step(Twist::from_array(v).scale(len));
            if !s.validator.state_valid(from) {
                continue;
            }
            let Some((to, (jj, w, _))) = s.connect_goal(from, None) else {
                continue;
            };
            assert!(s.goal.reached(to), "{to:?}");
            let end = from.step(w);
            assert!(s.metric.distance(end, to) < 1e-9, "{end:?} {to:?}");
            s.validator.check_motion(from, w, s.pusher(jj)).unwrap();
            if s.connect_goal_pose(from, None).is_some() {
                exact += 1;
            } else {
                within += 1;
            }
        }
        // Not vacuous: both kinds are found.
        assert!(exact > 10 && within > 10, "exact {exact}, within {within}");
    }

    /// How far `q` lies from the goal, as a fraction of the tolerances.
    fn tolerance_fraction(s: &Space, q: Pose) -> f64 {
        let (dp, dt) = s.goal.offset(q);
        (dp / s.goal.position_tolerance).max(dt / s.goal.angle_tolerance)
    }

    /// Regression: the push into the tolerances ended where the spread's
    /// deepest offset lay, most often on its ring at 90 % of the
    /// tolerances, so a plan's own error left little of them for what
    /// execution adds (MuJoCo's finals 0.50–0.76 mm and 0.5° where the
    /// tolerances are 0.5 mm and 0.5°).
    #[test]
    fn a_push_into_the_tolerances_ends_near_the_goal_s_centre() {
        let s = slotted();
        let goal = s.goal.pose;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut fractions = Vec::new();
        for _ in 0..400 {
            let j = s.usable[rng.gen_range(0..s.usable.len())];
            let cone = s.validator.cone(s.pusher(j), goal);
            let mut v = [0.0; 3];
            for gi in cone.generators() {
                let l: f64 = rng.gen_range(0.0..1.0);
                for k in 0..3 {
                    v[k] -= l * gi[k];
                }
            }
            let len = rng.gen_range(0.5..15.0) / s.metric.twist_norm(Twist::from_array(v));
            let from = goal.step(Twist::from_array(v).scale(len));
            if !s.validator.state_valid(from) || s.connect_goal_pose(from, None).is_some() {
                continue;
            }
            if let Some((to, _)) = s.connect_within_tolerance(from, None) {
                fractions.push(tolerance_fraction(&s, to));
            }
        }
        assert!(fractions.len() > 10, "{} pushes", fractions.len());
        fractions.sort_by(f64::total_cmp);
        let median = fractions[fractions.len() / 2];
        assert!(median < 0.5, "median {median} of {fractions:?}");
    }

    proptest::proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The square-root-free test agrees with the distance to the cone
        /// (away from a hair's breadth of the slack).
        #[test]
        fn the_coulomb_cone_test_is_the_distance_to_the_cone(
            j in 0usize..14, dx in -20.0..20.0f64, dz in -20.0..20.0f64, slack in 0.0..3.0f64)
        {
            let s = slotted();
            let p = s.pusher(j % s.task.pushers.len());
            let (n, t, mu) = (p.normal(), p.tangent(), p.friction());
            let rays = [
                [-(n[0] + mu * t[0]), -(n[1] + mu * t[1])],
                [-(n[0] - mu * t[0]), -(n[1] - mu * t[1])],
            ];
            let dist = super::super::space::distance_to_cone([dx, dz], rays);
            proptest::prop_assume!((dist - slack).abs() > 1e-9);
            proptest::prop_assert_eq!(coulomb_cone_near(p, [dx, dz], slack), dist <= slack);
        }
    }

    #[test]
    fn the_start_of_the_slotted_plate_reaches_its_goal_in_one_push_within_the_tolerances() {
        let s = slotted();
        let start = s.task.start;
        assert!(s.connect_goal_pose(start, None).is_none());
        let (to, (j, w, _)) = s.connect_goal(start, None).expect("one push");
        assert!(s.goal.reached(to) && to != s.goal.pose);
        s.validator.check_motion(start, w, s.pusher(j)).unwrap();
    }
}
