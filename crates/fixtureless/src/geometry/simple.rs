//! Whether a polygon is simple: no two edges touch except consecutive ones
//! at their shared vertex, and no consecutive pair folds back onto itself.
//!
//! Small polygons (up to [`DIRECT_LIMIT`] vertices) check every pair of
//! edges. Larger ones use the Shamos–Hoey sweep (M. I. Shamos and D. Hoey,
//! "Geometric intersection problems", FOCS 1976): edges enter and leave a
//! status ordered by height at the sweep line, and only edges that become
//! neighbours there are tested, in `O(n log n)`. Coinciding vertices, the
//! one contact the sweep's order cannot see, are found by sorting.

use super::polygon::{cross, dot, segments_touch, sub};
use std::cell::Cell;
use std::cmp::Ordering;
use std::collections::BTreeSet;
use std::rc::Rc;

/// Up to this many vertices every pair of edges is checked.
pub(crate) const DIRECT_LIMIT: usize = 64;

/// The first pair of edges `(i, j)`, `i < j`, that touch where they must
/// not (edge `k` runs from vertex `k` to `k + 1`), with area tolerance
/// `eps`.
pub(crate) fn self_intersection(v: &[[f64; 2]], eps: f64) -> Option<(usize, usize)> {
    if v.len() <= DIRECT_LIMIT {
        all_pairs(v, eps)
    } else {
        folds_back(v, eps)
            .or_else(|| coinciding_vertices(v))
            .or_else(|| sweep(v, eps).unwrap_or_else(|| all_pairs(v, eps)))
    }
}

/// The error of edges `i` and `j`, found touching within `eps`: they cross
/// (or overlap, or fold back) when they meet, else they only come closer
/// than the tolerance, which is said with the distance.
pub(crate) fn touch_or_cross(
    v: &[[f64; 2]],
    i: usize,
    j: usize,
    eps: f64,
) -> super::polygon::PolygonError {
    let n = v.len();
    let (p1, p2) = (v[i], v[(i + 1) % n]);
    let (q1, q2) = (v[j], v[(j + 1) % n]);
    let adjacent = j == i + 1 || (i == 0 && j == n - 1);
    let gap = super::polygon::point_segment_distance(p1, q1, q2)
        .min(super::polygon::point_segment_distance(p2, q1, q2))
        .min(super::polygon::point_segment_distance(q1, p1, p2))
        .min(super::polygon::point_segment_distance(q2, p1, p2));
    // Segments that meet are at distance 0 from each other only where one
    // crosses the other (the end distances above miss an interior crossing).
    let crossing = segments_touch(p1, p2, q1, q2, 0.0);
    if adjacent || crossing || gap == 0.0 {
        super::polygon::PolygonError::SelfIntersecting(i, j)
    } else {
        super::polygon::PolygonError::NearlyTouching(i, j, gap, eps.sqrt().max(1e-12))
    }
}

fn edge(v: &[[f64; 2]], i: usize) -> ([f64; 2], [f64; 2]) {
    (v[i], v[(i + 1) % v.len()])
}

fn adjacent(n: usize, i: usize, j: usize) -> bool {
    let (i, j) = (i.min(j), i.max(j));
    j == i + 1 || (i == 0 && j == n - 1)
}

/// Consecutive edges `i`, `i + 1` that are collinear and opposite.
fn fold(v: &[[f64; 2]], i: usize, j: usize, eps: f64) -> bool {
    let n = v.len();
    let (i, j) = (i.min(j), i.max(j));
    let (a1, a2) = edge(v, i);
    let (b1, b2) = edge(v, j);
    let (u, w) = if j == i + 1 {
        (sub(a2, a1), sub(b2, b1))
    } else {
        debug_assert!(i == 0 && j == n - 1);
        (sub(b2, b1), sub(a2, a1))
    };
    cross(u, w).abs() <= eps && dot(u, w) < 0.0
}

/// Every pair, in order: the reference check.
pub(crate) fn all_pairs(v: &[[f64; 2]], eps: f64) -> Option<(usize, usize)> {
    let n = v.len();
    for i in 0..n {
        let (a1, a2) = edge(v, i);
        for j in (i + 1)..n {
            if adjacent(n, i, j) {
                if fold(v, i, j, eps) {
                    return Some((i, j));
                }
                continue;
            }
            let (b1, b2) = edge(v, j);
            if segments_touch(a1, a2, b1, b2, eps) {
                return Some((i, j));
            }
        }
    }
    None
}

