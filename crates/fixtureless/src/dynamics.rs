//! The parameter-dependent check of stable prehensile pushing (paper eq. 7,
//! docs/design.md §5), which the prior-work planner and the robustness sweeps run.

use crate::cone::MEMBERSHIP_TOLERANCE;
use crate::contact::{FingerLimitSurface, Pusher};
use crate::polycone::Vec3;
use crate::se2::Twist;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.81;

/// The physical parameters the robust planner never needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalParameters {
    /// Object mass `m`, kg.
    pub mass: f64,
    /// Grasp (normal) force `N` of each finger, newtons.
    pub grasp_force: f64,
    /// Finger friction coefficient `μ_c`.
    pub finger_friction: f64,
}

/// A box of physical parameters a plan must hold over
/// (`[uncertainty]`): every mass, grasp force and finger friction in the
/// ranges, each `[low, high]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParameterBox {
    /// Object mass, kg.
    pub mass: [f64; 2],
    /// Grasp force of each finger, N.
    pub grasp_force: [f64; 2],
    /// Finger friction coefficient.
    pub finger_friction: [f64; 2],
}

impl ParameterBox {
    /// The parameters at which eq. (7) decides the whole box. For a fixed
    /// twist the pusher wrench `w_p = k H(p) v − m g (ĝ, c × ĝ)`, with
    /// `k = 2 μ_c N / |·|`, is affine in `(μ_c N, m)`, and `W` is convex, so
    /// `w_p ∈ W` over the box iff it holds at the four corners of the
    /// rectangle `[μ_lo N_lo, μ_hi N_hi] × [m_lo, m_hi]`.
    pub fn corners(&self) -> [PhysicalParameters; 4] {
        let [m_lo, m_hi] = self.mass;
        let lo = (self.grasp_force[0], self.finger_friction[0]);
        let hi = (self.grasp_force[1], self.finger_friction[1]);
        let p = |(n, mu): (f64, f64), m: f64| PhysicalParameters {
            mass: m,
            grasp_force: n,
            finger_friction: mu,
        };
        [p(lo, m_lo), p(lo, m_hi), p(hi, m_lo), p(hi, m_hi)]
    }

    /// Whether every parameter of `other` is in this box.
    pub fn contains(&self, other: &ParameterBox) -> bool {
        let within = |a: [f64; 2], b: [f64; 2]| a[0] <= b[0] && b[1] <= a[1];
        within(self.mass, other.mass)
            && within(self.grasp_force, other.grasp_force)
            && within(self.finger_friction, other.finger_friction)
    }
}

/// The outcome of the eq. (7) check for one twist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PushCheck {
    /// The pusher wrench `w_p` that balances finger friction and gravity
    /// (N, N·mm, moment about O's origin).
    pub pusher_wrench: Vec3,
    /// Its signed margin in `W` ([`Pusher::wrench_margin`]): positive strictly
    /// inside.
    pub margin: f64,
    /// Whether the pusher sticks: `w_p ∈ W` within the membership tolerance.
    pub stable: bool,
}

/// Gravity direction in O when the pusher's normal points straight up in the
/// world (the gravity-balancing orientation): `ĝ = −n`.
pub fn gravity_balancing_direction(pusher: &Pusher) -> [f64; 2] {
    let n = pusher.normal();
    [-n[0], -n[1]]
}

/// Gravity direction in O with the gripper upright at configuration angle
/// `theta` (gravity along `−z` in G): `ĝ = R(θ)ᵀ (0, −1) = (sin θ, −cos θ)`.
pub fn upright_gravity_direction(theta: f64) -> [f64; 2] {
    let (s, c) = theta.sin_cos();
    [s, -c]
}

/// Eq. (7)'s pusher wrench from its parameter-free parts: `h = H(p) v`,
/// its normaliser `sqrt(|u|² + (r c ω)²)`, the gravity direction `ĝ` and
/// its moment `c × ĝ`, scaled by `2 μ_c N` and `m g`.
fn pusher_wrench(
    h: [f64; 3],
    norm: f64,
    gravity_dir: [f64; 2],
    gm: f64,
    p: PhysicalParameters,
) -> [f64; 3] {
    let k = if norm > 0.0 {
        2.0 * p.finger_friction * p.grasp_force / norm
    } else {
        0.0
    };
    let weight = p.mass * GRAVITY;
    [
        k * h[0] - weight * gravity_dir[0],
        k * h[1] - weight * gravity_dir[1],
        k * h[2] - weight * gm,
    ]
}

