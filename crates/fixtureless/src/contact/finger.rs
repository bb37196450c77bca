//! The two finger pads as one ellipsoidal limit surface (paper eqs. 1–2).

use crate::polycone::Vec3;
use crate::se2::Twist;

/// The finger pads' limit surface, reduced to what the robust mechanics
/// needs: the torsional length `r c` of a circular pad of radius `r` with
/// pressure constant `c` (≈ 0.6 for uniform pressure).
///
/// For the pads centred at `p` (in the object frame O) and a body twist `v`
/// of the object relative to the gripper, the pusher must supply the wrench
/// direction `H(p) v` against the finger friction (docs/design.md §3):
///
/// ```text
/// u      = ( v_x + ω p_z,  v_z − ω p_x )     velocity of the object at p
/// H(p) v = ( u_x,  u_z,  (r c)² ω + p_z u_x − p_x u_z )
/// ```
///
/// `H(p) = Jᵀ D J` with `J = [[1, 0, p_z], [0, 1, −p_x], [0, 0, 1]]` (the
/// paper's `J_c`) and `D = diag(1, 1, (r c)²)` (the inverse of the paper's
/// `B`), so `H` is symmetric positive definite and `H⁻¹ = J⁻¹ D⁻¹ J⁻ᵀ` is
/// the paper's eq. (2) map from a wrench to the twist it produces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FingerLimitSurface {
    rc: f64,
    rc2: f64,
}

impl FingerLimitSurface {
    /// The limit surface of pads of radius `radius` (mm) with pressure
    /// constant `pressure_constant`. Both must be positive and finite; the
    /// task validation guarantees it.
    pub fn new(radius: f64, pressure_constant: f64) -> Self {
        let rc = radius * pressure_constant;
        FingerLimitSurface { rc, rc2: rc * rc }
    }

    /// `r c`, mm: the ratio of the maximum friction torque to the maximum
    /// friction force.
    pub fn torsion_length(&self) -> f64 {
        self.rc
    }

    /// Velocity of the object's material point at the pad centre `p`:
    /// `u = (v_x + ω p_z, v_z − ω p_x)`.
    #[inline]
    pub fn pad_velocity(p: [f64; 2], v: Twist) -> [f64; 2] {
        [v.vx + v.omega * p[1], v.vz - v.omega * p[0]]
    }

    /// `H(p) v`: the wrench direction (in O, moment about O's origin) the
    /// pusher must supply against the finger friction for twist `v`.
    #[inline]
    pub fn h(&self, p: [f64; 2], v: Twist) -> Vec3 {
        let u = Self::pad_velocity(p, v);
        [u[0], u[1], self.rc2 * v.omega + p[1] * u[0] - p[0] * u[1]]
    }

    /// `H(p)⁻¹ w`: the twist a wrench `w` (in O) produces against the finger
    /// friction — the paper's three-step map of §IV-D: move the wrench to the
    /// pad centre (`m_p = m − p × f`), scale the moment by `(r c)⁻²`
    /// (eq. 2's `B`), and express the pad twist in O.
    #[inline]
    pub fn h_inv(&self, p: [f64; 2], w: Vec3) -> Twist {
        let m_p = w[2] - (p[1] * w[0] - p[0] * w[1]);
        let omega = m_p / self.rc2;
        Twist::new(w[0] - p[1] * omega, w[1] + p[0] * omega, omega)
    }

    /// `H(p)` as a matrix (row-major).
    pub fn h_matrix(&self, p: [f64; 2]) -> [[f64; 3]; 3] {
        let cols = [
            self.h(p, Twist::new(1.0, 0.0, 0.0)),
            self.h(p, Twist::new(0.0, 1.0, 0.0)),
            self.h(p, Twist::new(0.0, 0.0, 1.0)),
        ];
        let mut m = [[0.0; 3]; 3];
        for (j, c) in cols.iter().enumerate() {
            for i in 0..3 {
                m[i][j] = c[i];
            }
        }
        m
    }

