//! Every invalid task gets a non-zero exit and one message naming the file,
//! the field and the problem — never a panic.

use std::path::PathBuf;
use std::process::{Command, Output};

const BASE: &str = r#"
name = "base"
[object]
polygon = [[-50,-12.5],[50,-12.5],[50,12.5],[-50,12.5]]
mass = 0.2
[fingers]
radius = 8.0
friction = 0.8
grasp_force = 15.0
[[pusher]]
name = "left"
a = [-50, 12.5]
b = [-50, -12.5]
friction = 0.2
[[pusher]]
name = "tip"
point = [0, -12.5]
normal = [0, 1]
friction = 0.5
[task]
start = [0, 0, 0]
goal = [20, 0, 0]
"#;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fixtureless"))
}

fn write_task(dir: &tempfile::TempDir, text: &str) -> PathBuf {
    let path = dir.path().join("task.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn check(text: &str) -> Output {
    let dir = tempfile::tempdir().unwrap();
    let path = write_task(&dir, text);
    bin().arg("check").arg(&path).output().unwrap()
}

/// Runs `check` on `text` and asserts a clean failure whose message names the
/// file and contains every fragment.
fn rejects(text: &str, fragments: &[&str]) {
    let out = check(text);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "accepted:\n{text}");
    assert_eq!(out.status.code(), Some(1), "stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "panic: {stderr}");
    assert!(stderr.contains("task.toml"), "no file name in: {stderr}");
    for f in fragments {
        assert!(stderr.contains(f), "missing '{f}' in: {stderr}");
    }
    assert!(
        out.stdout.is_empty(),
        "printed a report for an invalid task"
    );
}

fn replace(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from}");
    BASE.replacen(from, to, 1)
}

const POLY: &str = "polygon = [[-50,-12.5],[50,-12.5],[50,12.5],[-50,12.5]]";

#[test]
fn base_task_is_valid() {
    let out = check(BASE);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("left") && stdout.contains("gravity-balanced"));
}

#[test]
fn fewer_than_three_vertices() {
    rejects(
        &replace(POLY, "polygon = [[0,0],[1,0]]"),
        &["object.polygon", "at least 3 vertices"],
    );
}

#[test]
fn zero_area() {
    rejects(
        &replace(POLY, "polygon = [[0,0],[10,0],[20,0]]"),
        &["object.polygon", "zero area"],
    );
}

#[test]
fn self_intersecting() {
    rejects(
        &replace(
            POLY,
            "polygon = [[-50,-12.5],[50,12.5],[50,-12.5],[-50,12.5]]",
        ),
        &["object.polygon", "self-intersecting"],
    );
}

#[test]
fn clockwise() {
    rejects(
        &replace(
            POLY,
            "polygon = [[-50,12.5],[50,12.5],[50,-12.5],[-50,-12.5]]",
        ),
        &["object.polygon", "clockwise"],
    );
}

#[test]
fn non_finite_numbers() {
    rejects(
        &replace("mass = 0.2", "mass = nan"),
        &["object.mass", "finite"],
    );
    rejects(
        &replace(
            POLY,
            "polygon = [[-50,-12.5],[inf,-12.5],[50,12.5],[-50,12.5]]",
        ),
        &["object.polygon[1]", "finite"],
    );
    rejects(
        &replace("goal = [20, 0, 0]", "goal = [20, 0, nan]"),
        &["task.goal", "finite"],
    );
}

#[test]
fn radius_not_positive() {
    rejects(
        &replace("radius = 8.0", "radius = 0.0"),
        &["fingers.radius", "> 0"],
    );
    rejects(
        &replace("radius = 8.0", "radius = -3"),
        &["fingers.radius", "> 0"],
    );
}

#[test]
fn negative_friction() {
    rejects(
        &replace("friction = 0.2", "friction = -0.2"),
        &["pusher[0] \"left\".friction", "negative"],
    );
    rejects(
        &replace("friction = 0.8", "friction = -0.8"),
        &["fingers.friction", "negative"],
    );
}

#[test]
fn pusher_off_the_boundary() {
    rejects(
        &replace("a = [-50, 12.5]", "a = [-45, 0]"),
        &["pusher[0] \"left\".a", "not on the object's boundary"],
    );
    rejects(
        &replace("point = [0, -12.5]", "point = [0, -10]"),
        &["pusher[1] \"tip\".point", "not on the object's boundary"],
    );
}

#[test]
fn pusher_normal_points_out() {
    // A line pusher listed against the polygon's order.
    rejects(
        &replace(
            "a = [-50, 12.5]\nb = [-50, -12.5]",
            "a = [-50, -12.5]\nb = [-50, 12.5]",
        ),
        &[
            "pusher[0] \"left\"",
            "points out of the object",
            "swap a and b",
        ],
    );
    rejects(
        &replace("normal = [0, 1]", "normal = [0, -1]"),
        &["pusher[1] \"tip\".normal", "points out of the object"],
    );
}

#[test]
fn duplicate_pusher_names() {
    rejects(
        &replace("name = \"tip\"", "name = \"left\""),
        &["pusher[1].name", "duplicate pusher name \"left\""],
    );
}

#[test]
fn pad_does_not_fit_at_start_or_goal() {
    rejects(
        &replace("start = [0, 0, 0]", "start = [0, 6, 0]"),
        &["task.start", "does not fit inside the object"],
    );
    rejects(
        &replace("goal = [20, 0, 0]", "goal = [45, 0, 0]"),
        &["task.goal", "does not fit inside the object"],
    );
}

#[test]
fn unknown_field_and_bad_toml() {
    rejects(
        &replace("radius = 8.0", "radius = 8.0\nradios = 3"),
        &["unknown field `radios`"],
    );
    rejects("name = \"x\"\n[object\n", &["TOML parse error"]);
    rejects(&replace("radius = 8.0", "radius = \"eight\""), &["radius"]);
}

#[test]
fn missing_file_is_an_error_not_a_panic() {
    let out = bin().args(["check", "no/such/task.toml"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("no/such/task.toml") && stderr.contains("cannot read"));
}

#[test]
fn malformed_at() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_task(&dir, BASE);
    for bad in ["1,2", "a,b,c", "1,2,3,4", "1;2;3", "1,2,inf", ""] {
        let out = bin()
            .arg("cone")
            .arg(&path)
            .arg(format!("--at={bad}"))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "accepted --at={bad}");
        assert!(stderr.contains("--at"), "{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
}

#[test]
fn line_pusher_across_two_edges() {
    rejects(
        &replace(
            "a = [-50, 12.5]\nb = [-50, -12.5]",
            "a = [-50, 12.5]\nb = [0, -12.5]",
        ),
        &["pusher[0] \"left\"", "leaves the boundary"],
    );
}

#[test]
fn pusher_without_geometry() {
    rejects(
        &replace("point = [0, -12.5]\n", ""),
        &["pusher[1] \"tip\"", "either a and b"],
    );
}
