//! Batch planning: many (goal, seed) queries of one task in parallel with
//! rayon. Results come back in input order and equal one-at-a-time runs
//! (every run draws from its own seeded generator and shares nothing
//! mutable); a query that cannot be solved is a status in its slot, never
//! an abort of the batch.

use super::settings::PlannerSettings;
use super::status::PlannerOutcome;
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
    // Fail fast, once, on what would fail for every query.
    TrrtStar::new(Arc::clone(task), settings.clone())?;
    let run = |q: &Query| -> PlannerOutcome {
        let mut s = settings.clone();
        s.seed = q.seed;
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
    match options.threads {
        // One thread: the calling one.
        Some(1) => Ok(queries.iter().map(run).collect()),
        // rayon's global pool when it has the threads asked for, else a
        // pool of its own.
        threads => on_pool(threads, || queries.par_iter().map(run).collect()).map(|(v, _)| v),
    }
}

/// Runs `f` on rayon's global pool when `threads` is `None`, 0 or the
/// global pool's size (no start-up cost, warm allocator arenas), else on a
/// pool of `threads` threads; returns its result and the thread count.
pub(crate) fn on_pool<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<(T, usize), Error> {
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
