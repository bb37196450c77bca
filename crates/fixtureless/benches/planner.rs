//! Criterion benchmark of the planner on the paper's three regrasps
//! (Table II). Each iteration plans with the next seed of a fixed cycle, so
//! the figure is a mean over seeds 1–20.

use criterion::{criterion_group, criterion_main, Criterion};
use fixtureless::examples::EXAMPLES;
use fixtureless::planner::TrrtStar;

fn planner(c: &mut Criterion) {
    let mut g = c.benchmark_group("table_ii");
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let name = ex.file.trim_end_matches(".toml");
        let mut seed = 0u64;
        g.bench_function(name, |b| {
            b.iter(|| {
                seed = seed % 20 + 1;
                let mut s = task.planner.clone();
                s.seed = seed;
                let out = TrrtStar::new(&task, s).unwrap().solve();
                assert!(out.status.is_solved());
                out
            })
        });
    }
    g.finish();
}

criterion_group!(benches, planner);
criterion_main!(benches);
