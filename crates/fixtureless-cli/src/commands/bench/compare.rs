//! `fixtureless bench --compare`: robust cones against the prior planners'
//! sampled dynamics, over the same seeds.

use super::*;

/// `bench --compare`: both propagations over the same seeds.
pub fn compare(
    tasks: &[PathBuf],
    seeds: u64,
    args: &PlannerArgs,
    threads: Option<usize>,
) -> Result<ExitCode> {
    if seeds == 0 {
        anyhow::bail!("--seeds: must be at least 1");
    }
    let mut list: Vec<(LoadedTask, Option<(f64, f64)>)> = Vec::new();
    if tasks.is_empty() {
        for ex in EXAMPLES {
            list.push((ex.load()?, Some((ex.paper_time_s, ex.paper_prior_time_s))));
        }
    } else {
        for t in tasks {
            list.push((crate::commands::load(t)?, None));
        }
    }
    let mut robust_args = args.clone();
    robust_args.propagation = Some("robust-cones".into());
    let mut sampled_args = args.clone();
    sampled_args.propagation = Some("sampled-dynamics".into());
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Robust motion cones against the prior planners' sampled dynamics (T-RRT* over unit steps, no fewest-switch search): {seeds} seeds (1..={seeds}) per task, every plan verified"
    );
    let _ = writeln!(
        s,
        "{:<26} {:>8} {:>10} {:>5} | {:>8} {:>10} {:>5} | {:>8} | {:>8} {:>8} {:>6}",
        "task",
        "robust",
        "median ms",
        "sw",
        "sampled",
        "median ms",
        "sw",
        "ratio",
        "paper s",
        "prior s",
        "ratio"
    );
    let mut ok = true;
    for (loaded, paper) in &list {
        let task = &loaded.task;
        let r = bench_task(loaded, seeds, &robust_args, threads, None)?;
        // The prior planners had no fewest-switch search: T-RRT* over the
        // sampled unit steps alone.
        let mut prior = loaded.clone();
        prior.settings.direct_connection = false;
        let d = bench_task(&prior, seeds, &sampled_args, threads, None)?;
        let pct = |row: &BenchRow| format!("{:.0}%", 100.0 * row.solved as f64 / row.runs as f64);
        let _ = writeln!(
            s,
            "{:<26} {:>8} {:>10.4} {:>5} | {:>8} {:>10.4} {:>5} | {:>7.0}x | {:>8} {:>8} {:>6}",
            task.name,
            pct(&r),
            r.median_s * 1e3,
            r.median_switches,
            pct(&d),
            d.median_s * 1e3,
            d.median_switches,
            d.median_s / r.median_s,
            paper
                .map(|p| format!("{:.2}", p.0))
                .unwrap_or_else(|| "-".into()),
            paper
                .map(|p| format!("{:.2}", p.1))
                .unwrap_or_else(|| "-".into()),
            paper
                .map(|p| format!("{:.1}x", p.1 / p.0))
                .unwrap_or_else(|| "-".into()),
        );
        ok &= r.unverified.is_empty() && d.unverified.is_empty();
        for (label, row) in [("robust", &r), ("sampled", &d)] {
            if !row.unverified.is_empty() {
                let _ = writeln!(
                    s,
                    "  {label} plans that failed verification: seeds {:?}",
                    row.unverified
                );
            }
        }
    }
    let _ = writeln!(
        s,
        "sw: median pusher switches; ratio: sampled median time / robust median time; paper: Table II's robust-cone and prior (motion-cone) columns"
    );
    print!("{s}");
    Ok(if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    })
}
