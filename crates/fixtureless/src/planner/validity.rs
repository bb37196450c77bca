//! State validity and motion validation (OMPL's `StateValidityChecker` and
//! `MotionValidator`): the grasp is maintained and a constant-twist motion
//! stays inside one pusher's robust motion cone all along.
//!
//! Both checks are exact up to tolerance, not sampled at a resolution, so the
//! planner and `verify` can never disagree because of a step size:
//!
//! - **Cone.** Along `q(s) = q_a · exp(s v)`, `s ∈ [0, 1]`, the pads' centre
//!   in O turns about the twist's instantaneous centre `c₀ = (v_z, −v_x)/ω`:
//!   `p(s) = c₀ + R(−sω) d_a`, `d_a = p_a − c₀`. With `d = p − c₀` the
//!   required wrench is `H(p) v = ω (d_z, −d_x, (r c)² + |d|² + c₀ · d)`,
//!   affine in `(cos sω, sin sω)`. Each facet inequality of `W` is therefore
//!   `a + b cos φ + c sin φ ≥ 0` on `φ ∈ [0, ω]`, whose minimum is at an end
//!   or at `φ = atan2(c, b) + π`; the margin is evaluated there directly.
//!   For a pure translation `H(p) v` is constant.
//! - **Pad.** The pad's clearance (signed distance of its centre to the
//!   boundary minus its radius) is 1-Lipschitz in the centre, which moves at
//!   constant speed `|u|`; intervals are bisected until the Lipschitz bound
//!   proves the clearance non-negative or a sample shows it negative.

use crate::cone::MotionCone;
use crate::contact::{FingerLimitSurface, Pusher};
use crate::dynamics::{
    gravity_balancing_direction, stable_push_check, upright_gravity_direction, PhysicalParameters,
};
use crate::se2::{Pose, Twist};
use crate::task::{Task, GEOMETRY_TOLERANCE};
use std::f64::consts::PI;
use std::fmt;

/// Why a motion is invalid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionFault {
    /// The twist leaves the pusher's robust motion cone at fraction `s` of
    /// the motion, with the given (negative) margin.
    OutsideCone {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Cone margin there (negative).
        margin: f64,
    },
    /// The pusher slips at fraction `s`: the eq. (7) wrench leaves its
    /// friction cone (margin negative).
    Slips {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Eq. (7) margin there (negative).
        margin: f64,
    },
    /// The pad leaves the object at fraction `s`, by `-clearance` mm.
    PadOff {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Pad clearance there, mm (negative).
        clearance: f64,
    },
}

impl fmt::Display for MotionFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotionFault::OutsideCone { s, margin } => write!(
                f,
                "the twist leaves the pusher's robust motion cone at {:.1}% of the step (margin {margin:.3e})",
                100.0 * s
            ),
            MotionFault::Slips { s, margin } => write!(
                f,
                "the pusher slips at {:.1}% of the step: the eq. (7) wrench leaves its friction cone (margin {margin:.3e})",
                100.0 * s
            ),
            MotionFault::PadOff { s, clearance } => write!(
                f,
                "the finger pad leaves the object at {:.1}% of the step (by {:.4} mm)",
                100.0 * s,
                -clearance
            ),
        }
    }
}

/// The pads' centre in O along `q(s) = from · exp(s v)`: a turn about the
/// twist's instantaneous centre, or a straight line for a translation.
#[derive(Debug, Clone, Copy)]
struct PadPath {
    start: [f64; 2],
    /// `Some((c₀, ω))` for a turn, `None` for a translation.
    turn: Option<([f64; 2], f64)>,
    v: [f64; 2],
}

/// Below this |ω| (rad) a motion is treated as a translation.
const TURN_EPS: f64 = 1e-9;

impl PadPath {
    fn new(from: Pose, v: Twist) -> Self {
        let turn =
            (v.omega.abs() >= TURN_EPS).then(|| ([v.vz / v.omega, -v.vx / v.omega], v.omega));
        PadPath {
            start: from.finger_center(),
            turn,
            v: [v.vx, v.vz],
        }
    }

