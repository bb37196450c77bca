//! Goal regions (`[task] goal_region`, docs/design.md §6): any pose of the
//! box will do; the planner aims at the region's pose nearest each push's
//! start, the switch bound widens by the region's spread, and `verify`,
//! `execute` and the plan file accept any end inside it.

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::{PlannerOutcome, TrrtStar};
use fixtureless::verify::verify;

const T: &str = include_str!("../../../examples/tasks/t-shape.toml");

fn region(x: [f64; 2], z: [f64; 2], theta: [f64; 2]) -> String {
    T.replace(
        "goal = [25, 17.5, 0]",
        &format!(
            "goal_region = {{ x = [{}, {}], z = [{}, {}], theta = [{}, {}] }}",
            x[0], x[1], z[0], z[1], theta[0], theta[1]
        ),
    )
}

fn load(text: &str) -> Result<LoadedTask, fixtureless::error::Error> {
    LoadedTask::from_toml_str(text, "t-region.toml")
}

fn solve(t: &LoadedTask) -> PlannerOutcome {
    let out = TrrtStar::new(t.task.clone(), t.settings.clone())
        .unwrap()
        .solve();
    assert!(out.status.is_solved(), "{:?}", out.status);
    let report = verify(&t.task, &out.plan);
    assert!(report.ok(), "{:?}", report.faults);
    out
}

#[test]
fn a_plan_may_end_anywhere_in_the_region() {
    let t = load(&region([20.0, 30.0], [15.0, 20.0], [-10.0, 10.0])).unwrap();
    let out = solve(&t);
    let end = out.plan.steps.last().unwrap().to;
    assert!(t.task.goal_region().reached(end));
    // Not at the centre: the region is what counts, everywhere.
    let file = PlanFile::from_outcome(&t.task, 1, &out);
    assert!(file.verify(&t.task).ok());
    execute(
        &fixtureless::verify::verified(&t.task, out.plan.clone()).unwrap(),
        &ExecuteSettings::default(),
    )
    .unwrap();
    // The same plan misses the point goal at the region's centre.
    let point = t.task.with_goal(t.task.goal);
    assert!(!verify(&point, &out.plan).ok());
}

#[test]
fn a_region_that_one_pusher_reaches_needs_no_switch() {
    // The T's goal needs bar-left, then stem-bottom (bound 1); a region
    // that also holds poses bar-left alone reaches (pushing the bar along
    // x) needs no switch, and the planner finds it.
    let point = load(T).unwrap();
    assert_eq!(solve(&point).plan.pusher_switches(), 1);
    let t = load(&region([20.0, 30.0], [-2.0, 20.0], [-10.0, 10.0])).unwrap();
    let out = solve(&t);
    assert_eq!(out.plan.pusher_switches(), 0);
    assert_eq!(out.switch_lower_bound, 0);
}

#[test]
fn the_switch_bound_still_holds_for_a_region() {
    // A region around the T's goal too small for one pusher: the bound is
    // still proven (1), and the plan file's check of it passes.
    let t = load(&region([24.0, 26.0], [16.5, 18.5], [-2.0, 2.0])).unwrap();
    let out = solve(&t);
    assert_eq!(out.switch_lower_bound, 1);
    assert!(out.plan.pusher_switches() >= 1);
    assert!(PlanFile::from_outcome(&t.task, 1, &out)
        .verify(&t.task)
        .ok());
}

#[test]
fn the_pose_planned_towards_is_one_where_the_pad_fits() {
    // The region's centre puts the pad off the T (x = 40: the pad at -40,
    // beyond the stem); its pose nearest the centre where the pad fits is
    // planned towards instead.
    let t = load(&region([25.0, 55.0], [15.0, 20.0], [0.0, 0.0])).unwrap();
    assert!(!t.task.pad_fit(t.task.goal_box.unwrap().centre()).fits());
    assert!(t.task.pad_fit(t.task.goal).fits());
    assert!(t.task.goal_region().reached(t.task.goal));
    solve(&t);
}

#[test]
fn bad_regions_are_errors_naming_the_field() {
    let cases = [
        (
            region([30.0, 20.0], [15.0, 20.0], [0.0, 0.0]),
            "task.goal_region.x",
            "minimum is above",
        ),
        (
            region([20.0, 30.0], [15.0, 20.0], [-300.0, 100.0]),
            "task.goal_region.theta",
            "at most 360",
        ),
        (
            region([200.0, 300.0], [150.0, 200.0], [0.0, 0.0]),
            "task.goal_region",
            "at no pose of the region",
        ),
        (
            T.replace(
                "goal = [25, 17.5, 0]",
                "goal = [25, 17.5, 0]\ngoal_region = { x = [0, 1], z = [0, 1], theta = [0, 1] }",
            ),
            "task.goal_region",
            "give one",
        ),
        (
            T.replace("goal = [25, 17.5, 0]", ""),
            "task.goal",
            "is missing",
        ),
        (
            T.replace(
                "goal = [25, 17.5, 0]",
                "goal_region = { x = [0, 1], z = [0, 1], angle = [0, 1] }",
            ),
            "", // a parse error: its message names the key
            "unknown field `angle`",
        ),
    ];
    for (text, field, says) in cases {
        let e = load(&text).unwrap_err();
        let shown = e.to_string();
        assert!(e.field().starts_with(field), "{field}: {shown}");
        assert!(shown.contains(says), "{says}: {shown}");
    }
}

#[test]
fn an_atlas_of_regions_plans_each_cell_to_its_own_box() {
    use fixtureless::atlas::{atlas, AtlasOptions, Axis, CellStatus, Grid};
    let t = LoadedTask::from_toml_str(T, "t-shape.toml").unwrap();
    let task = std::sync::Arc::new(t.task.clone());
    let grid = Grid {
        x: Axis::new(-30.0, 30.0, 5, "x").unwrap(),
        z: Axis::new(-20.0, 20.0, 5, "z").unwrap(),
        theta: Axis::new(0.0, 0.0, 1, "theta").unwrap(),
    };
    let run = |regions| {
        let options = AtlasOptions {
            threads: Some(1),
            regions,
            ..AtlasOptions::default()
        };
        atlas(&task, &t.settings, &grid, 1, &options, &|_| {}).unwrap()
    };
    let (points, regions) = (run(false), run(true));
    let solved = |a: &fixtureless::atlas::Atlas| {
        a.cells
            .iter()
            .filter(|c| c.status == CellStatus::Solved)
            .count()
    };
    // Goals where the pad does not fit have cells where it does.
    assert!(solved(&regions) > solved(&points));
    for c in &regions.cells {
        let b = c.region.expect("every cell has its region");
        // The cells tile the grid: half a step each side, clipped.
        assert!(b.x[0] <= c.goal[0] && c.goal[0] <= b.x[1]);
        assert!(b.x[1] - b.x[0] <= 15.0 + 1e-12 && b.z[1] - b.z[0] <= 10.0 + 1e-12);
        assert_eq!(b.theta, [0.0, 0.0]);
        if c.status != CellStatus::Solved {
            continue;
        }
        let out = c.outcome.as_ref().unwrap();
        let cell_task = task.with_goal_region(b).unwrap();
        let report = verify(&cell_task, &out.plan);
        assert!(report.ok(), "{:?}: {:?}", c.goal, report.faults);
        if let Some(last) = out.plan.steps.last() {
            assert!(cell_task.goal_region().reached(last.to));
        }
    }
}
