//! Golden tests: the CLI's contracts (`plan --json`, `cone --json`,
//! `execute`'s motion.json, `verify`, `check`, `sweep --json` and the messages
//! of bad input) byte for byte, against files in `tests/golden/expected/`.
//!
//! The only thing normalised is wall-clock time (`"plan_time_s"` in JSON and
//! the `in … ms` of the human plan summary). To re-record after an intended
//! change of output: `GOLDEN_BLESS=1 cargo test -p fixtureless-cli --test golden`,
//! then review the diff.

mod common;

use common::{bin, repo};
use std::path::Path;

const G: &str = "crates/fixtureless-cli/tests/golden";

/// `(name, args)`; `@out` is replaced by a fresh output file whose content
/// is part of the expectation.
fn cases() -> Vec<(String, Vec<String>)> {
    let mut cases: Vec<(String, Vec<String>)> = Vec::new();
    let mut add = |name: &str, args: &[&str]| {
        cases.push((
            name.to_string(),
            args.iter().map(|a| a.replace("$G", G)).collect(),
        ));
    };
    let examples = [
        "square-prism-offset",
        "rectangular-prism-general",
        "t-shape",
    ];
    for t in examples {
        let task = format!("examples/tasks/{t}.toml");
        for seed in ["1", "2", "7"] {
            add(
                &format!("plan-{t}-seed{seed}"),
                &["plan", &task, "--seed", seed, "--json"],
            );
        }
        add(&format!("plan-human-{t}"), &["plan", &task]);
        add(&format!("check-{t}"), &["check", &task]);
        add(&format!("check-json-{t}"), &["check", &task, "--json"]);
        add(
            &format!("cone-{t}-start"),
            &["cone", &task, "--at=0,0,0", "--json"],
        );
        add(
            &format!("cone-{t}-moved"),
            &["cone", &task, "--at=-5,2,10", "--json"],
        );
        add(
            &format!("cone-human-{t}"),
            &["cone", &task, "--at=3,-1,-20"],
        );
        let plan = format!("$G/plans/{t}.json");
        add(
            &format!("execute-{t}"),
            &["execute", &task, &plan, "-o", "@out"],
        );
        add(
            &format!("execute-slow-{t}"),
            &[
                "execute",
                &task,
                &plan,
                "-o",
                "@out",
                "--speed",
                "2",
                "--clearance",
                "4",
            ],
        );
        add(&format!("verify-{t}"), &["verify", &task, &plan]);
        add(&format!("sweep-{t}"), &["sweep", &task, &plan, "--json"]);
    }
    let sq = "examples/tasks/square-prism-offset.toml";
    let t = "examples/tasks/t-shape.toml";
    add(
        "plan-sampled-square",
        &[
            "plan",
            sq,
            "--propagation",
            "sampled-dynamics",
            "--samples",
            "10",
            "--json",
        ],
    );
    add(
        "plan-unsolved-t",
        &["plan", t, "--max-iterations", "3", "--json"],
    );
    add(
        "verify-sampled-square",
        &["verify", sq, "$G/plans/square-sampled.json"],
    );
    add(
        "sweep-sampled-square",
        &["sweep", sq, "$G/plans/square-sampled.json", "--json"],
    );
    for p in [
        "t-unsolved",
        "t-unknown-pusher",
        "t-broken-chain",
        "t-wrong-cost",
        "t-bad-twist",
        "t-off-goal",
        "garbage",
        "missing",
    ] {
        let plan = format!("$G/plans/{p}.json");
        add(&format!("verify-{p}"), &["verify", t, &plan]);
        add(
            &format!("execute-{p}"),
            &["execute", t, &plan, "-o", "@out"],
        );
        add(&format!("sweep-{p}"), &["sweep", t, &plan]);
        add(
            &format!("render-{p}"),
            &["render", t, &plan, "-o", "@out.svg"],
        );
    }
    add(
        "verify-wrong-task",
        &["verify", sq, "$G/plans/t-shape.json"],
    );
    add(
        "execute-bad-speed",
        &[
            "execute",
            t,
            "$G/plans/t-shape.json",
            "-o",
            "@out",
            "--speed",
            "0",
        ],
    );
    add(
        "sweep-bad-grid",
        &["sweep", t, "$G/plans/t-shape.json", "--mass", "-1"],
    );
    add(
        "sweep-no-mass",
        &["sweep", "$G/base.toml", "$G/plans/t-shape.json"],
    );
    add("plan-bad-flag-value", &["plan", t, "--goal-bias", "2"]);
    add(
        "plan-sampled-without-parameters",
        &[
            "plan",
            "examples/tasks/t-shape.toml",
            "--propagation",
            "sampled-dynamics",
            "--seed",
            "1",
            "--max-iterations",
            "1",
        ],
    );
    add(
        "plan-sampled-missing-grasp-force",
        &[
            "plan",
            "$G/no-params.toml",
            "--propagation",
            "sampled-dynamics",
        ],
    );
    add(
        "cone-bad-output",
        &["cone", t, "--at=0,0,0", "-o", "@out.png"],
    );
    add(
        "render-bad-output",
        &["render", t, "$G/plans/t-shape.json", "-o", "@out.pdf"],
    );
    add(
        "check-missing-file",
        &["check", "$G/bad/does-not-exist.toml"],
    );
    add("check-json-base", &["check", "$G/base.toml", "--json"]);
    add(
        "check-json-bad",
        &["check", "$G/bad/normal-out.toml", "--json"],
    );
    let dir = repo().join(G).join("bad");
    let mut bad: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    bad.sort();
    for f in bad {
        let stem = f.trim_end_matches(".toml").to_string();
        let path = format!("$G/bad/{f}");
        add(&format!("bad-check-{stem}"), &["check", &path]);
        add(&format!("bad-plan-{stem}"), &["plan", &path, "--json"]);
    }
    cases
}

