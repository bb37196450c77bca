//! Planar rigid motions in the paper's convention (docs/design.md §2).
//!
//! The grasp plane is `XZ`; angles `θ` are rotations about `+Y`, so with `x`
//! drawn to the right and `z` up a positive `θ` turns **clockwise**:
//!
//! ```text
//! R(θ) = [[cos θ,  sin θ],
//!         [−sin θ, cos θ]]      acting on (x, z)
//! ```
//!
//! A [`Pose`] `g = (x, z, θ)` maps a point `s` to `R(θ) s + (x, z)`. A
//! [`Twist`] `v = (v_x, v_z, ω)` is a *body* twist: the velocity of the moving
//! frame's origin in its own axes and its angular rate about `+Y`. A step with
//! a constant body twist is `g_new = g · exp(v)`.

use std::f64::consts::PI;
use std::ops::Mul;

/// The angle `a + 2πk` nearest `reference` (radians).
#[inline]
pub fn unwrap_near(a: f64, reference: f64) -> f64 {
    a + 2.0 * PI * ((reference - a) / (2.0 * PI)).round()
}

/// Wraps an angle in radians to `(−π, π]`.
#[inline]
pub fn wrap_angle(theta: f64) -> f64 {
    if theta > -PI && theta <= PI {
        return theta; // the common case, without a division
    }
    let two_pi = 2.0 * PI;
    let a = theta - two_pi * ((theta + PI) / two_pi).floor();
    // `a` is in [−π, π) up to rounding; move the ends into (−π, π].
    if a <= -PI {
        a + two_pi
    } else if a > PI {
        a - two_pi
    } else {
        a
    }
}

/// Rotates `(x, z)` by `R(θ)` given `cos θ` and `sin θ` (docs/design.md §2).
#[inline]
pub fn rotate(cos: f64, sin: f64, p: [f64; 2]) -> [f64; 2] {
    [cos * p[0] + sin * p[1], -sin * p[0] + cos * p[1]]
}

/// Rotates `(x, z)` by `R(θ)ᵀ = R(−θ)`.
#[inline]
pub fn rotate_inv(cos: f64, sin: f64, p: [f64; 2]) -> [f64; 2] {
    [cos * p[0] - sin * p[1], sin * p[0] + cos * p[1]]
}

/// A rigid pose in the plane, `(x, z, θ)` with `θ` in radians about `+Y`.
///
/// As a configuration `q` of the planner it is the pose of the object frame O
/// in the gripper frame G (`pose_g_o`): a point `s` of O sits at
/// `R(θ) s + (x, z)` in G.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Translation along `x`, mm.
    pub x: f64,
    /// Translation along `z`, mm.
    pub z: f64,
    /// Rotation about `+Y`, radians (clockwise as drawn). Never wrapped here.
    pub theta: f64,
}

impl Pose {
    /// The identity pose.
    pub const IDENTITY: Pose = Pose {
        x: 0.0,
        z: 0.0,
        theta: 0.0,
    };

    /// A pose from millimetres and radians.
    pub const fn new(x: f64, z: f64, theta: f64) -> Self {
        Pose { x, z, theta }
    }

    /// A pose from `[x mm, z mm, θ deg]`, the file and display convention.
    pub fn from_mm_deg(q: [f64; 3]) -> Self {
        Pose::new(q[0], q[1], q[2].to_radians())
    }

    /// `[x mm, z mm, θ deg]`.
    pub fn to_mm_deg(self) -> [f64; 3] {
        [self.x, self.z, self.theta.to_degrees()]
    }

    /// The translation `(x, z)`.
    pub fn translation(self) -> [f64; 2] {
        [self.x, self.z]
    }

    /// Maps a point of the moving frame into the reference frame:
    /// `R(θ) s + (x, z)`.
    pub fn transform_point(self, s: [f64; 2]) -> [f64; 2] {
        let (sin, cos) = self.theta.sin_cos();
        let r = rotate(cos, sin, s);
        [r[0] + self.x, r[1] + self.z]
    }

    /// Maps a point of the reference frame into the moving frame:
    /// `R(θ)ᵀ (s − (x, z))`.
    pub fn inverse_transform_point(self, s: [f64; 2]) -> [f64; 2] {
        let (sin, cos) = self.theta.sin_cos();
        rotate_inv(cos, sin, [s[0] - self.x, s[1] - self.z])
    }

    /// Rotates a direction of the moving frame into the reference frame.
    pub fn rotate_vector(self, v: [f64; 2]) -> [f64; 2] {
        let (sin, cos) = self.theta.sin_cos();
        rotate(cos, sin, v)
    }

    /// The inverse pose `g⁻¹ = (−R(θ)ᵀ t, −θ)`.
    pub fn inverse(self) -> Pose {
        let (sin, cos) = self.theta.sin_cos();
        let t = rotate_inv(cos, sin, [self.x, self.z]);
        Pose::new(-t[0], -t[1], -self.theta)
    }

