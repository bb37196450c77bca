//! The planner settings as command-line flags (`plan`, `bench`, `map`):
//! each overrides the task file's `[planner]` value.

use anyhow::Result;
use clap::Args;
use fixtureless::planner::{Objective, PlannerSettings, Propagation, Stop};

/// Planner settings from the command line; each overrides the task file's
/// `[planner]` value.
#[derive(Debug, Clone, Default, Args)]
pub struct PlannerArgs {
    /// Unit-step propagation: robust motion cones (default), the prior
    /// planners' sampled dynamics (needs mass, grasp force, finger
    /// friction), or box cones (every pusher; needs the [uncertainty] box).
    #[arg(long, value_parser = ["robust-cones", "sampled-dynamics", "box-cones"])]
    pub propagation: Option<String>,
    /// Sampled dynamics: candidate twists per pusher and step.
    #[arg(long, allow_negative_numbers = true)]
    pub samples: Option<usize>,
    /// Unit step length, mm.
    #[arg(long, allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Probability of sampling the goal.
    #[arg(long, allow_negative_numbers = true)]
    pub goal_bias: Option<f64>,
    /// Iteration budget.
    #[arg(long, allow_negative_numbers = true)]
    pub max_iterations: Option<u64>,
    /// Time budget, seconds.
    #[arg(long, allow_negative_numbers = true)]
    pub time_limit: Option<f64>,
    /// Stop improving once the plan costs at most this.
    #[arg(long, allow_negative_numbers = true)]
    pub cost_threshold: Option<f64>,
    /// Initial T-RRT temperature.
    #[arg(long, allow_negative_numbers = true)]
    pub initial_temperature: Option<f64>,
    /// T-RRT temperature change factor (> 1).
    #[arg(long, allow_negative_numbers = true)]
    pub temperature_factor: Option<f64>,
    /// Rejected uphill moves before the temperature rises.
    #[arg(long, allow_negative_numbers = true)]
    pub max_failures: Option<u32>,
    /// RRT* neighbourhood radius, mm.
    #[arg(long, allow_negative_numbers = true)]
    pub neighbour_radius: Option<f64>,
    /// When to stop once a plan exists: the first plan, once improving
    /// gains nothing (default), or when the budget is spent (the switch
    /// count never rises with the budget).
    #[arg(long, value_parser = ["first", "converged", "budget"])]
    pub stop: Option<String>,
    /// What a better plan is: fewer switches (default) or fewer seconds of
    /// robot motion (execute's default speeds).
    #[arg(long, value_parser = ["switches", "robot-time"])]
    pub objective: Option<String>,
    /// Safety margin of every push, in [0, 0.5): pushes still stick with
    /// (1 - m) of each pusher's friction (0: the cones' boundary is
    /// allowed).
    #[arg(long, allow_negative_numbers = true)]
    pub cone_margin: Option<f64>,
    /// A larger margin tried first (then halved while above
    /// --cone-margin) for a plan with the proven fewest switches, in
    /// [0, 0.5) (not above --cone-margin: not tried).
    #[arg(long, allow_negative_numbers = true)]
    pub preferred_cone_margin: Option<f64>,
}

impl PlannerArgs {
    /// `settings` (a task file's, read from `source`) with these
    /// overrides, validated.
    pub fn apply(
        &self,
        settings: &PlannerSettings,
        source: &str,
        seed: Option<u64>,
    ) -> Result<PlannerSettings> {
        let mut s = settings.clone();
        macro_rules! set {
            ($($f:ident),*) => { $(if let Some(v) = self.$f { s.$f = v; })* };
        }
        set!(
            step,
            goal_bias,
            max_iterations,
            time_limit,
            cost_threshold,
            initial_temperature,
            temperature_factor,
            max_failures,
            neighbour_radius,
            cone_margin,
            preferred_cone_margin
        );
        if let Some(seed) = seed {
            s.seed = seed;
        }
        if let Some(p) = &self.propagation {
            s.propagation = match p.as_str() {
                "sampled-dynamics" => Propagation::SampledDynamics,
                "box-cones" => Propagation::BoxCones,
                _ => Propagation::RobustCones,
            };
        }
        if let Some(k) = self.samples {
            s.samples_per_pusher = k;
        }
        if let Some(o) = &self.objective {
            s.objective = match o.as_str() {
                "robot-time" => Objective::RobotTime,
                _ => Objective::Switches,
            };
        }
        if let Some(stop) = &self.stop {
            s.stop = match stop.as_str() {
                "first" => Stop::First,
                "budget" => Stop::Budget,
                _ => Stop::Converged,
            };
        }
        s.validate().map_err(|e| {
            let field = e.field();
            match flag_of(field) {
                Some(flag) => {
                    anyhow::anyhow!("--{flag} (or {field} in {source}): {}", e.problem())
                }
                None => anyhow::anyhow!("{source}: {field}: {}", e.problem()),
            }
        })?;
        Ok(s)
    }
}

/// The command-line flag of a `[planner]` setting, if it has one.
fn flag_of(field: &str) -> Option<&'static str> {
    Some(match field.trim_start_matches("planner.") {
        "propagation" => "propagation",
        "samples_per_pusher" => "samples",
        "step" => "step",
        "goal_bias" => "goal-bias",
        "max_iterations" => "max-iterations",
        "time_limit" => "time-limit",
        "cost_threshold" => "cost-threshold",
        "initial_temperature" => "initial-temperature",
        "temperature_factor" => "temperature-factor",
        "max_failures" => "max-failures",
        "neighbour_radius" => "neighbour-radius",
        "cone_margin" => "cone-margin",
        "preferred_cone_margin" => "preferred-cone-margin",
        "seed" => "seed",
        _ => return None,
    })
}
