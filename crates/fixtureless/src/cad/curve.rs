//! Curves made polylines: Béziers (an SVG's) and circular arcs (a DXF's),
//! flattened to within a tolerance with their area kept.
//!
//! A chord cuts inside the convex side of its curve, by its sag `s`, and
//! the area between them is about `2/3 · s` times the chord's length: a
//! washer flattened to 0.05 mm loses 0.2 % of its area that way. So every
//! interior vertex of a flattened curve is moved out by `2/3 · s`: for a
//! vertex `p` between `a` and `b` on a curve of slowly varying curvature,
//! `p − (a + b)/2` is `4 s` along the normal, and the vertex moves by a
//! sixth of it. The chords then cross the curve, the area is kept to the
//! second order, and no point is farther than `2/3 · s ≤ tol` from it. A
//! circular arc's vertices go exactly where its area is kept, at
//! `r' = r √(φ / sin φ)` for chords of `φ`. The curve's ends stay where
//! they are (they are shared with the next piece).

/// The number of chords for a sag of at most `tol` on an arc of `radius`
/// turning `sweep` radians.
pub(super) fn arc_chords(radius: f64, sweep: f64, tol: f64) -> usize {
    // s = r (1 − cos(φ/2)) ≤ tol for each chord's angle φ.
    let c = (1.0 - tol / radius.max(1e-12)).clamp(-1.0, 1.0);
    let phi = 2.0 * c.acos();
    let n = if phi > 0.0 {
        (sweep.abs() / phi).ceil()
    } else {
        1.0
    };
    n.clamp(1.0, 100_000.0) as usize
}

/// Moves the interior vertices of an open polyline along a curve out by
/// two thirds of their chords' sag (the module's rule).
fn keep_area(pts: &mut [[f64; 2]]) {
    let n = pts.len();
    if n < 3 {
        return;
    }
    let orig = pts.to_vec();
    for i in 1..n - 1 {
        let (a, p, b) = (orig[i - 1], orig[i], orig[i + 1]);
        for k in 0..2 {
            pts[i][k] = p[k] + (p[k] - 0.5 * (a[k] + b[k])) / 6.0;
        }
    }
}

/// Points along the Bézier with control points `c`, within `tol` of it
/// (Wang's bound on the segments a flattening needs, the area kept by the
/// module's rule), the first point left out.
pub fn bezier(c: &[[f64; 2]], tol: f64, out: &mut Vec<[f64; 2]>) {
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
    let mut pts = Vec::with_capacity(n + 1);
    for k in 0..=n {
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
        pts.push(p[0]);
    }
    keep_area(&mut pts);
    out.extend_from_slice(&pts[1..]);
}

/// The radius at which a polygon's vertices keep the area of the circle of
/// `radius` it follows in chords of `phi` radians: each chord's triangle,
/// `½ r'² sin φ`, equals its sector, `½ r² φ` (the module's rule, exact for
/// a circle: `r' − r ≈ ⅔ s`).
fn kept_radius(radius: f64, phi: f64) -> f64 {
    if phi.abs() < 1e-9 {
        radius
    } else {
        radius * (phi.abs() / phi.abs().sin()).sqrt()
    }
}

/// Points along the circular arc about `centre` of `radius` from angle
/// `start` turning `sweep` radians (counter-clockwise when positive),
/// within `tol` of it, both ends on it and the others at the radius that
/// keeps the area.
pub fn arc(centre: [f64; 2], radius: f64, start: f64, sweep: f64, tol: f64) -> Vec<[f64; 2]> {
    let n = arc_chords(radius, sweep, tol);
    let out = kept_radius(radius, sweep / n as f64);
    (0..=n)
        .map(|k| {
            let a = start + sweep * k as f64 / n as f64;
            let r = if k == 0 || k == n { radius } else { out };
            [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
        })
        .collect()
}

/// A full circle as a closed ring (counter-clockwise), within `tol` of it,
/// its area the circle's.
pub fn circle(centre: [f64; 2], radius: f64, tol: f64) -> Vec<[f64; 2]> {
    let n = arc_chords(radius, std::f64::consts::TAU, tol).max(8);
    let r = kept_radius(radius, std::f64::consts::TAU / n as f64);
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
        })
        .collect()
}

/// The arc of a polyline's bulge (DXF: `tan(θ/4)` of the included angle
/// `θ`, counter-clockwise when positive) from `a` to `b`, within `tol`,
/// both ends included.
pub fn bulge(a: [f64; 2], b: [f64; 2], bulge: f64, tol: f64) -> Vec<[f64; 2]> {
    let chord = (b[0] - a[0]).hypot(b[1] - a[1]);
    if bulge.abs() < 1e-12 || chord < 1e-12 || !bulge.is_finite() {
        return vec![a, b];
    }
    let theta = 4.0 * bulge.atan();
    let radius = chord / (2.0 * (theta / 2.0).sin()).abs();
    // The centre lies on the chord's perpendicular bisector, at distance
    // r·cos(θ/2) from its midpoint, on the left for a counter-clockwise arc.
    let m = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
    let u = [(b[0] - a[0]) / chord, (b[1] - a[1]) / chord];
    let left = [-u[1], u[0]];
    let h = radius * (theta / 2.0).cos() * theta.signum();
    let c = [m[0] + left[0] * h, m[1] + left[1] * h];
    let start = (a[1] - c[1]).atan2(a[0] - c[0]);
    let mut pts = arc(c, radius, start, theta, tol);
    // The ends exactly the polyline's vertices.
    pts[0] = a;
    *pts.last_mut().expect("an arc has two ends") = b;
    pts
}

