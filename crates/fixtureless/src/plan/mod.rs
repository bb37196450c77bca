//! Plans: the JSON file format other tools read, and its independent
//! verification ([`verify`]).

mod verify;

pub use verify::{verify, VerifyReport};

mod sweep;
pub use sweep::{sweep, SweepGrid, SweepReport, SweepStep};

use crate::dynamics::PhysicalParameters;
use crate::planner::{pusher_switches, PlanStep, PlannerOutcome, Propagation};
use crate::se2::{Pose, Twist};
use crate::task::Task;
use serde::{Deserialize, Serialize};

/// Planning statistics of a plan file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanStats {
    /// Wall-clock planning time, seconds (the only field that differs
    /// between runs with the same task and seed).
    pub plan_time_s: f64,
    /// Planner iterations.
    pub iterations: u64,
    /// Nodes in the search tree.
    pub nodes: usize,
}

/// One push in a plan file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    /// Pusher name.
    pub pusher: String,
    /// `[x mm, z mm, θ deg]` before the push.
    pub from: [f64; 3],
    /// `[x mm, z mm, θ deg]` after it.
    pub to: [f64; 3],
    /// Body twist `log(from⁻¹ · to)`, `[v_x, v_z, ω rad]`.
    pub twist: [f64; 3],
}

/// A plan as written by `fixtureless plan --json` / `-o`:
///
/// ```json
/// {"task": "square-prism-offset", "solved": true, "seed": 1,
///  "stats": {"plan_time_s": 0.0012, "iterations": 85, "nodes": 60},
///  "cost": 2.9, "pusher_switches": 0,
///  "steps": [{"pusher": "left", "from": [x, z, theta_deg], "to": [x, z, theta_deg],
///             "twist": [vx, vz, omega_rad]}]}
/// ```
///
/// An unsolved plan also carries `status` (why) and `closest` (the pose
/// reached nearest the goal; `steps` then lead there). A plan of the
/// sampled-dynamics propagation also records `"propagation":
/// "sampled-dynamics"` and the `parameters` it assumed; robust plans assume
/// none and carry neither field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanFile {
    /// Task name.
    pub task: String,
    /// Whether the plan reaches the goal.
    pub solved: bool,
    /// Planner seed.
    pub seed: u64,
    /// Planning statistics.
    pub stats: PlanStats,
    /// Plan cost (DESIGN §6).
    pub cost: f64,
    /// Changes of pusher between consecutive steps.
    pub pusher_switches: usize,
    /// The pushes.
    pub steps: Vec<StepRecord>,
    /// Why the planner stopped, for unsolved plans.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub status: Option<String>,
    /// The pose reached nearest the goal, for unsolved plans.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closest: Option<[f64; 3]>,
    /// `"sampled-dynamics"` for plans of the prior planners' propagation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub propagation: Option<Propagation>,
    /// The parameters a sampled-dynamics plan assumed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parameters: Option<ParametersRecord>,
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

impl PlanFile {
    /// The plan file of a planner outcome.
    pub fn from_outcome(task: &Task, seed: u64, outcome: &PlannerOutcome) -> Self {
        let solved = outcome.status.is_solved();
        PlanFile {
            task: task.name.clone(),
            solved,
            seed,
            stats: PlanStats {
                plan_time_s: outcome.plan_time_s,
                iterations: outcome.iterations,
                nodes: outcome.nodes,
            },
            cost: round_cost(outcome.cost),
            pusher_switches: pusher_switches(outcome.steps.iter().map(|s| s.pusher)),
            steps: outcome
                .steps
                .iter()
                .map(|s| StepRecord::from_step(task, s))
                .collect(),
            status: (!solved).then(|| outcome.status.as_str().to_string()),
            closest: (!solved).then(|| outcome.closest.to_mm_deg()),
            propagation: (outcome.propagation == Propagation::SampledDynamics)
                .then_some(Propagation::SampledDynamics),
            parameters: outcome.parameters.map(ParametersRecord::from),
        }
    }

    /// The propagation the plan was made with (robust cones when absent).
    pub fn propagation(&self) -> Propagation {
        self.propagation.unwrap_or_default()
    }

    /// Reads a plan file; errors name the file.
    pub fn load(path: &std::path::Path) -> Result<PlanFile, String> {
        let name = path.display();
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{name}: cannot read the file: {e}"))?;
        serde_json::from_str(&text).map_err(|e| format!("{name}: not a plan file: {e}"))
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("plans serialise");
        s.push('\n');
        s
    }
}

/// Costs are sums of 0.1 and 1: round away the floating-point dust.
fn round_cost(c: f64) -> f64 {
    (c * 1e9).round() / 1e9
}

impl StepRecord {
    /// The record of a planner step.
    pub fn from_step(task: &Task, s: &PlanStep) -> Self {
        StepRecord {
            pusher: task.pushers[s.pusher].name().to_string(),
            from: s.from.to_mm_deg(),
            to: s.to.to_mm_deg(),
            twist: s.twist.to_array(),
        }
    }

    /// `from` as a pose.
    pub fn from_pose(&self) -> Pose {
        Pose::from_mm_deg(self.from)
    }

    /// `to` as a pose.
    pub fn to_pose(&self) -> Pose {
        Pose::from_mm_deg(self.to)
    }

    /// The twist.
    pub fn twist(&self) -> Twist {
        Twist::from_array(self.twist)
    }
}
