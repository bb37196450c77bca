//! Pure translations, breadth first over the pad's cells: the fewest
//! segments of straight pushes that keep the grasp angle, at a resolution.
//!
//! A pad sliding along a narrow flange or arm (the U, I and Z sections'
//! corridors) zig-zags: each pusher's cone allows only some directions, and
//! a beam of a few poses per layer misses the leg that would have saved a
//! switch. At a fixed grasp angle the poses are the pad's positions on the
//! object, a plane, so the layers can be exhaustive: layer `k` marks every
//! cell of a grid over the pad's positions that `k` segments of pure
//! translations reach (the cell and the pusher of its segment, as a
//! minimum-link search in a polygon grows the regions `k` links see; S.
//! Suri, CVGIP 35, 1986), not the best few. From a pose, each pusher
//! pushes along its cone's slice at `ω = 0` ([`super::fan::translation_wedge`]:
//! its two edges pulled in and their bisector), each as far as it stays
//! valid; every cell along the push is reached (a prefix of a valid push
//! is valid), and every [`EXPAND_EVERY`]-th of them, and the push's end,
//! pushes on, with the same pusher in the same layer (the segment bends)
//! and with the others in the next. Each push's end and its pose nearest
//! the goal try the goal ([`SegmentSearch::try_goal`]: straight, or through
//! a pose of the backward fan, so a goal at another angle is reached with
//! one or two pushes more). Not complete: the pushes are sampled (three
//! directions per wedge) and only every few cells push on.

use super::super::space::Space;
use super::fan::{backward_fan, longest, reach, translation_wedge};
use super::{Backward, Kept, LongPushSettings, SegmentSearch};
use crate::model::edge_cost;
use crate::se2::{Pose, Twist};
use rand::RngCore;
use std::collections::{HashSet, VecDeque};

/// Cells of the grid across the object's diameter.
const CELLS_ACROSS: f64 = 64.0;
/// Every this many cells along a push (and at its end), the pose pushes on.
const EXPAND_EVERY: usize = 4;

impl SegmentSearch<'_, '_> {
    /// The translation layers (module docs) with a backward fan of their
    /// own (pure translations too). Returns whether a plan was found.
    pub(crate) fn translations_first(
        &mut self,
        settings: LongPushSettings,
        rng: &mut dyn RngCore,
    ) -> bool {
        if self.out_of_budget(settings) {
            return false;
        }
        let space = &self.planner.space;
        let backward = backward_fan(space, settings, rng, &mut self.watch);
        // Each backward fan (one per usable pusher) counts too.
        self.map.fans += space.usable.len() as u64;
        if self.out_of_budget(settings) {
            self.map.fans = self.map.fans.min(settings.max_fans);
            return false;
        }
        self.translation_layers(settings, &backward)
    }

    /// The translation layers (module docs), up to `settings.max_pushes`
    /// segments, with the goal reached through `backward` as well. Returns
    /// whether a plan was found (then recorded as the search's best).
    pub(crate) fn translation_layers(
        &mut self,
        settings: LongPushSettings,
        backward: &[Backward],
    ) -> bool {
        let space = &self.planner.space;
        let h = space.task.object.polygon.diameter() / CELLS_ACROSS;
        let mut seen: HashSet<(i64, i64, usize)> = HashSet::new();
        let mut found: Option<(usize, usize)> = None;
        let mut frontier: Vec<usize> = vec![0];
        for layer in 1..=settings.max_pushes {
            if frontier.is_empty() || found.is_some_and(|(k, _)| k <= layer) {
                break;
            }
            let mut next = Vec::new();
            let mut bend: VecDeque<usize> = VecDeque::new();
            for &n in &frontier {
                let parent = self.map.tree.node(n).pusher;
                for j in space.usable.clone() {
                    if Some(j) == parent {
                        continue;
                    }
                    if self.out_of_budget(settings) {
                        return self.finish(found);
                    }
                    let mut grown = Vec::new();
                    self.rays(n, j, layer, h, &mut seen, &mut grown, backward, &mut found);
                    bend.extend(grown.iter().copied());
                    next.extend(grown);
                }
            }
            // The layer's segments bend: the same pusher, another direction.
            while let Some(n) = bend.pop_front() {
                if found.is_some_and(|(k, _)| k <= layer) {
                    break;
                }
                if self.out_of_budget(settings) {
                    return self.finish(found);
                }
                let j = self.map.tree.node(n).pusher.expect("a pushed pose");
                let mut grown = Vec::new();
                self.rays(n, j, layer, h, &mut seen, &mut grown, backward, &mut found);
                bend.extend(grown.iter().copied());
                next.extend(grown);
            }
            frontier = next;
        }
        self.finish(found)
    }

    fn out_of_budget(&mut self, settings: LongPushSettings) -> bool {
        self.map.fans >= settings.max_fans || self.watch.stop_now()
    }

