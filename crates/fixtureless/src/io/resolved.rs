//! The validated, resolved task as JSON (`fixtureless check TASK --json`):
//! every value the project will use, defaults filled in — centre of mass,
//! `L`, every pusher with its geometry, normal, friction and balance, the
//! ledge, the planner settings. Other tools (the MuJoCo replay in `sim/`)
//! read this instead of parsing the TOML themselves.

use crate::contact::PusherGeometry;
use crate::model::{describe_balance, not_provided, Feature, PadFit, Task};
use crate::planner::PlannerSettings;
use serde::Serialize;

/// The resolved task.
#[derive(Debug, Clone, Serialize)]
pub struct ResolvedTask {
    /// Task name.
    pub name: String,
    /// Where it was read from.
    pub source: String,
    /// The object.
    pub object: ResolvedObject,
    /// The pads.
    pub fingers: ResolvedFingers,
    /// Every pusher, in file order.
    pub pushers: Vec<ResolvedPusher>,
    /// Start `[x mm, z mm, θ deg]`.
    pub start: [f64; 3],
    /// Goal `[x mm, z mm, θ deg]` (for a goal region: the pose planned
    /// towards).
    pub goal: [f64; 3],
    /// `[task] goal_region`, when given: `{"x": [min, max], "z": [min,
    /// max], "theta": [min, max]}` (mm, mm, deg).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goal_region: Option<ResolvedGoalRegion>,
    /// Goal position tolerance, mm.
    pub position_tolerance: f64,
    /// Goal angle tolerance, degrees.
    pub angle_tolerance: f64,
    /// The pad at the start.
    pub start_fit: ResolvedFit,
    /// The pad at the goal.
    pub goal_fit: ResolvedFit,
    /// The feature, for a task with one (defaults filled in; as earlier
    /// versions wrote it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feature: Option<Feature>,
    /// Every feature (defaults filled in), in the task's order.
    pub features: Vec<Feature>,
    /// `[uncertainty]` (defaults filled in).
    pub uncertainty: ResolvedUncertainty,
    /// The planner settings (defaults filled in).
    pub planner: PlannerSettings,
    /// Warnings (pushers left out of robust planning).
    pub warnings: Vec<String>,
}

/// What the task knows only to within bounds.
#[derive(Debug, Clone, Serialize)]
pub struct ResolvedUncertainty {
    /// How far gravity may be off its planned direction, degrees (0 when
    /// the file gives none).
    pub orientation_error: f64,
    /// The `[uncertainty]` mass range, kg, when given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<[f64; 2]>,
    /// The grasp force range, N, when given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grasp_force: Option<[f64; 2]>,
    /// The finger friction range, when given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub finger_friction: Option<[f64; 2]>,
}

/// The object.
#[derive(Debug, Clone, Serialize)]
pub struct ResolvedObject {
    /// Vertices `[x, z]`, mm, counter-clockwise.
    pub polygon: Vec<[f64; 2]>,
    /// The holes' vertices, each counter-clockwise (absent without holes).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub holes: Vec<Vec<[f64; 2]>>,
    /// Area, mm².
    pub area: f64,
    /// Centre of mass in O, mm.
    pub center_of_mass: [f64; 2],
    /// Whether the file gave it (else the area centroid).
    pub center_of_mass_given: bool,
    /// `L` of the metric, mm.
    pub characteristic_length: f64,
    /// Whether the file gave it (else the radius of gyration).
    pub characteristic_length_given: bool,
    /// Mass, kg.
    pub mass: Option<f64>,
    /// Thickness between the jaws, mm.
    pub thickness: Option<f64>,
}

/// The pads.
#[derive(Debug, Clone, Serialize)]
pub struct ResolvedFingers {
    /// Pad radius, mm.
    pub radius: f64,
    /// Pressure constant `c`.
    pub pressure_constant: f64,
    /// Finger friction `μ_c`.
    pub friction: Option<f64>,
    /// Grasp force, N.
    pub grasp_force: Option<f64>,
}

