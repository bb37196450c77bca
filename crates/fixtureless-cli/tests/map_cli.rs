//! `fixtureless map` (the regrasp atlas) and `plan --goal`, as a user runs
//! them: the JSON contract, cell order, determinism across thread counts,
//! invalid and unsolved cells, and every solved plan certified.

mod common;

use common::run;
use serde_json::Value;
use std::path::Path;

fn map(dir: &Path, name: &str, extra: &[&str]) -> Value {
    let out = dir.join(name);
    let mut args = vec![
        "map",
        "examples/tasks/t-shape.toml",
        "--x",
        "0:25:6",
        "--z",
        "0:17.5:3",
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.starts_with("atlas of t-shape: "), "{stdout}");
    // Not a terminal: no progress bar on stderr.
    assert!(!String::from_utf8_lossy(&o.stderr).contains("cells,"));
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

fn keys(v: &Value) -> Vec<&str> {
    v.as_object().unwrap().keys().map(String::as_str).collect()
}

/// The atlas without its timings and thread count.
fn untimed(mut v: Value) -> Value {
    v["stats"]["wall_s"] = Value::Null;
    v["stats"]["threads"] = Value::Null;
    for c in v["cells"].as_array_mut().unwrap() {
        c["plan_time_s"] = Value::Null;
        if c["plan"].is_object() {
            c["plan"]["stats"]["plan_time_s"] = Value::Null;
        }
    }
    v
}

#[test]
fn the_atlas_json_has_exactly_the_contract_shape_and_order() {
    let dir = tempfile::tempdir().unwrap();
    let v = map(dir.path(), "a.json", &["--seeds", "2"]);
    assert_eq!(
        keys(&v),
        ["task", "start", "axes", "seeds", "cells", "stats"]
    );
    assert_eq!(v["task"], "t-shape");
    assert_eq!(v["start"], serde_json::json!([0.0, 0.0, 0.0]));
    assert_eq!(keys(&v["axes"]), ["x", "z", "theta"]);
    assert_eq!(
        v["axes"]["x"],
        serde_json::json!([0.0, 5.0, 10.0, 15.0, 20.0, 25.0])
    );
    assert_eq!(v["axes"]["z"], serde_json::json!([0.0, 8.75, 17.5]));
    // θ defaults to the task goal's angle.
    assert_eq!(v["axes"]["theta"], serde_json::json!([0.0]));
    assert_eq!(v["seeds"], 2);
    assert_eq!(
        keys(&v["stats"]),
        [
            "cells",
            "solved",
            "not_solved",
            "invalid",
            "wall_s",
            "threads"
        ]
    );
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 18);
    assert_eq!(v["stats"]["cells"], 18);
    let mut k = 0;
    for x in [0.0, 5.0, 10.0, 15.0, 20.0, 25.0] {
        for z in [0.0, 8.75, 17.5] {
            let c = &cells[k];
            assert_eq!(
                keys(c),
                [
                    "goal",
                    "status",
                    "seed",
                    "pusher_switches",
                    "pushes",
                    "plan_time_s",
                    "plan",
                    "reason"
                ]
            );
            assert_eq!(c["goal"], serde_json::json!([x, z, 0.0]), "cell {k}");
            k += 1;
        }
    }
    let count = |s: &str| cells.iter().filter(|c| c["status"] == s).count();
    assert_eq!(
        count("solved"),
        v["stats"]["solved"].as_u64().unwrap() as usize
    );
    assert_eq!(
        count("invalid-goal"),
        v["stats"]["invalid"].as_u64().unwrap() as usize
    );
    assert!(count("solved") >= 8 && count("invalid-goal") >= 4);
    for c in cells {
        match c["status"].as_str().unwrap() {
            "solved" => {
                assert!(c["reason"].is_null() && c["plan"]["solved"] == true);
                assert_eq!(c["pushes"], c["plan"]["steps"].as_array().unwrap().len());
                assert_eq!(c["pusher_switches"], c["plan"]["pusher_switches"]);
                assert!(c["seed"] == 1 || c["seed"] == 2);
            }
            "invalid-goal" => {
                assert!(c["plan"].is_null() && c["seed"].is_null());
                assert!(c["reason"].as_str().unwrap().contains("does not fit"));
            }
            other => panic!("unexpected status {other}"),
        }
    }
}

#[test]
fn the_atlas_is_the_same_on_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let one = map(dir.path(), "1.json", &["--threads", "1", "--seeds", "2"]);
    let two = map(dir.path(), "2.json", &["--threads", "2", "--seeds", "2"]);
    assert_eq!(one["stats"]["threads"], 1);
    assert_eq!(two["stats"]["threads"], 2);
    assert_eq!(untimed(one), untimed(two));
}

