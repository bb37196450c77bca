//! The fewest-switch search as a planner stage of its own (docs/design.md
//! §6, "fewest switches first"): rounds of the layered search over
//! segments ([`super::long_pushes`]), each round wider than the last, under
//! the settings' stopping rule ([`Stop`]). It leaves every pose it kept in
//! the tree, the roadmap T-RRT* goes on from.

use super::long_pushes::LongPushSettings;
use super::long_pushes::SegmentSearch;
use super::settings::{Objective, Stop};
use super::status::PlannerStatus;
use super::termination::Termination;
use super::TrrtStar;
use rand::RngCore;

/// Random cone mixtures per pusher fan of the long-push search.
const RANDOM_DIRECTIONS: usize = 2;

/// Rounds in a row without fewer switches after which `stop =
/// "converged"` stops widening. On 192 family parts (four seeded draws,
/// docs/measured.md) four took the median switches from 627 (two) to 616,
/// 8 parts better and none worse, for 1.5x the planning time, all of it on
/// parts more than one switch above the bound; three gave 624, six the
/// same 616 as four (by then the budget is spent).
const STALE_ROUNDS: usize = 4;

/// The widest beam the widening rounds of the long-push search reach.
const MAX_BEAM: usize = 10_000;

impl TrrtStar {
    /// The fewest-switch search over segments (docs/design.md §6), run
    /// before T-RRT*, in rounds: the first has the settings' beam, each
    /// further round twice the last one's, fans the cones' pure
    /// translations too, and searches only layers that could beat the best
    /// plan (a first round that found nothing is run once more at its beam
    /// with them). Under `stop = "budget"` the rounds go on
    /// until the budget is spent; under `"converged"` while the best plan
    /// is more than one switch above the proven bound and one of the last
    /// [`STALE_ROUNDS`] rounds found fewer switches (under the robot-time
    /// objective: while the best plan gets faster); `"first"` keeps the
    /// first plan. A plan with the proven fewest switches ends the search
    /// (under the switches objective). Returns the status when the run
    /// ends here (a plan within one switch of the bound, except under
    /// `"budget"`); otherwise T-RRT* goes on from the roadmap the rounds
    /// left in its tree. No plan of more than `max_segments` segments is
    /// searched for.
    pub(super) fn fewest_switches(
        &self,
        search: &mut SegmentSearch<'_, '_>,
        rng: &mut dyn RngCore,
        termination: &Termination,
        max_segments: usize,
    ) -> Option<PlannerStatus> {
        let s = &self.parts.run;
        let search_settings = &self.parts.fewest_switches;
        let bound = self.space.min_switches;
        let mut beam = search_settings.beam;
        let layers = search_settings.layers.min(max_segments);
        // Rounds in a row that found no fewer switches.
        let mut stale = 0usize;
        // Rounds run so far.
        let mut round = 0usize;
        loop {
            // A wider round can only gain with fewer segments than the
            // best plan's.
            let max_pushes = match s.objective {
                Objective::Switches => search.map.best_switches().map_or(layers, |k| k.min(layers)),
                Objective::RobotTime => layers,
            };
            let max_fans = termination.max_iterations;
            let settings = LongPushSettings {
                beam,
                max_pushes,
                random_directions: RANDOM_DIRECTIONS,
                translations: round > 0,
                max_fans,
            };
            round += 1;
            let before = search.map.best_time();
            let before_switches = search.map.best_switches();
            let found_round = search.long_pushes(settings, rng);
            // After the first round, the exhaustive layers of pure
            // translations, once (the rounds' schedule stays the one their
            // own plans set; `"first"` keeps the first round's plan).
            if round == 1 && !(found_round && s.stop == Stop::First) {
                self.translation_stage(search, rng, termination, max_segments, layers);
            }
            let now = search.map.best_switches();
            if before_switches.is_some() && now >= before_switches {
                stale += 1;
            } else {
                stale = 0;
            }
            // The proven fewest switches cannot be beaten on switches.
            let proven = s.objective == Objective::Switches
                && now.is_some_and(|k| self.space.proves_fewest(k));
            if proven || (now.is_some() && s.stop == Stop::First) {
                return Some(PlannerStatus::Solved);
            }
            let spent = search.map.fans >= max_fans || search.watch.stop_now();
            let widen = match (s.stop, now) {
                // A first round that found nothing is tried once more, at
                // its beam, with the cones' pure translations fanned too
                // (not when only a plan of few segments is wanted: the
                // preferred-margin passes).
                (_, _) if round == 1 && !found_round && max_segments == usize::MAX => !spent,
                (_, None) | (Stop::First, _) => false,
                (Stop::Budget, Some(_)) => !spent,
                // The first round's plan is kept: on the part families and
                // the hard suite a wider round rarely gained (2 switches in
                // all over 48 held-out parts) and doubled the time.
                // Under the robot-time objective, wider rounds go on while
                // the best plan gets faster.
                (Stop::Converged, Some(k)) => {
                    !spent
                        && match s.objective {
                            Objective::Switches => k > bound + 1 && stale < STALE_ROUNDS,
                            Objective::RobotTime => search.map.best_time() < before,
                        }
                }
            };
            if !widen || beam >= MAX_BEAM {
                break;
            }
            if found_round || round > 1 {
                beam = beam.saturating_mul(2).min(MAX_BEAM);
            }
        }
        let now = search.map.best_switches()?;
        (s.stop != Stop::Budget && now <= bound + 1).then_some(PlannerStatus::Solved)
    }

    /// Where the best plan is more than one switch above the bound (or
    /// there is none): the exhaustive layers of pure translations
    /// ([`SegmentSearch::translations_first`]), for a plan of fewer
    /// segments (docs/design.md §6).
    fn translation_stage(
        &self,
        search: &mut SegmentSearch<'_, '_>,
        rng: &mut dyn RngCore,
        termination: &Termination,
        max_segments: usize,
        layers: usize,
    ) {
        let bound = self.space.min_switches;
        let best = search.map.best_switches();
        if max_segments == usize::MAX && best.is_none_or(|k| k > bound + 1) {
            let settings = LongPushSettings {
                beam: self.parts.fewest_switches.beam,
                max_pushes: best.map_or(layers, |k| k.min(layers)),
                // No random mixtures: the stage draws nothing from the
                // generator, so the rounds after it fan as they would
                // without it.
                random_directions: 0,
                translations: true,
                max_fans: termination.max_iterations,
            };
            search.translations_first(settings, rng);
        }
    }
}
