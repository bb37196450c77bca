//! Cancellation: a run works on a worker with the GIL released while the
//! calling thread checks for signals every [`POLL`]; a Ctrl-C raises the
//! run's cancel flag (docs/design.md §6, "termination") and then
//! `KeyboardInterrupt`.

use fixtureless::planner::CancelToken;
use pyo3::prelude::*;
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

/// How often a waiting call checks for Ctrl-C.
const POLL: Duration = Duration::from_millis(20);

/// A result a worker hands to the waiting caller (`Sync`, unlike a
/// channel's receiver, so the wait can run with the GIL released).
pub struct Slot<T> {
    value: Mutex<Option<T>>,
    ready: Condvar,
}

impl<T> Slot<T> {
    pub fn new() -> Arc<Self> {
        Arc::new(Slot {
            value: Mutex::new(None),
            ready: Condvar::new(),
        })
    }

    pub fn put(&self, v: T) {
        *self.value.lock().unwrap_or_else(|e| e.into_inner()) = Some(v);
        self.ready.notify_all();
    }

    /// The value, if it arrives within `timeout`.
    fn take(&self, timeout: Option<Duration>) -> Option<T> {
        let mut g = self.value.lock().unwrap_or_else(|e| e.into_inner());
        loop {
            if let Some(v) = g.take() {
                return Some(v);
            }
            g = match timeout {
                None => self.ready.wait(g).unwrap_or_else(|e| e.into_inner()),
                Some(t) => {
                    let (g, r) = self
                        .ready
                        .wait_timeout(g, t)
                        .unwrap_or_else(|e| e.into_inner());
                    if r.timed_out() {
                        let mut g = g;
                        return g.take();
                    }
                    g
                }
            };
        }
    }
}

/// Waits for `slot` with the GIL released, checking for signals; on one,
/// raises `cancel`, waits for the run to stop, and returns the signal's
/// exception.
pub fn wait<T: Send>(py: Python<'_>, slot: &Slot<T>, cancel: &CancelToken) -> PyResult<T> {
    loop {
        if let Some(v) = py.detach(|| slot.take(Some(POLL))) {
            return Ok(v);
        }
        if let Err(e) = py.check_signals() {
            cancel.cancel();
            // The run stops within an iteration; wait for it so no work
            // outlives the call.
            let _ = py.detach(|| slot.take(None));
            return Err(e);
        }
    }
}
