//! From a mesh's section to a task file: the loops cleaned (repeated and
//! collinear points dropped), nested into one outline and its holes, the
//! pad chosen and its start, the TOML written with where it came from.

use super::mesh::Mesh;
use super::pad::{far_pad, pad, start_pad, Depths};
use super::slice::{section, Plane};
use super::text::{text, TextParts};
use super::{ImportSettings, ImportedPart};
use crate::error::Error;
use crate::geometry::Polygon;

fn area(ring: &[[f64; 2]]) -> f64 {
    let n = ring.len();
    0.5 * (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
}

/// `ring` without points within `tol` of the previous one, nor points on
/// the line of their neighbours (within `tol`).
fn cleaned(ring: &[[f64; 2]], tol: f64) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(ring.len());
    for &p in ring {
        if out
            .last()
            .is_none_or(|q| (p[0] - q[0]).hypot(p[1] - q[1]) > tol)
        {
            out.push(p);
        }
    }
    while out.len() > 1 {
        let (a, b) = (out[0], out[out.len() - 1]);
        if (a[0] - b[0]).hypot(a[1] - b[1]) <= tol {
            out.pop();
        } else {
            break;
        }
    }
    // Collinear points, until none is left (a pass may expose more).
    loop {
        let n = out.len();
        if n <= 3 {
            return out;
        }
        let keep: Vec<bool> = (0..n)
            .map(|i| {
                let (a, p, b) = (out[(i + n - 1) % n], out[i], out[(i + 1) % n]);
                let (ex, ez) = (b[0] - a[0], b[1] - a[1]);
                let len = ex.hypot(ez);
                let off = ((p[0] - a[0]) * ez - (p[1] - a[1]) * ex).abs() / len.max(1e-300);
                off > tol
            })
            .collect();
        if keep.iter().all(|&k| k) {
            return out;
        }
        // Drop every other removable point at most, so neighbours stay.
        let mut next = Vec::with_capacity(n);
        let mut dropped_last = false;
        for (i, &p) in out.iter().enumerate() {
            if !keep[i] && !dropped_last {
                dropped_last = true;
            } else {
                next.push(p);
                dropped_last = false;
            }
        }
        out = next;
    }
}

fn inside(ring: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut c = false;
    let n = ring.len();
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (ring[i], ring[j]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
        {
            c = !c;
        }
        j = i;
    }
    c
}

/// The rings simplified to within `eps` mm (Douglas–Peucker: every point
/// of the simplified ring within `eps` of the cut one).
fn simplified(
    outline: &[[f64; 2]],
    holes: &[Vec<[f64; 2]>],
    eps: f64,
) -> (Vec<[f64; 2]>, Vec<Vec<[f64; 2]>>) {
    use geo::Simplify;
    let line = |r: &[[f64; 2]]| {
        let mut pts: Vec<geo::Coord<f64>> =
            r.iter().map(|p| geo::coord! { x: p[0], y: p[1] }).collect();
        pts.push(pts[0]);
        geo::LineString::new(pts)
    };
    let polygon = geo::Polygon::new(line(outline), holes.iter().map(|h| line(h)).collect());
    let s = polygon.simplify(&eps);
    let back = |l: &geo::LineString<f64>| {
        let mut v: Vec<[f64; 2]> = l.coords().map(|c| [c.x, c.y]).collect();
        v.pop();
        v
    };
    (back(s.exterior()), s.interiors().iter().map(back).collect())
}

/// The task file of `mesh` cut as `settings` say.
pub fn from_mesh(
    file: &str,
    mesh: &Mesh,
    settings: &ImportSettings,
) -> Result<ImportedPart, Error> {
    let fail = |p: String| Error::task(file, "", p);
    let props = mesh.mass_properties().ok_or_else(|| {
        fail("encloses no volume: it is an open sheet, not a solid (close the mesh)".to_string())
    })?;
    let (plane, plane_said) = match settings.plane {
        Some((n, p)) => (
            Plane::new(n, p)
                .ok_or_else(|| fail("the plane's normal is zero or not finite".to_string()))?,
            "given",
        ),
        None => (
            Plane::new(props.axes[0], props.centroid).expect("a unit principal axis"),
            "through the solid's centroid, normal to its thinnest principal axis",
        ),
    };
    let loops = section(mesh, &plane).map_err(|e| fail(e.to_string()))?;
    let dist: Vec<f64> = mesh.vertices.iter().map(|v| plane.distance(*v)).collect();
    let (lo, hi) = dist
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let thickness = hi - lo;
    let (outline, holes, polygon) = section_of(
        file,
        &loops,
        settings.simplify,
        "cut it elsewhere (--plane)",
    )?;
    let show = |v: [f64; 3]| format!("({:.4}, {:.4}, {:.4})", v[0], v[1], v[2]);
    let header = vec![
        format!(
            "Imported by `fixtureless import` from {} ({} triangles; units: mm,",
            file.replace('\n', " "),
            mesh.triangles.len()
        ),
        "as the file's numbers are: STL and OBJ carry no unit).".to_string(),
        format!(
            "The grasp plane ({plane_said}): through {} mm, normal {};",
            show(plane.point),
            show(plane.normal)
        ),
        format!(
            "the section's x axis is {}, its z axis {}.",
            show(plane.u),
            show(plane.w)
        ),
    ];
    let com = plane.to_section(props.centroid);
    let mass = settings.density * props.volume * 1e-9;
    let mut part = finish(
        file, header, &outline, &holes, &polygon, thickness, mass, com, settings,
    )?;
    part.volume = props.volume;
    part.plane = Some(plane);
    part.triangles = mesh.triangles.len();
    Ok(part)
}

