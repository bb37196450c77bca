//! Single-pusher fans: directions in a pusher's robust motion cone, and the
//! longest valid straight push along each, forwards from a pose or
//! backwards into the goal.

use super::super::space::Space;
use super::{Backward, LongPushSettings};
use crate::model::{KnownPush, PushAndPad, PushModel};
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
const INWARD: f64 = 0.12;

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
        if !space.validator.state_valid(q0) {
            return Err(at(0.0));
        }
        let known = if len <= push_held && (model_known || space.model == PushModel::RobustCone) {
            KnownPush::Push
        } else if model_known {
            KnownPush::Model
        } else {
            KnownPush::Nothing
        };
        let result =
            space
                .validator
                .check_part_push_and_pad(q0, w, space.pusher(j), space.model, known);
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
    rng: &mut dyn RngCore,
) -> Vec<Twist> {
    let metric = &space.metric;
    let cone = space.validator.cone(space.pusher(j), q);
    let unit = |v: [f64; 3]| {
        let n = metric.twist_norm(Twist::from_array(v));
        (n > 1e-12).then(|| [v[0] / n, v[1] / n, v[2] / n])
    };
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
        for d in fan(space, goal, j, aim, random, rng) {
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