    fn finish(&mut self, found: Option<(usize, usize)>) -> bool {
        match found {
            Some((_, g)) => {
                self.record_goal(g);
                true
            }
            None => false,
        }
    }

    /// The pushes of pusher `j` from node `n` along its translation wedge
    /// (one fan of the budget): the nodes of new cells along them join the
    /// tree at `layer` segments, those that push on go to `grown`, and the
    /// goal is tried from each push's end and its pose nearest the goal.
    #[allow(clippy::too_many_arguments)]
    fn rays(
        &mut self,
        n: usize,
        j: usize,
        layer: usize,
        h: f64,
        seen: &mut HashSet<(i64, i64, usize)>,
        grown: &mut Vec<usize>,
        backward: &[Backward],
        found: &mut Option<(usize, usize)>,
    ) {
        let space = &self.planner.space;
        self.map.fans += 1;
        let node = self.map.tree.node(n);
        let (q, cost) = (node.q, node.cost + edge_cost(node.pusher, j));
        let metric = &space.metric;
        let gens: Vec<[f64; 3]> = space
            .validator
            .cone(space.pusher(j), q)
            .generators()
            .iter()
            .filter_map(|g| unit_twist(space, *g))
            .collect();
        let Some([a, b]) = translation_wedge(&gens) else {
            return;
        };
        let [pa, pb] = pulled_edges(a, b);
        let mid = [a[0] + b[0], a[1] + b[1]];
        let reach = reach(space);
        let cell = |q: Pose| {
            let p = q.finger_center();
            ((p[0] / h).floor() as i64, (p[1] / h).floor() as i64, j)
        };
        for d in [pa, mid, pb] {
            let Some(d) = unit_twist(space, [d[0], d[1], 0.0]) else {
                continue;
            };
            let d = Twist::from_array(d);
            let s = longest(space, q, d, j, reach, false);
            if s < 1e-6 * reach {
                continue;
            }
            let steps = (s / h).ceil() as usize;
            // (goal distance, node) of the push's pose nearest the goal.
            let mut nearest: Option<(f64, usize)> = None;
            let mut last = None;
            for i in 1..=steps {
                let t = (i as f64 * h).min(s);
                let qt = q.step(d.scale(t));
                if !seen.insert(cell(qt)) {
                    continue;
                }
                let gd = space.goal.distance(metric, qt);
                let m = self.map.tree.add(n, j, qt, d.scale(t), cost, gd);
                if i % EXPAND_EVERY == 0 || i == steps {
                    grown.push(m);
                }
                if nearest.is_none_or(|(g, _)| gd < g) {
                    nearest = Some((gd, m));
                }
                last = Some(m);
            }
            let tries = [last, nearest.map(|(_, m)| m)];
            for (k, m) in tries.iter().enumerate() {
                let Some(m) = *m else { continue };
                if k == 1 && Some(m) == last {
                    continue;
                }
                let kept = Kept {
                    node: m,
                    pushes: layer,
                    to_go: None,
                };
                self.try_goal(kept, backward, found);
            }
        }
    }
}

/// `v` scaled to unit length in the space's metric, `None` when it is
/// (nearly) zero.
pub(super) fn unit_twist(space: &Space, v: [f64; 3]) -> Option<[f64; 3]> {
    let n = space.metric.twist_norm(Twist::from_array(v));
    (n > 1e-12).then(|| [v[0] / n, v[1] / n, v[2] / n])
}

/// The edges of a cone's pure translations ([`translation_wedge`]) are
/// pulled this far towards each other: just inside, so that a push along
/// one starts in the cone and can stay in it while the cone moves with the
/// pad (on the edge itself, 0, it leaves at once), and no further, since
/// the pad's zig-zags down a thin arm (the U, I and Z sections) drop
/// as steeply as the edge lets each leg. The cone already keeps the
/// planner's margin ([`crate::planner::PlannerSettings::cone_margin`]).
/// At [`super::fan::INWARD`] (as the generators), 604 median switches over 192 family
/// parts; at 0.001–0.01, 527–537, at 0.05, 572 (docs/measured.md).
const WEDGE_INWARD: f64 = 0.005;

/// A translation wedge's edges `a`, `b` pulled [`WEDGE_INWARD`] towards
/// each other (towards their sum), so that pushes along them start inside.
pub(super) fn pulled_edges(a: [f64; 2], b: [f64; 2]) -> [[f64; 2]; 2] {
    let mid = [a[0] + b[0], a[1] + b[1]];
    [a, b].map(|e| {
        [
            (1.0 - WEDGE_INWARD) * e[0] + WEDGE_INWARD * mid[0],
            (1.0 - WEDGE_INWARD) * e[1] + WEDGE_INWARD * mid[1],
        ]
    })
}
