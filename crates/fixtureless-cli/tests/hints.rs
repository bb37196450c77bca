//! Every hint `plan` prints is one that helps: following it on a case where
//! it is printed gives a better result (issue 20). The cases are drawn from
//! the seeded part families and the hard suite, so no hint is tuned to a
//! task of its own.

mod common;

use common::run;
use serde_json::Value;

/// Writes family draw `index` of `seed` to a temporary file.
fn family_file(dir: &tempfile::TempDir, seed: u64, index: u64) -> String {
    let text = fixtureless::examples::family_task(seed, index, None).unwrap();
    let path = dir.path().join(format!("family-{seed}-{index}.toml"));
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn switches(args: &[&str]) -> (u64, String) {
    let mut a = args.to_vec();
    a.push("--json");
    let o = run(&a);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    (
        v["pusher_switches"].as_u64().unwrap(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// Plans `task` with `iterations` (the time limit high, so the budget is
/// the iterations: the same plans on any machine), asserts the
/// many-switches note offers ten times the budget with `--stop budget`,
/// and that following it gives fewer switches.
fn many_switches_hint_helps(task: &str, iterations: u64) {
    let (few, many) = (iterations.to_string(), (10 * iterations).to_string());
    let plan = |max: &str, time: &str, stop: &[&str]| {
        let mut a = vec!["plan", task, "--time-limit", time, "--max-iterations", max];
        a.extend(stop);
        switches(&a)
    };
    let (k, err) = plan(&few, "600", &[]);
    let hint = format!(
        "What may help: a larger budget (e.g. --max-iterations {many}, --time-limit 6000) with `--stop budget`"
    );
    assert!(err.contains(&hint), "{k} switches: {err}");
    let (k_followed, _) = plan(&many, "6000", &["--stop", "budget"]);
    assert!(k_followed < k, "{k} switches, {k_followed} with the hint");
}

#[test]
fn the_many_switches_hint_where_the_rounds_stopped_on_their_own_helps_too() {
    let dir = tempfile::tempdir().unwrap();
    // A U section (`bench --random 48 --random-seed 2`, part 30): 7
    // switches at defaults, and the widening rounds stop before the budget
    // (12,120 of 20,000 iterations); following the note gives 5. (The
    // notched block this test first used, part 45, now plans in its proven
    // fewest switches at defaults, and a proven plan gets no note.) Going
    // on to the same budget gave fewer on none of the parts of draws 1, 2
    // and 7 where the note was printed, so the note does not offer that.
    many_switches_hint_helps(&family_file(&dir, 2, 30), 20_000);
}

#[test]
fn the_many_switches_hint_after_a_spent_budget_a_larger_one_gives_fewer_switches() {
    let dir = tempfile::tempdir().unwrap();
    // A U section (draw 1, part 42): 13 switches after 2,000 iterations,
    // 11 with ten times as many.
    many_switches_hint_helps(&family_file(&dir, 1, 42), 2_000);
}

#[test]
fn the_more_pushers_hint_is_printed_where_more_faces_give_fewer_switches() {
    let dir = tempfile::tempdir().unwrap();
    // The suite's U-channel with every usable face but its base (face 0)
    // as an explicit pusher: the hint says that `[auto_pushers]` would
    // add a usable face, and with every face a pusher the plan has fewer
    // switches (34 against 16 when this test was written).
    let text = common::example("hard/u-channel");
    let all = fixtureless::io::LoadedTask::from_toml_str(&text, "u.toml").unwrap();
    let start = text
        .find("[auto_pushers]")
        .expect("the U-channel's [auto_pushers]");
    let end = text[start..]
        .find("\n\n")
        .map_or(text.len(), |e| start + e + 1);
    let mut few = format!("{}{}", &text[..start], &text[end..]);
    let base = all.task.pusher_index("face-0").unwrap();
    let usable = all.task.usable_pushers();
    assert!(usable.contains(&base) && usable.len() > 2);
    for &j in usable.iter().filter(|&&j| j != base) {
        let p = &all.task.pushers[j];
        let c = p.contacts();
        few.push_str(&format!(
            "\n[[pusher]]\nname = \"{}\"\na = [{}, {}]\nb = [{}, {}]\nfriction = {}\n",
            p.name(),
            c[0][0],
            c[0][1],
            c[1][0],
            c[1][1],
            p.friction()
        ));
    }
    let few_path = dir.path().join("few.toml");
    std::fs::write(&few_path, few).unwrap();
    let all_path = dir.path().join("all.toml");
    std::fs::write(&all_path, &text).unwrap();
    let budget = ["--time-limit", "600", "--max-iterations", "20000"];
    let with = |p: &std::path::Path| {
        let mut a = vec!["plan", p.to_str().unwrap()];
        a.extend(budget);
        switches(&a)
    };
    let (k, err) = with(&few_path);
    assert!(
        err.contains("more pushers (`[auto_pushers] edges = true` makes every face one: 1 more would be usable)"),
        "{k} switches: {err}"
    );
    let (k_followed, _) = with(&all_path);
    assert!(k_followed < k, "{k} switches, {k_followed} with the hint");
}

#[test]
fn no_more_pushers_hint_where_no_other_face_could_be_used() {
    // The T's other faces cannot rest on the ledge: more pushers would not
    // help, so the unsolved note does not offer them.
    let o = run(&[
        "plan",
        "examples/tasks/t-shape.toml",
        "--max-iterations",
        "3",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("What may help: a larger budget"), "{err}");
    assert!(!err.contains("more pushers"), "{err}");
}

#[test]
fn the_unsolved_hint_a_larger_budget_solves_it() {
    let t = "examples/tasks/t-shape.toml";
    let o = run(&["plan", t, "--max-iterations", "3"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("a larger budget (--max-iterations"), "{err}");
    let o = run(&["plan", t, "--max-iterations", "20000"]);
    assert!(o.status.success());
}

#[test]
fn a_plan_at_its_proven_minimum_gets_no_hint() {
    let o = run(&["plan", "examples/tasks/t-shape.toml"]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("1 pusher switch (proven minimum)"), "{out}");
    assert!(!String::from_utf8_lossy(&o.stderr).contains("may help"));
}

#[test]
fn a_plan_of_many_switches_at_its_proven_minimum_gets_no_budget_hint() {
    // The notched block of draw 2, part 45: 4 switches, which the pad's
    // own bound proves the fewest. The many-switches note offered ten
    // times the budget there, and that gave 4 again.
    let dir = tempfile::tempdir().unwrap();
    let task = family_file(&dir, 2, 45);
    let args = ["--time-limit", "600", "--max-iterations", "20000"];
    let o = run(&[&["plan", task.as_str()][..], &args[..]].concat());
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("4 pusher switches (proven minimum)"), "{out}");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("What may help"), "{err}");
}

#[test]
fn bench_reference_records_best_known_plans_and_gap_to_reads_them() {
    let dir = tempfile::tempdir().unwrap();
    let refs = dir.path().join("refs.json");
    let task = "examples/tasks/hard/trapezoid-all-faces.toml";
    let o = run(&[
        "bench",
        task,
        "--seeds",
        "1",
        "--reference",
        refs.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(
        out.contains("best known") && out.contains("At the best known: 1/1"),
        "{out}"
    );
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&refs).unwrap()).unwrap();
    let e = &v["tasks"][0];
    assert_eq!(e["task"], "trapezoid-all-faces");
    assert_eq!(e["switches"], 1);
    let o = run(&[
        "bench",
        task,
        "--seeds",
        "1",
        "--gap-to",
        refs.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("At the best known: 1/1"));
    // A missing file to compare with is an error naming the flag.
    let o = run(&["bench", task, "--seeds", "1", "--gap-to", "no-such.json"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--gap-to"));
}

#[test]
fn the_narrower_ledge_hint_gives_fewer_switches_and_solves_what_was_not() {
    // Draw 2's Z section, part 17: its web faces fit the default ledge
    // exactly, a flange flush beside it, so the side clearance leaves
    // them out; `check` names the width that holds them clear, and with
    // it the plan is shorter (75 → 32 switches on seed 1 when measured);
    // the plan's note points there.
    let dir = tempfile::tempdir().unwrap();
    let task = family_file(&dir, 2, 17);
    let o = run(&["check", &task]);
    let out = String::from_utf8_lossy(&o.stdout);
    let at = out.find("on a ledge ").expect("a width named");
    let w = out[at + 11..].split(' ').next().unwrap().to_string();
    let text = std::fs::read_to_string(&task).unwrap();
    let narrow = dir.path().join("narrow.toml");
    std::fs::write(
        &narrow,
        text.replace("[task]", &format!("[feature]\nwidth = {w}\n[task]")),
    )
    .unwrap();
    let (default, note) = switches(&["plan", &task]);
    assert!(
        note.contains("or a narrower ledge (on it 2 of them"),
        "{note}"
    );
    let (with_width, _) = switches(&["plan", narrow.to_str().unwrap()]);
    assert!(
        with_width < default,
        "{with_width} with width {w}, {default} without"
    );
    // Seed 3 is not solved without it (nor at ten times the budget), and
    // the unsolved note says so too; with the width it is.
    let o = run(&["plan", &task, "--seed", "3"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("not solved") && err.contains("a narrower ledge"),
        "{err}"
    );
    let o = run(&["plan", narrow.to_str().unwrap(), "--seed", "3"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
