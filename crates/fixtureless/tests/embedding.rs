//! The library as others embed it: an owned, sendable planner over an
//! `Arc<Task>`, planning on several threads, cancelled from another thread,
//! and batches that equal one-at-a-time runs.

use fixtureless::examples::EXAMPLES;
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::model::{MotionValidator, Plan, Task};
use fixtureless::planner::{
    plan_many, BatchOptions, CancelToken, PlannerOutcome, PlannerSettings, PlannerStatus,
    Propagation, Query, Termination, TrrtStar,
};
use fixtureless::se2::Pose;
use fixtureless::Error;
use std::sync::Arc;
use std::time::{Duration, Instant};

fn assert_send_sync_static<T: Send + Sync + 'static>() {}

#[test]
fn the_planner_and_its_results_are_send_sync_and_static() {
    assert_send_sync_static::<TrrtStar>();
    assert_send_sync_static::<PlannerOutcome>();
    assert_send_sync_static::<Task>();
    assert_send_sync_static::<Plan>();
    assert_send_sync_static::<MotionValidator>();
    assert_send_sync_static::<Termination>();
    assert_send_sync_static::<CancelToken>();
    assert_send_sync_static::<Error>();
}

/// The plan file's JSON without its wall-clock time.
fn json(task: &Task, seed: u64, out: &PlannerOutcome) -> String {
    let mut f = PlanFile::from_outcome(task, seed, out);
    f.stats.plan_time_s = 0.0;
    f.to_json()
}

fn t_shape() -> (Arc<Task>, PlannerSettings) {
    let LoadedTask { task, settings } = EXAMPLES[2].load().unwrap();
    (Arc::new(task), settings)
}

