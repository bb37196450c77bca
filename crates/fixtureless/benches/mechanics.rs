//! Criterion benchmarks of the mechanics kernels: robust motion cone
//! generation, membership and projection for a line pusher; eq. (7) at a
//! parameter box's corners.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fixtureless::cone::MotionCone;
use fixtureless::contact::{FingerLimitSurface, Pusher};
use fixtureless::dynamics::{least_stable_push_margin, stable_push_check};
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

criterion_group!(benches, mechanics);
criterion_main!(benches);
