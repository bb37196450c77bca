//! `fixtureless import PART -o task.toml` (issue 23): a mesh written here
//! becomes a task file that `check` accepts and that plans; bad flags and
//! hostile files exit 1 naming the problem.

mod common;

use common::{run, run_ok};

/// An ASCII STL of the box [x0, x1] × [y0, y1] × [z0, z1], outward.
fn box_stl(lo: [f64; 3], hi: [f64; 3]) -> String {
    let c = |i: usize| {
        [
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        ]
    };
    // Faces as quads of corner indices, counter-clockwise from outside.
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let mut s = String::from("solid box\n");
    for q in quads {
        for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
            s += "facet normal 0 0 0\n outer loop\n";
            for k in t {
                let v = c(k);
                s += &format!("  vertex {} {} {}\n", v[0], v[1], v[2]);
            }
            s += " endloop\nendfacet\n";
        }
    }
    s + "endsolid box\n"
}

#[test]
fn an_imported_box_checks_and_plans() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("block.stl");
    std::fs::write(&part, box_stl([-30.0, -6.0, -10.0], [30.0, 6.0, 10.0])).unwrap();
    let task = dir.path().join("block.toml");
    let out = run_ok(&[
        "import",
        part.to_str().unwrap(),
        "-o",
        task.to_str().unwrap(),
    ]);
    let out = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.contains("12 triangles") && out.contains("12.000 mm thick"),
        "{out}"
    );
    let text = std::fs::read_to_string(&task).unwrap();
    assert!(
        text.contains("block.stl") && text.contains("thinnest principal axis"),
        "{text}"
    );
    let check = run_ok(&["check", task.to_str().unwrap()]);
    let check = String::from_utf8_lossy(&check.stdout).into_owned();
    assert!(check.contains("area 1200.0 mm²"), "{check}");
    // With the commented example goal put in, it plans and verifies.
    let example = text
        .lines()
        .find_map(|l| l.strip_prefix("# goal = "))
        .and_then(|l| l.split("   #").next())
        .unwrap()
        .to_string();
    let aimed = text.replace(
        &text
            .lines()
            .find(|l| l.starts_with("goal = "))
            .unwrap()
            .to_string(),
        &format!("goal = {example}"),
    );
    std::fs::write(&task, aimed).unwrap();
    let plan = dir.path().join("plan.json");
    run_ok(&[
        "plan",
        task.to_str().unwrap(),
        "-o",
        plan.to_str().unwrap(),
        "-q",
    ]);
    run_ok(&["verify", task.to_str().unwrap(), plan.to_str().unwrap()]);
}

#[test]
fn bad_flags_and_files_exit_1_naming_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("block.stl");
    std::fs::write(&part, box_stl([-30.0, -6.0, -10.0], [30.0, 6.0, 10.0])).unwrap();
    let p = part.to_str().unwrap();
    let out = dir.path().join("t.toml");
    let o = out.to_str().unwrap();
    for (args, want) in [
        (
            vec!["import", p, "-o", o, "--plane", "q=1"],
            "--plane: the axis must be x, y or z",
        ),
        (
            vec!["import", p, "-o", o, "--plane", "y=40"],
            "misses the part",
        ),
        (vec!["import", p, "-o", o, "--density", "-1"], "--density"),
        (
            vec!["import", p, "-o", o, "--pad-radius", "50"],
            "--pad-radius: a pad of radius 50 mm fits nowhere",
        ),
        (vec!["import", "nowhere.stl", "-o", o], "nowhere.stl"),
    ] {
        let r = run(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    assert!(!out.exists(), "nothing written on an error");
}
