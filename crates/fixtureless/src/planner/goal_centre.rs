//! The end of a push into the goal's tolerances nearest their centre
//! (docs/design.md §6, "The last push ends anywhere within the
//! tolerances"): of the end offsets that hold, to first order, the one
//! [`super::goal_connect`] hands the exact validator first.

use super::goal_connect::{FIRST_STEP, LAST_STEP};

/// The depths, as fractions of the deepest offset's, that the ends nearer
/// the goal's centre keep ([`toward_centre`]), tried in this order.
pub(super) const NEARER_DEPTHS: [f64; 2] = [0.25, 0.5];

/// The bisections of [`toward_centre`]'s pulls: each lands within `2⁻⁸`
/// of the way from the centre of the boundary of what holds.
const CENTRE_BISECTIONS: usize = 8;

/// An offset near the goal's centre whose `depth` is at least zero, given
/// that `o`'s is: a push that ends nearer the centre, so that what
/// execution adds to the plan's own error (a drift of a fraction of a
/// millimetre, docs/simulation.md) stays within the tolerances.
///
/// To first order the depth is the smallest of functions linear in the
/// offset (a cone's facets), so the offsets that hold form a convex set
/// and the nearest of them to the centre is where a pull along the ray to
/// the centre (bisection) stops improving after sliding along the set's
/// boundary (a compass search over moves that hold and come nearer, each
/// followed by a pull). `o` itself is returned when nothing nearer holds.
pub(super) fn toward_centre(o: [f64; 3], depth: impl Fn([f64; 3]) -> f64) -> [f64; 3] {
    let holds = |c: [f64; 3]| depth(c) >= 0.0;
    if !holds(o) {
        return o;
    }
    if holds([0.0; 3]) {
        return [0.0; 3];
    }
    let norm = |c: [f64; 3]| c.iter().map(|x| x * x).sum::<f64>();
    // From an offset that holds, the nearest on its ray that holds.
    let pull = |c: [f64; 3]| {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..CENTRE_BISECTIONS {
            let mid = 0.5 * (lo + hi);
            if holds(c.map(|x| x * mid)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        c.map(|x| x * hi)
    };
    let mut best = pull(o);
    let mut step = FIRST_STEP;
    while step >= LAST_STEP {
        let moved = (0..6)
            .map(|k| {
                let mut c = best;
                c[k / 2] += if k % 2 == 0 { step } else { -step };
                c
            })
            .filter(|&c| norm(c) < norm(best) && holds(c))
            .map(pull)
            .min_by(|a, b| norm(*a).total_cmp(&norm(*b)));
        match moved {
            Some(c) if norm(c) < norm(best) => best = c,
            _ => step *= 0.5,
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pull_toward_the_centre_finds_the_nearest_offset_of_a_half_space() {
        // Offsets with x ≥ 0.3 hold: the nearest to the centre is (0.3, 0, 0).
        let c = toward_centre([0.9, 0.5, -0.9], |o| o[0] - 0.3);
        assert!(c[0] >= 0.3, "{c:?}");
        let miss = (c[0] - 0.3).hypot(c[1]).hypot(c[2]);
        assert!(miss < 2.0 * LAST_STEP, "{c:?}");
        // Two facets: x ≥ 0.2 and z ≥ 0.4 (a wedge): nearest (0.2, 0, 0.4).
        let c = toward_centre([0.9, -0.6, 0.9], |o| (o[0] - 0.2).min(o[2] - 0.4));
        assert!(c[0] >= 0.2 && c[2] >= 0.4, "{c:?}");
        let miss = (c[0] - 0.2).hypot(c[1]).hypot(c[2] - 0.4);
        assert!(miss < 2.0 * LAST_STEP, "{c:?}");
    }

    #[test]
    fn the_pull_toward_the_centre_keeps_an_offset_nothing_nearer_improves_on() {
        // The centre holds: it is the answer.
        assert_eq!(toward_centre([0.5, 0.5, 0.5], |_| 1.0), [0.0; 3]);
        // An offset that does not hold is returned as it is.
        assert_eq!(toward_centre([0.5, 0.5, 0.5], |_| -1.0), [0.5, 0.5, 0.5]);
        // Only a small ball about the offset holds: nothing nearer is
        // found farther than the ball's radius from it.
        let o = [0.9, 0.0, 0.0];
        let c = toward_centre(o, |c| 0.05 - (c[0] - 0.9).hypot(c[1]).hypot(c[2]));
        assert!(
            (c[0] - 0.85).abs() < 0.01 && c[1].abs() < 1e-9 && c[2].abs() < 1e-9,
            "{c:?}"
        );
    }

    proptest::proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// Over convex sets of two to four half-spaces (a cone's facets to
        /// first order), the end handed on still holds and is never
        /// farther from the centre than the offset it started from.
        #[test]
        fn the_end_still_holds_and_is_no_farther_from_the_centre(
            facets in proptest::collection::vec(
                ((-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), -0.5f64..0.5), 2..5),
            o in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0),
        ) {
            let o = [o.0, o.1, o.2];
            let depth = |c: [f64; 3]| {
                facets
                    .iter()
                    .map(|((a, b, d), k)| a * c[0] + b * c[1] + d * c[2] - k)
                    .fold(f64::INFINITY, f64::min)
            };
            let c = toward_centre(o, depth);
            let norm = |c: [f64; 3]| c.iter().map(|x| x * x).sum::<f64>();
            if depth(o) >= 0.0 {
                proptest::prop_assert!(depth(c) >= 0.0, "{c:?} from {o:?}");
                proptest::prop_assert!(norm(c) <= norm(o) + 1e-12, "{c:?} from {o:?}");
            } else {
                proptest::prop_assert_eq!(c, o);
            }
        }
    }
}
