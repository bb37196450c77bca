//! Single-pusher fans: directions in a pusher's robust motion cone, and the
//! longest valid straight push along each, forwards from a pose or
//! backwards into the goal.

use super::super::space::Space;
use super::translations::{pulled_edges, unit_twist};
use super::{Backward, LongPushSettings};
use crate::model::{KnownPush, MotionValidator, PushAndPad, PushModel};
use crate::planner::termination::Watch;
use crate::se2::{Pose, Twist};
use rand::{Rng, RngCore};

/// Bisection steps for the longest valid push along a direction.
const BISECTIONS: u32 = 9;
/// The closed-form cone limit is shortened by this fraction, so that the
/// exact check (which allows a relative tolerance, and computes along the
/// push differently) sees the push inside.
const CONE_REACH_SHORTFALL: f64 = 1e-9;
/// Generators are pulled this far towards the cone's axis.
pub(super) const INWARD: f64 = 0.12;

/// The longest valid push from `from` along unit direction `d` (up to
/// `reach`), or, when `backward`, the longest push ending at `from` along
/// `d`: the push's length. Bisection, with each fault's place along the
/// push as a tighter upper bound (a push through an invalid pose is
/// invalid), below the push model's closed-form limit
/// ([`crate::model::MotionValidator::model_reach`]).
pub(super) fn longest(
    space: &Space,
    from: Pose,
    d: Twist,
    j: usize,
    reach: f64,
    backward: bool,
) -> f64 {
    // The push model's own limit is known in closed form (the robust
    // cone's, or eq. (7)'s); only the pad and the fingers, if they fail
    // first, are left to bisection.
    let model_limit = space
        .validator
        .model_reach(from, d, space.pusher(j), space.model, backward)
        .map(|t| t * (1.0 - CONE_REACH_SHORTFALL));
    if model_limit.is_some_and(|t| t <= 0.0) {
        return 0.0;
    }
    let hi = model_limit.map_or(reach, |t| reach.min(t));
    // A part of a push whose push held holds too (forwards its start,
    // backwards its end): under robust cones exactly. Eq. (7) is checked
    // at points along each push, but every length searched lies within its
    // closed-form limit, where it holds all along: the bisection checks
    // only the fingers and the pad, and eq. (7) is checked at its points
    // once, for the length found. If that disagrees (rounding at the
    // limit), the search is run again checking eq. (7) every time.
    let robust = space.model == PushModel::RobustCone;
    let model_known = !robust && model_limit.is_some();
    let found = bisect(space, from, d, j, hi, backward, model_known);
    if !model_known || found == 0.0 {
        return found;
    }
    let w = d.scale(found);
    let q0 = if backward {
        from.step(w.scale(-1.0))
    } else {
        from
    };
    let pusher = space.pusher(j);
    match space.validator.check_push(q0, w, pusher, space.model) {
        Ok(()) => found,
        Err(_) => bisect(space, from, d, j, hi, backward, false),
    }
}

/// [`longest`]'s bisection below `hi`: under robust cones a part of a push
/// that held is taken to hold, and only its pad is checked; with
/// `model_known`, the push model (eq. (7)) is taken to hold everywhere
/// below `hi`, and only the fingers and the pad are checked.
fn bisect(
    space: &Space,
    from: Pose,
    d: Twist,
    j: usize,
    hi: f64,
    backward: bool,
    model_known: bool,
) -> f64 {
    // Forwards, every push starts at `from`: its clearance is computed once.
    let start_clearance = (!backward).then(|| space.validator.clearance(from));
    if start_clearance.is_some_and(|c| !MotionValidator::clearance_holds(c)) {
        return 0.0;
    }
    // The longest length at which the push (not the pad) held.
    let mut push_held = 0.0f64;
    // Ok, or the length beyond which the push is known to be invalid.
    let mut check = |len: f64| -> Result<(), f64> {
        let w = d.scale(len);
        let q0 = if backward {
            from.step(w.scale(-1.0))
        } else {
            from
        };
        let at = |f: f64| if backward { (1.0 - f) * len } else { f * len };
        // Forwards every push starts at `from`, checked once above.
        if backward && !space.validator.state_valid(q0) {
            return Err(at(0.0));
        }
        let known = if len <= push_held && (model_known || space.model == PushModel::RobustCone) {
            KnownPush::Push
        } else if model_known {
            KnownPush::Model
        } else {
            KnownPush::Nothing
        };
        let result = space.validator.check_part_push_and_pad_from(
            q0,
            start_clearance,
            w,
            space.pusher(j),
            space.model,
            known,
        );
        match result {
            Ok(()) => Ok(()),
            Err(PushAndPad::Pad(fault)) => {
                push_held = push_held.max(len);
                Err(at(fault.at()))
            }
            Err(PushAndPad::Push(fault)) => Err(at(fault.at())),
        }
    };
    let (mut lo, mut hi) = (0.0, hi);
    match check(hi) {
        Ok(()) => return hi,
        Err(bad) => hi = hi.min(bad),
    }
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        match check(mid) {
            Ok(()) => lo = mid,
            Err(bad) => hi = mid.min(bad.max(lo)),
        }
    }
    lo
}

