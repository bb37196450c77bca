//! A workcell, not a ledge (issue 22): several `[[feature]]` tables, every
//! face a pusher on each feature (`face@feature`), planning, verifying and
//! executing across them.

use fixtureless::execute::{execute, ExecuteSettings, Phase};
use fixtureless::io::{LoadedTask, MotionFile, PlanFile};
use fixtureless::model::not_provided;
use fixtureless::planner::{PlannerStatus, TrrtStar};
use fixtureless::verify::verified;

const SQUARE: &str = r#"
name = "square"
[object]
polygon = [[-20, -20], [20, -20], [20, 20], [-20, 20]]
mass = 0.1
thickness = 20
[fingers]
radius = 5
friction = 0.8
grasp_force = 15
[[pusher]]
name = "bottom"
a = [-20, -20]
b = [20, -20]
[[pusher]]
name = "left"
a = [-20, 20]
b = [-20, -20]
friction = 0.3
FEATURES
[task]
start = [0, 0, 0]
goal = [5, 5, 0]
"#;

const TWO: &str = r#"
[[feature]]
name = "table-edge"
position = [0, 0]
width = 80
friction = 0.5
[[feature]]
name = "fin"
position = [150, 0]
width = 6
height = 40
depth = 10
friction = [0.7, 0.9]
"#;

fn square(features: &str) -> Result<LoadedTask, fixtureless::Error> {
    LoadedTask::from_toml_str(&SQUARE.replace("FEATURES", features), "square.toml")
}

fn workcell() -> LoadedTask {
    let text = include_str!("../tasks/workcell/l-bracket-edge-block.toml");
    LoadedTask::from_toml_str(text, "l-bracket-edge-block.toml").unwrap()
}

#[test]
fn every_face_is_a_pusher_on_every_feature_with_the_features_friction() {
    let t = square(TWO).unwrap().task;
    let names: Vec<&str> = t.pushers.iter().map(|p| p.name()).collect();
    assert_eq!(
        names,
        [
            "bottom@table-edge",
            "left@table-edge",
            "bottom@fin",
            "left@fin"
        ]
    );
    let on: Vec<usize> = t.pushers.iter().map(|p| p.feature()).collect();
    assert_eq!(on, [0, 0, 1, 1]);
    // The feature's friction unless the pusher sets its own.
    assert_eq!(t.pushers[0].friction(), 0.5);
    assert_eq!(t.pushers[1].friction(), 0.3);
    assert_eq!(t.pushers[2].friction_range(), Some([0.7, 0.9]));
    assert_eq!(t.pushers[3].friction(), 0.3);
    // On the 6 mm fin each face rests on the 6 mm under the centre of mass.
    assert_eq!(t.pushers[2].contacts(), vec![[-3.0, -20.0], [3.0, -20.0]]);
    // One floor: the fin's height puts it at z = −40, and the table edge
    // stands on it.
    assert_eq!(t.floor(), Some(-40.0));
    assert_eq!(t.features[0].height, Some(40.0));
}

#[test]
fn a_pusher_may_name_its_one_feature() {
    let text = SQUARE
        .replace("FEATURES", TWO)
        .replace("friction = 0.3\n", "friction = 0.3\nfeature = \"fin\"\n");
    let t = LoadedTask::from_toml_str(&text, "square.toml")
        .unwrap()
        .task;
    let names: Vec<&str> = t.pushers.iter().map(|p| p.name()).collect();
    assert_eq!(names, ["bottom@table-edge", "bottom@fin", "left@fin"]);
}

#[test]
fn one_feature_table_reads_as_before() {
    let t = square("[feature]\nwidth = 70\nfriction = 0.5")
        .unwrap()
        .task;
    let names: Vec<&str> = t.pushers.iter().map(|p| p.name()).collect();
    assert_eq!(names, ["bottom", "left"]);
    assert_eq!(t.features.len(), 1);
    assert_eq!(t.features[0].name, None);
}

