//! Replays the fuzzers' seed corpus and every input that ever crashed them
//! (`fuzz/seeds/`, `fuzz/regressions/`) through the fuzz targets' checks,
//! so a crash once found stays fixed. The task-file seeds also include the
//! built-in tasks (`tasks/`) and the CLI's bad task files (`crates/fixtureless-cli/tests/golden/bad/`), kept
//! there once and read from there by the fuzzer too.

#[path = "fuzz_checks/mod.rs"]
mod checks;

use std::path::PathBuf;

fn inputs(target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz"));
    let mut out = Vec::new();
    let mut dirs = vec![
        root.join("seeds").join(target),
        root.join("regressions").join(target),
    ];
    if target == "task_file" {
        dirs.push(root.join("../tasks"));
        dirs.push(root.join("../tasks/hard"));
        dirs.push(root.join("../../fixtureless-cli/tests/golden/bad"));
    }
    for d in dirs {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                continue;
            }
            let bytes = std::fs::read(&p).unwrap();
            out.push((p, bytes));
        }
    }
    out.sort();
    out
}

#[test]
fn task_file_seeds_and_regressions_pass() {
    let inputs = inputs("task_file");
    assert!(inputs.len() >= 30, "the seed corpus is missing");
    for (p, bytes) in inputs {
        eprintln!("{}", p.display());
        checks::task_file(&bytes);
    }
}

#[test]
fn plan_file_seeds_and_regressions_pass() {
    let inputs = inputs("plan_file");
    assert!(inputs.len() >= 3, "the seed corpus is missing");
    for (p, bytes) in inputs {
        eprintln!("{}", p.display());
        checks::plan_file(&bytes);
    }
}
