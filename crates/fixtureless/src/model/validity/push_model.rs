//! What makes a push valid, per propagation, and which way gravity points
//! while pushing.

use super::super::plan::Propagation;
use crate::dynamics::{ParameterBox, PhysicalParameters};

/// Which way gravity points in the object frame during a push.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GravityOrientation {
    /// The pusher's normal points straight up (robust plans): `ĝ = −n`.
    Balancing,
    /// The gripper stays upright (prior planners): `ĝ = R(θ)ᵀ (0, −1)`.
    Upright,
}

impl GravityOrientation {
    /// The orientation a plan of `propagation` pushes in.
    pub fn of(propagation: Propagation) -> Self {
        match propagation {
            Propagation::RobustCones | Propagation::BoxCones => GravityOrientation::Balancing,
            Propagation::SampledDynamics => GravityOrientation::Upright,
        }
    }

    /// `gravity-balancing` or `upright`.
    pub fn as_str(&self) -> &'static str {
        match self {
            GravityOrientation::Balancing => "gravity-balancing",
            GravityOrientation::Upright => "upright",
        }
    }
}

/// What makes a push valid: the one rule per propagation that the planner,
/// `verify` and `sweep` all apply.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PushModel {
    /// The twist stays in the pusher's robust motion cone (robust plans).
    RobustCone,
    /// Eq. (7) holds along the push for these parameters with the gripper
    /// upright (the prior planners' sampled dynamics).
    StablePush(PhysicalParameters),
    /// Eq. (7) holds along the push at every corner of the box, with the
    /// pusher's normal up (box cones).
    BoxCones(ParameterBox),
}

impl PushModel {
    /// Its propagation.
    pub fn propagation(&self) -> Propagation {
        match self {
            PushModel::RobustCone => Propagation::RobustCones,
            PushModel::StablePush(_) => Propagation::SampledDynamics,
            PushModel::BoxCones(_) => Propagation::BoxCones,
        }
    }

    /// The parameters it assumes (sampled dynamics).
    pub fn parameters(&self) -> Option<PhysicalParameters> {
        match self {
            PushModel::StablePush(p) => Some(*p),
            _ => None,
        }
    }

    /// The box it holds over (box cones).
    pub fn uncertainty(&self) -> Option<ParameterBox> {
        match self {
            PushModel::BoxCones(b) => Some(*b),
            _ => None,
        }
    }

    /// The model of a plan of `propagation` that assumes `parameters`;
    /// `None` for a sampled-dynamics plan without parameters (which cannot
    /// be checked).
    pub fn of(
        propagation: Propagation,
        parameters: Option<PhysicalParameters>,
        uncertainty: Option<ParameterBox>,
    ) -> Option<Self> {
        match propagation {
            Propagation::RobustCones => Some(PushModel::RobustCone),
            Propagation::SampledDynamics => parameters.map(PushModel::StablePush),
            Propagation::BoxCones => uncertainty.map(PushModel::BoxCones),
        }
    }
}
