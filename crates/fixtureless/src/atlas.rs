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

use crate::error::Error;
use crate::model::Task;
use crate::planner::{CancelToken, PlannerOutcome, PlannerSettings, Termination, TrrtStar};
use crate::se2::Pose;
use rayon::prelude::*;
use std::sync::Arc;
use std::time::Instant;

/// `n` values from `min` to `max` inclusive (one value, `min`, when `n` is
/// 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// First value.
    pub min: f64,
    /// Last value.
    pub max: f64,
    /// Number of values, at least 1.
    pub n: usize,
}

/// Grid points per axis at most, and cells per atlas at most.
pub const MAX_AXIS_POINTS: usize = 10_000;
/// Cells of one atlas at most.
pub const MAX_CELLS: usize = 1_000_000;

impl Axis {
    /// An axis; `field` names it in the error (e.g. `--x`).
    pub fn new(min: f64, max: f64, n: usize, field: &str) -> Result<Axis, Error> {
        if !(min.is_finite() && max.is_finite()) {
            return Err(Error::argument(field, "MIN and MAX must be finite numbers"));
        }
        if n == 0 || n > MAX_AXIS_POINTS {
            return Err(Error::argument(
                field,
                format!("N must be from 1 to {MAX_AXIS_POINTS}, got {n}"),
            ));
        }
        if max < min {
            return Err(Error::argument(
                field,
                format!("MAX ({max}) is below MIN ({min})"),
            ));
        }
        if n > 1 && max == min {
            return Err(Error::argument(
                field,
                format!("{n} points need MAX > MIN (got {min} twice)"),
            ));
        }
        Ok(Axis { min, max, n })
    }

    /// The values, exactly `min` and `max` at the ends.
    pub fn values(&self) -> Vec<f64> {
        if self.n == 1 {
            return vec![self.min];
        }
        let step = (self.max - self.min) / (self.n - 1) as f64;
        (0..self.n)
            .map(|i| {
                if i + 1 == self.n {
                    self.max
                } else {
                    self.min + i as f64 * step
                }
            })
            .collect()
    }
}

/// The goals of an atlas: x, z in mm, θ in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Goal x values, mm.
    pub x: Axis,
    /// Goal z values, mm.
    pub z: Axis,
    /// Goal angles, degrees.
    pub theta: Axis,
}

impl Grid {
    /// The goals `[x mm, z mm, θ deg]`, x-major, then z, then θ.
    pub fn goals(&self) -> Vec<[f64; 3]> {
        let (xs, zs, ts) = (self.x.values(), self.z.values(), self.theta.values());
        let mut out = Vec::with_capacity(xs.len() * zs.len() * ts.len());
        for &x in &xs {
            for &z in &zs {
                for &t in &ts {
                    out.push([x, z, t]);
                }
            }
        }
        out
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.x.n * self.z.n * self.theta.n
    }

    /// Whether the grid has no cells (never, for valid axes).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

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
    seeds: u64,
    cancel: &Option<CancelToken>,
) -> Cell {
    let pose = Pose::from_mm_deg(goal);
    let fit = task.pad_fit(pose);
    if !fit.fits() {
        let p = fit.finger_center;
        return Cell {
            goal,
            status: CellStatus::InvalidGoal,
            seed: None,
            outcome: None,
            reason: Some(format!(
                "the finger pad (radius {} mm) centred at ({:.3}, {:.3}) mm in the object frame does not fit inside the object: it crosses the boundary by {:.3} mm",
                task.fingers.radius, p[0], p[1], -fit.clearance
            )),
        };
    }
    let mut best: Option<(u64, PlannerOutcome)> = None;
    for seed in 1..=seeds {
        let mut s = settings.clone();
        s.seed = seed;
        let planner = TrrtStar::new(Arc::clone(task), s)
            .expect("the settings were checked for this task")
            .with_goal(pose);
        let mut termination = Termination::from_settings(planner.settings());
        if let Some(c) = cancel {
            termination = termination.with_cancel(c.clone());
        }
        let out = planner.solve_with(&termination);
        if best
            .as_ref()
            .is_none_or(|(bs, b)| better(&out, seed, b, *bs))
        {
            best = Some((seed, out));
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
    let run = || -> Vec<Cell> {
        goals
            .par_iter()
            .map(|&g| {
                let c = cell(task, settings, g, seeds, &options.cancel);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_include_both_ends_and_refuse_nonsense() {
        let a = Axis::new(-10.0, 10.0, 5, "--x").unwrap();
        assert_eq!(a.values(), vec![-10.0, -5.0, 0.0, 5.0, 10.0]);
        assert_eq!(Axis::new(3.0, 3.0, 1, "--x").unwrap().values(), vec![3.0]);
        // 0.1 steps do not drift past the end.
        assert_eq!(
            *Axis::new(0.0, 0.7, 8, "--x")
                .unwrap()
                .values()
                .last()
                .unwrap(),
            0.7
        );
        for (min, max, n) in [
            (0.0, 1.0, 0),
            (1.0, 0.0, 3),
            (2.0, 2.0, 3),
            (f64::NAN, 1.0, 2),
        ] {
            let e = Axis::new(min, max, n, "--z").unwrap_err();
            assert_eq!(e.field(), "--z");
        }
    }

    #[test]
    fn goals_are_x_major_then_z_then_theta() {
        let g = Grid {
            x: Axis::new(0.0, 1.0, 2, "x").unwrap(),
            z: Axis::new(5.0, 6.0, 2, "z").unwrap(),
            theta: Axis::new(-10.0, 10.0, 2, "t").unwrap(),
        };
        let goals = g.goals();
        assert_eq!(goals.len(), 8);
        assert_eq!(goals[0], [0.0, 5.0, -10.0]);
        assert_eq!(goals[1], [0.0, 5.0, 10.0]);
        assert_eq!(goals[2], [0.0, 6.0, -10.0]);
        assert_eq!(goals[4], [1.0, 5.0, -10.0]);
    }
}
