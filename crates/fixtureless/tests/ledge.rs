//! The ledge as the task describes it (issue 22, "the feature as a type"):
//! its own friction, taken by every pusher that sets none, and its height
//! above the floor, below which no push may put the object, a pad or a
//! finger.

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::LoadedTask;
use fixtureless::model::{not_provided, MotionFault, MotionValidator};
use fixtureless::planner::TrrtStar;
use fixtureless::se2::{Pose, Twist};
use fixtureless::verify::verified;

const T: &str = r#"
name = "t"
[object]
polygon = [[-35, -37.5], [-10, -37.5], [-10, -12.5], [12.5, -12.5],
           [12.5, 12.5], [-57.5, 12.5], [-57.5, -12.5], [-35, -12.5]]
mass = 0.062
thickness = 25
[fingers]
radius = 8.0
friction = 0.8
grasp_force = 15.0
[[pusher]]
name = "stem-bottom"
a = [-35, -37.5]
b = [-10, -37.5]
[[pusher]]
name = "bar-left"
a = [-57.5, 12.5]
b = [-57.5, -12.5]
friction = 0.5
[[pusher]]
name = "bar-under-left"
a = [-57.5, -12.5]
b = [-35, -12.5]
[task]
start = [0, 0, 0]
goal = [25, 17.5, 0]
"#;

fn load(feature: &str) -> Result<LoadedTask, fixtureless::Error> {
    LoadedTask::from_toml_str(
        &T.replace("[task]", &format!("{feature}\n[task]")),
        "t.toml",
    )
}

#[test]
fn pushers_without_a_friction_take_the_ledges_and_none_at_all_is_an_error() {
    let t = load("[feature]\nfriction = 0.4\nwidth = 70").unwrap().task;
    let mu: Vec<f64> = t.pushers.iter().map(|p| p.friction()).collect();
    assert_eq!(mu, [0.4, 0.5, 0.4]);
    // An interval is the ledge's too.
    let t = load("[feature]\nfriction = [0.3, 0.6]\nwidth = 70")
        .unwrap()
        .task;
    assert_eq!(t.pushers[0].friction_range(), Some([0.3, 0.6]));
    assert_eq!(t.pushers[1].friction_range(), None);
    // Neither: the pusher's field is named, and what to write.
    let e = load("").unwrap_err();
    assert_eq!(e.field(), "pusher[0] \"stem-bottom\".friction");
    assert!(e.problem().contains("[feature] friction"), "{e}");
    // A bad ledge friction is the ledge's fault.
    let e = load("[feature]\nfriction = -1").unwrap_err();
    assert_eq!(e.field(), "feature.friction", "{e}");
    // [auto_pushers] take it too.
    let auto = T.replace("[[pusher]]", "[[ignored]]");
    let auto = auto[..auto.find("[[ignored]]").unwrap()].to_string()
        + "[auto_pushers]\nedges = true\n[feature]\nfriction = 0.45\n[task]\nstart = [0, 0, 0]\ngoal = [25, 17.5, 0]\n";
    let t = LoadedTask::from_toml_str(&auto, "auto.toml").unwrap().task;
    assert!(t.pushers.iter().all(|p| p.friction() == 0.45));
}

/// The bar's underside (22.5 mm) on a ledge 2 mm narrower, its stretch
/// kept the side clearance (1 mm) off the stem: the stem hangs 25 mm
/// beside the ledge, so a ledge 20 mm tall puts it 5 mm below the floor.
#[test]
fn a_part_that_hangs_below_a_short_ledge_is_not_provided() {
    let short = load("[feature]\nfriction = 0.5\nwidth = 20.5\nheight = 20")
        .unwrap()
        .task;
    let why = not_provided(&short, 2).unwrap();
    assert!(
        why.contains("5.000 mm below the floor") && why.contains("20 mm tall"),
        "{why}"
    );
    assert_eq!(not_provided(&short, 1), None, "bar-left lies on the ledge");
    assert_eq!(
        short.pushers[2].contacts(),
        vec![[-56.5, -12.5], [-36.0, -12.5]]
    );
    let tall = load("[feature]\nfriction = 0.5\nwidth = 20.5\nheight = 30")
        .unwrap()
        .task;
    assert_eq!(not_provided(&tall, 2), None);
    // No height: no floor.
    let t = load("[feature]\nfriction = 0.5\nwidth = 20.5")
        .unwrap()
        .task;
    assert_eq!(not_provided(&t, 2), None);
    assert!(load("[feature]\nfriction = 0.5\nheight = -1").is_err());
}

