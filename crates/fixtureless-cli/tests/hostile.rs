//! Hostile input, class by class (issue "Hostile input"): invalid input
//! ends with exit 1 and one message naming the file, the field and the
//! problem; an algorithmic outcome is exit 2; never a panic, never exit 0
//! with a wrong, NaN or partial result.

mod common;

use common::{example, repo, run};
use std::path::{Path, PathBuf};
use std::process::Output;

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A clean refusal: exit 1, one `error:` message with every fragment, no
/// panic, nothing on stdout.
fn refused(o: &Output, fragments: &[&str]) {
    let err = stderr(o);
    assert_eq!(
        o.status.code(),
        Some(1),
        "stderr: {err}\nstdout: {}",
        stdout(o)
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(o.stdout.is_empty(), "stdout: {}", stdout(o));
    for f in fragments {
        assert!(err.contains(f), "missing '{f}' in: {err}");
    }
}

struct Dir(tempfile::TempDir);

impl Dir {
    fn new() -> Self {
        Dir(tempfile::tempdir().unwrap())
    }
    fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.0.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

const SQUARE: &str = "square-prism-offset";

fn square_with(from: &str, to: &str) -> String {
    let t = example(SQUARE);
    assert!(t.contains(from), "{from}");
    t.replacen(from, to, 1)
}

/// Class 1: settings outside what the arithmetic carries are refused at
/// validation, naming the setting; `plan` and `render` never reach the RNG.
#[test]
fn extreme_settings_are_refused_with_their_key() {
    let d = Dir::new();
    for (setting, key) in [
        ("theta_range = [-1e308, 1e308]", "planner.theta_range"),
        ("beacon_radius = 1e308", "planner.beacon_radius"),
        ("sample_spread = 1e308", "planner.sample_spread"),
        ("step = 1e300", "planner.step"),
        ("neighbour_radius = 1e308", "planner.neighbour_radius"),
        ("time_limit = 1e300", "planner.time_limit"),
        ("theta_band = 1e308", "planner.theta_band"),
        (
            "samples_per_pusher = 100000000",
            "planner.samples_per_pusher",
        ),
        (
            "improvement_iterations = 9223372036854775807",
            "planner.improvement_iterations",
        ),
    ] {
        let text = format!("{}\n[planner]\n{setting}\n", example(SQUARE));
        let p = d.write("t.toml", &text);
        for cmd in ["check", "plan"] {
            refused(&run(&[cmd, s(&p)]), &["t.toml", key]);
        }
    }
}

/// Class 2: what a small input can ask for is bounded, and refused with a
/// message that names the limit.
#[test]
fn small_inputs_cannot_ask_for_unbounded_memory_or_time() {
    let d = Dir::new();
    let task = repo().join("examples/tasks/square-prism-offset.toml");
    let plan = d.0.path().join("plan.json");
    assert!(run(&["plan", s(&task), "-o", s(&plan)]).status.success());
    let motion = d.0.path().join("m.json");
    refused(
        &run(&[
            "execute",
            s(&task),
            s(&plan),
            "-o",
            s(&motion),
            "--clearance",
            "1e300",
        ]),
        &["--clearance", "1e4"],
    );
    // A two-step plan with an enormous twist: verify rejects it, so neither
    // execute nor render makes a waypoint of it.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    v["steps"][0]["twist"] = serde_json::json!([1e12, 0.0, 0.0]);
    let huge = d.write("huge.json", &v.to_string());
    refused(
        &run(&["execute", s(&task), s(&huge), "-o", s(&motion)]),
        &["huge.json", "does not verify"],
    );
    refused(
        &run(&[
            "render",
            s(&task),
            s(&huge),
            "-o",
            s(&d.0.path().join("p.html")),
        ]),
        &["huge.json"],
    );
    // An endless file is read up to the limit, then refused.
    if Path::new("/dev/zero").exists() {
        refused(&run(&["check", "/dev/zero"]), &["/dev/zero", "16 MiB"]);
        refused(
            &run(&["verify", s(&task), "/dev/zero"]),
            &["/dev/zero", "16 MiB"],
        );
    }
    // Sample counts beyond the limit, and an unparsable one.
    refused(
        &run(&[
            "plan",
            s(&task),
            "--propagation",
            "sampled-dynamics",
            "--samples",
            "10000000",
        ]),
        &["--samples", "1000000"],
    );
    refused(
        &run(&["plan", s(&task), "--samples", "1e9"]),
        &["--samples"],
    );
    // The time limit holds inside one long iteration (a million candidates
    // per pusher take far longer than 0.05 s) of T-RRT* over unit steps
    // (the fewest-switch search off: it would solve the square at once).
    let text = std::fs::read_to_string(&task).unwrap();
    let unit_steps = d.write(
        "unit-steps.toml",
        &format!("{text}\n[planner]\ndirect_connection = false\n"),
    );
    let o = run(&[
        "plan",
        s(&unit_steps),
        "--propagation",
        "sampled-dynamics",
        "--samples",
        "1000000",
        "--time-limit",
        "0.05",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "time_budget_spent");
    assert!(v["stats"]["iterations"].as_u64().unwrap() <= 1, "{v}");
}

/// Class 2: a polygon of 100,000 vertices validates (the simplicity test is
/// `O(n log n)`); one more is refused by the vertex limit.
#[test]
fn a_hundred_thousand_vertex_polygon_validates_and_more_are_refused() {
    let task = |n: usize| {
        // Bottom face flat, the top a gentle wave of n − 2 vertices.
        let mut poly = vec!["[-50, -12.5]".to_string(), "[50, -12.5]".to_string()];
        for k in 0..n - 2 {
            let x = 50.0 - 100.0 * k as f64 / (n - 3) as f64;
            let z = 12.5 + 0.5 * (k as f64 * 0.01).sin();
            poly.push(format!("[{x}, {z}]"));
        }
        format!(
            "name = \"wave\"\n[object]\npolygon = [{}]\n[fingers]\nradius = 8\n[[pusher]]\nname = \"bottom\"\na = [-50, -12.5]\nb = [50, -12.5]\nfriction = 0.3\n[task]\nstart = [0, 0, 0]\ngoal = [0, 1, 0]\n",
            poly.join(",")
        )
    };
    let d = Dir::new();
    let p = d.write("wave.toml", &task(100_000));
    let o = run(&["check", s(&p)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("100000 vertices"), "{}", stdout(&o));
    let p = d.write("wave.toml", &task(100_001));
    refused(&run(&["check", s(&p)]), &["object.polygon", "100000"]);
}

/// Class 3: usage errors are invalid input (exit 1), with clap's message;
/// help is an answer (exit 0).
#[test]
fn usage_errors_exit_1() {
    let t = "examples/tasks/t-shape.toml";
    for args in [
        vec!["plan", t, "--bogus"],
        vec!["frobnicate"],
        vec!["plan", t, "--seed", "-1"],
        vec!["plan", t, "--seed", "abc"],
        vec!["plan", t, "--propagation", "bogus"],
        vec!["cone", t, "--at", "1,2"],
        vec!["cone", t, "--at=1e308,0,0", "--json"],
        vec!["bench", "--threads", "0"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("error"), "{args:?}");
        assert!(!stderr(&o).contains("panicked"));
        assert!(o.stdout.is_empty(), "{args:?}");
    }
    assert_eq!(run(&["--help"]).status.code(), Some(0));
    assert_eq!(run(&["plan", "--help"]).status.code(), Some(0));
}

/// Class 4: nothing is silently dropped or taken for something else.
#[test]
fn extra_elements_and_impossible_values_are_refused() {
    let d = Dir::new();
    let cases = [
        ("start = [0, 0, 0]", "start = [0, 0, 0, \"junk\"]", "start"),
        (
            "start = [0, 0, 0]",
            "start = [0, 0, 0, 7]",
            "exactly 3 numbers",
        ),
        ("[50, 12.5],", "[50, 12.5, 7],", "exactly 2 numbers"),
        ("goal = [20, 0, 0]", "goal = [20, 0, -1e308]", "task.goal"),
        (
            "mass = 0.202",
            "mass = 0.202\ncenter_of_mass = [500, 0]",
            "object.center_of_mass",
        ),
    ];
    for (from, to, frag) in cases {
        let p = d.write("t.toml", &square_with(from, to));
        refused(&run(&["check", s(&p)]), &["t.toml", frag]);
    }
    // Unknown fields in a plan file are refused like those of a task file.
    let task = repo().join("examples/tasks/square-prism-offset.toml");
    let plan = d.0.path().join("plan.json");
    run(&["plan", s(&task), "-o", s(&plan)]);
    let text = std::fs::read_to_string(&plan).unwrap();
    let extra = d.write(
        "extra.json",
        &text.replacen("\"seed\"", "\"sneaky\": 1, \"seed\"", 1),
    );
    refused(
        &run(&["verify", s(&task), s(&extra)]),
        &["extra.json", "unknown field `sneaky`"],
    );
    // A sampled-dynamics plan whose parameters are not the task's fails
    // verification.
    let sampled = d.0.path().join("sampled.json");
    let o = run(&[
        "plan",
        s(&task),
        "--propagation",
        "sampled-dynamics",
        "--samples",
        "10",
        "-o",
        s(&sampled),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&sampled).unwrap()).unwrap();
    v["parameters"] = serde_json::json!({"mass": 0.0, "grasp_force": 0.0, "finger_friction": 0.0});
    let zero = d.write("zero.json", &v.to_string());
    let o = run(&["verify", s(&task), s(&zero)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).contains("parameters"), "{}", stdout(&o));
    v["parameters"] = serde_json::json!({"mass": 1.0, "grasp_force": 15.0, "finger_friction": 0.8});
    let other = d.write("other.json", &v.to_string());
    let o = run(&["verify", s(&task), s(&other)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stdout(&o).contains("but the task gives 0.202 kg"),
        "{}",
        stdout(&o)
    );
}

/// Class 5: the message blames the right thing.
#[test]
fn messages_name_the_right_field_or_flag() {
    let d = Dir::new();
    let p = d.write(
        "t.toml",
        &format!("{}\n[planner]\nmax_iterations = -1\n", example(SQUARE)),
    );
    refused(
        &run(&["check", s(&p)]),
        &["t.toml: planner.max_iterations:"],
    );
    let p = d.write(
        "t.toml",
        &format!("{}\n[planner]\nsamples_per_pusher = 0\n", example(SQUARE)),
    );
    let o = run(&["plan", s(&p), "--propagation", "sampled-dynamics"]);
    refused(&o, &["planner.samples_per_pusher"]);
    assert!(
        !stderr(&o).contains("--samples-per-pusher"),
        "{}",
        stderr(&o)
    );
    let p = d.write(
        "t.toml",
        &square_with("[fingers]", "characteristic_length = 1e-9\n[fingers]"),
    );
    let o = run(&["check", s(&p)]);
    refused(&o, &["object.characteristic_length"]);
    assert!(!stderr(&o).contains("friction"), "{}", stderr(&o));
    let p = d.write(
        "t.toml",
        &square_with(
            "polygon = [[-50, -12.5], [50, -12.5], [50, 12.5], [-50, 12.5]]",
            "polygon = [[-5e199, -12.5], [5e199, -12.5], [5e199, 12.5], [-5e199, 12.5]]",
        ),
    );
    let o = run(&["check", s(&p)]);
    refused(&o, &["object.polygon[0]", "±1000000 mm"]);
    assert!(!stderr(&o).contains("zero area"));
    let task = repo().join("examples/tasks/square-prism-offset.toml");
    let plan = d.0.path().join("plan.json");
    run(&["plan", s(&task), "-o", s(&plan)]);
    refused(
        &run(&["sweep", s(&task), s(&plan), "--mass", "nan"]),
        &["--mass", "NaN"],
    );
    let motion = d.0.path().join("m.json");
    refused(
        &run(&[
            "execute",
            s(&task),
            s(&plan),
            "-o",
            s(&motion),
            "--speed",
            "-2",
        ]),
        &["--speed"],
    );
}

/// Class 6: values whose arithmetic would overflow are refused, scaled
/// directions are directions, and nothing non-finite is printed.
#[test]
fn overflow_is_never_taken_for_an_answer() {
    let d = Dir::new();
    for n in ["[0, 1e-200]", "[0, 1e200]"] {
        let p = d.write(
            "t.toml",
            &example(SQUARE).replace("[task]", &format!("[[pusher]]\nname = \"tip\"\npoint = [0, -12.5]\nnormal = {n}\nfriction = 0.5\n[task]")),
        );
        let o = run(&["check", s(&p)]);
        assert!(o.status.success(), "{n}: {}", stderr(&o));
        assert!(
            stdout(&o).contains("point (0.000, -12.500), normal (0.000, 1.000)"),
            "{}",
            stdout(&o)
        );
    }
    for (from, to, frag) in [
        ("mass = 0.202", "mass = 1e200", "object.mass"),
        (
            "grasp_force = 15.0",
            "grasp_force = 1e300",
            "fingers.grasp_force",
        ),
        (
            "[task]",
            "[feature]\nposition = [1e300, 0]\n[task]",
            "feature.position",
        ),
        (
            "[task]",
            "[feature]\nwidth = 1e300\n[task]",
            "feature.width",
        ),
        ("radius = 8.0", "radius = 1e300", "fingers.radius"),
    ] {
        let p = d.write("t.toml", &square_with(from, to));
        refused(&run(&["check", s(&p)]), &["t.toml", frag]);
    }
    refused(
        &run(&[
            "cone",
            "examples/tasks/t-shape.toml",
            "--at=1e308,0,0",
            "--json",
        ]),
        &["--at"],
    );
    // A sweep's figures are finite numbers.
    let task = repo().join("examples/tasks/t-shape.toml");
    let plan = d.0.path().join("plan.json");
    run(&["plan", s(&task), "-o", s(&plan)]);
    let o = run(&[
        "sweep",
        s(&task),
        s(&plan),
        "--json",
        "--mass",
        "1e-6,1e4",
        "--grasp-force",
        "1e-6,1e6",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        !stdout(&o).contains("null") && !stdout(&o).contains("NaN"),
        "{}",
        stdout(&o)
    );
}

/// Class 7: commands that act on a plan verify it first and refuse with
/// verify's faults.
#[test]
fn execute_render_and_sweep_refuse_plans_that_verify_rejects() {
    let d = Dir::new();
    let g = "crates/fixtureless-cli/tests/golden/plans";
    let t = "examples/tasks/t-shape.toml";
    let sq = "examples/tasks/square-prism-offset.toml";
    let out = d.0.path().join("out");
    for (task, plan, fault) in [
        (sq, format!("{g}/t-shape.json"), "is for task \"t-shape\""),
        (t, format!("{g}/t-broken-chain.json"), "chain is broken"),
        (t, format!("{g}/t-bad-twist.json"), "is not log"),
        (t, format!("{g}/t-off-goal.json"), "from the goal"),
        (t, format!("{g}/t-unsolved.json"), "not solved"),
    ] {
        for args in [
            vec!["execute", task, &plan, "-o", s(&out)],
            vec!["render", task, &plan, "-o", &format!("{}.svg", s(&out))],
            vec!["sweep", task, &plan],
        ] {
            refused(&run(&args), &[&plan, "does not verify", fault]);
        }
    }
    assert!(!out.exists());
}

/// Class 8: names with control characters are refused, in task files and
/// in plan files.
#[test]
fn control_characters_in_names_are_refused() {
    let d = Dir::new();
    let p = d.write(
        "t.toml",
        &example(SQUARE).replacen("name = \"left\"", "name = \"le\\u001b[2Jft\"", 1),
    );
    let o = run(&["check", s(&p)]);
    refused(&o, &["t.toml", "pusher[0].name", "control characters"]);
    assert!(!stderr(&o).contains('\u{1b}'));
    let p = d.write(
        "t.toml",
        &example(SQUARE).replacen("name = \"square-prism-offset\"", "name = \"a\\nb\"", 1),
    );
    refused(&run(&["check", s(&p)]), &["t.toml", "name"]);
    let task = repo().join("examples/tasks/square-prism-offset.toml");
    let plan = d.0.path().join("plan.json");
    run(&["plan", s(&task), "-o", s(&plan)]);
    let text = std::fs::read_to_string(&plan)
        .unwrap()
        .replace("\"left\"", "\"le\\u001bft\"");
    let bad = d.write("bad.json", &text);
    let o = run(&["verify", s(&task), s(&bad)]);
    refused(&o, &["bad.json", "control characters"]);
    assert!(!stderr(&o).contains('\u{1b}'));
}
