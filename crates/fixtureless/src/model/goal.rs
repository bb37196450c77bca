//! The goal test: one rule for the planner and for verification.

use crate::se2::{wrap_angle, Metric, Pose};

/// The goal given some other way than the task file (`--goal`, Python's
/// `goal=`): the task file's checks.
impl super::Task {
    /// The same task aimed at `goal` (`[x mm, z mm, θ deg]`), checked as a
    /// task file's goal is: within the domain of [`crate::limits`] and a
    /// valid grasp (the pad fits there, [`super::Task::pad_fit_fault`]). Every way
    /// a goal is given (`--goal`, Python's `goal=`, a pickle) comes through
    /// here, so an off-part goal is the same error from each; the problem
    /// is returned for the caller to name its field.
    pub fn aimed_at(&self, goal: [f64; 3]) -> Result<super::Task, String> {
        match self.goal_fault(goal) {
            Some(why) => Err(why),
            None => Ok(self.with_goal(Pose::from_mm_deg(goal))),
        }
    }

    /// Why `goal` (`[x mm, z mm, θ deg]`) cannot be this task's goal, if it
    /// cannot: [`super::Task::aimed_at`]'s checks without making the task (a batch
    /// of many goals checks each without copying the task).
    pub fn goal_fault(&self, goal: [f64; 3]) -> Option<String> {
        crate::limits::configuration_fault(goal)
            .or_else(|| self.pad_fit_fault(Pose::from_mm_deg(goal)))
    }

    /// Why the pad at `q`, at fraction `s` of a step, is off the material
    /// because it lies over a hole (which, by how much), or `None`.
    pub fn pad_over_hole(&self, q: Pose, s: f64) -> Option<String> {
        let r = self.fingers.radius;
        let (k, d) = self.object.polygon.hole_overlap(q.finger_center(), r)?;
        Some(format!(
            "the finger pad runs over hole {k} at {:.1}% of the step (by {d:.4} mm): a pad over a hole is not a grasp",
            100.0 * s
        ))
    }

    /// Why the pad does not fit at `q` (off the outline, or over a hole,
    /// by how much), or `None`.
    pub fn pad_fit_fault(&self, q: Pose) -> Option<String> {
        let fit = self.pad_fit(q);
        let hole = self
            .object
            .polygon
            .hole_overlap(fit.finger_center, self.fingers.radius);
        if let (false, Some((k, d))) = (fit.fits(), hole) {
            return Some(format!(
                "the finger pad (radius {} mm) centred at ({:.3}, {:.3}) mm in the object frame lies over hole {k}, by {d:.3} mm: a pad over a hole is not a grasp",
                self.fingers.radius, fit.finger_center[0], fit.finger_center[1]
            ));
        }
        (!fit.fits()).then(|| {
            format!(
                "the finger pad (radius {} mm) centred at ({:.3}, {:.3}) mm in the object frame does not fit inside the object: it crosses the boundary by {:.3} mm",
                self.fingers.radius,
                fit.finger_center[0],
                fit.finger_center[1],
                -fit.clearance
            )
        })
    }
}

/// A box of goal poses (`[task] goal_region`, docs/design.md §6, "goal
/// regions"): any pose with `x ∈ [x₀, x₁]`, `z ∈ [z₀, z₁]` (mm) and `θ`
/// within `[θ₀, θ₁]` (rad, modulo a turn) will do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalBox {
    /// `[min, max]`, mm.
    pub x: [f64; 2],
    /// `[min, max]`, mm.
    pub z: [f64; 2],
    /// `[min, max]`, rad (`max − min ≤ 2π`).
    pub theta: [f64; 2],
}

