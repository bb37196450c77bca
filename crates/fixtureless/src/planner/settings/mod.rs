//! Planner settings: the `[planner]` table of a task file
//! ([`PlannerSettings`], flat, with serde defaults in the style of
//! Clarabel's settings), changed by name from the command line and from
//! Python through one path ([`PlannerSettings::with_overrides`],
//! `overrides.rs`), checked once ([`PlannerSettings::validate`],
//! `validate.rs`), and split by the component that reads them, with angles
//! in radians ([`SettingsParts`], `parts.rs`): the sampler, T-RRT*'s
//! transition test, RRT*'s parent choice and patience, the fewest-switch
//! search, the unit-step propagation (and sampled dynamics), the run's
//! budgets and the margins. Each component receives only its own part.

mod overrides;
mod parts;
mod validate;

pub use crate::model::Propagation;
pub use parts::{
    FewestSwitchSettings, MarginSettings, PropagationSettings, RrtStarSettings, RunSettings,
    SampledDynamicsSettings, SamplerSettings, SettingsParts, TransitionSettings,
};
use serde::{Deserialize, Serialize};

/// When a run stops once it has a plan (docs/design.md §6, "anytime").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Stop {
    /// Return the first plan found.
    First,
    /// For a plan more than one switch above the proven bound, widen the
    /// fewest-switch search while its rounds still find fewer switches,
    /// then T-RRT* until its patience runs out (the default).
    #[default]
    Converged,
    /// Widen the fewest-switch search round after round, then T-RRT*,
    /// until the budget (iterations, time) is spent or the plan has the
    /// proven fewest switches.
    Budget,
}

impl Stop {
    /// The name used in files and flags.
    pub fn as_str(self) -> &'static str {
        match self {
            Stop::First => "first",
            Stop::Converged => "converged",
            Stop::Budget => "budget",
        }
    }
}

/// What makes one plan better than another (docs/design.md §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Objective {
    /// Fewer pusher switches, then a lower cost (the default).
    #[default]
    Switches,
    /// Fewer seconds of robot motion: the plan as `execute` moves it
    /// against the task's ledge with its default speeds (pushes, lifts,
    /// turns, descents).
    RobotTime,
}

/// Settings of the T-RRT* planner ([`crate::planner::TrrtStar`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerSettings {
    /// Unit-step propagation: `robust-cones` (default) or `sampled-dynamics`.
    pub propagation: Propagation,
    /// Sampled dynamics: candidate twists per pusher and step.
    pub samples_per_pusher: usize,
    /// Sampled dynamics: half-width of the box of candidates around the
    /// desired twist, relative to its length.
    pub sample_spread: f64,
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
    /// When to stop once a plan exists: `first`, `converged` (default) or
    /// `budget` ([`Stop`]). The plan's switch count never rises during a
    /// run, so a larger budget with `budget` never returns more switches.
    pub stop: Stop,
    /// What a better plan is: `switches` (default) or `robot-time`
    /// ([`Objective`]).
    pub objective: Objective,
    /// Keep improving after the first solution while its cost is above this
    /// (the default accepts any plan without a pusher change).
    pub cost_threshold: f64,
    /// After the first solution, give up improving once this many
    /// iterations (or as many as the first solution took, if more), times
    /// one plus the best plan's pusher switches, have passed without a
    /// cheaper plan.
    pub improvement_iterations: u64,
    /// Initial temperature of the T-RRT transition test.
    pub initial_temperature: f64,
    /// Factor by which the temperature rises after `max_failures` rejected
    /// uphill moves, and falls after an accepted one.
    pub temperature_factor: f64,
    /// Rejected uphill moves before the temperature rises.
    pub max_failures: u32,
    /// Radius of the RRT* neighbourhood (choose parent, rewire), mm.
    pub neighbour_radius: f64,
    /// At most this many nearest nodes of that neighbourhood are used.
    pub max_neighbours: usize,
    /// Sampled angle range `[min, max]`, degrees.
    pub theta_range: [f64; 2],
    /// Probability that a sample's angle is drawn from the band between the
    /// start's and the goal's angles widened by `theta_band` (clipped to
    /// `theta_range`) instead of the whole range.
    pub theta_band_probability: f64,
    /// Half-width added on each side of the start–goal angle band, degrees.
    pub theta_band: f64,
    /// Once a plan exists, probability of sampling near one of its
    /// intermediate poses ("beacons", after RRT*-Smart, Nasir et al. 2013).
    pub beacon_bias: f64,
    /// Half-width of the box sampled around a beacon, mm (angles: divided
    /// by the characteristic length).
    pub beacon_radius: f64,
    /// Safety margin of every push (docs/design.md §4, "margin"): the
    /// planner holds each pusher to it ([`crate::contact::Pusher::with_margin`]),
    /// so a push it plans still sticks with `(1 − m)` of the pusher's
    /// friction, and model error
    /// (compliant contacts' creep, tracking lag) does not tip it out of the
    /// cone. In `[0, 0.5)`; 0 allows the cones' boundary.
    pub cone_margin: f64,
    /// A larger margin the planner tries first, then half of it and so
    /// on while above `cone_margin`, for a plan with the proven fewest
    /// switches, kept when found (docs/design.md §4, "margin"); not above
    /// `cone_margin`: no such attempt. In `[0, 0.5)`.
    pub preferred_cone_margin: f64,
    /// Reject projected twists shorter than this fraction of the step.
    pub min_step_fraction: f64,
    /// Try a straight single-pusher push to the goal from every new node
    /// (docs/design.md, "direct connection"), and run the fewest-switch
    /// search first; `false` leaves T-RRT* over unit steps alone (for
    /// sampled dynamics, the prior planners' baseline).
    pub direct_connection: bool,
    /// Shorten each solution by merging steps into straight pushes.
    pub shortcut: bool,
    /// Robust cones: before T-RRT*, search for the fewest switches over
    /// long straight pushes, layer by layer (docs/design.md §6, "long
    /// pushes"); T-RRT* runs only when that search finds no plan.
    pub long_pushes: bool,
    /// Poses the long-push search keeps per layer.
    pub long_push_beam: usize,
    /// Pushes (layers) after which the long-push search gives up.
    pub long_push_layers: usize,
}

impl Default for PlannerSettings {
    fn default() -> Self {
        PlannerSettings {
            propagation: Propagation::RobustCones,
            samples_per_pusher: 50,
            sample_spread: 0.5,
            step: 1.0,
            goal_bias: 0.1,
            max_iterations: 20_000,
            time_limit: 2.0,
            seed: 1,
            stop: Stop::Converged,
            objective: Objective::Switches,
            cost_threshold: 1.95,
            improvement_iterations: 100,
            initial_temperature: 0.5,
            temperature_factor: 2.0,
            max_failures: 10,
            neighbour_radius: 3.0,
            max_neighbours: 8,
            theta_range: [-180.0, 180.0],
            theta_band_probability: 0.5,
            theta_band: 30.0,
            beacon_bias: 0.8,
            beacon_radius: 5.0,
            cone_margin: 0.05,
            preferred_cone_margin: 0.4,
            min_step_fraction: 0.1,
            direct_connection: true,
            shortcut: true,
            long_pushes: true,
            long_push_beam: 12,
            long_push_layers: 256,
        }
    }
}
