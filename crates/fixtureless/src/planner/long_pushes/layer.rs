//! One layer of the long-push search: the candidate children of a
//! layer's fans, the beam that keeps one per unvisited cell, and the
//! layer's best poses for the next.

use super::super::space::Space;
use super::to_go::{Heuristic, Ranking, ToGo};
use super::SegmentSearch;
use super::{Backward, Kept, STOPS};
use crate::model::edge_cost;
use crate::se2::{wrap_angle, Pose, Twist};
use std::collections::HashSet;

/// A candidate child: from tree node `parent`, pusher, twist, end pose.
#[derive(Debug, Clone, Copy)]
pub(super) struct Child {
    parent: usize,
    pushes: usize,
    pusher: usize,
    twist: Twist,
    q: Pose,
    to_go: ToGo,
}

pub(super) fn cell(space: &Space, q: Pose) -> (i64, i64, i64) {
    let c = 0.125 * space.task.fingers.radius.max(1e-3);
    let p = q.finger_center();
    let a = (wrap_angle(q.theta) / 2f64.to_radians()).floor();
    (
        (p[0] / c).floor() as i64,
        (p[1] / c).floor() as i64,
        a as i64,
    )
}

/// The indices `0..n` ordered by `key`, ties by index (what a stable sort
/// by `key` gives), each key computed once.
fn order_by(n: usize, key: impl Fn(usize) -> f64) -> Vec<usize> {
    let mut keyed: Vec<(f64, usize)> = (0..n).map(|i| (key(i), i)).collect();
    keyed.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// The `beam` best of a layer's poses, taken in turn from the rankings
/// (all of them when there are no more).
pub(super) fn best_of(mut layer: Vec<Kept>, beam: usize, rankings: &[Ranking]) -> Vec<Kept> {
    if layer.len() <= beam {
        return layer;
    }
    let mut out = Vec::with_capacity(beam);
    let mut taken = vec![false; layer.len()];
    let orders: Vec<Vec<usize>> = rankings
        .iter()
        .map(|&w| {
            order_by(layer.len(), |i| {
                layer[i].to_go.map_or(f64::INFINITY, |t| t.rank(w))
            })
        })
        .collect();
    let mut cursor = vec![0; orders.len()];
    while out.len() < beam {
        for r in 0..orders.len() {
            while cursor[r] < orders[r].len() && taken[orders[r][cursor[r]]] {
                cursor[r] += 1;
            }
            if let Some(&i) = orders[r].get(cursor[r]) {
                taken[i] = true;
                out.push(i);
                if out.len() >= beam {
                    break;
                }
            }
        }
    }
    out.sort_unstable();
    let mut k = 0;
    layer.retain(|_| {
        let keep = out.binary_search(&k).is_ok();
        k += 1;
        keep
    });
    layer
}

impl SegmentSearch<'_, '_> {
    /// Candidate children of the fans' pushes `raw`: each push's end and
    /// its best stops along the way under each ranking. `same`: the pushes
    /// continue their parent's segment.
    pub(super) fn children(
        &self,
        raw: &[(Kept, usize, Twist, f64)],
        heuristic: &Heuristic,
        same: bool,
    ) -> Vec<Child> {
        let mut children = Vec::with_capacity(raw.len());
        // Each push's stops and the points along it, (length, pose, to go):
        // buffers reused from push to push.
        let mut stops: Vec<(f64, Pose, ToGo)> = Vec::new();
        let mut along: Vec<(f64, Pose, ToGo)> = Vec::with_capacity(STOPS);
        for &(k, j, d, s) in raw {
            let q = self.map.tree.node(k.node).q;
            let stop = |sm: f64| {
                let end = q.step(d.scale(sm));
                (sm, end, heuristic.at(end))
            };
            stops.clear();
            stops.push(stop(s));
            along.clear();
            along.extend((1..STOPS).map(|m| stop(s * m as f64 / STOPS as f64)));
            for &w in heuristic.rankings() {
                let best = along
                    .iter()
                    .copied()
                    .min_by(|a, b| a.2.rank(w).total_cmp(&b.2.rank(w)));
                if let Some(b) = best {
                    if b.2.rank(w) < stops[0].2.rank(w) && !stops.iter().any(|x| x.0 == b.0) {
                        stops.push(b);
                    }
                }
            }
            // A segment grows only where it gets nearer the goal under
            // some ranking.
            let parent = k.to_go;
            let improves = |t: ToGo| {
                !same
                    || parent
                        .is_none_or(|p| heuristic.rankings().iter().any(|&w| t.rank(w) < p.rank(w)))
            };
            for &(sm, end, to_go) in &stops {
                if !improves(to_go) {
                    continue;
                }
                children.push(Child {
                    parent: k.node,
                    pushes: k.pushes + usize::from(!same),
                    pusher: j,
                    twist: d.scale(sm),
                    q: end,
                    to_go,
                });
            }
        }
        children
    }

    /// One child per cell no layer has seen, at most `beam`, taken in turn
    /// from the heuristic's rankings, best first; each joins the tree and tries the
    /// goal, and the layer ends once a plan with the proven fewest switches
    /// is found ([`crate::planner::space::Space::proves_fewest`]). The
    /// cells are marked visited.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn keep(
        &mut self,
        heuristic: &Heuristic,
        children: &[Child],
        visited: &mut HashSet<(i64, i64, i64)>,
        beam: usize,
        backward: &[Backward],
        found: &mut Option<(usize, usize)>,
    ) -> Vec<Kept> {
        let space = &self.planner.space;
        let ranked: Vec<Vec<usize>> = heuristic
            .rankings()
            .iter()
            .map(|&w| order_by(children.len(), |i| children[i].to_go.rank(w)))
            .collect();
        let mut seen: HashSet<(i64, i64, i64)> = HashSet::new();
        let mut next = Vec::new();
        let mut cursor = vec![0; ranked.len()];
        'fill: while next.len() < beam {
            let mut any = false;
            for r in 0..ranked.len() {
                // The next child of ranking `r` in a new cell.
                while cursor[r] < ranked[r].len() {
                    let c = children[ranked[r][cursor[r]]];
                    cursor[r] += 1;
                    let key = cell(space, c.q);
                    if visited.contains(&key) || !seen.insert(key) {
                        continue;
                    }
                    let parent = self.map.tree.node(c.parent);
                    let cost = parent.cost + edge_cost(parent.pusher, c.pusher);
                    let gd = space.goal.distance(&space.metric, c.q);
                    let node = self
                        .map
                        .tree
                        .add(c.parent, c.pusher, c.q, c.twist, cost, gd);
                    let kept = Kept {
                        node,
                        pushes: c.pushes,
                        to_go: Some(c.to_go),
                    };
                    self.try_goal(kept, backward, found);
                    next.push(kept);
                    any = true;
                    if next.len() >= beam
                        || found.is_some_and(|(k, _)| space.proves_fewest(k.saturating_sub(1)))
                    {
                        break 'fill;
                    }
                    break;
                }
            }
            if !any {
                break;
            }
        }
        visited.extend(seen);
        next
    }
}

#[cfg(test)]
mod tests {
    use super::order_by;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The beam's orders are those of a stable sort by the key (the
        /// search's plans depend on the order of equal ranks): keys drawn
        /// from a few values so that ties are common, NaN and infinities
        /// among them.
        #[test]
        fn order_by_is_a_stable_sort_by_key(picks in prop::collection::vec(0usize..6, 0..40)) {
            let values = [0.5, -1.0, f64::INFINITY, f64::NAN, 0.5 + 1e-12, -0.0];
            let keys: Vec<f64> = picks.iter().map(|&k| values[k]).collect();
            let mut stable: Vec<usize> = (0..keys.len()).collect();
            stable.sort_by(|&a, &b| keys[a].total_cmp(&keys[b]));
            prop_assert_eq!(order_by(keys.len(), |i| keys[i]), stable);
        }
    }
}
