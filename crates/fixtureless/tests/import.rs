//! `fixtureless import` on real-shaped files made here (issue 23, items 2
//! and 4): extruded parts with holes written as binary and ASCII STL and
//! as OBJ, sliced back into tasks whose area and centre of mass match the
//! generated parts, which plan, verify and execute; hostile files refused.

use fixtureless::cad::{import, ImportSettings};
use fixtureless::geometry::Polygon;
use fixtureless::io::LoadedTask;
use std::path::{Path, PathBuf};

mod common;
use common::{hausdorff, solved_near_start};

type Ring = Vec<[f64; 2]>;

fn circle(c: [f64; 2], r: f64, n: usize) -> Ring {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

fn signed_area(r: &[[f64; 2]]) -> f64 {
    let n = r.len();
    0.5 * (0..n)
        .map(|i| r[i][0] * r[(i + 1) % n][1] - r[(i + 1) % n][0] * r[i][1])
        .sum::<f64>()
}

/// Convex pieces of a polygon with holes: vertical slabs through every
/// vertex, trapezoids between consecutive boundary crossings.
fn slabs(rings: &[Ring]) -> Vec<Ring> {
    let edges: Vec<([f64; 2], [f64; 2])> = rings
        .iter()
        .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
        .collect();
    let mut xs: Vec<f64> = rings.iter().flatten().map(|p| p[0]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut out = Vec::new();
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let xm = 0.5 * (x0 + x1);
        let mut spans: Vec<(f64, f64, f64)> = edges
            .iter()
            .filter(|(a, b)| a[0].min(b[0]) <= x0 && a[0].max(b[0]) >= x1 && a[0] != b[0])
            .map(|(a, b)| {
                let at = |x: f64| a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]);
                (at(xm), at(x0), at(x1))
            })
            .collect();
        spans.sort_by(|p, q| p.0.total_cmp(&q.0));
        for k in (0..spans.len().saturating_sub(1)).step_by(2) {
            let ((_, b0, b1), (_, t0, t1)) = (spans[k], spans[k + 1]);
            out.push(vec![[x0, b0], [x1, b1], [x1, t1], [x0, t0]]);
        }
    }
    out
}

/// The closed, outward-oriented surface of `rings` (outline first, then
/// holes) extruded from y = y0 to y = y1.
fn extrude(rings: &[Ring], y0: f64, y1: f64) -> Vec<[[f64; 3]; 3]> {
    let p3 = |p: [f64; 2], y: f64| [p[0], y, p[1]];
    let mut tris = Vec::new();
    for (k, r) in rings.iter().enumerate() {
        // Material on the left: the outline counter-clockwise, holes clockwise.
        let mut r = r.clone();
        if (signed_area(&r) > 0.0) != (k == 0) {
            r.reverse();
        }
        for i in 0..r.len() {
            let (p, q) = (r[i], r[(i + 1) % r.len()]);
            tris.push([p3(p, y0), p3(q, y1), p3(q, y0)]);
            tris.push([p3(p, y0), p3(p, y1), p3(q, y1)]);
        }
    }
    for piece in slabs(rings) {
        // Quads with a repeated corner are triangles.
        let mut v = piece.clone();
        v.dedup();
        for i in 1..v.len() - 1 {
            // A counter-clockwise (x, z) triangle faces −y: the bottom.
            tris.push([p3(v[0], y0), p3(v[i], y0), p3(v[i + 1], y0)]);
            tris.push([p3(v[0], y1), p3(v[i + 1], y1), p3(v[i], y1)]);
        }
    }
    tris
}

fn normal(t: &[[f64; 3]; 3]) -> [f32; 3] {
    let (a, b, c) = (t[0], t[1], t[2]);
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-300);
    n.map(|x| (x / l) as f32)
}

fn binary_stl(tris: &[[[f64; 3]; 3]]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend((tris.len() as u32).to_le_bytes());
    for t in tris {
        for x in normal(t) {
            b.extend(x.to_le_bytes());
        }
        for v in t {
            for x in v {
                b.extend((*x as f32).to_le_bytes());
            }
        }
        b.extend([0u8, 0]);
    }
    b
}

fn ascii_stl(tris: &[[[f64; 3]; 3]]) -> String {
    let mut s = String::from("solid part\n");
    for t in tris {
        let n = normal(t);
        s += &format!("facet normal {} {} {}\n outer loop\n", n[0], n[1], n[2]);
        for v in t {
            s += &format!("  vertex {} {} {}\n", v[0] as f32, v[1] as f32, v[2] as f32);
        }
        s += " endloop\nendfacet\n";
    }
    s + "endsolid part\n"
}

