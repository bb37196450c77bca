//! `fixtureless completions SHELL`: a completion script that names every
//! command, for bash, zsh and fish; bash's parses.

mod common;

use common::{run, run_ok};

#[test]
fn completion_scripts_name_every_command_and_bash_parses_its_own() {
    for shell in ["bash", "zsh", "fish"] {
        let out = String::from_utf8(run_ok(&["completions", shell]).stdout).unwrap();
        for command in [
            "check", "plan", "verify", "execute", "render", "map", "bench", "sweep",
        ] {
            assert!(out.contains(command), "{shell}: no {command}");
        }
    }
    let script = run_ok(&["completions", "bash"]).stdout;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fixtureless.bash");
    std::fs::write(&path, script).unwrap();
    if let Ok(o) = std::process::Command::new("bash")
        .arg("-n")
        .arg(&path)
        .output()
    {
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    // An unknown shell is a usage error naming the possible values.
    let o = run(&["completions", "tcsh"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("possible values"));
}
