//! The in-memory plan: pushes with pusher indices and poses in radians, and
//! the rules every part of the project prices and counts them by.
//!
//! The plan file (`plan.json`, [`crate::io::PlanFile`]) names pushers and
//! writes angles in degrees; [`crate::io::PlanFile::resolve`] converts it to
//! a [`Plan`] once, and every algorithm (verify, sweep, execute, render)
//! works on the [`Plan`].

use crate::dynamics::PhysicalParameters;
use crate::se2::{unwrap_near, Pose, Twist};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Cost of an edge that keeps the parent's pusher (docs/design.md, "The
/// planner"; the paper's §V).
pub const SAME_PUSHER_COST: f64 = 0.1;
/// Cost of an edge that changes pusher (or is the first).
pub const SWITCH_COST: f64 = 1.0;

/// The cost of a push with `pusher` after a push with `parent_pusher`
/// (`None` before the first push).
#[inline]
pub fn edge_cost(parent_pusher: Option<usize>, pusher: usize) -> f64 {
    if parent_pusher == Some(pusher) {
        SAME_PUSHER_COST
    } else {
        SWITCH_COST
    }
}

/// Cost of a sequence of pushes: [`SWITCH_COST`] for the first and for every
/// change of pusher, [`SAME_PUSHER_COST`] for every push that keeps it.
pub fn plan_cost(pushers: impl IntoIterator<Item = usize>) -> f64 {
    let mut cost = 0.0;
    let mut prev = None;
    for j in pushers {
        cost += edge_cost(prev, j);
        prev = Some(j);
    }
    cost
}

/// Number of changes between consecutive pushes (each costs the robot a
/// lift, a turn and a descent).
pub fn pusher_switches(pushers: impl IntoIterator<Item = usize>) -> usize {
    let mut n = 0;
    let mut prev = None;
    for j in pushers {
        if prev.is_some_and(|p| p != j) {
            n += 1;
        }
        prev = Some(j);
    }
    n
}

/// How each push of a plan is justified, and so how it is checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Propagation {
    /// Robust motion cones (this paper): every push lies in a
    /// gravity-balanced pusher's cone and holds for any mass, grasp force
    /// and finger friction.
    #[default]
    RobustCones,
    /// The prior planners' propagation (stable prehensile pushing,
    /// Chavan-Dafle & Rodriguez, ICRA 2018): the gripper stays upright and
    /// each push passes eq. (7) for the mass, grasp force and finger
    /// friction the plan assumes.
    SampledDynamics,
    /// Box cones: every pusher, balanced or not, in the gravity-balancing
    /// orientation, each push passing eq. (7) at every parameter of the
    /// task's `[uncertainty]` box (decided at the box's corners,
    /// [`crate::dynamics::ParameterBox::corners`]).
    BoxCones,
}

impl Propagation {
    /// The name used in files and flags.
    pub fn as_str(&self) -> &'static str {
        match self {
            Propagation::RobustCones => "robust-cones",
            Propagation::SampledDynamics => "sampled-dynamics",
            Propagation::BoxCones => "box-cones",
        }
    }
}

impl fmt::Display for Propagation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One push of a plan: a constant body twist with one pusher.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanStep {
    /// Index of the pusher in the task.
    pub pusher: usize,
    /// Configuration before the push.
    pub from: Pose,
    /// Configuration after it, `from · exp(twist)`.
    pub to: Pose,
    /// The body twist `log(from⁻¹ · to)`.
    pub twist: Twist,
}

impl PlanStep {
    /// The configuration at fraction `s ∈ [0, 1]` of the push:
    /// `from · exp(s · twist)`.
    #[inline]
    pub fn at(&self, s: f64) -> Pose {
        self.from.step(self.twist.scale(s))
    }
}

/// Writes each push's angles on from the push before: `from` at the angle
/// the push before ends at, `to` at `from`'s angle plus the twist's turn
/// (`from · exp(twist)` to the letter). A plan may write either `2πk` off
/// (the same configurations: `verify` compares poses, not angle
/// representations; a push onto the goal pose takes the goal's angle as
/// written), and a whole turn read into it turns a gripper a whole turn in
/// one waypoint (`execute`). The first `from` is kept.
pub fn continuous_angles(steps: &mut [PlanStep]) {
    let mut end: Option<f64> = None;
    for st in steps {
        if let Some(e) = end {
            let shift = unwrap_near(st.from.theta, e) - st.from.theta;
            st.from.theta += shift;
            st.to.theta += shift;
        }
        st.to.theta = unwrap_near(st.to.theta, st.from.theta + st.twist.omega);
        end = Some(st.to.theta);
    }
}

