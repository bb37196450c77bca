//! The cone margin (docs/design.md §4, "margin"): a pusher held to a
//! fraction of its friction, and the largest margin a push keeps.

use super::Pusher;

impl Pusher {
    /// The same pusher held to a safety margin `m ∈ [0, 1)` (the planner's
    /// `cone_margin`, docs/design.md §4): friction `(1 − m) μ_p`. Its cone
    /// `W_m` (eq. 3 with the smaller friction) lies inside `W`, so a push
    /// that holds with it still sticks if the pusher's friction is `m·μ_p`
    /// lower than the task says, and its pusher force keeps off the edges
    /// of the Coulomb cone, where compliant contacts creep. `W_m` is
    /// generated like `W`, so every exact check and closed form applies to
    /// it unchanged. `m = 0` returns the pusher itself.
    pub fn with_margin(&self, m: f64) -> Self {
        debug_assert!((0.0..1.0).contains(&m), "margin {m} outside [0, 1)");
        if m <= 0.0 {
            return self.clone();
        }
        Self::build(
            self.name().to_string(),
            *self.geometry(),
            self.normal(),
            (1.0 - m) * self.friction(),
            self.moment_scale(),
        )
        .expect("a smaller friction of a valid pusher is valid")
        .on_feature(self.feature())
    }

    /// The largest margin `m` in `[0, max]` for which `holds(pusher held
    /// to m)` is true, to within `1e-4` (bisection; `holds` must be
    /// monotone: a push that holds with a margin holds with a smaller
    /// one). `None` when it fails even at `m = 0`.
    pub fn kept_margin(&self, max: f64, holds: impl Fn(&Pusher) -> bool) -> Option<f64> {
        if !holds(self) {
            return None;
        }
        let (mut lo, mut hi) = (0.0, max.clamp(0.0, 0.999));
        if holds(&self.with_margin(hi)) {
            return Some(hi);
        }
        while hi - lo > 1e-4 {
            let mid = 0.5 * (lo + hi);
            if holds(&self.with_margin(mid)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(lo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// `W_m ⊂ W`, and a margin held means every smaller one is:
        /// a wrench inside the cone of the pusher held to `m` is inside
        /// the cones of the pusher held to any smaller margin.
        #[test]
        fn a_margin_cone_lies_inside_every_smaller_one(
            ax in -50.0..50.0f64, az in -50.0..50.0f64,
            len in 1.0..60.0f64, dir in 0.0..std::f64::consts::TAU,
            mu in 0.05..1.5f64, m in 0.0..0.49f64, lower in 0.0..1.0f64,
            w in proptest::array::uniform3(-1.0..1.0f64),
        ) {
            let b = [ax + len * dir.cos(), az + len * dir.sin()];
            let p = Pusher::line("p", [ax, az], b, mu, 25.0).unwrap();
            let held = p.with_margin(m);
            proptest::prop_assert!((held.friction() - (1.0 - m) * mu).abs() < 1e-12);
            proptest::prop_assert_eq!(held.geometry(), p.geometry());
            let smaller = p.with_margin(lower * m);
            if held.wrench_margin(w) >= 0.0 {
                proptest::prop_assert!(smaller.wrench_margin(w) >= -1e-9);
                proptest::prop_assert!(p.wrench_margin(w) >= -1e-9);
            }
            // The generators of W_m are inside W, off its friction facets.
            for g in held.wrench_generators() {
                proptest::prop_assert!(p.wrench_margin(*g) >= -1e-9);
            }
        }
    }

    #[test]
    fn kept_margin_finds_the_friction_a_push_needs() {
        // A pure normal-plus-tangential force at the face's middle: it
        // sticks while μ_p' ≥ |f_t| / f_n = 0.3, so with μ_p = 0.5 it keeps
        // m = 1 − 0.3 / 0.5 = 0.4.
        let p = Pusher::line("left", [-50.0, 12.5], [-50.0, -12.5], 0.5, 30.0).unwrap();
        let w = [1.0, 0.3, 0.0 * 1.0 - (-50.0) * 0.3];
        let holds = |q: &Pusher| q.wrench_margin(w) >= -1e-12;
        let m = p.kept_margin(0.49, holds).unwrap();
        assert!((m - 0.4).abs() < 2e-4, "{m}");
        // Capped at the maximum asked for, and none when it slips.
        assert_eq!(p.kept_margin(0.2, holds), Some(0.2));
        let slips = [1.0, 0.6, 0.0 * 1.0 - (-50.0) * 0.6];
        assert_eq!(p.kept_margin(0.49, |q| q.wrench_margin(slips) >= 0.0), None);
        // m = 0 is the pusher itself.
        assert_eq!(p.with_margin(0.0), p);
    }
}
