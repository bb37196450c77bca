//! The prior planners' propagation (stable prehensile pushing,
//! Chavan-Dafle & Rodriguez, ICRA 2018): `samples_per_pusher` twists per
//! pusher drawn around the desired one (the desired twist itself first),
//! kept when eq. (7) holds at the parent with the gripper upright; the one
//! whose end pose is nearest `q_sample` wins, once it holds all along the
//! step with the pad on the object. Box cones use the same sampling, with
//! eq. (7) at every corner of the `[uncertainty]` box and the pusher's
//! normal up.

use super::{Propagator, UnitStep};
use crate::cone::MEMBERSHIP_TOLERANCE;
use crate::model::PushModel;
use crate::planner::space::Space;
use crate::planner::termination::Watch;
use crate::se2::Twist;
use rand::{Rng, RngCore};

#[derive(Debug, Clone)]
pub(crate) struct SampledPush {
    pub samples_per_pusher: usize,
    pub sample_spread: f64,
}

impl Propagator for SampledPush {
    fn propagate(
        &self,
        space: &Space,
        step: UnitStep,
        rng: &mut dyn RngCore,
        watch: &mut Watch<'_>,
    ) -> Option<(usize, Twist)> {
        let UnitStep {
            q,
            v,
            q_sample,
            parent_pusher,
        } = step;
        if !matches!(
            space.model,
            PushModel::StablePush(_) | PushModel::BoxCones(_)
        ) {
            return None;
        }
        let metric = &space.metric;
        let len = metric.twist_norm(v);
        let spread = self.sample_spread * len;
        let spread_w = spread / metric.length;
        let mut passing: Vec<(f64, usize, Twist)> = Vec::new();
        for &j in &space.usable {
            if !space.may_switch(q, parent_pusher, j) {
                continue;
            }
            let pusher = space.pusher(j);
            for k in 0..self.samples_per_pusher {
                if watch.stop() {
                    return None;
                }
                let cand = if k == 0 {
                    v
                } else {
                    Twist::new(
                        v.vx + rng.gen_range(-spread..=spread),
                        v.vz + rng.gen_range(-spread..=spread),
                        v.omega + rng.gen_range(-spread_w..=spread_w),
                    )
                };
                let m = space
                    .validator
                    .model_margin_at(q, cand, 0.0, pusher, space.model)
                    .unwrap_or(f64::NEG_INFINITY);
                if m >= -MEMBERSHIP_TOLERANCE {
                    passing.push((metric.distance(q.step(cand), q_sample), j, cand));
                }
            }
        }
        passing.sort_by(|a, b| a.0.total_cmp(&b.0));
        passing.into_iter().take(3).find_map(|(_, j, cand)| {
            let ok = space
                .validator
                .check_push_and_pad(q, cand, space.pusher(j), space.model)
                .is_ok();
            ok.then_some((j, cand))
        })
    }

    fn straight_pushes(&self) -> bool {
        false
    }
}
