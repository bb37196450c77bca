//! Every solved plan runs in the world it describes: for the built-in
//! examples and every task of the hard suite (`tasks/hard/`), the plans of
//! seeds 1–3 that solve verify and pass `execute` against the task's
//! ledge (no pusher the feature cannot provide is ever planned with).

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::LoadedTask;
use fixtureless::planner::TrrtStar;
use std::path::PathBuf;

fn suite() -> Vec<PathBuf> {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tasks"));
    let mut out = Vec::new();
    for dir in [root.clone(), root.join("hard")] {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_solved_plan_of_the_suite_verifies_and_executes() {
    let tasks = suite();
    assert!(tasks.len() >= 10, "{tasks:?}");
    let mut solved = 0;
    for path in tasks {
        let loaded = LoadedTask::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let task = loaded.task;
        for seed in 1..=3 {
            let mut s = loaded.settings.clone();
            s.seed = seed;
            s.time_limit = 600.0; // budgets are iteration counts: never flaky
            let out = TrrtStar::new(task.clone(), s).unwrap().solve();
            if !out.status.is_solved() {
                continue;
            }
            solved += 1;
            // The angles run on from the start: each push starts at the
            // angle the last ended at and turns by its twist (the square
            // turned 180°, seed 1, wrote a push's end at 198.85° for
            // -161.15°, and `execute` turned the gripper a whole turn).
            let steps = &out.plan.steps;
            for (i, st) in steps.iter().enumerate() {
                let turned = st.from.theta + st.twist.omega;
                assert!(
                    (st.to.theta - turned).abs() < 1e-9,
                    "{} seed {seed} step {i}",
                    task.name
                );
                if i > 0 {
                    assert_eq!(
                        st.from.theta,
                        steps[i - 1].to.theta,
                        "{} seed {seed} step {i}",
                        task.name
                    );
                }
            }
            let report = fixtureless::verify::verify(&task, &out.plan);
            assert!(
                report.ok(),
                "{} seed {seed}: {:?}",
                task.name,
                report.faults
            );
            execute(
                &fixtureless::verify::verified(&task, out.plan.clone()).unwrap(),
                &ExecuteSettings::default(),
            )
            .unwrap_or_else(|e| panic!("{} seed {seed}: {e}", task.name));
        }
    }
    assert!(solved >= 20, "only {solved} plans solved");
}
