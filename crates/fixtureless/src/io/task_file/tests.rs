//! Tests of task-file validation.

use super::*;

const SPLIT_FACE: &str = r#"
name = "split-face"
[object]
polygon = [[-50,-12.5],[0,-12.5],[50,-12.5],[50,12.5],[-50,12.5]]
[fingers]
radius = 8.0
[[pusher]]
name = "bottom"
a = [-50, -12.5]
b = [50, -12.5]
friction = 0.2
[task]
start = [0, 0, 0]
goal = [0, 3, 0]
"#;

#[test]
fn line_pusher_may_span_collinear_edges() {
    let t = task_from_toml(SPLIT_FACE, "split.toml").unwrap();
    assert_eq!(t.pushers[0].normal(), [0.0, 1.0]);
}

#[test]
fn line_pusher_must_stay_on_the_boundary() {
    let text = SPLIT_FACE.replace("b = [50, -12.5]", "b = [50, 12.5]");
    let e = task_from_toml(&text, "x.toml").unwrap_err();
    assert!(e.problem().contains("leaves the boundary"), "{e}");
    let text = SPLIT_FACE.replace(
        "a = [-50, -12.5]\nb = [50, -12.5]",
        "a = [50, -12.5]\nb = [-50, -12.5]",
    );
    let e = task_from_toml(&text, "x.toml").unwrap_err();
    assert!(e.problem().contains("swap a and b"), "{e}");
}

#[test]
fn default_centre_of_mass_and_length_follow_the_polygon() {
    let t = task_from_toml(SPLIT_FACE, "split.toml").unwrap();
    assert!(!t.object.center_of_mass_given && !t.object.characteristic_length_given);
    let k = ((100.0f64.powi(2) + 25.0f64.powi(2)) / 12.0).sqrt();
    assert!((t.object.characteristic_length - k).abs() < 1e-9);
    let loaded = LoadedTask::from_toml_str(SPLIT_FACE, "split.toml").unwrap();
    assert_eq!(loaded.settings, PlannerSettings::default());
}
