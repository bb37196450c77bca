//! `atlas.json`: the regrasp atlas exactly as other tools read it (the
//! shape `fixtureless map -o` writes and `fixtureless.atlas` returns).
//!
//! ```json
//! {"task": "t-shape", "start": [0, 0, 0],
//!  "axes": {"x": [..], "z": [..], "theta": [..]}, "seeds": 1,
//!  "cells": [{"goal": [x, z, theta], "status": "solved", "seed": 1,
//!             (with `map --regions`: "goal_region": {"x": [..], "z": [..],
//!             "theta": [..]}, mm and degrees)
//!             "pusher_switches": 1, "pushes": 2, "plan_time_s": 0.0002,
//!             "plan": { ...what plan --json prints... }, "reason": null}],
//!  "stats": {"cells": 189, "solved": 150, "not_solved": 9, "invalid": 30,
//!            "wall_s": 0.4, "threads": 2}}
//! ```

use super::resolved::ResolvedGoalRegion;
use super::PlanFile;
use crate::atlas::{Atlas, CellStatus};
use crate::model::Task;
use serde::Serialize;

/// `atlas.json`.
#[derive(Debug, Clone, Serialize)]
pub struct AtlasFile {
    /// Task name.
    pub task: String,
    /// The start pose `[x mm, z mm, θ deg]`.
    pub start: [f64; 3],
    /// The grid's values.
    pub axes: AxesRecord,
    /// Seeds `1..=seeds` per cell.
    pub seeds: u64,
    /// One per goal: x-major, then z, then θ.
    pub cells: Vec<CellRecord>,
    /// Counts and timing.
    pub stats: AtlasStats,
}

/// The grid's values: x and z in mm, θ in degrees.
#[derive(Debug, Clone, Serialize)]
pub struct AxesRecord {
    /// Goal x values, mm.
    pub x: Vec<f64>,
    /// Goal z values, mm.
    pub z: Vec<f64>,
    /// Goal angles, degrees.
    pub theta: Vec<f64>,
}

/// One cell of `atlas.json`.
#[derive(Debug, Clone, Serialize)]
pub struct CellRecord {
    /// `[x mm, z mm, θ deg]`.
    pub goal: [f64; 3],
    /// The cell's goal region (`map --regions`): the grid cell around
    /// `goal`, any pose of which will do; absent when the atlas plans to
    /// the goal poses.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goal_region: Option<ResolvedGoalRegion>,
    /// `solved`, `not-solved` or `invalid-goal`.
    pub status: &'static str,
    /// The kept plan's seed (`null` for an invalid goal).
    pub seed: Option<u64>,
    /// Its pusher switches (`null` unless solved).
    pub pusher_switches: Option<usize>,
    /// Its pushes (`null` unless solved).
    pub pushes: Option<usize>,
    /// Its planning time, seconds (`null` for an invalid goal).
    pub plan_time_s: Option<f64>,
    /// The plan, as `plan --json` prints it: the solution, or the pushes
    /// to the closest pose (`null` for an invalid goal).
    pub plan: Option<PlanFile>,
    /// Why it is not solved (`null` when solved).
    pub reason: Option<String>,
}

/// Counts and timing of an atlas.
#[derive(Debug, Clone, Serialize)]
pub struct AtlasStats {
    /// Cells in all.
    pub cells: usize,
    /// Solved cells.
    pub solved: usize,
    /// Cells where every seed stopped on a budget.
    pub not_solved: usize,
    /// Cells whose goal the pad does not fit.
    pub invalid: usize,
    /// Wall-clock time, seconds.
    pub wall_s: f64,
    /// Worker threads.
    pub threads: usize,
}

impl AtlasFile {
    /// The file of an atlas of `task`.
    pub fn new(task: &Task, atlas: &Atlas) -> Self {
        let cells: Vec<CellRecord> = atlas
            .cells
            .iter()
            .map(|c| {
                let solved = c.status == CellStatus::Solved;
                let plan = c.outcome.as_ref().map(|o| {
                    PlanFile::from_outcome(task, c.seed.expect("planned cells have a seed"), o)
                });
                CellRecord {
                    goal: c.goal,
                    goal_region: c.region.map(|b| ResolvedGoalRegion::from(&b)),
                    status: c.status.as_str(),
                    seed: c.seed,
                    pusher_switches: plan.as_ref().filter(|_| solved).map(|p| p.pusher_switches),
                    pushes: plan.as_ref().filter(|_| solved).map(|p| p.steps.len()),
                    plan_time_s: c.outcome.as_ref().map(|o| o.plan_time_s),
                    plan,
                    reason: c.reason.clone(),
                }
            })
            .collect();
        let count = |s: &str| cells.iter().filter(|c| c.status == s).count();
        AtlasFile {
            task: task.name.clone(),
            start: task.start.to_mm_deg(),
            axes: AxesRecord {
                x: atlas.grid.x.values(),
                z: atlas.grid.z.values(),
                theta: atlas.grid.theta.values(),
            },
            seeds: atlas.seeds,
            stats: AtlasStats {
                cells: cells.len(),
                solved: count("solved"),
                not_solved: count("not-solved"),
                invalid: count("invalid-goal"),
                wall_s: atlas.wall_s,
                threads: atlas.threads,
            },
            cells,
        }
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("atlases serialise");
        s.push('\n');
        s
    }
}