/// Replaces every number after `"plan_time_s": ` with 0, and the time in
/// the human summary's first line.
fn normalise(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.split_inclusive('\n') {
        if let Some(k) = line.find("\"plan_time_s\": ") {
            let head = &line[..k + "\"plan_time_s\": ".len()];
            let rest = &line[head.len()..];
            let end = rest
                .find(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))
                .unwrap_or(rest.len());
            out.push_str(head);
            out.push('0');
            out.push_str(&rest[end..]);
        } else if let (true, Some(a), Some(b)) = (
            line.starts_with("task "),
            line.find(" in "),
            line.find(" ms ("),
        ) {
            out.push_str(&line[..a + 4]);
            out.push_str("<time>");
            out.push_str(&line[b..]);
        } else {
            out.push_str(line);
        }
    }
    out
}

fn record(args: &[String], dir: &Path) -> String {
    let mut out_file = None;
    let args: Vec<String> = args
        .iter()
        .map(|a| {
            if let Some(ext) = a.strip_prefix("@out") {
                let p = dir.join(format!("out{ext}"));
                out_file = Some(p.clone());
                p.display().to_string()
            } else {
                a.clone()
            }
        })
        .collect();
    let o = bin().args(&args).output().unwrap();
    let dir_text = dir.display().to_string();
    let clean = |b: &[u8]| normalise(&String::from_utf8_lossy(b)).replace(&dir_text, "<tmp>");
    let mut s = format!(
        "exit: {:?}\n--- stdout\n{}--- stderr\n{}",
        o.status.code(),
        clean(&o.stdout),
        clean(&o.stderr)
    );
    if let Some(p) = out_file {
        if let Ok(text) = std::fs::read(&p) {
            s.push_str("--- file\n");
            s.push_str(&clean(&text));
        }
    }
    s
}

#[test]
fn cli_outputs_match_the_golden_files() {
    let bless = std::env::var_os("GOLDEN_BLESS").is_some();
    let expected = repo().join(G).join("expected");
    let mut failures = Vec::new();
    let cases = cases();
    for (name, args) in &cases {
        let dir = tempfile::tempdir().unwrap();
        let got = record(args, dir.path());
        let path = expected.join(format!("{name}.txt"));
        if bless {
            std::fs::write(&path, &got).unwrap();
            continue;
        }
        match std::fs::read_to_string(&path) {
            Ok(want) if want == got => {}
            Ok(want) => {
                let line = want
                    .lines()
                    .zip(got.lines())
                    .position(|(a, b)| a != b)
                    .unwrap_or(want.lines().count().min(got.lines().count()));
                failures.push(format!(
                    "{name} ({}): differs at line {}:\n  want: {:?}\n  got:  {:?}",
                    args.join(" "),
                    line + 1,
                    want.lines().nth(line).unwrap_or("<end>"),
                    got.lines().nth(line).unwrap_or("<end>")
                ));
            }
            Err(_) => failures.push(format!("{name}: no golden file {}", path.display())),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} golden cases differ:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

#[test]
fn normalising_only_touches_times() {
    let t =
        "  \"plan_time_s\": 0.00123,\n\"cost\": 2.0\ntask t: solved in 0.885 ms (3 iterations\n";
    assert_eq!(
        normalise(t),
        "  \"plan_time_s\": 0,\n\"cost\": 2.0\ntask t: solved in <time> ms (3 iterations\n"
    );
}