impl GoalBox {
    /// The box `x`, `z` (mm) × `theta` (deg), checked: finite, within the
    /// coordinate and angle limits ([`crate::limits`]), minimum not above
    /// maximum, at most a whole turn. An error names the axis (`"x"`,
    /// `"z"` or `"theta"`) and the problem.
    pub fn from_mm_deg(
        x: [f64; 2],
        z: [f64; 2],
        theta_deg: [f64; 2],
    ) -> Result<Self, (&'static str, String)> {
        use crate::limits::{show, MAX_ANGLE_DEG, MAX_COORDINATE};
        for (axis, v, limit, unit) in [
            ("x", x, MAX_COORDINATE, " mm"),
            ("z", z, MAX_COORDINATE, " mm"),
            ("theta", theta_deg, MAX_ANGLE_DEG, "°"),
        ] {
            if let Some(c) = v.iter().find(|c| !c.is_finite()) {
                return Err((axis, format!("{c} is not a finite number")));
            }
            if let Some(c) = v.iter().find(|c| c.abs() > limit) {
                return Err((
                    axis,
                    format!("{}{unit} is outside ±{limit}{unit}", show(*c)),
                ));
            }
            if v[0] > v[1] {
                return Err((
                    axis,
                    format!(
                        "[{}, {}]: the minimum is above the maximum",
                        show(v[0]),
                        show(v[1])
                    ),
                ));
            }
        }
        let span = theta_deg[1] - theta_deg[0];
        if span > 360.0 {
            return Err((
                "theta",
                format!(
                    "spans {}°; at most 360° (a whole turn) makes sense",
                    show(span)
                ),
            ));
        }
        Ok(GoalBox {
            x,
            z,
            theta: [theta_deg[0].to_radians(), theta_deg[1].to_radians()],
        })
    }

    /// Its centre.
    pub fn centre(&self) -> Pose {
        Pose::new(
            0.5 * (self.x[0] + self.x[1]),
            0.5 * (self.z[0] + self.z[1]),
            0.5 * (self.theta[0] + self.theta[1]),
        )
    }

    /// How far `q` is outside: the distance (mm) from its position to the
    /// rectangle, and the wrapped angle (rad) from its angle to the arc.
    pub fn offset(&self, q: Pose) -> (f64, f64) {
        let out = |v: f64, [lo, hi]: [f64; 2]| (lo - v).max(v - hi).max(0.0);
        let dp = out(q.x, self.x).hypot(out(q.z, self.z));
        let half = 0.5 * (self.theta[1] - self.theta[0]);
        let mid = 0.5 * (self.theta[0] + self.theta[1]);
        let dt = (wrap_angle(q.theta - mid).abs() - half).max(0.0);
        (dp, dt)
    }

    /// The pose of the box nearest `q` (position clamped to the rectangle,
    /// angle to the arc, on `q`'s side of it).
    pub fn nearest(&self, q: Pose) -> Pose {
        let half = 0.5 * (self.theta[1] - self.theta[0]);
        let mid = 0.5 * (self.theta[0] + self.theta[1]);
        let d = wrap_angle(q.theta - mid).clamp(-half, half);
        Pose::new(
            q.x.clamp(self.x[0], self.x[1]),
            q.z.clamp(self.z[0], self.z[1]),
            q.theta - (wrap_angle(q.theta - mid) - d),
        )
    }

    /// An upper bound (mm) on how far the pad's position in the object,
    /// `finger_center(q)`, moves over the box from the centre's:
    /// `|R(θ)ᵀ p − R(θ₀)ᵀ p₀| ≤ |p − p₀| + |p| |θ − θ₀|`.
    pub fn pad_spread(&self) -> f64 {
        let c = self.centre();
        let hx = 0.5 * (self.x[1] - self.x[0]);
        let hz = 0.5 * (self.z[1] - self.z[0]);
        let far = (c.x.abs() + hx).hypot(c.z.abs() + hz);
        hx.hypot(hz) + far * 0.5 * (self.theta[1] - self.theta[0])
    }
}

/// The goal pose and its tolerances (docs/design.md, "The planner"): a
/// configuration reaches the goal when its position is within
/// `position_tolerance` mm and its angle (wrapped) within `angle_tolerance`
/// rad, of `pose` or, for a goal region, of its box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalRegion {
    /// The goal configuration: the one planned towards (for a goal region,
    /// a pose of it where the pad fits, nearest its centre).
    pub pose: Pose,
    /// mm.
    pub position_tolerance: f64,
    /// rad.
    pub angle_tolerance: f64,
    /// The box of a goal region (`[task] goal_region`); `None`: `pose` alone.
    pub bounds: Option<GoalBox>,
}

impl GoalRegion {
    /// The region around `pose`.
    pub fn new(pose: Pose, position_tolerance: f64, angle_tolerance: f64) -> Self {
        GoalRegion {
            pose,
            position_tolerance,
            angle_tolerance,
            bounds: None,
        }
    }

    /// The same tolerances around every pose of `bounds`, planned towards
    /// `pose`.
    pub fn with_bounds(mut self, bounds: Option<GoalBox>) -> Self {
        self.bounds = bounds;
        self
    }

