//! The regrasp atlas: from the task's start, a plan to every goal of a
//! grid, in parallel, keeping per cell the best plan over seeds `1..=K`
//! (fewest pusher switches, then lowest cost, then lowest seed). The
//! paper's closing point, that one simple feature is a "universal fixture"
//! for many regrasps (Chavan-Dafle & Rodriguez 2018, §VII), made
//! measurable for a user's own part.
//!
//! A goal where the pad does not fit on the object is a cell with status
//! [`CellStatus::InvalidGoal`] and the reason, never an error. Cells are in
//! x-major, then z, then θ order, and each cell's result depends only on
//! its goal and the seeds, so the atlas is the same on any number of
//! threads (timings aside).

mod grid;

pub use grid::{Axis, Grid, MAX_AXIS_POINTS, MAX_CELLS};

use crate::error::Error;
use crate::model::{GoalBox, Task};
use crate::planner::{CancelToken, PlannerOutcome, PlannerSettings, Termination, TrrtStar};
use crate::se2::Pose;
use rayon::prelude::*;
use std::sync::Arc;
use std::time::Instant;

/// What became of one goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellStatus {
    /// Some seed reached the goal.
    Solved,
    /// Every seed stopped on a budget (or a proof that the goal cannot be
    /// reached); the cell keeps the pushes to the closest pose.
    NotSolved,
    /// The pad does not fit on the object at the goal.
    InvalidGoal,
}

impl CellStatus {
    /// `solved`, `not-solved` or `invalid-goal`.
    pub fn as_str(&self) -> &'static str {
        match self {
            CellStatus::Solved => "solved",
            CellStatus::NotSolved => "not-solved",
            CellStatus::InvalidGoal => "invalid-goal",
        }
    }
}

/// One goal of the atlas and its best plan.
#[derive(Debug, Clone)]
pub struct Cell {
    /// `[x mm, z mm, θ deg]`.
    pub goal: [f64; 3],
    /// The cell's goal region, when the atlas plans to regions
    /// ([`AtlasOptions::regions`]): any pose of it will do.
    pub region: Option<GoalBox>,
    /// What became of it.
    pub status: CellStatus,
    /// The seed of the kept plan (`None` for an invalid goal).
    pub seed: Option<u64>,
    /// The kept plan's outcome (`None` for an invalid goal).
    pub outcome: Option<PlannerOutcome>,
    /// Why the goal is not solved: the budget that ran out, or why the
    /// goal is invalid; `None` when solved.
    pub reason: Option<String>,
}

/// A computed atlas.
#[derive(Debug, Clone)]
pub struct Atlas {
    /// The grid planned over.
    pub grid: Grid,
    /// Seeds `1..=seeds` per cell.
    pub seeds: u64,
    /// One cell per goal, in [`Grid::goals`] order (only those of
    /// [`AtlasOptions::cells`] when given).
    pub cells: Vec<Cell>,
    /// Wall-clock time of the whole atlas, seconds.
    pub wall_s: f64,
    /// Worker threads used.
    pub threads: usize,
}

/// How to run an atlas.
#[derive(Debug, Clone, Default)]
pub struct AtlasOptions {
    /// Worker threads (`None`: all cores).
    pub threads: Option<usize>,
    /// A flag that stops every remaining run.
    pub cancel: Option<CancelToken>,
    /// Plan only these cells (indices into [`Grid::goals`]): one shard of
    /// an atlas spread over machines. `None`: all of them.
    pub cells: Option<std::ops::Range<usize>>,
    /// Plan to each cell's goal region ([`Grid::region_of`]: the grid
    /// cell around its goal) instead of to its goal pose: where the pad
    /// can get with how few switches, anywhere in the cell.
    pub regions: bool,
}

/// Whether outcome `a` (of seed `sa`) is a better plan than `b` (of `sb`):
/// solved first, then fewest switches, lowest cost, lowest seed; among
/// unsolved ones the closest to the goal, then the lowest seed.
fn better(a: &PlannerOutcome, sa: u64, b: &PlannerOutcome, sb: u64) -> bool {
    let (ia, ib) = (a.status.is_solved(), b.status.is_solved());
    if ia != ib {
        return ia;
    }
    let key = |o: &PlannerOutcome, s: u64| {
        if o.status.is_solved() {
            (o.plan.pusher_switches() as f64, o.cost, s)
        } else {
            (o.closest_distance, 0.0, s)
        }
    };
    let (ka, kb) = (key(a, sa), key(b, sb));
    (ka.0, ka.1)
        .partial_cmp(&(kb.0, kb.1))
        .map(|o| o.then(ka.2.cmp(&kb.2)).is_lt())
        .unwrap_or(false)
}