#[test]
fn two_threads_plan_from_one_shared_task_and_planner() {
    let (task, settings) = t_shape();
    let sequential: Vec<String> = [1u64, 2]
        .iter()
        .map(|&seed| {
            let mut s = settings.clone();
            s.seed = seed;
            json(
                &task,
                seed,
                &TrrtStar::new(Arc::clone(&task), s).unwrap().solve(),
            )
        })
        .collect();
    // Each thread builds its own planner from the shared task.
    let threads: Vec<_> = [1u64, 2]
        .iter()
        .map(|&seed| {
            let task = Arc::clone(&task);
            let mut s = settings.clone();
            s.seed = seed;
            std::thread::spawn(move || {
                let out = TrrtStar::new(Arc::clone(&task), s).unwrap().solve();
                json(&task, seed, &out)
            })
        })
        .collect();
    let parallel: Vec<String> = threads.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(parallel, sequential);
    // One planner shared by two threads gives the same plan twice.
    let planner = Arc::new(TrrtStar::new(Arc::clone(&task), settings.clone()).unwrap());
    let (a, b) = std::thread::scope(|sc| {
        let a = sc.spawn(|| planner.solve());
        let b = sc.spawn(|| planner.solve());
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(json(&task, 1, &a), json(&task, 1, &b));
    assert_eq!(json(&task, 1, &a), sequential[0]);
}

/// Cancels a run from another thread after `after` and returns how long the
/// run took to stop after the request, and its outcome.
fn cancel_latency(planner: &TrrtStar, after: Duration) -> (Duration, PlannerOutcome) {
    let token = CancelToken::new();
    let termination = Termination::from_settings(planner.settings()).with_cancel(token.clone());
    let requested = std::thread::scope(|sc| {
        let h = sc.spawn(move || {
            std::thread::sleep(after);
            let at = Instant::now();
            token.cancel();
            at
        });
        let out = planner.solve_with(&termination);
        let stopped = Instant::now();
        let at = h.join().unwrap();
        (stopped.saturating_duration_since(at), out)
    });
    requested
}

#[test]
fn a_long_run_is_cancelled_from_another_thread_within_10_ms() {
    // Sampled dynamics with a million candidates per pusher (the most
    // allowed): one iteration alone takes a quarter of a second or more, so
    // the cancel must be seen inside it.
    let LoadedTask { task, mut settings } = EXAMPLES[0].load().unwrap();
    settings.propagation = Propagation::SampledDynamics;
    settings.samples_per_pusher = fixtureless::limits::MAX_SAMPLES_PER_PUSHER;
    // T-RRT* over unit steps (the fewest-switch search would solve the
    // square at once).
    settings.direct_connection = false;
    settings.time_limit = 600.0;
    let planner = TrrtStar::new(task, settings).unwrap();
    // A loaded machine may deschedule this process at the wrong moment:
    // the best of three attempts must meet the bound.
    let mut seen = Vec::new();
    for _ in 0..3 {
        let (latency, out) = cancel_latency(&planner, Duration::from_millis(50));
        assert_eq!(out.status, PlannerStatus::Cancelled);
        assert!(out.iterations <= 1, "{} iterations", out.iterations);
        seen.push(latency);
        if latency < Duration::from_millis(10) {
            return;
        }
    }
    panic!("the run stopped {seen:?} after the cancel request");
}

/// The square prism with only its bottom face, turned a quarter turn about
/// the pad: the bottom face alone does not get there, and no cone argument
/// proves it, so the run goes on until stopped.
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
"#;

#[test]
fn a_cancelled_run_reports_cancelled_with_the_pushes_to_its_closest_pose() {
    let LoadedTask { task, mut settings } =
        LoadedTask::from_toml_str(BOTTOM_ONLY, "bottom-only.toml").unwrap();
    settings.max_iterations = fixtureless::limits::MAX_ITERATIONS;
    settings.time_limit = 600.0;
    let planner = TrrtStar::new(task, settings).unwrap();
    let (latency, out) = cancel_latency(&planner, Duration::from_millis(30));
    assert_eq!(out.status, PlannerStatus::Cancelled);
    assert!(out.iterations > 0 && out.closest_distance > 1.0);
    assert!(!out.plan.solved);
    // Robust iterations are microseconds long: the check between them is
    // enough.
    assert!(latency < Duration::from_secs(1), "{latency:?}");
}

#[test]
fn batch_results_equal_one_at_a_time_runs_in_input_order() {
    let (task, settings) = t_shape();
    let goals = [
        None,
        Some(Pose::from_mm_deg([20.0, 15.0, 0.0])),
        Some(Pose::from_mm_deg([45.0, 30.0, 0.0])), // the pad is off the T here
        Some(Pose::from_mm_deg([5.0, 2.0, 3.0])),
    ];
    let mut queries = Vec::new();
    for goal in goals {
        for seed in [1, 2, 3] {
            queries.push(Query { goal, seed });
        }
    }
    let one_at_a_time: Vec<String> = queries
        .iter()
        .map(|q| {
            let mut s = settings.clone();
            s.seed = q.seed;
            let mut p = TrrtStar::new(Arc::clone(&task), s).unwrap();
            if let Some(g) = q.goal {
                p = p.with_goal(g);
            }
            json(&task, q.seed, &p.solve())
        })
        .collect();
    for threads in [1, 2] {
        let options = BatchOptions {
            threads: Some(threads),
            cancel: None,
        };
        let out = plan_many(&task, &settings, &queries, &options).unwrap();
        assert_eq!(out.len(), queries.len());
        let got: Vec<String> = queries
            .iter()
            .zip(&out)
            .map(|(q, o)| json(&task, q.seed, o))
            .collect();
        assert_eq!(got, one_at_a_time, "{threads} threads");
        // The infeasible goal is a status in its slots, the rest solve.
        for (q, o) in queries.iter().zip(&out) {
            if q.goal == goals[2] {
                assert_eq!(o.status, PlannerStatus::InvalidGoal);
            } else {
                assert_eq!(o.status, PlannerStatus::Solved, "{q:?}");
                let goal = q.goal.unwrap_or(task.goal);
                assert!(fixtureless::verify::verify(&task.with_goal(goal), &o.plan).ok());
            }
        }
    }
}

#[test]
fn a_batch_refuses_settings_that_fail_for_every_query() {
    let (task, mut settings) = t_shape();
    settings.step = -1.0;
    let e = plan_many(
        &task,
        &settings,
        &[Query::seed(1)],
        &BatchOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.field(), "planner.step");
    // A sampled-dynamics batch on a task without mass names the field.
    let text = EXAMPLES[2].toml.replace("mass = 0.062\n", "");
    let task = Arc::new(
        LoadedTask::from_toml_str(&text, "no-mass.toml")
            .unwrap()
            .task,
    );
    let s = PlannerSettings {
        propagation: Propagation::SampledDynamics,
        ..PlannerSettings::default()
    };
    let e = plan_many(&task, &s, &[Query::seed(1)], &BatchOptions::default()).unwrap_err();
    assert_eq!((e.file(), e.field()), (Some("no-mass.toml"), "object.mass"));
}

/// A 10,000-face disc with every face a pusher, to be turned 30° and moved:
/// no stage of the solve finds a plan within a short budget.
fn disc(faces: usize) -> Arc<Task> {
    let points: Vec<String> = (0..faces)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / faces as f64;
            format!("[{:.6}, {:.6}]", 30.0 * t.cos(), 30.0 * t.sin())
        })
        .collect();
    let text = format!(
        "name = \"disc\"\n[object]\npolygon = [{}]\nmass = 0.05\nthickness = 10\n[fingers]\nradius = 8.0\nfriction = 0.8\ngrasp_force = 15.0\n[auto_pushers]\nedges = true\nfriction = 0.5\n[task]\nstart = [0, 0, 0]\ngoal = [5, 5, 30]\n",
        points.join(", ")
    );
    Arc::new(LoadedTask::from_toml_str(&text, "disc.toml").unwrap().task)
}

/// The preferred-margin attempts and the plan at the minimum margin are
/// stages of one solve: they share its time limit (each had the whole
/// limit before, and a 0.2 s limit ran 0.8 s), and the outcome's time
/// counts them all.
#[test]
fn the_stages_of_one_solve_share_its_time_limit() {
    let task = disc(10_000);
    let settings = PlannerSettings {
        time_limit: 0.2,
        max_iterations: 1_000_000_000,
        ..PlannerSettings::default()
    };
    let planner = TrrtStar::new(task, settings).unwrap();
    let began = Instant::now();
    let out = planner.solve();
    let wall = began.elapsed().as_secs_f64();
    assert_eq!(out.status, PlannerStatus::TimeBudgetSpent);
    assert!(wall < 0.4, "{wall} s for a 0.2 s limit");
    assert!(
        out.plan_time_s >= 0.2 && out.plan_time_s <= wall,
        "{} {wall}",
        out.plan_time_s
    );
    // No time left: every stage stops at its first check.
    let spent = Termination::from_settings(planner.settings()).remaining(began);
    let began = Instant::now();
    let out = planner.solve_with(&spent);
    assert_eq!(out.status, PlannerStatus::TimeBudgetSpent);
    assert!(
        began.elapsed() < Duration::from_millis(100),
        "{:?}",
        began.elapsed()
    );
}
