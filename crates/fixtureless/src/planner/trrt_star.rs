//! T-RRT* over robust motion cones: the paper's Algorithm 1 (Chavan-Dafle &
//! Rodriguez, "Regrasping by Fixtureless Fixturing", CASE 2018, §V), with
//!
//! - the transition test of T-RRT (L. Jaillet, J. Cortés, T. Siméon,
//!   "Sampling-Based Path Planning on Configuration-Space Costmaps", IEEE
//!   T-RO 26(4), 2010, Alg. 2; `planner/transition.rs`);
//! - RRT*'s choice of the cheapest parent and rewiring (S. Karaman and
//!   E. Frazzoli, "Sampling-based algorithms for optimal motion planning",
//!   IJRR 30(7), 2011), with the paper's edge cost (0.1 for the parent's
//!   pusher, 1 for a change; the first edge counts as a change);
//! - `robust_push` (`planner/propagation/`): the twist towards the sample
//!   if some usable pusher's robust motion cone contains it, else its
//!   weighted projection on the nearest cone;
//! - once a plan exists, samples near its intermediate poses with
//!   probability `beacon_bias` (RRT*-Smart: J. Nasir et al., "RRT*-SMART: A
//!   Rapid Convergence Implementation of RRT*", IJARS 10, 2013);
//! - beyond the paper (docs/design.md §6): straight single-pusher pushes
//!   ("direct connections") from every new node to the goal and from the
//!   start to every new node, and shortcutting of each solution
//!   (`planner/simplify.rs`).
//!
//! Every edge is checked by the exact [`MotionValidator`](crate::model::MotionValidator): the twist stays in
//! the pusher's cone and the pad on the object all along the edge.
//!
//! The planner owns its task (an [`Arc<Task>`]) and is `Send + Sync +
//! 'static`: hold it in a Python object, share it across threads, plan many
//! seeds from one instance.

use super::long_pushes::SegmentSearch;
use super::nearest::LinearNearest;
use super::propagation::{self, Propagator};
use super::roadmap::Roadmap;
use super::sampler::Sampler;
use super::search::Search;
use super::settings::{PlannerSettings, SettingsParts, Stop};
use super::space::Space;
use super::status::{PlannerOutcome, PlannerStatus};
use super::termination::{Termination, Watch};
use super::tree::Tree;
use crate::dynamics::PhysicalParameters;
use crate::error::Error;
use crate::model::{GoalRegion, PushModel, Task};
use crate::se2::Pose;
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;
use std::time::Instant;

/// Rounds of improvement patience T-RRT* gets on a plan of the long-push
/// search (one round: `improvement_iterations` iterations).
const SEEDED_ROUNDS: u64 = 5;

/// The T-RRT* regrasp planner for one task.
#[derive(Debug)]
pub struct TrrtStar {
    pub(crate) space: Space,
    /// The settings as given (the file's form, for [`TrrtStar::settings`]).
    pub(crate) settings: PlannerSettings,
    /// The same, one part per component: what the components read.
    pub(crate) parts: SettingsParts,
    pub(crate) sampler: Sampler,
    pub(crate) propagator: Box<dyn Propagator>,
    /// The preferred margins, smallest first, tried around the settings'
    /// `cone_margin` (`planner/preferred_margin.rs`).
    pub(crate) preferred: Vec<f64>,
}

impl TrrtStar {
    /// A planner for `task` with `settings`. Invalid settings are an error
    /// naming the setting; so is a sampled-dynamics propagation for a task
    /// without mass, grasp force or finger friction (the error names the
    /// missing field of the task's file).
    pub fn new(task: impl Into<Arc<Task>>, settings: PlannerSettings) -> Result<Self, Error> {
        let task: Arc<Task> = task.into();
        let parts = settings.parts()?;
        let space = Space::new(task, parts.propagation.mode, &parts.margins)?;
        let preferred = Self::preferred_margins(&settings);
        Ok(Self::from_space(space, settings, parts, preferred))
    }

