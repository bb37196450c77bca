//! `bench --compare`, `plan --propagation sampled-dynamics` and `sweep` from
//! the shell.

mod common;

use common::{example, run};
use serde_json::Value;

#[test]
fn compare_prints_both_propagations_and_the_paper() {
    let o = run(&["bench", "--compare", "--seeds", "3"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("robust") && out.contains("sampled") && out.contains("ratio"));
    for (name, paper) in [
        ("square-prism-offset", "2.83"),
        ("rectangular-prism-general", "2.54"),
        ("t-shape", "0.82"),
    ] {
        let line = out.lines().find(|l| l.starts_with(name)).unwrap();
        assert!(line.contains(paper), "{line}");
    }
}

#[test]
fn sampled_plan_records_its_parameters_and_sweeps_as_upright() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("s.json");
    let ps = p.to_str().unwrap();
    let task = "examples/tasks/square-prism-offset.toml";
    let o = run(&["plan", task, "--propagation", "sampled-dynamics", "-o", ps]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    assert_eq!(v["propagation"], "sampled-dynamics");
    assert_eq!(v["parameters"]["mass"], 0.202);
    assert_eq!(v["parameters"]["grasp_force"], 15.0);
    assert_eq!(v["parameters"]["finger_friction"], 0.8);
    assert!(run(&["verify", task, ps]).status.success());

    let o = run(&["sweep", task, ps, "--json"]);
    assert!(o.status.success());
    let r: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["propagation"], "sampled-dynamics");
    assert_eq!(r["orientation"], "upright");
    assert_eq!(r["grid"]["mass"].as_array().unwrap().len(), 3);
    assert!(r["slipping_pairs"].as_u64().unwrap() > 0);
    assert!(r["worst_margin"].as_f64().unwrap() < 0.0);

    // A grid given by flags: at the nominal parameters the plan holds.
    let o = run(&[
        "sweep",
        task,
        ps,
        "--mass",
        "0.202",
        "--grasp-force",
        "15",
        "--finger-friction",
        "0.8",
        "--json",
    ]);
    let r: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["slipping_pairs"], 0);
}

#[test]
fn robust_plan_sweeps_clean() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("r.json");
    let ps = p.to_str().unwrap();
    let task = "examples/tasks/t-shape.toml";
    assert!(run(&["plan", task, "-o", ps]).status.success());
    let o = run(&["sweep", task, ps]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("gravity-balancing") && out.contains("pairs: 0 of"),
        "{out}"
    );
}

#[test]
fn sampled_mode_without_mass_names_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("nomass.toml");
    let text = example("t-shape").replace("mass = 0.062\n", "");
    std::fs::write(&t, text).unwrap();
    let o = run(&[
        "plan",
        t.to_str().unwrap(),
        "--propagation",
        "sampled-dynamics",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("nomass.toml: object.mass: is required"),
        "{err}"
    );
    let o = run(&["sweep", t.to_str().unwrap(), "no-plan.json"]);
    assert_eq!(o.status.code(), Some(1));
}
