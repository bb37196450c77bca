//! Validation of one `[[pusher]]`: on the boundary, along it in the
//! polygon's order, with an inward normal.

use super::schema::FrictionSpec;
use super::schema::PusherSection;
use super::values::{finite, friction_spec};
use crate::contact::Pusher;
use crate::error::Error;
use crate::geometry::{segment_distance, Polygon};
use crate::limits::printable;
use crate::model::ObjectModel;

/// A pusher (or `[auto_pushers]`) without a friction, and no `[feature]
/// friction` to take.
pub(super) const MISSING_FRICTION: &str = "is missing: give the pusher friction μ_p here, or `[feature] friction` (the ledge's) for every pusher that does not set its own";

/// Whether edges of `polygon` on the line of `a → b`, running the same way
/// (or the opposite way), cover the whole segment within `tol` mm.
fn segment_coverage(polygon: &Polygon, a: [f64; 2], b: [f64; 2], tol: f64, same_way: bool) -> bool {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
    let u = [d[0] / len, d[1] / len];
    let along = |p: [f64; 2]| (p[0] - a[0]) * u[0] + (p[1] - a[1]) * u[1];
    let off = |p: [f64; 2]| ((p[0] - a[0]) * u[1] - (p[1] - a[1]) * u[0]).abs();
    let mut spans: Vec<(f64, f64)> = polygon
        .edges()
        .filter(|(e0, e1)| off(*e0) <= tol && off(*e1) <= tol)
        .filter_map(|(e0, e1)| {
            let (t0, t1) = (along(e0), along(e1));
            (if same_way { t1 > t0 } else { t1 < t0 }).then(|| (t0.min(t1), t0.max(t1)))
        })
        .collect();
    spans.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut reached = 0.0;
    for (lo, hi) in spans {
        if lo > reached + tol {
            break;
        }
        reached = f64::max(reached, hi);
    }
    reached >= len - tol
}

pub(super) fn validate_pusher(
    file: &str,
    i: usize,
    sec: &PusherSection,
    object: &ObjectModel,
    ledge_friction: Option<FrictionSpec>,
) -> Result<Pusher, Error> {
    if !printable(&sec.name) {
        return Err(Error::task(
            file,
            format!("pusher[{i}].name"),
            format!(
                "{:?} contains control characters; names must be printable",
                sec.name
            ),
        ));
    }
    let label = if sec.name.trim().is_empty() {
        return Err(Error::task(file, format!("pusher[{i}].name"), "is empty"));
    } else {
        format!("pusher[{i}] \"{}\"", sec.name)
    };
    let field = |f: &str| format!("{label}.{f}");
    let spec = sec
        .friction
        .or(ledge_friction)
        .ok_or_else(|| Error::task(file, field("friction"), MISSING_FRICTION))?;
    let (mu, range) = friction_spec(file, &field("friction"), spec)?;
    let with_range = |p: Pusher| match range {
        Some(r) => p.with_friction_range(r),
        None => p,
    };
    let polygon = &object.polygon;
    let tol = 1e-6 * polygon.diameter();
    let scale = object.characteristic_length;
    match (
        sec.a.map(|v| v.0),
        sec.b.map(|v| v.0),
        sec.point.map(|v| v.0),
        sec.normal.map(|v| v.0),
    ) {
        (Some(a), Some(b), None, None) => {
            finite(file, &field("a"), &a)?;
            finite(file, &field("b"), &b)?;
            if a == b {
                return Err(Error::task(
                    file,
                    field("b"),
                    "equals a (a line pusher needs two distinct endpoints)",
                ));
            }
            for (name, s) in [("a", a), ("b", b)] {
                let (d, k) = polygon.distance_to_boundary(s);
                if d > tol {
                    return Err(Error::task(
                        file,
                        field(name),
                        format!(
                            "({}, {}) is not on the object's boundary (nearest: edge {k}, {d:.4} mm away)",
                            s[0], s[1]
                        ),
                    ));
                }
            }
            // The segment must lie along the boundary, in the polygon's
            // order: covered by edges on its line (one edge, or several
            // collinear ones) running the same way.
            let coverage = |same_way: bool| segment_coverage(polygon, a, b, tol, same_way);
            if !coverage(true) {
                let problem = if coverage(false) {
                    "the normal points out of the object: a → b runs against the polygon's counter-clockwise order; swap a and b"
                        .to_string()
                } else {
                    "the segment a → b leaves the boundary; a line pusher must lie along an edge of the polygon (or along collinear neighbouring edges)".to_string()
                };
                return Err(Error::task(file, label.clone(), problem));
            }
            Pusher::line(sec.name.clone(), a, b, mu, scale)
                .map(with_range)
                .map_err(|e| Error::task(file, label.clone(), e.to_string()))
        }
        (None, None, Some(s), Some(n)) => {
            finite(file, &field("point"), &s)?;
            finite(file, &field("normal"), &n)?;
            let (d, k) = polygon.distance_to_boundary(s);
            if d > tol {
                return Err(Error::task(
                    file,
                    field("point"),
                    format!(
                        "({}, {}) is not on the object's boundary (nearest: edge {k}, {d:.4} mm away)",
                        s[0], s[1]
                    ),
                ));
            }
            // Scaled before squaring, so that a normal of length 1e-200 or
            // 1e200 is a direction, not zero or infinity.
            let big = n[0].abs().max(n[1].abs());
            if big == 0.0 {
                return Err(Error::task(file, field("normal"), "is the zero vector"));
            }
            let m = [n[0] / big, n[1] / big];
            let len = (m[0] * m[0] + m[1] * m[1]).sqrt();
            let nu = [m[0] / len, m[1] / len];
            // Into the object: every edge through the point has it on its
            // inner side, and a small step along it enters the polygon.
            let mut into = true;
            for (e0, e1) in polygon.edges() {
                if segment_distance(s, e0, e1) <= tol {
                    let t = [e1[0] - e0[0], e1[1] - e0[1]];
                    let inward = [-t[1], t[0]];
                    let interior =
                        segment_distance(s, e0, e0) > tol && segment_distance(s, e1, e1) > tol;
                    if interior && inward[0] * nu[0] + inward[1] * nu[1] <= 0.0 {
                        into = false;
                    }
                }
            }
            let eps = 1e-4 * polygon.diameter();
            if !polygon.contains([s[0] + eps * nu[0], s[1] + eps * nu[1]]) {
                into = false;
            }
            if !into {
                return Err(Error::task(
                    file,
                    field("normal"),
                    format!(
                        "({}, {}) points out of the object; give the inward normal",
                        n[0], n[1]
                    ),
                ));
            }
            Pusher::point(sec.name.clone(), s, nu, mu, scale)
                .map(with_range)
                .map_err(|e| Error::task(file, label.clone(), e.to_string()))
        }
        _ => Err(Error::task(
            file,
            label.clone(),
            "give either a and b (a line pusher) or point and normal (a point pusher)",
        )),
    }
}
