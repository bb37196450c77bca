//! When a planning run stops (OMPL's `PlannerTerminationCondition`): an
//! iteration budget, a time budget, and a cancel flag that the caller may
//! raise from any thread. The planner checks it between iterations and,
//! through [`Termination::should_stop`], inside long ones (the candidate
//! loop of the sampled-dynamics propagation, path simplification), so a
//! cancel takes effect within microseconds of the check's granularity.

use super::settings::{PlannerSettings, RunSettings};
use super::status::PlannerStatus;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// A flag shared between the caller and running planners: `cancel()` on any
/// clone stops every run watching it.
#[derive(Debug, Clone, Default)]
pub struct CancelToken(Arc<AtomicBool>);

impl CancelToken {
    /// A token that is not cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// Requests every run watching this token to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether [`CancelToken::cancel`] was called.
    #[inline]
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// The budgets of one run. Build it from the settings
/// ([`Termination::from_settings`]) and add a cancel token if the caller
/// wants to stop the run itself.
#[derive(Debug, Clone)]
pub struct Termination {
    /// Iterations before the run ends with
    /// [`PlannerStatus::IterationBudgetSpent`].
    pub max_iterations: u64,
    /// Wall-clock budget; `None` for none.
    pub time_limit: Option<Duration>,
    /// A flag the caller may raise.
    pub cancel: Option<CancelToken>,
}

impl Termination {
    /// The settings' iteration and time budgets, no cancel flag (a time
    /// limit too large for a [`Duration`] is no limit).
    pub fn from_settings(settings: &PlannerSettings) -> Self {
        Termination {
            max_iterations: settings.max_iterations,
            time_limit: Duration::try_from_secs_f64(settings.time_limit).ok(),
            cancel: None,
        }
    }

    /// The run's iteration and time budgets ([`RunSettings`]), no cancel
    /// flag.
    pub fn from_run(run: &RunSettings) -> Self {
        Termination {
            max_iterations: run.max_iterations,
            time_limit: run.time_limit,
            cancel: None,
        }
    }

    /// What is left of these budgets for a stage that starts now, of a
    /// run that started at `started`: the time limit less the time already
    /// spent (none left: the stage stops at its first check), the same
    /// iteration budget and cancel flag. The stages of one solve share its
    /// clock this way, so a time limit holds for the whole solve.
    pub fn remaining(&self, started: Instant) -> Termination {
        Termination {
            max_iterations: self.max_iterations,
            time_limit: self
                .time_limit
                .map(|limit| limit.saturating_sub(started.elapsed())),
            cancel: self.cancel.clone(),
        }
    }

    /// The same budgets, also stopped by `token`.
    pub fn with_cancel(mut self, token: CancelToken) -> Self {
        self.cancel = Some(token);
        self
    }

    /// Whether the run that started at `started` must stop now because its
    /// time ran out or it was cancelled (the iteration budget is the loop's
    /// own). Cheap: an atomic load, then a clock read.
    #[inline]
    pub fn should_stop(&self, started: Instant) -> Option<PlannerStatus> {
        if self.cancel.as_ref().is_some_and(CancelToken::is_cancelled) {
            return Some(PlannerStatus::Cancelled);
        }
        match self.time_limit {
            Some(limit) if started.elapsed() > limit => Some(PlannerStatus::TimeBudgetSpent),
            _ => None,
        }
    }
}

/// Counts calls and asks the [`Termination`] only every `EVERY`-th time, for
/// loops whose body is cheaper than a clock read.
#[derive(Debug)]
pub(crate) struct Watch<'t> {
    termination: &'t Termination,
    started: Instant,
    count: u32,
    stopped: bool,
}

impl<'t> Watch<'t> {
    const EVERY: u32 = 32;

    pub(crate) fn new(termination: &'t Termination, started: Instant) -> Self {
        Watch {
            termination,
            started,
            count: 0,
            stopped: false,
        }
    }

    /// Whether to stop; once true, always true.
    #[inline]
    pub(crate) fn stop(&mut self) -> bool {
        if !self.stopped {
            self.count += 1;
            if self.count >= Self::EVERY {
                self.count = 0;
                self.stopped = self.termination.should_stop(self.started).is_some();
            }
        }
        self.stopped
    }

    /// Whether to stop, asking the termination condition now.
    #[inline]
    pub(crate) fn stop_now(&mut self) -> bool {
        if !self.stopped {
            self.stopped = self.termination.should_stop(self.started).is_some();
        }
        self.stopped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cancel_on_a_clone_reaches_the_original() {
        let token = CancelToken::new();
        let t = Termination::from_settings(&PlannerSettings::default()).with_cancel(token.clone());
        let started = Instant::now();
        assert_eq!(t.should_stop(started), None);
        token.clone().cancel();
        assert_eq!(t.should_stop(started), Some(PlannerStatus::Cancelled));
    }

    #[test]
    fn what_remains_is_the_limit_less_the_time_spent_and_never_negative() {
        let t = Termination {
            max_iterations: 7,
            time_limit: Some(Duration::from_secs(10)),
            cancel: Some(CancelToken::new()),
        };
        let started = Instant::now() - Duration::from_secs(4);
        let left = t.remaining(started).time_limit.unwrap();
        assert!(
            left <= Duration::from_secs(6) && left > Duration::from_secs(5),
            "{left:?}"
        );
        let spent = Instant::now() - Duration::from_secs(11);
        assert_eq!(t.remaining(spent).time_limit, Some(Duration::ZERO));
        assert_eq!(t.remaining(spent).max_iterations, 7);
        assert!(t.remaining(spent).cancel.is_some());
        let unlimited = Termination {
            time_limit: None,
            ..t
        };
        assert_eq!(unlimited.remaining(spent).time_limit, None);
    }

    #[test]
    fn the_time_limit_stops_a_run() {
        let t = Termination {
            max_iterations: 1,
            time_limit: Some(Duration::ZERO),
            cancel: None,
        };
        let started = Instant::now() - Duration::from_millis(1);
        assert_eq!(t.should_stop(started), Some(PlannerStatus::TimeBudgetSpent));
        let mut w = Watch::new(&t, started);
        assert!(w.stop_now() && w.stop());
    }
}
