//! Fewest switches first: a breadth-first search over long straight
//! single-pusher pushes, run before T-RRT* (docs/design.md §6, "long
//! pushes").
//!
//! Each pusher switch costs the robot a lift, a turn and a descent, so the
//! search is layered by pushes: layer `k` holds poses reached by `k` pushes,
//! each with a different pusher than the one before. From a pose, a
//! pusher's *fan* is a handful of twist directions in its robust motion
//! cone (its generators pulled slightly inwards, their sum, the projection
//! of the twist to the goal, seeded random mixtures and, in wider rounds,
//! the cone's pure translations); each direction is pushed as far as it
//! stays valid (a prefix of a valid straight push is valid, so the longest
//! one is found by bisection with the exact
//! [`crate::model::MotionValidator`]). The search is bidirectional in its
//! last push: poses from which one straight push reaches the goal are
//! found the same way, backwards from the goal, and every kept pose tries a
//! straight push of any usable pusher to the goal and to the nearest of
//! them.
//!
//! Layers are kept small by a beam: children are merged per cell of pad
//! position and angle (cells an earlier layer visited are dropped: it got
//! there with fewer pushes) and ranked by the pad's geodesic distance to its
//! goal position ([`super::pad_distance`]) plus `L · |Δθ|`, and by the
//! segments the pad still needs ([`super::pad_links`]). The first
//! layer that reaches the goal ends the search, after the rest of the layer
//! has had its chance at fewer switches. Every kept pose joins the
//! search's [`Roadmap`], which T-RRT* takes when the search is done
//! ([`SegmentSearch::into_parts`]): a plan more than one switch above the
//! proven bound is T-RRT*'s to improve ([`super::TrrtStar`]), and when the
//! search fails (the beam dies out, or its layers or the budget run out)
//! T-RRT* starts from a roadmap of long pushes.
//!
//! Related: minimum-link paths in polygons (S. Suri, CVGIP 35, 1986) grow
//! the same "reachable with k links" layers; here the links are constrained
//! to the motion cones, sampled ([`translations`]: exhaustive in a plane).

mod fan;
mod finish;
mod layer;
mod to_go;
mod translations;
mod two_pushes;

use super::roadmap::{GoalReach, Roadmap};
use super::termination::Watch;
use super::TrrtStar;
use crate::se2::{Pose, Twist};
use fan::{backward_fan, fan, longest, reach};
use layer::{best_of, cell};
use rand::RngCore;
use std::collections::HashSet;
use to_go::{Heuristic, ToGo, FAN_PUSHERS};

/// Points along a push at which the heuristic is sampled for a better
/// stopping point than its end.
pub(super) const STOPS: usize = 6;
/// Backward poses each kept forward pose tries to reach.
const BACKWARD_TRIES: usize = 6;
/// Rounds per layer that continue each kept pose with its own pusher (six, not
/// three: 658 -> 632 median switches, 192 family parts; docs/measured.md).
const SEGMENT_ROUNDS: usize = 6;

/// A pose kept by the search.
#[derive(Debug, Clone, Copy)]
pub(super) struct Kept {
    /// Its node in the T-RRT* tree.
    node: usize,
    /// Segments from the start: runs of pushes with one pusher (pusher
    /// switches + 1).
    pushes: usize,
    /// Its distance to go, when ranked.
    to_go: Option<ToGo>,
}

/// A pose from which one straight push of `pusher` along `twist` reaches
/// the goal.
#[derive(Debug, Clone, Copy)]
pub(super) struct Backward {
    pub(super) q: Pose,
    pub(super) pusher: usize,
    pub(super) twist: Twist,
}

/// The search's settings (from [`crate::planner::PlannerSettings`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct LongPushSettings {
    /// Poses kept per layer.
    pub beam: usize,
    /// Layers (pushes) before the search gives up.
    pub max_pushes: usize,
    /// Random cone mixtures per pusher fan.
    pub random_directions: usize,
    /// Whether each fan also pushes along its cone's pure translations
    /// ([`fan::translation_wedge`]).
    pub translations: bool,
    /// Fans (one pusher from one pose) before the search gives up: each
    /// counts as one iteration of the planner's budget.
    pub max_fans: u64,
}

/// The fewest-switch search's run (module docs): the roadmap it grows
/// and hands to T-RRT* ([`Roadmap`]), under the run's termination watch.
pub(crate) struct SegmentSearch<'p, 'w> {
    pub planner: &'p TrrtStar,
    /// The tree of kept poses and the best plan.
    pub map: Roadmap,
    pub watch: Watch<'w>,
}

