//! Planner settings: the `[planner]` table of a task file, overridable from
//! the command line. Every field has a default (Clarabel-style settings
//! struct with serde defaults).

use serde::{Deserialize, Serialize};

/// Settings of the T-RRT* planner ([`crate::planner::TrrtStar`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerSettings {
    /// Unit step length in the weighted metric, mm.
    pub step: f64,
    /// Probability of sampling the goal.
    pub goal_bias: f64,
    /// Iteration budget.
    pub max_iterations: u64,
    /// Wall-clock budget, seconds. Runs that stop on it depend on the
    /// machine's speed; the iteration budget does not.
    pub time_limit: f64,
    /// Seed of the planner's random number generator.
    pub seed: u64,
    /// Keep improving after the first solution while its cost is above this.
    pub cost_threshold: f64,
    /// Initial temperature of the T-RRT transition test.
    pub initial_temperature: f64,
    /// Factor by which the temperature rises after `max_failures` rejected
    /// uphill moves, and falls after an accepted one.
    pub temperature_factor: f64,
    /// Rejected uphill moves before the temperature rises.
    pub max_failures: u32,
    /// Radius of the RRT* neighbourhood (choose parent, rewire), mm.
    pub neighbour_radius: f64,
    /// Sampled angle range `[min, max]`, degrees.
    pub theta_range: [f64; 2],
    /// Reject projected twists shorter than this fraction of the step.
    pub min_step_fraction: f64,
    /// Try a straight single-pusher push to the goal from every new node
    /// (DESIGN §6, "direct connection").
    pub direct_connection: bool,
    /// Shorten each solution by merging steps into straight pushes.
    pub shortcut: bool,
}

impl Default for PlannerSettings {
    fn default() -> Self {
        PlannerSettings {
            step: 1.0,
            goal_bias: 0.1,
            max_iterations: 20_000,
            time_limit: 2.0,
            seed: 1,
            cost_threshold: 2.05,
            initial_temperature: 0.5,
            temperature_factor: 2.0,
            max_failures: 10,
            neighbour_radius: 3.0,
            theta_range: [-180.0, 180.0],
            min_step_fraction: 0.1,
            direct_connection: true,
            shortcut: true,
        }
    }
}

impl PlannerSettings {
    /// Checks every value; the error names the field (`planner.step`, …).
    pub fn validate(&self) -> Result<(), (String, String)> {
        let err = |f: &str, p: String| Err((format!("planner.{f}"), p));
        let pos = |f: &str, v: f64| -> Result<(), (String, String)> {
            if !v.is_finite() {
                return err(f, format!("{v} is not a finite number"));
            }
            if v <= 0.0 {
                return err(f, format!("must be > 0, got {v}"));
            }
            Ok(())
        };
        pos("step", self.step)?;
        pos("time_limit", self.time_limit)?;
        pos("cost_threshold", self.cost_threshold)?;
        pos("initial_temperature", self.initial_temperature)?;
        pos("neighbour_radius", self.neighbour_radius)?;
        if !(self.goal_bias.is_finite() && (0.0..=1.0).contains(&self.goal_bias)) {
            return err(
                "goal_bias",
                format!("must be in [0, 1], got {}", self.goal_bias),
            );
        }
        if !(self.temperature_factor.is_finite() && self.temperature_factor > 1.0) {
            return err(
                "temperature_factor",
                format!("must be > 1, got {}", self.temperature_factor),
            );
        }
        if !(self.min_step_fraction.is_finite() && (0.0..1.0).contains(&self.min_step_fraction)) {
            return err(
                "min_step_fraction",
                format!("must be in [0, 1), got {}", self.min_step_fraction),
            );
        }
        if self.max_iterations == 0 {
            return err("max_iterations", "must be at least 1".to_string());
        }
        let [lo, hi] = self.theta_range;
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return err(
                "theta_range",
                format!("must be [min, max] degrees with min < max, got [{lo}, {hi}]"),
            );
        }
        Ok(())
    }
}