/// The fan of directions (metric-unit twists) of pusher `j` at `q`; `aim`
/// is a twist the search would like (projected onto the cone).
pub(super) fn fan(
    space: &Space,
    q: Pose,
    j: usize,
    aim: Twist,
    random: usize,
    translations: bool,
    rng: &mut dyn RngCore,
) -> Vec<Twist> {
    let metric = &space.metric;
    let cone = space.validator.cone(space.pusher(j), q);
    let unit = |v: [f64; 3]| unit_twist(space, v);
    let gens: Vec<[f64; 3]> = cone.generators().iter().filter_map(|g| unit(*g)).collect();
    if gens.is_empty() {
        return Vec::new();
    }
    let mut axis = [0.0; 3];
    for g in &gens {
        for k in 0..3 {
            axis[k] += g[k];
        }
    }
    let mut out = Vec::new();
    let mut push = |v: [f64; 3]| {
        if let Some(u) = unit(v) {
            out.push(Twist::from_array(u));
        }
    };
    if let Some(axis) = unit(axis) {
        push(axis);
        for g in &gens {
            push([0, 1, 2].map(|k| (1.0 - INWARD) * g[k] + INWARD * axis[k]));
        }
        let pr = cone.project(aim, metric).twist.to_array();
        if let Some(pr) = unit(pr) {
            push([0, 1, 2].map(|k| (1.0 - INWARD) * pr[k] + INWARD * axis[k]));
        }
    }
    // Pure translations (the pad slides straight, the grasp angle stays):
    // the cone's slice at `ω = 0`, its two edges pulled in, and the aim's
    // translation where the slice holds it.
    let wedge = if translations {
        translation_wedge(&gens)
    } else {
        None
    };
    if let Some([a, b]) = wedge {
        for e in pulled_edges(a, b) {
            push([e[0], e[1], 0.0]);
        }
        let t = [aim.vx, aim.vz];
        if inside_wedge(a, b, t) {
            push([t[0], t[1], 0.0]);
        }
    }
    for _ in 0..random {
        let mut v = [0.0; 3];
        for g in &gens {
            let w: f64 = rng.gen::<f64>();
            for k in 0..3 {
                v[k] += w * g[k];
            }
        }
        push(v);
    }
    out
}

/// The edges `[a, b]` (counter-clockwise from `a`) of a motion cone's
/// slice of pure translations, `{v ∈ cone : ω = 0}`, from its generators
/// `gens` (twists `(v_x, v_z, ω)`): the slice is spanned by the generators
/// with `ω = 0` and by one combination `|ω_k| g_i + |ω_i| g_k` of each pair
/// on opposite sides of the plane. `None` when the slice is empty or not
/// pointed (it spans half the plane or more).
pub(super) fn translation_wedge(gens: &[[f64; 3]]) -> Option<[[f64; 2]; 2]> {
    const FLAT: f64 = 1e-12;
    let mut rays: Vec<[f64; 2]> = Vec::new();
    for (i, g) in gens.iter().enumerate() {
        if g[2].abs() <= FLAT {
            rays.push([g[0], g[1]]);
            continue;
        }
        for h in &gens[i + 1..] {
            if g[2] * h[2] < 0.0 {
                let (wg, wh) = (h[2].abs(), g[2].abs());
                rays.push([wg * g[0] + wh * h[0], wg * g[1] + wh * h[1]]);
            }
        }
    }
    let rays: Vec<[f64; 2]> = rays
        .into_iter()
        .filter_map(|r| {
            let n = r[0].hypot(r[1]);
            (n > FLAT).then(|| [r[0] / n, r[1] / n])
        })
        .collect();
    let mean = rays
        .iter()
        .fold([0.0, 0.0], |m, r| [m[0] + r[0], m[1] + r[1]]);
    let n = mean[0].hypot(mean[1]);
    if n <= 1e-9 {
        return None;
    }
    let mean = [mean[0] / n, mean[1] / n];
    // Signed angles from the mean: the slice is pointed when its extreme
    // rays are less than half a turn apart.
    let angle =
        |r: &[f64; 2]| (mean[0] * r[1] - mean[1] * r[0]).atan2(mean[0] * r[0] + mean[1] * r[1]);
    let mut lo = (f64::INFINITY, [0.0; 2]);
    let mut hi = (f64::NEG_INFINITY, [0.0; 2]);
    for r in &rays {
        let a = angle(r);
        if a < lo.0 {
            lo = (a, *r);
        }
        if a > hi.0 {
            hi = (a, *r);
        }
    }
    (hi.0 - lo.0 < std::f64::consts::PI - 1e-6).then_some([lo.1, hi.1])
}