/// A run of consecutive pushes with one pusher.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Segment {
    /// The pusher's index.
    pub pusher: usize,
    /// The first step, from 0.
    pub first: usize,
    /// The last step (inclusive).
    pub last: usize,
}

/// A regrasp plan in memory.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Whether it reaches the goal (else it leads to the pose reached
    /// nearest it).
    pub solved: bool,
    /// The pushes.
    pub steps: Vec<PlanStep>,
    /// How it was made, and so what makes each push valid: the robust
    /// cones, eq. (7) with the mass, grasp force and finger friction it
    /// assumes (sampled dynamics), or eq. (7) over a box of them (box
    /// cones). One value, so a plan cannot claim a propagation without
    /// what that propagation needs.
    pub model: super::PushModel,
}

impl Plan {
    /// Its propagation.
    pub fn propagation(&self) -> Propagation {
        self.model.propagation()
    }

    /// The parameters a sampled-dynamics plan assumes.
    pub fn parameters(&self) -> Option<PhysicalParameters> {
        self.model.parameters()
    }

    /// The box a box-cones plan holds over.
    pub fn uncertainty(&self) -> Option<crate::dynamics::ParameterBox> {
        self.model.uncertainty()
    }

    /// The pushers of the steps, in order.
    pub fn pushers(&self) -> impl Iterator<Item = usize> + '_ {
        self.steps.iter().map(|s| s.pusher)
    }

    /// Its cost ([`plan_cost`]).
    pub fn cost(&self) -> f64 {
        plan_cost(self.pushers())
    }

    /// Its pusher switches ([`pusher_switches`]).
    pub fn pusher_switches(&self) -> usize {
        pusher_switches(self.pushers())
    }

    /// Pushes grouped by pusher, in order.
    pub fn segments(&self) -> Vec<Segment> {
        let mut out: Vec<Segment> = Vec::new();
        for (i, s) in self.steps.iter().enumerate() {
            match out.last_mut() {
                Some(last) if last.pusher == s.pusher => last.last = i,
                _ => out.push(Segment {
                    pusher: s.pusher,
                    first: i,
                    last: i,
                }),
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cost_counts_the_first_push_and_every_change_as_a_switch() {
        assert_eq!(plan_cost([]), 0.0);
        assert_eq!(plan_cost([2]), 1.0);
        assert!((plan_cost([0, 0, 1, 1, 1]) - 2.3).abs() < 1e-12);
        assert_eq!(pusher_switches([0, 0, 1, 1, 0]), 2);
        assert_eq!(pusher_switches([]), 0);
    }

    #[test]
    fn continuous_angles_takes_out_whole_turns_and_nothing_else() {
        let turn = std::f64::consts::TAU;
        let twist = Twist::new(1.0, 0.5, -0.3);
        let a = Pose::new(0.0, 0.0, 3.0);
        let b = a.step(twist);
        let c = b.step(twist);
        let written = |k1: f64, k2: f64| {
            vec![
                PlanStep {
                    pusher: 0,
                    from: a,
                    to: Pose::new(b.x, b.z, b.theta + k1 * turn),
                    twist,
                },
                PlanStep {
                    pusher: 0,
                    from: Pose::new(b.x, b.z, b.theta + k2 * turn),
                    to: Pose::new(c.x, c.z, c.theta - turn),
                    twist,
                },
            ]
        };
        let mut steps = written(1.0, -2.0);
        continuous_angles(&mut steps);
        assert_eq!(steps[0].from, a);
        assert!((steps[0].to.theta - (3.0 - 0.3)).abs() < 1e-12);
        assert_eq!(steps[1].from.theta, steps[0].to.theta);
        assert!((steps[1].to.theta - (3.0 - 0.6)).abs() < 1e-12);
        // Positions untouched, and angles already continuous kept to the bit.
        assert_eq!((steps[1].to.x, steps[1].to.z), (c.x, c.z));
        let mut plain = written(0.0, 0.0);
        plain[1].to = c;
        let before = plain.clone();
        continuous_angles(&mut plain);
        assert_eq!(plain, before);
    }

    #[test]
    fn segments_group_consecutive_pushes() {
        let step = |pusher| PlanStep {
            pusher,
            from: Pose::IDENTITY,
            to: Pose::IDENTITY,
            twist: Twist::ZERO,
        };
        let plan = Plan {
            solved: true,
            steps: vec![step(1), step(1), step(0), step(1)],
            model: crate::model::PushModel::RobustCone,
        };
        let s: Vec<(usize, usize, usize)> = plan
            .segments()
            .iter()
            .map(|s| (s.pusher, s.first, s.last))
            .collect();
        assert_eq!(s, vec![(1, 0, 1), (0, 2, 2), (1, 3, 3)]);
        assert_eq!(plan.pusher_switches(), 2);
    }
}
