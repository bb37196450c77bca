//! The paper's `robust_push` (Alg. 1): the twist towards the sample if a
//! usable pusher's robust motion cone contains it, else its weighted
//! projection onto the nearest cone (ties towards the parent's pusher);
//! then pulled towards the cone's interior until the whole step is valid.

use super::{Propagator, UnitStep};
use crate::planner::space::Space;
use crate::planner::termination::Watch;
use crate::se2::Twist;
use rand::RngCore;

#[derive(Debug, Clone)]
pub(crate) struct RobustPush {
    /// Reject projected twists shorter than this fraction of the step.
    pub min_step_fraction: f64,
    /// The unit step, mm (for the tie tolerance).
    pub step: f64,
}

impl Propagator for RobustPush {
    fn propagate(
        &self,
        space: &Space,
        step: UnitStep,
        _rng: &mut dyn RngCore,
        _watch: &mut Watch<'_>,
    ) -> Option<(usize, Twist)> {
        let UnitStep {
            q,
            v,
            parent_pusher,
            ..
        } = step;
        let metric = &space.metric;
        let min_len = self.min_step_fraction * metric.twist_norm(v);
        let mut best: Option<(usize, Twist, f64)> = None;
        for &j in &space.usable {
            let cone = space.validator.cone(space.pusher(j), q);
            let pr = cone.project(v, metric);
            if metric.twist_norm(pr.twist) < min_len {
                continue;
            }
            let tie = 1e-9 * self.step;
            let better = match best {
                None => true,
                Some((bj, _, bd)) => {
                    pr.distance < bd - tie
                        || (pr.distance <= bd + tie
                            && Some(j) == parent_pusher
                            && Some(bj) != parent_pusher)
                }
            };
            if better {
                best = Some((j, pr.twist, pr.distance));
            }
        }
        let (j, twist, _) = best?;
        let pusher = space.pusher(j);
        let cone = space.validator.cone(pusher, q);
        for blend in [0.0, 0.05, 0.2, 0.5] {
            let cand = cone.toward_interior(twist, blend, metric);
            if space.validator.check_motion(q, cand, pusher).is_ok() {
                return Some((j, cand));
            }
        }
        None
    }

    fn straight_pushes(&self) -> bool {
        true
    }
}