    /// The planner of a built space with valid settings.
    pub(super) fn from_space(
        space: Space,
        settings: PlannerSettings,
        parts: SettingsParts,
        preferred: Vec<f64>,
    ) -> Self {
        TrrtStar {
            sampler: Self::sampler(&space, &parts),
            propagator: propagation::for_settings(&parts.propagation),
            space,
            settings,
            parts,
            preferred,
        }
    }

    fn sampler(space: &Space, parts: &SettingsParts) -> Sampler {
        let t = &space.task;
        Sampler::new(
            &t.object.polygon,
            t.start,
            space.goal.pose,
            space.metric.length,
            &parts.sampler,
        )
    }

    /// The same planner aimed at another goal (mm, rad), with the task's
    /// tolerances. A goal where the pad does not fit is reported by
    /// [`TrrtStar::solve`] as [`PlannerStatus::InvalidGoal`].
    pub fn with_goal(self, goal: Pose) -> Self {
        let t = &self.space.task;
        let region = GoalRegion::new(goal, t.position_tolerance, t.angle_tolerance);
        self.with_goal_of(region)
    }

    /// The same planner aimed at the goal region `b` with the task's
    /// tolerances (docs/design.md §6, "goal regions"): any pose of it will
    /// do, planned towards its pose where the pad fits nearest its centre
    /// ([`Task::region_pose`]); `None` when the pad fits at no pose of it.
    pub fn with_goal_region(self, b: crate::model::GoalBox) -> Option<Self> {
        let t = &self.space.task;
        let region = GoalRegion::new(t.region_pose(&b)?, t.position_tolerance, t.angle_tolerance)
            .with_bounds(Some(b));
        Some(self.with_goal_of(region))
    }

    fn with_goal_of(mut self, region: GoalRegion) -> Self {
        self.space.goal = region;
        self.space.pad_field = Default::default();
        if self.space.model == PushModel::RobustCone {
            self.space.min_switches = super::switch_bound::straight_switch_bound(
                &self.space.task,
                &region,
                &self.space.usable,
            );
        }
        self.sampler = Self::sampler(&self.space, &self.parts);
        self
    }

    /// The task.
    pub fn task(&self) -> &Arc<Task> {
        &self.space.task
    }

    /// The goal region planned to.
    pub fn goal(&self) -> GoalRegion {
        self.space.goal
    }

    /// The settings in use, as given.
    pub fn settings(&self) -> &PlannerSettings {
        &self.settings
    }

    /// The settings in use, one part per component ([`SettingsParts`]).
    pub fn parts(&self) -> &SettingsParts {
        &self.parts
    }

    /// The mass, grasp force and finger friction the propagation assumes
    /// (sampled dynamics only).
    pub fn parameters(&self) -> Option<PhysicalParameters> {
        match self.space.model {
            PushModel::RobustCone | PushModel::BoxCones(_) => None,
            PushModel::StablePush(p) => Some(p),
        }
    }

    /// The box of parameters the propagation's pushes hold over (box cones
    /// only).
    pub fn uncertainty(&self) -> Option<crate::dynamics::ParameterBox> {
        match self.space.model {
            PushModel::BoxCones(b) => Some(b),
            _ => None,
        }
    }

    /// An empty solved plan that records this planner's propagation and
    /// the parameters it assumes (the steps are filled in by the caller).
    pub(crate) fn plan_record(&self) -> crate::model::Plan {
        crate::model::Plan {
            solved: true,
            steps: Vec::new(),
            model: self.space.model,
        }
    }

    /// The fewest-switch search over segments runs under every propagation
    /// (each push of a segment is checked by the exact validator under the
    /// plan's model: the robust cone, eq. (7) at the box's corners, or
    /// eq. (7) with the task's parameters), unless `direct_connection` is
    /// off: then T-RRT* plans over unit steps alone, the prior planners'
    /// baseline `bench --compare` measures for sampled dynamics.
    pub(crate) fn segments(&self) -> bool {
        self.parts.run.direct_connection
    }

