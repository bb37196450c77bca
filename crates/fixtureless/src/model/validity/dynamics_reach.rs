//! How far a straight push keeps eq. (7), in closed form, and the gravity
//! directions eq. (7) is checked at.
//!
//! Along `q(t) = q · exp(t d)` the pads turn about the twist's centre `c₀`
//! by `φ = t ω` ([`super::cone_reach`]): `H(p(φ)) d` is affine in
//! `(cos φ, sin φ)`, and eq. (7)'s normaliser `sqrt(|u|² + (r c ω)²)` is
//! constant (the pads' speed over the object, `|u| = |ω| |p − c₀|`, is).
//! Gravity in O is constant with the pusher's normal up, and
//! `(sin θ, −cos θ)` with `θ = θ₀ + φ` with the gripper upright: affine in
//! `(cos φ, sin φ)` as well, and so is its moment `c × ĝ`, and so is every
//! direction within the orientation error (a fixed turn or scaling of
//! `ĝ`). Eq. (7)'s pusher wrench `2 μ_c N · H(p) d / |·| − m g (ĝ, c × ĝ)`
//! is therefore, for each parameter set and gravity direction, affine in
//! `(cos φ, sin φ)`, and each facet of `W` is left where `a + R cos(φ − β)`
//! first turns negative, as for the robust cone.
//!
//! The long-push search uses this as the upper end of its search for the
//! longest push under box cones and sampled dynamics
//! (`planner/long_pushes/fan.rs`); the exact validator, which checks
//! eq. (7) at points, still decides.

use super::cone_reach::facet_exit;
use super::pad_path::{PadPath, TURN_EPS};
use super::push_model::{GravityOrientation, PushModel};
use super::MotionValidator;
use crate::contact::Pusher;
use crate::dynamics::{
    gravity_balancing_direction, stable_push_check, surely_stable, upright_gravity_direction,
    PhysicalParameters,
};
use crate::polycone::dot3;
use crate::se2::{Pose, Twist};
use std::f64::consts::PI;

/// The gravity directions (in O) at which eq. (7) is checked: the nominal
/// one, or, within an orientation error, three that span the arc of
/// directions around it.
pub(super) struct GravityDirections {
    dirs: [[f64; 2]; 3],
    len: usize,
}

impl GravityDirections {
    /// The directions, in the order they are checked.
    pub(super) fn as_slice(&self) -> &[[f64; 2]] {
        &self.dirs[..self.len]
    }
}

impl MotionValidator {
    /// The gravity directions of eq. (7) at fraction `s` of the motion
    /// `from · exp(s v)` under `gravity`, turned by `tilt` (rad, about
    /// `+Y`, the paper's sense). With an orientation error `d`, gravity
    /// anywhere on the arc of directions within `d` of `ĝ`: the arc lies in
    /// the triangle of its ends and the meeting point of its end tangents,
    /// `ĝ / cos d`; eq. (7)'s pusher wrench is affine in the gravity vector
    /// and `W` is convex, so the push holds over the arc if it holds at the
    /// three corners (sound; docs/design.md §4).
    pub(super) fn gravity_directions(
        &self,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        gravity: GravityOrientation,
        tilt: f64,
    ) -> GravityDirections {
        let g = match gravity {
            GravityOrientation::Balancing => gravity_balancing_direction(pusher),
            GravityOrientation::Upright => upright_gravity_direction(from.theta + s * v.omega),
        };
        // R(tilt) = [[cos, sin], [−sin, cos]]; exactly `g` at zero tilt.
        let g = if tilt == 0.0 {
            g
        } else {
            let (sn, cs) = tilt.sin_cos();
            [cs * g[0] + sn * g[1], -sn * g[0] + cs * g[1]]
        };
        let d = self.orientation_error;
        if d == 0.0 {
            return GravityDirections {
                dirs: [g; 3],
                len: 1,
            };
        }
        let turn = |a: f64| {
            let (sn, cs) = a.sin_cos();
            [cs * g[0] - sn * g[1], sn * g[0] + cs * g[1]]
        };
        GravityDirections {
            dirs: [turn(d), turn(-d), [g[0] / d.cos(), g[1] / d.cos()]],
            len: 3,
        }
    }