fn obj(tris: &[[[f64; 3]; 3]]) -> String {
    let mut s = String::new();
    for t in tris {
        for v in t {
            s += &format!("v {} {} {}\n", v[0] as f32, v[1] as f32, v[2] as f32);
        }
    }
    for k in 0..tris.len() {
        s += &format!("f {} {} {}\n", 3 * k + 1, 3 * k + 2, 3 * k + 3);
    }
    s
}

fn l_bracket() -> Vec<Ring> {
    vec![
        vec![
            [0.0, 0.0],
            [60.0, 0.0],
            [60.0, 16.0],
            [16.0, 16.0],
            [16.0, 60.0],
            [0.0, 60.0],
        ],
        circle([40.0, 8.0], 3.0, 32),
        circle([8.0, 40.0], 3.0, 32),
    ]
}

fn hex_nut() -> Vec<Ring> {
    let hex = (0..6)
        .map(|k| {
            let a = std::f64::consts::PI / 3.0 * k as f64 + std::f64::consts::PI / 6.0;
            let r = 15.0 / (std::f64::consts::PI / 6.0).cos();
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    vec![hex, circle([0.0, 0.0], 6.0, 48)]
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

fn exact(rings: &[Ring]) -> Polygon {
    Polygon::with_holes(rings[0].clone(), rings[1..].to_vec()).unwrap()
}

fn y0_plane() -> ImportSettings {
    ImportSettings {
        plane: Some(([0.0, 1.0, 0.0], [0.0, 0.0, 0.0])),
        ..ImportSettings::default()
    }
}

#[test]
fn binary_and_ascii_stl_and_obj_give_the_parts_area_and_centre() {
    let dir = tempfile::tempdir().unwrap();
    for (name, rings, t) in [
        ("l-bracket", l_bracket(), 16.0),
        ("hex-nut", hex_nut(), 10.0),
    ] {
        let tris = extrude(&rings, -0.5 * t, 0.5 * t);
        let truth = exact(&rings);
        for (file, bytes) in [
            (format!("{name}.stl"), binary_stl(&tris)),
            (format!("{name}-ascii.stl"), ascii_stl(&tris).into_bytes()),
            (format!("{name}.obj"), obj(&tris).into_bytes()),
        ] {
            let path = write(dir.path(), &file, &bytes);
            let part = import(&path, &y0_plane()).unwrap_or_else(|e| panic!("{file}: {e}"));
            assert_eq!(part.holes.len(), rings.len() - 1, "{file}");
            assert!(
                (part.thickness - t).abs() < 1e-4,
                "{file}: {}",
                part.thickness
            );
            let got = Polygon::with_holes(part.outline.clone(), part.holes.clone()).unwrap();
            let rel = (got.area() - truth.area()).abs() / truth.area();
            assert!(
                rel < 1e-3,
                "{file}: area {} against {}",
                got.area(),
                truth.area()
            );
            let (c, e) = (got.centroid(), truth.centroid());
            assert!(
                (c[0] - e[0]).hypot(c[1] - e[1]) < 0.05,
                "{file}: {c:?} against {e:?}"
            );
            let loaded = LoadedTask::from_toml_str(&part.toml, &file).unwrap();
            let com = loaded.task.object.center_of_mass;
            assert!(
                (com[0] - e[0]).hypot(com[1] - e[1]) < 0.05,
                "{file}: {com:?}"
            );
            // The solid's volume gives the mass at aluminium's density.
            let mass = loaded.task.object.mass.unwrap();
            assert!(
                (mass - 2700.0 * truth.area() * t * 1e-9).abs() < 1e-3 * mass,
                "{file}"
            );
        }
    }
}

#[test]
fn the_default_plane_is_the_thinnest_axis_through_the_centroid() {
    let dir = tempfile::tempdir().unwrap();
    let rings = l_bracket();
    let tris = extrude(&rings, 3.0, 19.0);
    let path = write(dir.path(), "l.stl", &binary_stl(&tris));
    let part = import(&path, &ImportSettings::default()).unwrap();
    assert!(
        (part.plane.unwrap().normal[1] - 1.0).abs() < 1e-9,
        "{:?}",
        part.plane.unwrap().normal
    );
    assert!((part.plane.unwrap().point[1] - 11.0).abs() < 1e-6);
    assert!(
        part.toml.contains("thinnest principal axis"),
        "{}",
        part.toml
    );
    let got = Polygon::with_holes(part.outline, part.holes).unwrap();
    assert!((got.area() - exact(&rings).area()).abs() < 1e-3 * got.area());
}

#[test]
fn imported_parts_plan_verify_and_execute() {
    let dir = tempfile::tempdir().unwrap();
    let mut files: Vec<(String, PathBuf)> = Vec::new();
    for (name, rings, t) in [
        ("l-bracket", l_bracket(), 16.0),
        ("hex-nut", hex_nut(), 10.0),
    ] {
        let tris = extrude(&rings, -0.5 * t, 0.5 * t);
        for (ext, bytes) in [
            ("stl", binary_stl(&tris)),
            ("ascii.stl", ascii_stl(&tris).into_bytes()),
            ("obj", obj(&tris).into_bytes()),
        ] {
            let file = format!("{name}.{ext}");
            files.push((file.clone(), write(dir.path(), &file, &bytes)));
        }
    }
    // A drawing too: the SVG plate with its hole.
    let svg = write(dir.path(), "plate.svg", plate_svg("mm", 1.0).as_bytes());
    files.push(("plate.svg".to_string(), svg));
    for (name, path) in &files {
        let name = name.as_str();
        let settings = ImportSettings {
            pad_radius: Some(3.0),
            plane: if name.ends_with(".svg") {
                None
            } else {
                y0_plane().plane
            },
            ..ImportSettings::default()
        };
        let part = import(path, &settings).unwrap();
        let solved = solved_near_start(&part.toml, name);
        assert!(solved > 0, "{name}: no goal solved");
    }
}

#[test]
fn a_gear_of_twenty_thousand_triangles_imports() {
    let dir = tempfile::tempdir().unwrap();
    let teeth = 16;
    let n = 2000;
    let outline: Ring = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let r = 30.0
                + 3.0
                    * (a * teeth as f64).sin().signum()
                    * (a * teeth as f64).sin().abs().powf(0.3);
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let rings = vec![outline, circle([0.0, 0.0], 8.0, 64)];
    let tris = extrude(&rings, -4.0, 4.0);
    assert!(tris.len() >= 20_000, "{}", tris.len());
    let path = write(dir.path(), "gear.stl", &binary_stl(&tris));
    let part = import(&path, &y0_plane()).unwrap();
    let mut cut = vec![part.outline.clone()];
    cut.extend(part.holes.iter().cloned());
    let (got, truth) = (
        Polygon::with_holes(part.outline, part.holes).unwrap(),
        exact(&rings),
    );
    assert!((got.area() - truth.area()).abs() < 1e-3 * truth.area());
    // The section is the true one (rounded to 1e-6 mm).
    assert!(hausdorff(&cut, &rings) < 1e-4);
    // Simplified, it stays within the distance asked for, with fewer faces.
    let settings = ImportSettings {
        simplify: Some(0.05),
        ..y0_plane()
    };
    let simple = import(&path, &settings).unwrap();
    assert!(simple.outline.len() < n / 2, "{}", simple.outline.len());
    let mut cut = vec![simple.outline.clone()];
    cut.extend(simple.holes.iter().cloned());
    let h = hausdorff(&cut, &rings);
    assert!(h <= 0.05 + 1e-6, "{h}");
}

#[test]
fn hostile_files_are_refused_with_the_file_and_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let tris = extrude(&hex_nut(), -5.0, 5.0);
    let full = binary_stl(&tris);
    let err = |name: &str, bytes: &[u8], s: &ImportSettings| {
        let p = write(dir.path(), name, bytes);
        import(&p, s).unwrap_err().to_string()
    };
    let e = err("truncated.stl", &full[..full.len() - 20], &y0_plane());
    assert!(
        e.contains("truncated.stl") && e.contains("truncated"),
        "{e}"
    );
    let mut huge = full[..84].to_vec();
    huge[80..84].copy_from_slice(&10_000_000u32.to_le_bytes());
    let e = err("huge.stl", &huge, &y0_plane());
    assert!(e.contains("declares 10000000 triangles"), "{e}");
    // Open: the walls of one ring without caps or the rest.
    let open = binary_stl(&tris[..40]);
    let e = err("open.stl", &open, &y0_plane());
    assert!(e.contains("open") || e.contains("no volume"), "{e}");
    let miss = ImportSettings {
        plane: Some(([0.0, 1.0, 0.0], [0.0, 50.0, 0.0])),
        ..ImportSettings::default()
    };
    let e = err("miss.stl", &full, &miss);
    assert!(e.contains("misses the part"), "{e}");
    let e = err("part.step", b"ISO-10303-21;", &y0_plane());
    assert!(e.contains(".step"), "{e}");
    let e = err("garbage.obj", b"v 1 2\nf 1 2 9\n", &y0_plane());
    assert!(e.contains("garbage.obj"), "{e}");
}

/// A 60 × 40 mm plate with a 10 mm hole drawn with arcs, at `scale` user
/// units per mm, in a document `width` long in `unit`.
fn plate_svg(unit: &str, scale: f64) -> String {
    let s = |v: f64| v * scale;
    format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}{unit}" height="{h}{unit}" viewBox="0 0 {vw} {vh}">
  <path d="M {a} {b} H {c} V {d} H {a} Z M {e} {f} A {r} {r} 0 1 0 {g} {f} A {r} {r} 0 1 0 {e} {f} Z" fill-rule="evenodd"/>
  <path d="M 0 0 L {c} 0" stroke="black"/>
</svg>"#,
        w = if unit == "mm" { 80.0 } else { s(80.0) },
        h = if unit == "mm" { 60.0 } else { s(60.0) },
        vw = s(80.0),
        vh = s(60.0),
        a = s(10.0),
        b = s(10.0),
        c = s(70.0),
        d = s(50.0),
        e = s(35.0),
        f = s(30.0),
        g = s(45.0),
        r = s(5.0),
    )
}

