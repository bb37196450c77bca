//! `plan`, `plan_many`, `verify` and `execute`.
//!
//! Planning runs with the GIL released, on a worker (a rayon thread for
//! `plan`, a scoped thread driving the rayon pool for `plan_many`), while
//! the calling thread checks for signals every [`POLL`]: a Ctrl-C raises
//! the cancel flag of the run (docs/design.md §6, "termination") and then
//! `KeyboardInterrupt`.

use crate::errors::{to_py, IntoPy};
use crate::plan::Plan;
use crate::task::Task;
use fixtureless::error::Error;
use fixtureless::execute::{execute as core_execute, ExecuteSettings};
use fixtureless::io::{MotionFile, PlanFile};
use fixtureless::planner::{
    plan_many as core_plan_many, BatchOptions, CancelToken, PlannerOutcome, PlannerSettings, Query,
    Termination, TrrtStar,
};
use fixtureless::se2::Pose;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

/// How often a waiting call checks for Ctrl-C.
const POLL: Duration = Duration::from_millis(20);

/// The task's settings with `overrides` (a dict of `[planner]` keys), the
/// seed and the time limit; every value is validated (a `TaskError` names
/// `planner.<key>`).
fn settings(
    task: &Task,
    seed: u64,
    time_limit: Option<f64>,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<PlannerSettings> {
    let mut s = task.settings.clone();
    if let Some(d) = overrides.filter(|d| !d.is_empty()) {
        let text = crate::json::dumps(d.as_any())?;
        let extra: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| to_py(Error::setting("planner", e.to_string())))?;
        let mut base = serde_json::to_value(&s).expect("settings serialise");
        if let (Some(b), Some(x)) = (base.as_object_mut(), extra.as_object()) {
            for (k, v) in x {
                if !b.contains_key(k) {
                    return Err(to_py(Error::setting(
                        format!("planner.{k}"),
                        "is not a planner setting (see the README's [planner] table)",
                    )));
                }
                b.insert(k.clone(), v.clone());
            }
        }
        s = serde_json::from_value(base).map_err(|e| {
            to_py(Error::setting(
                "planner",
                format!("a keyword argument has the wrong type: {e}"),
            ))
        })?;
    }
    s.seed = seed;
    if let Some(t) = time_limit {
        s.time_limit = t;
    }
    s.validate().py()?;
    Ok(s)
}

fn goal_pose(goal: [f64; 3]) -> PyResult<Pose> {
    if goal.iter().any(|x| !x.is_finite()) {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "goal: the pose must be finite, got {goal:?}"
        )));
    }
    Ok(Pose::from_mm_deg(goal))
}

/// A result a worker hands to the waiting caller (`Sync`, unlike a
/// channel's receiver, so the wait can run with the GIL released).
pub struct Slot<T> {
    value: Mutex<Option<T>>,
    ready: Condvar,
}

impl<T> Slot<T> {
    fn new() -> Arc<Self> {
        Arc::new(Slot {
            value: Mutex::new(None),
            ready: Condvar::new(),
        })
    }

