//! The convex hull of a point set (A. M. Andrew, "Another efficient
//! algorithm for convex hulls in two dimensions", IPL 9(5), 1979).

use super::polygon::{cross, dot, sub, Polygon};
use std::f64::consts::TAU;

/// The hull's vertices, counter-clockwise, without collinear points.
pub(crate) fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2 {
                let a = hull[hull.len() - 2];
                let b = hull[hull.len() - 1];
                if cross(sub(b, a), sub(q, a)) <= 0.0 {
                    hull.pop();
                } else {
                    break;
                }
            }
            hull.push(q);
        }
        hull.pop(); // the last point starts the other chain
    }
    hull
}

/// A convex hull ready for support queries in `O(log n)`: its vertices
/// counter-clockwise and the angles of its edges' outward normals, unwrapped
/// so that they increase (edge `i` runs from vertex `i` to `i + 1`; the
/// vertex after it is the farthest in every direction between its normal's
/// angle and the next edge's).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SupportHull {
    vertices: Vec<[f64; 2]>,
    angles: Vec<f64>,
}

impl SupportHull {
    /// The hull of `points`.
    pub fn new(points: &[[f64; 2]]) -> Self {
        let vertices = convex_hull(points);
        let h = vertices.len();
        let mut angles: Vec<f64> = Vec::with_capacity(h);
        for i in 0..h {
            let e = sub(vertices[(i + 1) % h], vertices[i]);
            // Counter-clockwise: the outside is on the right of each edge.
            let mut a = (-e[0]).atan2(e[1]);
            if let Some(&last) = angles.last() {
                while a < last {
                    a += TAU;
                }
            }
            angles.push(a);
        }
        SupportHull { vertices, angles }
    }

    /// The hull's vertices, counter-clockwise.
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// `max v · d` over the hull's vertices (the support function in the
    /// direction `d`).
    pub fn support(&self, d: [f64; 2]) -> f64 {
        let h = self.vertices.len();
        if h < 3 {
            return self
                .vertices
                .iter()
                .map(|&v| dot(v, d))
                .fold(f64::NEG_INFINITY, f64::max);
        }
        let a0 = self.angles[0];
        let mut phi = d[1].atan2(d[0]);
        while phi < a0 {
            phi += TAU;
        }
        while phi >= a0 + TAU {
            phi -= TAU;
        }
        let i = self.angles.partition_point(|&a| a <= phi).saturating_sub(1);
        // The vertex after edge i, and its neighbours against rounding.
        [i, i + 1, i + 2]
            .map(|k| dot(self.vertices[k % h], d))
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

impl Polygon {
    /// `max v · d` over the polygon's vertices (its support function in
    /// the direction `d`), in `O(log n)` on the hull built with it.
    pub fn support(&self, d: [f64; 2]) -> f64 {
        self.hull.support(d)
    }

    /// Whether the line through the segment `a`–`b` supports the polygon
    /// within `tol` mm: every vertex on one side of it (the side of the
    /// polygon's centroid) or on it. A face on such a line can rest on a
    /// flat surface without any other part of the polygon reaching past it.
    pub fn is_supported_by(&self, a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
        let e = sub(b, a);
        let len = dot(e, e).sqrt();
        if len == 0.0 {
            return false;
        }
        let mut n = [e[1] / len, -e[0] / len];
        if dot(sub(self.centroid(), a), n) > 0.0 {
            n = [-n[0], -n[1]];
        }
        self.hull.support(n) <= dot(a, n) + tol
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An L, counter-clockwise: its inner corner is not on the hull.
    const L: [[f64; 2]; 6] = [
        [0.0, 0.0],
        [40.0, 0.0],
        [40.0, 20.0],
        [20.0, 20.0],
        [20.0, 40.0],
        [0.0, 40.0],
    ];

    /// The support function against a scan of every vertex, in many
    /// directions, on a 1000-gon and on an L.
    #[test]
    fn support_matches_a_scan_of_every_vertex() {
        let n = 1000;
        let disc: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let t = TAU * k as f64 / n as f64;
                [30.0 * t.cos() + 3.0, 20.0 * t.sin() - 1.0]
            })
            .collect();
        for points in [disc, L.to_vec()] {
            let hull = SupportHull::new(&points);
            for k in 0..997 {
                let t = TAU * k as f64 / 997.0 - 7.0;
                let d = [t.cos(), t.sin()];
                let scan = points
                    .iter()
                    .map(|&v| dot(v, d))
                    .fold(f64::NEG_INFINITY, f64::max);
                assert!((hull.support(d) - scan).abs() < 1e-9, "{d:?}");
            }
        }
    }

    #[test]
    fn an_outer_face_supports_an_l_and_an_inner_one_does_not() {
        let l = Polygon::new(L.to_vec()).unwrap();
        assert!(l.is_supported_by([0.0, 0.0], [40.0, 0.0], 1e-9));
        assert!(l.is_supported_by([40.0, 0.0], [0.0, 0.0], 1e-9));
        assert!(l.is_supported_by([10.0, 0.0], [30.0, 0.0], 1e-9));
        assert!(!l.is_supported_by([40.0, 20.0], [20.0, 20.0], 1e-9));
        assert!(!l.is_supported_by([20.0, 20.0], [20.0, 40.0], 1e-9));
    }

    #[test]
    fn the_hull_of_an_l_drops_the_inner_corner() {
        let h = convex_hull(&L);
        assert_eq!(
            h,
            vec![
                [0.0, 0.0],
                [40.0, 0.0],
                [40.0, 20.0],
                [20.0, 40.0],
                [0.0, 40.0]
            ]
        );
    }
}
