//! The preferred cone margin (docs/design.md §4, "margin"): a plan held to
//! a larger margin than the settings' minimum `cone_margin`, kept when it
//! costs nothing.
//!
//! Long pushes end where the twist leaves the cone, so a plan runs on the
//! edge of whatever cone it is held to. A larger margin keeps its pushes
//! further inside, at the price of smaller cones, and sometimes of more
//! switches. So the planner first runs the fewest-switch search's first
//! round held to `preferred_cone_margin` (0.4 by default), and when that
//! finds nothing, plans held to `cone_margin`, then tries the halvings of
//! the preferred margin above `cone_margin` (0.1, 0.2), smallest first,
//! climbing while they find one, each with no more iterations than the
//! plan held to `cone_margin` took. Each attempt searches the
//! segments of a plan with the proven fewest switches only (no T-RRT*: it
//! stops at its first plan or gives up). The plan of the largest margin
//! that found one cannot be beaten on switches and is returned (under the
//! robot-time objective, when the plan held to `cone_margin` is not
//! faster); otherwise the plan held to `cone_margin`.
//! An attempt costs a layer or two of the search.

use super::long_pushes::SegmentSearch;
use super::roadmap::Roadmap;
use super::settings::{MarginSettings, Objective, PlannerSettings, Stop};
use super::space::Space;
use super::status::{PlannerOutcome, PlannerStatus};
use super::termination::{Termination, Watch};
use super::tree::Tree;
use super::{nearest::LinearNearest, TrrtStar};
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Instant;

/// Mixed into the seed of the preferred attempt's generator (any fixed
/// constant: it only keeps that stream apart from the planner's).
const PREFERRED_STREAM: u64 = 0x9e37_79b9_7f4a_7c15;

/// The smallest preferred margin tried (the halving stops below it).
const MIN_PREFERRED: f64 = 0.01;

impl TrrtStar {
    /// The preferred margins, smallest first (the largest, last, is tried
    /// first: see the module docs): the halvings of
    /// `preferred_cone_margin` that are above `cone_margin` (at least
    /// [`MIN_PREFERRED`]).
    pub(super) fn preferred_margins(settings: &PlannerSettings) -> Vec<f64> {
        let mut margins = Vec::new();
        let mut m = settings.preferred_cone_margin;
        while m > settings.cone_margin && m >= MIN_PREFERRED {
            margins.push(m);
            m *= 0.5;
        }
        margins.reverse();
        margins
    }

    /// The same planner held to margin `m`, stopping at its first plan.
    /// Built when its attempt comes (the paper's T needs only the largest:
    /// building all three up front was 5 % of its plan), from this
    /// planner's space with its pushers held to `m`: the usable pushers,
    /// the bound, the validator and the heuristic's field are the task's,
    /// found once (a 10,000-face part spent seconds finding them again).
    fn at_margin(&self, m: f64) -> TrrtStar {
        let settings = PlannerSettings {
            cone_margin: m,
            preferred_cone_margin: m,
            stop: Stop::First,
            ..self.settings.clone()
        };
        let mut parts = self.parts;
        parts.margins = MarginSettings {
            cone_margin: m,
            preferred_cone_margin: m,
        };
        parts.run.stop = Stop::First;
        let space = Space {
            pushers: self
                .space
                .task
                .pushers
                .iter()
                .map(|p| p.with_margin(m))
                .collect(),
            ..self.space.clone()
        };
        TrrtStar::from_space(space, settings, parts, Vec::new())
    }

