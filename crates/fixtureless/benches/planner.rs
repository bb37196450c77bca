//! Criterion benchmarks of the planner on the paper's three regrasps
//! (Table II). In `table_ii` each iteration plans with the next seed of a
//! fixed cycle, so the figure is a mean over seeds 1–20; `batch` plans
//! seeds 1–20 of the T-shape at once with `plan_many` on 1 and 2 threads;
//! `hard` plans four tasks of `tasks/hard/` (seeds 1–10 in turn; a run may
//! end unsolved on its budget, which is part of the figure).

use criterion::{criterion_group, criterion_main, Criterion};
use fixtureless::examples::EXAMPLES;
use fixtureless::io::LoadedTask;
use fixtureless::planner::{plan_many, BatchOptions, Query, TrrtStar};
use std::sync::Arc;

fn planner(c: &mut Criterion) {
    let mut g = c.benchmark_group("table_ii");
    for ex in EXAMPLES {
        let loaded = ex.load().unwrap();
        let task = Arc::new(loaded.task);
        let name = ex.file.trim_end_matches(".toml");
        let mut seed = 0u64;
        g.bench_function(name, |b| {
            b.iter(|| {
                seed = seed % 20 + 1;
                let mut s = loaded.settings.clone();
                s.seed = seed;
                let out = TrrtStar::new(Arc::clone(&task), s).unwrap().solve();
                assert!(out.status.is_solved());
                out
            })
        });
    }
    g.finish();
}

fn batch(c: &mut Criterion) {
    let loaded = EXAMPLES[2].load().unwrap();
    let task = Arc::new(loaded.task);
    let queries: Vec<Query> = (1..=20).map(Query::seed).collect();
    let mut g = c.benchmark_group("batch_t_shape_20_seeds");
    for threads in [1, 2] {
        let options = BatchOptions {
            threads: Some(threads),
            cancel: None,
        };
        g.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| plan_many(&task, &loaded.settings, &queries, &options).unwrap())
        });
    }
    g.finish();
}

fn hard(c: &mut Criterion) {
    let mut g = c.benchmark_group("hard");
    g.sample_size(10);
    for name in [
        "u-channel",
        "polygon-24",
        "square-turn-180",
        "rectangle-low-friction",
    ] {
        let path = format!("{}/tasks/hard/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let loaded = LoadedTask::load(std::path::Path::new(&path)).unwrap();
        let task = Arc::new(loaded.task);
        let mut seed = 0u64;
        g.bench_function(name, |b| {
            b.iter(|| {
                seed = seed % 10 + 1;
                let mut s = loaded.settings.clone();
                s.seed = seed;
                TrrtStar::new(Arc::clone(&task), s).unwrap().solve()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, planner, batch, hard);
criterion_main!(benches);
