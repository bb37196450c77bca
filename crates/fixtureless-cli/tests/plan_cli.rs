//! `plan`, `verify`, `bench` and the default job, as a user runs them.

mod common;

use common::{bin, example, run};
use serde_json::Value;
use std::process::Output;

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn plan_json_has_exactly_the_contract_keys() {
    let o = run(&[
        "plan",
        "examples/tasks/t-shape.toml",
        "--seed",
        "4",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        [
            "task",
            "solved",
            "seed",
            "stats",
            "cost",
            "pusher_switches",
            "switch_lower_bound",
            "cone_margin",
            "steps"
        ]
    );
    assert_eq!(v["task"], "t-shape");
    // The T's bar and stem cannot each carry the pad alone.
    assert_eq!(v["switch_lower_bound"], 1);
    assert_eq!(v["solved"], true);
    assert_eq!(v["seed"], 4);
    let stats: Vec<&str> = v["stats"]
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(stats, ["plan_time_s", "iterations", "nodes"]);
    for step in v["steps"].as_array().unwrap() {
        let k: Vec<&str> = step
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        assert_eq!(k, ["pusher", "from", "to", "twist"]);
        for f in ["from", "to", "twist"] {
            assert_eq!(step[f].as_array().unwrap().len(), 3);
        }
    }
}

#[test]
fn plan_writes_a_file_that_verifies_and_a_tampered_one_that_does_not() {
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("plan.json");
    let plan_s = plan.to_str().unwrap();
    let o = run(&[
        "plan",
        "examples/tasks/rectangular-prism-general.toml",
        "-o",
        plan_s,
    ]);
    assert!(o.status.success());
    let text = stdout(&o);
    assert!(
        text.contains("solved") && text.contains("pusher switch"),
        "{text}"
    );
    assert!(text.contains("plan written to"));

    let o = run(&[
        "verify",
        "examples/tasks/rectangular-prism-general.toml",
        plan_s,
    ]);
    assert!(o.status.success(), "{}", stdout(&o));
    assert!(stdout(&o).starts_with("plan verified"));

    // The plan against another task: wrong name, unknown pushers or cones.
    let o = run(&["verify", "examples/tasks/t-shape.toml", plan_s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).contains("FAILED"));

    // Tamper: move the end of the first push.
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    v["steps"][0]["to"][0] = Value::from(v["steps"][0]["to"][0].as_f64().unwrap() + 3.0);
    std::fs::write(&plan, serde_json::to_string(&v).unwrap()).unwrap();
    let o = run(&[
        "verify",
        "examples/tasks/rectangular-prism-general.toml",
        plan_s,
    ]);
    assert_eq!(o.status.code(), Some(2));
    let out = stdout(&o);
    assert!(out.contains("step 1: twist"), "{out}");
}

#[test]
fn verify_rejects_a_file_that_is_not_a_plan() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("junk.json");
    std::fs::write(&p, "{\"task\": 3}").unwrap();
    let o = run(&["verify", "examples/tasks/t-shape.toml", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("junk.json") && err.contains("not a plan file"),
        "{err}"
    );
}

#[test]
fn unsolved_plan_exits_2_with_status_and_closest() {
    let dir = tempfile::tempdir().unwrap();
    let task = dir.path().join("stuck.toml");
    std::fs::write(
        &task,
        example("square-prism-offset")
            .replace("goal = [20, 0, 0]", "goal = [20, 0, 0]\n")
            .replace("name = \"left\"", "name = \"left-unused\"")
            .replace(
                "a = [-50, 12.5]\nb = [-50, -12.5]\nfriction = 0.2\n",
                "a = [-50, 12.5]\nb = [-50, 2.5]\nfriction = 0.2\n",
            ),
    )
    .unwrap();
    // Only the right and bottom faces can push, and neither moves the
    // object to the right in the grasp.
    let o = run(&[
        "plan",
        task.to_str().unwrap(),
        "--max-iterations",
        "300",
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["solved"], false);
    // Proven before planning: the two faces' cones cannot carry the pad
    // there.
    assert_eq!(v["status"], "goal_unreachable");
    assert_eq!(v["stats"]["iterations"], 0);
    assert_eq!(v["closest"].as_array().unwrap().len(), 3);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("not gravity-balanced"), "{err}");
    assert!(
        err.contains("no plan can exist with the usable pushers"),
        "{err}"
    );
}

#[test]
fn bad_planner_flags_and_settings_are_rejected() {
    let o = run(&["plan", "examples/tasks/t-shape.toml", "--step", "-1"]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--step") && err.contains("must be > 0"),
        "{err}"
    );

    let dir = tempfile::tempdir().unwrap();
    let task = dir.path().join("t.toml");
    let text = example("square-prism-offset");
    std::fs::write(&task, format!("{text}\n[planner]\ngoal_bias = 2\n")).unwrap();
    let o = run(&["check", task.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("t.toml: planner.goal_bias: must be in [0, 1]"),
        "{err}"
    );

    std::fs::write(&task, format!("{text}\n[planner]\nstep_size = 2\n")).unwrap();
    let o = run(&["check", task.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("planner") && err.contains("unknown field `step_size`"),
        "{err}"
    );
}

#[test]
fn bench_prints_the_table_for_given_tasks() {
    let o = run(&[
        "bench",
        "examples/tasks/square-prism-offset.toml",
        "--seeds",
        "5",
    ]);
    assert!(o.status.success());
    let out = stdout(&o);
    assert!(out.contains("median ms") && out.contains("p90 ms") && out.contains("success"));
    assert!(
        out.contains("square-prism-offset") && out.contains("100%"),
        "{out}"
    );
}

#[test]
fn default_job_runs_the_paper_table() {
    let o = bin().output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = stdout(&o);
    for name in [
        "square-prism-offset",
        "rectangular-prism-general",
        "t-shape",
    ] {
        let line = out
            .lines()
            .find(|l| l.starts_with(name))
            .unwrap_or_else(|| panic!("{out}"));
        assert!(line.contains("100%"), "{line}");
    }
    assert!(out.contains("0.39") && out.contains("0.65") && out.contains("0.60"));
}

/// The table's columns that do not depend on the clock.
fn bench_columns(out: &str) -> Vec<String> {
    out.lines()
        .filter(|l| l.starts_with("t-shape"))
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            // task, goal (3 fields), median, p90, then success, switches, pushes
            format!("{} {} {} {}", f[0], f[6], f[7], f[8])
        })
        .collect()
}

#[test]
fn bench_on_one_and_two_threads_gives_the_same_table_but_times() {
    let mut tables = Vec::new();
    for threads in ["1", "2"] {
        let o = run(&[
            "bench",
            "examples/tasks/t-shape.toml",
            "--seeds",
            "12",
            "--threads",
            threads,
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let out = stdout(&o);
        let wall = format!("12 plans on {threads} thread");
        assert!(out.contains(&wall), "{out}");
        tables.push(bench_columns(&out));
    }
    assert_eq!(tables[0].len(), 1);
    assert_eq!(tables[0], tables[1]);
    let o = run(&["bench", "--threads", "0"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--threads"));
}

#[test]
fn plan_says_when_a_budget_ran_out_or_a_plan_switches_often() {
    let o = run(&[
        "plan",
        "examples/tasks/hard/u-channel.toml",
        "--max-iterations",
        "20",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("note: not solved") && err.contains("--max-iterations"),
        "{err}"
    );
    // stdout is the plan file, unchanged.
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "iteration_budget_spent");
    let o = run(&[
        "plan",
        "examples/tasks/hard/square-turn-180.toml",
        "--seed",
        "1",
    ]);
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    let switches: usize = stdout(&o)
        .lines()
        .nth(1)
        .and_then(|l| l.split(", ").nth(1))
        .and_then(|w| w.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap();
    assert_eq!(
        err.contains("changes pusher"),
        switches > 3,
        "{switches}: {err}"
    );
    // The paper's T needs no note.
    let o = run(&["plan", "examples/tasks/t-shape.toml"]);
    assert!(!String::from_utf8_lossy(&o.stderr).contains("note:"));
}

#[test]
fn bench_prints_goals_as_typed() {
    let o = run(&[
        "bench",
        "examples/tasks/hard/polygon-24.toml",
        "--seeds",
        "2",
    ]);
    let out = stdout(&o);
    assert!(out.contains("[8, -9, 60]"), "{out}");
}

#[test]
fn bench_random_tasks_are_seeded_and_every_plan_verifies() {
    let a = run(&["bench", "--random", "4", "--seeds", "2", "--threads", "1"]);
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    let out = stdout(&a);
    assert!(out.starts_with("Planner benchmark"), "{out}");
    assert!(!out.contains("paper"), "{out}");
    // The families in turn: a nut, a gear, a plate, a key.
    let rows: Vec<&str> = out.lines().filter(|l| l.contains("-1-")).collect();
    assert_eq!(rows.len(), 4, "{out}");
    for (row, family) in rows
        .iter()
        .zip(["nut-1-0", "gear-1-1", "plate-1-2", "key-1-3"])
    {
        assert!(row.starts_with(family), "{out}");
    }
    // Another seed, other tasks; the same seed, the same tasks.
    let b = run(&[
        "bench",
        "--random",
        "4",
        "--seeds",
        "2",
        "--random-seed",
        "2",
    ]);
    assert!(stdout(&b).contains("nut-2-0"));
    let c = run(&["bench", "--random", "4", "--seeds", "2", "--threads", "2"]);
    let goals = |o: &str| -> Vec<String> {
        o.lines()
            .filter(|l| l.contains("-1-"))
            .map(|l| l.split(']').next().unwrap().to_string())
            .collect()
    };
    assert_eq!(goals(&out), goals(&stdout(&c)));
}

#[test]
fn save_random_writes_each_random_task_and_the_file_plans_alike() {
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("tasks");
    let o = run(&[
        "bench",
        "--random",
        "3",
        "--seeds",
        "1",
        "--threads",
        "1",
        "--save-random",
        saved.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let row = |out: &str, name: &str| -> String {
        let line = out
            .lines()
            .find(|l| l.starts_with(name))
            .unwrap()
            .to_string();
        // Name and goal; the times differ between runs.
        line.split(']').next().unwrap().to_string()
    };
    for (k, family) in ["nut", "gear", "plate"].into_iter().enumerate() {
        let file = saved.join(format!("{family}-1-{k}.toml"));
        let text = std::fs::read_to_string(&file).unwrap();
        assert!(
            text.contains(&format!("name = \"{family}-1-{k}\"")),
            "{text}"
        );
        // The saved file benches as the generated task did.
        let again = run(&[
            "bench",
            file.to_str().unwrap(),
            "--seeds",
            "1",
            "--threads",
            "1",
        ]);
        assert!(again.status.success());
        let name = format!("{family}-1-{k} ");
        assert_eq!(row(&stdout(&again), &name), row(&stdout(&o), &name));
    }
    // Without --random there is nothing to save: a usage error naming it.
    let bad = run(&["bench", "--save-random", saved.to_str().unwrap()]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--random <N>"));
}

#[test]
fn an_unreachable_goal_is_explained_with_the_pushers_that_would_reach_it() {
    let o = run(&[
        "plan",
        "examples/tasks/hard/l-bracket.toml",
        "--max-iterations",
        "50",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("no plan can exist with the usable pushers"),
        "{err}"
    );
    assert!(
        err.contains("\"face-4\" (not gravity-balanced)")
            && err.contains("\"face-2\" (cannot rest on the feature)"),
        "{err}"
    );
    // No advice to spend more budget on it.
    assert!(!err.contains("a larger budget"), "{err}");
    // `check` says the same, where it gave a bound of 1 before.
    let o = run(&["check", "examples/tasks/hard/l-bracket.toml"]);
    assert!(String::from_utf8_lossy(&o.stdout)
        .contains("pusher switches needed (robust planning): no plan can exist"));
}

/// A plan whose transfers the task's own grasp cannot carry is not one
/// that runs in the task's world: `plan` says so with the grasp force that
/// would, and with it (rounded up to the printed hundredth) says nothing.
#[test]
fn plan_warns_of_transfers_the_task_s_grasp_cannot_carry_and_names_the_force() {
    let dir = tempfile::tempdir().unwrap();
    let text = example("t-shape");
    let task = dir.path().join("weak.toml");
    let plan = |force: &str| {
        std::fs::write(
            &task,
            text.replace("grasp_force = 15.0", &format!("grasp_force = {force}")),
        )
        .unwrap();
        let o = run(&["plan", task.to_str().unwrap(), "--seed", "1"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        stdout(&o)
    };
    let weak = plan("0.3");
    let line = weak
        .lines()
        .find(|l| l.starts_with("WARNING: the grasp alone cannot carry"))
        .unwrap_or_else(|| panic!("{weak}"));
    assert!(line.contains("2 of 2 transfers"), "{line}");
    let need: f64 = line
        .split("a grasp force above ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .unwrap()
        .parse()
        .unwrap();
    assert!(need > 0.3 && need < 15.0, "{need}");
    let firm = plan(&format!("{:.2}", need + 0.01));
    assert!(!firm.contains("WARNING"), "{firm}");
    assert!(!plan("15.0").contains("WARNING"));
}
