//! The robust motion cone `V_j(q) = cone{ H(p)⁻¹ w_i }` of a pusher at a
//! configuration (docs/design.md §4).

use crate::contact::{FingerLimitSurface, Pusher};
use crate::polycone::{norm3, scale3, PolyCone, Projection, Vec3, MAX_GENERATORS};
use crate::se2::{Metric, Twist};

/// Relative tolerance of cone membership (docs/design.md §4).
pub const MEMBERSHIP_TOLERANCE: f64 = 1e-9;

/// The robust motion cone of one pusher with the pads at `p` (object frame).
///
/// Built by the paper's procedure (§IV-D): each edge `w_i` of the pusher's
/// generalized friction cone `W` is mapped to the finger contact frame
/// (step 1), those wrenches generate the pad wrench set (step 2), and eq. (2)
/// maps them to object twists (step 3); together that is `H(p)⁻¹ w_i`.
///
/// A twist `v` is inside when `H(p) v ∈ W` (equivalently `v = Σ λ_i H⁻¹ w_i`,
/// `λ_i ≥ 0`) within [`MEMBERSHIP_TOLERANCE`].
#[derive(Debug, Clone, Copy)]
pub struct MotionCone<'a> {
    pusher: &'a Pusher,
    fingers: FingerLimitSurface,
    finger_center: [f64; 2],
    generators: [Vec3; MAX_GENERATORS],
    len: usize,
}

impl<'a> MotionCone<'a> {
    /// The robust motion cone of `pusher` with the pads centred at
    /// `finger_center` (in O).
    #[inline]
    pub fn new(pusher: &'a Pusher, fingers: FingerLimitSurface, finger_center: [f64; 2]) -> Self {
        let mut generators = [[0.0; 3]; MAX_GENERATORS];
        let w = pusher.wrench_generators();
        for (g, wi) in generators.iter_mut().zip(w) {
            *g = fingers.h_inv(finger_center, *wi).to_array();
        }
        MotionCone {
            pusher,
            fingers,
            finger_center,
            generators,
            len: w.len(),
        }
    }

    /// The pusher this cone belongs to.
    pub fn pusher(&self) -> &'a Pusher {
        self.pusher
    }

    /// The pad centre `p` in O.
    pub fn finger_center(&self) -> [f64; 2] {
        self.finger_center
    }

    /// The generators `H(p)⁻¹ w_i` (twists, in the order of the pusher's
    /// friction-cone generators), unnormalised.
    pub fn generators(&self) -> &[Vec3] {
        &self.generators[..self.len]
    }

    /// The generators scaled to Euclidean unit length, as `cone --json`
    /// prints them.
    pub fn unit_generators(&self) -> Vec<Vec3> {
        self.generators()
            .iter()
            .map(|g| scale3(*g, 1.0 / norm3(*g)))
            .collect()
    }

    /// The wrench `H(p) v` the pusher must supply for twist `v`.
    #[inline]
    pub fn required_wrench(&self, v: Twist) -> Vec3 {
        self.fingers.h(self.finger_center, v)
    }

    /// Signed margin of `v`: the pusher's [`Pusher::wrench_margin`] of
    /// `H(p) v`. Positive strictly inside.
    #[inline]
    pub fn margin(&self, v: Twist) -> f64 {
        self.pusher.wrench_margin(self.required_wrench(v))
    }

    /// Whether `v ∈ V_j(q)` within [`MEMBERSHIP_TOLERANCE`].
    #[inline]
    pub fn contains(&self, v: Twist) -> bool {
        self.margin(v) >= -MEMBERSHIP_TOLERANCE
    }

    /// The twist of the cone nearest `v` in the weighted metric `|·|_L`
    /// (`min_λ≥0 |v − Σ λ_i g_i|_L`, docs/design.md §6 `robust_push`), exact by
    /// enumeration of the cone's faces.
    pub fn project(&self, v: Twist, metric: &Metric) -> ConeProjection {
        if self.contains(v) {
            return ConeProjection {
                twist: v,
                distance: 0.0,
                inside: true,
            };
        }
        // Outside: the optimum lies on a one- or two-generator face.
        let p: Projection =
            PolyCone::project_onto_faces(self.generators(), v.to_array(), metric.weights());
        ConeProjection {
            twist: Twist::from_array(p.point),
            distance: p.distance_squared.sqrt(),
            inside: false,
        }
    }
}

impl MotionCone<'_> {
    /// The cone's axis: the sum of its generators, each of unit length in
    /// `metric`.
    pub fn axis(&self, metric: &Metric) -> Twist {
        let mut axis = [0.0; 3];
        for g in self.generators() {
            let n = metric.twist_norm(Twist::from_array(*g));
            for k in 0..3 {
                axis[k] += g[k] / n;
            }
        }
        Twist::from_array(axis)
    }

    /// `v` pulled towards the cone's interior: `(1 − blend) v + blend a`,
    /// `a` the cone's [`MotionCone::axis`] scaled to `v`'s length in
    /// `metric`. `blend = 0` is `v` itself; for `v` in the cone and
    /// `blend ∈ [0, 1]` the result is in it too.
    pub fn toward_interior(&self, v: Twist, blend: f64, metric: &Metric) -> Twist {
        if blend == 0.0 {
            return v;
        }
        let axis = self.axis(metric);
        let a = axis.scale(metric.twist_norm(v) / metric.twist_norm(axis));
        Twist::new(
            (1.0 - blend) * v.vx + blend * a.vx,
            (1.0 - blend) * v.vz + blend * a.vz,
            (1.0 - blend) * v.omega + blend * a.omega,
        )
    }
}