    /// `p(s) = c₀ + R(−sω)(p_a − c₀)`, or `p_a − s (v_x, v_z)`.
    #[inline]
    fn at(&self, s: f64) -> [f64; 2] {
        match self.turn {
            None => [self.start[0] - s * self.v[0], self.start[1] - s * self.v[1]],
            Some((c0, w)) => {
                let (sn, cs) = (s * w).sin_cos();
                let d = [self.start[0] - c0[0], self.start[1] - c0[1]];
                // R(−φ) = [[cos φ, −sin φ], [sin φ, cos φ]].
                [c0[0] + cs * d[0] - sn * d[1], c0[1] + sn * d[0] + cs * d[1]]
            }
        }
    }
}

/// Which way gravity points in the object frame during a push.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GravityOrientation {
    /// The pusher's normal points straight up (robust plans): `ĝ = −n`.
    Balancing,
    /// The gripper stays upright (prior planners): `ĝ = R(θ)ᵀ (0, −1)`.
    Upright,
}

/// Spacing (mm, in the task's metric) of the points at which eq. (7) is
/// checked along a motion; eq. (7) is not a cone in twist space, so it is
/// checked at points (both ends included), the same ones in planning,
/// `verify` and `sweep`.
pub const DYNAMICS_RESOLUTION: f64 = 0.25;

/// Checks states and motions of one task.
#[derive(Debug, Clone, Copy)]
pub struct MotionValidator<'a> {
    task: &'a Task,
    fingers: FingerLimitSurface,
    /// Margin (the pusher's normalised wrench margin) a twist must keep
    /// inside the cone all along a motion; 0 for plain membership.
    cone_margin: f64,
}

/// Relative tolerance of cone checks along motions.
const CONE_TOLERANCE: f64 = crate::cone::MEMBERSHIP_TOLERANCE;
/// Bisection depth limit of the pad check.
const MAX_DEPTH: u32 = 48;

impl<'a> MotionValidator<'a> {
    /// A validator for `task`.
    pub fn new(task: &'a Task) -> Self {
        MotionValidator {
            task,
            fingers: task.limit_surface(),
            cone_margin: 0.0,
        }
    }

    /// The same validator demanding that twists keep `margin` inside the
    /// cones (a safety margin against model error: the planner's
    /// `cone_margin`); `verify` uses plain membership.
    pub fn with_cone_margin(mut self, margin: f64) -> Self {
        self.cone_margin = margin;
        self
    }

