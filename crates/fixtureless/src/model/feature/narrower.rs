//! A narrower ledge for a face that only the side clearance leaves out
//! (docs/design.md §7): the width `check` names, and the pusher it would
//! make.

use super::solid::{beside, cut_into};
use super::{below_floor, ledge_stretch_start, pose_on, Feature};
use crate::contact::Pusher;
use crate::model::task::Task;

/// [`super::clearing_width`] for a ledge: a face left out only by its
/// ledge's side clearance, else `None`.
pub(super) fn ledge_clearing_width(
    task: &Task,
    p: &Pusher,
    feature: &Feature,
) -> Option<(f64, Pusher)> {
    let tol = 1e-6 * task.object.polygon.diameter();
    let c = p.contacts();
    if p.is_point()
        || p.length() > feature.width + 1e-9
        || task.object.polygon.is_supported_by(c[0], c[1], tol)
    {
        return None;
    }
    let g = pose_on(p, feature);
    if cut_into(task, g, feature, tol).is_some() || beside(task, g, feature, tol).is_none() {
        return None;
    }
    narrower(task, p, feature, tol)
}

/// [`super::clearing_width`]'s ledge and pusher for face `p` on `feature`.
pub(super) fn narrower(
    task: &Task,
    p: &Pusher,
    feature: &Feature,
    tol: f64,
) -> Option<(f64, Pusher)> {
    let c = feature.side_clearance;
    // Printed as written: a width a task file can give exactly.
    let w = ((p.length() - 2.0 * c) * 1000.0).floor() / 1000.0;
    let [a, b] = match p.contacts()[..] {
        [a, b] => [a, b],
        _ => return None,
    };
    if w <= 0.0 {
        return None;
    }
    let poly = &task.object.polygon;
    let s0 = ledge_stretch_start(
        poly.vertices(),
        [a, b],
        p.normal(),
        w,
        c,
        task.object.center_of_mass,
        tol,
    );
    let len = p.length();
    let at = |s: f64| {
        [
            a[0] + (b[0] - a[0]) * s / len,
            a[1] + (b[1] - a[1]) * s / len,
        ]
    };
    let q = Pusher::line(
        p.name(),
        at(s0),
        at(s0 + w),
        p.friction(),
        task.object.characteristic_length,
    )
    .ok()?
    .on_feature(p.feature());
    let f = Feature {
        width: w,
        ..feature.clone()
    };
    let g = pose_on(&q, &f);
    let clear = cut_into(task, g, &f, tol).is_none()
        && beside(task, g, &f, tol).is_none()
        && below_floor(task, &q, &f, tol).is_none();
    clear.then_some((w, q))
}
