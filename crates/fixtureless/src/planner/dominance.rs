//! Pushers the planner can leave out: those another usable pusher covers
//! ([`Pusher::covers`]: the same face on a wider feature, or a stretch of
//! a longer face, at no more friction), so every push they hold, it holds.
//! In a workcell every face is a pusher on every feature, and a face on a
//! narrow fin is covered by the same face on a table edge: without this
//! the search draws from twice the pushers for no new motion.
//!
//! Only when the fingers are free of the features and there is no floor:
//! the fingers' clearance depends on where the object sits, which differs
//! between features, so a covered pusher may then be the one whose
//! fingers clear.

use crate::contact::Pusher;
use crate::model::MotionValidator;
use std::collections::HashMap;

/// `usable` without the pushers another one of it covers (of two that
/// cover each other, the first is kept), in its order. Pushers are grouped
/// by their line (normal and offset, rounded), so the cost is `O(n)` plus
/// the pairs on one line.
pub(crate) fn undominated(
    pushers: &[Pusher],
    usable: &[usize],
    validator: &MotionValidator,
    tol: f64,
) -> Vec<usize> {
    if validator.checks_fingers() || usable.len() < 2 {
        return usable.to_vec();
    }
    let key = |p: &Pusher| {
        let n = p.normal();
        let c = p.contacts()[0];
        let offset = c[0] * n[0] + c[1] * n[1];
        let q = |x: f64, step: f64| (x / step).round() as i64;
        (
            q(n[0], 1e-9),
            q(n[1], 1e-9),
            q(offset, tol.max(1e-12) * 10.0),
        )
    };
    let mut lines: HashMap<(i64, i64, i64), Vec<usize>> = HashMap::new();
    for &j in usable {
        if !pushers[j].is_point() {
            lines.entry(key(&pushers[j])).or_default().push(j);
        }
    }
    let covered = |j: usize| {
        let p = &pushers[j];
        if p.is_point() {
            return false;
        }
        lines[&key(p)]
            .iter()
            .any(|&k| k != j && pushers[k].covers(p, tol) && (!p.covers(&pushers[k], tol) || k < j))
    };
    usable.iter().copied().filter(|&j| !covered(j)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::task_from_toml;

    const SQUARE: &str = r#"
name = "square"
[object]
polygon = [[-20, -20], [20, -20], [20, 20], [-20, 20]]
[fingers]
radius = 5
[auto_pushers]
edges = true
friction = 0.5
FEATURES
[task]
start = [0, 0, 0]
goal = [5, 5, 0]
"#;

    fn usable(features: &str) -> Vec<String> {
        let t = task_from_toml(&SQUARE.replace("FEATURES", features), "s.toml").unwrap();
        let v = MotionValidator::new(&t);
        undominated(&t.pushers, &t.usable_pushers(), &v, 1e-6)
            .into_iter()
            .map(|j| t.pushers[j].name().to_string())
            .collect()
    }

    #[test]
    fn a_face_on_a_narrow_fin_is_covered_by_the_same_face_on_a_wide_edge() {
        let cell = "[[feature]]\nname = \"edge\"\nwidth = 80\n[[feature]]\nname = \"fin\"\nposition = [150, 0]\nwidth = 6";
        assert_eq!(
            usable(cell),
            ["face-0@edge", "face-1@edge", "face-2@edge", "face-3@edge"]
        );
        // Two features as wide as each other: the first of each pair.
        let twins = "[[feature]]\nname = \"a\"\nwidth = 80\n[[feature]]\nname = \"b\"\nposition = [150, 0]\nwidth = 80";
        assert_eq!(
            usable(twins),
            ["face-0@a", "face-1@a", "face-2@a", "face-3@a"]
        );
    }

    #[test]
    fn with_a_floor_nothing_is_left_out() {
        let cell = "[[feature]]\nname = \"edge\"\nwidth = 80\nheight = 50\n[[feature]]\nname = \"fin\"\nposition = [150, 0]\nwidth = 6";
        assert_eq!(usable(cell).len(), 8);
    }

    #[test]
    fn more_friction_is_not_covered_by_less() {
        let a = Pusher::line("a", [-20.0, 0.0], [20.0, 0.0], 0.5, 20.0).unwrap();
        let b = Pusher::line("b", [-3.0, 0.0], [3.0, 0.0], 0.5, 20.0).unwrap();
        let c = Pusher::line("c", [-3.0, 0.0], [3.0, 0.0], 0.6, 20.0).unwrap();
        let flipped = Pusher::line("d", [3.0, 0.0], [-3.0, 0.0], 0.5, 20.0).unwrap();
        assert!(a.covers(&b, 1e-9) && !b.covers(&a, 1e-9));
        assert!(!a.covers(&c, 1e-9));
        assert!(!a.covers(&flipped, 1e-9));
    }
}
