//! One switch, when one is all a task needs: two straight pushes meeting in
//! the middle.
//!
//! The poses one push of pusher `a` reaches from the start form a
//! three-dimensional set (the motion cone `V_a(q_start)` is a 3-D cone of
//! twists), and so do the poses from which one push of `b` reaches the goal;
//! a one-switch plan is a pose in both. The fans of the long-push search
//! sample the first set at a handful of directions and two lengths, which
//! misses a small intersection. Here the first push is parametrised by the
//! cone's generators, `v₁ = Σ λ_i ĝ_i` with `λ ≥ 0` (every such twist is in
//! `V_a(q_start)`), and the middle pose `q_m = q_start · exp(v₁)` is scored
//! by the robust-cone margin of the second push `log(q_m⁻¹ q_goal)` in
//! `V_b(q_m)` (and of `v₁`, so both pushes start strictly inside): seeded
//! random `λ`, then a shrinking random local search. A positive score is
//! necessary for both pushes to hold; the exact validator decides.

use super::super::space::{pad_can_reach, Space};
use super::SegmentSearch;
use crate::model::edge_cost;
use crate::model::PushModel;
use crate::se2::{Pose, Twist};
use rand::{Rng, RngCore};

/// Random first pushes per pusher pair.
const SAMPLES: usize = 24;
/// Local-search steps from the best of them.
const REFINE: usize = 64;
/// Candidates (of positive score) handed to the exact validator per pair.
const EXACT_TRIES: usize = 4;

/// A one-switch plan: (pusher, twist) of each push.
pub(super) type TwoPushes = [(usize, Twist); 2];

/// A first push: a direction `Σ w_i ĝ_i` (weights on the simplex; the
/// generators of a wide cone nearly cancel, so the direction is normalised)
/// and a length in the metric.
#[derive(Debug, Clone)]
struct First {
    weights: Vec<f64>,
    length: f64,
}

/// The score of the first push `first` of pusher `a`, then `b` to the
/// goal, and the two twists.
fn score(space: &Space, gens: &[Twist], first: &First, a: usize, b: usize) -> (f64, Twist, Twist) {
    let metric = &space.metric;
    let mut sum = [0.0; 3];
    for (g, &l) in gens.iter().zip(&first.weights) {
        let g = g.to_array();
        for k in 0..3 {
            sum[k] += l * g[k];
        }
    }
    let direction = Twist::from_array(sum);
    let norm = metric.twist_norm(direction);
    if norm < 1e-12 {
        return (f64::NEG_INFINITY, direction, direction);
    }
    let v1 = direction.scale(first.length / norm);
    score_twist(space, v1, a, b)
}