    /// Composition `self · other` (apply `other` first, in `self`'s frame).
    pub fn compose(self, other: Pose) -> Pose {
        let t = self.transform_point([other.x, other.z]);
        Pose::new(t[0], t[1], self.theta + other.theta)
    }

    /// The finger centre in the object frame when `self` is the
    /// configuration `q = pose_g_o`: `p = −R(θ)ᵀ (x, z)` (docs/design.md §2).
    pub fn finger_center(self) -> [f64; 2] {
        let (sin, cos) = self.theta.sin_cos();
        let t = rotate_inv(cos, sin, [self.x, self.z]);
        // `+ 0.0` turns −0 into 0 for printing.
        [-t[0] + 0.0, -t[1] + 0.0]
    }

    /// The body twist that takes `self` to `to` in unit time:
    /// `log(self⁻¹ · to)`.
    pub fn twist_to(self, to: Pose) -> Twist {
        Twist::log(self.inverse().compose(to))
    }

    /// `self · exp(v)`: the pose reached by applying body twist `v` for unit
    /// time.
    pub fn step(self, v: Twist) -> Pose {
        let d = v.exp();
        self.compose(d)
    }
}

impl Mul for Pose {
    type Output = Pose;
    fn mul(self, rhs: Pose) -> Pose {
        self.compose(rhs)
    }
}

/// A planar body twist `(v_x, v_z, ω)`: mm (per unit time) and radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twist {
    /// Velocity of the frame origin along its own `x`.
    pub vx: f64,
    /// Velocity of the frame origin along its own `z`.
    pub vz: f64,
    /// Angular rate about `+Y` (clockwise as drawn), rad.
    pub omega: f64,
}

impl Twist {
    /// The zero twist.
    pub const ZERO: Twist = Twist {
        vx: 0.0,
        vz: 0.0,
        omega: 0.0,
    };

    /// A twist from its components.
    pub const fn new(vx: f64, vz: f64, omega: f64) -> Self {
        Twist { vx, vz, omega }
    }

    /// `[v_x, v_z, ω]`.
    pub fn to_array(self) -> [f64; 3] {
        [self.vx, self.vz, self.omega]
    }

    /// From `[v_x, v_z, ω]`.
    pub fn from_array(a: [f64; 3]) -> Self {
        Twist::new(a[0], a[1], a[2])
    }

    /// Multiplies every component by `s`.
    pub fn scale(self, s: f64) -> Twist {
        Twist::new(self.vx * s, self.vz * s, self.omega * s)
    }

    /// The exponential map: a pose with angle `ω` and translation
    /// `V(ω) (v_x, v_z)`, where
    /// `V(ω) = (1/ω) [[sin ω, 1 − cos ω], [cos ω − 1, sin ω]]` (docs/design.md §2).
    pub fn exp(self) -> Pose {
        let w = self.omega;
        let (a, b) = if w.abs() < 1e-6 {
            // sin(w)/w and (1 - cos w)/w by their Taylor series.
            let w2 = w * w;
            (1.0 - w2 / 6.0, w * (0.5 - w2 / 24.0))
        } else {
            (w.sin() / w, (1.0 - w.cos()) / w)
        };
        Pose::new(a * self.vx + b * self.vz, -b * self.vx + a * self.vz, w)
    }

    /// The logarithm, the inverse of [`Twist::exp`], with the angle wrapped to
    /// `(−π, π]`: `V(ω)⁻¹ = [[a, −ω/2], [ω/2, a]]`, `a = (ω/2) cot(ω/2)`.
    pub fn log(g: Pose) -> Twist {
        let w = wrap_angle(g.theta);
        let half = 0.5 * w;
        let a = if w.abs() < 1e-6 {
            1.0 - w * w / 12.0
        } else {
            half * half.cos() / half.sin()
        };
        Twist::new(a * g.x - half * g.z, half * g.x + a * g.z, w)
    }
}

/// The weighted, angle-wrapped metric of docs/design.md §2:
/// `d² = Δx² + Δz² + (L·Δθ)²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metric {
    /// The characteristic length `L`, mm.
    pub length: f64,
}

impl Metric {
    /// A metric with characteristic length `length` (mm).
    pub fn new(length: f64) -> Self {
        Metric { length }
    }

    /// Squared distance between two configurations, `Δθ` wrapped.
    #[inline]
    pub fn distance_squared(&self, a: Pose, b: Pose) -> f64 {
        let dx = b.x - a.x;
        let dz = b.z - a.z;
        let dt = self.length * wrap_angle(b.theta - a.theta);
        dx * dx + dz * dz + dt * dt
    }

    /// Distance between two configurations.
    #[inline]
    pub fn distance(&self, a: Pose, b: Pose) -> f64 {
        self.distance_squared(a, b).sqrt()
    }

