//! Gravity balance (docs/design.md §3): whether a pusher can hold the
//! object's weight alone, for any mass, and over how large an error in the
//! gripper's orientation.

use super::pusher::{Pusher, PusherGeometry};

/// Whether gravity, with the pusher's normal turned straight up in the world,
/// is carried by the pusher alone (docs/design.md §1, condition 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GravityBalance {
    /// `−m g` lies in the pusher's generalized friction cone for any mass.
    pub balanced: bool,
    /// For a line pusher, the signed distance (mm) from the point where the
    /// line through the centre of mass along `n` meets the pusher's line to
    /// the nearer end of the segment: positive inside the segment. For a
    /// point pusher, minus the lateral offset (mm) of the centre of mass from
    /// the line through the point along `n` (0 when balanced).
    pub offset: f64,
}

impl Pusher {
    /// Gravity balance for centre of mass `com`, with tolerance `tol` mm.
    pub fn gravity_balance(&self, com: [f64; 2], tol: f64) -> GravityBalance {
        let t = self.tangent();
        match *self.geometry() {
            PusherGeometry::Line { a, b } => {
                let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
                let s = (com[0] - a[0]) * t[0] + (com[1] - a[1]) * t[1];
                let offset = s.min(len - s);
                GravityBalance {
                    balanced: offset >= -tol,
                    offset,
                }
            }
            PusherGeometry::Point { point } => {
                let lateral = ((com[0] - point[0]) * t[0] + (com[1] - point[1]) * t[1]).abs();
                GravityBalance {
                    balanced: lateral <= tol,
                    offset: -lateral,
                }
            }
        }
    }

    /// The largest error `δ` (rad) in the gripper's orientation this pusher
    /// tolerates while balancing gravity alone: for every tilt `|φ| ≤ δ` of
    /// gravity away from `−n` (the balancing direction), `−m g(φ)` at the
    /// centre of mass `com` stays in the pusher's wrench cone `W`, for any
    /// mass. `None` when it does not balance gravity even untilted
    /// ([`Pusher::gravity_balance`] with tolerance `tol`).
    ///
    /// Derivation (docs/design.md §4, "orientation error"). The pusher must
    /// supply `f = m g (cos φ n + sin φ t)`, applied on the line through
    /// `com` along that direction. For a line contact `a → b` (two point
    /// contacts, each with Coulomb cone `n ± μ t`), `W` holds exactly the
    /// wrenches whose force lies in `cone(n ± μ t)` and whose line of action
    /// meets the segment. The force condition is `|φ| ≤ atan μ`. With `h`
    /// the height of `com` above the pusher's line and `s₀` its foot along
    /// `t` (`0 ≤ s₀ ≤ |b − a|` when balanced), the tilted line meets the
    /// pusher's line at `s₀ + h tan φ`, inside the segment for
    /// `−s₀ ≤ h tan φ ≤ |b − a| − s₀`. So
    /// `δ = min(atan μ, atan(s₀ / h), atan((|b − a| − s₀) / h))`, exactly;
    /// a point contact (`|b − a| = 0`) tolerates none.
    pub fn orientation_tolerance(&self, com: [f64; 2], tol: f64) -> Option<f64> {
        let b = self.gravity_balance(com, tol);
        if !b.balanced {
            return None;
        }
        let (n, t) = (self.normal(), self.tangent());
        let (a, len) = match *self.geometry() {
            PusherGeometry::Line { a, b } => {
                (a, ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt())
            }
            PusherGeometry::Point { .. } => return Some(0.0),
        };
        let d = [com[0] - a[0], com[1] - a[1]];
        let h = d[0] * n[0] + d[1] * n[1];
        let s0 = (d[0] * t[0] + d[1] * t[1]).clamp(0.0, len);
        let friction = self.friction().atan();
        if h <= 0.0 {
            // The centre of mass on the pusher's line: any tilted line
            // through it meets the segment at `com`.
            return Some(friction);
        }
        Some(
            friction
                .min((s0 / h).atan())
                .min(((len - s0) / h).atan())
                .max(0.0),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::super::pusher::moment;
    use super::*;

    #[test]
    fn balance_matches_the_friction_cone() {
        // (n, c × n) ∈ W exactly when the line through c along n meets the segment.
        let p = Pusher::line("bottom", [-50.0, -12.5], [50.0, -12.5], 0.2, 30.0).unwrap();
        for (cx, expect) in [(0.0, true), (49.0, true), (51.0, false), (-60.0, false)] {
            let c = [cx, 3.0];
            let n = p.normal();
            let w = [n[0], n[1], moment(c, n)];
            assert_eq!(p.contains_wrench(w, 1e-9), expect, "cx = {cx}");
            assert_eq!(p.gravity_balance(c, 1e-9).balanced, expect, "cx = {cx}");
        }
    }

    proptest::proptest! {
        #![proptest_config(crate::testing::proptest_config())]
        /// The closed form agrees with the wrench cone itself: densely
        /// sampled tilts inside the tolerance keep `−m g(φ)` in `W`, and a
        /// tilt a little beyond it leaves `W`.
        #[test]
        fn orientation_tolerance_agrees_with_dense_sampling(
            ax in -60.0f64..-5.0, bx in 5.0f64..60.0, cx in -70.0f64..70.0,
            h in 0.5f64..60.0, mu in 0.05f64..1.5,
        ) {
            let p = Pusher::line("p", [ax, 0.0], [bx, 0.0], mu, 30.0).unwrap();
            // The normal is (0, 1) for a → b along +x: the object is above.
            let com = [cx, h];
            let n = p.normal();
            let t = p.tangent();
            let wrench = |phi: f64| {
                let f = [phi.cos() * n[0] + phi.sin() * t[0], phi.cos() * n[1] + phi.sin() * t[1]];
                [f[0], f[1], moment(com, f)]
            };
            match p.orientation_tolerance(com, 1e-9) {
                None => proptest::prop_assert!(p.wrench_margin(wrench(0.0)) < 1e-9),
                Some(delta) => {
                    for k in 0..=400 {
                        let phi = -delta + 2.0 * delta * k as f64 / 400.0;
                        proptest::prop_assert!(
                            p.wrench_margin(wrench(phi)) >= -1e-9,
                            "phi {} inside delta {} left W", phi, delta
                        );
                    }
                    let beyond = delta + 1e-3;
                    let out = p.wrench_margin(wrench(beyond)).min(p.wrench_margin(wrench(-beyond)));
                    proptest::prop_assert!(out < 0.0, "delta {} is not the largest", delta);
                }
            }
        }
    }
}
