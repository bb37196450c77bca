//! `fixtureless import` of DXF drawings made here (issue 23, items 2 and 4):
//! a bulged LWPOLYLINE with circles for holes, a chain of LINEs and ARCs in
//! any order with holes placed by block references, in mm and in inches;
//! area, centre and outline (Hausdorff) against the exact parts; the tasks
//! plan, verify and execute; hostile drawings are refused.

use ::dxf::entities::{Arc, Circle, Entity, EntityType, Insert, Line, LwPolyline};
use ::dxf::enums::{AcadVersion, Units};
use ::dxf::{Block, Drawing, LwPolylineVertex, Point};
use fixtureless::cad::{import, ImportSettings};
use fixtureless::geometry::Polygon;
use fixtureless::io::LoadedTask;
use std::f64::consts::{FRAC_PI_2, PI};
use std::path::{Path, PathBuf};

mod common;
use common::{hausdorff, solved_near_start};

type Ring = Vec<[f64; 2]>;

fn drawing(units: Units) -> Drawing {
    let mut d = Drawing::new();
    d.header.version = AcadVersion::R2000;
    d.header.default_drawing_units = units;
    d
}

fn save(d: &Drawing, dir: &Path, name: &str) -> PathBuf {
    let mut bytes = Vec::new();
    d.save(&mut bytes).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

fn p(x: f64, y: f64, s: f64) -> Point {
    Point::new(x * s, y * s, 0.0)
}

/// Points every 0.02 mm or finer along the arc (its chords within 2e-5 mm of
/// it at the radii here).
fn fine_arc(c: [f64; 2], r: f64, a0: f64, sweep: f64) -> Ring {
    let n = ((r * sweep.abs()) / 0.02).ceil().max(8.0) as usize;
    (0..n)
        .map(|k| {
            let a = a0 + sweep * k as f64 / n as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// The L-bracket drawn: 60 × 50 mm, 10 mm thick arms, a 5 mm fillet in the
/// inner corner (a bulge), two 5 mm mounting holes; at `s` units per mm.
fn l_bracket(d: &mut Drawing, s: f64) {
    let mut poly = LwPolyline::default();
    poly.set_is_closed(true);
    let b = -(PI / 8.0).tan(); // a quarter turn, clockwise
    for (x, y, bulge) in [
        (0.0, 0.0, 0.0),
        (60.0, 0.0, 0.0),
        (60.0, 10.0, 0.0),
        (15.0, 10.0, b),
        (10.0, 15.0, 0.0),
        (10.0, 50.0, 0.0),
        (0.0, 50.0, 0.0),
    ] {
        poly.vertices.push(LwPolylineVertex {
            x: x * s,
            y: y * s,
            bulge,
            ..Default::default()
        });
    }
    d.add_entity(Entity::new(EntityType::LwPolyline(poly)));
    for c in [[45.0, 5.0], [5.0, 35.0]] {
        d.add_entity(Entity::new(EntityType::Circle(Circle::new(
            p(c[0], c[1], s),
            2.5 * s,
        ))));
    }
}

/// The L-bracket's exact rings, finely sampled (mm, y up).
fn l_bracket_exact() -> Vec<Ring> {
    let mut outline = vec![[0.0, 0.0], [60.0, 0.0], [60.0, 10.0]];
    outline.extend(fine_arc([15.0, 15.0], 5.0, -FRAC_PI_2, -FRAC_PI_2));
    outline.extend([[10.0, 15.0], [10.0, 50.0], [0.0, 50.0]]);
    vec![
        outline,
        fine_arc([45.0, 5.0], 2.5, 0.0, -2.0 * PI),
        fine_arc([5.0, 35.0], 2.5, 0.0, -2.0 * PI),
    ]
}

/// A stadium plate (80 × 30 mm) of LINEs and ARCs, shuffled and some
/// reversed, a 12 mm hole in the middle and two 6 mm holes placed by
/// INSERTs of one block; at `s` units per mm.
fn stadium(d: &mut Drawing, s: f64) {
    let line = |a: [f64; 2], b: [f64; 2]| {
        Entity::new(EntityType::Line(Line::new(
            p(a[0], a[1], s),
            p(b[0], b[1], s),
        )))
    };
    d.add_entity(Entity::new(EntityType::Arc(Arc::new(
        p(15.0, 15.0, s),
        15.0 * s,
        90.0,
        270.0,
    ))));
    d.add_entity(line([15.0, 30.0], [65.0, 30.0]));
    d.add_entity(line([15.0, 0.0], [65.0, 0.0]));
    d.add_entity(Entity::new(EntityType::Arc(Arc::new(
        p(65.0, 15.0, s),
        15.0 * s,
        270.0,
        90.0,
    ))));
    d.add_entity(Entity::new(EntityType::Circle(Circle::new(
        p(40.0, 15.0, s),
        6.0 * s,
    ))));
    let mut block = Block {
        name: "HOLE".to_string(),
        ..Default::default()
    };
    block
        .entities
        .push(Entity::new(EntityType::Circle(Circle::new(
            p(0.0, 0.0, s),
            3.0 * s,
        ))));
    d.add_block(block);
    for x in [20.0, 60.0] {
        let ins = Insert {
            name: "HOLE".to_string(),
            location: p(x, 15.0, s),
            ..Default::default()
        };
        d.add_entity(Entity::new(EntityType::Insert(ins)));
    }
}

fn stadium_exact() -> Vec<Ring> {
    let mut outline = fine_arc([65.0, 15.0], 15.0, -FRAC_PI_2, PI);
    outline.extend(fine_arc([15.0, 15.0], 15.0, FRAC_PI_2, PI));
    vec![
        outline,
        fine_arc([40.0, 15.0], 6.0, 0.0, 2.0 * PI),
        fine_arc([20.0, 15.0], 3.0, 0.0, 2.0 * PI),
        fine_arc([60.0, 15.0], 3.0, 0.0, 2.0 * PI),
    ]
}

/// The imported part against the exact one, the drawing's y being the z.
fn assert_matches(name: &str, part: &fixtureless::cad::ImportedPart, exact: &[Ring], tol: f64) {
    let got = Polygon::with_holes(part.outline.clone(), part.holes.clone()).unwrap();
    let exact_polygon = Polygon::with_holes(exact[0].clone(), exact[1..].to_vec()).unwrap();
    let (a, e) = (got.area(), exact_polygon.area());
    assert!((a - e).abs() <= 1e-3 * e, "{name}: area {a} against {e}");
    let (c, ce) = (got.centroid(), exact_polygon.centroid());
    assert!(
        (c[0] - ce[0]).hypot(c[1] - ce[1]) <= 0.05,
        "{name}: centre {c:?} against {ce:?}"
    );
    let mut rings = vec![part.outline.clone()];
    rings.extend(part.holes.iter().cloned());
    let h = hausdorff(&rings, exact);
    assert!(
        h <= tol,
        "{name}: outline {h} mm from the true one (tolerance {tol})"
    );
}

#[test]
fn a_bulged_polyline_and_circles_give_the_bracket_within_the_tolerance() {
    let dir = tempfile::tempdir().unwrap();
    for (name, units, s) in [
        ("mm.dxf", Units::Millimeters, 1.0),
        ("in.dxf", Units::Inches, 1.0 / 25.4),
    ] {
        let mut d = drawing(units);
        l_bracket(&mut d, s);
        let path = save(&d, dir.path(), name);
        for tol in [0.05, 0.01] {
            let settings = ImportSettings {
                tolerance: tol,
                ..ImportSettings::default()
            };
            let part = import(&path, &settings).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(part.holes.len(), 2, "{name}");
            assert_matches(name, &part, &l_bracket_exact(), tol);
            assert!(part.notes.is_empty(), "{:?}", part.notes);
            LoadedTask::from_toml_str(&part.toml, name).unwrap();
        }
    }
}

#[test]
fn lines_and_arcs_in_any_order_chain_and_block_references_place_holes() {
    let dir = tempfile::tempdir().unwrap();
    for (name, units, s) in [
        ("stadium.dxf", Units::Millimeters, 1.0),
        ("stadium-cm.dxf", Units::Centimeters, 0.1),
    ] {
        let mut d = drawing(units);
        stadium(&mut d, s);
        let path = save(&d, dir.path(), name);
        let part =
            import(&path, &ImportSettings::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(part.holes.len(), 3, "{name}");
        assert_matches(name, &part, &stadium_exact(), 0.05);
        let units = if s == 1.0 {
            "units: mm ($INSUNITS)"
        } else {
            "units: cm ($INSUNITS)"
        };
        assert!(part.toml.contains(units), "{}", part.toml);
        // The arcs' many faces that do not balance gravity make one
        // warning, not one each.
        let loaded = LoadedTask::from_toml_str(&part.toml, name).unwrap();
        let warnings = loaded.task.warnings();
        assert_eq!(warnings.len(), 1, "{warnings:#?}");
        assert!(
            warnings[0].contains("pushers are not gravity-balanced"),
            "{warnings:?}"
        );
    }
    // --units overrides the file's: the millimetre drawing read in cm is
    // ten times the size.
    let mut d = drawing(Units::Millimeters);
    stadium(&mut d, 1.0);
    let path = save(&d, dir.path(), "as-cm.dxf");
    let settings = ImportSettings {
        units: Some(10.0),
        ..ImportSettings::default()
    };
    let part = import(&path, &settings).unwrap();
    let xs = part.outline.iter().map(|p| p[0]);
    let width = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
    assert!((width - 800.0).abs() < 0.1, "{width}");
}

#[test]
fn an_imported_drawing_plans_verifies_and_executes() {
    let dir = tempfile::tempdir().unwrap();
    let mut d = drawing(Units::Millimeters);
    l_bracket(&mut d, 1.0);
    let path = save(&d, dir.path(), "bracket.dxf");
    let settings = ImportSettings {
        pad_radius: Some(3.0),
        ..ImportSettings::default()
    };
    let part = import(&path, &settings).unwrap();
    let solved = solved_near_start(&part.toml, "bracket.dxf");
    assert!(solved > 0, "no goal solved");
}

fn err(dir: &Path, name: &str, bytes: &[u8]) -> String {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    import(&path, &ImportSettings::default())
        .unwrap_err()
        .to_string()
}

#[test]
fn hostile_drawings_are_refused_with_the_file_and_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    // A bow tie: the loop crosses itself (and one whose halves cancel).
    let mut d = drawing(Units::Millimeters);
    let mut poly = LwPolyline::default();
    poly.set_is_closed(true);
    for (x, y) in [(0.0, 0.0), (20.0, 20.0), (20.0, 0.0), (0.0, 30.0)] {
        poly.vertices.push(LwPolylineVertex {
            x,
            y,
            ..Default::default()
        });
    }
    d.add_entity(Entity::new(EntityType::LwPolyline(poly)));
    let path = save(&d, dir.path(), "bowtie.dxf");
    let e = import(&path, &ImportSettings::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bowtie.dxf") && e.contains("not a valid polygon"),
        "{e}"
    );
    let mut d = drawing(Units::Millimeters);
    let mut poly = LwPolyline::default();
    poly.set_is_closed(true);
    for (x, y) in [(0.0, 0.0), (20.0, 20.0), (20.0, 0.0), (0.0, 20.0)] {
        poly.vertices.push(LwPolylineVertex {
            x,
            y,
            ..Default::default()
        });
    }
    d.add_entity(Entity::new(EntityType::LwPolyline(poly)));
    let path = save(&d, dir.path(), "even.dxf");
    let e = import(&path, &ImportSettings::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("even.dxf") && e.contains("cross themselves"),
        "{e}"
    );
    // Lines that do not close.
    let mut d = drawing(Units::Millimeters);
    for (a, b) in [((0.0, 0.0), (10.0, 0.0)), ((10.0, 0.0), (10.0, 10.0))] {
        d.add_entity(Entity::new(EntityType::Line(Line::new(
            Point::new(a.0, a.1, 0.0),
            Point::new(b.0, b.1, 0.0),
        ))));
    }
    let path = save(&d, dir.path(), "open.dxf");
    let e = import(&path, &ImportSettings::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("open.dxf") && e.contains("no closed loop") && e.contains("1 open chain"),
        "{e}"
    );
    // Not a DXF at all, and one cut short.
    let e = err(
        dir.path(),
        "garbage.dxf",
        b"0\nSECTION\n2\nENTITIES\n0\nCIRCLE\n10\nnot-a-number\n",
    );
    assert!(
        e.contains("garbage.dxf") && e.contains("not a readable DXF"),
        "{e}"
    );
    let mut d = drawing(Units::Millimeters);
    l_bracket(&mut d, 1.0);
    let mut bytes = Vec::new();
    d.save(&mut bytes).unwrap();
    bytes.truncate(bytes.len() * 2 / 3);
    let e = err(dir.path(), "cut.dxf", &bytes);
    assert!(e.contains("cut.dxf"), "{e}");
    // A block that references itself.
    let mut d = drawing(Units::Millimeters);
    let mut block = Block {
        name: "SELF".to_string(),
        ..Default::default()
    };
    block.entities.push(Entity::new(EntityType::Insert(Insert {
        name: "SELF".to_string(),
        ..Default::default()
    })));
    d.add_block(block);
    d.add_entity(Entity::new(EntityType::Insert(Insert {
        name: "SELF".to_string(),
        ..Default::default()
    })));
    let path = save(&d, dir.path(), "self.dxf");
    let e = import(&path, &ImportSettings::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("self.dxf") && e.contains("nests block references"),
        "{e}"
    );
}

/// A drawing as the simplest exporters write it: an ENTITIES section only,
/// no header (so no units: read as mm, and said).
#[test]
fn a_bare_entities_section_reads_as_millimetres() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from("0\nSECTION\n2\nENTITIES\n");
    for (a, b) in [
        ((0.0, 0.0), (40.0, 0.0)),
        ((40.0, 0.0), (40.0, 30.0)),
        ((40.0, 30.0), (0.0, 30.0)),
        ((0.0, 30.0), (0.0, 0.0)),
    ] {
        text += &format!(
            "0\nLINE\n8\n0\n10\n{}\n20\n{}\n30\n0\n11\n{}\n21\n{}\n31\n0\n",
            a.0, a.1, b.0, b.1
        );
    }
    text += "0\nCIRCLE\n8\n0\n10\n20\n20\n15\n30\n0\n40\n5\n0\nENDSEC\n0\nEOF\n";
    let path = dir.path().join("bare.dxf");
    std::fs::write(&path, text).unwrap();
    let part = import(&path, &ImportSettings::default()).unwrap();
    assert_eq!(part.holes.len(), 1);
    let got = Polygon::with_holes(part.outline.clone(), part.holes.clone()).unwrap();
    let exact = 1200.0 - PI * 25.0;
    assert!((got.area() - exact).abs() < 1e-3 * exact, "{}", got.area());
    assert!(part.toml.contains("unitless"), "{}", part.toml);
}

/// Every cut of a real drawing at a line boundary, and seeded byte
/// mutations of it, are read or refused with the file named: never a panic.
#[test]
fn cut_and_mutated_drawings_never_panic() {
    use rand::{Rng, SeedableRng};
    let dir = tempfile::tempdir().unwrap();
    let mut d = drawing(Units::Millimeters);
    stadium(&mut d, 1.0);
    let mut bytes = Vec::new();
    d.save(&mut bytes).unwrap();
    let path = dir.path().join("m.dxf");
    let check = |b: &[u8]| {
        std::fs::write(&path, b).unwrap();
        let got = std::panic::catch_unwind(|| import(&path, &ImportSettings::default()));
        match got {
            Ok(Ok(_)) => {}
            Ok(Err(e)) => assert!(e.to_string().contains("m.dxf"), "{e}"),
            Err(_) => panic!("the import panicked on {:?}", String::from_utf8_lossy(b)),
        }
    };
    let cuts: Vec<usize> = (0..bytes.len()).filter(|&i| bytes[i] == b'\n').collect();
    for &c in cuts.iter().step_by(7) {
        check(&bytes[..c]);
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
    for _ in 0..300 {
        let mut m = bytes.clone();
        for _ in 0..rng.gen_range(1..4) {
            let i = rng.gen_range(0..m.len());
            m[i] = b"0123456789-.eE \n"[rng.gen_range(0..16)];
        }
        check(&m);
    }
}

/// A SPLINE (the nine-point rational quadratic NURBS circle) as a plate's
/// bore: a curve CAD exporters write for holes and fillets.
#[test]
fn a_nurbs_spline_is_read_as_its_curve() {
    let dir = tempfile::tempdir().unwrap();
    let mut d = drawing(Units::Millimeters);
    let mut plate = LwPolyline::default();
    plate.set_is_closed(true);
    for (x, y) in [(0.0, 0.0), (40.0, 0.0), (40.0, 30.0), (0.0, 30.0)] {
        plate.vertices.push(LwPolylineVertex {
            x,
            y,
            ..Default::default()
        });
    }
    d.add_entity(Entity::new(EntityType::LwPolyline(plate)));
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let (c, r) = ([20.0, 15.0], 5.0);
    let mut sp = ::dxf::entities::Spline {
        degree_of_curve: 2,
        knot_values: vec![0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0],
        weight_values: vec![1.0, h, 1.0, h, 1.0, h, 1.0, h, 1.0],
        ..Default::default()
    };
    sp.set_is_rational(true);
    for (x, y) in [
        (1.0, 0.0),
        (1.0, 1.0),
        (0.0, 1.0),
        (-1.0, 1.0),
        (-1.0, 0.0),
        (-1.0, -1.0),
        (0.0, -1.0),
        (1.0, -1.0),
        (1.0, 0.0),
    ] {
        sp.control_points
            .push(Point::new(c[0] + r * x, c[1] + r * y, 0.0));
    }
    d.add_entity(Entity::new(EntityType::Spline(sp)));
    let path = save(&d, dir.path(), "spline.dxf");
    let part = import(&path, &ImportSettings::default()).unwrap();
    assert!(part.notes.is_empty(), "{:?}", part.notes);
    let outline = vec![[0.0, 0.0], [40.0, 0.0], [40.0, 30.0], [0.0, 30.0]];
    let exact = vec![outline, fine_arc(c, r, 0.0, 2.0 * PI)];
    assert_eq!(part.holes.len(), 1);
    assert_matches("spline.dxf", &part, &exact, 0.05);
}
