//! The `[planner]` table split by the component that reads it
//! ([`SettingsParts`]): each part holds one component's settings, checked,
//! in the units that component computes in (angles in radians, converted
//! here once, never per sample). The file form stays flat
//! ([`PlannerSettings`]) so that task files, flags and Python keywords name
//! a setting the same way.

use super::{Objective, PlannerSettings, Propagation, Stop};
use crate::error::Error;
use std::time::Duration;

/// State sampling ([`crate::planner`]'s sampler, OMPL's `StateSampler`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SamplerSettings {
    /// Probability of sampling the goal.
    pub goal_bias: f64,
    /// Sampled angle range `[min, max]`, rad.
    pub theta_range: [f64; 2],
    /// Probability of drawing the angle from the start–goal band.
    pub theta_band_probability: f64,
    /// Half-width added on each side of the start–goal angle band, rad.
    pub theta_band: f64,
    /// Once a plan exists, probability of sampling near one of its poses.
    pub beacon_bias: f64,
    /// Half-width of the box sampled around a beacon, mm.
    pub beacon_radius: f64,
}

/// T-RRT's transition test (Jaillet, Cortés & Siméon 2010, Alg. 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransitionSettings {
    /// Initial temperature.
    pub initial_temperature: f64,
    /// Factor of each temperature change (> 1).
    pub temperature_factor: f64,
    /// Rejected uphill moves before the temperature rises.
    pub max_failures: u32,
}

/// RRT*'s extension, parent choice and rewiring (Karaman & Frazzoli 2011),
/// and how long T-RRT* goes on improving a plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RrtStarSettings {
    /// Extension length of one iteration in the weighted metric, mm.
    pub step: f64,
    /// Radius of the neighbourhood, mm.
    pub neighbour_radius: f64,
    /// At most this many nearest nodes of it.
    pub max_neighbours: usize,
    /// Improving stops once a plan costs at most this.
    pub cost_threshold: f64,
    /// Iterations without a cheaper plan (per round) before improving stops.
    pub improvement_iterations: u64,
    /// Shorten each solution by merging steps into straight pushes.
    pub shortcut: bool,
}

/// The fewest-switch search over segments (docs/design.md §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FewestSwitchSettings {
    /// Whether it runs before T-RRT* (`long_pushes`).
    pub enabled: bool,
    /// Poses kept per layer in the first round (`long_push_beam`).
    pub beam: usize,
    /// Segments (layers) after which it gives up (`long_push_layers`).
    pub layers: usize,
}

/// Sampled dynamics and box cones: the candidate twists of a unit step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledDynamicsSettings {
    /// Candidate twists per pusher and step.
    pub samples_per_pusher: usize,
    /// Half-width of the box of candidates, relative to the twist's length.
    pub sample_spread: f64,
}

/// Unit-step propagation (OMPL's `StatePropagator`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PropagationSettings {
    /// The mode.
    pub mode: Propagation,
    /// The unit step, mm (robust cones: the scale of the tie tolerance).
    pub step: f64,
    /// Robust cones: projected twists shorter than this fraction of the
    /// step are rejected.
    pub min_step_fraction: f64,
    /// Sampled dynamics and box cones.
    pub sampled: SampledDynamicsSettings,
}

/// The run: its seed, budgets, stopping rule and objective.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    /// Seed of the run's random number generator.
    pub seed: u64,
    /// Iteration budget.
    pub max_iterations: u64,
    /// Wall-clock budget (`None`: too large for a [`Duration`], no limit).
    pub time_limit: Option<Duration>,
    /// When to stop once a plan exists.
    pub stop: Stop,
    /// What a better plan is.
    pub objective: Objective,
    /// Direct connections and the fewest-switch search (`false`: T-RRT*
    /// over unit steps alone).
    pub direct_connection: bool,
}

/// The margins pushes keep inside the robust cones (docs/design.md §4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarginSettings {
    /// Every push keeps at least this margin.
    pub cone_margin: f64,
    /// A larger margin tried first, then halved while above `cone_margin`.
    pub preferred_cone_margin: f64,
}

/// The planner's settings, one part per component (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettingsParts {
    /// The run's seed, budgets, stopping rule and objective.
    pub run: RunSettings,
    /// The margins.
    pub margins: MarginSettings,
    /// State sampling.
    pub sampler: SamplerSettings,
    /// T-RRT's transition test.
    pub transition: TransitionSettings,
    /// RRT*'s extension, rewiring and patience.
    pub rrt_star: RrtStarSettings,
    /// The fewest-switch search.
    pub fewest_switches: FewestSwitchSettings,
    /// Unit-step propagation.
    pub propagation: PropagationSettings,
}

impl PlannerSettings {
    /// The settings split by component ([`SettingsParts`]), after
    /// [`PlannerSettings::validate`]; degrees become radians here.
    pub fn parts(&self) -> Result<SettingsParts, Error> {
        self.validate()?;
        let s = self;
        Ok(SettingsParts {
            run: RunSettings {
                seed: s.seed,
                max_iterations: s.max_iterations,
                time_limit: Duration::try_from_secs_f64(s.time_limit).ok(),
                stop: s.stop,
                objective: s.objective,
                direct_connection: s.direct_connection,
            },
            margins: MarginSettings {
                cone_margin: s.cone_margin,
                preferred_cone_margin: s.preferred_cone_margin,
            },
            sampler: SamplerSettings {
                goal_bias: s.goal_bias,
                theta_range: s.theta_range.map(f64::to_radians),
                theta_band_probability: s.theta_band_probability,
                theta_band: s.theta_band.to_radians(),
                beacon_bias: s.beacon_bias,
                beacon_radius: s.beacon_radius,
            },
            transition: TransitionSettings {
                initial_temperature: s.initial_temperature,
                temperature_factor: s.temperature_factor,
                max_failures: s.max_failures,
            },
            rrt_star: RrtStarSettings {
                step: s.step,
                neighbour_radius: s.neighbour_radius,
                max_neighbours: s.max_neighbours,
                cost_threshold: s.cost_threshold,
                improvement_iterations: s.improvement_iterations,
                shortcut: s.shortcut,
            },
            fewest_switches: FewestSwitchSettings {
                enabled: s.long_pushes,
                beam: s.long_push_beam,
                layers: s.long_push_layers,
            },
            propagation: PropagationSettings {
                mode: s.propagation,
                step: s.step,
                min_step_fraction: s.min_step_fraction,
                sampled: SampledDynamicsSettings {
                    samples_per_pusher: s.samples_per_pusher,
                    sample_spread: s.sample_spread,
                },
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_become_radians_once_and_every_field_lands_in_its_part() {
        let s = PlannerSettings {
            theta_range: [-90.0, 45.0],
            theta_band: 30.0,
            long_push_beam: 7,
            samples_per_pusher: 9,
            time_limit: 1e6,
            ..PlannerSettings::default()
        };
        let p = s.parts().unwrap();
        assert_eq!(
            p.sampler.theta_range,
            [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_4]
        );
        assert_eq!(p.sampler.theta_band, 30f64.to_radians());
        assert_eq!(p.fewest_switches.beam, 7);
        assert_eq!(p.propagation.sampled.samples_per_pusher, 9);
        assert_eq!(p.rrt_star.step, p.propagation.step);
        assert_eq!(p.run.time_limit, Some(Duration::from_secs(1_000_000)));
    }

    #[test]
    fn invalid_settings_have_no_parts() {
        let s = PlannerSettings {
            theta_range: [10.0, -10.0],
            ..PlannerSettings::default()
        };
        assert_eq!(s.parts().unwrap_err().field(), "planner.theta_range");
    }
}
