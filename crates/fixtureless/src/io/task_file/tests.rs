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

const TRAPEZOID: &str = r#"
name = "trapezoid"
[object]
polygon = [[-40,-15],[0,-15],[40,-15],[25,15],[-25,15]]
[fingers]
radius = 6.0
[auto_pushers]
edges = true
vertices = true
friction = 0.5
[[pusher]]
name = "my-top"
a = [25, 15]
b = [-25, 15]
friction = 0.3
[task]
start = [0, 0, 0]
goal = [5, 0, 0]
"#;

#[test]
fn auto_pushers_cover_every_face_and_convex_vertex_with_stable_names() {
    let t = task_from_toml(TRAPEZOID, "trap.toml").unwrap();
    let names: Vec<&str> = t.pushers.iter().map(|p| p.name()).collect();
    // The bottom's two collinear edges are one face; the explicit top
    // replaces face-2; vertex 1 is not a corner.
    assert_eq!(
        names,
        vec![
            "my-top", "face-0", "face-1", "face-3", "vertex-0", "vertex-2", "vertex-3", "vertex-4"
        ]
    );
    let bottom = &t.pushers[1];
    assert_eq!(bottom.contacts(), vec![[-40.0, -15.0], [40.0, -15.0]]);
    assert_eq!(bottom.normal(), [0.0, 1.0]);
    assert_eq!(t.pushers[0].friction(), 0.3);
    assert_eq!(t.pushers[2].friction(), 0.5);
    // The corner at vertex 0 pushes along its inward bisector.
    let n = t.pushers[4].normal();
    assert!(n[0] > 0.0 && n[1] > 0.0, "{n:?}");
}

#[test]
fn auto_pushers_refuse_a_name_clash_and_an_empty_table() {
    let clash = TRAPEZOID.replace("name = \"my-top\"", "name = \"face-1\"");
    let e = task_from_toml(&clash, "t.toml").unwrap_err();
    assert!(e.problem().contains("automatic pusher"), "{e}");
    let none = TRAPEZOID
        .replace("edges = true\nvertices = true\n", "")
        .replace(
            "[[pusher]]\nname = \"my-top\"\na = [25, 15]\nb = [-25, 15]\nfriction = 0.3\n",
            "",
        );
    let e = task_from_toml(&none, "t.toml").unwrap_err();
    assert_eq!(e.field(), "auto_pushers");
    let bad = TRAPEZOID.replace("friction = 0.5", "friction = -1");
    let e = task_from_toml(&bad, "t.toml").unwrap_err();
    assert_eq!(e.field(), "auto_pushers.friction");
}

#[test]
fn a_pusher_friction_interval_plans_with_its_low_end() {
    let t = task_from_toml(
        &SPLIT_FACE.replace("friction = 0.2", "friction = [0.2, 0.6]"),
        "i.toml",
    )
    .unwrap();
    assert_eq!(t.pushers[0].friction(), 0.2);
    assert_eq!(t.pushers[0].friction_range(), Some([0.2, 0.6]));
    // The same mechanics as the low end alone: the same cone everywhere.
    let low = task_from_toml(SPLIT_FACE, "l.toml").unwrap();
    assert_eq!(low.pushers[0].friction_range(), None);
    assert_eq!(
        t.pushers[0].wrench_generators(),
        low.pushers[0].wrench_generators()
    );
    // A number is still a number.
    let one = task_from_toml(
        &SPLIT_FACE.replace("friction = 0.2", "friction = 1"),
        "o.toml",
    )
    .unwrap();
    assert_eq!(one.pushers[0].friction(), 1.0);
}

#[test]
fn bad_friction_intervals_name_the_field() {
    for (bad, needle) in [
        ("friction = [0.6, 0.2]", "runs backwards"),
        ("friction = [-0.1, 0.2]", "negative"),
        ("friction = [0.1, 1000]", "at most"),
    ] {
        let e = task_from_toml(&SPLIT_FACE.replace("friction = 0.2", bad), "b.toml").unwrap_err();
        assert_eq!(e.field(), "pusher[0] \"bottom\".friction", "{bad}: {e}");
        assert!(e.problem().contains(needle), "{bad}: {e}");
    }
    let e = task_from_toml(
        &SPLIT_FACE.replace("friction = 0.2", "friction = [0.2]"),
        "b.toml",
    )
    .unwrap_err();
    assert!(e.to_string().contains("[low, high]"), "{e}");
}

#[test]
fn auto_pushers_take_a_friction_interval_too() {
    let t = task_from_toml(
        &TRAPEZOID.replace("friction = 0.5", "friction = [0.4, 0.6]"),
        "trap.toml",
    )
    .unwrap();
    let auto: Vec<_> = t
        .pushers
        .iter()
        .filter(|p| p.name().starts_with("face-"))
        .collect();
    assert!(!auto.is_empty());
    for p in auto {
        assert_eq!((p.friction(), p.friction_range()), (0.4, Some([0.4, 0.6])));
    }
}

/// A parse error names its field (as a value out of range does): a typo, a
/// wrong type, a short array element; Python's `TaskError.field` reads it.
#[test]
fn a_parse_error_names_the_field_it_is_in() {
    let base = r#"name = "p"
[object]
polygon = [[-20, -10], [20, -10], [20, 10], [-20, 10]]
[fingers]
radius = 4
[[pusher]]
name = "bottom"
a = [-20, -10]
b = [20, -10]
friction = 0.5
[task]
start = [0, 0, 0]
goal = [5, 0, 0]
"#;
    assert!(task_from_toml(base, "p.toml").is_ok());
    for (from, to, field, words) in [
        (
            "friction = 0.5",
            "frition = 0.5",
            "pusher[0].frition",
            "unknown field `frition`",
        ),
        (
            "friction = 0.5",
            "friction = \"high\"",
            "pusher[0].friction",
            "invalid type",
        ),
        (
            "[-20, 10]]",
            "[-20]]",
            "object.polygon[3]",
            "expected exactly 2 numbers",
        ),
        (
            "radius = 4",
            "radius = \"4\"",
            "fingers.radius",
            "invalid type",
        ),
    ] {
        let text = base.replace(from, to);
        assert_ne!(text, base);
        let e = task_from_toml(&text, "p.toml").unwrap_err();
        assert_eq!(e.field(), field, "{e}");
        assert!(e.problem().contains(words), "{e}");
        // Where in the text, too.
        assert!(e.problem().contains("line "), "{e}");
    }
    // A broken file has no field to name.
    let e = task_from_toml("name = [", "p.toml").unwrap_err();
    assert_eq!(e.field(), "", "{e}");
}
