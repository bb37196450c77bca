//! `fixtureless map TASK --x MIN:MAX:N --z MIN:MAX:N [--theta MIN:MAX:N]
//! [--seeds K] [--regions] [--threads T] -o atlas.json [--svg atlas.svg] [--html
//! atlas.html]`: the regrasp atlas.

use super::plan::PlannerArgs;
use anyhow::{Context, Result};
use fixtureless::atlas::{atlas, Atlas, AtlasOptions, Axis, CellStatus, Grid};
use fixtureless::io::AtlasFile;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// The command's arguments.
#[derive(Debug, Clone)]
pub struct MapArgs {
    pub task: PathBuf,
    pub x: (f64, f64, usize),
    pub z: (f64, f64, usize),
    pub theta: Option<(f64, f64, usize)>,
    pub seeds: u64,
    pub regions: bool,
    pub threads: Option<usize>,
    pub output: PathBuf,
    pub svg: Option<PathBuf>,
    pub html: Option<PathBuf>,
    pub planner: PlannerArgs,
    pub chatter: super::Chatter,
    pub interrupt: super::interrupt::Interrupt,
}

/// How often `map` prints a progress line when stderr is not a terminal.
const PROGRESS_EVERY: std::time::Duration = std::time::Duration::from_secs(5);

/// A progress bar on stderr when it is a terminal, hidden otherwise (CI,
/// pipes): `len` steps, with `what` done so far.
pub fn progress_bar(len: u64, what: &str) -> ProgressBar {
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{{bar:30}} {{pos}}/{{len}} {what}, {{msg}} · {{per_sec}} · ETA {{eta}}"
        ))
        .expect("the template is valid"),
    );
    bar
}

/// Runs the map and writes the atlas.
pub fn run(args: &MapArgs) -> Result<ExitCode> {
    let loaded = super::load(&args.task)?;
    let task = Arc::new(loaded.task);
    args.chatter.warnings(&task);
    let settings = args.planner.apply(&loaded.settings, &task.source, None)?;
    type New = fn(f64, f64, usize, &str) -> Result<Axis, fixtureless::error::Error>;
    let axis = |(min, max, n): (f64, f64, usize), flag: &str, new: New| {
        new(min, max, n, flag).map_err(|e| anyhow::anyhow!("{flag}: {}", e.problem()))
    };
    let goal_theta = task.goal.to_mm_deg()[2];
    let grid = Grid {
        x: axis(args.x, "--x", Axis::new)?,
        z: axis(args.z, "--z", Axis::new)?,
        theta: axis(
            args.theta.unwrap_or((goal_theta, goal_theta, 1)),
            "--theta",
            Axis::angle,
        )?,
    };
    if grid.len() > fixtureless::atlas::MAX_CELLS {
        anyhow::bail!(
            "--x, --z, --theta: {} cells is more than {}",
            grid.len(),
            fixtureless::atlas::MAX_CELLS
        );
    }
    let bar = progress_bar(grid.len() as u64, "cells");
    let solved = AtomicU64::new(0);
    let done = AtomicU64::new(0);
    bar.set_message("0 solved");
    // Without a terminal (CI, a pipe, a batch job) the bar is hidden: a
    // line every few seconds instead.
    let lines = bar.is_hidden() && !args.chatter.quiet;
    let started = std::time::Instant::now();
    let last_line = std::sync::Mutex::new(started);
    let progress = |c: &fixtureless::atlas::Cell| {
        if c.status == CellStatus::Solved {
            solved.fetch_add(1, Ordering::Relaxed);
        }
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        bar.set_message(format!("{} solved", solved.load(Ordering::Relaxed)));
        bar.inc(1);
        if lines {
            let mut last = last_line.lock().unwrap_or_else(|e| e.into_inner());
            if last.elapsed() >= PROGRESS_EVERY {
                *last = std::time::Instant::now();
                eprintln!(
                    "map: {n}/{} cells, {} solved, {:.0} s",
                    grid.len(),
                    solved.load(Ordering::Relaxed),
                    started.elapsed().as_secs_f64()
                );
            }
        }
    };
    let options = AtlasOptions {
        threads: args.threads,
        regions: args.regions,
        cancel: Some(args.interrupt.token.clone()),
        ..AtlasOptions::default()
    };
    let result = atlas(&task, &settings, &grid, args.seeds, &options, &progress).map_err(|e| {
        if e.field() == "regions" {
            anyhow::anyhow!("--regions: {}", e.problem())
        } else {
            e.into()
        }
    })?;
    bar.finish_and_clear();
    let file = AtlasFile::new(&task, &result);
    std::fs::write(&args.output, file.to_json())
        .with_context(|| format!("cannot write the atlas to {}", args.output.display()))?;
    print!("{}", summary(&task.name, &result, &file));
    println!("atlas written to {}", args.output.display());
    let interrupted = args.interrupt.raised();
    if interrupted {
        let cancelled = result
            .cells
            .iter()
            .filter(|c| {
                c.reason
                    .as_deref()
                    .is_some_and(|r| r.starts_with("cancelled"))
            })
            .count();
        eprintln!(
            "interrupted: {} of {} cells were planned before Ctrl-C; the other {cancelled} are in the atlas as not solved (\"cancelled\"): run the map again for them",
            result.cells.len() - cancelled,
            result.cells.len()
        );
    }
    if let Some(svg) = &args.svg {
        std::fs::write(svg, fixtureless::render::atlas_svg(&task, &result))
            .with_context(|| format!("cannot write the atlas figure to {}", svg.display()))?;
        println!("figure written to {}", svg.display());
    }
    if let Some(html) = &args.html {
        std::fs::write(html, fixtureless::render::atlas_html(&task, &result))
            .with_context(|| format!("cannot write the atlas page to {}", html.display()))?;
        println!("page written to {}", html.display());
    }
    Ok(if interrupted {
        ExitCode::from(130)
    } else {
        ExitCode::SUCCESS
    })
}

/// The human summary of an atlas.
pub fn summary(name: &str, atlas: &Atlas, file: &AtlasFile) -> String {
    let s = &file.stats;
    let mut switches: Vec<usize> = file
        .cells
        .iter()
        .filter_map(|c| c.pusher_switches)
        .collect();
    switches.sort_unstable();
    let hist = |k: usize| switches.iter().filter(|&&v| v == k).count();
    let more = switches.iter().filter(|&&v| v >= 3).count();
    format!(
        "atlas of {name}: {} cells ({} x, {} z, {} θ; seeds 1..={}{}) in {:.3} s on {} thread{} ({:.0} cells/s)\n\
         solved {}: {} with 0 switches, {} with 1, {} with 2, {} with 3 or more; not solved {}; invalid goals {}\n",
        s.cells,
        atlas.grid.x.n,
        atlas.grid.z.n,
        atlas.grid.theta.n,
        atlas.seeds,
        if atlas.cells.iter().any(|c| c.region.is_some()) {
            "; each cell a goal region"
        } else {
            ""
        },
        s.wall_s,
        s.threads,
        if s.threads == 1 { "" } else { "s" },
        s.cells as f64 / s.wall_s.max(1e-9),
        s.solved,
        hist(0),
        hist(1),
        hist(2),
        more,
        s.not_solved,
        s.invalid
    )
}
