//! Criterion benchmarks of the planner on the paper's three regrasps
//! (Table II). In `table_ii` each iteration plans with the next seed of a
//! fixed cycle, so the figure is a mean over seeds 1–20; `batch` plans
//! seeds 1–20 of the T-shape at once with `plan_many` on 1 and 2 threads;
//! `hard` plans four tasks of `tasks/hard/` (seeds 1–10 in turn; a run may
//! end unsolved on its budget, which is part of the figure); `box_cones`
//! plans the hard L-bracket and U-channel under box cones (seeds 1–10 in
//! turn); `pushers` plans one regrasp of a rounded square with 8 to 132
//! faces, all pushers; `switch_bound` proves the switch bound of four
//! tasks of `tasks/hard/` (the grid of `planner/switch_bound/`).

use criterion::{criterion_group, criterion_main, Criterion};
use fixtureless::examples::EXAMPLES;
use fixtureless::io::LoadedTask;
use fixtureless::planner::{
    plan_many, switch_lower_bound, BatchOptions, Propagation, Query, TrrtStar,
};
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
        "trapezoid",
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

/// The hard L-bracket and U-channel under box cones, with the box of
/// docs/task-format.md (mass [0.05, 0.15] kg, grasp force [15, 25] N,
/// μ_c [0.7, 0.9]): eq. (7) at the box's corners along every push.
fn box_cones(c: &mut Criterion) {
    let mut g = c.benchmark_group("box_cones");
    g.sample_size(10);
    for name in ["l-bracket", "u-channel"] {
        let path = format!("{}/tasks/hard/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(path).unwrap()
            + "\n[uncertainty]\nmass = [0.05, 0.15]\ngrasp_force = [15, 25]\nfinger_friction = [0.7, 0.9]\n";
        let loaded = LoadedTask::from_toml_str(&text, name).unwrap();
        let task = Arc::new(loaded.task);
        let mut seed = 0u64;
        g.bench_function(name, |b| {
            b.iter(|| {
                seed = seed % 10 + 1;
                let mut s = loaded.settings.clone();
                s.seed = seed;
                s.propagation = Propagation::BoxCones;
                let out = TrrtStar::new(Arc::clone(&task), s).unwrap().solve();
                assert!(out.status.is_solved());
                out
            })
        });
    }
    g.finish();
}

/// An 80 mm square whose corners are rounded (radius 10 mm) by `k` facets
/// each, every face a pusher (`4 + 4k` pushers), turned 180° in the grasp:
/// the long faces stay as they are, so the plan (3 switches) does not
/// change with `k`, and the time shows the cost of the pusher count alone.
fn rounded_square(k: usize) -> String {
    let (h, r) = (40.0f64, 10.0f64);
    let mut vertices = Vec::new();
    for (corner, (cx, cz)) in [
        (h - r, r - h),
        (h - r, h - r),
        (r - h, h - r),
        (r - h, r - h),
    ]
    .into_iter()
    .enumerate()
    {
        for i in 0..=k {
            let a = std::f64::consts::FRAC_PI_2 * (corner as f64 - 1.0 + i as f64 / k as f64);
            vertices.push(format!(
                "[{:.6}, {:.6}]",
                cx + r * a.cos(),
                cz + r * a.sin()
            ));
        }
    }
    format!(
        "name = \"rounded-square\"\n[object]\npolygon = [{}]\nmass = 0.2\nthickness = 20\n\
         [fingers]\nradius = 6.0\nfriction = 0.8\ngrasp_force = 15.0\n\
         [auto_pushers]\nedges = true\nfriction = 0.5\n\
         [task]\nstart = [0, 0, 0]\ngoal = [0, 0, 180]\n",
        vertices.join(", ")
    )
}

fn pushers(c: &mut Criterion) {
    let mut g = c.benchmark_group("pushers");
    g.sample_size(10);
    for k in [1, 4, 16, 32] {
        let loaded = LoadedTask::from_toml_str(&rounded_square(k), "rounded-square").unwrap();
        let task = Arc::new(loaded.task);
        let mut seed = 0u64;
        g.bench_function(format!("{}_pushers", 4 + 4 * k), |b| {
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

/// The switch bound with the pad kept on the object: the grid and its
/// layers (3 to 24 cones).
fn switch_bound(c: &mut Criterion) {
    let mut g = c.benchmark_group("switch_bound");
    for name in [
        "u-channel",
        "polygon-24",
        "rectangle-low-friction",
        "trapezoid",
    ] {
        let path = format!("{}/tasks/hard/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let task = LoadedTask::load(std::path::Path::new(&path)).unwrap().task;
        let (goal, usable) = (task.goal_region(), task.usable_pushers());
        g.bench_function(name, |b| {
            b.iter(|| switch_lower_bound(&task, &goal, &usable))
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    planner,
    batch,
    hard,
    box_cones,
    pushers,
    switch_bound
);
criterion_main!(benches);
