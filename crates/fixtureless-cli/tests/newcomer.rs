//! A newcomer's stumbles (issue 21), each run as a user runs it: built-in
//! tasks by name, `--quiet`, `--goal` on every command that takes a plan,
//! an off-part goal being exit 1 however it is given, count flags naming
//! themselves, and `--help` saying what the default job does.

mod common;

use common::{run, run_ok};

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_built_in_tasks_name_works_wherever_a_task_file_does() {
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("p.json");
    let plan = plan.to_str().unwrap();
    // Run from an empty directory: no file of that name is there.
    let in_dir = |args: &[&str]| {
        common::bin()
            .current_dir(dir.path())
            .args(args)
            .output()
            .unwrap()
    };
    for args in [
        vec!["check", "u-channel"],
        vec!["cone", "t-shape", "--at", "-50,0,0"],
        vec!["plan", "t-shape", "-o", plan],
        vec!["verify", "t-shape", plan],
        vec!["verify", "t-shape.toml", plan],
    ] {
        let o = in_dir(&args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    }
    // The built-in and the repository's file are the same task.
    run_ok(&["verify", "examples/tasks/t-shape.toml", plan]);
    let o = in_dir(&["plan", "t-shap"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("t-shap: no such file, and no built-in task of that name")
            && e.contains("t-shape, l-bracket"),
        "{e}"
    );
}

#[test]
fn quiet_silences_warnings_and_notes_but_not_errors() {
    let loud = run(&["plan", "l-bracket"]);
    assert!(
        stderr(&loud).contains("warning: l-bracket"),
        "{}",
        stderr(&loud)
    );
    for flag in ["--quiet", "-q"] {
        let quiet = run(&["plan", "l-bracket", flag]);
        assert_eq!(quiet.status.code(), loud.status.code());
        assert_eq!(stderr(&quiet), "", "{flag}");
        assert_eq!(quiet.stdout.is_empty(), loud.stdout.is_empty());
    }
    // Global: before the command too; errors still print.
    let e = run(&["-q", "plan", "t-shape", "--goal", "50,50,0"]);
    assert_eq!(e.status.code(), Some(1));
    assert!(stderr(&e).starts_with("error: "), "{}", stderr(&e));
}

#[test]
fn plans_made_with_goal_render_execute_and_sweep_with_the_same_goal() {
    let dir = tempfile::tempdir().unwrap();
    let p = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let goal = "30,0,5";
    run_ok(&["plan", "t-shape", "--goal", goal, "-o", &p("p.json")]);
    for args in [
        vec!["render", "t-shape", &p("p.json"), "-o", &p("p.svg")],
        vec!["execute", "t-shape", &p("p.json"), "-o", &p("m.json")],
        vec!["sweep", "t-shape", &p("p.json")],
    ] {
        // Without the goal the plan ends elsewhere: refused, and why.
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains("from the goal"), "{}", stderr(&o));
        let mut with = args.clone();
        with.extend(["--goal", goal]);
        let o = run(&with);
        assert!(o.status.success(), "{with:?}: {}", stderr(&o));
    }
    assert!(std::fs::read_to_string(p("p.svg"))
        .unwrap()
        .contains("<svg"));
}

#[test]
fn an_off_part_goal_is_exit_1_with_the_same_message_from_the_file_and_from_goal() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("off.toml");
    let text =
        common::example("t-shape").replace("goal = [25, 17.5, 0]", "goal = [50.0, 50.0, 0.0]");
    assert!(
        text.contains("goal = [50.0, 50.0, 0.0]"),
        "the edit must land"
    );
    std::fs::write(&file, text).unwrap();
    let from_file = run(&["plan", file.to_str().unwrap()]);
    let from_flag = run(&["plan", "t-shape", "--goal", "50,50,0"]);
    for o in [&from_file, &from_flag] {
        assert_eq!(o.status.code(), Some(1), "{}", stderr(o));
        assert!(
            stderr(o)
                .contains("does not fit inside the object: it crosses the boundary by 27.526 mm"),
            "{}",
            stderr(o)
        );
    }
    let v = run(&["verify", "t-shape", "/dev/null", "--goal", "50,50,0"]);
    assert_eq!(v.status.code(), Some(1));
    assert!(stderr(&v).contains("--goal"), "{}", stderr(&v));
}

#[test]
fn a_negative_number_to_a_count_flag_names_the_flag() {
    for (args, flag) in [
        (vec!["bench", "--seeds", "-1"], "--seeds"),
        (vec!["bench", "--threads", "-2"], "--threads"),
        (vec!["plan", "t-shape", "--seed", "-3"], "--seed"),
        (
            vec!["plan", "t-shape", "--max-iterations", "-5"],
            "--max-iterations",
        ),
        (vec!["plan", "t-shape", "--samples", "-5"], "--samples"),
        (
            vec![
                "map", "t-shape", "--x", "0:1:2", "--z", "0:0:1", "--seeds", "-1", "-o", "a.json",
            ],
            "--seeds",
        ),
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let e = stderr(&o);
        assert!(
            e.contains("invalid value '-") && e.contains(flag),
            "{args:?}: {e}"
        );
    }
}

#[test]
fn angles_are_held_to_degrees_in_map_and_goal() {
    let o = run(&[
        "map",
        "t-shape",
        "--x",
        "0:1:2",
        "--z",
        "0:0:1",
        "--theta",
        "-100000:100000:3",
        "-o",
        "a.json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("--theta: MIN = -100000° is outside ±3600°"),
        "{}",
        stderr(&o)
    );
    let o = run(&["plan", "t-shape", "--goal", "0,0,1e5"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("theta = 100000° is outside ±3600°"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn an_infinite_speed_is_called_not_finite() {
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("p.json");
    run_ok(&["plan", "t-shape", "-o", plan.to_str().unwrap()]);
    let m = dir.path().join("m.json");
    let o = run(&[
        "execute",
        "t-shape",
        plan.to_str().unwrap(),
        "-o",
        m.to_str().unwrap(),
        "--angular-speed",
        "inf",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("--angular-speed") && e.contains("must be a finite number"),
        "{e}"
    );
}

#[test]
fn help_says_what_the_default_job_does_and_names_every_built_in() {
    let o = run_ok(&["--help"]);
    let help = String::from_utf8_lossy(&o.stdout);
    assert!(
        help.contains("With no command") && help.contains("./out/figures/"),
        "{help}"
    );
    for name in fixtureless::examples::built_in_names() {
        assert!(help.contains(name), "--help does not name {name}");
    }
}
