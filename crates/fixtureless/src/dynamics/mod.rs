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

impl PhysicalParameters {
    /// Why these parameters are outside the domain of [`crate::limits`]
    /// (mass, grasp force, finger friction), if they are: the same ranges a
    /// task file's values must keep, so a plan file's recorded parameters
    /// are held to them too.
    pub fn domain_fault(&self) -> Option<String> {
        use crate::limits::{show, within, FRICTION, GRASP_FORCE, MASS};
        let out = |what: &str, v: f64, (lo, hi): (f64, f64), unit: &str| {
            (!within(v, (lo, hi))).then(|| {
                format!(
                    "{what} {}{unit} is outside [{}, {}]{unit}",
                    show(v),
                    show(lo),
                    show(hi)
                )
            })
        };
        out("mass", self.mass, MASS, " kg")
            .or_else(|| out("grasp force", self.grasp_force, GRASP_FORCE, " N"))
            .or_else(|| out("finger friction", self.finger_friction, FRICTION, ""))
    }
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

    /// Why this box is not a box of valid parameters, if it is not: a bound
    /// outside the domain of [`crate::limits`] (the task file's ranges), or
    /// a low end above the high end. A recorded box is checked with this
    /// before any push is checked against its corners, whose arithmetic is
    /// only trusted inside the domain (`[15, 1e308]` N overflows eq. (7)).
    pub fn domain_fault(&self) -> Option<String> {
        let [lo, hi] = self.corners_low_high();
        lo.domain_fault().or_else(|| hi.domain_fault()).or_else(|| {
            let ranges = [
                ("mass", self.mass),
                ("grasp force", self.grasp_force),
                ("finger friction", self.finger_friction),
            ];
            ranges
                .into_iter()
                .find(|(_, [l, h])| l > h)
                .map(|(what, [l, h])| {
                    format!("the {what} range [{l}, {h}] has its low end above its high end")
                })
        })
    }

    /// The low and the high end of every range, as parameter sets.
    fn corners_low_high(&self) -> [PhysicalParameters; 2] {
        let p = |i: usize| PhysicalParameters {
            mass: self.mass[i],
            grasp_force: self.grasp_force[i],
            finger_friction: self.finger_friction[i],
        };
        [p(0), p(1)]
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

/// Eq. (7)'s parameter-free parts at pad position `finger_center`: `H(p) v`,
/// its normaliser `sqrt(|u|² + (r c ω)²)` and the moment `c × ĝ` of the
/// gravity direction, which [`pusher_wrench`] scales per parameter set.
fn parameter_free(
    fingers: FingerLimitSurface,
    finger_center: [f64; 2],
    com: [f64; 2],
    gravity_dir: [f64; 2],
    v: Twist,
) -> ([f64; 3], f64, f64) {
    let h = fingers.h(finger_center, v);
    let norm = fingers.friction_normaliser(finger_center, v);
    let gm = com[1] * gravity_dir[0] - com[0] * gravity_dir[1];
    (h, norm, gm)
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
    let (h, norm, gm) = parameter_free(fingers, finger_center, com, gravity_dir, v);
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
/// least of all). A NaN margin (arithmetic outside the domain of
/// [`crate::limits`]) is returned as NaN, which fails every check.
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
    let (h, norm, gm) = parameter_free(fingers, finger_center, com, gravity_dir, v);
    let mut least = f64::INFINITY;
    for &p in params {
        let m = pusher.wrench_margin(pusher_wrench(h, norm, gravity_dir, gm, p));
        // `f64::min` would drop a NaN margin (arithmetic out of its domain)
        // and call the push stable: a NaN is returned as it is, and fails
        // every check (`!(margin >= -tol)`).
        if m.is_nan() {
            return f64::NAN;
        }
        least = least.min(m);
        if least < stop_below {
            break;
        }
    }
    least
}

/// Whether eq. (7) surely holds for every set of `params` (the arguments of
/// [`least_stable_push_margin`]): every facet value of every set's scaled
/// pusher wrench is non-negative, so every margin is (up to rounding far
/// below the membership tolerance). `false` decides nothing: the margin
/// must then be computed (a facet below zero, a flat cone, a wrench that is
/// not finite). Skips the margin's normalisation, a square root and a
/// division per set, where most checks along a push end.
pub fn surely_stable(
    pusher: &Pusher,
    fingers: FingerLimitSurface,
    finger_center: [f64; 2],
    com: [f64; 2],
    gravity_dir: [f64; 2],
    params: &[PhysicalParameters],
    v: Twist,
) -> bool {
    let constraints = pusher.scaled_constraints();
    if constraints.iter().any(|c| c.equality) {
        return false;
    }
    let (h, norm, gm) = parameter_free(fingers, finger_center, com, gravity_dir, v);
    params.iter().all(|&p| {
        let w = pusher.scale_wrench(pusher_wrench(h, norm, gravity_dir, gm, p));
        w.iter().all(|x| x.is_finite())
            && constraints
                .iter()
                .all(|c| crate::polycone::dot3(c.normal, w) >= 0.0)
    })
}

#[cfg(test)]
mod tests;
