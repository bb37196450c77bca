//! `render`, `cone -o` and `execute` from the shell.

mod common;

use common::{example, run};
use serde_json::Value;

fn planned(dir: &tempfile::TempDir, task: &str) -> String {
    let p = dir.path().join("plan.json");
    let o = run(&["plan", task, "-o", p.to_str().unwrap()]);
    assert!(o.status.success());
    p.to_str().unwrap().to_string()
}

#[test]
fn render_writes_svg_and_html_and_refuses_other_extensions() {
    let dir = tempfile::tempdir().unwrap();
    let task = "examples/tasks/t-shape.toml";
    let plan = planned(&dir, task);
    for ext in ["svg", "html"] {
        let out = dir.path().join(format!("fig.{ext}"));
        let o = run(&["render", task, &plan, "-o", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = std::fs::read_to_string(&out).unwrap();
        assert!(text.contains("t-shape"));
        if ext == "svg" {
            roxmltree::Document::parse(&text).unwrap();
        } else {
            assert!(
                text.contains("search tree:"),
                "the re-run should reproduce the tree"
            );
        }
    }
    let o = run(&[
        "render",
        task,
        &plan,
        "-o",
        dir.path().join("fig.pdf").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains(".svg"));
}

#[test]
fn cone_writes_the_figure() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cones.svg");
    let o = run(&[
        "cone",
        "examples/tasks/rectangular-prism-general.toml",
        "--at=5,-3,20",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let doc_text = std::fs::read_to_string(&out).unwrap();
    let doc = roxmltree::Document::parse(&doc_text).unwrap();
    let panels = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("cone-panel"))
        .count();
    assert_eq!(panels, 3);
}

#[test]
fn execute_writes_exactly_the_motion_shape() {
    let dir = tempfile::tempdir().unwrap();
    let task = "examples/tasks/t-shape.toml";
    let plan = planned(&dir, task);
    let out = dir.path().join("motion.json");
    let o = run(&["execute", task, &plan, "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("the grasp alone holds the weight"),
        "{stdout}"
    );
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(keys, ["task", "feature", "features", "waypoints"]);
    assert_eq!(v["features"][0], v["feature"]);
    let fk: Vec<&str> = v["feature"]
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(fk, ["kind", "position", "width", "side_clearance"]);
    let wps = v["waypoints"].as_array().unwrap();
    assert_eq!(wps[0]["t"], 0.0);
    for w in wps {
        let k: Vec<&str> = w.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(k, ["t", "phase", "pusher", "feature", "gripper", "object"]);
        assert_eq!(w["feature"], "ledge");
        let phase = w["phase"].as_str().unwrap();
        assert!(["approach", "descend", "push", "lift", "turn"].contains(&phase));
    }
    // On a ledge narrower than the T's 25 mm faces, each face rests on the
    // 20 mm under its centre of mass, with that stretch's friction cone:
    // the plan is checked against those cones and executed, or refused
    // with verify's faults; it is never executed on a face that hangs off.
    let narrow = dir.path().join("narrow.toml");
    let text = example("t-shape");
    std::fs::write(&narrow, format!("{text}\n[feature]\nwidth = 20\n")).unwrap();
    let o = run(&["check", narrow.to_str().unwrap()]);
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("line (-32.500, -37.500) → (-12.500, -37.500)")
    );
    let o = run(&[
        "execute",
        narrow.to_str().unwrap(),
        &plan,
        "-o",
        out.to_str().unwrap(),
    ]);
    match o.status.code() {
        Some(0) => {
            let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
            assert_eq!(v["feature"]["width"], 20.0);
        }
        Some(1) => assert!(String::from_utf8_lossy(&o.stderr).contains("does not verify")),
        c => panic!("exit {c:?}"),
    }
    // Narrower than a pad, no plan verifies on it.
    std::fs::write(&narrow, format!("{text}\n[feature]\nwidth = 2\n")).unwrap();
    let o = run(&[
        "execute",
        narrow.to_str().unwrap(),
        &plan,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Where the grasp cannot carry a transfer, `execute` names the grasp
/// force that would, and with it (rounded up to the printed hundredth)
/// every transfer holds: a hint that helps.
#[test]
fn execute_names_the_grasp_force_that_carries_a_weak_grasp_s_transfers() {
    let dir = tempfile::tempdir().unwrap();
    let text = example("t-shape");
    assert!(text.contains("grasp_force = 15.0"));
    let task = dir.path().join("weak.toml");
    let out = dir.path().join("motion.json");
    let execute = |force: &str| {
        std::fs::write(
            &task,
            text.replace("grasp_force = 15.0", &format!("grasp_force = {force}")),
        )
        .unwrap();
        let plan = planned(&dir, task.to_str().unwrap());
        let o = run(&[
            "execute",
            task.to_str().unwrap(),
            &plan,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).to_string()
    };
    let weak = execute("0.3");
    let needs: Vec<f64> = weak
        .lines()
        .filter_map(|l| l.split("it needs a grasp force above ").nth(1))
        .map(|rest| rest.split(' ').next().unwrap().parse().unwrap())
        .collect();
    assert!(!needs.is_empty(), "{weak}");
    assert!(weak.contains("WARNING: the grasp alone does not hold the weight"));
    let enough = needs.iter().copied().fold(0.0, f64::max) + 0.01;
    let firm = execute(&format!("{enough:.2}"));
    assert!(!firm.contains("WARNING"), "{firm}");
    assert_eq!(
        firm.matches("the grasp alone holds the weight").count(),
        2,
        "{firm}"
    );
}
