//! The planner on the paper's three regrasps and on tasks it cannot solve.
//! Every test that plans also verifies. Budgets are iteration counts (time
//! limits set far away) so results never depend on the machine's speed.

use fixtureless::examples::EXAMPLES;
use fixtureless::io::{PlanFile, StepRecord};
use fixtureless::model::{pusher_switches, MotionValidator, Task};
use fixtureless::planner::{PlannerSettings, PlannerStatus, TrrtStar};

/// Parses a task file's text: the task and its `[planner]` settings.
#[allow(dead_code)]
fn load(text: &str, name: &str) -> (Task, PlannerSettings) {
    let l =
        fixtureless::io::LoadedTask::from_toml_str(text, name).unwrap_or_else(|e| panic!("{e}"));
    (l.task, l.settings)
}

/// The `[planner]` settings of a built-in example's file.
#[allow(dead_code)]
fn example_settings(task: &Task) -> PlannerSettings {
    fixtureless::examples::EXAMPLES
        .iter()
        .find(|e| e.file == task.source)
        .expect("a built-in example")
        .settings()
        .unwrap()
}

/// Verifies a plan file against its task.
#[allow(dead_code)]
fn verify(task: &Task, file: &PlanFile) -> fixtureless::verify::VerifyReport {
    file.verify(task)
}

fn settings(task: &Task, seed: u64) -> PlannerSettings {
    let mut s = example_settings(task);
    s.seed = seed;
    s.time_limit = 600.0;
    s
}

#[test]
fn paper_regrasps_solve_for_every_seed_and_verify() {
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let mut at_paper_switches = 0;
        for seed in 1..=100 {
            let out = TrrtStar::new(task.clone(), settings(&task, seed))
                .unwrap()
                .solve();
            assert_eq!(out.status, PlannerStatus::Solved, "{} seed {seed}", ex.file);
            let file = PlanFile::from_outcome(&task, seed, &out);
            let report = verify(&task, &file);
            assert!(report.ok(), "{} seed {seed}: {:?}", ex.file, report.faults);
            if file.pusher_switches == ex.paper_switches {
                at_paper_switches += 1;
            }
        }
        assert!(
            at_paper_switches >= 95,
            "{}: only {at_paper_switches}/100 seeds with the paper's {} switches",
            ex.file,
            ex.paper_switches
        );
    }
}

#[test]
fn same_task_and_seed_give_the_same_plan() {
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        for seed in [3, 17] {
            let a = TrrtStar::new(task.clone(), settings(&task, seed))
                .unwrap()
                .solve();
            let b = TrrtStar::new(task.clone(), settings(&task, seed))
                .unwrap()
                .solve();
            let mut fa = PlanFile::from_outcome(&task, seed, &a);
            let mut fb = PlanFile::from_outcome(&task, seed, &b);
            // Wall-clock time is the one field that may differ.
            fa.stats.plan_time_s = 0.0;
            fb.stats.plan_time_s = 0.0;
            assert_eq!(fa.to_json(), fb.to_json(), "{} seed {seed}", ex.file);
            assert_eq!(a.tree, b.tree);
            assert!(verify(&task, &fa).ok());
        }
    }
}

#[test]
fn different_seeds_explore_differently() {
    let task = EXAMPLES[2].task().unwrap();
    let a = TrrtStar::new(task.clone(), settings(&task, 1))
        .unwrap()
        .solve();
    let b = TrrtStar::new(task.clone(), settings(&task, 2))
        .unwrap()
        .solve();
    assert_ne!(a.tree, b.tree);
    for (seed, out) in [(1, &a), (2, &b)] {
        assert!(verify(&task, &PlanFile::from_outcome(&task, seed, out)).ok());
    }
}

/// The square prism with only its bottom face, turned a quarter turn about
/// the pad: the bottom face alone does not get there (a second of planning
/// ends 2 mm away), yet no cone argument proves it impossible, so the run
/// ends on its budget.
const BOTTOM_ONLY: &str = r#"
name = "bottom-only"
[object]
polygon = [[-50,-12.5],[50,-12.5],[50,12.5],[-50,12.5]]
[fingers]
radius = 8.0
[[pusher]]
name = "bottom"
a = [-50, -12.5]
b = [50, -12.5]
friction = 0.2
[task]
start = [0, 0, 0]
goal = [0, 0, 90]
[planner]
max_iterations = 400
"#;