/// Eq. (7): is `v` a stable prehensile push for `pusher` with the pads at
/// `finger_center`, centre of mass `com`, unit gravity direction
/// `gravity_dir` (in O) and the given parameters?
///
/// ```text
/// w_p = 2 μ_c N · H(p) v / sqrt(|u|² + (r c ω)²)  −  m g (ĝ, c × ĝ)   ∈ W ?
/// ```
///
/// A zero twist has no sliding friction (the pads may then supply any wrench
/// inside their limit surface); only the gravity term is checked for it.
pub fn stable_push_check(
    pusher: &Pusher,
    fingers: FingerLimitSurface,
    finger_center: [f64; 2],
    com: [f64; 2],
    gravity_dir: [f64; 2],
    params: PhysicalParameters,
    v: Twist,
) -> PushCheck {
    let h = fingers.h(finger_center, v);
    let norm = fingers.friction_normaliser(finger_center, v);
    let gm = com[1] * gravity_dir[0] - com[0] * gravity_dir[1];
    let w = pusher_wrench(h, norm, gravity_dir, gm, params);
    let margin = pusher.wrench_margin(w);
    PushCheck {
        pusher_wrench: w,
        margin,
        stable: margin >= -MEMBERSHIP_TOLERANCE,
    }
}

/// The least eq. (7) margin over several parameter sets (the corners of a
/// box, or one set) for one twist at one pad position: the parameter-free
/// part, `H(p) v / sqrt(|u|² + (r c ω)²)` and the gravity wrench's
/// direction `(ĝ, c × ĝ)`, is computed once, and each set only scales it
/// (`2 μ_c N` and `m g`), the same arithmetic as [`stable_push_check`].
/// The sets are tried in order and the first margin below `stop_below` is
/// returned at once (a check needs no more; `f64::NEG_INFINITY` for the
/// least of all).
#[allow(clippy::too_many_arguments)]
pub fn least_stable_push_margin(
    pusher: &Pusher,
    fingers: FingerLimitSurface,
    finger_center: [f64; 2],
    com: [f64; 2],
    gravity_dir: [f64; 2],
    params: &[PhysicalParameters],
    v: Twist,
    stop_below: f64,
) -> f64 {
    let h = fingers.h(finger_center, v);
    let norm = fingers.friction_normaliser(finger_center, v);
    let gm = com[1] * gravity_dir[0] - com[0] * gravity_dir[1];
    let mut least = f64::INFINITY;
    for &p in params {
        let m = pusher.wrench_margin(pusher_wrench(h, norm, gravity_dir, gm, p));
        least = least.min(m);
        if least < stop_below {
            break;
        }
    }
    least
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cone::MotionCone;
    use proptest::prelude::*;

    fn fingers() -> FingerLimitSurface {
        FingerLimitSurface::new(8.0, 0.6)
    }

    fn pushers() -> Vec<Pusher> {
        vec![
            Pusher::line("left", [-50.0, 12.5], [-50.0, -12.5], 0.2, 30.0).unwrap(),
            Pusher::line("right", [50.0, -12.5], [50.0, 12.5], 0.5, 30.0).unwrap(),
            Pusher::line("bottom", [-50.0, -12.5], [50.0, -12.5], 0.3, 30.0).unwrap(),
            Pusher::line("top", [50.0, 12.5], [-50.0, 12.5], 0.8, 30.0).unwrap(),
        ]
    }

    proptest! {
        #[test]
        fn the_least_margin_is_the_least_of_the_single_checks(
            a in params(), b in params(),
            (vx, vz, w) in (-5.0..5.0f64, -5.0..5.0f64, -0.2..0.2f64),
            (px, pz) in (-20.0..20.0f64, -10.0..10.0f64),
            theta in -3.0..3.0f64,
            j in 0usize..4,
        ) {
            let p = &pushers()[j];
            let v = Twist::new(vx, vz, w);
            let g = upright_gravity_direction(theta);
            let (c, com) = ([px, pz], [1.0, -2.0]);
            let single = |q| stable_push_check(p, fingers(), c, com, g, q, v).margin;
            let least = least_stable_push_margin(p, fingers(), c, com, g, &[a, b], v, f64::NEG_INFINITY);
            prop_assert_eq!(least, single(a).min(single(b)));
            // Stopping early returns the first margin below the threshold.
            let first = least_stable_push_margin(p, fingers(), c, com, g, &[a, b], v, 1e9);
            prop_assert_eq!(first, single(a));
        }
    }

    #[test]
    fn upright_gravity_is_minus_z_at_zero() {
        assert_eq!(upright_gravity_direction(0.0), [0.0, -1.0]);
    }

    #[test]
    fn heavy_object_slips_on_a_side_pusher_when_upright() {
        // Pushing the left face with the gripper upright: gravity pulls along
        // the face, which friction 0.2 cannot hold once the weight dominates.
        let p = &pushers()[0];
        let v = Twist::new(1.0, 0.0, 0.0);
        let light = PhysicalParameters {
            mass: 0.01,
            grasp_force: 20.0,
            finger_friction: 0.8,
        };
        let heavy = PhysicalParameters {
            mass: 5.0,
            grasp_force: 20.0,
            finger_friction: 0.8,
        };
        let g = upright_gravity_direction(0.0);
        assert!(stable_push_check(p, fingers(), [0.0, 0.0], [0.0, 0.0], g, light, v).stable);
        assert!(!stable_push_check(p, fingers(), [0.0, 0.0], [0.0, 0.0], g, heavy, v).stable);
        // Turned to balance gravity, the heavy one sticks too.
        let gb = gravity_balancing_direction(p);
        assert!(stable_push_check(p, fingers(), [0.0, 0.0], [0.0, 0.0], gb, heavy, v).stable);
    }

    fn params() -> impl Strategy<Value = PhysicalParameters> {
        (1e-3..50.0f64, 1e-2..500.0f64, 1e-2..3.0f64).prop_map(|(m, n, mu)| PhysicalParameters {
            mass: m,
            grasp_force: n,
            finger_friction: mu,
        })
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The paper's invariance (§IV-C): for a gravity-balanced pusher, every
        /// twist of the robust motion cone is a stable push for any mass,
        /// grasp force and finger friction.
        #[test]
        fn robust_cone_twists_pass_eq7_for_any_parameters(
            which in 0usize..4, px in -30.0..30.0f64, pz in -4.0..4.0f64,
            lambda in prop::array::uniform4(0.0..1.0f64), prm in params(),
            cx in -20.0..20.0f64, cz in -5.0..5.0f64)
        {
            let ps = pushers();
            let p = &ps[which];
            let com = [cx, cz];
            prop_assert!(p.gravity_balance(com, 1e-9).balanced);
            let cone = MotionCone::new(p, fingers(), [px, pz]);
            let mut v = [0.0; 3];
            for (g, l) in cone.generators().iter().zip(lambda) {
                for k in 0..3 { v[k] += l * g[k]; }
            }
            let v = Twist::from_array(v);
            prop_assume!(v.vx.abs() + v.vz.abs() + v.omega.abs() > 1e-6);
            prop_assert!(cone.contains(v));
            let chk = stable_push_check(p, fingers(), [px, pz], com,
                gravity_balancing_direction(p), prm, v);
            prop_assert!(chk.stable, "margin {}", chk.margin);
        }

        /// And a twist outside the cone fails eq. (7) for some parameters:
        /// when gravity is negligible against the finger friction.
        #[test]
        fn twists_outside_the_cone_fail_eq7_for_some_parameters(
            which in 0usize..4, px in -30.0..30.0f64, pz in -4.0..4.0f64,
            v in prop::array::uniform3(-1.0..1.0f64))
        {
            let ps = pushers();
            let p = &ps[which];
            let cone = MotionCone::new(p, fingers(), [px, pz]);
            let v = Twist::from_array(v);
            prop_assume!(cone.margin(v) < -1e-6);
            let prm = PhysicalParameters { mass: 1e-6, grasp_force: 100.0, finger_friction: 1.0 };
            let chk = stable_push_check(p, fingers(), [px, pz], [0.0, 0.0],
                gravity_balancing_direction(p), prm, v);
            prop_assert!(!chk.stable, "margin {}", chk.margin);
        }
    }
}
