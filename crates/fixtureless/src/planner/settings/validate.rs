//! [`PlannerSettings::validate`]: every `[planner]` value in its domain
//! (docs/design.md §11); the error names the field (`planner.step`, …).

use super::PlannerSettings;
use crate::error::Error;
use crate::limits;

impl PlannerSettings {
    /// Checks every value; the error names the field (`planner.step`, …).
    pub fn validate(&self) -> Result<(), Error> {
        let err = |f: &str, p: String| Err(Error::setting(format!("planner.{f}"), p));
        // A positive value of at most `hi` (the domain the arithmetic
        // carries: docs/design.md §11).
        let pos = |f: &str, v: f64, hi: f64| -> Result<(), Error> {
            if !v.is_finite() {
                return err(f, format!("{v} is not a finite number"));
            }
            if v <= 0.0 {
                return err(f, format!("must be > 0, got {}", limits::show(v)));
            }
            if v > hi {
                return err(
                    f,
                    format!("must be at most {hi:e}, got {}", limits::show(v)),
                );
            }
            Ok(())
        };
        let probability = |f: &str, v: f64| -> Result<(), Error> {
            if v.is_finite() && (0.0..=1.0).contains(&v) {
                Ok(())
            } else {
                err(f, format!("must be in [0, 1], got {}", limits::show(v)))
            }
        };
        let count = |f: &str, v: u64, hi: u64| -> Result<(), Error> {
            if v == 0 {
                return err(f, "must be at least 1".to_string());
            }
            if v > hi {
                return err(f, format!("must be at most {hi}, got {v}"));
            }
            Ok(())
        };
        pos("step", self.step, limits::MAX_LENGTH)?;
        pos("time_limit", self.time_limit, limits::MAX_TIME_LIMIT)?;
        pos("cost_threshold", self.cost_threshold, 1e12)?;
        pos("initial_temperature", self.initial_temperature, 1e12)?;
        pos(
            "neighbour_radius",
            self.neighbour_radius,
            limits::MAX_LENGTH,
        )?;
        pos("beacon_radius", self.beacon_radius, limits::MAX_LENGTH)?;
        probability("beacon_bias", self.beacon_bias)?;
        probability("goal_bias", self.goal_bias)?;
        if !(self.temperature_factor.is_finite()
            && self.temperature_factor > 1.0
            && self.temperature_factor <= 1e3)
        {
            return err(
                "temperature_factor",
                format!("must be in (1, 1e3], got {}", self.temperature_factor),
            );
        }
        if !(self.min_step_fraction.is_finite() && (0.0..1.0).contains(&self.min_step_fraction)) {
            return err(
                "min_step_fraction",
                format!("must be in [0, 1), got {}", self.min_step_fraction),
            );
        }
        probability("theta_band_probability", self.theta_band_probability)?;
        if !(self.theta_band.is_finite()
            && self.theta_band >= 0.0
            && self.theta_band <= limits::MAX_ANGLE_DEG)
        {
            return err(
                "theta_band",
                format!(
                    "must be in [0, {}] degrees, got {}",
                    limits::MAX_ANGLE_DEG,
                    self.theta_band
                ),
            );
        }
        if !(self.cone_margin.is_finite() && (0.0..0.5).contains(&self.cone_margin)) {
            return err(
                "cone_margin",
                format!("must be in [0, 0.5), got {}", self.cone_margin),
            );
        }
        if !(self.preferred_cone_margin.is_finite()
            && (0.0..0.5).contains(&self.preferred_cone_margin))
        {
            return err(
                "preferred_cone_margin",
                format!("must be in [0, 0.5), got {}", self.preferred_cone_margin),
            );
        }
        count(
            "samples_per_pusher",
            self.samples_per_pusher as u64,
            limits::MAX_SAMPLES_PER_PUSHER as u64,
        )?;
        pos("sample_spread", self.sample_spread, 1e3)?;
        count(
            "max_iterations",
            self.max_iterations,
            limits::MAX_ITERATIONS,
        )?;
        if self.improvement_iterations > limits::MAX_ITERATIONS {
            return err(
                "improvement_iterations",
                format!(
                    "must be at most {}, got {}",
                    limits::MAX_ITERATIONS,
                    self.improvement_iterations
                ),
            );
        }
        if self.neighbour_radius.is_finite() && self.max_neighbours > 1_000_000 {
            return err(
                "max_neighbours",
                format!("must be at most 1000000, got {}", self.max_neighbours),
            );
        }
        count("long_push_beam", self.long_push_beam as u64, 10_000)?;
        count("long_push_layers", self.long_push_layers as u64, 10_000)?;
        let [lo, hi] = self.theta_range;
        let m = limits::MAX_ANGLE_DEG;
        if !(lo.is_finite() && hi.is_finite() && lo < hi && lo >= -m && hi <= m) {
            return err(
                "theta_range",
                format!(
                    "must be [min, max] degrees with min < max, both within ±{m}, got [{lo}, {hi}]"
                ),
            );
        }
        Ok(())
    }
}
