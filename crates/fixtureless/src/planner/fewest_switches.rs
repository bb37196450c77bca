//! The fewest-switch search as a planner stage of its own (docs/design.md
//! §6, "fewest switches first"): rounds of the layered search over
//! segments ([`super::long_pushes`]), each round wider than the last, under
//! the settings' stopping rule ([`Stop`]). It leaves every pose it kept in
//! the tree, the roadmap T-RRT* goes on from.

use super::long_pushes::LongPushSettings;
use super::search::Search;
use super::settings::{Objective, Stop};
use super::status::PlannerStatus;
use super::termination::Termination;
use super::TrrtStar;
use rand::RngCore;

/// Random cone mixtures per pusher fan of the long-push search.
const RANDOM_DIRECTIONS: usize = 2;

/// The widest beam the widening rounds of the long-push search reach.
const MAX_BEAM: usize = 10_000;

impl TrrtStar {
    /// The fewest-switch search over segments (docs/design.md §6), run
    /// before T-RRT* and widened while the stopping rule asks for more: the
    /// first round has the settings' beam, each further round twice the
    /// last one's, and searches only layers that could beat the best plan.
    /// `stop = "first"` returns the first plan; `"converged"` widens past a
    /// plan more than one switch above the proven bound, while rounds gain,
    /// with as many fans in all as the first round took (so at most about
    /// twice its time); `"budget"` widens until the budget is spent. A plan with the proven fewest switches ends the
    /// search. Returns the status when the run ends here (a plan within
    /// one switch of the bound, or the budget spent); otherwise T-RRT*
    /// goes on from the roadmap the rounds left in its tree.
    pub(super) fn fewest_switches(
        &self,
        search: &mut Search<'_, '_>,
        rng: &mut dyn RngCore,
        termination: &Termination,
    ) -> Option<PlannerStatus> {
        let s = &self.settings;
        let bound = self.space.min_switches;
        let mut beam = s.long_push_beam;
        let mut round = 0u32;
        let mut first_round_fans: Option<u64> = None;
        loop {
            // A wider round can only gain with fewer segments than the
            // best plan's.
            let max_pushes = match s.objective {
                Objective::Switches => search
                    .best_switches()
                    .map_or(s.long_push_layers, |k| k.min(s.long_push_layers)),
                Objective::RobotTime => s.long_push_layers,
            };
            // Under `converged` the wider rounds together may spend as
            // many fans as the first one did.
            let max_fans = match (s.stop, first_round_fans) {
                (Stop::Converged, Some(f)) => termination.max_iterations.min(2 * f),
                _ => termination.max_iterations,
            };
            let settings = LongPushSettings {
                beam,
                max_pushes,
                random_directions: RANDOM_DIRECTIONS,
                max_fans,
            };
            let before = search.best_score();
            search.long_pushes(settings, rng);
            first_round_fans.get_or_insert(search.fans);
            let now = search.best_switches();
            // The proven fewest switches cannot be beaten on switches.
            let proven = s.objective == Objective::Switches && now == Some(bound);
            if proven || (now.is_some() && s.stop == Stop::First) {
                return Some(PlannerStatus::Solved);
            }
            let gained = match (before, search.best_score()) {
                (None, Some(_)) => true,
                (Some(b), Some(n)) => n < b,
                _ => false,
            };
            let spent = search.fans >= max_fans || search.watch.stop_now();
            let widen = match (s.stop, now) {
                (_, None) | (Stop::First, _) => false,
                (Stop::Budget, Some(_)) => !spent,
                // Past a plan more than one switch above the bound, one
                // round more; then only while rounds gain.
                (Stop::Converged, Some(k)) => {
                    !spent
                        && if round == 0 {
                            k > bound + 1 || s.objective == Objective::RobotTime
                        } else {
                            gained
                        }
                }
            };
            if !widen || beam >= MAX_BEAM {
                break;
            }
            beam = beam.saturating_mul(2).min(MAX_BEAM);
            round += 1;
        }
        let now = search.best_switches()?;
        (s.stop != Stop::Budget && now <= bound + 1).then_some(PlannerStatus::Solved)
    }
}
