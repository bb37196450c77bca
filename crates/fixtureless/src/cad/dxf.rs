//! Parts drawn in DXF (read by the `dxf` crate): closed LWPOLYLINEs and
//! POLYLINEs with their bulges, CIRCLEs, ELLIPSEs and SPLINEs (NURBS, by
//! their control points), and chains of LINEs, ARCs, open polylines and
//! open splines joined end to end (`cad/chain.rs`); block
//! references (INSERT) expanded. Curves are flattened to within the
//! tolerance ([`super::curve`]); the drawing's units (`$INSUNITS`, or
//! `--units`) become millimetres. The drawing's `y` is the task's `z`.

use super::units::mm_per;
use super::{chain, curve};
use crate::error::Error;
use ::dxf::entities::{Entity, EntityType};
use ::dxf::enums::Units;
use std::collections::HashMap;

/// How deep block references may nest.
const MAX_NESTING: usize = 8;
/// The most points a drawing may flatten to.
const MAX_POINTS: usize = 4_000_000;

/// What a DXF drawing holds, in mm.
#[derive(Debug, Clone, Default)]
pub struct DxfLoops {
    /// The closed loops.
    pub loops: Vec<Vec<[f64; 2]>>,
    /// How the units were read (for the file's header).
    pub units: String,
    /// What was left out, each as "2 SPLINE".
    pub left_out: Vec<String>,
}

/// A 2-D affine map `p ↦ A p + t`, row-major `[a, b, c, d, tx, ty]`.
#[derive(Clone, Copy)]
struct Affine([f64; 6]);

impl Affine {
    fn scale(s: f64) -> Self {
        Affine([s, 0.0, 0.0, s, 0.0, 0.0])
    }
    fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        let m = &self.0;
        [
            m[0] * p[0] + m[1] * p[1] + m[4],
            m[2] * p[0] + m[3] * p[1] + m[5],
        ]
    }
    /// `self ∘ other`.
    fn then_inner(&self, o: &Affine) -> Affine {
        let (m, n) = (&self.0, &o.0);
        let t = self.apply([n[4], n[5]]);
        Affine([
            m[0] * n[0] + m[1] * n[2],
            m[0] * n[1] + m[1] * n[3],
            m[2] * n[0] + m[3] * n[2],
            m[2] * n[1] + m[3] * n[3],
            t[0],
            t[1],
        ])
    }
    /// The largest stretch of a unit length.
    fn stretch(&self) -> f64 {
        let m = &self.0;
        m[0].hypot(m[2]).max(m[1].hypot(m[3])).max(1e-300)
    }
}

/// The walk's state: what was found, counted as it goes.
struct Walk<'a> {
    blocks: HashMap<&'a str, &'a ::dxf::Block>,
    tol: f64,
    closed: Vec<Vec<[f64; 2]>>,
    pieces: Vec<Vec<[f64; 2]>>,
    skipped: std::collections::BTreeMap<String, usize>,
    points: usize,
}

impl<'a> Walk<'a> {
    fn entities(
        &mut self,
        file: &str,
        list: impl Iterator<Item = &'a Entity>,
        at: Affine,
        depth: usize,
    ) -> Result<(), Error> {
        for e in list {
            if e.common.is_in_paper_space {
                continue;
            }
            self.entity(file, e, at, depth)?;
            if self.points > MAX_POINTS {
                return Err(Error::task(
                    file,
                    "",
                    format!("flattens to more than {MAX_POINTS} points: raise --tolerance"),
                ));
            }
        }
        Ok(())
    }

    fn put(&mut self, pts: Vec<[f64; 2]>, at: &Affine, closed: bool) {
        self.points += pts.len();
        let pts: Vec<[f64; 2]> = pts.into_iter().map(|p| at.apply(p)).collect();
        if closed {
            self.closed.push(pts);
        } else {
            self.pieces.push(pts);
        }
    }