/// Turned upside down in the grasp, the fingers point down past the
/// ledge's top: a ledge shorter than the fingers reach puts them below the
/// floor, which the validator refuses.
#[test]
fn fingers_reaching_below_the_floor_are_refused() {
    let t = load("[feature]\nfriction = 0.5\nwidth = 70\nheight = 10")
        .unwrap()
        .task;
    let v = MotionValidator::new(&t);
    let p = &t.pushers[0]; // the stem's bottom on the ledge
    let up = Pose::new(0.0, 0.0, 0.0);
    let down = Pose::new(0.0, 0.0, std::f64::consts::PI);
    let still = Twist::new(0.0, 0.0, 0.0);
    assert!(v.check_fingers(up, still, p).is_ok());
    match v.check_fingers(down, still, p) {
        Err(MotionFault::FingersBelowFloor { clearance, .. }) => assert!(clearance < 0.0),
        other => panic!("{other:?}"),
    }
    // Without a height the same grasp is fine: the floor is out of reach.
    let free = load("[feature]\nfriction = 0.5\nwidth = 70").unwrap().task;
    assert!(MotionValidator::new(&free)
        .check_fingers(down, still, p)
        .is_ok());
}

/// Plans `l`, verifies and executes the plan; the plan and the lowest
/// point any finger reaches in the motion (the pads and the fingers
/// reaching from them for the object's diameter, as the validator models
/// them), pushes, lifts, turns and descents alike.
fn plan_and_lowest_finger(l: &LoadedTask) -> (fixtureless::model::Plan, f64) {
    let out = TrrtStar::new(l.task.clone(), l.settings.clone())
        .unwrap()
        .solve();
    assert!(out.status.is_solved(), "{}", out.status);
    let v = verified(&l.task, out.plan.clone()).unwrap();
    let m = execute(&v, &ExecuteSettings::default()).unwrap();
    assert!(m.waypoints.len() > 2);
    let reach = l.task.object.polygon.diameter();
    let r = l.task.fingers.radius;
    let lowest = m
        .waypoints
        .iter()
        .map(|w| w.gripper.z.min(w.gripper.z + reach * w.gripper.theta.cos()) - r)
        .fold(f64::INFINITY, f64::min);
    (out.plan, lowest)
}

/// With a floor in reach the planner keeps every push above it, and the
/// plan verifies and executes with every finger above the floor.
#[test]
fn the_t_plans_above_a_floor_and_executes() {
    let l = load("[feature]\nfriction = 0.5\nheight = 30").unwrap();
    let floor = l.task.floor().unwrap();
    assert_eq!(floor, -30.0);
    let (plan, lowest) = plan_and_lowest_finger(&l);
    let val = MotionValidator::new(&l.task);
    for st in &plan.steps {
        assert!(val
            .check_fingers(st.from, st.twist, &l.task.pushers[st.pusher])
            .is_ok());
    }
    assert!(lowest >= floor - 1e-6, "{lowest}");
}

/// The 24-gon on a ledge 5 mm tall: its transfers turn the gripper with the
/// fingers pointing down, so they lift until the fingers clear the floor
/// too (with the floor left out of the transfers, a finger reached 64.5 mm
/// below it).
#[test]
fn transfers_lift_the_fingers_clear_of_the_floor() {
    let path = format!("{}/tasks/hard/polygon-24.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path)
        .unwrap()
        .replace("[task]", "[feature]\nheight = 5\n[task]");
    let l = LoadedTask::from_toml_str(&text, "p24.toml").unwrap();
    let floor = l.task.floor().unwrap();
    let (_, lowest) = plan_and_lowest_finger(&l);
    assert!(
        lowest >= floor - 1e-6,
        "a finger {} mm below the floor",
        floor - lowest
    );
}