/// The score of the first push `v1` of pusher `a`, then `b` to the goal.
fn score_twist(space: &Space, v1: Twist, a: usize, b: usize) -> (f64, Twist, Twist) {
    let start = space.task.start;
    let metric = &space.metric;
    let q_m = start.step(v1);
    let w2 = q_m.twist_to(space.goal.pose);
    let (n1, n2) = (metric.twist_norm(v1), metric.twist_norm(w2));
    if n1 < 1e-12 || n2 < 1e-12 || !space.validator.state_valid(q_m) {
        return (f64::NEG_INFINITY, v1, w2);
    }
    // Each push's margin at its start, middle and end (the cone moves
    // with the pad; the exact validator checks all along).
    let margin = |from: Pose, v: Twist, n: f64, j: usize| {
        let unit = v.scale(1.0 / n);
        [0.0, 0.5, 1.0]
            .iter()
            .map(|&f| {
                space
                    .validator
                    .cone(space.pusher(j), from.step(v.scale(f)))
                    .margin(unit)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let m1 = margin(start, v1, n1, a);
    let m2 = margin(q_m, w2, n2, b);
    (m1.min(m2), v1, w2)
}

/// A one-switch plan by `a` then `b`, checked by the exact validator, or
/// `None` when the search finds none.
fn pair(space: &Space, a: usize, b: usize, rng: &mut dyn RngCore) -> Option<TwoPushes> {
    let start = space.task.start;
    let metric = &space.metric;
    let gens: Vec<Twist> = space
        .validator
        .cone(space.pusher(a), start)
        .generators()
        .iter()
        .map(|g| Twist::from_array(*g))
        .filter_map(|g| {
            let n = metric.twist_norm(g);
            (n > 1e-12).then(|| g.scale(1.0 / n))
        })
        .collect();
    if gens.is_empty() {
        return None;
    }
    let reach = metric.distance(start, space.goal.pose).max(1e-9);
    let simplex = |raw: Vec<f64>| -> Vec<f64> {
        let total: f64 = raw.iter().sum::<f64>().max(1e-12);
        raw.iter().map(|r| r / total).collect()
    };
    let random = |rng: &mut dyn RngCore| First {
        weights: simplex(
            gens.iter()
                .map(|_| -(1.0 - rng.gen::<f64>()).ln())
                .collect(),
        ),
        length: reach * rng.gen_range(0.05..1.5),
    };
    // The best few samples, refined in turn.
    let mut samples: Vec<(f64, First)> = (0..SAMPLES)
        .map(|_| {
            let f = random(rng);
            (score(space, &gens, &f, a, b).0, f)
        })
        .collect();
    samples.sort_by(|x, y| y.0.total_cmp(&x.0));
    for (mut best, mut first) in samples.into_iter().take(EXACT_TRIES) {
        if !best.is_finite() {
            break;
        }
        // A (1+1) evolution strategy: the step grows on success and
        // shrinks on failure (Rechenberg's one-fifth rule).
        let mut spread: f64 = 0.3;
        for _ in 0..REFINE {
            // Scale each weight, and nudge it (a zero weight can grow).
            let weights = first
                .weights
                .iter()
                .map(|&w| {
                    let scaled = w * (spread * rng.gen_range(-1.0..1.0)).exp();
                    (scaled + 0.2 * spread * rng.gen_range(-1.0..1.0)).max(0.0)
                })
                .collect();
            let trial = First {
                weights: simplex(weights),
                length: first.length * (spread * rng.gen_range(-1.0..1.0)).exp(),
            };
            let s = score(space, &gens, &trial, a, b).0;
            if s > best {
                (best, first) = (s, trial);
                spread = (spread * 1.5).min(1.0);
            } else {
                spread *= 0.9;
                if spread < 0.01 {
                    break;
                }
            }
        }
        if best <= 0.0 {
            continue;
        }
        let (_, v1, w2) = score(space, &gens, &first, a, b);
        let validator = &space.validator;
        let q_m = start.step(v1);
        let holds = |from: Pose, w: Twist, j: usize| {
            validator
                .check_push_and_pad(from, w, space.pusher(j), space.model)
                .is_ok()
        };
        if holds(start, v1, a) && holds(q_m, w2, b) {
            return Some([(a, v1), (b, w2)]);
        }
    }
    None
}

/// A one-switch plan over the ordered `pairs` of pushers, tried in order;
/// robust cones only (the score is their margin).
pub(super) fn two_pushes(
    space: &Space,
    pairs: &[(usize, usize)],
    rng: &mut dyn RngCore,
) -> Option<TwoPushes> {
    if space.model != PushModel::RobustCone {
        return None;
    }
    // The pad moves inside its pusher's Coulomb cone on each push: the two
    // cones together must reach the goal's pad position.
    pairs
        .iter()
        .filter(|&&(a, b)| pad_can_reach(&space.task, &space.goal, &[a, b]))
        .find_map(|&(a, b)| pair(space, a, b, rng))
}

impl SegmentSearch<'_, '_> {
    /// A one-switch plan by [`two_pushes`], recorded as the search's best;
    /// each pusher pair tried counts as one fan of the budget.
    pub(super) fn one_switch(&mut self, rng: &mut dyn RngCore) -> bool {
        let pairs = self.first_and_last_pushers();
        self.map.fans += pairs.len() as u64;
        let space = &self.planner.space;
        let Some([(a, v1), (b, w2)]) = two_pushes(space, &pairs, rng) else {
            return false;
        };
        let q_m = space.task.start.step(v1);
        let c1 = edge_cost(None, a);
        let gd = space.metric.distance(q_m, space.goal.pose);
        let m = self.map.tree.add(0, a, q_m, v1, c1, gd);
        let c2 = c1 + edge_cost(Some(a), b);
        let g = self.map.tree.add(m, b, space.goal.pose, w2, c2, 0.0);
        self.record_goal(g);
        true
    }

    /// Ordered pairs (first, last) of different pushers for a one-switch
    /// plan: all of them, or with many pushers the [`FAN_PUSHERS`] whose
    /// cones come nearest the twist from start to goal at either end.
    fn first_and_last_pushers(&self) -> Vec<(usize, usize)> {
        let space = &self.planner.space;
        let (start, goal) = (space.task.start, space.goal.pose);
        let aim = start.twist_to(goal);
        let (mut first, mut last) = (Vec::new(), Vec::new());
        self.fan_pushers(start, None, aim, &mut first);
        self.fan_pushers(goal, None, aim, &mut last);
        let mut pairs = Vec::new();
        for &(_, a) in &first {
            for &(_, b) in &last {
                if a != b {
                    pairs.push((a, b));
                }
            }
        }
        pairs
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::{PlannerSettings, TrrtStar};
    use rand::SeedableRng;

    fn planner(toml: &str) -> TrrtStar {
        let task = crate::io::task_from_toml(toml, "test").unwrap();
        TrrtStar::new(task, PlannerSettings::default()).unwrap()
    }

    /// The trapezoid with three hand-picked pushers has a one-switch plan
    /// (top, then bottom) whose middle pose lies in a thin intersection the
    /// fans missed (they gave three switches); the search finds it, and
    /// both pushes hold under the exact validator and end at the goal.
    #[test]
    fn finds_the_trapezoids_one_switch_plan() {
        let p = planner(include_str!(
            "../../../../../examples/tasks/hard/trapezoid.toml"
        ));
        let space = &p.space;
        assert_eq!(space.min_switches, 1);
        let pairs = [(0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)];
        let mut found = 0;
        for seed in 1..=5 {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let Some([(a, v1), (b, w2)]) = two_pushes(space, &pairs, &mut rng) else {
                continue;
            };
            found += 1;
            assert_ne!(a, b);
            let start = space.task.start;
            let q_m = start.step(v1);
            for (from, w, j) in [(start, v1, a), (q_m, w2, b)] {
                let check =
                    space
                        .validator
                        .check_push_and_pad(from, w, space.pusher(j), space.model);
                assert_eq!(check, Ok(()));
            }
            assert!(space.goal.reached(q_m.step(w2)));
        }
        assert!(found >= 4, "found in {found} of 5 seeds");
    }

    /// The U-channel has no one-switch plan (its pad must go round the
    /// notch): nothing is claimed.
    #[test]
    fn claims_nothing_on_the_u_channel() {
        let p = planner(include_str!(
            "../../../../../examples/tasks/hard/u-channel.toml"
        ));
        let space = &p.space;
        let pairs: Vec<(usize, usize)> = space
            .usable
            .iter()
            .flat_map(|&a| space.usable.iter().map(move |&b| (a, b)))
            .filter(|(a, b)| a != b)
            .collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        assert_eq!(two_pushes(space, &pairs, &mut rng), None);
    }
}
