//! Which optional test tools this machine has, as cfgs for the integration
//! tests: `have_sim` (the MuJoCo package in `sim/.venv`, or
//! `FIXTURELESS_SIM_PYTHON`) and `have_chromium` (a headless chromium on
//! the `PATH`, or `FIXTURELESS_CHROMIUM`). A test that needs a missing tool
//! is marked ignored with its reason, so `cargo test` shows it in its
//! summary rather than passing it. Under CI (`CI` set) both are assumed:
//! the tests run, and fail if the tool is missing.

use std::path::{Path, PathBuf};

fn main() {
    println!("cargo::rustc-check-cfg=cfg(have_sim)");
    println!("cargo::rustc-check-cfg=cfg(have_chromium)");
    for var in [
        "CI",
        "FIXTURELESS_SIM_PYTHON",
        "FIXTURELESS_CHROMIUM",
        "PATH",
    ] {
        println!("cargo::rerun-if-env-changed={var}");
    }
    let set = |v: &str| std::env::var_os(v).is_some_and(|x| !x.is_empty());
    let ci = set("CI");
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap()).join("../..");
    let venv = root.join("sim/.venv/bin/python");
    // Watch the interpreter once it exists, else the folder it would
    // appear in (small without the venv).
    let watched = if venv.exists() {
        venv.clone()
    } else {
        root.join("sim")
    };
    if watched.exists() {
        println!("cargo::rerun-if-changed={}", watched.display());
    }
    if ci || set("FIXTURELESS_SIM_PYTHON") || venv.is_file() {
        println!("cargo::rustc-cfg=have_sim");
    }
    if ci
        || set("FIXTURELESS_CHROMIUM")
        || on_path(&["chromium", "chromium-browser", "google-chrome"])
    {
        println!("cargo::rustc-cfg=have_chromium");
    }
}

fn on_path(names: &[&str]) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| {
        std::env::split_paths(&paths).any(|d| names.iter().any(|n| Path::new(&d).join(n).is_file()))
    })
}
