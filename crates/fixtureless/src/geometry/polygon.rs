//! A simple polygon, counter-clockwise as drawn (`x` right, `z` up),
//! optionally with holes (`holes.rs`): the object's cross-section.

/// Why a vertex list is not a valid object polygon.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PolygonError {
    /// Fewer than three vertices.
    #[error("needs at least 3 vertices, got {0}")]
    TooFewVertices(usize),
    /// A coordinate is NaN or infinite.
    #[error("vertex {0} is not a finite number")]
    NonFinite(usize),
    /// Two consecutive vertices coincide (a zero-length edge).
    #[error("vertex {0} repeats the previous vertex (zero-length edge)")]
    RepeatedVertex(usize),
    /// The enclosed area is zero (all vertices collinear).
    #[error("encloses zero area")]
    ZeroArea,
    /// Two edges cross or overlap.
    #[error(
        "is self-intersecting: edge {0} and edge {1} cross (edge k runs from vertex k to k+1)"
    )]
    SelfIntersecting(usize, usize),
    /// Two non-adjacent edges that do not cross come closer than the
    /// polygon's tolerance (`1e-6` of its coordinates' size): a feature that
    /// small (a 1e-9 mm chamfer) cannot be told apart from a touch.
    #[error(
        "has edges {0} and {1} that come within {2:.3e} mm of each other, closer than the tolerance of {3:.3e} mm (a millionth of the part's size) at which edges count as touching; remove or widen the tiny feature between them (edge k runs from vertex k to k+1)"
    )]
    NearlyTouching(usize, usize, f64, f64),
    /// The vertices run clockwise as drawn.
    #[error("runs clockwise; list the vertices counter-clockwise as drawn (x right, z up)")]
    Clockwise,
    /// A hole is not a valid simple polygon.
    #[error("hole {0} {1}")]
    Hole(usize, Box<PolygonError>),
    /// A hole's vertex lies outside the outline (or on it).
    #[error("hole {0} is not inside the outline: its vertex {1} lies outside it or on it")]
    HoleOutside(usize, usize),
    /// A hole's edge touches or crosses the outline.
    #[error("hole {0} touches or crosses the outline (its edge {1} and the outline's edge {2}): a hole must lie inside, apart from it")]
    HoleTouchesOutline(usize, usize, usize),
    /// Two holes touch, cross or nest.
    #[error("holes {0} and {1} touch, cross or lie one inside the other: holes must lie apart")]
    HolesTouch(usize, usize),
}

/// A validated simple polygon with counter-clockwise vertices.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    pub(super) vertices: Vec<[f64; 2]>,
    pub(super) area: f64,
    pub(super) centroid: [f64; 2],
    /// Polar second moment of area about the frame origin, mm⁴.
    pub(super) polar_moment_origin: f64,
    /// For a convex polygon, its edges' inward half-planes `(n, d)` with
    /// `n` a unit normal: `n · p − d` is the distance inside edge `i`'s
    /// line. `None` for a non-convex polygon.
    half_planes: Option<Vec<([f64; 2], f64)>>,
    /// Per vertex `i`: `1 / |v_i − v_{i−1}|²`, for the distance to the
    /// edge that ends there without a division.
    pub(super) inverse_edge_length2: Vec<f64>,
    /// The convex hull, for support queries (`hull.rs`).
    pub(super) hull: super::hull::SupportHull,
    pub(super) bounds: ([f64; 2], [f64; 2]),
    /// The holes, each counter-clockwise, inside the outline and apart
    /// (`holes.rs`); area, centroid and moment above already exclude them.
    pub(super) holes: Vec<Polygon>,
    /// The grid over the outline's edges, built at the first distance
    /// query of a polygon of many edges (`edge_index.rs`).
    pub(super) edge_index: super::distance::LazyEdgeIndex,
}

pub(crate) use super::segment::{cross, dot, point_segment_distance, segments_touch, sub};