#[test]
fn bad_features_are_refused_naming_the_field() {
    let err = |features: &str| square(features).unwrap_err().to_string();
    let e = err("[[feature]]\nwidth = 80\nfriction = 0.5");
    assert!(
        e.contains("feature[0].name") && e.contains("is missing"),
        "{e}"
    );
    let e =
        err("[[feature]]\nname = \"a\"\nfriction = 0.5\n[[feature]]\nname = \"a\"\nfriction = 0.5");
    assert!(
        e.contains("feature[1].name") && e.contains("duplicate"),
        "{e}"
    );
    let e = err("[[feature]]\nname = \"a@b\"\nfriction = 0.5");
    assert!(e.contains("feature[0].name") && e.contains("@"), "{e}");
    let e = err("[[feature]]\nname = \"a\"\nheight = 40\nfriction = 0.5\n[[feature]]\nname = \"b\"\nposition = [100, 10]\nheight = 40\nfriction = 0.5");
    assert!(
        e.contains("feature[1].height") && e.contains("one floor"),
        "{e}"
    );
    let e = err("[[feature]]\nname = \"a\"\nheight = 40\nfriction = 0.5\n[[feature]]\nname = \"b\"\nposition = [100, -50]\nfriction = 0.5");
    assert!(
        e.contains("feature[1].position") && e.contains("floor"),
        "{e}"
    );
    let e = err("[[feature]]\nname = \"a\"\nfriction = 0.5\nwidht = 3");
    assert!(e.contains("widht"), "{e}");
    // A kind this version does not know; the one it knows reads.
    let e = err("[[feature]]\nname = \"a\"\nkind = \"rod\"\nfriction = 0.5");
    assert!(
        e.contains("feature[0].kind") && e.contains("\"rod\"") && e.contains("ledge"),
        "{e}"
    );
    let one = square("[feature]\nkind = \"ledge\"\nfriction = 0.5").unwrap();
    assert_eq!(
        one.task.features[0].kind,
        fixtureless::model::FeatureKind::Ledge
    );
    // A pusher naming a feature the task does not have, or naming one in a
    // task of one [feature] table.
    let text = SQUARE
        .replace("FEATURES", TWO)
        .replace("friction = 0.3\n", "friction = 0.3\nfeature = \"rod\"\n");
    let e = LoadedTask::from_toml_str(&text, "square.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("pusher[1].feature") && e.contains("\"table-edge\", \"fin\""),
        "{e}"
    );
    let text = SQUARE
        .replace("FEATURES", "[feature]\nfriction = 0.5")
        .replace("friction = 0.3\n", "friction = 0.3\nfeature = \"fin\"\n");
    let e = LoadedTask::from_toml_str(&text, "square.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("pusher[1].feature") && e.contains("one [feature]"),
        "{e}"
    );
}

#[test]
fn a_face_whose_object_would_run_into_another_feature_is_not_provided() {
    // A tall block right beside the table edge: with the square on the
    // edge, it stands where the square is.
    let t = square(
        "[[feature]]\nname = \"edge\"\nposition = [0, 0]\nwidth = 40\nfriction = 0.5\n[[feature]]\nname = \"wall\"\nposition = [22, 30]\nwidth = 10\nfriction = 0.5",
    )
    .unwrap()
    .task;
    let why = not_provided(&t, 0).unwrap();
    assert!(
        why.contains("run") && why.contains("into feature \"wall\""),
        "{why}"
    );
    // Moved away, it is out of the way.
    let t = square(
        "[[feature]]\nname = \"edge\"\nposition = [0, 0]\nwidth = 40\nfriction = 0.5\n[[feature]]\nname = \"wall\"\nposition = [45, 30]\nwidth = 10\nfriction = 0.5",
    )
    .unwrap()
    .task;
    assert_eq!(not_provided(&t, 0), None);
}

