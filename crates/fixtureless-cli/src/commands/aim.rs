//! `--goal X,Z,THETA` and `--goal-region XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX`:
//! the goal a command plans to, or checks a plan against, instead of the
//! task file's (`plan`, `verify`, `render`, `execute`, `sweep`).

use crate::args;
use anyhow::Result;
use clap::Args;
use fixtureless::io::LoadedTask;
use fixtureless::model::GoalBox;
use std::path::Path;

/// The goal instead of the task file's: a pose or a box of poses.
#[derive(Debug, Clone, Default, Args)]
pub struct Aim {
    /// The goal instead of the task's: X,Z,THETA (mm, mm, deg). For
    /// verify, render, execute and sweep: the one the plan was made for
    /// (`plan --goal`, an atlas cell).
    #[arg(long, value_name = "X,Z,THETA", value_parser = args::parse_configuration, allow_hyphen_values = true, conflicts_with = "goal_region")]
    pub goal: Option<[f64; 3]>,
    /// A goal region instead of the task's goal: any pose in the box
    /// XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX (mm, mm, deg) will do, as
    /// `[task] goal_region` and an atlas cell's "goal_region" say.
    #[arg(long, value_name = "XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX", value_parser = args::parse_region, allow_hyphen_values = true)]
    pub goal_region: Option<[[f64; 2]; 3]>,
}

/// Loads and validates a task file and aims it at `aim`: a goal where the
/// pad is not a grasp, or a region where it fits at no pose, is an error
/// naming the file and the flag (exit 1, as the same goal in the file).
pub fn load_aimed(path: &Path, aim: &Aim) -> Result<LoadedTask> {
    let mut loaded = super::load(path)?;
    let source = loaded.task.source.clone();
    if let Some(g) = aim.goal {
        loaded.task = loaded.task.aimed_at(g).map_err(|why| {
            anyhow::anyhow!("{source}: --goal {}: {why}", crate::format::config(g))
        })?;
    }
    if let Some([x, z, theta]) = aim.goal_region {
        let shown = region_text(x, z, theta);
        let b = GoalBox::from_mm_deg(x, z, theta)
            .map_err(|(axis, why)| anyhow::anyhow!("--goal-region {shown}: {axis}: {why}"))?;
        loaded.task = loaded.task.with_goal_region(b).ok_or_else(|| {
            anyhow::anyhow!(
                "{source}: --goal-region {shown}: the finger pad (radius {} mm) fits inside the object at no pose of the region",
                loaded.task.fingers.radius
            )
        })?;
    }
    Ok(loaded)
}

/// The region as the flag spells it.
fn region_text(x: [f64; 2], z: [f64; 2], theta: [f64; 2]) -> String {
    let s = fixtureless::limits::show;
    format!(
        "{}:{},{}:{},{}:{}",
        s(x[0]),
        s(x[1]),
        s(z[0]),
        s(z[1]),
        s(theta[0]),
        s(theta[1])
    )
}