    /// See the module docs.
    pub(super) fn solve_preferring_margin<R: RngCore>(
        &self,
        rng: &mut R,
        termination: &Termination,
    ) -> PlannerOutcome {
        let started = Instant::now();
        // Nothing to prefer when no plan can exist (the l-bracket's
        // unreachable goal spent 7.6 ms in the attempts before saying so).
        if self.preferred.is_empty() || self.early_status().is_some() {
            return self.solve_at_margin(rng, termination);
        }
        // Only a plan with the proven fewest switches is looked for: it
        // cannot be beaten on switches, and the search stops at once where
        // the larger margin needs more (a layer or two of segments). The
        // attempts draw from their own generator, seeded from the seed, so
        // that the plan at the minimum margin is the one it would be
        // without them.
        let mut own = ChaCha8Rng::seed_from_u64(self.parts.run.seed ^ PREFERRED_STREAM);
        let bound = self.space.min_switches;
        // The largest margin first: where it finds a plan (the paper's T,
        // the rectangle) one attempt is all.
        let (&largest, rest) = self
            .preferred
            .split_last()
            .expect("checked non-empty above");
        // One clock for the whole solve: each stage gets what the stages
        // before it left of the time budget.
        let left = |t: &Termination| t.remaining(started);
        let done = |mut o: PlannerOutcome| {
            o.plan_time_s = started.elapsed().as_secs_f64();
            o
        };
        let robot_time = self.parts.run.objective == Objective::RobotTime;
        let time = |o: &PlannerOutcome| self.space.robot_time(&o.plan.steps, self.plan_record());
        let largest = self.at_margin(largest);
        if let Some(first) = largest.first_segments_plan(&mut own, &left(termination), bound + 1) {
            if !robot_time {
                return done(first);
            }
            // Robot time: the plan at the minimum margin may be faster.
            let plan = self.solve_at_margin(rng, &left(termination));
            let keep_first = !plan.status.is_solved() || time(&first) <= time(&plan);
            return done(if keep_first { first } else { plan });
        }
        // Otherwise the plan at the minimum margin, then the smaller
        // margins, smallest first, climbing while they find one (a failed
        // attempt costs the most: its layers searched in vain). Their
        // plans have the proven fewest switches, so they replace that plan
        // where it has more (their own generator gives the search another
        // chance: 5 of 192 family parts had a switch fewer for it), or
        // where it has as many, at a larger margin. Each gets no more
        // iterations than that plan took, so the attempts cost at most
        // twice the plan (on the 192 parts no median switch count changed
        // for the cap).
        let plan = self.solve_at_margin(rng, &left(termination));
        let capped = |t: &Termination| Termination {
            max_iterations: t.max_iterations.min(plan.iterations.max(1)),
            ..t.remaining(started)
        };
        let mut first = None;
        for &m in rest {
            match self
                .at_margin(m)
                .first_segments_plan(&mut own, &capped(termination), bound + 1)
            {
                Some(f) => first = Some(f),
                None => break,
            }
        }
        done(match first {
            Some(f) if !robot_time || !plan.status.is_solved() || time(&f) <= time(&plan) => f,
            _ => plan,
        })
    }

    /// The first plan of the fewest-switch search's first round (or of the
    /// straight push to the goal), without T-RRT*: `None` when it finds
    /// none, or when the start is invalid, already at the goal, or the
    /// propagation does not use the search (the planner at the minimum
    /// margin then says why).
    fn first_segments_plan<R: RngCore>(
        &self,
        rng: &mut R,
        termination: &Termination,
        max_segments: usize,
    ) -> Option<PlannerOutcome> {
        let space = &self.space;
        let (start, goal) = (space.task.start, space.goal.pose);
        let plain = space.validator.state_valid(start)
            && space.validator.state_valid(goal)
            && !space.usable.is_empty()
            && !space.goal.reached(start);
        if !(plain && self.segments() && self.parts.fewest_switches.enabled) {
            return None;
        }
        let started = Instant::now();
        let tree = Tree::new(
            start,
            space.metric.distance(start, goal),
            Box::new(LinearNearest::new(space.metric)),
        );
        let mut search =
            SegmentSearch::new(self, Roadmap::new(tree), Watch::new(termination, started));
        // A stage the budget left nothing for does no work (the straight
        // push to the goal alone is 10,000 cone checks on a 10,000-face part).
        if search.watch.stop_now() {
            return None;
        }
        search.connect_goal(0);
        if search.map.best.is_none() {
            self.fewest_switches(&mut search, rng, termination, max_segments)?;
        }
        let switches = search.map.best_switches()?;
        if switches + 1 > max_segments {
            return None; // found, but with more switches than wanted
        }
        let fans = search.map.fans;
        Some(
            search
                .map
                .outcome(self, PlannerStatus::Solved, fans, started),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planners_at_the_preferred_margins_share_the_tasks_space_and_differ_only_in_margin() {
        // Built from the main planner's space, not set up again: a part of
        // 10,000 faces spent seconds per preferred planner finding its
        // usable pushers.
        let l = crate::examples::EXAMPLES[2].load().unwrap();
        let main = TrrtStar::new(l.task, l.settings).unwrap();
        assert_eq!(main.preferred, [0.1, 0.2, 0.4]);
        for &m in &main.preferred {
            let p = main.at_margin(m);
            assert!(std::sync::Arc::ptr_eq(&p.space.task, &main.space.task));
            assert!(std::sync::Arc::ptr_eq(
                &p.space.pad_field.distance,
                &main.space.pad_field.distance
            ));
            assert_eq!(p.space.usable, main.space.usable);
            assert_eq!(p.space.min_switches, main.space.min_switches);
            assert!(p.preferred.is_empty());
            assert_eq!(p.parts.margins.cone_margin, m);
            assert_eq!(p.settings.cone_margin, m);
            for (a, b) in p.space.pushers.iter().zip(&main.space.task.pushers) {
                assert_eq!(a, &b.with_margin(m));
            }
        }
    }
}
