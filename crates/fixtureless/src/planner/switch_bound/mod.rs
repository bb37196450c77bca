//! A lower bound on the pusher switches of every robust plan, proven over
//! the pad's region on the object (docs/design.md §6, "a proven switch
//! bound").
//!
//! Along a robust push with pusher `j` the object's velocity at the pad
//! lies in the pusher's Coulomb cone `cone(n_j ± μ_j t_j)` (the force rows
//! of `H(p) v ∈ W`, §4), in the object's frame whatever its angle, so the
//! pad slides over the object along a path whose every step lies in
//! `C_j = −cone(n_j ± μ_j t_j)`, and so along a whole *segment* (every push
//! with one pusher between two switches, curved or not). The pad's centre
//! never leaves `F`, the object eroded by the pad's radius, and a transfer
//! does not move it over the object. So a plan of `s` switches carries the
//! pad from its start to the goal's (within the goal's slack) along `s + 1`
//! paths in `F`, each monotone in one cone: a minimum-link path problem
//! with the links constrained to cones (S. Suri, CVGIP 35, 1986, for
//! unconstrained links).
//!
//! [`segments_needed`] over-approximates, layer by layer, the set `R_k` of
//! pad positions from which `k` such paths reach the goal, on a grid of at
//! most 128 cells a side, so that every step only makes the
//! set larger and the bound stays a proof:
//!
//! - a cell is free when its centre lies within half a cell diagonal of
//!   `F` (every point of `F` is in a free cell);
//! - each cone is swept along the grid axis whose direction both its rays
//!   advance along (it exists when the cone is narrower than a right angle
//!   or lies near an axis; otherwise no bound is claimed): with `a` the
//!   coordinate along that axis and `b` across it, a path in `C_j` has
//!   `db = s · da` with the slope `s ∈ [s_lo, s_hi]`; over a band of rows
//!   one cell high a point reaching the band's far boundary at `b` started
//!   within `b − [s_lo, s_hi] · [0, 1]` (cells), so the band's reachable
//!   lateral positions are `((Y_next ∪ T) ⊕ E) ∩ F_band` with
//!   `E = [−max(s_hi, 0), −min(s_lo, 0)]`, exact intervals (not snapped to
//!   cells, so the bands' rounding does not add up), `T` the earlier
//!   layer's cells in the band and `F_band` the band's free cells;
//! - the cells meeting those intervals form layer `k`'s set; each cone
//!   keeps its own (the positions whose first segment is in it), swept from
//!   the goal's and the other cones' sets only, since two segments in one
//!   cone are one, and sweeping a cone's own cells again would add the
//!   grid's rounding layer after layer; a cone inside another is dropped,
//!   and more than 32 are merged into the hulls of 32 sectors of axis
//!   directions (supersets, so still a proof: a many-faced disc's
//!   thousands of cones would cost seconds).
//!
//! Where the cones' hull misses the goal no plan exists at all
//! ([`super::pad_can_reach`]) and only the straight bound is given. The
//! layers of [`segments_needed`] may also stop growing short of the start
//! ([`PadReach::Never`]: no plan exists either).
//!
//! The start's pad position is first reached at layer `k`: every robust
//! plan needs at least `k` segments, `k − 1` switches. It ignores where a
//! pusher can hold the object (the feature, the fingers' clearance) and the
//! cone margin, which only remove plans.

use super::space::{goal_slack, pad_can_reach, Space};
use crate::model::{GoalRegion, PushModel, Task};
use cones::PadCone;
use grid::segments_over;

/// A lower bound on the switches of any robust plan from the task's start
/// to the goal region with the `usable` pushers: the larger of two proofs,
/// [`straight_switch_bound`] and [`segments_needed`] − 1 (the same cones,
/// with the pad kept on the object along the way; module docs).
pub fn switch_lower_bound(task: &Task, goal: &GoalRegion, usable: &[usize]) -> usize {
    let straight = straight_switch_bound(task, goal, usable);
    // Where the cones' hull misses the goal no plan exists
    // ([`pad_can_reach`]): nothing to bound.
    if !pad_can_reach(task, goal, usable) {
        return straight;
    }
    let around = match segments_needed(task, goal, usable) {
        Some(PadReach::Segments(k)) => k.saturating_sub(1),
        // No plan at all: the straight bound is all there is to say.
        Some(PadReach::Never) | None => 0,
    };
    straight.max(around)
}