    fn put(&self, v: T) {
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
fn wait<T: Send>(py: Python<'_>, slot: &Slot<T>, cancel: &CancelToken) -> PyResult<T> {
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

/// `task` aimed at `goal` when the call gave one (so `verify` and the
/// figure of its plans use that goal), else `task`.
fn task_for(py: Python<'_>, task: &Bound<'_, Task>, goal: Option<[f64; 3]>) -> PyResult<Py<Task>> {
    Ok(match goal {
        None => task.clone().unbind(),
        Some(g) => Py::new(py, task.get().aimed(g))?,
    })
}

/// Plans a regrasp of `task`.
///
/// `seed` seeds the planner (the same task, settings and seed give the same
/// plan, byte for byte); `goal` (`[x mm, z mm, θ deg]`) replaces the task's
/// goal, or `goal_region` (`{"x": (min, max), "z": ..., "theta": ...}`, mm,
/// mm, deg) with a box any pose of which will do; `time_limit` (seconds) and any `[planner]` key given as a keyword
/// (`max_iterations=...`, `long_pushes=...`) override the task file's
/// settings. Not solved is a status (`plan.solved`, `plan.status`), never
/// an exception; invalid settings raise `TaskError`. Ctrl-C stops the run
/// and raises `KeyboardInterrupt`.
#[pyfunction]
#[pyo3(signature = (task, seed = 1, goal = None, time_limit = None, goal_region = None, **settings_kwargs))]
pub fn plan(
    py: Python<'_>,
    task: &Bound<'_, Task>,
    seed: u64,
    goal: Option<[f64; 3]>,
    time_limit: Option<f64>,
    goal_region: Option<&Bound<'_, PyDict>>,
    settings_kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Plan> {
    if let Some(d) = goal_region {
        if goal.is_some() {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "give goal or goal_region, not both",
            ));
        }
        let regioned = Bound::new(py, task.get().regioned(crate::task::region_of(d)?)?)?;
        return plan(py, &regioned, seed, None, time_limit, None, settings_kwargs);
    }
    let t = task.get();
    let s = settings(t, seed, time_limit, settings_kwargs)?;
    let mut planner = TrrtStar::new(Arc::clone(&t.task), s).py()?;
    if let Some(g) = goal {
        planner = planner.with_goal(goal_pose(g)?);
    }
    let cancel = CancelToken::new();
    let termination = Termination::from_settings(planner.settings()).with_cancel(cancel.clone());
    let slot = Slot::new();
    let put = Arc::clone(&slot);
    rayon::spawn(move || put.put(planner.solve_with(&termination)));
    let out = wait(py, &slot, &cancel)?;
    Ok(Plan {
        file: PlanFile::from_outcome(&t.task, seed, &out),
        task: Some(task_for(py, task, goal)?),
    })
}

/// Plans every (goal, seed) pair in parallel, with the GIL released:
/// `goals` is an array `(g, 3)` of `[x mm, z mm, θ deg]` (`None`: the
/// task's goal), `seeds` a list of seeds, `threads` the worker count
/// (`None`: all cores). Returns `plans[goal][seed]`, each equal to the
/// `plan` call with that goal and seed. Ctrl-C cancels the whole batch.
#[pyfunction]
#[pyo3(signature = (task, goals = None, seeds = None, threads = None, time_limit = None, **settings_kwargs))]
pub fn plan_many(
    py: Python<'_>,
    task: &Bound<'_, Task>,
    goals: Option<Vec<[f64; 3]>>,
    seeds: Option<Vec<u64>>,
    threads: Option<usize>,
    time_limit: Option<f64>,
    settings_kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Vec<Plan>>> {
    let t = task.get();
    let seeds = seeds.unwrap_or_else(|| vec![1]);
    if seeds.is_empty() {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "seeds: give at least one seed",
        ));
    }
    let s = settings(t, seeds[0], time_limit, settings_kwargs)?;
    let goals: Vec<Option<[f64; 3]>> = match goals {
        None => vec![None],
        Some(g) => g.into_iter().map(Some).collect(),
    };
    let mut queries: Vec<Query> = Vec::with_capacity(goals.len() * seeds.len());
    for g in &goals {
        let goal = g.map(goal_pose).transpose()?;
        queries.extend(seeds.iter().map(|&seed| Query { goal, seed }));
    }
    let cancel = CancelToken::new();
    let options = BatchOptions {
        threads,
        cancel: Some(cancel.clone()),
    };
    let arc = Arc::clone(&t.task);
    let slot = Slot::new();
    // The plan files are made (and the outcomes dropped) on the workers too.
    let sequential = threads == Some(1);
    let files = std::thread::scope(|scope| {
        scope.spawn(|| {
            let files = core_plan_many(&arc, &s, &queries, &options).map(|outs| {
                let file =
                    |(o, q): (PlannerOutcome, &Query)| PlanFile::from_outcome(&arc, q.seed, &o);
                if sequential {
                    outs.into_iter().zip(&queries).map(file).collect::<Vec<_>>()
                } else {
                    use rayon::prelude::*;
                    outs.into_par_iter()
                        .zip(queries.par_iter())
                        .map(file)
                        .collect()
                }
            });
            slot.put(files)
        });
        wait(py, &slot, &cancel)
    })?
    .py()?;
    let mut rows = Vec::with_capacity(goals.len());
    let mut it = files.into_iter();
    for g in &goals {
        let owner = task_for(py, task, *g)?;
        let mut row = Vec::with_capacity(seeds.len());
        for _ in 0..seeds.len() {
            let file = it.next().expect("one plan per query");
            row.push(Plan {
                file,
                task: Some(owner.clone_ref(py)),
            });
        }
        rows.push(row);
    }
    Ok(rows)
}

/// The regrasp atlas as `fixtureless map` writes it (a dict of the
/// `atlas.json` shape); `x`, `z` and `theta` are `(min, max, n)` (mm, mm,
/// degrees; `theta` defaults to the task goal's angle), `cells` an optional
/// `(start, end)` range of cell indices (one shard), `regions` plans to
/// each cell's goal region (`map --regions`). `fixtureless.atlas` wraps it
/// and adds the `switches` array.
#[pyfunction]
#[pyo3(signature = (task, x, z, theta = None, seeds = 1, threads = None, time_limit = None, cells = None, regions = false, **settings_kwargs))]
#[allow(clippy::too_many_arguments)]
pub fn _atlas<'py>(
    py: Python<'py>,
    task: &Bound<'py, Task>,
    x: (f64, f64, usize),
    z: (f64, f64, usize),
    theta: Option<(f64, f64, usize)>,
    seeds: u64,
    threads: Option<usize>,
    time_limit: Option<f64>,
    cells: Option<(usize, usize)>,
    regions: bool,
    settings_kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    use fixtureless::atlas::{atlas, AtlasOptions, Axis, Grid};
    let t = task.get();
    let s = settings(t, 1, time_limit, settings_kwargs)?;
    let g = t.task.goal.to_mm_deg()[2];
    let axis = |(min, max, n): (f64, f64, usize), name: &str| Axis::new(min, max, n, name).py();
    let grid = Grid {
        x: axis(x, "x")?,
        z: axis(z, "z")?,
        theta: axis(theta.unwrap_or((g, g, 1)), "theta")?,
    };
    let cancel = CancelToken::new();
    let options = AtlasOptions {
        threads,
        cancel: Some(cancel.clone()),
        cells: cells.map(|(a, b)| a..b),
        regions,
    };
    let arc = Arc::clone(&t.task);
    let slot = Slot::new();
    let text = std::thread::scope(|scope| {
        scope.spawn(|| {
            let out = atlas(&arc, &s, &grid, seeds, &options, &|_| {})
                .map(|a| fixtureless::io::AtlasFile::new(&arc, &a).to_json());
            slot.put(out)
        });
        wait(py, &slot, &cancel)
    })?
    .py()?;
    crate::json::loads(py, &text)
}

