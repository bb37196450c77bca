//! The object against a feature's solid, at a placement: how deep it cuts
//! in, and how close beside the solid's sides it comes (docs/design.md §7,
//! "Which pushers the feature provides").

use super::Feature;
use crate::model::task::Task;
use crate::se2::Pose;

/// How deep (mm) the object at world pose `g` cuts into `feature`'s
/// solid, and the first edge that does (an edge below its top within its
/// width, by more than `tol`), or `None`: the scan of every edge.
pub(super) fn cut_into(task: &Task, g: Pose, feature: &Feature, tol: f64) -> Option<(f64, usize)> {
    let [l, r] = feature.span();
    let (xl, xr) = (l + tol, r - tol);
    let top = feature.top() - tol;
    let v = task.object.polygon.vertices();
    let n = v.len();
    for i in 0..n {
        let a = g.transform_point(v[i]);
        let b = g.transform_point(v[(i + 1) % n]);
        // The part of the edge over the ledge, and its lowest point there.
        let (lo, hi) = if a[0] <= b[0] { (a, b) } else { (b, a) };
        if hi[0] < xl || lo[0] > xr {
            continue;
        }
        let at = |x: f64| {
            if hi[0] == lo[0] {
                lo[1].min(hi[1])
            } else {
                lo[1] + (hi[1] - lo[1]) * ((x - lo[0]) / (hi[0] - lo[0]))
            }
        };
        let z = at(lo[0].max(xl)).min(at(hi[0].min(xr)));
        if z < top {
            return Some((feature.top() - z, i));
        }
    }
    None
}

/// The least gap (mm) between the feature's sides and a part of the object
/// at world pose `g` below its top (by more than `tol`), and the first edge
/// with it, when it is less than the feature's `side_clearance` (the part
/// does not cut in: [`cut_into`] is asked first), else `None`. A part
/// beside the ledge's top is what would land on it, or rub its side, if the
/// placement were a little off.
pub(super) fn beside(task: &Task, g: Pose, feature: &Feature, tol: f64) -> Option<(f64, usize)> {
    let c = feature.side_clearance;
    let [l, r] = feature.span();
    let top = feature.top() - tol;
    let v = task.object.polygon.vertices();
    let n = v.len();
    let mut closest: Option<(f64, usize)> = None;
    for i in 0..n {
        let a = g.transform_point(v[i]);
        let b = g.transform_point(v[(i + 1) % n]);
        // The part of the edge below the top.
        let (da, db) = (a[1] - top, b[1] - top);
        if da >= 0.0 && db >= 0.0 {
            continue;
        }
        let x_at = |s: f64| a[0] + s * (b[0] - a[0]);
        let (x0, x1) = match (da < 0.0, db < 0.0) {
            (true, true) => (a[0], b[0]),
            (true, false) => (a[0], x_at(da / (da - db))),
            _ => (x_at(da / (da - db)), b[0]),
        };
        let (x0, x1) = (x0.min(x1), x0.max(x1));
        let gap = if x1 <= l {
            l - x1
        } else if x0 >= r {
            x0 - r
        } else {
            0.0
        };
        if gap < c - tol && closest.is_none_or(|(d, _)| gap < d) {
            closest = Some((gap, i));
        }
    }
    closest
}
