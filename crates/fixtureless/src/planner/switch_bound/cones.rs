//! The cones of the minimum-link bound (the module docs of [`super`]):
//! each pusher's pad cone as two rays, many merged into fewer (a superset,
//! so the bound stays a proof), and the grid axis each is swept along.

use crate::planner::space::distance_to_cone;

/// Smallest advance along the sweep axis, per unit length of a cone's ray,
/// for a cone to be swept along that axis (about 0.06°).
const MIN_ADVANCE: f64 = 1e-3;

/// Relative widening of each cone's slopes: the exact check accepts pushes
/// a hair outside the cone (the pad-cone check's slack is `1e-6`).
const SLOPE_SLACK: f64 = 1e-5;

/// A pusher's pad cone `−cone(n ± μ t)`: its normal `n`, tangent `t` and
/// friction `μ`.
pub(super) type PadCone = ([f64; 2], [f64; 2], f64);

/// Cones kept at most: more (a many-faced disc's) are merged, by the
/// direction of their axes, into this many sectors' hulls.
const MAX_CONES: usize = 32;

/// The cones' rays, merged into at most [`MAX_CONES`] (each the hull of the
/// cones whose axes fall in one sector of the circle: a superset, so the
/// bound stays a proof), without a cone inside another (the same face on
/// two features, say: it adds no path; of two equal cones the first is
/// kept).
pub(super) fn rays_of(cones: &[PadCone]) -> Vec<[[f64; 2]; 2]> {
    let mut rays: Vec<[[f64; 2]; 2]> = cones
        .iter()
        .map(|&(n, t, mu)| [1.0, -1.0].map(|s| [-(n[0] + s * mu * t[0]), -(n[1] + s * mu * t[1])]))
        .collect();
    if rays.len() > MAX_CONES {
        let sector = std::f64::consts::TAU / MAX_CONES as f64;
        // Per sector of axis directions: the least and greatest ray angle
        // (about the axes' own angle, so no sector wraps).
        let mut hull: Vec<Option<[f64; 2]>> = vec![None; MAX_CONES];
        for r in &rays {
            // The cone's axis direction and half-angle.
            let unit = |v: [f64; 2]| {
                let l = v[0].hypot(v[1]);
                [v[0] / l, v[1] / l]
            };
            let (u0, u1) = (unit(r[0]), unit(r[1]));
            let axis = [u0[0] + u1[0], u0[1] + u1[1]];
            let centre = axis[1].atan2(axis[0]).rem_euclid(std::f64::consts::TAU);
            let half = 0.5 * (u0[0] * u1[0] + u0[1] * u1[1]).clamp(-1.0, 1.0).acos();
            let k = ((centre / sector) as usize).min(MAX_CONES - 1);
            let (lo, hi) = (centre - half, centre + half);
            hull[k] = Some(match hull[k] {
                None => [lo, hi],
                Some([l, h]) => [l.min(lo), h.max(hi)],
            });
        }
        rays = hull
            .into_iter()
            .flatten()
            .map(|[lo, hi]| [[lo.cos(), lo.sin()], [hi.cos(), hi.sin()]])
            .collect();
    }
    let inside = |i: usize, m: usize| {
        m != i && within(rays[i], rays[m]) && (m < i || !within(rays[m], rays[i]))
    };
    (0..rays.len())
        .filter(|&i| !(0..rays.len()).any(|m| inside(i, m)))
        .map(|i| rays[i])
        .collect()
}

/// Whether both of `a`'s rays lie in the cone spanned by `b`.
fn within(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> bool {
    a.iter()
        .all(|&x| distance_to_cone(x, b) <= 1e-12 * x[0].hypot(x[1]))
}

/// One of the four grid directions a cone is swept along.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Axis {
    /// Along `+x` (columns, `b = z`).
    PlusX,
    MinusX,
    /// Along `+z` (rows, `b = x`).
    PlusZ,
    MinusZ,
}

impl Axis {
    /// The unit direction and the lateral one.
    pub(super) fn frame(self) -> ([f64; 2], [f64; 2]) {
        match self {
            Axis::PlusX => ([1.0, 0.0], [0.0, 1.0]),
            Axis::MinusX => ([-1.0, 0.0], [0.0, 1.0]),
            Axis::PlusZ => ([0.0, 1.0], [1.0, 0.0]),
            Axis::MinusZ => ([0.0, -1.0], [1.0, 0.0]),
        }
    }
}

/// A pad cone with the axis it is swept along and its slopes across it.
#[derive(Debug, Clone, Copy)]
pub(super) struct SweptCone {
    pub(super) axis: Axis,
    /// The lateral shift range `E` over a band one cell high (cells), for
    /// a position before the band's far boundary.
    pub(super) back: [f64; 2],
}

impl SweptCone {
    /// The cone spanned by `rays` (less than π apart), swept along the grid
    /// axis both rays advance along most; `None` when no axis has both
    /// advancing.
    pub(super) fn of(rays: [[f64; 2]; 2]) -> Option<Self> {
        let axes = [Axis::PlusX, Axis::MinusX, Axis::PlusZ, Axis::MinusZ];
        let advance = |axis: Axis| {
            let (u, _) = axis.frame();
            rays.iter()
                .map(|r| (r[0] * u[0] + r[1] * u[1]) / r[0].hypot(r[1]))
                .fold(f64::INFINITY, f64::min)
        };
        let axis = axes
            .into_iter()
            .max_by(|a, b| advance(*a).total_cmp(&advance(*b)))
            .expect("four axes");
        if advance(axis) < MIN_ADVANCE {
            return None;
        }
        let (u, l) = axis.frame();
        let slope = |r: &[f64; 2]| (r[0] * l[0] + r[1] * l[1]) / (r[0] * u[0] + r[1] * u[1]);
        let (s0, s1) = (slope(&rays[0]), slope(&rays[1]));
        let widen = SLOPE_SLACK * (1.0 + s0.abs().max(s1.abs()));
        let (lo, hi) = (s0.min(s1) - widen, s0.max(s1) + widen);
        Some(SweptCone {
            axis,
            back: [-hi.max(0.0), -lo.min(0.0)],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// Many cones merge into at most [`MAX_CONES`], and each cone lies
        /// inside one of them (the merged set holds every path).
        #[test]
        fn merged_cones_hold_every_cone(
            faces in proptest::collection::vec((0.0..std::f64::consts::TAU, 0.05..1.2f64), 1..120),
        ) {
            let cones: Vec<PadCone> = faces
                .iter()
                .map(|&(a, mu)| {
                    let (s, c) = a.sin_cos();
                    ([c, s], [-s, c], mu)
                })
                .collect();
            let merged = rays_of(&cones);
            prop_assert!(merged.len() <= MAX_CONES.min(cones.len()));
            for &(n, t, mu) in &cones {
                let r = [1.0, -1.0].map(|s| [-(n[0] + s * mu * t[0]), -(n[1] + s * mu * t[1])]);
                let held = merged.iter().any(|m| {
                    r.iter().all(|&x| distance_to_cone(x, *m) <= 1e-9 * x[0].hypot(x[1]))
                });
                prop_assert!(held, "a cone no merged one holds");
            }
        }
    }
}
