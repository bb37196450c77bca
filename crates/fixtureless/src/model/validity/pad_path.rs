//! The pads' centre along a constant-twist motion.

use crate::se2::{Pose, Twist};
use std::f64::consts::PI;

/// The pads' centre in O along `q(s) = from · exp(s v)`: a turn about the
/// twist's instantaneous centre, or a straight line for a translation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PadPath {
    pub start: [f64; 2],
    /// `Some((c₀, ω))` for a turn, `None` for a translation.
    pub turn: Option<([f64; 2], f64)>,
    v: [f64; 2],
}

/// Below this |ω| (rad) a motion is treated as a translation.
pub const TURN_EPS: f64 = 1e-9;

impl PadPath {
    pub fn new(from: Pose, v: Twist) -> Self {
        Self::from_pad(from.finger_center(), v)
    }

    /// The path from the pads at `start` (`from.finger_center()`).
    pub fn from_pad(start: [f64; 2], v: Twist) -> Self {
        let turn =
            (v.omega.abs() >= TURN_EPS).then(|| ([v.vz / v.omega, -v.vx / v.omega], v.omega));
        PadPath {
            start,
            turn,
            v: [v.vx, v.vz],
        }
    }

    /// `p(s) = c₀ + R(−sω)(p_a − c₀)`, or `p_a − s (v_x, v_z)`; exactly
    /// `p_a` at `s = 0`, so that a clearance known at the start is the
    /// clearance of the path's start ([`prove_clearance_from`]).
    #[inline]
    pub fn at(&self, s: f64) -> [f64; 2] {
        if s == 0.0 {
            return self.start;
        }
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

/// If angle `phi` (mod 2π) lies strictly inside the interval swept by
/// `φ = s ω`, `s ∈ (0, 1)`, returns that `s`.
pub(crate) fn fraction_in_interval(phi: f64, omega: f64) -> Option<f64> {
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

/// Bisection depth limit of a clearance proof.
const MAX_DEPTH: u32 = 48;
/// Clearance evaluations of one proof before it gives up: a motion whose
/// pad runs along the boundary within the tolerance over a stretch cannot
/// be proved by bisection, and is not certified.
const MAX_PAD_EVALUATIONS: u32 = 65_536;

/// Why a clearance could not be proved non-negative along a motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Unproved {
    /// Below `−GEOMETRY_TOLERANCE` at fraction `s`.
    Below { s: f64, clearance: f64 },
    /// The evaluation budget ran out near `s`.
    Stalled { s: f64 },
}

/// Proves `clearance(s) ≥ −GEOMETRY_TOLERANCE` for every `s ∈ [0, 1]`,
/// for a `clearance` that changes at most `speed` per unit of `s` (the pad
/// moves at constant speed `|u|` along a constant twist, so a clearance
/// 1-Lipschitz in the pad position has `speed = |u|`): between two
/// evaluated points it cannot dip below `½(c₀ + c₁ − speed · Δs)`; bisect
/// where that bound is not enough.
pub(crate) fn prove_clearance(speed: f64, at: impl Fn(f64) -> f64) -> Result<(), Unproved> {
    prove_clearance_from(speed, at(0.0), at)
}

/// [`prove_clearance`] with the clearance at `s = 0` known: `c_start` must
/// be `at(0.0)` (forwards from a pose whose clearance was computed once,
/// every push of a bisection starts there).
pub(crate) fn prove_clearance_from(
    speed: f64,
    c_start: f64,
    at: impl Fn(f64) -> f64,
) -> Result<(), Unproved> {
    use crate::model::task::GEOMETRY_TOLERANCE;
    let c_end = at(1.0);
    for (s, c) in [(0.0, c_start), (1.0, c_end)] {
        if c < -GEOMETRY_TOLERANCE {
            return Err(Unproved::Below { s, clearance: c });
        }
    }
    let mut stack: Vec<(f64, f64, f64, f64, u32)> = vec![(0.0, c_start, 1.0, c_end, 0)];
    let mut evaluations = 0;
    while let Some((s0, c0, s1, c1, depth)) = stack.pop() {
        if 0.5 * (c0 + c1 - speed * (s1 - s0)) >= -GEOMETRY_TOLERANCE || depth >= MAX_DEPTH {
            continue;
        }
        let sm = 0.5 * (s0 + s1);
        evaluations += 1;
        if evaluations > MAX_PAD_EVALUATIONS {
            return Err(Unproved::Stalled { s: sm });
        }
        let cm = at(sm);
        if cm < -GEOMETRY_TOLERANCE {
            return Err(Unproved::Below {
                s: sm,
                clearance: cm,
            });
        }
        stack.push((sm, cm, s1, c1, depth + 1));
        stack.push((s0, c0, sm, cm, depth + 1));
    }
    Ok(())
}

impl PadPath {
    /// The pads' speed over the object, `|u|` (constant along the path).
    pub fn speed(&self, v: Twist) -> f64 {
        let u = crate::contact::FingerLimitSurface::pad_velocity(self.start, v);
        (u[0] * u[0] + u[1] * u[1]).sqrt()
    }
}
