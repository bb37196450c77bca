//! A polygon's corners and maximal straight faces (collinear edges
//! merged): what `[auto_pushers]` makes pushers of, and what the planner's
//! diagnosis counts as faces that could be pushers.

use super::Polygon;

/// The corners of `polygon`: vertices where the boundary turns.
pub fn corners(polygon: &Polygon) -> Vec<usize> {
    let v = polygon.vertices();
    let n = v.len();
    (0..n)
        .filter(|&i| {
            let p = v[(i + n - 1) % n];
            let q = v[i];
            let r = v[(i + 1) % n];
            let e1 = [q[0] - p[0], q[1] - p[1]];
            let e2 = [r[0] - q[0], r[1] - q[1]];
            let cross = e1[0] * e2[1] - e1[1] * e2[0];
            let dot = e1[0] * e2[0] + e1[1] * e2[1];
            let scale = (e1[0].hypot(e1[1])) * (e2[0].hypot(e2[1]));
            cross.abs() > 1e-9 * scale || dot < 0.0
        })
        .collect()
}

/// The maximal straight faces, as (start corner, end corner) vertex pairs.
pub fn faces(polygon: &Polygon) -> Vec<([f64; 2], [f64; 2])> {
    let v = polygon.vertices();
    let c = corners(polygon);
    (0..c.len())
        .map(|k| (v[c[k]], v[c[(k + 1) % c.len()]]))
        .collect()
}