    /// The task.
    pub fn task(&self) -> &'a Task {
        self.task
    }

    /// Pad clearance (mm) at configuration `q`.
    #[inline]
    pub fn clearance(&self, q: Pose) -> f64 {
        self.task
            .object
            .polygon
            .disk_clearance(q.finger_center(), self.task.fingers.radius)
    }

    /// Whether the grasp is maintained at `q`: the whole pad on the object.
    #[inline]
    pub fn state_valid(&self, q: Pose) -> bool {
        self.clearance(q) >= -GEOMETRY_TOLERANCE
    }

    /// The robust motion cone of `pusher` at `q`.
    #[inline]
    pub fn cone(&self, pusher: &'a Pusher, q: Pose) -> MotionCone<'a> {
        MotionCone::new(pusher, self.fingers, q.finger_center())
    }

    /// The whole motion `q(s) = from · exp(s v)`: inside the cone of
    /// `pusher` and with the pad on the object for all `s ∈ [0, 1]`.
    pub fn check_motion(
        &self,
        from: Pose,
        v: Twist,
        pusher: &'a Pusher,
    ) -> Result<(), MotionFault> {
        self.check_cone(from, v, pusher)?;
        self.check_pad(from, v)
    }

    /// Cone membership all along the motion (exact, see the module docs).
    pub fn check_cone(&self, from: Pose, v: Twist, pusher: &'a Pusher) -> Result<(), MotionFault> {
        let path = PadPath::new(from, v);
        let at = |s: f64| -> Result<(), MotionFault> {
            let margin = pusher.wrench_margin(self.fingers.h(path.at(s), v));
            if margin >= self.cone_margin - CONE_TOLERANCE {
                Ok(())
            } else {
                Err(MotionFault::OutsideCone { s, margin })
            }
        };
        at(0.0)?;
        at(1.0)?;
        let Some((c0, w)) = path.turn else {
            return Ok(()); // H(p) v is constant along a translation.
        };
        let p = path.start;
        let e1 = [p[0] - c0[0], p[1] - c0[1]];
        let e2 = [-e1[1], e1[0]];
        let k = pusher.moment_scale();
        let b_vec = [e1[1], -e1[0], (c0[0] * e1[0] + c0[1] * e1[1]) / k];
        let c_vec = [e2[1], -e2[0], (c0[0] * e2[0] + c0[1] * e2[1]) / k];
        let dot = |n: [f64; 3], x: [f64; 3]| n[0] * x[0] + n[1] * x[1] + n[2] * x[2];
        for con in pusher.scaled_constraints() {
            let b = w * dot(con.normal, b_vec);
            let c = w * dot(con.normal, c_vec);
            let phi0 = c.atan2(b); // maximum of b cos φ + c sin φ
            let candidates: &[f64] = if con.equality {
                &[phi0, phi0 + PI]
            } else {
                &[phi0 + PI]
            };
            for &phi in candidates {
                if let Some(s) = fraction_in_interval(phi, w) {
                    at(s)?;
                }
            }
        }
        Ok(())
    }

    /// The points `s ∈ [0, 1]` at which eq. (7) is checked along `v`.
    pub fn dynamics_points(&self, v: Twist) -> impl Iterator<Item = f64> {
        let len = self.task.metric().twist_norm(v);
        let n = ((len / DYNAMICS_RESOLUTION).ceil() as usize).clamp(1, 100_000);
        (0..=n).map(move |k| k as f64 / n as f64)
    }

    /// Eq. (7) at fraction `s` of the motion: the margin of the pusher
    /// wrench that balances the finger friction and gravity.
    pub fn push_margin_at(
        &self,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        params: PhysicalParameters,
        gravity: GravityOrientation,
    ) -> f64 {
        let path = PadPath::new(from, v);
        self.push_margin_on(&path, from, v, s, pusher, params, gravity)
    }

    #[allow(clippy::too_many_arguments)]
    fn push_margin_on(
        &self,
        path: &PadPath,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        params: PhysicalParameters,
        gravity: GravityOrientation,
    ) -> f64 {
        let g = match gravity {
            GravityOrientation::Balancing => gravity_balancing_direction(pusher),
            GravityOrientation::Upright => upright_gravity_direction(from.theta + s * v.omega),
        };
        stable_push_check(
            pusher,
            self.fingers,
            path.at(s),
            self.task.object.center_of_mass,
            g,
            params,
            v,
        )
        .margin
    }

    /// Eq. (7) along the whole motion, at [`MotionValidator::dynamics_points`]:
    /// the pusher sticks for the given parameters and orientation.
    pub fn check_stable_push(
        &self,
        from: Pose,
        v: Twist,
        pusher: &Pusher,
        params: PhysicalParameters,
        gravity: GravityOrientation,
    ) -> Result<(), MotionFault> {
        let path = PadPath::new(from, v);
        // Ends first: most candidates fail there.
        for s in [0.0, 1.0].into_iter().chain(self.dynamics_points(v)) {
            let margin = self.push_margin_on(&path, from, v, s, pusher, params, gravity);
            if margin < -CONE_TOLERANCE {
                return Err(MotionFault::Slips { s, margin });
            }
        }
        Ok(())
    }

    /// Pad fit all along the motion (Lipschitz bisection).
    pub fn check_pad(&self, from: Pose, v: Twist) -> Result<(), MotionFault> {
        let path = PadPath::new(from, v);
        let polygon = &self.task.object.polygon;
        let r = self.task.fingers.radius;
        let clearance = |s: f64| polygon.disk_clearance(path.at(s), r);
        let u = FingerLimitSurface::pad_velocity(path.start, v);
        let speed = (u[0] * u[0] + u[1] * u[1]).sqrt();
        let c_start = clearance(0.0);
        let c_end = clearance(1.0);
        for (s, c) in [(0.0, c_start), (1.0, c_end)] {
            if c < -GEOMETRY_TOLERANCE {
                return Err(MotionFault::PadOff { s, clearance: c });
            }
        }
        let mut stack: Vec<(f64, f64, f64, f64, u32)> = vec![(0.0, c_start, 1.0, c_end, 0)];
        while let Some((s0, c0, s1, c1, depth)) = stack.pop() {
            if 0.5 * (c0 + c1 - speed * (s1 - s0)) >= -GEOMETRY_TOLERANCE || depth >= MAX_DEPTH {
                continue;
            }
            let sm = 0.5 * (s0 + s1);
            let cm = clearance(sm);
            if cm < -GEOMETRY_TOLERANCE {
                return Err(MotionFault::PadOff {
                    s: sm,
                    clearance: cm,
                });
            }
            stack.push((sm, cm, s1, c1, depth + 1));
            stack.push((s0, c0, sm, cm, depth + 1));
        }
        Ok(())
    }
}

