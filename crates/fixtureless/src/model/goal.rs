//! The goal test: one rule for the planner and for verification.

use crate::se2::{wrap_angle, Pose};

/// The goal pose and its tolerances (docs/design.md, "The planner"): a
/// configuration reaches the goal when its position is within
/// `position_tolerance` mm and its angle (wrapped) within `angle_tolerance`
/// rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalRegion {
    /// The goal configuration.
    pub pose: Pose,
    /// mm.
    pub position_tolerance: f64,
    /// rad.
    pub angle_tolerance: f64,
}

impl GoalRegion {
    /// The region around `pose`.
    pub fn new(pose: Pose, position_tolerance: f64, angle_tolerance: f64) -> Self {
        GoalRegion {
            pose,
            position_tolerance,
            angle_tolerance,
        }
    }

    /// How far `q` is from the goal: position (mm) and wrapped angle (rad,
    /// non-negative).
    #[inline]
    pub fn offset(&self, q: Pose) -> (f64, f64) {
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
}