    /// The normaliser of eq. (1) for twist `v`: `sqrt(|u|² + (r c ω)²)`, so
    /// that `H(p) v / normaliser` is the unit friction wrench of one pad
    /// scaled by `μ_c N`.
    #[inline]
    pub fn friction_normaliser(&self, p: [f64; 2], v: Twist) -> f64 {
        let u = Self::pad_velocity(p, v);
        let t = self.rc * v.omega;
        (u[0] * u[0] + u[1] * u[1] + t * t).sqrt()
    }
}

impl FingerLimitSurface {
    /// How well the pads alone hold a load (docs/design.md §7, "what
    /// robustness covers"): `1 − sqrt((f / f_max)² + (τ / τ_max)²)` for a
    /// force `f` (N) and a torque `τ` (N·mm) about the pads, with
    /// `f_max = 2 μ_c N` (both pads) and `τ_max = f_max r c`. Positive: the
    /// load is inside the limit surface and the grasp holds.
    pub fn holding_margin(&self, force: f64, torque: f64, friction: f64, grasp_force: f64) -> f64 {
        let f_max = 2.0 * friction * grasp_force;
        let t_max = f_max * self.rc;
        1.0 - ((force / f_max).powi(2) + (torque / t_max).powi(2)).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn pure_translation_at_origin_is_identity() {
        let f = FingerLimitSurface::new(8.0, 0.6);
        let w = f.h([0.0, 0.0], Twist::new(2.0, -3.0, 0.0));
        assert_eq!(w, [2.0, -3.0, 0.0]);
    }

    #[test]
    fn rotation_about_the_pad_centre_is_pure_torque() {
        // ω about p: v = ω (−p_z, p_x) at O's origin leaves u = 0.
        let f = FingerLimitSurface::new(8.0, 0.6);
        let p = [10.0, -4.0];
        let w = 0.5;
        let v = Twist::new(-w * p[1], w * p[0], w);
        let h = f.h(p, v);
        assert!(h[0].abs() < 1e-12 && h[1].abs() < 1e-12);
        assert!((h[2] - (8.0f64 * 0.6).powi(2) * w).abs() < 1e-12);
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        #[test]
        fn h_is_symmetric_positive_definite(px in -100.0..100.0f64, pz in -100.0..100.0f64,
                                            r in 0.5..30.0f64, c in 0.1..1.0f64,
                                            v in prop::array::uniform3(-10.0..10.0f64)) {
            let f = FingerLimitSurface::new(r, c);
            let m = f.h_matrix([px, pz]);
            for (i, j) in [(0, 1), (0, 2), (1, 2)] {
                prop_assert!((m[i][j] - m[j][i]).abs() <= 1e-12 * (1.0 + m[i][j].abs()));
            }
            // Sylvester's criterion: all leading principal minors positive.
            let d2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            let d3 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            prop_assert!(m[0][0] > 0.0 && d2 > 0.0);
            // det H = det D = (r c)² (J is unimodular).
            let rc2 = (r * c) * (r * c);
            prop_assert!(d3 > 0.0 && (d3 - rc2).abs() <= 1e-6 * (1.0 + rc2) * (1.0 + m[2][2]));
            let tw = Twist::from_array(v);
            let h = f.h([px, pz], tw);
            let quad = h[0] * v[0] + h[1] * v[1] + h[2] * v[2];
            let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            prop_assume!(n2 > 1e-6);
            prop_assert!(quad > 0.0, "vᵀHv = {quad}");
            // And H⁻¹ inverts it.
            let back = f.h_inv([px, pz], h);
            prop_assert!((back.vx - tw.vx).abs() < 1e-7 * (1.0 + tw.vx.abs()));
            prop_assert!((back.vz - tw.vz).abs() < 1e-7 * (1.0 + tw.vz.abs()));
            prop_assert!((back.omega - tw.omega).abs() < 1e-9 * (1.0 + tw.omega.abs()));
        }
    }
}
