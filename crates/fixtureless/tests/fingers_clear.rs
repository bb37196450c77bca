//! Fingers and the feature: with `[feature] depth` at least the object's
//! thickness the fingers cannot pass beside the ledge, so every push must
//! keep the pads, and the fingers reaching up from them, out of it. The
//! planner plans around it, `verify` and `execute` refuse plans that do
//! not, and a thinner feature (the default) changes nothing.

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::LoadedTask;
use fixtureless::model::MotionValidator;
use fixtureless::planner::TrrtStar;
use fixtureless::verify::verify;

fn square(feature: &str) -> LoadedTask {
    let path = format!(
        "{}/tasks/hard/square-turn-180.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path)
        .unwrap()
        .replace("[task]", &format!("{feature}\n[task]"));
    LoadedTask::from_toml_str(&text, "square.toml").unwrap()
}

fn plan(t: &LoadedTask, seed: u64) -> fixtureless::model::Plan {
    let mut s = t.settings.clone();
    s.seed = seed;
    s.time_limit = 600.0;
    let out = TrrtStar::new(t.task.clone(), s).unwrap().solve();
    assert!(out.status.is_solved(), "{}", out.status);
    out.plan
}

/// The fingers' clearance at 400 points of every push, all non-negative.
fn fingers_clear_all_along(t: &LoadedTask, p: &fixtureless::model::Plan) -> bool {
    let val = MotionValidator::new(&t.task);
    p.steps.iter().all(|st| {
        (0..=400).all(|i| {
            let q = st.at(i as f64 / 400.0);
            val.finger_clearance(q, &t.task.pushers[st.pusher])
                .expect("a deep feature")
                >= -1e-9
        })
    })
}

#[test]
fn turning_a_square_on_a_deep_ledge_keeps_the_fingers_out_of_it() {
    let deep = square("[feature]\ndepth = 30");
    assert!(!deep.task.finger_blocking_features().is_empty());
    for seed in 1..=5 {
        let p = plan(&deep, seed);
        assert!(
            verify(&deep.task, &p).ok(),
            "{:?}",
            verify(&deep.task, &p).faults
        );
        assert!(fingers_clear_all_along(&deep, &p), "seed {seed}");
        let v = fixtureless::verify::verified(&deep.task, p).unwrap();
        execute(&v, &ExecuteSettings::default()).unwrap();
    }
}

#[test]
fn a_plan_whose_fingers_cross_a_deep_ledge_is_refused_by_verify() {
    let thin = square("");
    let deep = square("[feature]\ndepth = 30");
    // A plan made for fingers that pass beside the ledge turns the square
    // with its fingers pointing down through it.
    let p = plan(&thin, 1);
    assert!(verify(&thin.task, &p).ok());
    let report = verify(&deep.task, &p);
    assert!(!report.ok());
    assert!(
        report
            .faults
            .iter()
            .any(|f| f.contains("a finger runs into the feature")),
        "{:?}",
        report.faults
    );
    // A verified plan is bound to its task (`VerifiedPlan` borrows it), so
    // no plan verified for the thin ledge reaches `execute` with the deep
    // one: there is no second check to make there.
}

#[test]
fn a_feature_thinner_than_the_object_plans_byte_for_byte_as_before() {
    let before = square("");
    let thin = square("[feature]\ndepth = 24.9");
    assert!(thin.task.finger_blocking_features().is_empty());
    for seed in 1..=3 {
        let (a, b) = (plan(&before, seed), plan(&thin, seed));
        assert_eq!(
            format!("{:?}", a.steps),
            format!("{:?}", b.steps),
            "seed {seed}"
        );
    }
}

#[test]
fn a_depth_needs_the_objects_thickness_and_a_positive_length() {
    let path = format!(
        "{}/tasks/hard/square-turn-180.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    let no_thickness = text
        .replace("thickness = 25\n", "")
        .replace("[task]", "[feature]\ndepth = 30\n[task]");
    let e = LoadedTask::from_toml_str(&no_thickness, "square.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("feature.depth") && e.contains("thickness"),
        "{e}"
    );
    let negative = text.replace("[task]", "[feature]\ndepth = -3\n[task]");
    let e = LoadedTask::from_toml_str(&negative, "square.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("feature.depth"), "{e}");
}
