//! The parameters a plan records: the box of a box-cones plan and the
//! point of a sampled-dynamics plan.

use crate::dynamics::PhysicalParameters;
use serde::{Deserialize, Serialize};

/// The box a box-cones plan holds over: each `[low, high]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintyRecord {
    /// Object mass, kg.
    pub mass: [f64; 2],
    /// Grasp force, N.
    pub grasp_force: [f64; 2],
    /// Finger friction.
    pub finger_friction: [f64; 2],
}

impl From<crate::dynamics::ParameterBox> for UncertaintyRecord {
    fn from(b: crate::dynamics::ParameterBox) -> Self {
        UncertaintyRecord {
            mass: b.mass,
            grasp_force: b.grasp_force,
            finger_friction: b.finger_friction,
        }
    }
}

impl From<UncertaintyRecord> for crate::dynamics::ParameterBox {
    fn from(b: UncertaintyRecord) -> Self {
        crate::dynamics::ParameterBox {
            mass: b.mass,
            grasp_force: b.grasp_force,
            finger_friction: b.finger_friction,
        }
    }
}

/// Mass (kg), grasp force (N) and finger friction a plan assumed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParametersRecord {
    /// Object mass, kg.
    pub mass: f64,
    /// Grasp force, N.
    pub grasp_force: f64,
    /// Finger friction coefficient.
    pub finger_friction: f64,
}

impl From<PhysicalParameters> for ParametersRecord {
    fn from(p: PhysicalParameters) -> Self {
        ParametersRecord {
            mass: p.mass,
            grasp_force: p.grasp_force,
            finger_friction: p.finger_friction,
        }
    }
}

impl From<ParametersRecord> for PhysicalParameters {
    fn from(p: ParametersRecord) -> Self {
        PhysicalParameters {
            mass: p.mass,
            grasp_force: p.grasp_force,
            finger_friction: p.finger_friction,
        }
    }
}
