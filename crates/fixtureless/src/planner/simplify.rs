//! Path simplification (OMPL's `PathSimplifier`, beyond the paper): pushes
//! merged into straight single-pusher pushes where one pusher's cone allows
//! it, greedily and farthest first; the result is kept only when it is
//! cheaper.

use super::space::Space;
use super::termination::Watch;
use crate::model::{plan_cost, PlanStep};
use crate::se2::Pose;

/// The shortcut plan of `steps`, or `steps` when none is cheaper (or
/// `watch` asks to stop).
pub(crate) fn shortcut(space: &Space, steps: &[PlanStep], watch: &mut Watch<'_>) -> Vec<PlanStep> {
    if steps.len() < 2 {
        return steps.to_vec();
    }
    let poses: Vec<Pose> = std::iter::once(steps[0].from)
        .chain(steps.iter().map(|s| s.to))
        .collect();
    let k = poses.len() - 1;
    let mut out: Vec<PlanStep> = Vec::new();
    let mut i = 0;
    while i < k {
        if watch.stop_now() {
            return steps.to_vec();
        }
        let prev = out.last().map(|s| s.pusher);
        let mut taken = None;
        for m in ((i + 1)..=k).rev() {
            if m == i + 1 {
                break; // keep the original step
            }
            if let Some((j, w, _)) =
                space.connect(poses[i], prev.or(Some(steps[i].pusher)), poses[m])
            {
                taken = Some((m, j, w));
                break;
            }
        }
        match taken {
            Some((m, j, w)) => {
                out.push(PlanStep {
                    pusher: j,
                    from: poses[i],
                    to: poses[m],
                    twist: w,
                });
                i = m;
            }
            None => {
                out.push(steps[i]);
                i += 1;
            }
        }
    }
    let old = plan_cost(steps.iter().map(|s| s.pusher));
    let new = plan_cost(out.iter().map(|s| s.pusher));
    if new < old {
        out
    } else {
        steps.to_vec()
    }
}