    fn entity(&mut self, file: &str, e: &'a Entity, at: Affine, depth: usize) -> Result<(), Error> {
        // The drawing-unit tolerance under this map.
        let tol = self.tol / at.stretch();
        // OCS entities drawn from below (extrusion −z) are mirrored in x.
        let ocs = |n: &::dxf::Vector| -> Option<Affine> {
            if n.x.abs() > 1e-9 || n.y.abs() > 1e-9 {
                None
            } else if n.z < 0.0 {
                Some(at.then_inner(&Affine([-1.0, 0.0, 0.0, 1.0, 0.0, 0.0])))
            } else {
                Some(at)
            }
        };
        match &e.specific {
            EntityType::Line(l) => {
                self.put(vec![[l.p1.x, l.p1.y], [l.p2.x, l.p2.y]], &at, false);
            }
            EntityType::LwPolyline(p) => {
                let Some(m) = ocs(&p.extrusion_direction) else {
                    return self.skip("LWPOLYLINE out of the drawing's plane");
                };
                let v: Vec<([f64; 2], f64)> =
                    p.vertices.iter().map(|v| ([v.x, v.y], v.bulge)).collect();
                self.polyline(&v, p.is_closed(), tol, &m);
            }
            EntityType::Polyline(p) => {
                if p.is_3d_polyline() || p.is_3d_polygon_mesh() || p.is_polyface_mesh() {
                    return self.skip("3-D POLYLINE or mesh");
                }
                let Some(m) = ocs(&p.normal) else {
                    return self.skip("POLYLINE out of the drawing's plane");
                };
                let v: Vec<([f64; 2], f64)> = p
                    .vertices()
                    .map(|v| ([v.location.x, v.location.y], v.bulge))
                    .collect();
                self.polyline(&v, p.is_closed(), tol, &m);
            }
            EntityType::Circle(c) => {
                let Some(m) = ocs(&c.normal) else {
                    return self.skip("CIRCLE out of the drawing's plane");
                };
                if c.radius > 0.0 && c.radius.is_finite() {
                    self.put(
                        curve::circle([c.center.x, c.center.y], c.radius, tol),
                        &m,
                        true,
                    );
                }
            }
            EntityType::Arc(a) => {
                let Some(m) = ocs(&a.normal) else {
                    return self.skip("ARC out of the drawing's plane");
                };
                let mut sweep = (a.end_angle - a.start_angle).rem_euclid(360.0);
                if sweep == 0.0 {
                    sweep = 360.0;
                }
                if a.radius > 0.0 && a.radius.is_finite() {
                    let pts = curve::arc(
                        [a.center.x, a.center.y],
                        a.radius,
                        a.start_angle.to_radians(),
                        sweep.to_radians(),
                        tol,
                    );
                    self.put(pts, &m, false);
                }
            }
            EntityType::Ellipse(el) => {
                if el.normal.x.abs() > 1e-9 || el.normal.y.abs() > 1e-9 {
                    return self.skip("ELLIPSE out of the drawing's plane");
                }
                self.ellipse(el, tol, &at);
            }
            EntityType::Insert(ins) => self.insert(file, ins, at, depth)?,
            EntityType::Spline(sp) => {
                let Some(m) = ocs(&sp.normal) else {
                    return self.skip("SPLINE out of the drawing's plane");
                };
                let ctrl: Vec<[f64; 2]> = sp.control_points.iter().map(|p| [p.x, p.y]).collect();
                if ctrl.is_empty() {
                    return self.skip("SPLINE given by fit points only");
                }
                let degree = usize::try_from(sp.degree_of_curve).unwrap_or(0);
                match curve::spline(&ctrl, &sp.weight_values, &sp.knot_values, degree, tol) {
                    Ok(mut pts) => {
                        let (a, b) = (pts[0], pts[pts.len() - 1]);
                        let closed = (a[0] - b[0]).hypot(a[1] - b[1]) <= tol && pts.len() > 3;
                        if closed {
                            pts.pop();
                        }
                        self.put(pts, &m, closed);
                    }
                    Err(why) => return self.skip(format!("SPLINE with {why}")),
                }
            }
            // Annotations (text, dimensions, hatches, points) are not the part.
            _ => {}
        }
        Ok(())
    }

    fn skip(&mut self, what: impl Into<String>) -> Result<(), Error> {
        *self.skipped.entry(what.into()).or_default() += 1;
        Ok(())
    }

    /// A polyline's vertices with their bulges (each the arc to the next).
    fn polyline(&mut self, v: &[([f64; 2], f64)], closed: bool, tol: f64, at: &Affine) {
        if v.len() < 2 {
            return;
        }
        let segs = if closed { v.len() } else { v.len() - 1 };
        let mut pts = vec![v[0].0];
        for i in 0..segs {
            let (a, b) = (v[i], v[(i + 1) % v.len()]);
            pts.extend(curve::bulge(a.0, b.0, a.1, tol).into_iter().skip(1));
        }
        if closed {
            pts.pop();
        }
        self.put(pts, at, closed);
    }

    fn ellipse(&mut self, el: &::dxf::entities::Ellipse, tol: f64, at: &Affine) {
        let major = [el.major_axis.x, el.major_axis.y];
        let a = major[0].hypot(major[1]);
        let r = el.minor_axis_ratio;
        if !(a > 0.0 && a.is_finite() && r > 0.0 && r.is_finite()) {
            return;
        }
        let s = el.normal.z.signum();
        let minor = [-major[1] * r * s, major[0] * r * s];
        let (t0, mut t1) = (el.start_parameter, el.end_parameter);
        while t1 <= t0 {
            t1 += std::f64::consts::TAU;
        }
        let full = (t1 - t0 - std::f64::consts::TAU).abs() < 1e-9;
        // The chords of the tightest bend, b²/a, bound the sag everywhere.
        let b = a * r.min(1.0);
        let tight = b * b / a.max(b);
        let n = curve::arc_chords(tight, t1 - t0, tol).max(8);
        let point = |t: f64| {
            [
                el.center.x + major[0] * t.cos() + minor[0] * t.sin(),
                el.center.y + major[1] * t.cos() + minor[1] * t.sin(),
            ]
        };
        let count = if full { n } else { n + 1 };
        let pts: Vec<[f64; 2]> = (0..count)
            .map(|k| point(t0 + (t1 - t0) * k as f64 / n as f64))
            .collect();
        self.put(pts, at, full);
    }

