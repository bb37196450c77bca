//! How far a straight push stays in its robust motion cone, in closed form.
//!
//! Along `q(t) = q · exp(t d)` the pads turn about the twist's instantaneous
//! centre `c₀` by `φ = t ω`, and the required wrench `H(p(φ)) d` (moment
//! scaled as the pusher's H-description is) is affine in `(cos φ, sin φ)`:
//! its force part is linear in `p`, and its moment part is linear in `p` and
//! `|p|²`, which along a circle about `c₀` is affine in `(cos φ, sin φ)` too.
//! Each facet's value is therefore `f(φ) = a + b cos φ + c sin φ =
//! a + R cos(φ − φ₀)`, and the push leaves the facet at the first `φ` in
//! the direction of travel where `f` turns negative: with `ψ = |φ|`
//! travelled and `β` the facet's phase in that direction, `f ≥ 0` on
//! `|ψ − β| ≤ γ` (mod 2π), `γ = arccos(−a/R)`, so the exit is at
//! `ψ = (β + γ) mod 2π`. The three vectors `a, b, c` come from the wrench at
//! `φ = 0, π/2, π` (affine in `(cos φ, sin φ)`, so three values fix it).
//!
//! The long-push search uses this as the upper end of its search for the
//! longest valid push (`planner/long_pushes/fan.rs`); the exact validator
//! still decides.

use super::pad_path::{PadPath, TURN_EPS};
use super::MotionValidator;
use crate::contact::Pusher;
use crate::polycone::dot3;
use crate::se2::{Pose, Twist};
use std::f64::consts::PI;

impl MotionValidator {
    /// The supremum of the lengths `t ≥ 0` for which the straight push
    /// `q · exp(τ d)`, `τ ∈ [0, t]` (or, when `backward`, the push that ends
    /// at `q` along `d`, from `q · exp(−t d)`) keeps `d` in `pusher`'s robust
    /// motion cone: `0` when `d` is outside at `q`, `INFINITY` when it never
    /// leaves. `None` when the closed form does not apply: the pusher's
    /// wrench cone is flat (an equality facet). A margin is a pusher held
    /// to it ([`Pusher::with_margin`]), a cone like any other.
    pub fn cone_reach(&self, q: Pose, d: Twist, pusher: &Pusher, backward: bool) -> Option<f64> {
        let constraints = pusher.scaled_constraints();
        if constraints.iter().any(|c| c.equality) {
            return None;
        }
        let path = PadPath::new(q, d);
        let wrench = |p: [f64; 2]| pusher.scale_wrench(self.fingers.h(p, d));
        let w0 = wrench(path.start);
        if path.turn.is_none() || d.omega.abs() < TURN_EPS {
            // A translation: the wrench is constant.
            let inside = constraints.iter().all(|c| dot3(c.normal, w0) >= 0.0);
            return Some(if inside { f64::INFINITY } else { 0.0 });
        }
        // The pad at turn angle φ (the path's parameter is s = φ / ω).
        let at = |phi: f64| wrench(path.at(phi / d.omega));
        let (w_half, w_pi) = (at(0.5 * PI), at(PI));
        let mut reach = f64::INFINITY;
        // φ = sgn · ψ for ψ ≥ 0 travelled.
        let sgn = d.omega.signum() * if backward { -1.0 } else { 1.0 };
        for con in constraints {
            let f = |w: [f64; 3]| dot3(con.normal, w);
            match facet_exit(f(w0), f(w_half), f(w_pi), sgn) {
                Some(0.0) => return Some(0.0),
                Some(exit) => reach = reach.min(exit / d.omega.abs()),
                None => {}
            }
        }
        Some(reach)
    }
}

/// Where a facet's value `f(φ) = a + R cos(φ − φ₀)`, given at `φ = 0, π/2,
/// π`, first turns negative travelling `ψ ≥ 0` in the direction `sgn` of
/// `φ`: `Some(0)` when it is negative at the start, `None` when it never
/// is, NaN when a value is.
pub(super) fn facet_exit(f0: f64, f_half: f64, f_pi: f64, sgn: f64) -> Option<f64> {
    if f0.is_nan() || f_half.is_nan() || f_pi.is_nan() {
        return Some(f64::NAN);
    }
    if f0 < 0.0 {
        return Some(0.0);
    }
    let a = 0.5 * (f0 + f_pi);
    let b = 0.5 * (f0 - f_pi);
    let c = f_half - a;
    let r = b.hypot(c);
    if a >= r {
        return None; // never negative
    }
    // f(ψ) = a + r cos(ψ − β) in the direction of travel.
    let beta = (sgn * c).atan2(b);
    let gamma = (-a / r).clamp(-1.0, 1.0).acos();
    Some((beta + gamma).rem_euclid(2.0 * PI))
}

#[cfg(test)]
mod tests {
    use crate::examples::EXAMPLES;
    use crate::model::MotionValidator;
    use crate::se2::{Pose, Twist};
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The closed-form reach agrees with the exact cone check: a push a
        /// little shorter holds, a little longer leaves the cone; forwards
        /// and backwards, on the three examples' pushers.
        #[test]
        fn cone_reach_agrees_with_the_exact_check(
            example in 0usize..3, which in 0usize..8,
            x in -15.0..15.0f64, z in -3.0..3.0f64, th in -0.5..0.5f64,
            lambda in prop::array::uniform4(0.0..1.0f64), backward: bool)
        {
            let task = EXAMPLES[example].task().unwrap();
            let val = MotionValidator::new(&task);
            let p = &task.pushers[which % task.pushers.len()];
            let q = Pose::new(x, z, th);
            prop_assume!(val.state_valid(q));
            let mut a = [0.0; 3];
            for (g, l) in val.cone(p, q).unit_generators().iter().zip(lambda) {
                for k in 0..3 { a[k] += l * g[k]; }
            }
            let d = Twist::from_array(a);
            let n = val.metric.twist_norm(d);
            prop_assume!(n > 1e-9);
            let d = d.scale(1.0 / n);
            let reach = val.cone_reach(q, d, p, backward).expect("inequality cones");
            let holds = |t: f64| {
                let w = d.scale(t);
                let from = if backward { q.step(w.scale(-1.0)) } else { q };
                val.check_cone(from, w, p).is_ok()
            };
            if reach.is_finite() {
                prop_assert!(reach > 0.0 || !val.cone(p, q).contains(d));
                if reach > 1e-6 {
                    prop_assert!(holds(reach * (1.0 - 1e-6)), "short of {reach}");
                }
                prop_assert!(!holds(reach * (1.0 + 1e-3) + 1e-6), "beyond {reach}");
            } else {
                prop_assert!(holds(1e3));
            }
        }
    }
}
