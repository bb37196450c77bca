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
