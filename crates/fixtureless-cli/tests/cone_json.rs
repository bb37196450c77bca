//! `fixtureless cone --json`: the exact shape other tools read, and the
//! paper's hand-computed cases.

use serde_json::Value;
use std::process::Command;

fn cone_json(task: &str, at: &str) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_fixtureless"))
        .args(["cone", task, &format!("--at={at}"), "--json"])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn json_shape_is_exact() {
    let v = cone_json("examples/tasks/square-prism-offset.toml", "-5,2,10");
    let obj = v.as_object().unwrap();
    let keys: Vec<&str> = obj.keys().map(String::as_str).collect();
    assert_eq!(keys, ["at", "finger_center", "pushers"]);
    assert_eq!(v["at"], serde_json::json!([-5.0, 2.0, 10.0]));
    assert_eq!(v["finger_center"].as_array().unwrap().len(), 2);
    let pushers = v["pushers"].as_array().unwrap();
    let names: Vec<&str> = pushers
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["left", "right", "bottom"]);
    for p in pushers {
        let keys: Vec<&str> = p.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(keys, ["name", "balanced", "generators"]);
        assert_eq!(p["balanced"], Value::Bool(true));
        let gens = p["generators"].as_array().unwrap();
        assert_eq!(gens.len(), 4, "line pushers have 4 generators");
        for g in gens {
            let g: Vec<f64> = g
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let n = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
            assert!((n - 1.0).abs() < 1e-12, "not a unit generator: {g:?}");
        }
    }
}

#[test]
fn finger_center_follows_the_convention() {
    // q = [20, 0, 0]: the object moved +20 mm, the pads sit at −20 mm in O.
    let v = cone_json("examples/tasks/square-prism-offset.toml", "20,0,0");
    assert_eq!(v["finger_center"], serde_json::json!([-20.0, 0.0]));
}

#[test]
fn left_face_generators_at_the_initial_grasp() {
    // Generator order: contact a with n + μt, then n − μt, then contact b.
    // At p = 0, a = (−50, 12.5), n + μt = (1, −0.2): moment 12.5 − 10 = 2.5,
    // ω = 2.5 / (8 · 0.6)², twist (1, −0.2, ω) normalised.
    let v = cone_json("examples/tasks/square-prism-offset.toml", "0,0,0");
    let g0: Vec<f64> = v["pushers"][0]["generators"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let w = 2.5 / (4.8f64 * 4.8);
    let n = (1.0 + 0.04 + w * w).sqrt();
    let expect = [1.0 / n, -0.2 / n, w / n];
    for k in 0..3 {
        assert!((g0[k] - expect[k]).abs() < 1e-12, "{g0:?} vs {expect:?}");
    }
}
