//! The plan file (`plan.json`): the JSON other tools read. Pusher names
//! and degrees are converted to indices and radians here, once
//! ([`PlanFile::resolve`]); every algorithm then works on the in-memory
//! [`Plan`].

use crate::error::Error;
use crate::limits::printable;
use crate::model::{Plan, PlanStep, Propagation, Task};
use crate::planner::PlannerOutcome;
use crate::se2::{Pose, Twist};
use serde::{Deserialize, Serialize};

mod check;
mod records;
pub use records::{ParametersRecord, UncertaintyRecord};

/// Planning statistics of a plan file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
///  "cost": 2.9, "pusher_switches": 0, "switch_lower_bound": 0, "cone_margin": 0.2,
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
#[serde(deny_unknown_fields)]
pub struct PlanFile {
    /// Task name.
    pub task: String,
    /// Whether the plan reaches the goal.
    pub solved: bool,
    /// Planner seed.
    pub seed: u64,
    /// Planning statistics.
    pub stats: PlanStats,
    /// Plan cost ([`crate::model::plan_cost`]).
    pub cost: f64,
    /// Changes of pusher between consecutive steps.
    pub pusher_switches: usize,
    /// The fewest switches any plan to the goal needs, as the planner
    /// proved it ([`crate::planner::PlannerOutcome::switch_lower_bound`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub switch_lower_bound: Option<usize>,
    /// The cone margin every push keeps (the planner's `cone_margin`,
    /// [`crate::contact::Pusher::with_margin`]); absent: no claim, as in
    /// files of earlier versions. `verify` checks it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cone_margin: Option<f64>,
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
    /// The box of parameters a box-cones plan holds over.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<UncertaintyRecord>,
}

impl PlanFile {
    /// The plan file of a planner outcome.
    pub fn from_outcome(task: &Task, seed: u64, outcome: &PlannerOutcome) -> Self {
        let solved = outcome.status.is_solved();
        let plan = &outcome.plan;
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
            pusher_switches: plan.pusher_switches(),
            switch_lower_bound: Some(outcome.switch_lower_bound),
            cone_margin: (solved && outcome.cone_margin > 0.0).then_some(outcome.cone_margin),
            steps: plan
                .steps
                .iter()
                .map(|s| StepRecord::from_step(task, s))
                .collect(),
            status: (!solved).then(|| outcome.status.as_str().to_string()),
            closest: (!solved).then(|| outcome.closest.to_mm_deg()),
            propagation: (plan.propagation() != Propagation::RobustCones)
                .then_some(plan.propagation()),
            parameters: plan.parameters().map(ParametersRecord::from),
            uncertainty: plan.uncertainty().map(UncertaintyRecord::from),
        }
    }

    /// The propagation the plan was made with (robust cones when absent).
    pub fn propagation(&self) -> Propagation {
        self.propagation.unwrap_or_default()
    }

    /// Reads a plan file (at most [`crate::limits::MAX_FILE_BYTES`]);
    /// errors name the file.
    pub fn load(path: &std::path::Path) -> Result<PlanFile, Error> {
        let name = path.display().to_string();
        let text =
            super::read_text(path).map_err(|problem| Error::plan_file(&name, "", problem))?;
        PlanFile::from_json(&text, &name)
    }

    /// Parses a plan from JSON text; `source` names it in messages. Unknown
    /// fields are refused, and so are names with control characters.
    pub fn from_json(text: &str, source: &str) -> Result<PlanFile, Error> {
        let plan: PlanFile = serde_json::from_str(text)
            .map_err(|e| Error::plan_file(source, "", format!("not a plan file: {e}")))?;
        if !printable(&plan.task) {
            return Err(Error::plan_file(
                source,
                "task",
                format!("{:?} contains control characters", plan.task),
            ));
        }
        if let Some(i) = plan.steps.iter().position(|s| !printable(&s.pusher)) {
            return Err(Error::plan_file(
                source,
                format!("steps[{i}].pusher"),
                format!("{:?} contains control characters", plan.steps[i].pusher),
            ));
        }
        Ok(plan)
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("plans serialise");
        s.push('\n');
        s
    }

    /// The in-memory plan: pusher names to the task's indices, degrees to
    /// radians. `source` names the file in the error of a step whose pusher
    /// the task does not have, or whose numbers are not finite.
    pub fn resolve(&self, task: &Task, source: &str) -> Result<Plan, Error> {
        let mut steps = Vec::with_capacity(self.steps.len());
        for (i, st) in self.steps.iter().enumerate() {
            let n = i + 1;
            if !st.is_finite() {
                return Err(Error::plan_file(
                    source,
                    format!("steps[{i}]"),
                    format!("step {n}: a number is not finite"),
                ));
            }
            let Some(j) = task.pusher_index(&st.pusher) else {
                return Err(Error::plan_file(
                    source,
                    format!("steps[{i}].pusher"),
                    format!("step {n}: the task has no pusher \"{}\"", st.pusher),
                ));
            };
            steps.push(st.to_step(j));
        }
        let model = self
            .model()
            .map_err(|problem| Error::plan_file(source, "propagation", problem))?;
        Ok(Plan {
            solved: self.solved,
            steps,
            model,
        })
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

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        self.from
            .iter()
            .chain(&self.to)
            .chain(&self.twist)
            .all(|x| x.is_finite())
    }

    /// The in-memory step, with the pusher's index `j`.
    pub fn to_step(&self, j: usize) -> PlanStep {
        PlanStep {
            pusher: j,
            from: self.from_pose(),
            to: self.to_pose(),
            twist: self.twist(),
        }
    }
}
