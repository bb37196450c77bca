//! The last push or two of the long-push search: from a kept pose, one
//! straight push to the goal, or one to a pose of the backward fan and that
//! pose's own push into the goal.

use super::SegmentSearch;
use super::{Backward, Kept, BACKWARD_TRIES};
use crate::model::edge_cost;

impl SegmentSearch<'_, '_> {
    /// Straight pushes from `k` to the goal and to its nearest backward
    /// poses; keeps the plan with the fewest pushes in `found`.
    pub(super) fn try_goal(
        &mut self,
        k: Kept,
        backward: &[Backward],
        found: &mut Option<(usize, usize)>,
    ) {
        let space = &self.planner.space;
        let node = self.map.tree.node(k.node);
        let (q, p) = (node.q, node.pusher);
        let better =
            |pushes: usize, found: &Option<(usize, usize)>| found.is_none_or(|(f, _)| pushes < f);
        if space.goal.reached(q) {
            if better(k.pushes, found) {
                *found = Some((k.pushes, k.node));
            }
            return;
        }
        // The push to the goal can do no better than `k.pushes` (a push of
        // `k`'s own pusher).
        let direct = better(k.pushes, found)
            .then(|| space.connect_goal(q, p))
            .flatten();
        if let Some((goal, (j, w, c))) = direct {
            let pushes = k.pushes + usize::from(Some(j) != p);
            if better(pushes, found) {
                let gd = space.goal.distance(&space.metric, goal);
                let g = self.map.tree.add(k.node, j, goal, w, node.cost + c, gd);
                *found = Some((pushes, g));
                if Some(j) == p {
                    return;
                }
            }
        }
        // The nearest BACKWARD_TRIES by (distance, index), nearest first:
        // kept sorted by insertion (no allocation; the keys are distinct).
        let mut order = [(f64::INFINITY, usize::MAX); BACKWARD_TRIES];
        let mut kept = 0;
        for (i, b) in backward.iter().enumerate() {
            let key = (space.metric.distance(q, b.q), i);
            let before = |a: &(f64, usize), b: &(f64, usize)| {
                a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).is_lt()
            };
            if kept == BACKWARD_TRIES && !before(&key, &order[kept - 1]) {
                continue;
            }
            let mut k = kept.min(BACKWARD_TRIES - 1);
            while k > 0 && before(&key, &order[k - 1]) {
                order[k] = order[k - 1];
                k -= 1;
            }
            order[k] = key;
            kept = (kept + 1).min(BACKWARD_TRIES);
        }
        for &(_, i) in &order[..kept] {
            let b = backward[i];
            // The best this backward pose can do: a push of its own pusher.
            let least = k.pushes + usize::from(p != Some(b.pusher));
            if !better(least, found) {
                continue;
            }
            if let Some((j, w, c)) = space.connect(q, p, b.q) {
                // A switch onto the backward pose's pusher is a transfer
                // the grasp must carry there (box cones).
                if j != b.pusher && !space.carry_ok(b.q) {
                    continue;
                }
                let pushes = k.pushes + usize::from(Some(j) != p) + usize::from(j != b.pusher);
                if better(pushes, found) {
                    let cost = self.map.tree.node(k.node).cost + c;
                    // Backward pushes end at the goal pose.
                    let goal = space.goal.pose;
                    let gd = space.metric.distance(b.q, goal);
                    let m = self.map.tree.add(k.node, j, b.q, w, cost, gd);
                    let cost = cost + edge_cost(Some(j), b.pusher);
                    let g = self.map.tree.add(m, b.pusher, goal, b.twist, cost, 0.0);
                    *found = Some((pushes, g));
                }
            }
        }
    }
}
