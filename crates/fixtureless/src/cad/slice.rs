//! The section of a mesh by a plane: every closed loop where the plane cuts
//! the surface, in the plane's 2-D frame. A vertex exactly on the plane
//! counts as above it (a symbolic perturbation), so each crossing point
//! lies on a mesh edge with one end strictly below; loops are chained by
//! those edges, which a closed, manifold surface shares between exactly two
//! cut triangles. An edge cut by one triangle, or by three, is an open or
//! non-manifold mesh, refused with its vertices.

use super::mesh::Mesh;
use std::collections::HashMap;

/// A cutting plane: a unit normal and a point on it, with an in-plane
/// basis `u`, `w = u × n` (so that `(u, n, w)` is the object frame's `(X,
/// Y, Z)`: the section's `x` along `u`, its `z` along `w`, the grasp axis
/// along `n`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// Unit normal (the grasp axis).
    pub normal: [f64; 3],
    /// A point on the plane, the section's origin.
    pub point: [f64; 3],
    /// The section's `x` axis.
    pub u: [f64; 3],
    /// The section's `z` axis.
    pub w: [f64; 3],
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Plane {
    /// The plane through `point` normal to `normal` (normalised here; `None`
    /// for a zero or non-finite normal). `u` is the world axis least along
    /// the normal, its normal part removed.
    pub fn new(normal: [f64; 3], point: [f64; 3]) -> Option<Plane> {
        let len = dot(normal, normal).sqrt();
        if len <= 0.0 || !len.is_finite() || point.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let n = normal.map(|c| c / len);
        let k = (0..3)
            .min_by(|&i, &j| n[i].abs().total_cmp(&n[j].abs()))
            .expect("three axes");
        let mut e = [0.0; 3];
        e[k] = 1.0;
        let d = dot(e, n);
        let u = [e[0] - d * n[0], e[1] - d * n[1], e[2] - d * n[2]];
        let ul = dot(u, u).sqrt();
        let u = u.map(|c| c / ul);
        Some(Plane {
            normal: n,
            point,
            u,
            w: cross(u, n),
        })
    }

    /// Signed distance of `p` from the plane, mm.
    pub fn distance(&self, p: [f64; 3]) -> f64 {
        dot(
            self.normal,
            [
                p[0] - self.point[0],
                p[1] - self.point[1],
                p[2] - self.point[2],
            ],
        )
    }

    /// `p` in the section's frame `[x, z]`.
    pub fn to_section(&self, p: [f64; 3]) -> [f64; 2] {
        let r = [
            p[0] - self.point[0],
            p[1] - self.point[1],
            p[2] - self.point[2],
        ];
        [dot(self.u, r), dot(self.w, r)]
    }
}

/// Why a mesh has no usable section.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SliceError {
    /// The plane misses the mesh.
    #[error("the plane misses the part: every vertex lies on one side of it (from {0:.3} to {1:.3} mm off it)")]
    Misses(f64, f64),
    /// An edge the plane cuts belongs to one cut triangle, or to more than two.
    #[error("the mesh is open or non-manifold where the plane cuts it: the edge between vertices {0} and {1} borders {2} cut triangle(s), not 2 (close the mesh, or cut elsewhere)")]
    NotManifold(usize, usize, usize),
}

/// The closed loops of the section of `mesh` by `plane`, each a list of
/// points in the section's frame (orientation as they come).
pub fn section(mesh: &Mesh, plane: &Plane) -> Result<Vec<Vec<[f64; 2]>>, SliceError> {
    let d: Vec<f64> = mesh.vertices.iter().map(|v| plane.distance(*v)).collect();
    let (lo, hi) = d
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    if lo >= 0.0 || hi < 0.0 {
        return Err(SliceError::Misses(lo, hi));
    }
    let above = |i: usize| d[i] >= 0.0;
    // Each cut triangle: a segment between two cut edges.
    let mut segments: Vec<[(usize, usize); 2]> = Vec::new();
    for t in &mesh.triangles {
        let mut cut = [(0, 0); 2];
        let mut n = 0;
        for k in 0..3 {
            let (i, j) = (t[k], t[(k + 1) % 3]);
            if above(i) != above(j) && n < 2 {
                cut[n] = (i.min(j), i.max(j));
                n += 1;
            }
        }
        if n == 2 {
            segments.push(cut);
        }
    }
    // The two segments at each cut edge: (edge, segment) sorted by edge,
    // each edge's run checked to be two long (a sort, not a hash map: a
    // million-triangle mesh cuts a few thousand edges, or millions).
    let mut by_edge: Vec<((usize, usize), usize)> = segments
        .iter()
        .enumerate()
        .flat_map(|(s, seg)| seg.iter().map(move |e| (*e, s)))
        .collect();
    by_edge.sort_unstable();
    let mut other: HashMap<(usize, (usize, usize)), usize> = HashMap::with_capacity(by_edge.len());
    let mut k = 0;
    while k < by_edge.len() {
        let e = by_edge[k].0;
        let run = by_edge[k..].iter().take_while(|x| x.0 == e).count();
        if run != 2 {
            return Err(SliceError::NotManifold(e.0, e.1, run));
        }
        let (a, b) = (by_edge[k].1, by_edge[k + 1].1);
        other.insert((a, e), b);
        other.insert((b, e), a);
        k += run;
    }
    let point = |(i, j): (usize, usize)| {
        let (a, b) = (mesh.vertices[i], mesh.vertices[j]);
        let t = d[i] / (d[i] - d[j]);
        plane.to_section([
            a[0] + t * (b[0] - a[0]),
            a[1] + t * (b[1] - a[1]),
            a[2] + t * (b[2] - a[2]),
        ])
    };
    let mut used = vec![false; segments.len()];
    let mut loops = Vec::new();
    for s0 in 0..segments.len() {
        if used[s0] {
            continue;
        }
        let mut ring = Vec::new();
        let start = segments[s0][0];
        let (mut s, mut e) = (s0, segments[s0][1]);
        ring.push(point(start));
        loop {
            used[s] = true;
            if e == start {
                break;
            }
            ring.push(point(e));
            let next = other[&(s, e)];
            let seg = segments[next];
            e = if seg[0] == e { seg[1] } else { seg[0] };
            s = next;
        }
        loops.push(ring);
    }
    Ok(loops)
}
