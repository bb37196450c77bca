//! The module layers of docs/design.md §9, checked over the source: no
//! module refers to a layer above its own, and no two top-level modules
//! refer to each other. Every `crate::NAME` path in code (not in comments,
//! not in test modules) counts as a reference.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Layer of each top-level module, bottom first.
const LAYERS: &[(&str, u32)] = &[
    // Mechanics.
    ("error", 0),
    ("limits", 0),
    ("se2", 0),
    ("geometry", 1),
    ("polycone", 1),
    ("contact", 2),
    ("cone", 3),
    ("dynamics", 4),
    // Model.
    ("model", 5),
    // Algorithms.
    ("planner", 6),
    ("verify", 6),
    ("sweep", 6),
    ("execute", 6),
    ("atlas", 6),
    // Presentation and files.
    ("render", 7),
    ("io", 7),
    ("cad", 7),
    ("examples", 8),
];

fn layer(module: &str) -> Option<u32> {
    LAYERS.iter().find(|(m, _)| *m == module).map(|(_, l)| *l)
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The code of a file without comments and test modules.
fn code(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let text = match text.find("#[cfg(test)]") {
        Some(i) => &text[..i],
        None => &text[..],
    };
    text.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The top-level modules `crate::NAME` that `code` refers to.
fn references(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (i, _) in code.match_indices("crate::") {
        let before = code[..i].chars().last();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue; // e.g. `$crate::`
        }
        let rest = &code[i + "crate::".len()..];
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.insert(name);
        }
        // `crate::{a, b}`
        if rest.starts_with('{') {
            let end = rest.find('}').unwrap_or(rest.len());
            for part in rest[1..end].split(',') {
                let n: String = part
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !n.is_empty() {
                    out.insert(n);
                }
            }
        }
    }
    out
}

#[test]
fn no_module_refers_to_a_layer_above_or_to_a_module_that_refers_back() {
    let src = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/src"));
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut faults = Vec::new();
    for f in &files {
        let rel = f.strip_prefix(&src).unwrap();
        if rel
            .file_name()
            .is_some_and(|n| n.to_string_lossy().ends_with("tests.rs"))
        {
            continue;
        }
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "testing" {
            continue;
        }
        let Some(own) = layer(&module) else {
            faults.push(format!(
                "{}: module {module} has no layer in this test",
                rel.display()
            ));
            continue;
        };
        for r in references(&code(f)) {
            if r == module {
                continue;
            }
            match layer(&r) {
                None => faults.push(format!("{}: unknown module crate::{r}", rel.display())),
                Some(l) if l > own => faults.push(format!(
                    "{}: {module} (layer {own}) refers to crate::{r} (layer {l})",
                    rel.display()
                )),
                Some(_) => {
                    graph.entry(module.clone()).or_default().insert(r);
                }
            }
        }
    }
    for (a, targets) in &graph {
        for b in targets {
            if graph.get(b).is_some_and(|t| t.contains(a)) && a < b {
                faults.push(format!("{a} and {b} refer to each other"));
            }
        }
    }
    assert!(faults.is_empty(), "{}", faults.join("\n"));
    // The test sees the references it is meant to (it cannot pass vacuously).
    assert!(graph["planner"].contains("model") && graph["io"].contains("planner"));
}

#[test]
fn the_reference_scanner_reads_grouped_and_inline_paths() {
    let r = references("use crate::{model::Task, se2};\nlet x = crate::dynamics::GRAVITY;");
    let want: BTreeSet<String> = ["model", "se2", "dynamics"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(r, want);
}

#[test]
fn no_source_file_is_over_400_lines() {
    let crates = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let mut files = Vec::new();
    for c in std::fs::read_dir(&crates).unwrap() {
        let src = c.unwrap().path().join("src");
        if src.is_dir() {
            rust_files(&src, &mut files);
        }
    }
    assert!(files.len() > 40, "found only {} files", files.len());
    let long: Vec<String> = files
        .iter()
        .filter_map(|f| {
            let n = std::fs::read_to_string(f).unwrap().lines().count();
            (n > 400).then(|| format!("{}: {n} lines", f.display()))
        })
        .collect();
    assert!(long.is_empty(), "{}", long.join("\n"));
}

/// The variants of `FeatureKind`, read from its definition.
fn feature_kinds(root: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(root.join("src/model/feature/mod.rs")).unwrap();
    let start = text
        .find("pub enum FeatureKind {")
        .expect("FeatureKind is defined");
    let body = &text[start..start + text[start..].find("\n}").unwrap()];
    body.lines()
        .skip(1)
        .map(str::trim)
        .filter(|l| !l.starts_with("//") && !l.starts_with('#') && !l.is_empty())
        .map(|l| l.trim_end_matches(',').to_string())
        .collect()
}

/// Issue 22: a new kind of feature is a change in `model/`, `execute/`,
/// `render/` and the sim scene only. No other module names a kind (a
/// match arm, a constructor, a glob import of them), and no other sim
/// module reads one.
#[test]
fn only_model_execute_render_and_the_scene_match_on_feature_kinds() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let kinds = feature_kinds(root);
    assert_eq!(kinds, vec!["Ledge".to_string()], "{kinds:?}");
    let mut files = Vec::new();
    for dir in ["src", "../fixtureless-cli/src", "../fixtureless-py/src"] {
        rust_files(&root.join(dir), &mut files);
    }
    let allowed = ["src/model/", "src/execute/", "src/render/"];
    let mut found = Vec::new();
    for f in &files {
        let rel = f
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if allowed.iter().any(|a| rel.starts_with(a)) {
            continue;
        }
        let code = code(f);
        for k in &kinds {
            if code.contains(&format!("FeatureKind::{k}")) {
                found.push(format!("{rel}: FeatureKind::{k}"));
            }
        }
        if code.contains("FeatureKind::*") || code.contains("FeatureKind::{") {
            found.push(format!("{rel}: imports the kinds"));
        }
    }
    let sim = root.join("../../sim/fixtureless_sim");
    for e in std::fs::read_dir(&sim).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        if name.ends_with(".py") && name != "scene.py" {
            let text = std::fs::read_to_string(&p).unwrap();
            if text.contains("\"kind\"") || text.contains("'kind'") {
                found.push(format!(
                    "sim/fixtureless_sim/{name}: reads a feature's kind"
                ));
            }
        }
    }
    assert!(
        found.is_empty(),
        "kinds of feature named outside model/, execute/, render/ and the scene: {found:#?}"
    );
    // The scanner sees a kind where one is named.
    assert!(code(&root.join("src/model/feature/mod.rs")).contains("FeatureKind::Ledge"));
}
