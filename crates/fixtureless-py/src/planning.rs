//! `plan`, `plan_many`, `_atlas` and `verify`.
//!
//! Planning runs with the GIL released, on a worker (a rayon thread for
//! `plan`, a scoped thread driving the rayon pool for `plan_many`), while
//! the calling thread waits for it and for Ctrl-C ([`crate::cancel`]).

use crate::cancel::{wait, Slot};
use crate::errors::{to_py, IntoPy};
use crate::plan::Plan;
use crate::settings::settings;
use crate::task::Task;
use fixtureless::error::Error;
use fixtureless::io::PlanFile;
use fixtureless::planner::{
    plan_many_with, BatchOptions, CancelToken, Query, Spelling, Termination, TrrtStar,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

/// Plans a regrasp of `task`.
///
/// `seed` seeds the planner (default: the task file's `[planner] seed`, as
/// the CLI's; the same task, settings and seed give the same plan, byte for
/// byte); `goal` (`[x mm, z mm, θ deg]`) replaces the task's
/// goal, or `goal_region` (`{"x": (min, max), "z": ..., "theta": ...}`, mm,
/// mm, deg) with a box any pose of which will do; `time_limit` (seconds) and any `[planner]` key given as a keyword
/// (`max_iterations=...`, `long_pushes=...`) override the task file's
/// settings. Not solved is a status (`plan.solved`, `plan.status`), never
/// an exception; invalid settings raise `TaskError`. Ctrl-C stops the run
/// and raises `KeyboardInterrupt`.
#[pyfunction]
#[pyo3(signature = (task, seed = None, goal = None, time_limit = None, goal_region = None, **settings_kwargs))]
pub fn plan(
    py: Python<'_>,
    task: &Bound<'_, Task>,
    seed: Option<u64>,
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
        let regioned = Bound::new(py, task.get().regioned(crate::region::region_of(d)?)?)?;
        return plan(py, &regioned, seed, None, time_limit, None, settings_kwargs);
    }
    // The time limit counts from here: building the planner is part of it.
    let began = std::time::Instant::now();
    let t = task.get();
    let seed = seed.unwrap_or(t.settings.seed);
    let s = settings(t, seed, time_limit, settings_kwargs)?;
    // Aimed once: the goal checked as the file's, the planner aimed at it,
    // and the diagnosis made of the task as planned.
    let aimed = goal.map(|g| t.aimed(g)).transpose()?;
    let mut planner = TrrtStar::new(Arc::clone(&t.task), s.clone()).py()?;
    if let Some(a) = &aimed {
        planner = planner.with_goal(a.task.goal);
    }
    let cancel = CancelToken::new();
    let termination = Termination::from_settings(planner.settings())
        .remaining(began)
        .with_cancel(cancel.clone());
    let slot = Slot::new();
    let put = Arc::clone(&slot);
    rayon::spawn(move || put.put(planner.solve_with(&termination)));
    let out = wait(py, &slot, &cancel)?;
    let planned = aimed.as_ref().map_or(&t.task, |a| &a.task);
    let notes = fixtureless::planner::diagnose(planned, &s, &out, Spelling::Keywords);
    Ok(Plan {
        file: PlanFile::from_outcome(&t.task, seed, &out),
        task: Some(task.clone().unbind()),
        goal,
        notes,
    })
}

