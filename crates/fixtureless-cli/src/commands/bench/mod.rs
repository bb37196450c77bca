//! `fixtureless bench`: the paper's Table II on this machine.

use super::plan::PlannerArgs;
use anyhow::{Context, Result};
use fixtureless::examples::EXAMPLES;
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::{plan_many, BatchOptions, Query, TrrtStar};
use fixtureless::verify::verify;
use std::fmt::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

mod compare;
pub use compare::compare;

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
    let outcomes = plan_many(&task, &settings, &queries, &options)?;
    let mut times = Vec::new();
    let mut switches = Vec::new();
    let mut steps = Vec::new();
    let mut solved = 0;
    let mut unverified = Vec::new();
    for (q, outcome) in queries.iter().zip(&outcomes) {
        times.push(outcome.plan_time_s);
        if outcome.status.is_solved() {
            if verify(&task, &outcome.plan).ok() {
                solved += 1;
            } else {
                unverified.push(q.seed);
            }
            switches.push(outcome.plan.pusher_switches());
            steps.push(outcome.plan.steps.len());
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
    })
}

/// The table.
pub fn table(rows: &[BenchRow]) -> String {
    let mut s = String::new();
    let goal = |r: &BenchRow| {
        format!(
            "[{}, {}, {}]",
            short(r.goal[0]),
            short(r.goal[1]),
            short(r.goal[2])
        )
    };
    let gw = rows
        .iter()
        .map(|r| goal(r).len())
        .max()
        .unwrap_or(0)
        .max(15);
    let tw = rows.iter().map(|r| r.task.len()).max().unwrap_or(0).max(26);
    // The paper's columns only when a row is one of the paper's regrasps.
    let paper = rows.iter().any(|r| r.paper_s.is_some());
    let _ = write!(
        s,
        "{:<tw$} {:<gw$} {:>9} {:>9} {:>8} {:>8} {:>6}",
        "task", "goal", "median ms", "p90 ms", "success", "switches", "pushes",
    );
    if paper {
        let _ = write!(s, " {:>8} {:>15}", "paper s", "paper switches");
    }
    s.push('\n');
    for r in rows {
        let _ = write!(
            s,
            "{:<tw$} {:<gw$} {:>9.4} {:>9.4} {:>7.0}% {:>8} {:>6}",
            r.task,
            goal(r),
            r.median_s * 1e3,
            r.p90_s * 1e3,
            100.0 * r.solved as f64 / r.runs as f64,
            r.median_switches,
            r.median_steps,
        );
        if paper {
            let _ = write!(
                s,
                " {:>8} {:>15}",
                r.paper_s
                    .map(|p| format!("{p:.2}"))
                    .unwrap_or_else(|| "-".into()),
                r.paper_switches
                    .map(|(k, n)| format!("{k} ({n}/{})", r.runs))
                    .unwrap_or_else(|| "-".into())
            );
        }
        s.push('\n');
        if !r.unverified.is_empty() {
            let _ = writeln!(
                s,
                "  plans that failed verification: seeds {:?}",
                r.unverified
            );
        }
    }
    s
}

/// The random tasks of `bench --random`.
#[derive(Debug, Clone)]
pub struct RandomTasks {
    /// Seed of the generator.
    pub seed: u64,
    /// How many.
    pub count: u64,
    /// A folder to write each one to, as `random-SEED-K.toml`.
    pub save: Option<PathBuf>,
}

/// Runs the benchmark on `tasks` (default: the built-in examples) on
/// `threads` threads (all cores when `None`).
pub fn run(
    tasks: &[PathBuf],
    random: Option<&RandomTasks>,
    seeds: u64,
    args: &PlannerArgs,
    threads: Option<usize>,
) -> Result<ExitCode> {
    if seeds == 0 {
        anyhow::bail!("--seeds: must be at least 1");
    }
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
            let Some(text) = fixtureless::examples::random_task(r.seed, i) else {
                bar.inc(1);
                continue;
            };
            let name = format!("random-{}-{i}", r.seed);
            if let Some(dir) = &r.save {
                let path = dir.join(format!("{name}.toml"));
                std::fs::write(&path, &text)
                    .with_context(|| format!("--save-random: cannot write {}", path.display()))?;
            }
            let loaded = LoadedTask::from_toml_str(&text, &name)?;
            push(bench_task(&loaded, seeds, args, threads, None)?);
        }
    }
    if tasks.is_empty() && random.is_none() {
        for ex in EXAMPLES {
            push(bench_task(
                &ex.load()?,
                seeds,
                args,
                threads,
                Some((ex.paper_time_s, ex.paper_switches)),
            )?);
        }
    } else {
        for t in tasks {
            let loaded = super::load(t)?;
            push(bench_task(&loaded, seeds, args, threads, None)?);
        }
    }
    bar.finish_and_clear();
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

/// The default job (`cargo run --release`): Table II on the built-in
/// examples, then the figures of seed 1's plans in `out/figures/`.
pub fn default_job() -> Result<ExitCode> {
    let code = run(&[], None, 100, &PlannerArgs::default(), None)?;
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
            super::render::html(&loaded, &plan, &outcome.plan)?,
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

/// A goal coordinate as typed: at most three decimals, no trailing zeros
/// (`60`, not `59.99999999999999`).
fn short(v: f64) -> String {
    let s = format!("{:.3}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}
