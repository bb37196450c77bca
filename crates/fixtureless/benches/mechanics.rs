//! Criterion benchmarks of the mechanics kernels: robust motion cone
//! generation, membership and projection for a line pusher; eq. (7) at a
//! parameter box's corners; a plate of 100 holes validated (issue 23).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fixtureless::cone::MotionCone;
use fixtureless::contact::{FingerLimitSurface, Pusher};
use fixtureless::dynamics::{least_stable_push_margin, stable_push_check, surely_stable};
use fixtureless::se2::{Metric, Twist};

fn mechanics(c: &mut Criterion) {
    let fingers = FingerLimitSurface::new(8.0, 0.6);
    let pusher = Pusher::line("bottom", [-50.0, -12.5], [50.0, -12.5], 0.2, 29.76).unwrap();
    let metric = Metric::new(29.76);
    let p = [-7.5, 2.0];
    let cone = MotionCone::new(&pusher, fingers, p);
    let inside = Twist::new(0.0, 1.0, 0.0);
    let outside = Twist::new(1.0, 0.1, 0.02);
    assert!(cone.contains(inside) && !cone.contains(outside));

    let mut g = c.benchmark_group("line_pusher");
    g.bench_function("cone_generation", |b| {
        b.iter(|| MotionCone::new(black_box(&pusher), fingers, black_box(p)))
    });
    g.bench_function("membership_inside", |b| {
        b.iter(|| black_box(&cone).contains(black_box(inside)))
    });
    g.bench_function("membership_outside", |b| {
        b.iter(|| black_box(&cone).contains(black_box(outside)))
    });
    g.bench_function("projection_outside", |b| {
        b.iter(|| black_box(&cone).project(black_box(outside), &metric))
    });
    g.finish();

    // Eq. (7) at a box's four corners: one parameter-free part shared by
    // the corners, against one full check per corner.
    let corners = fixtureless::dynamics::ParameterBox {
        mass: [0.05, 0.15],
        grasp_force: [15.0, 25.0],
        finger_friction: [0.7, 0.9],
    }
    .corners();
    let (com, g_dir) = ([1.0, -2.0], [0.0, -1.0]);
    let mut g = c.benchmark_group("eq7_box_corners");
    g.bench_function("shared", |b| {
        b.iter(|| {
            least_stable_push_margin(
                &pusher,
                fingers,
                p,
                com,
                g_dir,
                black_box(&corners),
                inside,
                f64::NEG_INFINITY,
            )
        })
    });
    // The sign test a check along a push tries first (no normalisation).
    assert!(surely_stable(
        &pusher, fingers, p, com, g_dir, &corners, inside
    ));
    g.bench_function("surely_stable", |b| {
        b.iter(|| surely_stable(&pusher, fingers, p, com, g_dir, black_box(&corners), inside))
    });
    g.bench_function("per_corner", |b| {
        b.iter(|| {
            black_box(&corners)
                .iter()
                .map(|&q| stable_push_check(&pusher, fingers, p, com, g_dir, q, inside).margin)
                .fold(f64::INFINITY, f64::min)
        })
    });
    g.finish();
}

/// A 300 mm square plate with a 10 × 10 grid of 10 mm holes (32-gons),
/// the pad between four of them: its polygon, and its task file.
type Ring = Vec<[f64; 2]>;

fn hundred_holes() -> (Ring, Vec<Ring>, String) {
    let outline = vec![[0.0, 0.0], [300.0, 0.0], [300.0, 300.0], [0.0, 300.0]];
    let holes: Vec<Ring> = (0..100)
        .map(|k| {
            let c = [15.0 + 30.0 * (k % 10) as f64, 15.0 + 30.0 * (k / 10) as f64];
            (0..32)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / 32.0;
                    [c[0] + 5.0 * a.cos(), c[1] + 5.0 * a.sin()]
                })
                .collect()
        })
        .collect();
    let ring = |r: &[[f64; 2]]| {
        let p: Vec<String> = r.iter().map(|p| format!("[{}, {}]", p[0], p[1])).collect();
        format!("[{}]", p.join(", "))
    };
    let text = format!(
        "name = \"plate-100-holes\"\n[object]\npolygon = {}\nholes = [{}]\nmass = 1.0\nthickness = 5\n\
         [fingers]\nradius = 5\nfriction = 0.8\ngrasp_force = 20\n[auto_pushers]\nedges = true\nfriction = 0.5\n\
         [task]\nstart = [-150, -150, 0]\ngoal = [-150, -150, 0]\n",
        ring(&outline),
        holes.iter().map(|h| ring(h)).collect::<Vec<_>>().join(", ")
    );
    (outline, holes, text)
}

fn validation(c: &mut Criterion) {
    let (outline, holes, text) = hundred_holes();
    fixtureless::io::LoadedTask::from_toml_str(&text, "plate.toml").expect("the plate is valid");
    let mut g = c.benchmark_group("plate_100_holes");
    g.bench_function("polygon_with_holes", |b| {
        b.iter(|| {
            fixtureless::geometry::Polygon::with_holes(
                black_box(outline.clone()),
                black_box(holes.clone()),
            )
            .unwrap()
        })
    });
    g.bench_function("task_file_parsed_and_validated", |b| {
        b.iter(|| {
            fixtureless::io::LoadedTask::from_toml_str(black_box(&text), "plate.toml").unwrap()
        })
    });
    g.finish();
}

/// The signed distance (the pad's clearance) of a non-convex gear outline
/// of `n` vertices, at 64 points spread from its centre to its root
/// circle: the edge grid's crossover (`geometry/edge_index.rs`,
/// `MIN_EDGES`), and its limit (near the centre of a round part of many
/// edges, half of them are about as near, and the cell takes the loop).
fn signed_distance(c: &mut Criterion) {
    let mut g = c.benchmark_group("signed_distance");
    for n in [8usize, 12, 16, 24, 32, 64, 256, 1024] {
        let teeth = (n / 4).max(2);
        let v: Vec<[f64; 2]> = (0..4 * teeth)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / (4 * teeth) as f64;
                let r = if (k / 2) % 2 == 0 { 30.0 } else { 26.0 };
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let poly = fixtureless::geometry::Polygon::new(v).unwrap();
        let points: Vec<[f64; 2]> = (0..64)
            .map(|k| {
                let a = k as f64 * 0.7;
                let r = 28.0 * (k as f64 / 64.0);
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        g.bench_function(format!("gear_{}_vertices_64_points", 4 * teeth), |b| {
            b.iter(|| {
                points
                    .iter()
                    .map(|&p| poly.signed_distance(black_box(p)))
                    .sum::<f64>()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, mechanics, validation, signed_distance);
criterion_main!(benches);