/// The cell of `goal`: every seed planned, the best kept.
fn cell(
    task: &Arc<Task>,
    settings: &PlannerSettings,
    goal: [f64; 3],
    region: Option<GoalBox>,
    seeds: u64,
    cancel: &Option<CancelToken>,
) -> Cell {
    let pose = Pose::from_mm_deg(goal);
    let invalid = |reason: String| Cell {
        goal,
        region,
        status: CellStatus::InvalidGoal,
        seed: None,
        outcome: None,
        reason: Some(reason),
    };
    if let Some(b) = &region {
        if task.region_pose(b).is_none() {
            return invalid(format!(
                "the finger pad (radius {} mm) fits inside the object at no pose of the cell's region",
                task.fingers.radius
            ));
        }
    }
    if region.is_none() {
        if let Some(why) = task.pad_fit_fault(pose) {
            return invalid(why);
        }
    }
    // A cell not started before the cancel flag went up is not set up at
    // all: the atlas stops within the cells that are running.
    if cancel.as_ref().is_some_and(CancelToken::is_cancelled) {
        return Cell {
            goal,
            region,
            status: CellStatus::NotSolved,
            seed: None,
            outcome: None,
            reason: Some("cancelled before it was planned".to_string()),
        };
    }
    let mut best: Option<(u64, PlannerOutcome)> = None;
    for seed in 1..=seeds {
        let mut s = settings.clone();
        s.seed = seed;
        let planner =
            TrrtStar::new(Arc::clone(task), s).expect("the settings were checked for this task");
        let planner = match region {
            Some(b) => planner
                .with_goal_region(b)
                .expect("the pad fits in the region: checked above"),
            None => planner.with_goal(pose),
        };
        let mut termination = Termination::from_settings(planner.settings());
        if let Some(c) = cancel {
            termination = termination.with_cancel(c.clone());
        }
        let out = planner.solve_with(&termination);
        // A cancelled run ends the cell: the seeds after it would each be
        // set up only to stop at once (`seeds = 10⁶` kept Ctrl-C waiting
        // for minutes).
        let stop = out.status == crate::planner::PlannerStatus::Cancelled;
        if best
            .as_ref()
            .is_none_or(|(bs, b)| better(&out, seed, b, *bs))
        {
            best = Some((seed, out));
        }
        if stop {
            break;
        }
    }
    let (seed, out) = best.expect("at least one seed");
    let (status, reason) = if out.status.is_solved() {
        (CellStatus::Solved, None)
    } else {
        (CellStatus::NotSolved, Some(out.status.to_string()))
    };
    Cell {
        goal,
        region,
        status,
        seed: Some(seed),
        outcome: Some(out),
        reason,
    }
}

/// Plans the atlas of `task` over `grid` with seeds `1..=seeds`, calling
/// `progress` with each finished cell (from the worker threads, in any
/// order). Invalid settings, a seed count of 0 or more than
/// [`MAX_CELLS`] cells are an error.
pub fn atlas(
    task: &Arc<Task>,
    settings: &PlannerSettings,
    grid: &Grid,
    seeds: u64,
    options: &AtlasOptions,
    progress: &(dyn Fn(&Cell) + Sync),
) -> Result<Atlas, Error> {
    let started = Instant::now();
    TrrtStar::new(Arc::clone(task), settings.clone())?;
    if seeds == 0 || seeds > 1_000_000 {
        return Err(Error::argument(
            "seeds",
            format!("must be from 1 to 1000000, got {seeds}"),
        ));
    }
    if grid.len() > MAX_CELLS {
        return Err(Error::argument(
            "grid",
            format!("{} cells is more than {MAX_CELLS}", grid.len()),
        ));
    }
    let mut goals = grid.goals();
    if let Some(r) = &options.cells {
        if r.start > r.end || r.end > goals.len() {
            return Err(Error::argument(
                "cells",
                format!(
                    "{}..{} is not a range of the grid's {} cells",
                    r.start,
                    r.end,
                    goals.len()
                ),
            ));
        }
        goals = goals[r.clone()].to_vec();
    }
    let regions: Vec<Option<GoalBox>> = if options.regions {
        goals
            .iter()
            .map(|&g| {
                grid.region_of(g).map(Some).ok_or_else(|| {
                    Error::argument(
                        "regions",
                        format!(
                            "the region of the cell at {g:?} is outside the task format's limits (coordinates, angles, at most a turn)"
                        ),
                    )
                })
            })
            .collect::<Result<_, _>>()?
    } else {
        vec![None; goals.len()]
    };
    let run = || -> Vec<Cell> {
        goals
            .par_iter()
            .zip(&regions)
            .map(|(&g, &region)| {
                let c = cell(task, settings, g, region, seeds, &options.cancel);
                progress(&c);
                c
            })
            .collect()
    };
    let (cells, threads) = crate::planner::batch::on_pool(options.threads, run)?;
    Ok(Atlas {
        grid: *grid,
        seeds,
        cells,
        wall_s: started.elapsed().as_secs_f64(),
        threads,
    })
}