/// A point of the NURBS curve of `degree` with control points `ctrl`,
/// `weights` (all 1 when empty) and `knots` at parameter `u` (de Boor's
/// algorithm in homogeneous coordinates).
fn nurbs_at(ctrl: &[[f64; 2]], weights: &[f64], knots: &[f64], degree: usize, u: f64) -> [f64; 2] {
    let n = ctrl.len();
    let w = |i: usize| if weights.is_empty() { 1.0 } else { weights[i] };
    // The span: knots[k] <= u < knots[k + 1], within the curve's domain.
    let mut k = degree;
    while k + 1 < n && knots[k + 1] <= u {
        k += 1;
    }
    let mut d: Vec<[f64; 3]> = (0..=degree)
        .map(|j| {
            let i = j + k - degree;
            [ctrl[i][0] * w(i), ctrl[i][1] * w(i), w(i)]
        })
        .collect();
    for r in 1..=degree {
        for j in (r..=degree).rev() {
            let i = j + k - degree;
            let den = knots[i + 1 + degree - r] - knots[i];
            let a = if den.abs() < 1e-300 {
                0.0
            } else {
                (u - knots[i]) / den
            };
            let prev = d[j - 1];
            for (c, q) in d[j].iter_mut().zip(prev) {
                *c = (1.0 - a) * q + a * *c;
            }
        }
    }
    let p = d[degree];
    [p[0] / p[2], p[1] / p[2]]
}

/// Why a spline's data cannot be a NURBS curve, or `None`.
fn spline_fault(
    ctrl: &[[f64; 2]],
    weights: &[f64],
    knots: &[f64],
    degree: usize,
) -> Option<&'static str> {
    let n = ctrl.len();
    if degree == 0 || n < degree + 1 {
        return Some("too few control points for its degree");
    }
    if knots.len() != n + degree + 1 {
        return Some("knots that do not match its control points");
    }
    if knots.iter().any(|k| !k.is_finite()) || knots.windows(2).any(|w| w[1] < w[0]) {
        return Some("knots out of order");
    }
    if knots[n] <= knots[degree] {
        return Some("an empty parameter range");
    }
    if !(weights.is_empty()
        || (weights.len() == n && weights.iter().all(|w| *w > 0.0 && w.is_finite())))
    {
        return Some("weights that are not one positive number per control point");
    }
    if ctrl.iter().flatten().any(|c| !c.is_finite()) {
        return Some("a control point that is not finite");
    }
    None
}