/// Whether `t` lies strictly inside the wedge from `a` counter-clockwise
/// to `b` (less than half a turn).
fn inside_wedge(a: [f64; 2], b: [f64; 2], t: [f64; 2]) -> bool {
    let cross = |u: [f64; 2], v: [f64; 2]| u[0] * v[1] - u[1] * v[0];
    t[0].hypot(t[1]) > 1e-12 && cross(a, t) > 0.0 && cross(t, b) > 0.0
}

/// How far a push may reach: across the object and half a turn.
pub(super) fn reach(space: &Space) -> f64 {
    space.task.object.polygon.diameter() + std::f64::consts::PI * space.metric.length
}

/// Poses from which one straight push reaches the goal.
pub(super) fn backward_fan(
    space: &Space,
    settings: LongPushSettings,
    rng: &mut dyn RngCore,
    watch: &mut Watch,
) -> Vec<Backward> {
    let goal = space.goal.pose;
    let start = space.task.start;
    let reach = reach(space);
    let mut out = Vec::new();
    for &j in &space.usable {
        // A part of many faces spends seconds here: the time limit and
        // Ctrl-C are heard between pushers.
        if watch.stop() {
            break;
        }
        // Backwards, the search would like to come from the start.
        let aim = start.twist_to(goal);
        // One random mixture fewer: the backward fan is paid for before
        // the first layer, by every task.
        let random = settings.random_directions.saturating_sub(1);
        for d in fan(space, goal, j, aim, random, settings.translations, rng) {
            let s = longest(space, goal, d, j, reach, true);
            if s < 1e-6 * reach {
                continue;
            }
            for f in [1.0, 0.5] {
                let w = d.scale(s * f);
                out.push(Backward {
                    q: goal.step(w.scale(-1.0)),
                    pusher: j,
                    twist: w,
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn cross(u: [f64; 2], v: [f64; 2]) -> f64 {
        u[0] * v[1] - u[1] * v[0]
    }

    #[test]
    fn the_translation_wedge_of_a_cone_about_the_x_z_quadrant_is_that_quadrant() {
        // Two generators either side of ω = 0 along x, two along z.
        let gens = [
            [1.0, 0.0, 1.0],
            [1.0, 0.0, -1.0],
            [0.0, 1.0, 2.0],
            [0.0, 1.0, -0.5],
        ];
        let [a, b] = translation_wedge(&gens).expect("a pointed slice");
        assert!((a[0] - 1.0).abs() < 1e-12 && a[1].abs() < 1e-12, "{a:?}");
        assert!(b[0].abs() < 1e-12 && (b[1] - 1.0).abs() < 1e-12, "{b:?}");
        assert!(inside_wedge(a, b, [1.0, 1.0]));
        assert!(!inside_wedge(a, b, [-1.0, 1.0]));
    }

    #[test]
    fn a_cone_that_always_turns_has_no_translation_wedge() {
        let gens = [[1.0, 0.0, 0.5], [0.0, 1.0, 0.1], [-1.0, 0.5, 2.0]];
        assert!(translation_wedge(&gens).is_none());
    }

    #[test]
    fn a_slice_of_half_the_plane_or_more_is_not_a_wedge() {
        let gens = [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        assert!(translation_wedge(&gens).is_none());
    }

    proptest! {
        /// Every pure translation in the cone (a non-negative mixture of its
        /// generators with `ω = 0`) lies within the wedge, and the wedge's
        /// edges are such translations.
        #[test]
        fn every_translation_in_the_cone_lies_in_its_wedge(
            gens in prop::collection::vec(
                (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0).prop_map(|(a, b, c)| [a, b, c]),
                3..7,
            ),
            weights in prop::collection::vec(0.0f64..1.0, 7),
        ) {
            let Some([a, b]) = translation_wedge(&gens) else {
                return Ok(());
            };
            // A mixture, then one generator on the other side of ω = 0
            // added until ω vanishes.
            let mut v = [0.0; 3];
            for (g, w) in gens.iter().zip(&weights) {
                for k in 0..3 {
                    v[k] += w * g[k];
                }
            }
            let other = gens.iter().find(|g| g[2] * v[2] < 0.0);
            if v[2].abs() > 1e-12 {
                let Some(g) = other else { return Ok(()) };
                let t = v[2].abs() / g[2].abs();
                for k in 0..3 {
                    v[k] += t * g[k];
                }
            }
            let t = [v[0], v[1]];
            let n = t[0].hypot(t[1]);
            prop_assume!(n > 1e-6);
            let t = [t[0] / n, t[1] / n];
            prop_assert!(cross(a, t) >= -1e-9 && cross(t, b) >= -1e-9, "{t:?} outside {a:?}..{b:?}");
            prop_assert!(cross(a, b) >= -1e-12, "the wedge turns counter-clockwise from a to b");
        }
    }
}
