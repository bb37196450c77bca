//! The cone margin (docs/design.md §4, "margin"): the planner holds every
//! pusher to `(1 − m)` of its friction, the plan file records the margin
//! and `verify` checks the claim, `sweep` measures what each push keeps,
//! and `cone_margin = 0` still plans on the cones' boundary.

use fixtureless::examples::{family_task, EXAMPLES};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::{PlannerSettings, TrrtStar};
use fixtureless::sweep::{sweep, SweepGrid};
use fixtureless::verify::kept_margin;

const T: &str = include_str!("../../../examples/tasks/t-shape.toml");

fn loaded(text: &str) -> LoadedTask {
    LoadedTask::from_toml_str(text, "task.toml").unwrap()
}

/// A plan held to `margin`, trying `preferred` first.
fn plan_preferring(loaded: &LoadedTask, margin: f64, preferred: f64) -> PlanFile {
    let s = PlannerSettings {
        cone_margin: margin,
        preferred_cone_margin: preferred,
        time_limit: 600.0,
        ..loaded.settings.clone()
    };
    let out = TrrtStar::new(loaded.task.clone(), s).unwrap().solve();
    let mut file = PlanFile::from_outcome(&loaded.task, 1, &out);
    file.stats.plan_time_s = 0.0;
    file
}

/// A plan held to `margin` only.
fn plan(loaded: &LoadedTask, margin: f64) -> PlanFile {
    plan_preferring(loaded, margin, 0.0)
}

#[test]
fn default_plans_record_and_keep_a_margin() {
    let d = PlannerSettings::default();
    assert!(d.cone_margin > 0.0, "the default plans keep a margin");
    assert!(d.preferred_cone_margin > d.cone_margin);
    let mut tasks = vec![loaded(T)];
    // Parts nobody tuned for: a nut, a plate, a gear, a U section.
    for index in [0, 1, 2, 6] {
        tasks.push(loaded(&family_task(2, index, None).unwrap()));
    }
    for t in &tasks {
        let file = plan_preferring(t, d.cone_margin, d.preferred_cone_margin);
        assert!(file.solved, "{}", t.task.name);
        let claim = file.cone_margin.unwrap();
        // The minimum, or one of the preferred margins tried (halving).
        let tried = (0..8).map(|k| d.preferred_cone_margin * 0.5f64.powi(k));
        assert!(
            claim == d.cone_margin || tried.clone().any(|m| m == claim),
            "{}: {claim}",
            t.task.name
        );
        let report = file.verify(&t.task);
        assert!(report.ok(), "{}: {:?}", t.task.name, report.faults);
        let resolved = file.resolve(&t.task, "p.json").unwrap();
        let kept = kept_margin(&t.task, &resolved).unwrap();
        assert!(kept >= claim - 2e-4, "{}: keeps {kept}", t.task.name);
    }
}

#[test]
fn the_preferred_margin_never_costs_a_switch() {
    // It is kept only for a plan with the proven fewest switches; where it
    // finds none, the plan is the one held to the minimum margin, push for
    // push (its attempt draws from its own generator).
    let d = PlannerSettings::default();
    let mut kept = 0;
    for index in 0..16 {
        let t = loaded(&family_task(2, index, None).unwrap());
        let with = plan_preferring(&t, d.cone_margin, d.preferred_cone_margin);
        let without = plan(&t, d.cone_margin);
        if !without.solved {
            continue; // e.g. a Z section flange to flange (issue 20)
        }
        assert!(
            with.pusher_switches <= without.pusher_switches,
            "{}",
            t.task.name
        );
        if with.cone_margin > Some(d.cone_margin) {
            kept += 1;
            assert_eq!(Some(with.pusher_switches), with.switch_lower_bound);
        } else {
            assert_eq!(with.steps, without.steps, "{}", t.task.name);
        }
    }
    assert!(kept > 0 && kept < 16, "kept on {kept} of 16 parts");
}

