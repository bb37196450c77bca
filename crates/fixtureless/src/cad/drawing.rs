//! Parts drawn, not modelled: an SVG's closed paths (by `usvg`, which
//! resolves transforms, units and arcs into Bézier paths), flattened to
//! within a tolerance and turned to millimetres with `z` up. The loops go
//! the same way as a mesh's section: nesting decides outline and holes.

use super::ImportSettings;
use crate::error::Error;

/// px per mm: SVG's 96 px to the inch, which `usvg` resolves every unit to.
const PX_PER_MM: f64 = 96.0 / 25.4;

/// Points along the Bézier with control points `c` (mm), within `tol` of
/// it (Wang's bound on the segments a flattening needs), the first left out.
fn flatten(c: &[[f64; 2]], tol: f64, out: &mut Vec<[f64; 2]>) {
    let d = c.len() - 1;
    let m = (0..c.len().saturating_sub(2))
        .map(|i| {
            let (a, b, e) = (c[i], c[i + 1], c[i + 2]);
            (a[0] - 2.0 * b[0] + e[0]).hypot(a[1] - 2.0 * b[1] + e[1])
        })
        .fold(0.0, f64::max);
    let n = ((d * (d - 1)) as f64 / 8.0 * m / tol.max(1e-12))
        .sqrt()
        .ceil()
        .clamp(1.0, 10_000.0) as usize;
    for k in 1..=n {
        let t = k as f64 / n as f64;
        // de Casteljau.
        let mut p = c.to_vec();
        for r in 1..=d {
            for i in 0..=d - r {
                p[i] = [
                    (1.0 - t) * p[i][0] + t * p[i + 1][0],
                    (1.0 - t) * p[i][1] + t * p[i + 1][1],
                ];
            }
        }
        out.push(p[0]);
    }
}

fn paths(g: &usvg::Group, out: &mut Vec<(usvg::Transform, usvg::tiny_skia_path::Path)>) {
    for node in g.children() {
        match node {
            usvg::Node::Group(g) => paths(g, out),
            usvg::Node::Path(p) => out.push((p.abs_transform(), p.data().clone())),
            _ => {}
        }
    }
}

/// The closed loops of an SVG (mm, `z` up), curves flattened to within
/// `tol` mm. Open paths are left out; none closed is an error.
pub fn svg_loops(file: &str, bytes: &[u8], tol: f64) -> Result<Vec<Vec<[f64; 2]>>, Error> {
    let tree = usvg::Tree::from_data(bytes, &usvg::Options::default())
        .map_err(|e| Error::task(file, "", format!("is not a readable SVG: {e}")))?;
    let mut found = Vec::new();
    paths(tree.root(), &mut found);
    let mut loops = Vec::new();
    for (ts, path) in &found {
        let mm = |p: usvg::tiny_skia_path::Point| {
            let (x, y) = (p.x as f64, p.y as f64);
            let (sx, kx, ky, sy, tx, ty) = (
                ts.sx as f64,
                ts.kx as f64,
                ts.ky as f64,
                ts.sy as f64,
                ts.tx as f64,
                ts.ty as f64,
            );
            [
                (sx * x + kx * y + tx) / PX_PER_MM,
                -(ky * x + sy * y + ty) / PX_PER_MM,
            ]
        };
        let mut ring: Vec<[f64; 2]> = Vec::new();
        let close = |ring: &mut Vec<[f64; 2]>, loops: &mut Vec<Vec<[f64; 2]>>| {
            if ring.len() >= 3 {
                loops.push(std::mem::take(ring));
            }
            ring.clear();
        };
        for seg in path.segments() {
            use usvg::tiny_skia_path::PathSegment as S;
            match seg {
                S::MoveTo(p) => {
                    ring.clear();
                    ring.push(mm(p));
                }
                S::LineTo(p) => ring.push(mm(p)),
                S::QuadTo(a, b) => {
                    let c = [*ring.last().unwrap_or(&mm(a)), mm(a), mm(b)];
                    flatten(&c, tol, &mut ring);
                }
                S::CubicTo(a, b, e) => {
                    let c = [*ring.last().unwrap_or(&mm(a)), mm(a), mm(b), mm(e)];
                    flatten(&c, tol, &mut ring);
                }
                S::Close => close(&mut ring, &mut loops),
            }
        }
        // An unclosed path whose ends meet is closed.
        if let (Some(a), Some(b)) = (ring.first(), ring.last()) {
            if ring.len() >= 4 && (a[0] - b[0]).hypot(a[1] - b[1]) <= tol {
                ring.pop();
                close(&mut ring, &mut loops);
            }
        }
    }
    if loops.is_empty() {
        return Err(Error::task(
            file,
            "",
            "has no closed path: draw the part's outline (and its holes) as closed paths",
        ));
    }
    Ok(loops)
}

/// The comment lines of a drawing's task file.
pub fn header(file: &str, kind: &str, s: &ImportSettings) -> Vec<String> {
    vec![
        format!(
            "Imported by `fixtureless import` from {} ({kind}, its units turned to mm at 96 px to the inch;",
            file.replace('\n', " ")
        ),
        format!("curves flattened to within {} mm, --tolerance).", s.tolerance),
        match s.thickness {
            Some(t) => format!("Thickness {t} mm (--thickness)."),
            None => format!(
                "Thickness {} mm: assumed, a drawing cannot say (--thickness).",
                super::DEFAULT_THICKNESS
            ),
        },
    ]
}