#[test]
fn a_goal_the_usable_cones_cannot_reach_is_refused_before_planning() {
    // The bottom face moves the pads towards the bottom face, never up: a
    // goal with the pads higher in the object is proven out of reach.
    let text = BOTTOM_ONLY.replace("goal = [0, 0, 90]", "goal = [0, -3, 0]");
    let (task, planner) = load(&text, "bottom-only.toml");
    let out = TrrtStar::new(task.clone(), planner).unwrap().solve();
    assert_eq!(out.status, PlannerStatus::GoalUnreachable);
    assert_eq!(out.status.as_str(), "goal_unreachable");
    assert_eq!((out.iterations, out.nodes), (0, 1));
    assert!(out.plan.steps.is_empty() && !out.plan.solved);
    let report = verify(&task, &PlanFile::from_outcome(&task, 1, &out));
    assert!(
        report.faults[0].contains("not solved"),
        "{:?}",
        report.faults
    );
}

#[test]
fn unreachable_goal_ends_with_a_budget_status_and_the_closest_pose() {
    let (task, planner) = load(BOTTOM_ONLY, "bottom-only.toml");
    let mut s = planner.clone();
    s.time_limit = 600.0;
    let out = TrrtStar::new(task.clone(), s).unwrap().solve();
    assert_eq!(out.status, PlannerStatus::IterationBudgetSpent);
    assert_eq!(out.iterations, 400);
    assert!(out.closest_distance > 1.0, "{}", out.closest_distance);
    // The partial plan still obeys the mechanics.
    let mut file = PlanFile::from_outcome(&task, 1, &out);
    assert!(!file.solved);
    assert_eq!(file.status.as_deref(), Some("iteration_budget_spent"));
    let report = verify(&task, &file);
    assert_eq!(report.faults.len(), 1, "{:?}", report.faults);
    assert!(report.faults[0].contains("not solved"));
    file.solved = true; // claiming the goal is reached is a fault of its own
    assert!(verify(&task, &file)
        .faults
        .iter()
        .any(|f| f.contains("from the goal")));
}

#[test]
fn time_limit_is_honoured() {
    let mut text = BOTTOM_ONLY.replace("max_iterations = 400", "max_iterations = 100000000");
    text.push_str("time_limit = 0.05\n");
    let (task, planner) = load(&text, "t.toml");
    let out = TrrtStar::new(task.clone(), planner.clone())
        .unwrap()
        .solve();
    assert_eq!(out.status, PlannerStatus::TimeBudgetSpent);
    assert!(out.iterations < 100_000_000);
    // Generous: the budget is checked every iteration.
    assert!(out.plan_time_s < 1.0, "{}", out.plan_time_s);
}

#[test]
fn no_balanced_pusher_is_a_status() {
    // A point pusher off the centre of mass's vertical is not balanced.
    let text = BOTTOM_ONLY
        .replace(
            "a = [-50, -12.5]\nb = [50, -12.5]",
            "point = [30, -12.5]\nnormal = [0, 1]",
        )
        .replace("goal = [0, 0, 90]", "goal = [3, 0, 0]");
    let (task, planner) = load(&text, "t.toml");
    assert!(task.usable_pushers().is_empty());
    assert_eq!(task.warnings().len(), 1);
    let out = TrrtStar::new(task.clone(), planner.clone())
        .unwrap()
        .solve();
    assert_eq!(out.status, PlannerStatus::NoUsablePusher);
    assert!(out.plan.steps.is_empty());
}

fn solved_t_plan() -> (Task, PlanFile) {
    let task = EXAMPLES[2].task().unwrap();
    let out = TrrtStar::new(task.clone(), settings(&task, 1))
        .unwrap()
        .solve();
    let file = PlanFile::from_outcome(&task, 1, &out);
    assert!(verify(&task, &file).ok());
    assert!(file.steps.len() >= 2);
    (task, file)
}

#[test]
fn verify_rejects_a_step_outside_its_cone() {
    let (task, mut file) = solved_t_plan();
    // The same motion with the opposite bar end pushing.
    let other = if file.steps[0].pusher == "bar-right" {
        "bar-left"
    } else {
        "bar-right"
    };
    file.steps[0].pusher = other.to_string();
    let faults = verify(&task, &file).faults;
    assert!(
        faults
            .iter()
            .any(|f| f.starts_with("step 1") && f.contains("robust motion cone")),
        "{faults:?}"
    );
}