impl<'p, 'w> SegmentSearch<'p, 'w> {
    /// A search growing `map`.
    pub fn new(planner: &'p TrrtStar, map: Roadmap, watch: Watch<'w>) -> Self {
        SegmentSearch {
            planner,
            map,
            watch,
        }
    }

    /// The roadmap and the watch, for the next stage.
    pub fn into_parts(self) -> (Roadmap, Watch<'w>) {
        (self.map, self.watch)
    }

    /// Node `g` reaches the goal ([`Roadmap::record_goal`]).
    pub fn record_goal(&mut self, g: usize) {
        self.map.record_goal(self.planner, g, &mut self.watch);
    }

    /// A straight push from node `i` into the goal's tolerances
    /// ([`Roadmap::connect_goal`]).
    pub fn connect_goal(&mut self, i: usize) {
        self.map
            .connect_goal(self.planner, i, GoalReach::Tolerances, &mut self.watch);
    }
}

impl SegmentSearch<'_, '_> {
    /// The long-push search (module docs). Returns whether it found a plan
    /// (then recorded as the search's best).
    pub(crate) fn long_pushes(
        &mut self,
        settings: LongPushSettings,
        rng: &mut dyn RngCore,
    ) -> bool {
        let space = &self.planner.space;
        let backward = backward_fan(space, settings, rng, &mut self.watch);
        if self.watch.stop_now() {
            return false;
        }
        // Each backward fan (one per usable pusher) counts too.
        self.map.fans += space.usable.len() as u64;
        if self.map.fans >= settings.max_fans {
            self.map.fans = settings.max_fans;
            return false;
        }
        let mut visited: HashSet<(i64, i64, i64)> = HashSet::new();
        visited.insert(cell(space, space.task.start));
        let root = Kept {
            node: 0,
            pushes: 0,
            to_go: None,
        };
        // (pushes of the plan, goal node)
        let mut found: Option<(usize, usize)> = None;
        self.try_goal(root, &backward, &mut found);
        // A plan with the proven fewest switches cannot be beaten.
        let least = space.min_switches + 1;
        if found.is_some_and(|(k, _)| space.proves_fewest(k.saturating_sub(1))) {
            let g = found.expect("just checked").1;
            self.record_goal(g);
            return true;
        }
        // Built at the first layer that needs it.
        let mut heuristic: Option<Heuristic> = None;
        let mut frontier = vec![root];
        let mut pushers: Vec<(f64, usize)> = Vec::new();
        for layer in 1..=settings.max_pushes {
            if found.is_some_and(|(k, _)| k <= layer.max(least)) || frontier.is_empty() {
                break;
            }
            if self.map.fans >= settings.max_fans || self.watch.stop_now() {
                break;
            }
            // The first layer of a task that needs one switch first tries
            // without the heuristic (see below).
            if heuristic.is_none() && !(layer == 1 && least == 2) {
                heuristic = Some(Heuristic::new(space));
            }
            // The longest pushes of the fans, from every pose of the layer.
            let mut raw = self.fans(
                &frontier,
                heuristic.as_ref(),
                settings,
                &mut pushers,
                false,
                rng,
            );
            if heuristic.is_none() && least == 2 {
                // Before paying for the heuristic: each first push's end,
                // then its middle, may reach the goal with the one switch.
                'pre: for &(k, j, d, s) in &raw {
                    for f in [1.0, 0.5] {
                        let w = d.scale(f * s);
                        let q = self.map.tree.node(k.node).q.step(w);
                        let gd = space.goal.distance(&space.metric, q);
                        let node = self.map.tree.add(k.node, j, q, w, 1.0, gd);
                        self.try_goal(
                            Kept {
                                node,
                                pushes: 1,
                                to_go: None,
                            },
                            &backward,
                            &mut found,
                        );
                        if found.is_some_and(|(f, _)| space.proves_fewest(f.saturating_sub(1))) {
                            break 'pre;
                        }
                    }
                }
                if let Some((f, g)) = found {
                    if space.proves_fewest(f.saturating_sub(1)) {
                        self.record_goal(g);
                        return true;
                    }
                }
                // Two pushes meeting in the middle.
                if self.one_switch(rng) {
                    return true;
                }
            }
            if heuristic.is_none() {
                // The first layer again, aimed by the heuristic.
                heuristic = Some(Heuristic::new(space));
                raw = self.fans(
                    &frontier,
                    heuristic.as_ref(),
                    settings,
                    &mut pushers,
                    false,
                    rng,
                );
            }
            let heuristic = heuristic.as_ref().expect("built above");
            // The layer's new segments (a switch from the last layer), then
            // rounds that continue each kept pose with its own pusher: a
            // segment is a curved path of several pushes inside one
            // pusher's cones, and layer `k` holds what `k` segments reach.
            let children = self.children(&raw, heuristic, false);
            let mut next = self.keep(
                heuristic,
                &children,
                &mut visited,
                settings.beam,
                &backward,
                &mut found,
            );
            let mut grown = next.clone();
            // The layer's best rank under each ranking: growing goes on
            // while a round improves one of them.
            let best = |poses: &[Kept]| heuristic.best_ranks(poses);
            let mut layer_best = best(&next);
            for _ in 0..SEGMENT_ROUNDS {
                if grown.is_empty()
                    || found.is_some_and(|(k, _)| k <= layer.max(least))
                    || self.map.fans >= settings.max_fans
                    || self.watch.stop_now()
                {
                    break;
                }
                let raw = self.fans(&grown, Some(heuristic), settings, &mut pushers, true, rng);
                let children = self.children(&raw, heuristic, true);
                grown = self.keep(
                    heuristic,
                    &children,
                    &mut visited,
                    settings.beam,
                    &backward,
                    &mut found,
                );
                next.extend(grown.iter().copied());
                let round_best = best(&grown);
                let gained = round_best.iter().zip(&layer_best).any(|(r, b)| r < b);
                if !gained {
                    break;
                }
                layer_best = round_best
                    .iter()
                    .zip(&layer_best)
                    .map(|(r, b)| r.min(*b))
                    .collect();
            }
            frontier = best_of(next, settings.beam, heuristic.rankings());
        }
        match found {
            Some((_, g)) => {
                self.record_goal(g);
                true
            }
            None => false,
        }
    }

    /// The longest pushes of the fans from every pose of `frontier`: the
    /// pose, pusher, unit direction and length. Without a heuristic the
    /// fans aim at the goal.
    fn fans(
        &mut self,
        frontier: &[Kept],
        heuristic: Option<&Heuristic>,
        settings: LongPushSettings,
        pushers: &mut Vec<(f64, usize)>,
        same: bool,
        rng: &mut dyn RngCore,
    ) -> Vec<(Kept, usize, Twist, f64)> {
        let space = &self.planner.space;
        let reach = reach(space);
        let mut raw = Vec::new();
        for k in frontier {
            let node = self.map.tree.node(k.node);
            let (q, parent_pusher) = (node.q, node.pusher);
            let aim = match heuristic {
                Some(h) => h.aim(q),
                None => q.twist_to(space.goal.aim(q)),
            };
            match (same, parent_pusher) {
                (true, Some(j)) => {
                    pushers.clear();
                    pushers.push((0.0, j));
                }
                (true, None) => continue,
                // A switch is a transfer the grasp alone must carry (box
                // cones: at the box's worst corner).
                (false, Some(_)) if !space.carry_ok(q) => continue,
                (false, _) => self.fan_pushers(q, parent_pusher, aim, pushers),
            }
            for &(_, j) in pushers.iter() {
                if self.map.fans >= settings.max_fans || self.watch.stop() {
                    break;
                }
                self.map.fans += 1;
                for d in fan(
                    space,
                    q,
                    j,
                    aim,
                    settings.random_directions,
                    settings.translations,
                    rng,
                ) {
                    let s = longest(space, q, d, j, reach, false);
                    if s >= 1e-6 * reach {
                        raw.push((*k, j, d, s));
                    }
                }
            }
        }
        raw
    }

    /// The pushers to fan out from `q` (not the one that led there): all of
    /// them, or the [`FAN_PUSHERS`] whose cones come nearest `aim`.
    pub(super) fn fan_pushers(
        &self,
        q: Pose,
        parent: Option<usize>,
        aim: Twist,
        out: &mut Vec<(f64, usize)>,
    ) {
        let space = &self.planner.space;
        out.clear();
        let many = space.usable.len() > FAN_PUSHERS + 1;
        for &j in &space.usable {
            if Some(j) == parent {
                continue;
            }
            let d = if many {
                let cone = space.validator.cone(space.pusher(j), q);
                cone.project(aim, &space.metric).distance
            } else {
                0.0
            };
            out.push((d, j));
        }
        if many {
            out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            out.truncate(FAN_PUSHERS);
        }
    }
}