#[test]
fn a_tiny_budget_gives_not_solved_cells_beside_invalid_ones() {
    let dir = tempfile::tempdir().unwrap();
    let v = map(dir.path(), "t.json", &["--max-iterations", "2"]);
    let cells = v["cells"].as_array().unwrap();
    let not_solved: Vec<&Value> = cells
        .iter()
        .filter(|c| c["status"] == "not-solved")
        .collect();
    assert!(!not_solved.is_empty());
    assert!(cells.iter().any(|c| c["status"] == "invalid-goal"));
    assert_eq!(v["stats"]["not_solved"], not_solved.len());
    for c in not_solved {
        assert!(
            c["reason"].as_str().unwrap().contains("iteration budget"),
            "{c}"
        );
        assert_eq!(c["plan"]["solved"], false);
        assert!(c["plan"]["closest"].is_array());
        assert!(c["pusher_switches"].is_null() && c["pushes"].is_null());
    }
}

#[test]
fn every_solved_cell_verifies_against_its_goal() {
    let dir = tempfile::tempdir().unwrap();
    let v = map(dir.path(), "v.json", &[]);
    let mut checked = 0;
    for (k, c) in v["cells"].as_array().unwrap().iter().enumerate() {
        if c["status"] != "solved" {
            continue;
        }
        let plan = dir.path().join(format!("cell-{k}.json"));
        std::fs::write(&plan, serde_json::to_string(&c["plan"]).unwrap()).unwrap();
        let g = c["goal"].as_array().unwrap();
        let goal = format!("{},{},{}", g[0], g[1], g[2]);
        let o = run(&[
            "verify",
            "examples/tasks/t-shape.toml",
            plan.to_str().unwrap(),
            "--goal",
            &goal,
        ]);
        assert!(
            o.status.success(),
            "cell {k}: {}",
            String::from_utf8_lossy(&o.stdout)
        );
        checked += 1;
    }
    assert!(checked >= 8);
}