    /// The weighted norm of a twist, `sqrt(v_x² + v_z² + (L ω)²)`.
    #[inline]
    pub fn twist_norm(&self, v: Twist) -> f64 {
        let w = self.length * v.omega;
        (v.vx * v.vx + v.vz * v.vz + w * w).sqrt()
    }

    /// The diagonal weights `(1, 1, L²)` of the twist inner product.
    #[inline]
    pub fn weights(&self) -> [f64; 3] {
        [1.0, 1.0, self.length * self.length]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn close(a: Pose, b: Pose, tol: f64) -> bool {
        (a.x - b.x).abs() < tol
            && (a.z - b.z).abs() < tol
            && wrap_angle(a.theta - b.theta).abs() < tol
    }

    #[test]
    fn positive_theta_turns_clockwise_as_drawn() {
        // +x (right) turned by +90° points down (−z) when drawn x right, z up.
        let g = Pose::new(0.0, 0.0, 90f64.to_radians());
        let p = g.transform_point([1.0, 0.0]);
        assert!((p[0]).abs() < 1e-12 && (p[1] + 1.0).abs() < 1e-12);
    }

    #[test]
    fn finger_center_of_initial_grasp_is_origin() {
        assert_eq!(Pose::IDENTITY.finger_center(), [0.0, 0.0]);
        // Object moved +20 mm in the gripper: the finger sits at −20 mm in O.
        let p = Pose::new(20.0, 0.0, 0.0).finger_center();
        assert!((p[0] + 20.0).abs() < 1e-12 && p[1].abs() < 1e-12);
    }

    #[test]
    fn exp_of_pure_rotation_turns_about_origin() {
        let g = Twist::new(0.0, 0.0, 0.3).exp();
        assert!(g.x.abs() < 1e-15 && g.z.abs() < 1e-15 && (g.theta - 0.3).abs() < 1e-15);
    }

    #[test]
    fn exp_matches_integrated_body_velocity() {
        // Integrate d(x,z)/dt = R(θ) (vx, vz), dθ/dt = ω with small Euler steps.
        let v = Twist::new(3.0, -1.0, 0.8);
        let n = 200_000;
        let dt = 1.0 / n as f64;
        let mut g = Pose::IDENTITY;
        for _ in 0..n {
            let th = g.theta + 0.5 * v.omega * dt;
            let (s, c) = th.sin_cos();
            let d = rotate(c, s, [v.vx, v.vz]);
            g = Pose::new(g.x + d[0] * dt, g.z + d[1] * dt, g.theta + v.omega * dt);
        }
        assert!(close(g, v.exp(), 1e-8), "{g:?} vs {:?}", v.exp());
    }

    #[test]
    fn wrap_angle_range() {
        for (a, w) in [
            (0.0, 0.0),
            (PI, PI),
            (-PI, PI),
            (3.0 * PI, PI),
            (-3.0 * PI, PI),
            (2.0 * PI + 0.5, 0.5),
            (-2.0 * PI - 0.5, -0.5),
            (7.0, 7.0 - 2.0 * PI),
        ] {
            let r = wrap_angle(a);
            assert!(r > -PI && r <= PI, "{a} -> {r}");
            assert!((r - w).abs() < 1e-12, "{a} -> {r}, expected {w}");
        }
    }

    #[test]
    fn metric_wraps_angles() {
        let m = Metric::new(10.0);
        let a = Pose::new(0.0, 0.0, 179f64.to_radians());
        let b = Pose::new(0.0, 0.0, -179f64.to_radians());
        assert!((m.distance(a, b) - 10.0 * 2f64.to_radians()).abs() < 1e-9);
    }

    fn pose() -> impl Strategy<Value = Pose> {
        (-200.0..200.0f64, -200.0..200.0f64, -3.1..3.1f64).prop_map(|(x, z, t)| Pose::new(x, z, t))
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        #[test]
        fn exp_log_roundtrip(g in pose()) {
            let back = Twist::log(g).exp();
            prop_assert!(close(back, g, 1e-9), "{g:?} -> {back:?}");
        }

        #[test]
        fn log_exp_roundtrip(vx in -100.0..100.0f64, vz in -100.0..100.0f64, w in -3.1..3.1f64) {
            let v = Twist::new(vx, vz, w);
            let back = Twist::log(v.exp());
            prop_assert!((back.vx - vx).abs() < 1e-8 && (back.vz - vz).abs() < 1e-8
                && (back.omega - w).abs() < 1e-12);
        }

        #[test]
        fn inverse_composes_to_identity(g in pose(), h in pose()) {
            prop_assert!(close(g.compose(g.inverse()), Pose::IDENTITY, 1e-9));
            let t = g.twist_to(h);
            prop_assert!(close(g.step(t), h, 1e-8));
        }
    }
}
