//! Batch planning: many (goal, seed) queries of one task in parallel with
//! rayon. Results come back in input order and equal one-at-a-time runs
//! (every run draws from its own seeded generator and shares nothing
//! mutable); a query that cannot be solved is a status in its slot, never
//! an abort of the batch.

use super::settings::PlannerSettings;
use super::status::{PlannerOutcome, PlannerStatus};
use super::termination::{CancelToken, Termination};
use super::TrrtStar;
use crate::error::Error;
use crate::model::Task;
use crate::se2::Pose;
use rayon::prelude::*;
use std::sync::Arc;

/// One query of a batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    /// The goal (mm, rad); `None` for the task's own.
    pub goal: Option<Pose>,
    /// The planner seed.
    pub seed: u64,
}

impl Query {
    /// The task's goal with `seed`.
    pub fn seed(seed: u64) -> Self {
        Query { goal: None, seed }
    }
}

/// How a batch runs.
#[derive(Debug, Clone, Default)]
pub struct BatchOptions {
    /// Worker threads; `None` for rayon's global pool (all cores, or
    /// `RAYON_NUM_THREADS`). `Some(0)` also means all cores.
    pub threads: Option<usize>,
    /// A flag that stops every run of the batch (each then reports
    /// [`super::PlannerStatus::Cancelled`] unless already solved).
    pub cancel: Option<CancelToken>,
}

/// Plans every query of `queries` for `task` with `settings` (each query's
/// seed replaces `settings.seed`), on `options.threads` threads. Invalid
/// settings, or a propagation the task cannot support, are an error for the
/// whole batch (they are the same for every query); everything else is a
/// status in the query's slot.
pub fn plan_many(
    task: &Arc<Task>,
    settings: &PlannerSettings,
    queries: &[Query],
    options: &BatchOptions,
) -> Result<Vec<PlannerOutcome>, Error> {
    plan_many_with(task, settings, queries, options, |o, _| o)
}

/// [`plan_many`], handing each outcome to `keep` on the worker as soon as
/// its query is planned, so a batch holds only what `keep` returns (a
/// plan file, a switch count), not every run's tree until the last one
/// ends. Once `options.cancel` is raised, the queries not yet started are
/// not set up at all: each is reported [`super::PlannerStatus::Cancelled`]
/// at once, so a cancelled batch of many short plans stops within one
/// plan's setup.
pub fn plan_many_with<T: Send>(
    task: &Arc<Task>,
    settings: &PlannerSettings,
    queries: &[Query],
    options: &BatchOptions,
    keep: impl Fn(PlannerOutcome, &Query) -> T + Sync,
) -> Result<Vec<T>, Error> {
    check_threads(options.threads)?;
    // Fail fast, once, on what would fail for every query.
    let first = TrrtStar::new(Arc::clone(task), settings.clone())?;
    let run = |q: &Query| -> T {
        let mut s = settings.clone();
        s.seed = q.seed;
        let stopped = options
            .cancel
            .as_ref()
            .is_some_and(CancelToken::is_cancelled);
        let out = if stopped {
            cancelled(&first, q.goal)
        } else {
            let mut planner =
                TrrtStar::new(Arc::clone(task), s).expect("settings were checked for this task");
            if let Some(goal) = q.goal {
                planner = planner.with_goal(goal);
            }
            let mut termination = Termination::from_settings(planner.settings());
            if let Some(token) = &options.cancel {
                termination = termination.with_cancel(token.clone());
            }
            planner.solve_with(&termination)
        };
        keep(out, q)
    };
    match options.threads {
        // One thread: the calling one.
        Some(1) => Ok(queries.iter().map(run).collect()),
        // rayon's global pool when it has the threads asked for, else a
        // pool of its own.
        threads => on_pool(threads, || queries.par_iter().map(run).collect()).map(|(v, _)| v),
    }
}

