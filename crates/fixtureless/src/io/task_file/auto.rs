//! `[auto_pushers]`: pushers made from the polygon, so that a user need not
//! type every face. A line pusher on every maximal straight face (collinear
//! edges merged), named `face-0`, `face-1`, … in polygon order from the
//! first corner at or after vertex 0; a point pusher at every convex vertex,
//! `vertex-k`, its normal along the corner's inward bisector. An explicit
//! `[[pusher]]` on the same face (or at the same point) replaces the
//! automatic one.

use super::schema::{AutoPushersSection, PusherSection};
use super::values::friction_spec;
use crate::contact::Pusher;
use crate::error::Error;
use crate::geometry::{corners, faces, segment_distance, Polygon};

/// The automatic pushers of `sec` not replaced by an explicit one.
pub(super) fn auto_pushers(
    file: &str,
    sec: &AutoPushersSection,
    polygon: &Polygon,
    explicit: &[PusherSection],
    moment_scale: f64,
    ledge_friction: Option<super::schema::FrictionSpec>,
) -> Result<Vec<Pusher>, Error> {
    let spec = sec.friction.or(ledge_friction).ok_or_else(|| {
        Error::task(
            file,
            "auto_pushers.friction",
            super::pusher::MISSING_FRICTION,
        )
    })?;
    let (mu, range) = friction_spec(file, "auto_pushers.friction", spec)?;
    let with_range = |p: Pusher| match range {
        Some(r) => p.with_friction_range(r),
        None => p,
    };
    let tol = 1e-6 * polygon.diameter();
    let mut out = Vec::new();
    let fail = |e: crate::contact::PusherError| Error::task(file, "auto_pushers", e.to_string());
    if sec.edges {
        for (k, (a, b)) in faces(polygon).into_iter().enumerate() {
            let replaced = explicit.iter().any(|p| match (p.a, p.b) {
                (Some(pa), Some(pb)) => {
                    segment_distance(pa.0, a, b) <= tol && segment_distance(pb.0, a, b) <= tol
                }
                _ => false,
            });
            if !replaced {
                out.push(with_range(
                    Pusher::line(format!("face-{k}"), a, b, mu, moment_scale).map_err(fail)?,
                ));
            }
        }
    }
    if sec.vertices {
        let v = polygon.vertices();
        let n = v.len();
        for i in corners(polygon) {
            let (p, q, r) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
            let unit = |d: [f64; 2]| {
                let l = d[0].hypot(d[1]);
                [d[0] / l, d[1] / l]
            };
            let t1 = unit([q[0] - p[0], q[1] - p[1]]);
            let t2 = unit([r[0] - q[0], r[1] - q[1]]);
            if t1[0] * t2[1] - t1[1] * t2[0] <= 0.0 {
                continue; // a reflex corner: no feature can push it alone
            }
            // Inward (left) normals of both edges; the bisector points in.
            let normal = unit([-t1[1] - t2[1], t1[0] + t2[0]]);
            let replaced = explicit.iter().any(|e| {
                e.point
                    .is_some_and(|s| (s.0[0] - q[0]).hypot(s.0[1] - q[1]) <= tol)
            });
            if !replaced {
                out.push(with_range(
                    Pusher::point(format!("vertex-{i}"), q, normal, mu, moment_scale)
                        .map_err(fail)?,
                ));
            }
        }
    }
    Ok(out)
}