#[test]
fn an_inner_face_longer_than_the_block_rests_its_side_clearance_off_the_inner_corner() {
    // Face 3, (16, 16) → (16, 60), on the 40 mm block: centred under the
    // centre of mass its stretch would start at the inner corner, the
    // other arm flush against the block's side (in MuJoCo it landed that
    // arm on the block's corner: sim/tests/test_workcell.py).
    let cell = workcell();
    let t = &cell.task;
    let j = |name: &str| t.pushers.iter().position(|p| p.name() == name).unwrap();
    assert_eq!(
        t.pushers[j("face-3@block")].contacts(),
        vec![[16.0, 17.0], [16.0, 57.0]]
    );
    assert_eq!(
        t.pushers[j("face-2@block")].contacts(),
        vec![[57.0, 16.0], [17.0, 16.0]]
    );
    assert_eq!(not_provided(t, j("face-3@block")), None);
    // No clearance asked for: flush, as before.
    let text = include_str!("../tasks/workcell/l-bracket-edge-block.toml");
    let flush = text.replace("height = 60\n", "height = 60\nside_clearance = 0\n");
    let t0 = LoadedTask::from_toml_str(&flush, "l.toml").unwrap().task;
    assert_eq!(
        t0.pushers[j("face-3@block")].contacts(),
        vec![[16.0, 16.0], [16.0, 56.0]]
    );
    // More than the face leaves room for (4 mm): not provided, and `check`
    // says why.
    let wide = text.replace("height = 60\n", "height = 60\nside_clearance = 5\n");
    let t5 = LoadedTask::from_toml_str(&wide, "l.toml").unwrap().task;
    let why = not_provided(&t5, j("face-3@block")).unwrap();
    assert!(
        why.contains("0.000 mm beside feature \"block\"'s side") && why.contains("side_clearance"),
        "{why}"
    );
    // A bad clearance names its field.
    for bad in ["-1", "nan", "inf"] {
        let text = text.replace(
            "height = 60\n",
            &format!("height = 60\nside_clearance = {bad}\n"),
        );
        let e = LoadedTask::from_toml_str(&text, "l.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("feature[1].side_clearance"), "{bad}: {e}");
    }
}

#[test]
fn the_l_bracket_needs_a_second_feature_and_plans_verifies_and_executes_with_it() {
    // The edge alone: the faces inside the corner cannot rest on it.
    let alone = LoadedTask::from_toml_str(
        include_str!("../tasks/hard/l-bracket.toml"),
        "l-bracket.toml",
    )
    .unwrap();
    let out = TrrtStar::new(alone.task, alone.settings).unwrap().solve();
    assert_eq!(out.status, PlannerStatus::GoalUnreachable);

    let cell = workcell();
    let task = &cell.task;
    for seed in 1..=2 {
        let mut settings = cell.settings.clone();
        settings.seed = seed;
        let out = TrrtStar::new(task.clone(), settings).unwrap().solve();
        assert!(out.plan.solved, "seed {seed}: {:?}", out.status);
        let used: std::collections::BTreeSet<usize> = out
            .plan
            .steps
            .iter()
            .map(|s| task.pushers[s.pusher].feature())
            .collect();
        assert_eq!(used.len(), 2, "seed {seed}: both features are needed");
        let file = PlanFile::from_outcome(task, seed, &out);
        assert!(file.verify(task).ok(), "{:?}", file.verify(task).faults);
        let v = verified(task, out.plan.clone()).unwrap();
        let m = execute(&v, &ExecuteSettings::default()).unwrap();
        // During every turn the object is clear of the highest feature.
        let top = task.highest_top();
        for w in m.waypoints.iter().filter(|w| w.phase == Phase::Turn) {
            for p in task.object.polygon.vertices() {
                assert!(w.object.transform_point(*p)[1] > top + 9.9, "{:?}", w);
            }
        }
        // The motion names the feature of every push.
        let mf = MotionFile::new(task, &m);
        assert_eq!(mf.features.len(), 2);
        assert!(mf.feature.is_none());
        for (w, r) in m.waypoints.iter().zip(&mf.waypoints) {
            let name = task.feature_of(&task.pushers[w.pusher]).name.clone();
            assert_eq!(Some(r.feature.clone()), name);
        }
    }
}

#[test]
fn the_plan_figure_names_every_other_feature_in_every_panel() {
    let cell = workcell();
    let task = &cell.task;
    let out = TrrtStar::new(task.clone(), cell.settings.clone())
        .unwrap()
        .solve();
    assert!(out.plan.solved);
    let svg = fixtureless::render::plan_svg(task, &out.plan).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let panels: Vec<_> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("panel"))
        .collect();
    assert_eq!(panels.len(), out.plan.segments().len());
    for panel in &panels {
        let pusher = panel.attribute("data-pusher").unwrap();
        let own = pusher.split('@').nth(1).unwrap();
        // The other feature is drawn (cut to the panel) ...
        let drawn: Vec<&str> = panel
            .descendants()
            .filter(|n| n.attribute("class") == Some("other-feature"))
            .filter_map(|n| n.attribute("data-feature"))
            .collect();
        let other = if own == "block" {
            "table-edge"
        } else {
            "block"
        };
        assert_eq!(drawn, vec![other], "{pusher}");
        // ... and, 150 mm away, named at the panel's edge toward it.
        let named = panel
            .descendants()
            .filter(|n| n.attribute("class") == Some("other-feature-label"))
            .filter_map(|n| n.text())
            .any(|t| t.contains(other));
        assert!(named, "{pusher}");
    }
    // A task of one feature draws none.
    let one =
        LoadedTask::from_toml_str(include_str!("../tasks/t-shape.toml"), "t-shape.toml").unwrap();
    let out = TrrtStar::new(one.task.clone(), one.settings)
        .unwrap()
        .solve();
    let svg = fixtureless::render::plan_svg(&one.task, &out.plan).unwrap();
    assert!(!svg.contains("other-feature"));
}

