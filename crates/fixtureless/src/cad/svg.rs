//! Parts drawn in SVG: the closed paths (by `usvg`, which resolves
//! transforms, units and arcs into Bézier paths), flattened to within a
//! tolerance ([`super::curve`]) and turned to millimetres with `z` up. The
//! loops go the same way as a mesh's section: nesting decides outline and
//! holes.

use crate::error::Error;

/// px per mm: SVG's 96 px to the inch, which `usvg` resolves every unit to.
const PX_PER_MM: f64 = 96.0 / 25.4;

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
                    super::curve::bezier(&c, tol, &mut ring);
                }
                S::CubicTo(a, b, e) => {
                    let c = [*ring.last().unwrap_or(&mm(a)), mm(a), mm(b), mm(e)];
                    super::curve::bezier(&c, tol, &mut ring);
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