fn folds_back(v: &[[f64; 2]], eps: f64) -> Option<(usize, usize)> {
    let n = v.len();
    (0..n).find_map(|i| {
        let j = (i + 1) % n;
        fold(v, i, j, eps).then(|| (i.min(j), i.max(j)))
    })
}

/// Two vertices at the same point: the edges leaving them touch there.
fn coinciding_vertices(v: &[[f64; 2]]) -> Option<(usize, usize)> {
    let mut order: Vec<usize> = (0..v.len()).collect();
    order.sort_by(|&a, &b| lex(v[a], v[b]).then(a.cmp(&b)));
    order
        .windows(2)
        .find_map(|w| (v[w[0]] == v[w[1]]).then(|| (w[0].min(w[1]), w[0].max(w[1]))))
}

fn lex(a: [f64; 2], b: [f64; 2]) -> Ordering {
    a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1]))
}

/// Where the sweep is: the event point, and whether the order wanted is the
/// one just before it (removals) or just after it (insertions).
struct Line {
    x: Cell<f64>,
    y: Cell<f64>,
    after: Cell<bool>,
    /// Each edge as (left, right) endpoints in sweep order.
    segs: Vec<([f64; 2], [f64; 2])>,
}

impl Line {
    /// Height of edge `s` at the sweep line (a vertical edge: the event's
    /// height, clamped to it).
    fn y_at(&self, s: usize) -> f64 {
        let (p, q) = self.segs[s];
        let x = self.x.get();
        if p[0] == q[0] {
            return self.y.get().clamp(p[1], q[1]);
        }
        if x <= p[0] {
            return p[1];
        }
        if x >= q[0] {
            return q[1];
        }
        p[1] + (q[1] - p[1]) * ((x - p[0]) / (q[0] - p[0]))
    }

    /// Slope, vertical edges steepest.
    fn slope(&self, s: usize) -> f64 {
        let (p, q) = self.segs[s];
        if p[0] == q[0] {
            f64::INFINITY
        } else {
            (q[1] - p[1]) / (q[0] - p[0])
        }
    }

    fn compare(&self, a: usize, b: usize) -> Ordering {
        if a == b {
            return Ordering::Equal;
        }
        let by_height = self.y_at(a).total_cmp(&self.y_at(b));
        let by_slope = self.slope(a).total_cmp(&self.slope(b));
        // Just after the line the steeper edge is higher; just before it,
        // lower.
        let by_slope = if self.after.get() {
            by_slope
        } else {
            by_slope.reverse()
        };
        by_height.then(by_slope).then(a.cmp(&b))
    }
}

struct Key {
    seg: usize,
    line: Rc<Line>,
}

impl PartialEq for Key {
    fn eq(&self, other: &Self) -> bool {
        self.seg == other.seg
    }
}
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Key {
    fn cmp(&self, other: &Self) -> Ordering {
        self.line.compare(self.seg, other.seg)
    }
}