#[test]
fn a_plan_naming_a_face_on_another_feature_does_not_verify() {
    let cell = workcell();
    let task = &cell.task;
    let out = TrrtStar::new(task.clone(), cell.settings.clone())
        .unwrap()
        .solve();
    let mut file = PlanFile::from_outcome(task, 1, &out);
    let i = file
        .steps
        .iter()
        .position(|s| s.pusher == "face-3@block" || s.pusher == "face-2@block")
        .unwrap();
    // The same face inside the corner on the table edge: the other arm
    // cuts into it.
    file.steps[i].pusher = file.steps[i].pusher.replace("@block", "@table-edge");
    let report = file.verify(task);
    assert!(
        report
            .faults
            .iter()
            .any(|f| f.contains("cannot rest on the feature")),
        "{:?}",
        report.faults
    );
}

/// Regression: T-RRT*'s unit steps under robust cones checked the cone and
/// the pad but not the fingers, so with a floor (a feature's height) or a
/// feature the fingers cannot pass beside, `plan` called solved plans whose
/// fingers reached below the floor (an I-section on the issue's cell of a
/// table edge and a fin: 30 faults from `verify`).
#[test]
fn every_solved_plan_in_a_cell_with_a_floor_keeps_the_fingers_above_it() {
    use fixtureless::examples::{family_task, Family};
    let cell = "[[feature]]\nname = \"table-edge\"\nposition = [0, 0]\nwidth = 80\nfriction = 0.5\n[[feature]]\nname = \"fin\"\nposition = [150, 0]\nwidth = 6\nheight = 40\ndepth = 40\nfriction = [0.7, 0.9]\n";
    let mut solved = 0;
    for family in [Family::ISection, Family::USection, Family::ZSection] {
        for index in 0..3 {
            let Some(text) = family_task(2, index, Some(family)) else {
                continue;
            };
            let text = text.replace("[task]", &format!("{cell}\n[task]"));
            let loaded = LoadedTask::from_toml_str(&text, "family.toml").unwrap();
            let out = TrrtStar::new(loaded.task.clone(), loaded.settings)
                .unwrap()
                .solve();
            if !out.plan.solved {
                continue;
            }
            solved += 1;
            let file = PlanFile::from_outcome(&loaded.task, 1, &out);
            let report = file.verify(&loaded.task);
            assert!(report.ok(), "{}: {:?}", loaded.task.name, report.faults);
        }
    }
    assert!(solved >= 4, "{solved} solved");
}