    /// Whether eq. (7) surely holds at fraction `s` of the motion for every
    /// set of `params` and gravity direction ([`surely_stable`]); `false`
    /// decides nothing.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn surely_stable_on(
        &self,
        path: &PadPath,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        params: &[PhysicalParameters],
        gravity: GravityOrientation,
    ) -> bool {
        let pad = path.at(s);
        self.gravity_directions(from, v, s, pusher, gravity, 0.0)
            .as_slice()
            .iter()
            .all(|&g| surely_stable(pusher, self.fingers, pad, self.center_of_mass, g, params, v))
    }

    /// The supremum of the lengths `t ≥ 0` for which eq. (7) holds all
    /// along the straight push `q · exp(τ d)`, `τ ∈ [0, t]` (or, when
    /// `backward`, the push that ends at `q` along `d`), for every set of
    /// `params` and every gravity direction checked (see the module docs):
    /// `0` when it fails at `q`, `INFINITY` when it never does. `None` when
    /// the closed form does not apply (a flat wrench cone).
    pub fn dynamics_reach(
        &self,
        q: Pose,
        d: Twist,
        pusher: &Pusher,
        params: &[PhysicalParameters],
        gravity: GravityOrientation,
        backward: bool,
    ) -> Option<f64> {
        let constraints = pusher.scaled_constraints();
        if constraints.iter().any(|c| c.equality) {
            return None;
        }
        let path = PadPath::new(q, d);
        // Every (parameter set, gravity direction)'s scaled pusher wrench at
        // path parameter `s`, in a fixed order.
        let wrenches = |s: f64, out: &mut Vec<[f64; 3]>| {
            out.clear();
            let pad = path.at(s);
            for &g in self
                .gravity_directions(q, d, s, pusher, gravity, 0.0)
                .as_slice()
            {
                for &p in params {
                    let check =
                        stable_push_check(pusher, self.fingers, pad, self.center_of_mass, g, p, d);
                    out.push(pusher.scale_wrench(check.pusher_wrench));
                }
            }
        };
        let mut w0 = Vec::new();
        wrenches(0.0, &mut w0);
        let inside = |w: &[[f64; 3]]| {
            constraints
                .iter()
                .all(|c| w.iter().all(|&w| dot3(c.normal, w) >= 0.0))
        };
        if !inside(&w0) {
            return Some(0.0);
        }
        let turning = path.turn.is_some() && d.omega.abs() >= TURN_EPS;
        if !turning {
            // A translation: the pad, gravity and so the wrenches are
            // constant.
            return Some(f64::INFINITY);
        }
        // Eq. (7)'s normaliser is constant along the push only in exact
        // arithmetic; the wrench at φ = π/2 and π comes from the same
        // arithmetic as the check's, so the three values fix the affine
        // form the check sees, up to rounding.
        let (mut w_half, mut w_pi) = (Vec::new(), Vec::new());
        wrenches(0.5 * PI / d.omega, &mut w_half);
        wrenches(PI / d.omega, &mut w_pi);
        let sgn = d.omega.signum() * if backward { -1.0 } else { 1.0 };
        let mut reach = f64::INFINITY;
        for con in constraints {
            for k in 0..w0.len() {
                let f = |w: &[[f64; 3]]| dot3(con.normal, w[k]);
                match facet_exit(f(&w0), f(&w_half), f(&w_pi), sgn) {
                    Some(exit) if exit.is_nan() || exit == 0.0 => return Some(0.0),
                    Some(exit) => reach = reach.min(exit / d.omega.abs()),
                    None => {}
                }
            }
        }
        Some(reach)
    }

    /// The closed-form reach of `model` along `d` from `q` (or into `q`,
    /// when `backward`): [`MotionValidator::cone_reach`] for robust cones,
    /// [`MotionValidator::dynamics_reach`] at the parameters (gripper
    /// upright) or the box's corners (pusher normal up).
    pub fn model_reach(
        &self,
        q: Pose,
        d: Twist,
        pusher: &Pusher,
        model: PushModel,
        backward: bool,
    ) -> Option<f64> {
        match model {
            PushModel::RobustCone => self.cone_reach(q, d, pusher, backward),
            PushModel::StablePush(p) => {
                self.dynamics_reach(q, d, pusher, &[p], GravityOrientation::Upright, backward)
            }
            PushModel::BoxCones(b) => self.dynamics_reach(
                q,
                d,
                pusher,
                &b.corners(),
                GravityOrientation::Balancing,
                backward,
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::dynamics::ParameterBox;
    use crate::examples::EXAMPLES;
    use crate::model::{MotionFault, MotionValidator, PushModel};
    use crate::se2::{Pose, Twist};
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The closed-form reach of eq. (7) agrees with the exact check at
        /// its points: a push a little shorter holds, a little longer
        /// slips; forwards and backwards, under box cones (pusher normal
        /// up) and sampled dynamics (gripper upright), on the three
        /// examples' pushers.
        #[test]
        fn dynamics_reach_agrees_with_the_exact_check(
            example in 0usize..3, which in 0usize..8,
            x in -15.0..15.0f64, z in -3.0..3.0f64, th in -0.5..0.5f64,
            d in prop::array::uniform3(-1.0..1.0f64), backward: bool,
            sampled: bool, mass in 0.05..0.3f64, force in 5.0..30.0f64,
            friction in 0.3..1.0f64)
        {
            let task = EXAMPLES[example].task().unwrap();
            let val = MotionValidator::new(&task);
            let p = &task.pushers[which % task.pushers.len()];
            let q = Pose::new(x, z, th);
            prop_assume!(val.state_valid(q));
            let d = Twist::from_array(d);
            let n = val.metric.twist_norm(d);
            prop_assume!(n > 1e-3);
            let d = d.scale(1.0 / n);
            let model = if sampled {
                PushModel::StablePush(crate::dynamics::PhysicalParameters {
                    mass,
                    grasp_force: force,
                    finger_friction: friction,
                })
            } else {
                PushModel::BoxCones(ParameterBox {
                    mass: [mass, 1.5 * mass],
                    grasp_force: [force, 1.2 * force],
                    finger_friction: [friction, 1.1 * friction],
                })
            };
            let reach = val.model_reach(q, d, p, model, backward).expect("inequality cones");
            let holds = |t: f64| {
                let w = d.scale(t);
                let from = if backward { q.step(w.scale(-1.0)) } else { q };
                val.check_push(from, w, p, model)
            };
            let slips = |t: f64| matches!(holds(t), Err(MotionFault::Slips { .. }));
            if reach.is_finite() {
                if reach > 1e-6 {
                    prop_assert!(!slips(reach * (1.0 - 1e-6)), "short of {reach}");
                }
                prop_assert!(slips(reach * (1.0 + 1e-3) + 1e-6), "beyond {reach}");
            } else {
                prop_assert!(!slips(1e3));
            }
        }
    }
}