/// The result of [`MotionCone::project`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConeProjection {
    /// The nearest twist in the cone.
    pub twist: Twist,
    /// Its weighted distance from the projected twist.
    pub distance: f64,
    /// Whether the twist was already inside.
    pub inside: bool,
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn square_left() -> Pusher {
        Pusher::line("left", [-50.0, 12.5], [-50.0, -12.5], 0.2, 30.0).unwrap()
    }

    fn square_bottom() -> Pusher {
        Pusher::line("bottom", [-50.0, -12.5], [50.0, -12.5], 0.2, 30.0).unwrap()
    }

    #[test]
    fn square_prism_left_face_contains_unit_x() {
        let f = FingerLimitSurface::new(8.0, 0.6);
        let p = square_left();
        let c = MotionCone::new(&p, f, [0.0, 0.0]);
        assert!(c.contains(Twist::new(1.0, 0.0, 0.0)));
        assert!(!c.contains(Twist::new(-1.0, 0.0, 0.0)));
    }

    #[test]
    fn square_prism_bottom_face_excludes_unit_x() {
        let f = FingerLimitSurface::new(8.0, 0.6);
        let p = square_bottom();
        let c = MotionCone::new(&p, f, [0.0, 0.0]);
        assert!(!c.contains(Twist::new(1.0, 0.0, 0.0)));
        assert!(c.contains(Twist::new(0.0, 1.0, 0.0)));
    }

    #[test]
    fn generators_are_inside_and_map_back_to_w() {
        let f = FingerLimitSurface::new(8.0, 0.6);
        let p = square_left();
        let c = MotionCone::new(&p, f, [-7.0, 3.0]);
        for (g, w) in c.generators().iter().zip(p.wrench_generators()) {
            let v = Twist::from_array(*g);
            assert!(c.contains(v));
            let back = c.required_wrench(v);
            for k in 0..3 {
                assert!((back[k] - w[k]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn projection_is_inside_and_no_farther_than_any_generator() {
        let f = FingerLimitSurface::new(8.0, 0.6);
        let p = square_bottom();
        let c = MotionCone::new(&p, f, [5.0, -2.0]);
        let m = Metric::new(30.0);
        let v = Twist::new(1.0, 0.0, 0.01);
        let pr = c.project(v, &m);
        assert!(!pr.inside && c.contains(pr.twist));
        for g in c.generators() {
            // Any ray's best point is a feasible candidate.
            let gt = Twist::from_array(*g);
            let gg = m.twist_norm(gt).powi(2);
            let gv = gt.vx * v.vx + gt.vz * v.vz + 900.0 * gt.omega * v.omega;
            let l = (gv / gg).max(0.0);
            let d = m.twist_norm(Twist::new(
                v.vx - l * gt.vx,
                v.vz - l * gt.vz,
                v.omega - l * gt.omega,
            ));
            assert!(pr.distance <= d + 1e-12);
        }
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The projection lies in the cone and is optimal: with
        /// `r = M (v − v*)`, `M = diag(1, 1, L²)`, every generator has
        /// `g · r ≤ 0` and `v* · r = 0` (KKT of the `λ ≥ 0` least squares).
        #[test]
        fn projection_is_inside_and_satisfies_kkt(
            which in 0usize..2, px in -40.0..40.0f64, pz in -10.0..10.0f64,
            v in prop::array::uniform3(-5.0..5.0f64), l in 5.0..60.0f64)
        {
            let f = FingerLimitSurface::new(8.0, 0.6);
            let p = [square_left(), square_bottom()][which].clone();
            let cone = MotionCone::new(&p, f, [px, pz]);
            let m = Metric::new(l);
            let v = Twist::from_array(v);
            let pr = cone.project(v, &m);
            prop_assert!(cone.contains(pr.twist));
            let w = m.weights();
            let r = [w[0] * (v.vx - pr.twist.vx), w[1] * (v.vz - pr.twist.vz),
                     w[2] * (v.omega - pr.twist.omega)];
            let scale = (1.0 + m.twist_norm(v)) * (1.0 + l * l);
            for g in cone.generators() {
                let gn = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
                let d = g[0] * r[0] + g[1] * r[1] + g[2] * r[2];
                prop_assert!(d <= 1e-9 * scale * gn, "g·r = {d}");
            }
            let c = pr.twist.vx * r[0] + pr.twist.vz * r[1] + pr.twist.omega * r[2];
            prop_assert!(c.abs() <= 1e-9 * scale * (1.0 + m.twist_norm(v)), "v*·r = {c}");
            prop_assert!((m.twist_norm(Twist::new(v.vx - pr.twist.vx, v.vz - pr.twist.vz,
                v.omega - pr.twist.omega)) - pr.distance).abs() < 1e-9 * scale);
        }
    }
}
