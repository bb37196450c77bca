//! Holes in the object's cross-section (a nut's bore, a bracket's mounting
//! holes): simple polygons inside the outline and apart from it and from
//! each other. The material is the outline less the holes, so its area,
//! centroid and polar moment subtract theirs, a point in a hole is not on
//! the object, and the pad's clearance is the least of its distance to the
//! outline and to every hole ([`Polygon::disk_clearance`]). Pushers live on
//! the outline only.

use super::polygon::{cross, point_segment_distance, sub, Polygon, PolygonError};

/// Distance between segments `a b` and `c d` (0 when they cross).
fn segment_segment_distance(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    let d1 = cross(sub(d, c), sub(a, c));
    let d2 = cross(sub(d, c), sub(b, c));
    let d3 = cross(sub(b, a), sub(c, a));
    let d4 = cross(sub(b, a), sub(d, a));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

type Bounds = ([f64; 2], [f64; 2]);

fn overlaps(x: Bounds, y: Bounds, tol: f64) -> bool {
    x.0[0] <= y.1[0] + tol
        && y.0[0] <= x.1[0] + tol
        && x.0[1] <= y.1[1] + tol
        && y.0[1] <= x.1[1] + tol
}

fn segment_bounds(a: [f64; 2], b: [f64; 2]) -> Bounds {
    (
        [a[0].min(b[0]), a[1].min(b[1])],
        [a[0].max(b[0]), a[1].max(b[1])],
    )
}

/// The first pair of edges of `p` and `q`, `(i, j)`, within `tol` of each
/// other (edges of `p` outside `q`'s bounding box are skipped).
fn edges_within(p: &Polygon, q: &Polygon, tol: f64) -> Option<(usize, usize)> {
    let qb = q.bounding_box();
    p.edges().enumerate().find_map(|(i, (a, b))| {
        let eb = segment_bounds(a, b);
        if !overlaps(eb, qb, tol) {
            return None;
        }
        q.edges().enumerate().find_map(|(j, (c, d))| {
            (overlaps(eb, segment_bounds(c, d), tol) && segment_segment_distance(a, b, c, d) <= tol)
                .then_some((i, j))
        })
    })
}

impl Polygon {
    /// The outline `outline` (counter-clockwise) less the holes `holes`
    /// (each simple, either orientation), validated: every hole inside the
    /// outline, and no two of the outline and the holes within the
    /// polygon's tolerance (a millionth of its size) of each other.
    pub fn with_holes(
        outline: Vec<[f64; 2]>,
        holes: Vec<Vec<[f64; 2]>>,
    ) -> Result<Polygon, PolygonError> {
        let mut polygon = Polygon::new(outline)?;
        if holes.is_empty() {
            return Ok(polygon);
        }
        let tol = 1e-6 * polygon.diameter();
        let mut made: Vec<Polygon> = Vec::with_capacity(holes.len());
        for (k, h) in holes.into_iter().enumerate() {
            let hole = match Polygon::new(h.clone()) {
                Ok(p) => p,
                Err(PolygonError::Clockwise) => {
                    let mut r = h;
                    r.reverse();
                    Polygon::new(r).map_err(|e| PolygonError::Hole(k, Box::new(e)))?
                }
                Err(e) => return Err(PolygonError::Hole(k, Box::new(e))),
            };
            if let Some(i) = hole
                .vertices()
                .iter()
                .position(|v| polygon.outline_signed_distance(*v) <= tol)
            {
                return Err(PolygonError::HoleOutside(k, i));
            }
            if let Some((i, j)) = edges_within(&hole, &polygon, tol) {
                return Err(PolygonError::HoleTouchesOutline(k, i, j));
            }
            for (m, other) in made.iter().enumerate() {
                if !overlaps(hole.bounding_box(), other.bounding_box(), tol) {
                    continue;
                }
                let nested = other.outline_signed_distance(hole.vertices()[0]) >= -tol
                    || hole.outline_signed_distance(other.vertices()[0]) >= -tol;
                if nested || edges_within(&hole, other, tol).is_some() {
                    return Err(PolygonError::HolesTouch(m, k));
                }
            }
            made.push(hole);
        }
        let (a0, c0) = (polygon.area, polygon.centroid);
        let mut area = a0;
        let mut moment = [a0 * c0[0], a0 * c0[1]];
        for h in &made {
            area -= h.area;
            moment[0] -= h.area * h.centroid[0];
            moment[1] -= h.area * h.centroid[1];
            polygon.polar_moment_origin -= h.polar_moment_origin;
        }
        polygon.area = area;
        polygon.centroid = [moment[0] / area, moment[1] / area];
        polygon.holes = made;
        Ok(polygon)
    }

    /// The holes, each counter-clockwise.
    pub fn holes(&self) -> &[Polygon] {
        &self.holes
    }

    /// The vertex rings: the outline, then each hole.
    pub fn rings(&self) -> impl Iterator<Item = &[[f64; 2]]> + '_ {
        std::iter::once(self.vertices()).chain(self.holes.iter().map(|h| h.vertices()))
    }

    /// The hole a disk of radius `r` at `center` overlaps most, and by how
    /// much (mm: how far the disk reaches into it), or `None` when it
    /// overlaps none.
    pub fn hole_overlap(&self, center: [f64; 2], r: f64) -> Option<(usize, f64)> {
        self.holes
            .iter()
            .enumerate()
            .map(|(k, h)| (k, r + h.outline_signed_distance(center)))
            .filter(|&(_, d)| d > 0.0)
            .max_by(|a, b| a.1.total_cmp(&b.1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(c: [f64; 2], h: f64) -> Vec<[f64; 2]> {
        vec![
            [c[0] - h, c[1] - h],
            [c[0] + h, c[1] - h],
            [c[0] + h, c[1] + h],
            [c[0] - h, c[1] + h],
        ]
    }

    #[test]
    fn area_centroid_and_moment_subtract_the_holes() {
        let plate =
            Polygon::with_holes(square([0.0, 0.0], 20.0), vec![square([10.0, 0.0], 5.0)]).unwrap();
        assert!((plate.area() - (1600.0 - 100.0)).abs() < 1e-9);
        // (1600·0 − 100·10) / 1500
        assert!((plate.centroid()[0] + 1000.0 / 1500.0).abs() < 1e-12);
        // J about the origin: 1600·(2·40²/12) − (100·(2·10²/12) + 100·10²)
        let j = 1600.0 * (2.0 * 1600.0 / 12.0) - (100.0 * (200.0 / 12.0) + 100.0 * 100.0);
        let c = plate.centroid();
        let jc = j - 1500.0 * (c[0] * c[0] + c[1] * c[1]);
        assert!((plate.radius_of_gyration(c) - (jc / 1500.0).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn a_point_in_a_hole_is_off_the_material_and_a_pad_over_it_does_not_fit() {
        // Clockwise holes are accepted.
        let mut hole = square([10.0, 0.0], 5.0);
        hole.reverse();
        let plate = Polygon::with_holes(square([0.0, 0.0], 20.0), vec![hole]).unwrap();
        assert!(!plate.contains([10.0, 0.0]));
        assert!(plate.contains([-10.0, 0.0]));
        assert!((plate.signed_distance([10.0, 0.0]) + 5.0).abs() < 1e-12);
        // A pad of radius 4 at x = 0 reaches 1 mm from the hole's edge at
        // x = 5; at x = 2 it overlaps it by 1 mm.
        assert!((plate.disk_clearance([0.0, 0.0], 4.0) - 1.0).abs() < 1e-12);
        assert!((plate.disk_clearance([2.0, 0.0], 4.0) + 1.0).abs() < 1e-12);
        assert_eq!(plate.hole_overlap([2.0, 0.0], 4.0), Some((0, 1.0)));
        assert_eq!(plate.hole_overlap([-2.0, 0.0], 4.0), None);
    }

    #[test]
    fn holes_outside_touching_or_nested_are_refused() {
        let outline = square([0.0, 0.0], 20.0);
        let e =
            |holes: Vec<Vec<[f64; 2]>>| Polygon::with_holes(outline.clone(), holes).unwrap_err();
        assert_eq!(
            e(vec![square([30.0, 0.0], 5.0)]),
            PolygonError::HoleOutside(0, 0)
        );
        assert!(matches!(
            e(vec![square([16.0, 0.0], 4.0)]),
            PolygonError::HoleOutside(0, _) | PolygonError::HoleTouchesOutline(0, _, _)
        ));
        assert_eq!(
            e(vec![square([0.0, 0.0], 5.0), square([9.0, 0.0], 4.0)]),
            PolygonError::HolesTouch(0, 1)
        );
        assert_eq!(
            e(vec![square([0.0, 0.0], 8.0), square([0.0, 0.0], 2.0)]),
            PolygonError::HolesTouch(0, 1)
        );
        assert!(matches!(
            e(vec![vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]]),
            PolygonError::Hole(0, _)
        ));
        // A concave outline whose notch a hole's edge would cross, with
        // every hole vertex inside.
        let u = vec![
            [-20.0, -20.0],
            [20.0, -20.0],
            [20.0, 20.0],
            [1.0, 20.0],
            [1.0, 0.0],
            [-1.0, 0.0],
            [-1.0, 20.0],
            [-20.0, 20.0],
        ];
        let across = vec![[-10.0, 5.0], [10.0, 5.0], [10.0, 10.0], [-10.0, 10.0]];
        assert!(matches!(
            Polygon::with_holes(u, vec![across]).unwrap_err(),
            PolygonError::HoleTouchesOutline(0, _, _)
        ));
    }
}
