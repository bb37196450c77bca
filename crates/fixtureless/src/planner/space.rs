//! What the planner knows of the problem (OMPL's `SpaceInformation`): the
//! task, the goal region, the motion validator, the metric, the pushers it
//! may use and the rule that makes a push valid.

use crate::contact::Pusher;
use crate::model::{edge_cost, GoalRegion, MotionValidator, PushModel, Task};
use crate::se2::{Metric, Pose, Twist};
use std::sync::Arc;

/// The planning problem, owned (`Send + Sync + 'static`).
#[derive(Debug, Clone)]
pub(crate) struct Space {
    pub task: Arc<Task>,
    pub goal: GoalRegion,
    pub validator: MotionValidator,
    pub metric: Metric,
    /// Indices of the pushers the propagation may use.
    pub usable: Vec<usize>,
    /// What makes a push valid.
    pub model: PushModel,
    /// A proven lower bound on the pusher switches of any plan (0 or 1).
    pub min_switches: usize,
}

impl Space {
    #[inline]
    pub fn pusher(&self, j: usize) -> &Pusher {
        &self.task.pushers[j]
    }

    /// Whether pusher `j` holds the motion `from · exp(s w)`, `s ∈ [0, 1]`,
    /// under the push model (the pad is checked separately).
    #[inline]
    pub fn holds(&self, from: Pose, w: Twist, j: usize) -> bool {
        self.validator
            .check_push(from, w, self.pusher(j), self.model)
            .is_ok()
    }

    /// The straight push `from → to` with the best pusher for a parent whose
    /// own pusher is `parent_pusher` (it first, then the others in order):
    /// its pusher, twist and edge cost.
    pub fn connect(
        &self,
        from: Pose,
        parent_pusher: Option<usize>,
        to: Pose,
    ) -> Option<(usize, Twist, f64)> {
        let w = from.twist_to(to);
        let mut order = parent_pusher.into_iter().chain(
            self.usable
                .iter()
                .copied()
                .filter(|&j| Some(j) != parent_pusher),
        );
        // The pad's path does not depend on the pusher: check it once, for
        // the first pusher whose cone holds the motion.
        let j = order.find(|&j| self.holds(from, w, j))?;
        self.validator.check_pad(from, w).ok()?;
        Some((j, w, edge_cost(parent_pusher, j)))
    }
}

/// A lower bound on the switches of any robust plan from `start` to the
/// goal region: 1 when no single usable pusher can carry the pad there, else
/// 0.
///
/// Along a push with pusher `j` the velocity `u` of the object at the pad
/// lies in the pusher's Coulomb cone `cone(n ± μ t)` (the first two rows of
/// `H(p) v ∈ W`, docs/design.md §4), all along the push, so the pad's
/// displacement over the object, `−∫u`, lies in `−cone(n ± μ t)`; a plan
/// with one pusher only moves the pad inside that cone. The goal region
/// lets the pad end within `position_tolerance + angle_tolerance · |q_goal|`
/// of the goal's pad position.
pub(crate) fn switch_lower_bound(task: &Task, goal: &GoalRegion, usable: &[usize]) -> usize {
    let p0 = task.start.finger_center();
    let p1 = goal.pose.finger_center();
    let d = [p1[0] - p0[0], p1[1] - p0[1]];
    let q = goal.pose;
    let slack = goal.position_tolerance + goal.angle_tolerance * q.x.hypot(q.z) + 1e-9;
    let one_pusher = usable.iter().any(|&j| {
        let p = &task.pushers[j];
        let (n, t, mu) = (p.normal(), p.tangent(), p.friction());
        let rays = [
            [-(n[0] + mu * t[0]), -(n[1] + mu * t[1])],
            [-(n[0] - mu * t[0]), -(n[1] - mu * t[1])],
        ];
        distance_to_cone(d, rays) <= slack
    });
    usize::from(!one_pusher)
}

/// Distance from `x` to the planar cone spanned by `rays` (at most a
/// half-plane: the rays are less than π apart).
fn distance_to_cone(x: [f64; 2], rays: [[f64; 2]; 2]) -> f64 {
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let (a, b) = (rays[0], rays[1]);
    let ab = cross(a, b);
    // Inside when x is between a and b (on the same side as the cone).
    let inside = if ab.abs() < 1e-15 {
        cross(a, x).abs() < 1e-15 && a[0] * x[0] + a[1] * x[1] >= 0.0
    } else {
        cross(a, x) * ab >= 0.0 && cross(x, b) * ab >= 0.0
    };
    if inside {
        return 0.0;
    }
    rays.iter()
        .map(|r| {
            let l = r[0].hypot(r[1]);
            let u = [r[0] / l, r[1] / l];
            let s = (x[0] * u[0] + x[1] * u[1]).max(0.0);
            (x[0] - s * u[0]).hypot(x[1] - s * u[1])
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cone_distance_is_zero_inside_and_euclidean_outside() {
        let rays = [[-1.0, -0.5], [-1.0, 0.5]]; // around −x, μ = 0.5
        assert_eq!(distance_to_cone([-10.0, 3.0], rays), 0.0);
        assert!(distance_to_cone([10.0, 0.0], rays) > 9.99);
        // 45° off the axis, 18.43° outside the 26.57° half-angle.
        let d = distance_to_cone([-10.0, 10.0], rays);
        let want = 200.0f64.sqrt() * (45.0f64.to_radians() - 0.5f64.atan()).sin();
        assert!((d - want).abs() < 1e-9, "{d} vs {want}");
    }

    #[test]
    fn the_papers_t_needs_a_switch_and_the_square_does_not() {
        use crate::examples::EXAMPLES;
        for (k, want) in [(0, 0), (2, 1)] {
            let t = EXAMPLES[k].task().unwrap();
            let g = t.goal_region();
            assert_eq!(
                switch_lower_bound(&t, &g, &t.usable_pushers()),
                want,
                "{}",
                t.name
            );
        }
    }
}