/// If angle `phi` (mod 2π) lies strictly inside the interval swept by
/// `φ = s ω`, `s ∈ (0, 1)`, returns that `s`.
fn fraction_in_interval(phi: f64, omega: f64) -> Option<f64> {
    let two_pi = 2.0 * PI;
    // Map phi to the interval's direction.
    let t = if omega > 0.0 {
        phi.rem_euclid(two_pi)
    } else {
        -((-phi).rem_euclid(two_pi))
    };
    let s = t / omega;
    (s > 0.0 && s < 1.0).then_some(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::EXAMPLES;
    use proptest::prelude::*;

    /// Dense sampling, for comparison with the exact checks.
    fn sampled_cone_ok(val: &MotionValidator, from: Pose, v: Twist, p: &Pusher, n: usize) -> bool {
        (0..=n).all(|i| {
            let s = i as f64 / n as f64;
            val.cone(p, from.step(v.scale(s))).margin(v) >= -1e-9
        })
    }

    #[test]
    fn straight_offset_push_is_valid_with_the_left_face() {
        let task = EXAMPLES[0].task().unwrap();
        let val = MotionValidator::new(&task);
        let v = task.start.twist_to(task.goal);
        assert!(val.check_motion(task.start, v, &task.pushers[0]).is_ok());
        // The right face pushes the other way.
        assert!(matches!(
            val.check_motion(task.start, v, &task.pushers[1]),
            Err(MotionFault::OutsideCone { .. })
        ));
    }

    #[test]
    fn pad_dragged_across_the_t_inner_corner_is_caught() {
        let task = EXAMPLES[2].task().unwrap();
        let val = MotionValidator::new(&task);
        let v = task.start.twist_to(task.goal);
        // Both ends fit, the middle does not.
        assert!(val.state_valid(task.start) && val.state_valid(task.goal));
        assert!(matches!(
            val.check_pad(task.start, v),
            Err(MotionFault::PadOff { s, .. }) if s > 0.0 && s < 1.0
        ));
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The exact cone check agrees with dense sampling: it never accepts
        /// a motion that a sample shows leaving the cone, and whenever it
        /// rejects, the fault it names is a real violation.
        #[test]
        fn exact_cone_check_agrees_with_sampling(
            which in 0usize..3, x in -20.0..20.0f64, z in -3.0..3.0f64, th in -0.5..0.5f64,
            lambda in prop::array::uniform4(0.0..1.0f64), size in 0.1..40.0f64)
        {
            // Twists inside the cone at the start, of varied length, so the
            // interesting part is what happens along the motion.
            let task = EXAMPLES[0].task().unwrap();
            let val = MotionValidator::new(&task);
            let p = &task.pushers[which];
            let from = Pose::new(x, z, th);
            let mut a = [0.0; 3];
            for (g, l) in val.cone(p, from).unit_generators().iter().zip(lambda) {
                for k in 0..3 { a[k] += l * g[k]; }
            }
            let v = Twist::from_array(a).scale(size);
            prop_assume!(val.cone(p, from).contains(v));
            match val.check_cone(from, v, p) {
                Ok(()) => prop_assert!(sampled_cone_ok(&val, from, v, p, 2000)),
                Err(MotionFault::OutsideCone { s, margin }) => {
                    prop_assert!(margin < -1e-9);
                    let m = val.cone(p, from.step(v.scale(s))).margin(v);
                    prop_assert!((m - margin).abs() < 1e-12);
                }
                Err(e) => prop_assert!(false, "unexpected {e}"),
            }
        }
    }
}
