//! Helpers shared by the import tests: how far an imported outline is from
//! the true one, and whether an imported task plans, verifies and executes.

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::LoadedTask;
use fixtureless::planner::TrrtStar;
use fixtureless::verify::verified;

type Ring = Vec<[f64; 2]>;

/// Goals 4 mm from the imported task's start along ±x and ±z: each one the
/// pad fits at is planned, every solved plan verifies and executes; the
/// number solved.
pub fn solved_near_start(toml: &str, name: &str) -> usize {
    let loaded = LoadedTask::from_toml_str(toml, name).unwrap();
    let s = loaded.task.start;
    let mut solved = 0;
    for (dx, dz) in [(-4.0, 0.0), (4.0, 0.0), (0.0, -4.0), (0.0, 4.0)] {
        let goal = fixtureless::se2::Pose::new(s.x + dx, s.z + dz, 0.0);
        if loaded.task.pad_fit_fault(goal).is_some() {
            continue;
        }
        let task = loaded.task.with_goal(goal);
        let out = TrrtStar::new(task.clone(), loaded.settings.clone())
            .unwrap()
            .solve();
        if out.plan.solved {
            solved += 1;
            let v = verified(&task, out.plan).unwrap();
            execute(&v, &ExecuteSettings::default()).unwrap();
        }
    }
    solved
}

fn seg_dist(x: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((x[0] - a[0]) * dx + (x[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (x[0] - a[0] - t * dx).hypot(x[1] - a[1] - t * dy)
}

/// Points along the ring's edges, every `step` or closer, each edge's
/// midpoint among them.
fn along(r: &Ring, step: f64) -> Ring {
    let mut out = Vec::new();
    for i in 0..r.len() {
        let (a, b) = (r[i], r[(i + 1) % r.len()]);
        let n = ((b[0] - a[0]).hypot(b[1] - a[1]) / step).ceil().max(2.0) as usize;
        out.extend((0..n).map(|k| {
            let t = k as f64 / n as f64;
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        }));
    }
    out
}

fn dist_to(x: [f64; 2], r: &Ring) -> f64 {
    (0..r.len())
        .map(|i| seg_dist(x, r[i], r[(i + 1) % r.len()]))
        .fold(f64::INFINITY, f64::min)
}

/// The Hausdorff distance between the boundaries of two sets of rings.
pub fn hausdorff(a: &[Ring], b: &[Ring]) -> f64 {
    let one_way = |a: &[Ring], b: &[Ring]| {
        a.iter()
            .flat_map(|r| along(r, 0.05))
            .map(|x| {
                b.iter()
                    .map(|r| dist_to(x, r))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    one_way(a, b).max(one_way(b, a))
}