    fn insert(
        &mut self,
        file: &str,
        ins: &::dxf::entities::Insert,
        at: Affine,
        depth: usize,
    ) -> Result<(), Error> {
        if depth >= MAX_NESTING {
            return Err(Error::task(
                file,
                "",
                format!(
                    "nests block references more than {MAX_NESTING} deep (INSERT of {:?})",
                    ins.name
                ),
            ));
        }
        let Some(block) = self.blocks.get(ins.name.as_str()).copied() else {
            return self.skip("INSERT of a block the file does not define");
        };
        let (sx, sy) = (ins.x_scale_factor, ins.y_scale_factor);
        let (s, c) = ins.rotation.to_radians().sin_cos();
        let copies = (ins.column_count.max(1) as usize) * (ins.row_count.max(1) as usize);
        if copies > 10_000 {
            return Err(Error::task(
                file,
                "",
                format!("an INSERT of {:?} places {copies} copies of it", ins.name),
            ));
        }
        for row in 0..ins.row_count.max(1) {
            for col in 0..ins.column_count.max(1) {
                // Block frame: minus the base point, scaled, rotated, placed
                // (arrays step in the rotated frame).
                let (dx, dy) = (
                    col as f64 * ins.column_spacing,
                    row as f64 * ins.row_spacing,
                );
                let place = [
                    ins.location.x + c * dx - s * dy,
                    ins.location.y + s * dx + c * dy,
                ];
                let local = Affine([
                    c * sx,
                    -s * sy,
                    s * sx,
                    c * sy,
                    place[0] - (c * sx * block.base_point.x - s * sy * block.base_point.y),
                    place[1] - (s * sx * block.base_point.x + c * sy * block.base_point.y),
                ]);
                self.entities(
                    file,
                    block.entities.iter(),
                    at.then_inner(&local),
                    depth + 1,
                )?;
            }
        }
        Ok(())
    }
}

/// The closed loops of a DXF drawing (mm, `z` up), curves flattened to
/// within `tol` mm; `units`: mm per drawing unit, instead of the file's.
pub fn dxf_loops(
    file: &str,
    bytes: &[u8],
    tol: f64,
    units: Option<f64>,
) -> Result<DxfLoops, Error> {
    let fail = |p: String| Error::task(file, "", p);
    let drawing = ::dxf::Drawing::load(&mut std::io::Cursor::new(bytes))
        .map_err(|e| fail(format!("is not a readable DXF: {e}")))?;
    let (scale, said) = match (units, drawing.header.default_drawing_units) {
        (Some(s), _) => (s, format!("{s} mm per drawing unit (--units)")),
        (None, Units::Unitless) => (
            1.0,
            "unitless ($INSUNITS 0): read as mm (--units)".to_string(),
        ),
        (None, u) => match mm_per(u) {
            Some((s, name)) => (s, format!("{name} ($INSUNITS)")),
            None => {
                return Err(fail(format!(
                    "its units ($INSUNITS: {u:?}) are not a part's: say them with --units"
                )))
            }
        },
    };
    let mut walk = Walk {
        blocks: drawing.blocks().map(|b| (b.name.as_str(), b)).collect(),
        tol,
        closed: Vec::new(),
        pieces: Vec::new(),
        skipped: Default::default(),
        points: 0,
    };
    walk.entities(file, drawing.entities(), Affine::scale(scale), 0)?;
    // The drawing's y is up, as the task's z.
    let (mut loops, open) = chain::loops(&walk.pieces, tol);
    loops.append(&mut walk.closed);
    let mut left_out: Vec<String> = walk
        .skipped
        .iter()
        .map(|(what, n)| format!("{n} {what}"))
        .collect();
    if open > 0 {
        left_out.push(format!(
            "{open} open chain{} of lines and arcs (ends more than {tol} mm apart)",
            if open == 1 { "" } else { "s" }
        ));
    }
    if loops.is_empty() {
        let why = if left_out.is_empty() {
            String::new()
        } else {
            format!(" (left out: {})", left_out.join("; "))
        };
        return Err(fail(format!(
            "has no closed loop{why}: draw the part's outline (and its holes) as closed polylines, circles or chains of lines and arcs"
        )));
    }
    Ok(DxfLoops {
        loops,
        units: said,
        left_out,
    })
}
