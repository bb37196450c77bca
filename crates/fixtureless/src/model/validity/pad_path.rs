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
    pub fn at(&self, s: f64) -> [f64; 2] {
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