#[test]
fn the_t_with_a_friction_interval_keeps_the_preferred_margin() {
    // The plan that held 12 of 12 in MuJoCo at the interval's low end
    // (docs/task-format.md, "MuJoCo evidence"): bar-left straight along the bar, then
    // stem-bottom along its normal.
    let t = loaded(&T.replace("friction = 0.5", "friction = [0.4, 0.6]"));
    let d = PlannerSettings::default();
    let file = plan_preferring(&t, d.cone_margin, d.preferred_cone_margin);
    let claim = file.cone_margin.unwrap();
    assert!(claim >= 0.2, "{claim}");
    assert_eq!(file.pusher_switches, 1);
    let pushers: Vec<&str> = file.steps.iter().map(|s| s.pusher.as_str()).collect();
    assert_eq!(pushers, ["bar-left", "stem-bottom"]);
    let resolved = file.resolve(&t.task, "p.json").unwrap();
    assert!(kept_margin(&t.task, &resolved).unwrap() >= claim - 2e-4);
}

#[test]
fn a_margin_plans_as_the_lower_friction_would() {
    // Held to m, a pusher of friction μ is one of friction (1 − m) μ: the
    // pushes are the same (only the recorded claim and the bound, proven
    // with the task's own friction, may differ).
    let with_margin = plan(&loaded(T), 0.2);
    let low = plan(&loaded(&T.replace("friction = 0.5", "friction = 0.4")), 0.0);
    assert_eq!(with_margin.steps, low.steps);
    assert_eq!(low.cone_margin, None, "margin 0 claims nothing");
}

#[test]
fn verify_rejects_a_margin_the_pushes_do_not_keep() {
    // The suite's slippery rectangle: its margin-0 plan ends a push on a
    // cone's edge. (The T with μ_p = [0.4, 0.6], whose margin-0 plan crept
    // in MuJoCo, docs/task-format.md, did too until the first pushes' ends
    // and middles were tried in turn: its margin-0 plan now keeps 0.5.)
    let (name, toml) = fixtureless::examples::HARD
        .iter()
        .find(|(name, _)| *name == "rectangle-low-friction")
        .expect("the suite's slippery rectangle");
    let t = LoadedTask::from_toml_str(toml, name).unwrap();
    let mut file = plan(&t, 0.0);
    let resolved = file.resolve(&t.task, "p.json").unwrap();
    let kept = kept_margin(&t.task, &resolved).unwrap();
    assert!(kept < 0.01, "margin 0 plans run on the boundary: {kept}");
    file.cone_margin = Some(0.3);
    let report = file.verify(&t.task);
    assert!(
        report
            .faults
            .iter()
            .any(|f| f.contains("claims cone_margin 0.3")),
        "{:?}",
        report.faults
    );
    file.cone_margin = Some(0.7);
    let report = file.verify(&t.task);
    assert!(
        report.faults.iter().any(|f| f.contains("[0, 0.5)")),
        "{:?}",
        report.faults
    );
}

#[test]
fn sweep_reports_the_margin_each_push_keeps() {
    let t = loaded(T);
    for margin in [0.0, 0.1, 0.3] {
        let file = plan(&t, margin);
        let resolved = file.resolve(&t.task, "p.json").unwrap();
        let grid = SweepGrid::around_task(&t.task).unwrap();
        let r = sweep(
            &fixtureless::verify::verified(&t.task, resolved.clone()).unwrap(),
            &grid,
        )
        .unwrap();
        let kept = r.cone_margin.unwrap();
        assert!(kept >= margin - 2e-4, "asked {margin}, kept {kept}");
        let per_step = r.steps.iter().map(|s| s.cone_margin.unwrap());
        assert_eq!(per_step.fold(f64::INFINITY, f64::min), kept);
    }
    // The square prism's one push by its left face, a pure translation
    // along the normal, keeps every margin asked (capped at 0.5).
    let sq = EXAMPLES[0].task().unwrap();
    let out = TrrtStar::new(sq.clone(), PlannerSettings::default())
        .unwrap()
        .solve();
    assert!(out.status.is_solved());
    assert!(kept_margin(&sq, &out.plan).unwrap() >= out.cone_margin);
}
