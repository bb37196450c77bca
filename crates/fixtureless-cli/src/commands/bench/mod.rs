//! `fixtureless bench`: the paper's Table II on this machine.

use super::plan::PlannerArgs;
use anyhow::{Context, Result};
use fixtureless::examples::EXAMPLES;
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::{plan_many_with, BatchOptions, Query, TrrtStar};
use fixtureless::verify::verify;
use std::fmt::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

mod compare;
pub mod reference;
mod table;
pub use compare::compare;
use reference::Reference;
pub use table::table;

/// One row of the table.
#[derive(Debug, Clone)]
pub struct BenchRow {
    /// Task name.
    pub task: String,
    /// Goal `[x, z, θ deg]`.
    pub goal: [f64; 3],
    /// Plans over the seeds.
    pub runs: usize,
    /// Solved and verified.
    pub solved: usize,
    /// Median and 90th percentile plan time, s.
    pub median_s: f64,
    /// 90th percentile plan time, s.
    pub p90_s: f64,
    /// Median pusher switches.
    pub median_switches: usize,
    /// Median number of pushes.
    pub median_steps: usize,
    /// Seeds whose plan did not verify.
    pub unverified: Vec<u64>,
    /// The paper's median time, s (built-in examples only).
    pub paper_s: Option<f64>,
    /// The paper's switch count and how many solved seeds match it.
    pub paper_switches: Option<(usize, usize)>,
    /// The best-known switch count (`--reference`, `--gap-to`).
    pub best_known: Option<usize>,
}