/// One pusher.
#[derive(Debug, Clone, Serialize)]
pub struct ResolvedPusher {
    /// Its name.
    pub name: String,
    /// The name of the feature it rests on (`[[feature]]`); absent for a
    /// task's single unnamed ledge.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feature: Option<String>,
    /// `line` or `point`.
    pub kind: &'static str,
    /// Its contact points in O (`a`, `b` for a line; the point).
    pub contacts: Vec<[f64; 2]>,
    /// Inward unit normal.
    pub normal: [f64; 2],
    /// Unit tangent.
    pub tangent: [f64; 2],
    /// Pusher friction `μ_p` the mechanics uses (the interval's low end
    /// when the task gave one).
    pub friction: f64,
    /// The interval `[low, high]` the task gave, when it gave one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub friction_range: Option<[f64; 2]>,
    /// Gravity-balanced (usable robustly).
    pub balanced: bool,
    /// The balance offset, mm (see `GravityBalance::offset`).
    pub balance_offset: f64,
    /// The balance, as a sentence.
    pub balance: String,
    /// The largest gripper orientation error (deg) it tolerates while
    /// balancing gravity alone; `null` when it does not balance it.
    pub orientation_tolerance_deg: Option<f64>,
    /// Whether the feature can provide it (a flat ledge: a face that rests
    /// on it with the object clear of it).
    pub provided: bool,
    /// Why not, when it cannot.
    pub not_provided: Option<String>,
}

/// The pad at a configuration.
#[derive(Debug, Clone, Serialize)]
pub struct ResolvedFit {
    /// Finger centre in O, mm.
    pub finger_center: [f64; 2],
    /// Pad rim to boundary, mm.
    pub clearance: f64,
}

impl From<PadFit> for ResolvedFit {
    fn from(f: PadFit) -> Self {
        ResolvedFit {
            finger_center: f.finger_center,
            clearance: f.clearance,
        }
    }
}

/// A goal region in the resolved task.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResolvedGoalRegion {
    /// `[min, max]`, mm.
    pub x: [f64; 2],
    /// `[min, max]`, mm.
    pub z: [f64; 2],
    /// `[min, max]`, degrees.
    pub theta: [f64; 2],
}

impl From<&crate::model::GoalBox> for ResolvedGoalRegion {
    fn from(b: &crate::model::GoalBox) -> Self {
        ResolvedGoalRegion {
            x: b.x,
            z: b.z,
            theta: [b.theta[0].to_degrees(), b.theta[1].to_degrees()],
        }
    }
}

impl ResolvedTask {
    /// The resolved form of `task` with the settings of its file.
    pub fn new(task: &Task, settings: &PlannerSettings) -> Self {
        let o = &task.object;
        let f = &task.fingers;
        ResolvedTask {
            name: task.name.clone(),
            source: task.source.clone(),
            object: ResolvedObject {
                polygon: o.polygon.vertices().to_vec(),
                holes: o
                    .polygon
                    .holes()
                    .iter()
                    .map(|h| h.vertices().to_vec())
                    .collect(),
                area: o.polygon.area(),
                center_of_mass: o.center_of_mass,
                center_of_mass_given: o.center_of_mass_given,
                characteristic_length: o.characteristic_length,
                characteristic_length_given: o.characteristic_length_given,
                mass: o.mass,
                thickness: o.thickness,
            },
            fingers: ResolvedFingers {
                radius: f.radius,
                pressure_constant: f.pressure_constant,
                friction: f.friction,
                grasp_force: f.grasp_force,
            },
            pushers: task
                .pushers
                .iter()
                .enumerate()
                .map(|(j, p)| {
                    let b = task.balance(j);
                    let why = not_provided(task, j);
                    ResolvedPusher {
                        name: p.name().to_string(),
                        feature: task.feature_of(p).name.clone(),
                        kind: match p.geometry() {
                            PusherGeometry::Line { .. } => "line",
                            PusherGeometry::Point { .. } => "point",
                        },
                        contacts: p.contacts(),
                        normal: p.normal(),
                        tangent: p.tangent(),
                        friction: p.friction(),
                        friction_range: p.friction_range(),
                        balanced: b.balanced,
                        balance_offset: b.offset,
                        balance: describe_balance(p, b),
                        orientation_tolerance_deg: task
                            .orientation_tolerance(j)
                            .map(f64::to_degrees),
                        provided: why.is_none(),
                        not_provided: why,
                    }
                })
                .collect(),
            start: task.start.to_mm_deg(),
            goal: task.goal.to_mm_deg(),
            goal_region: task.goal_box.as_ref().map(ResolvedGoalRegion::from),
            position_tolerance: task.position_tolerance,
            angle_tolerance: task.angle_tolerance.to_degrees(),
            start_fit: task.pad_fit(task.start).into(),
            goal_fit: task.pad_fit(task.goal).into(),
            feature: (task.features.len() == 1).then(|| task.features[0].clone()),
            features: task.features.clone(),
            uncertainty: ResolvedUncertainty {
                orientation_error: task.orientation_error.to_degrees(),
                mass: task.uncertainty.mass,
                grasp_force: task.uncertainty.grasp_force,
                finger_friction: task.uncertainty.finger_friction,
            },
            planner: settings.clone(),
            warnings: task.warnings(),
        }
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("tasks serialise");
        s.push('\n');
        s
    }
}