/// Checks `plan` against `task` as `fixtureless verify` does: returns the
/// faults, empty when the plan is certified (every push inside its robust
/// cone, or eq. (7) for sampled-dynamics plans, the pad on the object all
/// along, steps joined, start and goal right).
#[pyfunction]
pub fn verify(task: &Bound<'_, Task>, plan: &Bound<'_, Plan>) -> Vec<String> {
    plan.get().file.verify(&task.get().task).faults
}

/// The plan run in the world against the task's ledge, as `fixtureless
/// execute` does: a dict of `"t"` (`np.ndarray (m,)`, s), `"gripper"` and
/// `"object"` (`np.ndarray (m, 3)`, world poses x mm, z mm, θ deg),
/// `"phase"` and `"pusher"` (lists of `m` str), `"task"` and `"feature"`:
/// the data of `motion.json`. A plan that does not verify raises
/// `PlanError`.
#[pyfunction]
pub fn execute<'py>(
    py: Python<'py>,
    task: &Bound<'py, Task>,
    plan: &Bound<'py, Plan>,
) -> PyResult<Bound<'py, PyDict>> {
    let t = &task.get().task;
    let core_plan = plan.get().file.resolve(t, "<plan>").py()?;
    let motion = core_execute(t, &core_plan, t.feature(), &ExecuteSettings::default()).py()?;
    let file = MotionFile::new(t, &motion);
    let m = file.waypoints.len();
    let out = PyDict::new(py);
    out.set_item("task", &file.task)?;
    let feature = serde_json::to_string(&file.feature).expect("features serialise");
    out.set_item("feature", crate::json::loads(py, &feature)?)?;
    let ts: Vec<f64> = file.waypoints.iter().map(|w| w.t).collect();
    out.set_item("t", PyArray1::from_vec(py, ts))?;
    for (key, pick) in [
        (
            "gripper",
            (|w| w.gripper) as fn(&fixtureless::io::WaypointRecord) -> [f64; 3],
        ),
        ("object", |w| w.object),
    ] {
        let flat: Vec<f64> = file.waypoints.iter().flat_map(pick).collect();
        out.set_item(key, PyArray1::from_vec(py, flat).reshape([m, 3])?)?;
    }
    let phases: Vec<String> = file
        .waypoints
        .iter()
        .map(|w| {
            serde_json::to_value(w.phase)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default()
        })
        .collect();
    out.set_item("phase", phases)?;
    let pushers: Vec<String> = file.waypoints.iter().map(|w| w.pusher.clone()).collect();
    out.set_item("pusher", pushers)?;
    Ok(out)
}