fn percentile<T: Copy + PartialOrd>(sorted: &[T], p: f64) -> T {
    let i = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

/// Plans `task` for seeds `1..=seeds` in parallel on `threads` threads
/// (all cores when `None`), verifying every plan.
pub fn bench_task(
    loaded: &LoadedTask,
    seeds: u64,
    args: &PlannerArgs,
    threads: Option<usize>,
    paper: Option<(f64, usize)>,
) -> Result<BenchRow> {
    let task = Arc::new(loaded.task.clone());
    let settings = args.apply(&loaded.settings, &task.source, None)?;
    let queries: Vec<Query> = (1..=seeds).map(Query::seed).collect();
    let options = BatchOptions {
        threads,
        cancel: None,
    };
    // Each run is reduced to what the row needs on its worker: the
    // outcomes and their trees are never all held at once.
    let runs = plan_many_with(&task, &settings, &queries, &options, |o, q| {
        let solved = o.status.is_solved();
        let verified = solved && verify(&task, &o.plan).ok();
        let shape = (o.plan.pusher_switches(), o.plan.steps.len());
        (q.seed, o.plan_time_s, solved, verified, shape)
    })?;
    let mut times = Vec::new();
    let mut switches = Vec::new();
    let mut steps = Vec::new();
    let mut solved = 0;
    let mut unverified = Vec::new();
    for (seed, time, is_solved, verified, (k, n)) in runs {
        times.push(time);
        if is_solved {
            if verified {
                solved += 1;
            } else {
                unverified.push(seed);
            }
            switches.push(k);
            steps.push(n);
        }
    }
    let paper_switches = paper.map(|(_, k)| (k, switches.iter().filter(|&&n| n == k).count()));
    times.sort_by(f64::total_cmp);
    switches.sort();
    steps.sort();
    Ok(BenchRow {
        task: task.name.clone(),
        goal: task.goal.to_mm_deg(),
        runs: seeds as usize,
        solved,
        median_s: percentile(&times, 0.5),
        p90_s: percentile(&times, 0.9),
        median_switches: if switches.is_empty() {
            0
        } else {
            percentile(&switches, 0.5)
        },
        median_steps: if steps.is_empty() {
            0
        } else {
            percentile(&steps, 0.5)
        },
        unverified,
        paper_s: paper.map(|(t, _)| t),
        paper_switches,
        best_known: None,
    })
}

/// The random tasks of `bench --random`.
#[derive(Debug, Clone)]
pub struct RandomTasks {
    /// Seed of the generator.
    pub seed: u64,
    /// How many.
    pub count: u64,
    /// A folder to write each one to, as `FAMILY-SEED-K.toml`.
    pub save: Option<PathBuf>,
    /// Only this family (default: all, in turn).
    pub family: Option<fixtureless::examples::Family>,
}

/// Where `bench` compares with, or records, best-known plans.
#[derive(Debug, Clone, Default)]
pub struct ReferenceArgs {
    /// `--gap-to FILE`: print each task's gap to its best-known plan.
    pub compare: Option<PathBuf>,
    /// `--reference FILE`: plan every task with every mode at long
    /// budgets and merge the fewest switches into FILE.
    pub record: Option<PathBuf>,
}

/// Runs the benchmark on `tasks` (default: the built-in examples) on
/// `threads` threads (all cores when `None`).
pub fn run(
    tasks: &[PathBuf],
    random: Option<&RandomTasks>,
    seeds: u64,
    args: &PlannerArgs,
    threads: Option<usize>,
    references: &ReferenceArgs,
) -> Result<ExitCode> {
    if seeds == 0 {
        anyhow::bail!("--seeds: must be at least 1");
    }
    let compare_with = match &references.compare {
        Some(p) => Some(Reference::load(p, false).context("--gap-to")?),
        None => None,
    };
    let mut recording = match &references.record {
        Some(p) => Some(Reference::load(p, true).context("--reference")?),
        None => None,
    };
    let mut one = |loaded: &LoadedTask, paper: Option<(f64, usize)>| -> Result<BenchRow> {
        let mut row = bench_task(loaded, seeds, args, threads, paper)?;
        if let Some(r) = recording.as_mut() {
            let settings = args.apply(&loaded.settings, &loaded.task.source, None)?;
            reference::record(loaded, &settings, seeds, threads, r)?;
        }
        let known = recording.as_ref().or(compare_with.as_ref());
        row.best_known = known
            .and_then(|r| r.best(&row.task, row.goal))
            .map(|e| e.switches);
        Ok(row)
    };
    let wall = Instant::now();
    let mut rows = Vec::new();
    // A bar over the tasks on a terminal's stderr; nothing otherwise.
    let count = random.map_or(0, |r| r.count as usize)
        + if tasks.is_empty() && random.is_none() {
            EXAMPLES.len()
        } else {
            tasks.len()
        };
    let bar = super::map::progress_bar(count as u64, "tasks");
    let mut push = |row: BenchRow| {
        bar.set_message(row.task.clone());
        bar.inc(1);
        rows.push(row);
    };
    if let Some(r) = random {
        if let Some(dir) = &r.save {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("--save-random: cannot create {}", dir.display()))?;
        }
        for i in 0..r.count {
            let Some(text) = fixtureless::examples::family_task(r.seed, i, r.family) else {
                bar.inc(1);
                continue;
            };
            let loaded = LoadedTask::from_toml_str(&text, "random")?;
            let name = loaded.task.name.clone();
            if let Some(dir) = &r.save {
                let path = dir.join(format!("{name}.toml"));
                std::fs::write(&path, &text)
                    .with_context(|| format!("--save-random: cannot write {}", path.display()))?;
            }
            let loaded = LoadedTask::from_toml_str(&text, &format!("{name}.toml"))?;
            push(one(&loaded, None)?);
        }
    }
    if tasks.is_empty() && random.is_none() {
        for ex in EXAMPLES {
            push(one(
                &ex.load()?,
                Some((ex.paper_time_s, ex.paper_switches)),
            )?);
        }
    } else {
        for t in tasks {
            let loaded = super::load(t)?;
            push(one(&loaded, None)?);
        }
    }
    bar.finish_and_clear();
    if let (Some(r), Some(path)) = (recording.as_mut(), &references.record) {
        r.about = "fixtureless bench --reference: the fewest pusher switches of any verified plan, over every mode (defaults, the full 10x budget, long pushes off, a 4x beam) and the seeds".to_string();
        r.save(path).context("--reference")?;
    }
    let wall = wall.elapsed().as_secs_f64();
    if rows.iter().any(|r| r.paper_s.is_some()) {
        println!(
            "Table II on this machine: {seeds} seeds (1..={seeds}) per task, every plan verified"
        );
    } else {
        println!("Planner benchmark: {seeds} seeds (1..={seeds}) per task, every plan verified");
    }
    print!("{}", table(&rows));
    println!("goal: [x mm, z mm, θ deg]; switches and pushes: medians over the solved seeds");
    if rows.iter().any(|r| r.best_known.is_some()) {
        let with: Vec<&BenchRow> = rows
            .iter()
            .filter(|r| r.best_known.is_some() && r.solved > 0)
            .collect();
        let at = with
            .iter()
            .filter(|r| Some(r.median_switches) <= r.best_known)
            .count();
        let one = with
            .iter()
            .filter(|r| Some(r.median_switches) <= r.best_known.map(|b| b + 1))
            .count();
        let unsolved = rows
            .iter()
            .filter(|r| r.best_known.is_some() && r.solved == 0)
            .count();
        println!(
            "best known: fewest switches of any verified plan in the reference; gap: median − best known. At the best known: {at}/{n}; within one: {one}/{n}; solved in the reference but not here: {unsolved}",
            n = with.len() + unsolved
        );
    }
    if rows.iter().any(|r| r.paper_s.is_some()) {
        println!("paper s: the paper's median plan time (10 trials, MATLAB, Intel i7 2.8 GHz); paper switches: its plan's count (seeds matching it)");
    }
    println!(
        "wall clock: {:.3} s for {} plans on {} thread{}",
        wall,
        rows.iter().map(|r| r.runs).sum::<usize>(),
        threads_used(threads),
        if threads_used(threads) == 1 { "" } else { "s" }
    );
    let all_ok = rows.iter().all(|r| r.solved == r.runs);
    Ok(if all_ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    })
}