    /// Direct connections and shortcuts are a feature of the robust-cone
    /// propagation only.
    pub(crate) fn direct(&self) -> bool {
        self.propagator.straight_pushes() && self.parts.run.direct_connection
    }

    /// Plans with the settings' budgets and a random number generator
    /// seeded from `settings.seed`.
    pub fn solve(&self) -> PlannerOutcome {
        self.solve_with(&Termination::from_run(&self.parts.run))
    }

    /// Plans until `termination` (a time or iteration budget, or a cancel
    /// flag another thread may raise), seeded from `settings.seed`.
    pub fn solve_with(&self, termination: &Termination) -> PlannerOutcome {
        let mut rng = ChaCha8Rng::seed_from_u64(self.parts.run.seed);
        self.solve_with_rng_until(&mut rng, termination)
    }

    /// Plans with the settings' budgets, drawing every random number from
    /// `rng`.
    pub fn solve_with_rng<R: RngCore>(&self, rng: &mut R) -> PlannerOutcome {
        self.solve_with_rng_until(rng, &Termination::from_run(&self.parts.run))
    }

    /// Plans until `termination`, drawing every random number from `rng`:
    /// first held to the preferred cone margin, then, unless that plan has
    /// the proven fewest switches, to the settings' `cone_margin`; the
    /// preferred plan is kept when it is no worse (docs/design.md §4).
    pub fn solve_with_rng_until<R: RngCore>(
        &self,
        rng: &mut R,
        termination: &Termination,
    ) -> PlannerOutcome {
        let mut out = self.solve_preferring_margin(rng, termination);
        // A run that spent its iterations without a plan reports the
        // deeper bound (the stages' outcomes leave it to here: a failed
        // preferred-margin attempt does not need it; one out of time or
        // cancelled is not kept waiting for it).
        if out.status == PlannerStatus::IterationBudgetSpent {
            out.switch_lower_bound = out.switch_lower_bound.max(self.space.switches_proven());
        }
        out
    }

    /// The outcome known before any search, if there is one: an invalid
    /// start or goal, no usable pusher, or (robust cones) a goal the usable
    /// pushers provably cannot slide the pad to.
    pub(crate) fn early_status(&self) -> Option<PlannerStatus> {
        let space = &self.space;
        let (start, goal) = (space.task.start, space.goal.pose);
        if !space.validator.state_valid(start) {
            Some(PlannerStatus::InvalidStart)
        } else if !space.validator.state_valid(goal) {
            Some(PlannerStatus::InvalidGoal)
        } else if space.usable.is_empty() {
            Some(PlannerStatus::NoUsablePusher)
        } else if space.model == PushModel::RobustCone
            && !super::space::pad_can_reach(&space.task, &space.goal, &space.usable)
        {
            Some(PlannerStatus::GoalUnreachable)
        } else {
            None
        }
    }

    /// Plans held to the settings' `cone_margin` only.
    pub(crate) fn solve_at_margin<R: RngCore>(
        &self,
        rng: &mut R,
        termination: &Termination,
    ) -> PlannerOutcome {
        let started = Instant::now();
        let space = &self.space;
        let (start, goal) = (space.task.start, space.goal.pose);
        let tree = Tree::new(
            start,
            space.metric.distance(start, goal),
            Box::new(LinearNearest::new(space.metric)),
        );
        // The fewest-switch search grows the roadmap first; T-RRT* takes
        // it and goes on from it.
        let mut segments =
            SegmentSearch::new(self, Roadmap::new(tree), Watch::new(termination, started));
        let early = self.early_status();
        if let Some(status) = early {
            return segments.map.outcome(self, status, 0, started);
        }
        if space.goal.reached(start) {
            segments.map.solved_at_root();
            return segments
                .map
                .outcome(self, PlannerStatus::Solved, 0, started);
        }
        if (self.direct() || self.segments()) && !segments.watch.stop_now() {
            segments.connect_goal(0);
        }
        if self.segments() && self.parts.fewest_switches.enabled && segments.map.best.is_none() {
            if let Some(status) = self.fewest_switches(&mut segments, rng, termination, usize::MAX)
            {
                let fans = segments.map.fans;
                return segments.map.outcome(self, status, fans, started);
            }
        }
        let (map, watch) = segments.into_parts();
        let mut search = Search::new(self, map, watch);
        let (iterations, status) = self.run(&mut search, rng, termination, started);
        search.map.refresh_best(self);
        let status = if search.map.best.is_some() {
            PlannerStatus::Solved
        } else {
            status
        };
        search.outcome(status, iterations, started)
    }