impl Polygon {
    /// Validates a vertex list: at least 3 finite vertices, no zero-length
    /// edge, non-zero area, no self-intersection, counter-clockwise.
    pub fn new(vertices: Vec<[f64; 2]>) -> Result<Self, PolygonError> {
        let n = vertices.len();
        if n < 3 {
            return Err(PolygonError::TooFewVertices(n));
        }
        if let Some(i) = vertices
            .iter()
            .position(|v| !v[0].is_finite() || !v[1].is_finite())
        {
            return Err(PolygonError::NonFinite(i));
        }
        for i in 0..n {
            if vertices[i] == vertices[(i + n - 1) % n] {
                return Err(PolygonError::RepeatedVertex(i));
            }
        }
        let scale = vertices
            .iter()
            .fold(0.0f64, |m, v| m.max(v[0].abs()).max(v[1].abs()))
            .max(1e-300);
        let mut twice_area = 0.0;
        let mut cx = 0.0;
        let mut cz = 0.0;
        let mut polar = 0.0;
        for i in 0..n {
            let a = vertices[i];
            let b = vertices[(i + 1) % n];
            let c = cross(a, b);
            twice_area += c;
            cx += (a[0] + b[0]) * c;
            cz += (a[1] + b[1]) * c;
            polar += c
                * (a[0] * a[0]
                    + a[0] * b[0]
                    + b[0] * b[0]
                    + a[1] * a[1]
                    + a[1] * b[1]
                    + b[1] * b[1]);
        }
        let area = 0.5 * twice_area;
        // All vertices on one line: no area at all. Against the vertex
        // farthest from the first, every other vertex's offset from their
        // line is within a factor 2 of the largest triangle spanned from the
        // first vertex, in O(n).
        let v0 = vertices[0];
        let far = vertices
            .iter()
            .copied()
            .max_by(|a, b| dot(sub(*a, v0), sub(*a, v0)).total_cmp(&dot(sub(*b, v0), sub(*b, v0))))
            .expect("at least 3 vertices");
        let spread = vertices
            .iter()
            .map(|w| cross(sub(far, v0), sub(*w, v0)).abs())
            .fold(0.0, f64::max);
        if spread <= 1e-12 * scale * scale {
            return Err(PolygonError::ZeroArea);
        }
        // Self-intersection: no two non-adjacent edges may touch, and
        // adjacent edges must not fold back onto each other.
        let eps = 1e-12 * scale * scale;
        if let Some((i, j)) = super::simple::self_intersection(&vertices, eps) {
            return Err(super::simple::touch_or_cross(&vertices, i, j, eps));
        }
        if area.abs() <= 1e-12 * scale * scale {
            return Err(PolygonError::ZeroArea);
        }
        if area < 0.0 {
            return Err(PolygonError::Clockwise);
        }
        let k = 1.0 / (6.0 * area);
        let half_planes = convex_half_planes(&vertices);
        let inverse_edge_length2 = (0..n)
            .map(|i| {
                let e = sub(vertices[i], vertices[(i + n - 1) % n]);
                1.0 / dot(e, e)
            })
            .collect();
        let bounds = vertices.iter().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), v| {
                (
                    [lo[0].min(v[0]), lo[1].min(v[1])],
                    [hi[0].max(v[0]), hi[1].max(v[1])],
                )
            },
        );
        Ok(Polygon {
            bounds,
            hull: super::hull::SupportHull::new(&vertices),
            vertices,
            area,
            centroid: [cx * k, cz * k],
            polar_moment_origin: polar / 12.0,
            half_planes,
            inverse_edge_length2,
            holes: Vec::new(),
            edge_index: Default::default(),
        })
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// Number of vertices (and of edges).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always false: a valid polygon has at least three vertices.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Edge `i`, from vertex `i` to vertex `i + 1`.
    pub fn edge(&self, i: usize) -> ([f64; 2], [f64; 2]) {
        let n = self.vertices.len();
        (self.vertices[i % n], self.vertices[(i + 1) % n])
    }

    /// Iterates over the edges `(a, b)` in order.
    pub fn edges(&self) -> impl Iterator<Item = ([f64; 2], [f64; 2])> + '_ {
        (0..self.vertices.len()).map(move |i| self.edge(i))
    }

    /// Enclosed area, mm².
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Area centroid.
    pub fn centroid(&self) -> [f64; 2] {
        self.centroid
    }

    /// Radius of gyration about `point`: `sqrt(J_point / A)` with `J` the polar
    /// second moment of area (parallel-axis theorem from the origin).
    pub fn radius_of_gyration(&self, point: [f64; 2]) -> f64 {
        let c = self.centroid;
        let j = self.polar_moment_origin - 2.0 * self.area * dot(point, c)
            + self.area * dot(point, point);
        (j / self.area).max(0.0).sqrt()
    }

    /// Axis-aligned bounding box `([x_min, z_min], [x_max, z_max])`.
    pub fn bounding_box(&self) -> ([f64; 2], [f64; 2]) {
        self.bounds
    }

    /// The length of the bounding box's diagonal, a scale for tolerances.
    pub fn diameter(&self) -> f64 {
        let (lo, hi) = self.bounding_box();
        ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2)).sqrt()
    }

    /// Whether `p` lies in the material: inside or on the outline, and in
    /// no hole (its boundary counts as material).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        self.outline_contains(p) && self.holes.iter().all(|h| h.signed_distance(p) <= 0.0)
    }

    /// Whether `p` lies inside or on the outline, holes ignored (crossing
    /// number).
    fn outline_contains(&self, p: [f64; 2]) -> bool {
        let mut inside = false;
        let n = self.vertices.len();
        let mut j = n - 1;
        for i in 0..n {
            let a = self.vertices[i];
            let b = self.vertices[j];
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                if p[0] < x {
                    inside = !inside;
                }
            }
            j = i;
        }
        inside
    }

    /// Distance from `p` to the nearest edge of the outline (where pushers
    /// live; holes are not asked), and that edge's index.
    pub fn distance_to_boundary(&self, p: [f64; 2]) -> (f64, usize) {
        let mut best = (f64::INFINITY, 0);
        for (i, (a, b)) in self.edges().enumerate() {
            let d = point_segment_distance(p, a, b);
            if d < best.0 {
                best = (d, i);
            }
        }
        best
    }

    /// Signed clearance of a disk of radius `r` at `center`: the distance from
    /// the disk to the boundary when the centre is inside (positive when the
    /// whole disk lies in the polygon), negative otherwise.
    ///
    /// On a convex polygon an inside centre's distance is the least distance
    /// inside the edges' lines, `min_i (n_i · p − d_i)` (the polygon is the
    /// intersection of their half-planes), one dot product per edge; the
    /// full [`Self::signed_distance`] is taken only outside.
    ///
    /// With holes, the disk must also stay out of every hole: the least of
    /// the outline's clearance and each hole's (`−` its signed distance).
    #[inline]
    pub fn disk_clearance(&self, center: [f64; 2], r: f64) -> f64 {
        if let Some(planes) = &self.half_planes {
            let depth = planes
                .iter()
                .fold(f64::INFINITY, |m, &(n, d)| m.min(dot(n, center) - d));
            if depth >= 0.0 {
                return self.away_from_holes(center, depth) - r;
            }
        }
        self.signed_distance(center) - r
    }

    /// Whether every interior angle is at most 180°.
    pub fn is_convex(&self) -> bool {
        self.half_planes.is_some()
    }

    /// Signed distance from `p` to the boundary, holes' included: positive
    /// in the material, negative outside it or in a hole (one pass over the
    /// edges; 1-Lipschitz in `p`). With holes it is `min(d_outline, −d_hole
    /// for each hole)`: the holes lie inside the outline and apart.
    pub fn signed_distance(&self, p: [f64; 2]) -> f64 {
        let d = self.outline_signed_distance(p);
        self.away_from_holes(p, d)
    }

    /// `d`, or less when `p` is nearer a hole than that (inside one:
    /// negative).
    #[inline]
    fn away_from_holes(&self, p: [f64; 2], d: f64) -> f64 {
        self.holes
            .iter()
            .fold(d, |m, h| m.min(-h.outline_signed_distance(p)))
    }

    /// Whether the whole disk of radius `r` at `center` lies inside (non-convex
    /// polygons included), up to `tol` mm.
    pub fn contains_disk(&self, center: [f64; 2], r: f64, tol: f64) -> bool {
        self.disk_clearance(center, r) >= -tol
    }

    /// Whether `p` lies in the polygon's convex hull, within `tol` mm
    /// (against the hull built once, `O(h)`).
    pub fn hull_contains(&self, p: [f64; 2], tol: f64) -> bool {
        let hull = self.hull.vertices();
        let n = hull.len();
        (0..n).all(|i| {
            let a = hull[i];
            let b = hull[(i + 1) % n];
            let e = sub(b, a);
            let len = dot(e, e).sqrt();
            // Counter-clockwise hull: inside is on the left of each edge.
            cross(e, sub(p, a)) >= -tol * len
        })
    }
}

/// The inward half-planes of a counter-clockwise polygon whose every turn
/// is to the left (collinear vertices allowed), or `None`.
fn convex_half_planes(vertices: &[[f64; 2]]) -> Option<Vec<([f64; 2], f64)>> {
    let n = vertices.len();
    let convex = (0..n).all(|i| {
        let (a, b, c) = (vertices[i], vertices[(i + 1) % n], vertices[(i + 2) % n]);
        cross(sub(b, a), sub(c, b)) >= 0.0
    });
    convex.then(|| {
        (0..n)
            .map(|i| {
                let (a, b) = (vertices[i], vertices[(i + 1) % n]);
                let e = sub(b, a);
                let len = e[0].hypot(e[1]);
                let normal = [-e[1] / len, e[0] / len];
                (normal, dot(normal, a))
            })
            .collect()
    })
}

#[cfg(test)]
#[path = "polygon_tests.rs"]
mod tests;