/// What `fixtureless --help` says of the default job and of task names
/// (a test checks it names every built-in).
pub const DEFAULT_JOB_HELP: &str =
    "With no command, `fixtureless` runs the default job: `bench` on the built-in \
examples (the paper's Table II, 100 seeds each), then writes the figures of seed 1's plans \
(12 files: plan, SVG, page and cone figure per regrasp) to ./out/figures/.\n\
A TASK is a task file (TOML) or a built-in task's name: square-prism-offset, \
rectangular-prism-general, t-shape, l-bracket, polygon-24, rectangle-low-friction, \
square-turn-180, trapezoid-all-faces, trapezoid, u-channel.";

/// The default job (`cargo run --release`): Table II on the built-in
/// examples, then the figures of seed 1's plans in `out/figures/`.
pub fn default_job() -> Result<ExitCode> {
    let code = run(
        &[],
        None,
        100,
        &PlannerArgs::default(),
        None,
        &ReferenceArgs::default(),
    )?;
    let dir = PathBuf::from("out/figures");
    std::fs::create_dir_all(&dir)
        .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", dir.display()))?;
    for ex in EXAMPLES {
        let loaded = ex.load()?;
        let task = Arc::new(loaded.task.clone());
        let settings = PlannerArgs::default().apply(&loaded.settings, &task.source, Some(1))?;
        let outcome = TrrtStar::new(Arc::clone(&task), settings)?.solve();
        let plan = PlanFile::from_outcome(&task, 1, &outcome);
        let stem = ex.file.trim_end_matches(".toml");
        let write = |name: String, text: String| -> Result<()> {
            let p = dir.join(name);
            std::fs::write(&p, text)
                .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", p.display()))
        };
        write(format!("{stem}.plan.json"), plan.to_json())?;
        write(
            format!("{stem}.svg"),
            fixtureless::render::plan_svg(&task, &outcome.plan)?,
        )?;
        write(
            format!("{stem}.html"),
            super::render::html(&loaded, &plan, &plan.verified(&task, ex.file)?)?,
        )?;
        write(
            format!("{stem}-cones.svg"),
            fixtureless::render::cone_svg(&task, task.start.to_mm_deg()),
        )?;
    }
    println!(
        "figures of seed 1's plans (Figs. 3-6 as SVG, an animated page per regrasp) written to {}/",
        dir.display()
    );
    Ok(code)
}

/// The number of threads a batch with `threads` runs on.
pub fn threads_used(threads: Option<usize>) -> usize {
    threads.unwrap_or_else(rayon_threads)
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