/// The part of a drawing's closed loops (mm, `z` up): `thickness` mm thick
/// (the drawing cannot say), its mass that prism's at the density.
pub(super) fn from_drawing(
    file: &str,
    loops: &[Vec<[f64; 2]>],
    header: Vec<String>,
    settings: &ImportSettings,
) -> Result<ImportedPart, Error> {
    let (outline, holes, polygon) = section_of(file, loops, settings.simplify, "draw one part")?;
    let thickness = settings.thickness.unwrap_or(super::DEFAULT_THICKNESS);
    let mass = settings.density * polygon.area() * thickness * 1e-9;
    let mut part = finish(
        file,
        header,
        &outline,
        &holes,
        &polygon,
        thickness,
        mass,
        polygon.centroid(),
        settings,
    )?;
    part.volume = polygon.area() * thickness;
    Ok(part)
}

/// The outline and holes of `loops` (nesting decides: a loop inside an
/// even number of others bounds material), cleaned, simplified when asked,
/// rounded to 1e-6 mm and validated; `hint` ends the message of a section
/// that is not one piece.
#[allow(clippy::type_complexity)]
fn section_of(
    file: &str,
    loops: &[Vec<[f64; 2]>],
    simplify: Option<f64>,
    hint: &str,
) -> Result<(Vec<[f64; 2]>, Vec<Vec<[f64; 2]>>, Polygon), Error> {
    let fail = |p: String| Error::task(file, "", p);
    let size = loops
        .iter()
        .flatten()
        .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()))
        .max(1e-9);
    let tol = 1e-7 * size;
    let mut rings: Vec<Vec<[f64; 2]>> = loops
        .iter()
        .map(|l| cleaned(l, tol))
        .filter(|l| l.len() >= 3 && area(l).abs() > tol * tol)
        .collect();
    if rings.is_empty() {
        return Err(fail(
            "holds no closed area: its loops enclose none, or cross themselves so that their areas cancel"
                .to_string(),
        ));
    }
    // Nesting: a ring inside an even number of others is material's
    // boundary (an outline), inside an odd number a hole.
    let depth: Vec<usize> = (0..rings.len())
        .map(|i| {
            (0..rings.len())
                .filter(|&j| j != i && inside(&rings[j], rings[i][0]))
                .count()
        })
        .collect();
    let outlines: Vec<usize> = (0..rings.len()).filter(|&i| depth[i] % 2 == 0).collect();
    if outlines.len() != 1 {
        return Err(fail(format!(
            "the section has {} separate pieces; a task holds one: {hint}",
            outlines.len()
        )));
    }
    if let Some(i) = (0..rings.len()).find(|&i| depth[i] > 1) {
        return Err(fail(format!(
            "the section has material inside a hole (loop {i}); a task holds one piece with holes: {hint}"
        )));
    }
    let mut outline = std::mem::take(&mut rings[outlines[0]]);
    if area(&outline) < 0.0 {
        outline.reverse();
    }
    let holes: Vec<Vec<[f64; 2]>> = (0..rings.len())
        .filter(|&i| depth[i] == 1)
        .map(|i| {
            let mut h = rings[i].clone();
            if area(&h) < 0.0 {
                h.reverse();
            }
            h
        })
        .collect();
    let round = |v: &[[f64; 2]]| -> Vec<[f64; 2]> {
        v.iter()
            .map(|p| p.map(|c| (c * 1e6).round() / 1e6 + 0.0))
            .collect()
    };
    let (outline, holes) = match simplify {
        Some(eps) => simplified(&outline, &holes, eps),
        None => (outline, holes),
    };
    let (outline, holes) = (
        round(&outline),
        holes.iter().map(|h| round(h)).collect::<Vec<_>>(),
    );
    let faces = crate::geometry::faces(&Polygon::new(outline.clone()).map_err(|e| {
        fail(format!(
            "its section is not a valid polygon: the polygon {e}"
        ))
    })?)
    .len();
    if faces > crate::limits::MAX_PUSHERS {
        return Err(fail(format!(
            "its section's outline has {faces} faces, more than the {} pushers a task may have: simplify it (--simplify 0.05 merges faces within 0.05 mm)",
            crate::limits::MAX_PUSHERS
        )));
    }
    let polygon = Polygon::with_holes(outline.clone(), holes.clone()).map_err(|e| {
        fail(format!(
            "its section is not a valid polygon: the polygon {e}"
        ))
    })?;
    Ok((outline, holes, polygon))
}

/// The task file of a section: the pad and its start chosen, the text
/// written.
#[allow(clippy::too_many_arguments)]
fn finish(
    file: &str,
    header: Vec<String>,
    outline: &[[f64; 2]],
    holes: &[Vec<[f64; 2]>],
    polygon: &Polygon,
    thickness: f64,
    mass: f64,
    com: [f64; 2],
    settings: &ImportSettings,
) -> Result<ImportedPart, Error> {
    let depths = Depths::new(polygon);
    let (radius, radius_said) = pad(&depths, settings.pad_radius, file)?;
    let start = start_pad(polygon, &depths, radius);
    let far = far_pad(&depths, radius, start);
    let toml = text(&TextParts {
        file,
        header,
        outline,
        holes,
        thickness,
        mass,
        density: settings.density,
        com,
        radius,
        radius_said,
        friction: settings.friction,
        start,
        far,
    });
    Ok(ImportedPart {
        toml,
        outline: outline.to_vec(),
        holes: holes.to_vec(),
        thickness,
        volume: 0.0,
        plane: None,
        triangles: 0,
        notes: Vec::new(),
    })
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collinear_and_repeated_points_are_dropped() {
        let ring = vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [2.0, 2.0],
            [0.0, 2.0],
            [0.0, 1.0],
        ];
        assert_eq!(
            cleaned(&ring, 1e-9),
            vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
        );
    }
}
