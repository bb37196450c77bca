//! Independent verification of a plan file against its task (DESIGN §6):
//! every step's twist inside its pusher's robust motion cone and the pad on
//! the object all along the step (both ends included), consecutive steps
//! joined, the first at the start, the last within tolerance of the goal,
//! and the recorded cost and switch count right. A sampled-dynamics plan is
//! checked against eq. (7) with the parameters it records and the gripper
//! upright, instead of the robust cones.

use super::PlanFile;
use crate::dynamics::PhysicalParameters;
use crate::planner::{
    plan_cost, pusher_switches, GravityOrientation, MotionValidator, Propagation,
};
use crate::se2::wrap_angle;
use crate::task::Task;

/// Every fault found; the plan is valid when there is none.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VerifyReport {
    /// One sentence per fault, naming the step.
    pub faults: Vec<String>,
}

impl VerifyReport {
    /// Whether every invariant holds.
    pub fn ok(&self) -> bool {
        self.faults.is_empty()
    }
}

/// Joins: mm and degrees.
const JOIN_TOLERANCE: f64 = 1e-9;
/// Twist against `log(from⁻¹ to)`.
const TWIST_TOLERANCE: f64 = 1e-7;

/// Checks `plan` against `task`.
pub fn verify(task: &Task, plan: &PlanFile) -> VerifyReport {
    let mut faults = Vec::new();
    let validator = MotionValidator::new(task);
    if plan.task != task.name {
        faults.push(format!(
            "the plan is for task \"{}\", not \"{}\"",
            plan.task, task.name
        ));
    }
    if !plan.solved {
        faults.push(format!(
            "the plan is not solved ({})",
            plan.status.as_deref().unwrap_or("no status given")
        ));
    }
    let sampled = plan.propagation() == Propagation::SampledDynamics;
    let params: Option<PhysicalParameters> = plan.parameters.map(Into::into);
    if sampled && params.is_none() {
        faults.push("the plan is a sampled-dynamics plan but records no parameters".to_string());
    }
    let mut indices = Vec::with_capacity(plan.steps.len());
    for (i, st) in plan.steps.iter().enumerate() {
        let n = i + 1;
        let nums = st.from.iter().chain(&st.to).chain(&st.twist);
        if !nums.into_iter().all(|x| x.is_finite()) {
            faults.push(format!("step {n}: a number is not finite"));
            continue;
        }
        let Some(j) = task.pushers.iter().position(|p| p.name() == st.pusher) else {
            faults.push(format!(
                "step {n}: the task has no pusher \"{}\"",
                st.pusher
            ));
            continue;
        };
        indices.push(j);
        if !sampled && !task.balance(j).balanced {
            faults.push(format!(
                "step {n}: pusher \"{}\" is not gravity-balanced, so it cannot be used robustly",
                st.pusher
            ));
        }
        let from = st.from_pose();
        let to = st.to_pose();
        let twist = st.twist();
        let expect = from.twist_to(to);
        let d = [
            twist.vx - expect.vx,
            twist.vz - expect.vz,
            twist.omega - expect.omega,
        ];
        let scale = 1.0 + twist.vx.abs() + twist.vz.abs() + twist.omega.abs();
        if d.iter().any(|x| x.abs() > TWIST_TOLERANCE * scale) {
            faults.push(format!(
                "step {n}: twist {:?} is not log(from⁻¹ · to) = {:?}",
                st.twist,
                expect.to_array()
            ));
        }
        let checked = match (sampled, params) {
            (false, _) => validator.check_motion(from, twist, &task.pushers[j]),
            (true, Some(prm)) => validator
                .check_stable_push(
                    from,
                    twist,
                    &task.pushers[j],
                    prm,
                    GravityOrientation::Upright,
                )
                .and_then(|()| validator.check_pad(from, twist)),
            (true, None) => validator.check_pad(from, twist),
        };
        if let Err(e) = checked {
            faults.push(format!("step {n} (pusher \"{}\"): {e}", st.pusher));
        }
        if i == 0 {
            if !joined(st.from, task.start.to_mm_deg()) {
                faults.push(format!(
                    "step 1 starts at {:?}, not at the task's start {:?}",
                    st.from,
                    task.start.to_mm_deg()
                ));
            }
        } else if !joined(plan.steps[i - 1].to, st.from) {
            faults.push(format!(
                "step {n} starts at {:?} but step {i} ends at {:?}: the chain is broken",
                st.from,
                plan.steps[i - 1].to
            ));
        }
    }
    let end = plan.steps.last().map(|s| s.to_pose()).unwrap_or(task.start);
    if plan.solved {
        let g = task.goal;
        let dp = ((end.x - g.x).powi(2) + (end.z - g.z).powi(2)).sqrt();
        let dt = wrap_angle(end.theta - g.theta).abs();
        if !(dp <= task.position_tolerance && dt <= task.angle_tolerance) {
            faults.push(format!(
                "the plan ends {dp:.4} mm and {:.4}° from the goal (tolerance {} mm, {}°)",
                dt.to_degrees(),
                task.position_tolerance,
                task.angle_tolerance.to_degrees()
            ));
        }
    }
    if indices.len() == plan.steps.len() {
        let switches = pusher_switches(indices.iter().copied());
        if switches != plan.pusher_switches {
            faults.push(format!(
                "pusher_switches is {}, but the steps change pusher {switches} times",
                plan.pusher_switches
            ));
        }
        let cost = plan_cost(indices.iter().copied());
        if (cost - plan.cost).abs() > 1e-6 {
            faults.push(format!(
                "cost is {}, but the steps cost {cost:.3}",
                plan.cost
            ));
        }
    }
    VerifyReport { faults }
}

fn joined(a: [f64; 3], b: [f64; 3]) -> bool {
    (a[0] - b[0]).abs() <= JOIN_TOLERANCE
        && (a[1] - b[1]).abs() <= JOIN_TOLERANCE
        && wrap_angle((a[2] - b[2]).to_radians()).abs() <= JOIN_TOLERANCE.to_radians()
}
