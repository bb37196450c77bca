//! A short MuJoCo replay (one task, one parameter point) through the Python
//! package in `sim/`: plan, execute, replay open loop, and the paper's
//! acceptance figures. `.ci/run` installs the package in `sim/.venv`; on a
//! machine without it the test is ignored with the reason (`build.rs` looks
//! for it), and under CI (`CI` set) it runs and a missing package fails it.

mod common;

use common::{repo, run_ok as fixtureless};
use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn python() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("FIXTURELESS_SIM_PYTHON") {
        return Some(PathBuf::from(p));
    }
    let venv = repo().join("sim/.venv/bin/python");
    venv.is_file().then_some(venv)
}

#[test]
#[cfg_attr(
    not(have_sim),
    ignore = "needs the MuJoCo package in sim/.venv (see sim/README.md) or FIXTURELESS_SIM_PYTHON; .ci/run installs it"
)]
fn robust_square_prism_offset_stays_fixtured_in_mujoco() {
    let Some(py) = python() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "the MuJoCo package is required under CI (.ci/run installs sim/ in sim/.venv)"
        );
        eprintln!("skipped: no sim/.venv (see sim/README.md) and FIXTURELESS_SIM_PYTHON unset");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("plan.json");
    let motion = dir.path().join("motion.json");
    let task = "examples/tasks/square-prism-offset.toml";
    fixtureless(&["plan", task, "-o", plan.to_str().unwrap()]);
    fixtureless(&[
        "execute",
        task,
        plan.to_str().unwrap(),
        "-o",
        motion.to_str().unwrap(),
    ]);
    let o = Command::new(&py)
        .current_dir(repo())
        .env("PYTHONPATH", repo().join("sim"))
        .env("FIXTURELESS_BIN", env!("CARGO_BIN_EXE_fixtureless"))
        .args([
            "-m",
            "fixtureless_sim",
            task,
            motion.to_str().unwrap(),
            "--point",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let run = &v["runs"][0];
    assert_eq!(run["grasp_lost"], false);
    for seg in run["segments"].as_array().unwrap() {
        assert!(seg["max_dx_mm"].as_f64().unwrap() < 0.2, "{seg}");
        assert!(seg["max_dz_mm"].as_f64().unwrap() < 0.1, "{seg}");
    }
    assert!(run["final_error_mm"].as_f64().unwrap() < 1.0, "{run}");
    assert!(run["final_error_deg"].as_f64().unwrap() < 1.0, "{run}");
    assert_eq!(v["successes"], 1);
}