/// Plans every (goal, seed) pair in parallel, with the GIL released:
/// `goals` is an array `(g, 3)` of `[x mm, z mm, θ deg]` (`None`: the
/// task's goal), `seeds` a list of seeds (`None`: the task file's
/// `[planner] seed`), `threads` the worker count (`None`: all cores; at
/// most 1024). Returns `plans[goal][seed]`, each equal to the `plan` call
/// with that goal and seed; every plan shares the one task. Ctrl-C cancels
/// the whole batch.
#[pyfunction]
#[pyo3(signature = (task, goals = None, seeds = None, threads = None, time_limit = None, **settings_kwargs))]
pub fn plan_many(
    py: Python<'_>,
    task: &Bound<'_, Task>,
    goals: Option<&Bound<'_, PyAny>>,
    seeds: Option<Vec<u64>>,
    threads: Option<usize>,
    time_limit: Option<f64>,
    settings_kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Vec<Plan>>> {
    let t = task.get();
    let seeds = seeds.unwrap_or_else(|| vec![t.settings.seed]);
    if seeds.is_empty() {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "seeds: give at least one seed",
        ));
    }
    if let Some(n) = threads.filter(|&n| n > fixtureless::limits::MAX_THREADS) {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "threads: must be from 1 to {} (None: all cores), got {n}",
            fixtureless::limits::MAX_THREADS
        )));
    }
    let s = settings(t, seeds[0], time_limit, settings_kwargs)?;
    let goals: Vec<Option<[f64; 3]>> = match goals {
        None => vec![None],
        Some(g) => goal_rows(g)?.into_iter().map(Some).collect(),
    };
    let mut queries: Vec<Query> = Vec::with_capacity(goals.len() * seeds.len());
    for (i, g) in goals.iter().enumerate() {
        // Outside the limits is an error for the batch; a goal where the
        // pad does not fit is a status in its slot (`invalid_goal`), as an
        // atlas cell's is, so one bad goal does not void a thousand.
        let goal = match g {
            Some(g) => {
                if let Some(why) = fixtureless::limits::configuration_fault(*g) {
                    return Err(to_py(Error::task(&t.source, format!("goals[{i}]"), why)));
                }
                Some(fixtureless::se2::Pose::from_mm_deg(*g))
            }
            None => None,
        };
        queries.extend(seeds.iter().map(|&seed| Query { goal, seed }));
    }
    let cancel = CancelToken::new();
    let options = BatchOptions {
        threads,
        cancel: Some(cancel.clone()),
    };
    let arc = Arc::clone(&t.task);
    let slot = Slot::new();
    // Each outcome becomes its plan file on the worker that planned it, and
    // its tree is dropped there.
    let files = std::thread::scope(|scope| {
        scope.spawn(|| {
            let files = plan_many_with(&arc, &s, &queries, &options, |o, q| {
                PlanFile::from_outcome(&arc, q.seed, &o)
            });
            slot.put(files)
        });
        wait(py, &slot, &cancel)
    })?
    .py()?;
    let shared = task.clone().unbind();
    let mut rows = Vec::with_capacity(goals.len());
    let mut it = files.into_iter();
    for g in &goals {
        let mut row = Vec::with_capacity(seeds.len());
        for _ in 0..seeds.len() {
            let file = it.next().expect("one plan per query");
            row.push(Plan {
                file,
                task: Some(shared.clone_ref(py)),
                goal: *g,
                notes: Vec::new(),
            });
        }
        rows.push(row);
    }
    Ok(rows)
}

/// `goals` as rows `[x, z, θ]`: a sequence of triples or an `(n, 3)` array;
/// anything else is a `ValueError` that says what was given.
fn goal_rows(goals: &Bound<'_, PyAny>) -> PyResult<Vec<[f64; 3]>> {
    if let Ok(rows) = goals.extract::<Vec<[f64; 3]>>() {
        return Ok(rows);
    }
    let one = goals.extract::<[f64; 3]>().is_ok();
    Err(pyo3::exceptions::PyValueError::new_err(if one {
        "goals: expected several goals, an (n, 3) array or a list of [x, z, theta]; got one goal: pass goals=[goal] (or plan(task, goal=goal))".to_string()
    } else {
        format!(
            "goals: expected an (n, 3) array or a list of [x, z, theta] (mm, mm, deg), got {}",
            goals.repr().map(|r| r.to_string()).unwrap_or_default()
        )
    }))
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
    let (tmin, tmax, tn) = theta.unwrap_or((g, g, 1));
    let grid = Grid {
        x: Axis::new(x.0, x.1, x.2, "x").py()?,
        z: Axis::new(z.0, z.1, z.2, "z").py()?,
        theta: Axis::angle(tmin, tmax, tn, "theta").py()?,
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
