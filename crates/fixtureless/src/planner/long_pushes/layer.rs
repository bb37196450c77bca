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
            let mut o: Vec<usize> = (0..layer.len()).collect();
            let rank = |k: &Kept| k.to_go.map_or(f64::INFINITY, |t| t.rank(w));
            o.sort_by(|&a, &b| rank(&layer[a]).total_cmp(&rank(&layer[b])).then(a.cmp(&b)));
            o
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
        let mut children = Vec::new();
        for &(k, j, d, s) in raw {
            let q = self.map.tree.node(k.node).q;
            let mut stops = vec![(s, heuristic.at(q.step(d.scale(s))))];
            let along: Vec<(f64, ToGo)> = (1..STOPS)
                .map(|m| {
                    let sm = s * m as f64 / STOPS as f64;
                    (sm, heuristic.at(q.step(d.scale(sm))))
                })
                .collect();
            for &w in heuristic.rankings() {
                let best = along
                    .iter()
                    .copied()
                    .min_by(|a, b| a.1.rank(w).total_cmp(&b.1.rank(w)));
                if let Some(b) = best {
                    if b.1.rank(w) < stops[0].1.rank(w) && !stops.iter().any(|x| x.0 == b.0) {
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
            for (sm, to_go) in stops {
                if !improves(to_go) {
                    continue;
                }
                children.push(Child {
                    parent: k.node,
                    pushes: k.pushes + usize::from(!same),
                    pusher: j,
                    twist: d.scale(sm),
                    q: q.step(d.scale(sm)),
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
            .map(|&w| {
                let mut order: Vec<usize> = (0..children.len()).collect();
                order.sort_by(|&a, &b| {
                    children[a]
                        .to_go
                        .rank(w)
                        .total_cmp(&children[b].to_go.rank(w))
                });
                order
            })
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