/// The outcome of a query cancelled before it started (once the batch's
/// cancel flag is up): status [`PlannerStatus::Cancelled`], no steps, the
/// start as the closest pose to `goal` (the task's when `None`), and the
/// trivial switch bound 0; nothing is set up for it.
fn cancelled(planner: &TrrtStar, goal: Option<Pose>) -> PlannerOutcome {
    let space = &planner.space;
    let start = space.task.start;
    let goal = goal.unwrap_or(space.goal.pose);
    PlannerOutcome {
        status: PlannerStatus::Cancelled,
        plan: crate::model::Plan {
            solved: false,
            ..planner.plan_record()
        },
        cost: 0.0,
        switch_lower_bound: 0,
        cone_margin: planner.settings().cone_margin,
        closest: start,
        closest_distance: space.metric.distance(start, goal),
        iterations: 0,
        nodes: 0,
        plan_time_s: 0.0,
        tree: Vec::new(),
    }
}

/// The most worker threads a batch, an atlas or a bench starts
/// ([`crate::limits::MAX_THREADS`]); more is refused at once, not after
/// the system has spent seconds failing to start them.
pub(crate) fn check_threads(threads: Option<usize>) -> Result<(), Error> {
    match threads {
        Some(n) if n > crate::limits::MAX_THREADS => Err(Error::argument(
            "threads",
            format!(
                "must be from 1 to {} (0 or none: all cores), got {n}",
                crate::limits::MAX_THREADS
            ),
        )),
        _ => Ok(()),
    }
}

/// Runs `f` on rayon's global pool when `threads` is `None`, 0 or the
/// global pool's size (no start-up cost, warm allocator arenas), else on a
/// pool of `threads` threads; returns its result and the thread count.
pub(crate) fn on_pool<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<(T, usize), Error> {
    check_threads(threads)?;
    match threads {
        Some(n) if n != 0 && n != rayon::current_num_threads() => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| {
                    Error::argument("threads", format!("cannot start {n} worker threads: {e}"))
                })?;
            Ok((pool.install(f), n))
        }
        _ => Ok((f(), rayon::current_num_threads())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t_shape() -> (Arc<Task>, PlannerSettings) {
        let l = crate::examples::EXAMPLES[2].load().unwrap();
        (Arc::new(l.task), l.settings)
    }

    #[test]
    fn a_batch_cancelled_before_it_starts_sets_up_no_query() {
        let (task, settings) = t_shape();
        let cancel = CancelToken::new();
        cancel.cancel();
        let queries: Vec<Query> = (1..=1000).map(Query::seed).collect();
        let options = BatchOptions {
            threads: Some(1),
            cancel: Some(cancel),
        };
        let out = plan_many(&task, &settings, &queries, &options).unwrap();
        assert_eq!(out.len(), 1000);
        assert!(out.iter().all(|o| o.status == PlannerStatus::Cancelled
            && o.iterations == 0
            && o.tree.is_empty()));
    }

    #[test]
    fn each_outcome_is_kept_as_the_caller_asks_and_equals_a_single_run() {
        let (task, settings) = t_shape();
        let queries: Vec<Query> = (1..=4).map(Query::seed).collect();
        let options = BatchOptions {
            threads: Some(2),
            cancel: None,
        };
        let kept = plan_many_with(&task, &settings, &queries, &options, |o, q| {
            (q.seed, o.plan.pusher_switches(), o.plan.steps.len())
        })
        .unwrap();
        for (k, q) in kept.iter().zip(&queries) {
            let mut s = settings.clone();
            s.seed = q.seed;
            let single = TrrtStar::new(Arc::clone(&task), s).unwrap().solve();
            assert_eq!(
                *k,
                (
                    q.seed,
                    single.plan.pusher_switches(),
                    single.plan.steps.len()
                )
            );
        }
    }

    #[test]
    fn a_thread_count_past_the_limit_is_refused_at_once() {
        let (task, settings) = t_shape();
        let options = BatchOptions {
            threads: Some(1_000_000),
            cancel: None,
        };
        let e = plan_many(&task, &settings, &[Query::seed(1)], &options).unwrap_err();
        assert_eq!(e.field(), "threads");
        assert!(e.problem().contains("from 1 to 1024"), "{e}");
    }
}
