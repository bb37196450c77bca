//! Unit-step propagation (OMPL's `StatePropagator`): from a tree node and
//! the twist towards the sample, the twist and pusher of the new edge. One
//! propagator per [`Propagation`] mode, chosen from the settings.

mod robust;
mod sampled;

use super::settings::{Propagation, PropagationSettings};
use super::space::Space;
use super::termination::Watch;
use crate::se2::{Pose, Twist};
use rand::RngCore;

/// A unit step to propagate: from `q` (whose edge from its parent used
/// `parent_pusher`) along `v` towards `q_sample = q · exp(v)`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct UnitStep {
    pub q: Pose,
    pub parent_pusher: Option<usize>,
    pub v: Twist,
    pub q_sample: Pose,
}

/// One mode of propagation.
pub(crate) trait Propagator: std::fmt::Debug + Send + Sync {
    /// The pusher and twist of a new edge for `step`, or `None` when no
    /// valid push exists (or `watch` asks to stop).
    fn propagate(
        &self,
        space: &Space,
        step: UnitStep,
        rng: &mut dyn RngCore,
        watch: &mut Watch<'_>,
    ) -> Option<(usize, Twist)>;

    /// Whether straight pushes of any length (direct connections,
    /// shortcuts) are part of this mode. They rely on exact validation
    /// along a push, so only the robust-cone mode has them (the prior
    /// planners have neither).
    fn straight_pushes(&self) -> bool;
}

/// The propagator of `settings.mode`.
pub(crate) fn for_settings(settings: &PropagationSettings) -> Box<dyn Propagator> {
    match settings.mode {
        Propagation::RobustCones => Box::new(robust::RobustPush {
            min_step_fraction: settings.min_step_fraction,
            step: settings.step,
        }),
        Propagation::SampledDynamics | Propagation::BoxCones => Box::new(sampled::SampledPush {
            samples_per_pusher: settings.sampled.samples_per_pusher,
            sample_spread: settings.sampled.sample_spread,
        }),
    }
}