    /// How far `q` is from the goal: position (mm) and wrapped angle (rad,
    /// non-negative).
    #[inline]
    pub fn offset(&self, q: Pose) -> (f64, f64) {
        if let Some(b) = &self.bounds {
            return b.offset(q);
        }
        let g = self.pose;
        let dp = ((q.x - g.x).powi(2) + (q.z - g.z).powi(2)).sqrt();
        let dt = wrap_angle(q.theta - g.theta).abs();
        (dp, dt)
    }

    /// Whether `q` is within both tolerances.
    #[inline]
    pub fn reached(&self, q: Pose) -> bool {
        let (dp, dt) = self.offset(q);
        dp <= self.position_tolerance && dt <= self.angle_tolerance
    }

    /// The goal pose to aim at from `q`: `pose`, or the pose of the region
    /// nearest `q`.
    #[inline]
    pub fn aim(&self, q: Pose) -> Pose {
        match &self.bounds {
            Some(b) => b.nearest(q),
            None => self.pose,
        }
    }

    /// The distance of `q` to the goal in `metric` (to the nearest pose of
    /// a region).
    #[inline]
    pub fn distance(&self, metric: &Metric, q: Pose) -> f64 {
        metric.distance(q, self.aim(q))
    }

    /// How far (mm) the pad's goal position may lie from `pose`'s: 0, or
    /// the region's [`GoalBox::pad_spread`].
    pub fn pad_spread(&self) -> f64 {
        self.bounds.as_ref().map_or(0.0, GoalBox::pad_spread)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_angle_is_wrapped_and_both_tolerances_hold() {
        let g = GoalRegion::new(Pose::new(1.0, 2.0, 3.1), 0.5, 0.01);
        assert!(g.reached(Pose::new(1.3, 2.3, 3.1 - 2.0 * std::f64::consts::PI)));
        assert!(!g.reached(Pose::new(1.4, 2.4, 3.1)));
        assert!(!g.reached(Pose::new(1.0, 2.0, 3.0)));
    }

    #[test]
    fn a_box_is_reached_anywhere_inside_within_the_tolerances() {
        use std::f64::consts::PI;
        let b = GoalBox {
            x: [0.0, 10.0],
            z: [-5.0, 5.0],
            theta: [170f64.to_radians(), 190f64.to_radians()],
        };
        let g = GoalRegion::new(b.centre(), 0.5, 0.01).with_bounds(Some(b));
        // Inside, also across ±180°.
        assert!(g.reached(Pose::new(9.9, -4.9, -175f64.to_radians())));
        assert!(g.reached(Pose::new(10.4, 5.0, PI)));
        assert!(!g.reached(Pose::new(10.6, 0.0, PI)));
        assert!(!g.reached(Pose::new(5.0, 0.0, 160f64.to_radians())));
        let (dp, dt) = g.offset(Pose::new(13.0, 9.0, 0.0));
        assert!((dp - 5.0).abs() < 1e-12 && (dt - 170f64.to_radians()).abs() < 1e-12);
        // The nearest pose is inside and as near as any.
        let q = Pose::new(20.0, -1.0, 100f64.to_radians());
        let n = b.nearest(q);
        assert!(g.reached(n));
        assert_eq!((n.x, n.z), (10.0, -1.0));
        assert!((n.theta - 170f64.to_radians()).abs() < 1e-12);
        // A point goal aims at itself.
        let p = GoalRegion::new(Pose::new(1.0, 2.0, 0.3), 0.5, 0.01);
        assert_eq!(p.aim(q), p.pose);
        assert_eq!(p.pad_spread(), 0.0);
    }

    #[test]
    fn the_pad_spread_bounds_every_pad_position_of_the_box() {
        let b = GoalBox {
            x: [-20.0, 5.0],
            z: [3.0, 8.0],
            theta: [-0.4, 0.7],
        };
        let p0 = b.centre().finger_center();
        let spread = b.pad_spread();
        for i in 0..=10 {
            for j in 0..=10 {
                for k in 0..=10 {
                    let f = |r: [f64; 2], t: usize| r[0] + (r[1] - r[0]) * t as f64 / 10.0;
                    let p = Pose::new(f(b.x, i), f(b.z, j), f(b.theta, k)).finger_center();
                    assert!((p[0] - p0[0]).hypot(p[1] - p0[1]) <= spread + 1e-9);
                }
            }
        }
    }
}