#[test]
fn an_svg_in_mm_and_in_px_gives_the_plate_and_its_hole() {
    let dir = tempfile::tempdir().unwrap();
    let exact = 60.0 * 40.0 - std::f64::consts::PI * 25.0;
    // In mm; and in px at 96 per inch (the same plate).
    for (name, text) in [
        ("mm.svg", plate_svg("mm", 1.0)),
        ("px.svg", plate_svg("", 96.0 / 25.4)),
    ] {
        let path = write(dir.path(), name, text.as_bytes());
        let part =
            import(&path, &ImportSettings::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(part.holes.len(), 1, "{name}");
        let got = Polygon::with_holes(part.outline.clone(), part.holes.clone()).unwrap();
        assert!(
            (got.area() - exact).abs() < 1e-3 * exact,
            "{name}: {} against {exact}",
            got.area()
        );
        // The hole's centre, z up: 30 mm below the top edge at 0.
        let c = got.holes()[0].centroid();
        assert!(
            (c[0] - 40.0).abs() < 0.05 && (c[1] + 30.0).abs() < 0.05,
            "{name}: {c:?}"
        );
        assert!(
            part.toml.contains("Thickness 10 mm: assumed"),
            "{}",
            part.toml
        );
        LoadedTask::from_toml_str(&part.toml, name).unwrap();
    }
    let open = write(dir.path(), "open.svg", br#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm"><path d="M 0 0 L 5 5" stroke="black"/></svg>"#);
    let e = import(&open, &ImportSettings::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("open.svg") && e.contains("no closed path"),
        "{e}"
    );
}

/// A 40 mm washer with a 20 mm bore, drawn with arcs: at the default
/// tolerance and finer its area is within 0.1 % and its outline within the
/// tolerance (the flattening keeps the area: chords alone lose 0.2 % at
/// 0.05 mm).
#[test]
fn an_svg_washer_keeps_its_area_and_stays_within_the_tolerance() {
    let dir = tempfile::tempdir().unwrap();
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="50mm" height="50mm" viewBox="0 0 50 50">
  <path d="M 5 25 A 20 20 0 1 0 45 25 A 20 20 0 1 0 5 25 Z M 15 25 A 10 10 0 1 0 35 25 A 10 10 0 1 0 15 25 Z" fill-rule="evenodd"/>
</svg>"#;
    let path = write(dir.path(), "washer.svg", svg.as_bytes());
    for tol in [0.05, 0.01] {
        let settings = ImportSettings {
            tolerance: tol,
            ..ImportSettings::default()
        };
        let part = import(&path, &settings).unwrap();
        let got = Polygon::with_holes(part.outline.clone(), part.holes.clone()).unwrap();
        let exact = std::f64::consts::PI * (400.0 - 100.0);
        assert!(
            (got.area() - exact).abs() < 1e-3 * exact,
            "tol {tol}: {} against {exact}",
            got.area()
        );
        // The true circles, z up: centred at (25, -25).
        let truth = vec![
            circle([25.0, -25.0], 20.0, 4000),
            circle([25.0, -25.0], 10.0, 2000),
        ];
        let mut cut = vec![part.outline.clone()];
        cut.extend(part.holes.iter().cloned());
        // usvg draws an arc as cubics, each up to 2.7e-4 of the radius off
        // the circle: the flattening is within `tol` of those.
        let h = hausdorff(&cut, &truth);
        assert!(h <= tol + 2.7e-4 * 20.0, "tol {tol}: {h}");
    }
}
