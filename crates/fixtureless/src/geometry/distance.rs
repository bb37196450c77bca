//! The signed distance of a point to a polygon's outline (the pad's
//! clearance, the planner's most frequent geometric query): over every
//! edge, or over the edges near the point when the outline has many
//! ([`super::edge_index`]; the same result to the last bit).

use super::edge_index::{EdgeIndex, MIN_EDGES};
use super::Polygon;
use std::sync::{Arc, OnceLock};

/// [`EdgeIndex`], built when first needed and shared by the polygon's
/// clones (the outline's vertices never change once validated); derived
/// from the vertices, so it takes no part in comparisons.
#[derive(Debug, Clone, Default)]
pub(super) struct LazyEdgeIndex(Arc<OnceLock<Option<EdgeIndex>>>);

impl PartialEq for LazyEdgeIndex {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Whether edge `b → a` crosses the ray from `p` to `+x` (crossing number).
#[inline]
fn crosses_ray(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> bool {
    (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
}

/// The squared distance from `p` to edge `b → a`, `inv_len2 = 1 / |a − b|²`.
#[inline]
fn edge_distance2(a: [f64; 2], b: [f64; 2], inv_len2: f64, p: [f64; 2]) -> f64 {
    let e = [a[0] - b[0], a[1] - b[1]];
    let w = [p[0] - b[0], p[1] - b[1]];
    let t = ((w[0] * e[0] + w[1] * e[1]) * inv_len2).clamp(0.0, 1.0);
    let dx = w[0] - t * e[0];
    let dz = w[1] - t * e[1];
    dx * dx + dz * dz
}

impl Polygon {
    /// Signed distance to the outline alone: the distance to the nearest
    /// edge, positive inside (crossing number). Over the edges near `p`
    /// when the outline has many (`edge_index.rs`, the same result).
    pub(super) fn outline_signed_distance(&self, p: [f64; 2]) -> f64 {
        let n = self.vertices.len();
        let v = &self.vertices;
        let edge = |i: usize| (v[i], v[(i + n - 1) % n]);
        let indexed = if n >= MIN_EDGES {
            self.edge_index
                .0
                .get_or_init(|| {
                    let d2 = |i: usize, p: [f64; 2]| {
                        let (a, b) = edge(i);
                        edge_distance2(a, b, self.inverse_edge_length2[i], p)
                    };
                    EdgeIndex::new(v, self.bounds, d2)
                })
                .as_ref()
                .and_then(|index| {
                    index.query(
                        p,
                        |i| {
                            let (a, b) = edge(i);
                            crosses_ray(a, b, p)
                        },
                        |i| {
                            let (a, b) = edge(i);
                            edge_distance2(a, b, self.inverse_edge_length2[i], p)
                        },
                    )
                })
        } else {
            None
        };
        let (inside, d2) = indexed.unwrap_or_else(|| self.outline_by_loop(p));
        let d = d2.sqrt();
        if inside {
            d
        } else {
            -d
        }
    }

    /// `(inside, d²)` of `p` against the outline, over every edge.
    pub(super) fn outline_by_loop(&self, p: [f64; 2]) -> (bool, f64) {
        let v = &self.vertices;
        let mut inside = false;
        let mut d2 = f64::INFINITY;
        let mut b = v[v.len() - 1];
        for (&a, &inv_len2) in v.iter().zip(&self.inverse_edge_length2) {
            if crosses_ray(a, b, p) {
                inside = !inside;
            }
            d2 = d2.min(edge_distance2(a, b, inv_len2, p));
            b = a;
        }
        (inside, d2)
    }
}