#[test]
fn verify_rejects_a_pad_off_the_object() {
    let (task, mut file) = solved_t_plan();
    // Replace the plan by one straight push from start to goal: it drags the
    // pad across the T's inner corner.
    let first = file.steps[0].clone();
    let last = file.steps.last().unwrap().clone();
    let twist = first.from_pose().twist_to(last.to_pose());
    file.steps = vec![StepRecord {
        pusher: last.pusher.clone(),
        from: first.from,
        to: last.to,
        twist: twist.to_array(),
    }];
    file.pusher_switches = 0;
    file.cost = 1.0;
    let faults = verify(&task, &file).faults;
    assert!(!faults.is_empty());
    // The pad check alone catches it, and verify reports it when the cone
    // holds the motion.
    let v = MotionValidator::new(&task);
    assert!(v.check_pad(first.from_pose(), twist).is_err());
    let j = task
        .pushers
        .iter()
        .position(|p| p.name() == last.pusher)
        .unwrap();
    if v.check_cone(first.from_pose(), twist, &task.pushers[j])
        .is_ok()
    {
        assert!(
            faults.iter().any(|f| f.contains("pad leaves the object")),
            "{faults:?}"
        );
    }
}

#[test]
fn verify_reports_the_pad_leaving_the_object() {
    // The square prism pushed 45 mm by its left face: inside the cone all the
    // way, but the pad runs off the right end of the object.
    let task = EXAMPLES[0].task().unwrap();
    let from = task.start;
    let to = fixtureless::se2::Pose::new(45.0, 0.0, 0.0);
    let file = PlanFile {
        task: task.name.clone(),
        solved: false,
        seed: 1,
        stats: fixtureless::io::PlanStats {
            plan_time_s: 0.0,
            iterations: 0,
            nodes: 1,
        },
        cost: 1.0,
        pusher_switches: 0,
        switch_lower_bound: None,
        cone_margin: None,
        steps: vec![StepRecord {
            pusher: "left".into(),
            from: from.to_mm_deg(),
            to: to.to_mm_deg(),
            twist: from.twist_to(to).to_array(),
        }],
        status: Some("iteration_budget_spent".into()),
        closest: Some(to.to_mm_deg()),
        propagation: None,
        parameters: None,
        uncertainty: None,
    };
    let faults = verify(&task, &file).faults;
    assert!(
        faults
            .iter()
            .any(|f| f.starts_with("step 1") && f.contains("pad leaves the object")),
        "{faults:?}"
    );
    assert!(!faults.iter().any(|f| f.contains("robust motion cone")));
}

#[test]
fn verify_rejects_a_broken_chain_and_wrong_bookkeeping() {
    let (task, file) = solved_t_plan();
    let mut broken = file.clone();
    broken.steps[1].from[0] += 0.5;
    let faults = verify(&task, &broken).faults;
    assert!(
        faults.iter().any(|f| f.contains("chain is broken")),
        "{faults:?}"
    );

    let mut wrong = file.clone();
    wrong.pusher_switches += 1;
    wrong.cost += 1.0;
    let faults = verify(&task, &wrong).faults;
    assert!(
        faults.iter().any(|f| f.contains("pusher_switches")),
        "{faults:?}"
    );
    assert!(
        faults.iter().any(|f| f.starts_with("cost is")),
        "{faults:?}"
    );

    let mut twist = file.clone();
    twist.steps[0].twist[2] += 0.01;
    let faults = verify(&task, &twist).faults;
    assert!(
        faults.iter().any(|f| f.contains("is not log")),
        "{faults:?}"
    );

    let mut start = file;
    start.steps[0].from = [1.0, 0.0, 0.0];
    let faults = verify(&task, &start).faults;
    assert!(
        faults.iter().any(|f| f.contains("not at the task's start")),
        "{faults:?}"
    );
}

#[test]
fn switch_count_matches_steps() {
    let (_, file) = solved_t_plan();
    let names: Vec<&str> = file.steps.iter().map(|s| s.pusher.as_str()).collect();
    let idx: Vec<usize> = names
        .iter()
        .map(|n| names.iter().position(|m| m == n).unwrap())
        .collect();
    assert_eq!(pusher_switches(idx), file.pusher_switches);
}
