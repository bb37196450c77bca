//! `plan` prints the robot time of its plan: the duration of the motion
//! `execute` makes of it with its default speeds (issue 20, item 5).

mod common;

use common::run;

#[test]
fn plan_prints_the_duration_execute_gives_the_plan() {
    let dir = tempfile::tempdir().unwrap();
    let task = "examples/tasks/t-shape.toml";
    let plan = dir.path().join("plan.json");
    let motion = dir.path().join("motion.json");
    let o = run(&["plan", task, "-o", plan.to_str().unwrap()]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    let line = text
        .lines()
        .find(|l| l.starts_with("robot time "))
        .unwrap_or_else(|| panic!("{text}"));
    let printed: f64 = line["robot time ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let o = run(&[
        "execute",
        task,
        plan.to_str().unwrap(),
        "-o",
        motion.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&motion).unwrap()).unwrap();
    let end = m["waypoints"].as_array().unwrap().last().unwrap()["t"]
        .as_f64()
        .unwrap();
    assert!(
        (printed - end).abs() <= 0.05 + 1e-9,
        "{printed} s printed, {end} s executed"
    );
    // An unsolved plan has no robot time.
    let o = run(&["plan", task, "--max-iterations", "3"]);
    assert!(!String::from_utf8_lossy(&o.stdout).contains("robot time"));
}
