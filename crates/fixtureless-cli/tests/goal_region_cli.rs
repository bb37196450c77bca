//! `--goal-region XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX` on every command that
//! plans or takes a plan (issue 20, "goal regions"): a plan made to a
//! region ends in it, and verifies, renders, executes and sweeps with the
//! same region; without it, or with another region, it is refused.

mod common;

use common::{run, run_ok};

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A box around the T's goal (25, 17.5, 0) that a 1-switch plan reaches
/// without reaching the goal pose itself.
const REGION: &str = "20:30,12:20,-10:10";

#[test]
fn a_plan_to_a_region_ends_in_it_and_every_command_takes_the_region() {
    let dir = tempfile::tempdir().unwrap();
    let p = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    run_ok(&[
        "plan",
        "t-shape",
        "--goal-region",
        REGION,
        "-o",
        &p("p.json"),
    ]);
    let plan: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(p("p.json")).unwrap()).unwrap();
    assert_eq!(plan["solved"], true);
    let end = &plan["steps"].as_array().unwrap().last().unwrap()["to"];
    let (x, z, t) = (
        end[0].as_f64().unwrap(),
        end[1].as_f64().unwrap(),
        end[2].as_f64().unwrap(),
    );
    let tol = 0.5; // the task's tolerances, mm and degrees
    assert!((20.0 - tol..=30.0 + tol).contains(&x), "{end}");
    assert!((12.0 - tol..=20.0 + tol).contains(&z), "{end}");
    assert!((-10.0 - tol..=10.0 + tol).contains(&t), "{end}");
    // The plan does not reach the task's own goal pose: without the region
    // every command refuses it, and says why.
    let o = run(&["verify", "t-shape", &p("p.json")]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    for args in [
        vec!["verify", "t-shape", &p("p.json")],
        vec!["render", "t-shape", &p("p.json"), "-o", &p("p.svg")],
        vec!["execute", "t-shape", &p("p.json"), "-o", &p("m.json")],
        vec!["sweep", "t-shape", &p("p.json")],
    ] {
        let mut with = args.clone();
        with.extend(["--goal-region", REGION]);
        let o = run(&with);
        assert!(o.status.success(), "{with:?}: {}", stderr(&o));
        // Another region: refused, naming the region.
        let mut other = args.clone();
        other.extend(["--goal-region", "20:30,12:20,30:40"]);
        let o = run(&other);
        assert_ne!(o.status.code(), Some(0), "{other:?}");
        let said = format!("{}{}", String::from_utf8_lossy(&o.stdout), stderr(&o));
        assert!(said.contains("from the goal region"), "{other:?}: {said}");
    }
    assert!(std::fs::read_to_string(p("p.svg"))
        .unwrap()
        .contains("<svg"));
}

#[test]
fn a_bad_region_is_exit_1_naming_the_flag_and_the_axis() {
    for (region, needle) in [
        (
            "30:20,12:20,-10:10",
            "--goal-region 30:20,12:20,-10:10: x: [30, 20]: the minimum is above the maximum",
        ),
        ("20:30,12:20,-200:200", "theta: spans 400°"),
        (
            "200:300,12:20,-10:10",
            "fits inside the object at no pose of the region",
        ),
        ("20:30,12:20", "three comma-separated ranges"),
        ("20:30,12:inf,0:1", "Z: 'inf' is not a finite number"),
    ] {
        let o = run(&["plan", "t-shape", "--goal-region", region]);
        assert_eq!(o.status.code(), Some(1), "{region}");
        assert!(stderr(&o).contains(needle), "{region}: {}", stderr(&o));
    }
    let o = run(&[
        "verify",
        "t-shape",
        "/dev/null",
        "--goal",
        "25,17.5,0",
        "--goal-region",
        REGION,
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot be used with"), "{}", stderr(&o));
}