#[test]
fn regions_give_every_cell_its_box_and_plans_that_end_in_it() {
    let dir = tempfile::tempdir().unwrap();
    let points = map(dir.path(), "p.json", &[]);
    let v = map(dir.path(), "r.json", &["--regions"]);
    let solved = |v: &Value| v["stats"]["solved"].as_u64().unwrap();
    assert!(solved(&v) >= solved(&points));
    for c in v["cells"].as_array().unwrap() {
        let r = &c["goal_region"];
        assert_eq!(keys(r), ["x", "z", "theta"]);
        let g = c["goal"].as_array().unwrap();
        let x = r["x"].as_array().unwrap();
        assert!(x[0].as_f64() <= g[0].as_f64() && g[0].as_f64() <= x[1].as_f64());
        if c["status"] == "solved" {
            if let Some(last) = c["plan"]["steps"].as_array().unwrap().last() {
                let to = last["to"][0].as_f64().unwrap();
                let tol = 0.5; // the task's position tolerance, mm
                assert!(x[0].as_f64().unwrap() - tol <= to && to <= x[1].as_f64().unwrap() + tol);
            }
        }
    }
    // Each solved cell's plan verifies against its own region, given as
    // `verify --goal-region` spells it.
    let mut verified = 0;
    for (k, c) in v["cells"].as_array().unwrap().iter().enumerate() {
        if c["status"] != "solved" {
            continue;
        }
        let plan = dir.path().join(format!("region-{k}.json"));
        std::fs::write(&plan, serde_json::to_string(&c["plan"]).unwrap()).unwrap();
        let r = &c["goal_region"];
        let range = |a: &str| format!("{}:{}", r[a][0], r[a][1]);
        let region = format!("{},{},{}", range("x"), range("z"), range("theta"));
        let o = run(&[
            "verify",
            "examples/tasks/t-shape.toml",
            plan.to_str().unwrap(),
            "--goal-region",
            &region,
        ]);
        assert!(
            o.status.success(),
            "cell {k}: {}",
            String::from_utf8_lossy(&o.stdout)
        );
        verified += 1;
    }
    assert!(verified >= 2, "{verified} region cells verified");
    // Without --regions the cells have no goal_region.
    assert!(points["cells"][0].get("goal_region").is_none());
    // A region of more than a turn is refused, naming the flag.
    let o = run(&[
        "map",
        "examples/tasks/t-shape.toml",
        "--x",
        "0:1:2",
        "--z",
        "0:1:2",
        "--theta",
        "-1000:1000:2",
        "--regions",
        "-o",
        "/dev/null",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--regions: "));
}

#[test]
fn bad_grids_name_the_flag() {
    for (flag, value, needle) in [
        ("--x", "0:25", "MIN:MAX:N"),
        ("--z", "5:0:3", "--z: MAX (0) is below MIN (5)"),
        ("--x", "0:1:0", "--x: N must be from 1"),
        ("--theta", "0:0:4", "--theta: 4 points need MAX > MIN"),
    ] {
        let mut args = vec!["map", "examples/tasks/t-shape.toml", "-o", "/dev/null"];
        for f in ["--x", "--z"] {
            if f != flag {
                args.extend_from_slice(&[f, "0:1:2"]);
            }
        }
        args.extend_from_slice(&[flag, value]);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{flag} {value}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{flag} {value}: {err}");
    }
}

#[test]
fn plan_goal_overrides_the_task_goal() {
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("p.json");
    let o = run(&[
        "plan",
        "examples/tasks/t-shape.toml",
        "--goal",
        "20,15,0",
        "-o",
        plan.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let ok = run(&[
        "verify",
        "examples/tasks/t-shape.toml",
        plan.to_str().unwrap(),
        "--goal",
        "20,15,0",
    ]);
    assert!(ok.status.success());
    // Against the file's own goal it ends elsewhere.
    let bad = run(&[
        "verify",
        "examples/tasks/t-shape.toml",
        plan.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2));
    // A goal where the pad does not fit is invalid input, exit 1, as from
    // the task file (issue 21).
    let off = run(&[
        "plan",
        "examples/tasks/t-shape.toml",
        "--goal",
        "45,30,0",
        "--json",
    ]);
    assert_eq!(off.status.code(), Some(1));
    assert!(off.stdout.is_empty());
    assert!(String::from_utf8_lossy(&off.stderr)
        .contains("--goal [45.000, 30.000, 0.000°]: the finger pad"));
    let bad_flag = run(&["plan", "examples/tasks/t-shape.toml", "--goal", "1,2"]);
    assert_eq!(bad_flag.status.code(), Some(1));
}

#[test]
fn the_atlas_figure_has_a_cell_per_goal_and_a_legend() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("a.svg");
    let v = map(
        dir.path(),
        "s.json",
        &[
            "--theta",
            "0:10:2",
            "--max-iterations",
            "2",
            "--svg",
            svg.to_str().unwrap(),
        ],
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("the figure is XML");
    let cells: Vec<roxmltree::Node> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("cell"))
        .collect();
    assert_eq!(cells.len(), 36);
    assert_eq!(v["cells"].as_array().unwrap().len(), 36);
    for (k, c) in v["cells"].as_array().unwrap().iter().enumerate() {
        let node = cells
            .iter()
            .find(|n| n.attribute("data-k") == Some(&k.to_string()))
            .unwrap_or_else(|| panic!("cell {k} not drawn"));
        assert_eq!(node.attribute("data-status"), c["status"].as_str());
        if c["status"] == "not-solved" {
            assert_eq!(node.attribute("fill"), Some("url(#hatch)"));
        }
    }
    let legend = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("legend"))
        .expect("a legend");
    let labels: Vec<&str> = legend.descendants().filter_map(|n| n.text()).collect();
    for want in [
        "0 switches",
        "1 switch",
        "2 switches",
        "3 switches",
        "not solved",
        "pad does not fit",
    ] {
        assert!(labels.contains(&want), "{labels:?}");
    }
    // Each panel is framed with ticks in mm.
    let axes = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("axes"))
        .count();
    assert_eq!(axes, 2);
    assert!(doc
        .descendants()
        .any(|n| n.attribute("class") == Some("start")));
}

#[test]
fn atlas_panels_wrap_and_the_legend_names_every_count_drawn() {
    // Seven angles: three panels to a row, not a 2920 px strip (issue 21).
    use fixtureless::atlas::{atlas, AtlasOptions, Axis, Grid};
    let l = fixtureless::examples::load_or_built_in("u-channel".as_ref()).unwrap();
    let task = std::sync::Arc::new(l.task);
    let grid = Grid {
        x: Axis::new(-30.0, 30.0, 7, "x").unwrap(),
        z: Axis::new(-20.0, 20.0, 5, "z").unwrap(),
        theta: Axis::angle(-90.0, 90.0, 7, "theta").unwrap(),
    };
    let a = atlas(
        &task,
        &l.settings,
        &grid,
        1,
        &AtlasOptions::default(),
        &|_| {},
    )
    .unwrap();
    let svg = fixtureless::render::atlas_svg(&task, &a);
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let root = doc.root_element();
    let width: f64 = root.attribute("width").unwrap().parse().unwrap();
    let height: f64 = root.attribute("height").unwrap().parse().unwrap();
    assert!(
        width <= 1400.0 && height > 3.0 * 360.0,
        "{width} × {height}"
    );
    // The legend reaches the most switches any drawn plan has.
    let most = a
        .cells
        .iter()
        .filter_map(|c| c.outcome.as_ref().filter(|o| o.status.is_solved()))
        .map(|o| o.plan.pusher_switches())
        .max()
        .unwrap();
    assert!(most > 3, "the U-channel has plans of more than 3 switches");
    let legend = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("legend"))
        .unwrap();
    let labels: Vec<&str> = legend.descendants().filter_map(|n| n.text()).collect();
    let top = match most {
        4..=6 => "4–6 switches",
        7..=10 => "7–10 switches",
        _ => "11 or more",
    };
    assert!(labels.contains(&top), "{most}: {labels:?}");
    // Every legend entry lies inside the page.
    for n in legend
        .descendants()
        .filter(|n| n.tag_name().name() == "text")
    {
        let x: f64 = n.attribute("x").unwrap().parse().unwrap();
        let y: f64 = n.attribute("y").unwrap().parse().unwrap();
        assert!(x < width && y < height, "{:?} at {x}, {y}", n.text());
    }
}
