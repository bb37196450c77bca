//! The fewest-switch search over long straight pushes (docs/design.md §6,
//! "long pushes") that runs before T-RRT*: what it solves, that its plans
//! are certified, and that it can be turned off.

use fixtureless::io::LoadedTask;
use fixtureless::planner::{PlannerSettings, PlannerStatus, TrrtStar};
use std::path::Path;

fn hard(name: &str) -> LoadedTask {
    let path = format!("{}/tasks/hard/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    LoadedTask::load(Path::new(&path)).unwrap()
}

fn settings(loaded: &LoadedTask, seed: u64) -> PlannerSettings {
    let mut s = loaded.settings.clone();
    s.seed = seed;
    s.time_limit = 600.0; // never stopped by the clock: the same plan on any machine
    s
}

#[test]
fn the_u_channel_is_solved_in_under_thirty_switches() {
    // T-RRT* alone: 45 switches on seeds 1–10 (docs/planner.md, before this search),
    // one seed in ten unsolved.
    let loaded = hard("u-channel");
    for seed in 1..=3 {
        let out = TrrtStar::new(loaded.task.clone(), settings(&loaded, seed))
            .unwrap()
            .solve();
        assert_eq!(out.status, PlannerStatus::Solved, "seed {seed}");
        let switches = out.plan.pusher_switches();
        assert!(switches < 30, "seed {seed}: {switches} switches");
        let report = fixtureless::verify::verify(&loaded.task, &out.plan);
        assert!(report.ok(), "seed {seed}: {:?}", report.faults);
    }
}

#[test]
fn turning_long_pushes_off_gives_the_t_rrt_star_plans() {
    let loaded = hard("u-channel");
    let mut s = settings(&loaded, 1);
    s.long_pushes = false;
    s.max_iterations = 300;
    let out = TrrtStar::new(loaded.task.clone(), s).unwrap().solve();
    // T-RRT* alone does not cross the channel in 300 iterations.
    assert_eq!(out.status, PlannerStatus::IterationBudgetSpent);
    assert_eq!(out.iterations, 300);
}

#[test]
fn a_one_switch_task_gets_its_one_switch_plan_from_the_first_fans() {
    // The paper's T: the proven bound says one switch, and the first layer
    // of long pushes finds it.
    let loaded = LoadedTask::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tasks/t-shape.toml"
    )))
    .unwrap();
    for seed in 1..=5 {
        let out = TrrtStar::new(loaded.task.clone(), settings(&loaded, seed))
            .unwrap()
            .solve();
        assert!(out.status.is_solved(), "seed {seed}");
        assert_eq!(out.plan.pusher_switches(), 1, "seed {seed}");
        // A handful of fans from the start.
        assert!(out.iterations <= 12, "seed {seed}: {}", out.iterations);
    }
}

#[test]
fn the_same_seed_gives_the_same_plan_and_another_seed_may_not() {
    let loaded = hard("polygon-24");
    let run = |seed| {
        TrrtStar::new(loaded.task.clone(), settings(&loaded, seed))
            .unwrap()
            .solve()
    };
    let (a, b) = (run(1), run(1));
    assert_eq!(a.plan, b.plan);
    assert_eq!(a.tree, b.tree);
    // The fans' random mixtures are drawn from the seeded generator.
    assert_ne!(run(1).tree, run(2).tree);
}

#[test]
fn long_push_settings_are_validated_by_name() {
    let s = PlannerSettings {
        long_push_beam: 0,
        ..Default::default()
    };
    let e = s.validate().unwrap_err();
    assert_eq!(e.field(), "planner.long_push_beam", "{e}");
    let s = PlannerSettings {
        long_push_layers: 1_000_000,
        ..Default::default()
    };
    let e = s.validate().unwrap_err();
    assert_eq!(e.field(), "planner.long_push_layers", "{e}");
    assert!(e.to_string().contains("at most 10000"), "{e}");
}

#[test]
fn the_iteration_budget_bounds_the_long_push_search_too() {
    let loaded = hard("u-channel");
    let mut s = settings(&loaded, 1);
    s.max_iterations = 50;
    let out = TrrtStar::new(loaded.task.clone(), s).unwrap().solve();
    assert_eq!(out.status, PlannerStatus::IterationBudgetSpent);
    assert_eq!(out.iterations, 50);
    // What it reached is still a certified partial plan.
    let report = fixtureless::verify::verify(&loaded.task, &out.plan);
    assert_eq!(report.faults.len(), 1, "{:?}", report.faults);
}