/// 1 when no single usable pusher's cone holds the pad's displacement from
/// its start to the goal's, else 0: along a push with pusher `j` the
/// object's velocity `u` at the pad lies in the pusher's Coulomb cone
/// `cone(n ± μ t)` (the first two rows of `H(p) v ∈ W`, docs/design.md
/// §4), all along the push, so the pad's displacement over the object,
/// `−∫u`, lies in `−cone(n ± μ t)`; a plan with one pusher only moves the
/// pad inside that cone. The goal region lets the pad end within
/// `position_tolerance + angle_tolerance · |q_goal|` of the goal's pad
/// position. Cheap: every solve starts with it.
pub fn straight_switch_bound(task: &Task, goal: &GoalRegion, usable: &[usize]) -> usize {
    let p0 = task.start.finger_center();
    let p1 = goal.pose.finger_center();
    let d = [p1[0] - p0[0], p1[1] - p0[1]];
    let slack = goal_slack(goal, goal.pose);
    let one_pusher = usable
        .iter()
        .any(|&j| super::pad_cone::coulomb_cone_near(&task.pushers[j], d, slack));
    usize::from(!one_pusher)
}

impl Space {
    /// The proven lower bound on the switches of any plan
    /// ([`switch_lower_bound`] over the task's usable pushers, the ones
    /// `verify` proves it with; 0 for the propagations that check eq. (7)),
    /// computed at first use and shared by the clones of this space: a
    /// solve asks for it only for a plan two or more switches above the
    /// straight bound `min_switches` ([`Space::seeks_deeper`]), or when it
    /// ends without one.
    pub fn switches_proven(&self) -> usize {
        *self.pad_field.bound.get_or_init(|| match self.model {
            PushModel::RobustCone => {
                let usable = self.task.usable_pushers();
                switch_lower_bound(&self.task, &self.goal, &usable).max(self.min_switches)
            }
            PushModel::StablePush(_) | PushModel::BoxCones(_) => self.min_switches,
        })
    }

    /// Whether a plan of `switches` has the proven fewest: at most the
    /// straight bound, or, for a plan two or more above it, at most the
    /// deeper one (computed only then: a plan one above the straight bound
    /// ends the search anyway under `"converged"`, and the grid costs
    /// 0.1–0.8 ms, more than such a plan's whole search on the suite).
    pub fn proves_fewest(&self, switches: usize) -> bool {
        switches <= self.min_switches
            || (self.seeks_deeper(switches) && switches <= self.switches_proven())
    }

    /// Whether the deeper bound is worth its grid for a plan of `switches`
    /// (two or more above the straight bound).
    pub fn seeks_deeper(&self, switches: usize) -> bool {
        switches > self.min_switches + 1
    }
}

/// The fewest segments (runs of pushes with one pusher: switches + 1) that
/// any robust plan needs to carry the pad from the task's start to the
/// goal region over `task`'s object with `pushers`' Coulomb cones (module
/// docs). `None` when nothing is proven this way: a cone too wide to
/// sweep, or no pusher.
pub fn segments_needed(task: &Task, goal: &GoalRegion, pushers: &[usize]) -> Option<PadReach> {
    let cones: Vec<PadCone> = pushers
        .iter()
        .map(|&j| {
            let p = &task.pushers[j];
            (p.normal(), p.tangent(), p.friction())
        })
        .collect();
    segments_over(
        &task.object.polygon,
        task.fingers.radius,
        task.start.finger_center(),
        goal.pose.finger_center(),
        goal_slack(goal, goal.pose),
        &cones,
    )
}

/// What the minimum-link layers prove ([`segments_needed`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PadReach {
    /// Every robust plan needs at least this many segments (switches + 1).
    Segments(usize),
    /// The layers stopped growing before they held the start: no robust
    /// plan exists, with any number of switches.
    Never,
}

mod cones;
mod grid;
mod sweep;
#[cfg(test)]
mod tests;
