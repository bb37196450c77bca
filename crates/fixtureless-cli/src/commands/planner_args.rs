//! The planner settings as command-line flags (`plan`, `bench`, `map`):
//! each overrides the task file's `[planner]` value.

use anyhow::Result;
use clap::Args;
use fixtureless::planner::PlannerSettings;
use serde_json::{json, Value};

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
    /// The flags given, as `[planner]` keys and values (the library's one
    /// override path, shared with Python's keywords).
    pub fn overrides(&self, seed: Option<u64>) -> Vec<(&'static str, Value)> {
        let mut out: Vec<(&'static str, Value)> = Vec::new();
        macro_rules! put {
            ($($f:ident => $key:literal),* $(,)?) => {
                $(if let Some(v) = &self.$f { out.push(($key, json!(v))); })*
            };
        }
        put!(
            propagation => "propagation",
            samples => "samples_per_pusher",
            step => "step",
            goal_bias => "goal_bias",
            max_iterations => "max_iterations",
            time_limit => "time_limit",
            cost_threshold => "cost_threshold",
            initial_temperature => "initial_temperature",
            temperature_factor => "temperature_factor",
            max_failures => "max_failures",
            neighbour_radius => "neighbour_radius",
            stop => "stop",
            objective => "objective",
            cone_margin => "cone_margin",
            preferred_cone_margin => "preferred_cone_margin",
        );
        if let Some(seed) = seed {
            out.push(("seed", json!(seed)));
        }
        out
    }

    /// `settings` (a task file's, read from `source`) with these
    /// overrides, validated ([`PlannerSettings::with_overrides`]); an
    /// error names the flag and the file's key.
    pub fn apply(
        &self,
        settings: &PlannerSettings,
        source: &str,
        seed: Option<u64>,
    ) -> Result<PlannerSettings> {
        settings.with_overrides(self.overrides(seed)).map_err(|e| {
            let field = e.field();
            match flag_of(field) {
                Some(flag) => {
                    anyhow::anyhow!("--{flag} (or {field} in {source}): {}", e.problem())
                }
                None => anyhow::anyhow!("{source}: {field}: {}", e.problem()),
            }
        })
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
        "stop" => "stop",
        "objective" => "objective",
        "seed" => "seed",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_flag_is_a_planner_key_and_names_itself_back() {
        let args = PlannerArgs {
            propagation: Some("box-cones".into()),
            samples: Some(3),
            step: Some(2.0),
            goal_bias: Some(0.2),
            max_iterations: Some(7),
            time_limit: Some(1.0),
            cost_threshold: Some(3.0),
            initial_temperature: Some(0.1),
            temperature_factor: Some(3.0),
            max_failures: Some(4),
            neighbour_radius: Some(2.0),
            stop: Some("budget".into()),
            objective: Some("robot-time".into()),
            cone_margin: Some(0.1),
            preferred_cone_margin: Some(0.2),
        };
        let overrides = args.overrides(Some(9));
        assert_eq!(overrides.len(), 16);
        let d = PlannerSettings::default();
        let s = args.apply(&d, "t.toml", Some(9)).unwrap();
        assert_eq!((s.samples_per_pusher, s.seed, s.max_failures), (3, 9, 4));
        for (key, _) in overrides {
            assert!(flag_of(key).is_some(), "{key} has no flag");
        }
        let bad = PlannerArgs {
            samples: Some(0),
            ..PlannerArgs::default()
        };
        let e = bad.apply(&d, "t.toml", None).unwrap_err().to_string();
        assert!(
            e.starts_with("--samples (or planner.samples_per_pusher in t.toml)"),
            "{e}"
        );
    }
}
