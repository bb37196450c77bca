//! A pusher friction interval plans, verifies and executes exactly as its
//! low end, the worst value (issue: robust to what users really know).

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::TrrtStar;

const TRAPEZOID: &str = include_str!("../tasks/hard/trapezoid.toml");

fn plan_json(text: &str, seed: u64) -> (String, LoadedTask) {
    let loaded = LoadedTask::from_toml_str(text, "trapezoid.toml").unwrap();
    let mut s = loaded.settings.clone();
    s.seed = seed;
    s.time_limit = 600.0;
    let out = TrrtStar::new(loaded.task.clone(), s).unwrap().solve();
    let mut file = PlanFile::from_outcome(&loaded.task, seed, &out);
    file.stats.plan_time_s = 0.0;
    (file.to_json(), loaded)
}

#[test]
fn an_interval_plans_as_its_low_end_byte_for_byte() {
    let interval = TRAPEZOID.replace("friction = 0.5", "friction = [0.4, 0.6]");
    let low = TRAPEZOID.replace("friction = 0.5", "friction = 0.4");
    assert_ne!(interval, low);
    for seed in 1..=3 {
        let (a, task) = plan_json(&interval, seed);
        let (b, _) = plan_json(&low, seed);
        assert_eq!(a, b, "seed {seed}");
        let file = PlanFile::from_json(&a, "p.json").unwrap();
        assert!(file.verify(&task.task).ok());
        let plan = file.resolve(&task.task, "p.json").unwrap();
        execute(
            &fixtureless::verify::verified(&task.task, plan.clone()).unwrap(),
            &ExecuteSettings::default(),
        )
        .unwrap();
    }
    // And the old number still means what it meant: the high end alone
    // plans differently (a wider cone).
    let (high, _) = plan_json(&TRAPEZOID.replace("friction = 0.5", "friction = 0.6"), 1);
    let (a, _) = plan_json(&interval, 1);
    assert_ne!(a, high);
}
