//! Mutated task and plan files (numbers to extremes, array elements dropped
//! or added): the library never panics, refuses with an error that names the
//! file, and whatever it accepts plans, verifies, executes and sweeps to
//! finite numbers. Fixed seed, so never flaky.

use fixtureless::examples::EXAMPLES;
use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile, ResolvedTask};
use fixtureless::planner::TrrtStar;
use fixtureless::sweep::{sweep, SweepGrid};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

const EXTREMES: &[&str] = &[
    "1e308",
    "-1e308",
    "0",
    "-0.0",
    "1e-308",
    "nan",
    "inf",
    "-inf",
    "1e200",
    "-1",
    "1e6",
    "1e7",
    "3e-200",
    "123456789012",
    "-9999999",
    "0.5",
];

fn config(cases: u32) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(0xF1C5_7A5C),
        failure_persistence: None,
        ..Config::default()
    }
}

/// Byte ranges of the numbers in `text`.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts =
            b[i].is_ascii_digit() || (b[i] == b'-' && i + 1 < b.len() && b[i + 1].is_ascii_digit());
        let after_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if starts && !after_word {
            let s = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_digit() || b".eE-+".contains(&b[i])) {
                i += 1;
            }
            out.push((s, i));
        } else {
            i += 1;
        }
    }
    out
}

#[derive(Debug, Clone)]
enum Edit {
    /// Replace number k with an extreme value.
    Number(usize, usize),
    /// Remove the number k and its comma (an element dropped).
    Drop(usize),
    /// Insert an extra element after number k.
    Extra(usize, usize),
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut s = text.to_string();
    for e in edits {
        let nums = numbers(&s);
        if nums.is_empty() {
            break;
        }
        match *e {
            Edit::Number(k, v) => {
                let (a, b) = nums[k % nums.len()];
                s.replace_range(a..b, EXTREMES[v % EXTREMES.len()]);
            }
            Edit::Drop(k) => {
                let (a, mut b) = nums[k % nums.len()];
                if s[b..].starts_with(',') {
                    b += 1;
                }
                s.replace_range(a..b, "");
            }
            Edit::Extra(k, v) => {
                let (_, b) = nums[k % nums.len()];
                s.insert_str(b, &format!(", {}", EXTREMES[v % EXTREMES.len()]));
            }
        }
    }
    s
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        6 => (0usize..400, 0usize..64).prop_map(|(k, v)| Edit::Number(k, v)),
        1 => (0usize..400).prop_map(Edit::Drop),
        1 => (0usize..400, 0usize..64).prop_map(|(k, v)| Edit::Extra(k, v)),
    ]
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn mutated_task_files_are_refused_by_name_or_work(
        which in 0usize..3, edits in prop::collection::vec(edit(), 1..4)
    ) {
        let text = apply(EXAMPLES[which].toml, &edits);
        match LoadedTask::from_toml_str(&text, "mutated.toml") {
            Err(e) => {
                prop_assert_eq!(e.file(), Some("mutated.toml"));
                prop_assert!(e.to_string().starts_with("mutated.toml: "));
                prop_assert!(!e.problem().is_empty());
            }
            Ok(loaded) => {
                let r = ResolvedTask::new(&loaded.task, &loaded.settings);
                prop_assert!(r.object.characteristic_length.is_finite() && r.object.area > 0.0);
                let mut s = loaded.settings.clone();
                s.max_iterations = s.max_iterations.min(60);
                s.samples_per_pusher = s.samples_per_pusher.min(10);
                s.time_limit = s.time_limit.min(1.0);
                let task = loaded.task;
                if let Ok(planner) = TrrtStar::new(task.clone(), s) {
                    let out = planner.solve();
                    prop_assert!(out.closest_distance.is_finite());
                    if out.status.is_solved() {
                        let report = fixtureless::verify::verify(&task, &out.plan);
                        prop_assert!(report.ok(), "{:?}", report.faults);
                        let v = fixtureless::verify::verified(&task, out.plan.clone()).unwrap();
                        if let Ok(m) = execute(&v, &ExecuteSettings::default()) {
                            prop_assert!(m.waypoints.iter().all(|w| w.t.is_finite() && w.gripper.x.is_finite()));
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn mutated_plan_files_are_refused_or_verified_before_use(
        which in 0usize..3, edits in prop::collection::vec(edit(), 1..3)
    ) {
        let ex = EXAMPLES[which];
        let loaded = ex.load().unwrap();
        let task = loaded.task;
        let out = TrrtStar::new(task.clone(), loaded.settings).unwrap().solve();
        let json = PlanFile::from_outcome(&task, 1, &out).to_json();
        let text = apply(&json, &edits);
        let Ok(file) = PlanFile::from_json(&text, "mutated.json") else {
            return Ok(());
        };
        let report = file.verify(&task);
        // The one way to act on a plan file: verified, or refused.
        let verified = file.verified(&task, "mutated.json");
        prop_assert_eq!(verified.is_ok(), report.ok(), "{:?}", report.faults);
        if let Ok(plan) = file.resolve(&task, "mutated.json") {
            // The file's own fields (cost, counts, name) are the file's;
            // a file that verifies has a plan whose mechanics verify.
            let mechanics = fixtureless::verify::verify(&task, &plan);
            if report.ok() {
                prop_assert!(mechanics.ok(), "{:?}", mechanics.faults);
            }
        }
        if let Ok(v) = verified {
            let m = execute(&v, &ExecuteSettings::default()).unwrap();
            prop_assert!(m.waypoints.iter().all(|w| w.t.is_finite() && w.object.theta.is_finite()));
            let r = sweep(&v, &SweepGrid::around_task(&task).unwrap()).unwrap();
            prop_assert!(r.worst_margin.is_finite());
        }
    }
}

#[test]
fn the_mutations_reach_every_number() {
    let t = EXAMPLES[0].toml;
    let n = numbers(t).len();
    assert!(n > 20, "{n}");
    let s = apply("start = [0, 0, 0]", &[Edit::Extra(2, 0)]);
    assert_eq!(s, "start = [0, 0, 0, 1e308]");
    let s = apply("a = [1, 2]", &[Edit::Drop(0)]);
    assert_eq!(s, "a = [ 2]");
}
