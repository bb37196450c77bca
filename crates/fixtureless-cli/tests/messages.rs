//! Messages that blame the right thing (issue 21): a tampered box is the
//! plan's fault, not a flag's; a sweep's defaults stay inside the domain; a
//! tiny chamfer is too small, not a crossing; a derived width is rounded; a
//! 1e-6 mm pusher face is too short, not a friction too large (and not a
//! panic when the planner holds it to a margin).

mod common;

use common::{run, run_ok};

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const BOX: &str =
    "\n[uncertainty]\nmass = [0.05, 0.15]\ngrasp_force = [15, HI]\nfinger_friction = [0.7, 0.9]\n";

/// The hard suite's L-bracket with a box whose grasp force reaches `hi` N,
/// and its box-cones plan.
fn box_plan(dir: &tempfile::TempDir, hi: &str) -> (String, String) {
    let text = std::fs::read_to_string(common::repo().join("examples/tasks/hard/l-bracket.toml"))
        .unwrap()
        + &BOX.replace("HI", hi);
    let task = dir.path().join(format!("box-{hi}.toml"));
    std::fs::write(&task, text).unwrap();
    let plan = dir.path().join(format!("box-{hi}.json"));
    let (t, p) = (
        task.to_str().unwrap().to_string(),
        plan.to_str().unwrap().to_string(),
    );
    run_ok(&["plan", &t, "--propagation", "box-cones", "-o", &p, "-q"]);
    (t, p)
}

#[test]
fn sweep_of_a_tampered_box_blames_the_plan_not_a_flag_that_was_not_given() {
    let dir = tempfile::tempdir().unwrap();
    let (task, plan) = box_plan(&dir, "25");
    let text = std::fs::read_to_string(&plan).unwrap();
    let tampered = text.replacen("25.0", "1e308", 1);
    assert_ne!(tampered, text, "the edit must land");
    std::fs::write(&plan, tampered).unwrap();
    for cmd in ["sweep", "verify"] {
        let o = run(&[cmd, &task, &plan]);
        assert_ne!(o.status.code(), Some(0), "{cmd}");
        let all = stderr(&o) + &String::from_utf8_lossy(&o.stdout);
        assert!(
            all.contains("uncertainty box is not valid: grasp force 1e308 N is outside"),
            "{cmd}: {all}"
        );
        assert!(!all.contains("--grasp-force"), "{cmd}: {all}");
    }
}

#[test]
fn a_box_at_the_domains_edge_sweeps_inside_the_domain() {
    // Its "just outside" points would be 1.25e6 N, past the limit: they are
    // clipped to it, and the sweep runs.
    let dir = tempfile::tempdir().unwrap();
    let (task, plan) = box_plan(&dir, "1e6");
    let o = run_ok(&["sweep", &task, &plan, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let forces: Vec<f64> = v["grid"]["grasp_force"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(forces, vec![12.0, 15.0, 1e6]);
    // A flag the user gave is still the one blamed.
    let o = run(&["sweep", &task, &plan, "--grasp-force", "2e6"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).starts_with("error: --grasp-force:"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_tiny_chamfer_is_too_small_not_a_crossing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("chamfer.toml");
    std::fs::write(
        &file,
        "name = \"chamfer\"\n[object]\npolygon = [[-25, -25], [25, -25], [25, 25], [-25, 25], [-25.0000000014, 0], [-25, -0.0000000014]]\n\
         [fingers]\nradius = 8.0\n[auto_pushers]\nedges = true\nfriction = 0.5\n[task]\nstart = [0, 0, 0]\ngoal = [1, 0, 0]\n",
    )
    .unwrap();
    let o = run(&["check", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("object.polygon: the polygon has edges 3 and 5 that come within ")
            && e.contains("e-9 mm of each other")
            && !e.contains("cross"),
        "{e}"
    );
}

#[test]
fn a_derived_ledge_width_is_printed_rounded() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("hex.toml");
    // A hexagon with corners 20 mm from its centre: its faces are 20 mm
    // long up to the float dust of cos and sin, and the default ledge is the
    // longest face.
    let c = |k: f64| {
        let a = std::f64::consts::PI / 3.0 * k;
        format!("[{}, {}]", 20.0 * a.cos(), 20.0 * a.sin())
    };
    let poly: Vec<String> = (0..6).map(|k| c(k as f64)).collect();
    std::fs::write(
        &file,
        format!(
            "name = \"hex\"\n[object]\npolygon = [{}]\nthickness = 5\n[fingers]\nradius = 5.0\n[feature]\ndepth = 40\n[auto_pushers]\nedges = true\nfriction = 0.5\n[task]\nstart = [0, 0, 0]\ngoal = [1, 0, 0]\n",
            poly.join(", ")
        ),
    )
    .unwrap();
    let o = run_ok(&["check", file.to_str().unwrap(), "-q"]);
    let out = String::from_utf8_lossy(&o.stdout);
    let line = out
        .lines()
        .find(|l| l.starts_with("feature: a ledge"))
        .unwrap();
    assert!(line.starts_with("feature: a ledge 20 mm wide"), "{line}");
}

#[test]
fn a_pusher_face_a_millionth_of_a_millimetre_long_is_too_short_in_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let task = dir.path().join("tiny.toml");
    std::fs::write(
        &task,
        r#"name = "tiny-face"
[object]
polygon = [[-20, -10], [20, -10], [20, 10], [-20, 10]]
thickness = 10
mass = 0.05
[fingers]
radius = 4
[[pusher]]
name = "bottom"
a = [-20, -10]
b = [20, -10]
friction = 0.3
[[pusher]]
name = "tiny"
a = [20, 0]
b = [20, 0.000001]
friction = 0.3
[task]
start = [0, 0, 0]
goal = [5, 0, 0]
"#,
    )
    .unwrap();
    let t = task.to_str().unwrap();
    for args in [
        vec!["check", t],
        vec!["plan", t],
        vec!["cone", t, "--at", "0,0,0"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.contains("pusher[1] \"tiny\"") && e.contains("the face is 1e-6 mm long, too short"),
            "{args:?}: {e}"
        );
        assert!(!e.contains("friction") && !e.contains("panicked"), "{e}");
    }
}