/// Points along a NURBS curve (a DXF SPLINE), both ends included, within
/// `tol` of it: the parameter range cut evenly, twice as finely until every
/// chord's midpoint is within `tol` of the curve's, the area then kept by
/// the module's rule. `Err`: why the data is not a curve.
pub fn spline(
    ctrl: &[[f64; 2]],
    weights: &[f64],
    knots: &[f64],
    degree: usize,
    tol: f64,
) -> Result<Vec<[f64; 2]>, &'static str> {
    if let Some(why) = spline_fault(ctrl, weights, knots, degree) {
        return Err(why);
    }
    let (u0, u1) = (knots[degree], knots[ctrl.len()]);
    let at = |u: f64| nurbs_at(ctrl, weights, knots, degree, u.min(u1));
    let mut n = 8 * (ctrl.len() - degree);
    let pts = loop {
        let pts: Vec<[f64; 2]> = (0..=n)
            .map(|k| at(u0 + (u1 - u0) * k as f64 / n as f64))
            .collect();
        let fine = (0..n).all(|k| {
            let m = at(u0 + (u1 - u0) * (k as f64 + 0.5) / n as f64);
            let (a, b) = (pts[k], pts[k + 1]);
            let c = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            (m[0] - c[0]).hypot(m[1] - c[1]) <= tol
        });
        if fine || n >= 200_000 {
            break pts;
        }
        n *= 2;
    };
    let mut pts = pts;
    keep_area(&mut pts);
    Ok(pts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};

    fn ring_area(r: &[[f64; 2]]) -> f64 {
        (0..r.len())
            .map(|i| {
                let (p, q) = (r[i], r[(i + 1) % r.len()]);
                p[0] * q[1] - q[0] * p[1]
            })
            .sum::<f64>()
            / 2.0
    }

    /// The largest distance of the polyline's chords from the circle.
    fn worst(pts: &[[f64; 2]], c: [f64; 2], r: f64, closed: bool) -> f64 {
        let n = pts.len();
        let segs = if closed { n } else { n - 1 };
        let mut w = 0.0f64;
        for i in 0..segs {
            let (p, q) = (pts[i], pts[(i + 1) % n]);
            for k in 0..=20 {
                let t = k as f64 / 20.0;
                let x = [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
                w = w.max(((x[0] - c[0]).hypot(x[1] - c[1]) - r).abs());
            }
        }
        w
    }

    #[test]
    fn a_flattened_circle_keeps_its_area_and_stays_within_the_tolerance() {
        for (r, tol) in [(20.0, 0.05), (5.0, 0.05), (100.0, 0.01), (3.0, 0.2)] {
            let ring = circle([1.0, -2.0], r, tol);
            let exact = PI * r * r;
            let got = ring_area(&ring);
            assert!(
                (got - exact).abs() < 1e-4 * exact,
                "r {r} tol {tol}: area {got} against {exact}"
            );
            assert!(worst(&ring, [1.0, -2.0], r, true) <= tol, "r {r} tol {tol}");
        }
    }

    #[test]
    fn a_bulge_of_one_is_a_half_circle_on_the_left_when_positive() {
        let pts = bulge([0.0, 0.0], [10.0, 0.0], 1.0, 0.01);
        // Counter-clockwise from (0,0) to (10,0) about (5,0): through (5,-5).
        let low = pts.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        assert!((low + 5.0).abs() < 0.01, "{low}");
        assert!(pts.iter().all(|p| p[1] <= 1e-9));
        assert_eq!(pts[0], [0.0, 0.0]);
        assert_eq!(*pts.last().unwrap(), [10.0, 0.0]);
        assert!(worst(&pts, [5.0, 0.0], 5.0, false) <= 0.01);
        let neg = bulge([0.0, 0.0], [10.0, 0.0], -1.0, 0.01);
        assert!(neg.iter().all(|p| p[1] >= -1e-9));
    }

    #[test]
    fn an_arc_sweeps_the_angle_it_is_given() {
        let pts = arc([0.0, 0.0], 10.0, 0.0, PI / 2.0, 0.05);
        assert!((pts[0][0] - 10.0).abs() < 1e-12);
        let e = pts.last().unwrap();
        assert!(e[0].abs() < 1e-9 && (e[1] - 10.0).abs() < 1e-9);
        assert!(worst(&pts, [0.0, 0.0], 10.0, false) <= 0.05);
        // 10 (1 − cos(φ/2)) ≤ 0.05: chords of 0.2 rad, 32 to the turn.
        assert_eq!(arc([0.0, 0.0], 10.0, 0.0, TAU, 0.05).len(), 33);
    }

    #[test]
    fn a_flattened_cubic_quarter_circle_stays_within_the_tolerance() {
        // The usual cubic for a quarter of the unit circle, scaled to 20 mm.
        let k = 0.552_284_749_8 * 20.0;
        let c = [[20.0, 0.0], [20.0, k], [k, 20.0], [0.0, 20.0]];
        for tol in [0.05, 0.01] {
            let mut out = vec![c[0]];
            bezier(&c, tol, &mut out);
            // The cubic is within 3e-4 of the circle at this size.
            assert!(worst(&out, [0.0, 0.0], 20.0, false) <= tol + 6e-3, "{tol}");
            assert_eq!(*out.last().unwrap(), c[3]);
        }
    }

    #[test]
    fn a_rational_quadratic_spline_circle_keeps_its_area() {
        // The nine-point NURBS circle of radius 10.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let ctrl = [
            [10.0, 0.0],
            [10.0, 10.0],
            [0.0, 10.0],
            [-10.0, 10.0],
            [-10.0, 0.0],
            [-10.0, -10.0],
            [0.0, -10.0],
            [10.0, -10.0],
            [10.0, 0.0],
        ];
        let weights = [1.0, h, 1.0, h, 1.0, h, 1.0, h, 1.0];
        let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0];
        let mut pts = spline(&ctrl, &weights, &knots, 2, 0.01).unwrap();
        assert_eq!(pts[0], [10.0, 0.0]);
        let last = pts.pop().unwrap();
        assert!((last[0] - 10.0).abs() < 1e-12 && last[1].abs() < 1e-12);
        assert!(worst(&pts, [0.0, 0.0], 10.0, true) <= 0.01);
        let exact = PI * 100.0;
        assert!(
            (ring_area(&pts) - exact).abs() < 2e-4 * exact,
            "{}",
            ring_area(&pts)
        );
        // Knots that do not fit are said, not evaluated.
        assert!(spline(&ctrl, &weights, &knots[1..], 2, 0.01).is_err());
        assert!(spline(&ctrl, &[1.0], &knots, 2, 0.01).is_err());
    }
}