    /// The loop: iterate until the budget is spent, the plan is cheap
    /// enough, or it stops improving (patience grows with the plan's switch
    /// count: more pusher changes, more room to improve).
    fn run<R: RngCore>(
        &self,
        search: &mut Search<'_, '_>,
        rng: &mut R,
        termination: &Termination,
        started: Instant,
    ) -> (u64, PlannerStatus) {
        let (s, stop) = (&self.parts.rrt_star, self.parts.run.stop);
        // A plan with the proven fewest switches and one push per pusher
        // cannot be beaten by more than a few 0.1s: accept it at once.
        // (The deeper bound is asked for only once a plan costs more than
        // the straight one's.)
        let threshold = s.cost_threshold.max(self.space.min_switches as f64 + 1.05);
        let cheap_enough = |c: f64, switches: usize| {
            c <= threshold
                || (self.space.seeks_deeper(switches)
                    && c <= self.space.switches_proven() as f64 + 1.05)
        };
        // The long-push search's fans count against the budget.
        let mut iterations = search.map.fans;
        let seeded = search.map.best.is_some() && search.map.fans > 0;
        // (iteration of the first solution, of the last improvement, cost)
        let mut progress: Option<(u64, u64, f64)> = search.map.best.as_ref().map(|b| (0, 0, b.1));
        while iterations < termination.max_iterations {
            if let Some((steps, c)) = &search.map.best {
                let c = *c;
                let switches = crate::model::pusher_switches(steps.iter().map(|s| s.pusher));
                if cheap_enough(c, switches) || stop == Stop::First {
                    break;
                }
                let (first, last, best) = progress.get_or_insert((iterations, iterations, c));
                if c < *best {
                    (*last, *best) = (iterations, c);
                }
                // A plan of the long-push search is already short: T-RRT*
                // gets at most `SEEDED_ROUNDS` rounds of patience to beat it,
                // counted from iteration 0 (its plan is "found" there), so
                // once the rounds spent more fans than that, T-RRT* stops
                // at once. Counting from the rounds' end instead gave 2 of
                // 112 family parts fewer switches (448 -> 445) and many
                // others twice the time (docs/measured.md).
                let rounds = 1 + switches as u64;
                let rounds = if seeded {
                    rounds.min(SEEDED_ROUNDS)
                } else {
                    rounds
                };
                let patience = s.improvement_iterations.max(*first).saturating_mul(rounds);
                if stop != Stop::Budget && iterations - *last >= patience {
                    break;
                }
            }
            if let Some(stop) = termination.should_stop(started) {
                return (iterations, stop);
            }
            iterations += 1;
            search.iterate(rng);
        }
        (iterations, PlannerStatus::IterationBudgetSpent)
    }
}

/// Plans `task` with `settings` until `termination`: the one-call form of
/// [`TrrtStar`].
pub fn plan(
    task: impl Into<Arc<Task>>,
    settings: PlannerSettings,
    termination: &Termination,
) -> Result<PlannerOutcome, Error> {
    Ok(TrrtStar::new(task, settings)?.solve_with(termination))
}
