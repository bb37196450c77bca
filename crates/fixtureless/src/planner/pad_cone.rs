//! A cheap necessary condition for a robust push, before the exact check
//! (`Space::connect` tries every usable pusher on every straight push it
//! is asked for, and most are refused).

use super::space::Space;
use crate::contact::Pusher;

impl Space {
    /// Whether pusher `j`'s Coulomb cone can hold a push that moves the
    /// pads over the object from `a` to `b` while it turns by `turn` (rad):
    /// along a robust push the pads' velocity over the object lies in
    /// `−cone(n ± μ t)` (the force rows of `H(p) v ∈ W`, docs/design.md §4)
    /// all along, so their displacement does too. A necessary condition,
    /// with a slack far above the exact check's tolerance: `false` proves
    /// that the push fails the exact check.
    #[inline]
    pub fn pad_cone_admits(&self, j: usize, a: [f64; 2], b: [f64; 2], turn: f64) -> bool {
        let p = self.pusher(j);
        let (n, t, mu) = (p.normal(), p.tangent(), p.friction());
        let d = [b[0] - a[0], b[1] - a[1]];
        // Along the cone's axis `−n`, and across it.
        let along = -(d[0] * n[0] + d[1] * n[1]);
        let across = (d[0] * t[0] + d[1] * t[1]).abs();
        let size = d[0].abs() + d[1].abs() + self.metric.length * turn.abs();
        across <= mu * along + PAD_CONE_SLACK * size + 1e-12
    }
}

/// Whether the pads' displacement `d` comes within `slack` of `pusher`'s
/// Coulomb cone `−cone(n ± μ t)` (docs/design.md §4): in the cone's own
/// axes (`−n`, `t`), without a square root.
#[inline]
pub(super) fn coulomb_cone_near(pusher: &Pusher, d: [f64; 2], slack: f64) -> bool {
    let (n, t, mu) = (pusher.normal(), pusher.tangent(), pusher.friction());
    let along = -(d[0] * n[0] + d[1] * n[1]);
    let across = (d[0] * t[0] + d[1] * t[1]).abs();
    if across <= mu * along {
        return true;
    }
    // Outside: the nearest point is on the edge on `d`'s side, `(1, μ)`
    // in those axes, or the apex.
    let onto = along + mu * across;
    let d2 = along * along + across * across;
    let d2 = if onto > 0.0 {
        d2 - onto * onto / (1.0 + mu * mu)
    } else {
        d2
    };
    d2 <= slack * slack
}

/// Relative slack of [`Space::pad_cone_admits`].
const PAD_CONE_SLACK: f64 = 1e-6;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::{PlannerSettings, TrrtStar};
    use crate::se2::{wrap_angle, Pose, Twist};
    use proptest::prelude::*;

    fn space(toml: &str) -> Space {
        let task = crate::io::task_from_toml(toml, "test").unwrap();
        TrrtStar::new(task, PlannerSettings::default())
            .unwrap()
            .space
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// Every push the exact cone check holds, the pads' cone admits
        /// (the condition is necessary), on the T with the planner's
        /// margined pushers: twists mixed from the motion cone's
        /// generators at the start (half of them hug an edge, where the pads
        /// start along an edge of the Coulomb cone), from any pose.
        #[test]
        fn the_pads_cone_admits_every_push_the_exact_check_holds(
            which in 0usize..4, x in -20.0..20.0f64, z in -10.0..10.0f64, th in -1.0..1.0f64,
            lambda in prop::array::uniform4(0.0..1.0f64), edge in 0usize..4,
            size in prop_oneof![0.01..1.0f64, 0.1..30.0f64])
        {
            let s = space(include_str!("../../tasks/t-shape.toml"));
            let from = Pose::new(x, z, th);
            let p = s.pusher(which);
            let mut a = [0.0; 3];
            for (i, (g, l)) in s.validator.cone(p, from).unit_generators().iter().zip(lambda).enumerate() {
                // Half the cases hug one edge of the cone.
                let w = if edge == i { 1.0 } else if edge % 2 == 0 { 1e-3 * l } else { l };
                for k in 0..3 {
                    a[k] += w * g[k];
                }
            }
            let v = Twist::from_array(a).scale(size);
            let to = from.step(v);
            let holds = s.validator.check_cone(from, v, p).is_ok();
            let admits = s.pad_cone_admits(
                which,
                from.finger_center(),
                to.finger_center(),
                wrap_angle(to.theta - from.theta),
            );
            prop_assert!(admits || !holds);
        }
    }

    /// The condition refuses pushes: most pushes of a fan of directions
    /// from the T's start, and none that hold.
    #[test]
    fn the_pads_cone_refuses_most_pushes_and_none_that_hold() {
        let s = space(include_str!("../../tasks/t-shape.toml"));
        let from = Pose::new(0.0, 0.0, 0.0);
        let (mut refused, mut held) = (0, 0);
        for k in 0..360 {
            let a = (k as f64).to_radians();
            let v = Twist::new(20.0 * a.cos(), 20.0 * a.sin(), 0.3 * (3.0 * a).sin());
            let to = from.step(v);
            for j in 0..4 {
                let holds = s.validator.check_cone(from, v, s.pusher(j)).is_ok();
                let admits = s.pad_cone_admits(
                    j,
                    from.finger_center(),
                    to.finger_center(),
                    wrap_angle(to.theta - from.theta),
                );
                assert!(admits || !holds, "direction {k}, pusher {j}");
                refused += usize::from(!admits);
                held += usize::from(holds);
            }
        }
        assert!(refused > 720, "refused {refused} of 1440");
        assert!(held > 20, "held {held}");
    }
}
