//! Replays the fuzzers' seed corpus and every input that ever crashed them
//! (`fuzz/seeds/`, `fuzz/regressions/`) through the fuzz targets' checks,
//! so a crash once found stays fixed.

#[path = "fuzz_checks/mod.rs"]
mod checks;

use std::path::PathBuf;

fn inputs(target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz"));
    let mut out = Vec::new();
    for dir in ["seeds", "regressions"] {
        let d = root.join(dir).join(target);
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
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
    assert!(inputs.len() >= 3, "the seed corpus is missing");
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
