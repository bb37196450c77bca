//! Helpers shared by the CLI's integration tests.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// The repository's root (tests run the binary from there).
pub fn repo() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The `fixtureless` binary, run from the repository's root.
pub fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_fixtureless"));
    c.current_dir(repo());
    c
}

/// Runs `fixtureless ARGS`.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

/// Runs `fixtureless ARGS` and asserts it succeeded.
pub fn run_ok(args: &[&str]) -> Output {
    let o = run(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

/// The text of `examples/tasks/NAME.toml`.
pub fn example(name: &str) -> String {
    std::fs::read_to_string(repo().join(format!("examples/tasks/{name}.toml"))).unwrap()
}