/// Shamos–Hoey. `Some(result)` when the sweep ran to its end; `None` when
/// its status lost an edge (an order made inconsistent by a contact it did
/// not see), so that the caller falls back to every pair.
fn sweep(v: &[[f64; 2]], eps: f64) -> Option<Option<(usize, usize)>> {
    let n = v.len();
    let segs: Vec<([f64; 2], [f64; 2])> = (0..n)
        .map(|i| {
            let (a, b) = edge(v, i);
            if lex(a, b) == Ordering::Greater {
                (b, a)
            } else {
                (a, b)
            }
        })
        .collect();
    // (point, 0 = removal / 1 = insertion, edge): at one point removals
    // come first, each in the order just before the point.
    let mut events: Vec<([f64; 2], u8, usize)> = Vec::with_capacity(2 * n);
    for (s, (p, q)) in segs.iter().enumerate() {
        events.push((*p, 1, s));
        events.push((*q, 0, s));
    }
    events.sort_by(|a, b| lex(a.0, b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let line = Rc::new(Line {
        x: Cell::new(f64::NEG_INFINITY),
        y: Cell::new(0.0),
        after: Cell::new(true),
        segs,
    });
    let key = |s: usize| Key {
        seg: s,
        line: Rc::clone(&line),
    };
    let touch = |a: usize, b: usize| -> Option<(usize, usize)> {
        if adjacent(n, a, b) {
            return None;
        }
        let (a1, a2) = edge(v, a);
        let (b1, b2) = edge(v, b);
        segments_touch(a1, a2, b1, b2, eps).then(|| (a.min(b), a.max(b)))
    };
    // The keys compare through the shared sweep line, which moves between
    // events; the edges in the status never cross while no contact has been
    // found, so their order stays the same as it moves.
    #[allow(clippy::mutable_key_type)]
    let mut status: BTreeSet<Key> = BTreeSet::new();
    for (p, kind, s) in events {
        line.x.set(p[0]);
        line.y.set(p[1]);
        line.after.set(kind == 1);
        let k = key(s);
        if kind == 1 {
            let below = status.range(..&k).next_back().map(|k| k.seg);
            let above = status.range(&k..).next().map(|k| k.seg);
            for t in below.into_iter().chain(above) {
                if let Some(hit) = touch(s, t) {
                    return Some(Some(hit));
                }
            }
            status.insert(k);
        } else {
            let below = status.range(..&k).next_back().map(|k| k.seg);
            let above = status.range(&k..).nth(1).map(|k| k.seg);
            if !status.remove(&k) {
                return None;
            }
            if let (Some(a), Some(b)) = (below, above) {
                if let Some(hit) = touch(a, b) {
                    return Some(Some(hit));
                }
            }
        }
    }
    Some(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A star-shaped polygon with `n` vertices at the given radii, which is
    /// simple (and counter-clockwise).
    fn star(radii: &[f64]) -> Vec<[f64; 2]> {
        let n = radii.len() as f64;
        radii
            .iter()
            .enumerate()
            .map(|(k, r)| {
                let a = 2.0 * std::f64::consts::PI * k as f64 / n;
                [r * a.cos(), r * a.sin()]
            })
            .collect()
    }

    #[test]
    fn a_large_simple_polygon_passes_and_one_crossing_is_found() {
        let radii: Vec<f64> = (0..20_000).map(|k| 10.0 + (k % 7) as f64).collect();
        let mut v = star(&radii);
        assert_eq!(sweep(&v, 1e-12).expect("the sweep ran"), None);
        assert_eq!(self_intersection(&v, 1e-12), None);
        // Swap two vertices far apart: their edges now cross others.
        v.swap(100, 10_100);
        assert!(self_intersection(&v, 1e-12).is_some());
    }

    #[test]
    fn a_vertex_touching_another_edge_or_vertex_is_found() {
        // A comb-like polygon with a vertex pushed onto a far edge.
        let radii: Vec<f64> = (0..100).map(|k| 10.0 + (k % 3) as f64).collect();
        let mut v = star(&radii);
        v[50] = v[0];
        assert!(self_intersection(&v, 1e-12).is_some());
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The sweep agrees with the every-pair check on random vertex
        /// lists, simple or not: random points, and jittered stars.
        #[test]
        fn sweep_agrees_with_every_pair(
            pts in prop::collection::vec((-20i32..20, -20i32..20), 65..90),
            radii in prop::collection::vec(5.0..15.0f64, 65..120),
            swap in (0usize..65, 0usize..65)
        ) {
            let v: Vec<[f64; 2]> = pts.iter().map(|&(x, z)| [x as f64, z as f64]).collect();
            let scale = 20.0f64;
            let eps = 1e-12 * scale * scale;
            let direct = all_pairs(&v, eps).is_some();
            let fast = folds_back(&v, eps)
                .or_else(|| coinciding_vertices(&v))
                .or_else(|| sweep(&v, eps).unwrap_or_else(|| all_pairs(&v, eps)))
                .is_some();
            prop_assert_eq!(direct, fast);
            let mut s = star(&radii);
            prop_assert_eq!(all_pairs(&s, 1e-10).is_some(), self_intersection(&s, 1e-10).is_some());
            s.swap(swap.0, swap.1);
            prop_assert_eq!(all_pairs(&s, 1e-10).is_some(), self_intersection(&s, 1e-10).is_some());
        }
    }
}
