//! The checks the fuzz targets run on every input (`fuzz/`), shared with
//! the regression test that replays the seeds and every crash found
//! (`tests/fuzz_regressions.rs`).
#![allow(dead_code)]

use fixtureless::examples::EXAMPLES;
use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile, ResolvedTask};
use fixtureless::planner::TrrtStar;
use fixtureless::sweep::{sweep, SweepGrid};

/// Any bytes as a task file: parsing and validation never panic; a valid
/// task resolves to finite numbers, plans for a few iterations without a
/// panic, and a solved plan verifies and executes.
pub fn task_file(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(loaded) = LoadedTask::from_toml_str(text, "fuzz.toml") else {
        return;
    };
    let resolved = ResolvedTask::new(&loaded.task, &loaded.settings);
    let o = &resolved.object;
    let mut numbers = vec![
        o.area,
        o.characteristic_length,
        o.center_of_mass[0],
        o.center_of_mass[1],
    ];
    for p in &resolved.pushers {
        numbers.extend([
            p.normal[0],
            p.normal[1],
            p.tangent[0],
            p.tangent[1],
            p.balance_offset,
        ]);
    }
    for f in [&resolved.start_fit, &resolved.goal_fit] {
        numbers.extend([f.clearance, f.finger_center[0], f.finger_center[1]]);
    }
    assert!(
        numbers.iter().all(|x| x.is_finite()),
        "non-finite: {numbers:?}"
    );
    let _ = resolved.to_json();
    let mut settings = loaded.settings.clone();
    settings.max_iterations = settings.max_iterations.min(40);
    settings.samples_per_pusher = settings.samples_per_pusher.min(20);
    settings.time_limit = settings.time_limit.min(0.5);
    let task = loaded.task;
    if let Ok(planner) = TrrtStar::new(task.clone(), settings) {
        let out = planner.solve();
        if out.status.is_solved() {
            let report = fixtureless::verify::verify(&task, &out.plan);
            assert!(
                report.ok(),
                "a solved plan fails verify: {:?}",
                report.faults
            );
            let v = fixtureless::verify::verified(&task, out.plan.clone()).unwrap();
            let _ = execute(&v, &ExecuteSettings::default());
        }
    }
}

/// Any bytes as a plan file of the built-in tasks: parsing, verification
/// and resolution never panic; a plan that verifies executes and sweeps to
/// finite numbers.
pub fn plan_file(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(file) = PlanFile::from_json(text, "fuzz.json") else {
        return;
    };
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let report = file.verify(&task);
        let _ = file.resolve(&task, "fuzz.json");
        let Ok(plan) = file.verified(&task, "fuzz.json") else {
            assert!(!report.ok());
            continue;
        };
        if let Ok(m) = execute(&plan, &ExecuteSettings::default()) {
            for w in &m.waypoints {
                assert!(w.t.is_finite() && w.gripper.x.is_finite() && w.object.theta.is_finite());
            }
        }
        let grid = SweepGrid::around_task(&task).unwrap();
        let r = sweep(&plan, &grid).unwrap();
        assert!(r.worst_margin.is_finite() && r.slip_fraction.is_finite());
    }
}
