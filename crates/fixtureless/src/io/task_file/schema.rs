//! The TOML task file as written by users (before validation).
//!
//! Unknown fields are rejected everywhere; see the README's task format.

use serde::Deserialize;

/// A whole task file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskFile {
    /// Task name, used in plans and reports.
    pub name: String,
    /// The held object.
    pub object: ObjectSection,
    /// The finger pads.
    pub fingers: FingersSection,
    /// The pushers (`[[pusher]]` tables).
    #[serde(default)]
    pub pusher: Vec<PusherSection>,
    /// Start and goal.
    pub task: TaskSection,
    /// Planner settings, kept as written for the planner to read.
    #[serde(default)]
    pub planner: Option<toml::Table>,
    /// The environment feature the plan is executed against.
    #[serde(default)]
    pub feature: Option<FeatureSection>,
}

/// `[feature]`: a horizontal ledge whose top surface is `z = 0` in the world.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeatureSection {
    /// World position of the ledge's top centre `[x, z]`, mm; default `[0, 0]`.
    pub position: Option<[f64; 2]>,
    /// Ledge width, mm; default: wide enough for every line pusher.
    pub width: Option<f64>,
}

/// `[object]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSection {
    /// Vertices `[x, z]` in mm, counter-clockwise as drawn.
    pub polygon: Vec<[f64; 2]>,
    /// Centre of mass in O, mm; default the area centroid.
    pub center_of_mass: Option<[f64; 2]>,
    /// Mass, kg (never used by the robust planner).
    pub mass: Option<f64>,
    /// `L` of the distance metric, mm; default the radius of gyration.
    pub characteristic_length: Option<f64>,
    /// Thickness between the jaws, mm.
    pub thickness: Option<f64>,
}

/// `[fingers]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FingersSection {
    /// Pad radius, mm.
    pub radius: f64,
    /// Pressure constant `c`; default 0.6.
    pub pressure_constant: Option<f64>,
    /// Finger friction `μ_c` (never used by the robust planner).
    pub friction: Option<f64>,
    /// Grasp force per finger, N (never used by the robust planner).
    pub grasp_force: Option<f64>,
}

/// One `[[pusher]]`: either `a` and `b` (line) or `point` and `normal`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PusherSection {
    /// Unique name.
    pub name: String,
    /// Line pusher: first endpoint.
    pub a: Option<[f64; 2]>,
    /// Line pusher: second endpoint.
    pub b: Option<[f64; 2]>,
    /// Point pusher: the contact point.
    pub point: Option<[f64; 2]>,
    /// Point pusher: the inward normal.
    pub normal: Option<[f64; 2]>,
    /// Pusher friction `μ_p`.
    pub friction: f64,
}

/// `[task]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskSection {
    /// Start configuration `[x mm, z mm, θ deg]`.
    pub start: [f64; 3],
    /// Goal configuration `[x mm, z mm, θ deg]`.
    pub goal: [f64; 3],
    /// mm; default 0.5.
    pub position_tolerance: Option<f64>,
    /// deg; default 0.5.
    pub angle_tolerance: Option<f64>,
}
