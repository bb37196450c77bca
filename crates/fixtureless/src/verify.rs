//! Independent verification of a plan against its task (docs/design.md
//! §6): every step's twist inside its pusher's robust motion cone and the
//! pad on the object all along the step (both ends included), consecutive
//! steps joined, the first at the start, the last within tolerance of the
//! goal. A sampled-dynamics plan is checked against eq. (7) with the
//! parameters it records and the gripper upright, instead of the robust
//! cones. The plan file's own fields (names, recorded cost and switch
//! count) are checked by [`crate::io::PlanFile::verify`], which shares the
//! step checks here.

use crate::model::{MotionValidator, Plan, PlanStep, Propagation, PushModel, Task};
use crate::se2::Pose;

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
pub const JOIN_TOLERANCE: f64 = 1e-9;
/// Twist against `log(from⁻¹ to)`.
const TWIST_TOLERANCE: f64 = 1e-7;

/// The checks of one step, for in-memory plans and plan files alike.
#[derive(Debug, Clone)]
pub struct StepChecker<'t> {
    task: &'t Task,
    validator: MotionValidator,
    sampled: bool,
    model: Option<PushModel>,
}

impl<'t> StepChecker<'t> {
    /// The checker of a plan with `propagation`, `parameters` (sampled
    /// dynamics) and `uncertainty` (box cones).
    pub fn new(
        task: &'t Task,
        propagation: Propagation,
        parameters: Option<crate::dynamics::PhysicalParameters>,
        uncertainty: Option<crate::dynamics::ParameterBox>,
    ) -> Self {
        StepChecker {
            task,
            validator: MotionValidator::new(task),
            // Only robust plans need balanced pushers.
            sampled: propagation != Propagation::RobustCones,
            model: PushModel::of(propagation, parameters, uncertainty),
        }
    }

    /// The checker of a plan made under `model`.
    pub fn of(task: &'t Task, model: PushModel) -> Self {
        Self::new(
            task,
            model.propagation(),
            model.parameters(),
            model.uncertainty(),
        )
    }

    /// A box plan's transfer into step `n`, whose pusher follows
    /// `previous` (`None` for the first: the approach): the grasp alone must
    /// carry the object where it starts, at the box's worst
    /// ([`crate::model::box_carry_margin`]). Other plans know no box.
    pub fn check_transfer(
        &self,
        n: usize,
        st: &PlanStep,
        previous: Option<usize>,
        faults: &mut Vec<String>,
    ) {
        let Some(PushModel::BoxCones(b)) = self.model else {
            return;
        };
        if previous == Some(st.pusher) {
            return;
        }
        let m = crate::model::box_carry_margin(self.task, &b, st.from);
        if m < 0.0 {
            let what = match previous {
                None => "the approach".to_string(),
                Some(p) => format!(
                    "the transfer from \"{}\" to \"{}\"",
                    self.task.pushers[p].name(),
                    self.task.pushers[st.pusher].name()
                ),
            };
            faults.push(format!(
                "step {n}: {what} starts where the grasp alone cannot carry the object at the box's heaviest, weakest corner (carrying margin {m:.3})"
            ));
        }
    }

    /// The mechanics of step `n` (from 1): its pusher usable, its twist
    /// `log(from⁻¹ · to)`, the push valid and the pad on the object all
    /// along it.
    pub fn check(&self, n: usize, st: &PlanStep, faults: &mut Vec<String>) {
        let j = st.pusher;
        let name = self.task.pushers[j].name();
        if let Some(why) = crate::model::not_provided(self.task, j) {
            faults.push(format!(
                "step {n}: pusher \"{name}\" cannot rest on the feature: {why}"
            ));
        }
        if !self.sampled && !self.task.balance(j).balanced {
            faults.push(format!(
                "step {n}: pusher \"{name}\" is not gravity-balanced, so it cannot be used robustly"
            ));
        } else if !self.sampled && !self.task.tolerates_orientation_error(j) {
            faults.push(format!(
                "step {n}: pusher \"{name}\" balances gravity only within {:.3}° of its planned direction, less than the task's orientation error of {:.3}°",
                self.task.orientation_tolerance(j).unwrap_or(0.0).to_degrees(),
                self.task.orientation_error.to_degrees()
            ));
        }
        let twist = st.twist;
        let expect = st.from.twist_to(st.to);
        let d = [
            twist.vx - expect.vx,
            twist.vz - expect.vz,
            twist.omega - expect.omega,
        ];
        let scale = 1.0 + twist.vx.abs() + twist.vz.abs() + twist.omega.abs();
        if d.iter().any(|x| x.abs() > TWIST_TOLERANCE * scale) || !scale.is_finite() {
            faults.push(format!(
                "step {n}: twist {:?} is not log(from⁻¹ · to) = {:?}",
                twist.to_array(),
                expect.to_array()
            ));
            // The motion checks would test another motion than the step's.
            return;
        }
        let pusher = &self.task.pushers[j];
        let checked = match self.model {
            Some(model) => self
                .validator
                .check_push_and_pad(st.from, twist, pusher, model),
            None => self.validator.check_pad(st.from, twist),
        };
        if let Err(e) = checked {
            // Over a hole: say which, and by how much.
            let why = match e {
                crate::model::MotionFault::PadOff { s, .. } => {
                    self.task.pad_over_hole(st.from.step(twist.scale(s)), s)
                }
                _ => None,
            };
            faults.push(format!(
                "step {n} (pusher \"{name}\"): {}",
                why.unwrap_or_else(|| e.to_string())
            ));
        }
    }
}

impl StepChecker<'_> {
    /// Whether step `st`'s push holds with its pusher held to the cone
    /// margin `m` ([`crate::contact::Pusher::with_margin`]) under the
    /// checker's push model (always, for a model that checks no cone).
    pub fn keeps_margin(&self, st: &PlanStep, m: f64) -> bool {
        let Some(model) = self.model else {
            return true;
        };
        let pusher = self.task.pushers[st.pusher].with_margin(m);
        self.validator
            .check_push(st.from, st.twist, &pusher, model)
            .is_ok()
    }

    /// The largest cone margin (to `1e-4`, at most `0.5`) step `st`'s push
    /// keeps; `None` when it does not hold even without one.
    pub fn kept_margin(&self, st: &PlanStep) -> Option<f64> {
        self.model?;
        self.task.pushers[st.pusher].kept_margin(0.5, |p| {
            let model = self.model.expect("checked above");
            self.validator
                .check_push(st.from, st.twist, p, model)
                .is_ok()
        })
    }
}

/// The smallest cone margin any push of `plan` keeps (docs/design.md §4,
/// "margin"): the largest `m` for which every push holds with its pusher
/// held to `m`, to `1e-4`. `None` for a plan without pushes or one with a
/// push that does not hold at all (`verify` says which).
pub fn kept_margin(task: &Task, plan: &Plan) -> Option<f64> {
    let checker = StepChecker::of(task, plan.model);
    plan.steps
        .iter()
        .map(|st| checker.kept_margin(st))
        .try_fold(f64::INFINITY, |acc, m| m.map(|m| acc.min(m)))
        .filter(|m| m.is_finite())
}

/// The fault of a plan that ends at `end`, if it misses the task's goal.
pub fn goal_fault(task: &Task, end: Pose) -> Option<String> {
    let goal = task.goal_region();
    let (dp, dt) = goal.offset(end);
    let what = if goal.bounds.is_some() {
        "the goal region"
    } else {
        "the goal"
    };
    (!goal.reached(end)).then(|| {
        format!(
            "the plan ends {dp:.4} mm and {:.4}° from {what} (tolerance {} mm, {}°)",
            dt.to_degrees(),
            task.position_tolerance,
            task.angle_tolerance.to_degrees()
        )
    })
}

/// The faults of a box-cones plan's box: missing, or not covering the
/// task's `[uncertainty]` box (a plan that holds over a larger box holds
/// over the task's).
pub fn uncertainty_faults(
    task: &Task,
    propagation: Propagation,
    b: Option<crate::dynamics::ParameterBox>,
) -> Vec<String> {
    if propagation != Propagation::BoxCones {
        return Vec::new();
    }
    let Some(b) = b else {
        return vec!["the plan is a box-cones plan but records no uncertainty box".to_string()];
    };
    if let Some(why) = b.domain_fault() {
        return vec![format!("the plan's uncertainty box is not valid: {why}")];
    }
    match task.uncertainty.parameter_box() {
        Err(field) => vec![format!(
            "the plan holds over a box of parameters, but the task gives no {field}"
        )],
        Ok(t) if !b.contains(&t) => vec![format!(
            "the plan holds over mass {:?} kg, grasp force {:?} N, finger friction {:?}, which does not cover the task's box (mass {:?} kg, grasp force {:?} N, finger friction {:?})",
            b.mass, b.grasp_force, b.finger_friction, t.mass, t.grasp_force, t.finger_friction
        )],
        Ok(_) => Vec::new(),
    }
}

/// The fault of a plan that records no parameters though it needs them.
pub fn parameters_fault(plan_propagation: Propagation, has_parameters: bool) -> Option<String> {
    (plan_propagation == Propagation::SampledDynamics && !has_parameters)
        .then(|| "the plan is a sampled-dynamics plan but records no parameters".to_string())
}

/// The faults of a sampled-dynamics plan's parameters: outside the domain
/// of `crate::limits`, or not the task's own (the plan was planned for the
/// task's mass, grasp force and finger friction; other values are another
/// plan's).
pub fn parameters_mismatch(task: &Task, p: crate::dynamics::PhysicalParameters) -> Vec<String> {
    let mut faults = Vec::new();
    let (m, n, mu) = (p.mass, p.grasp_force, p.finger_friction);
    if let Some(why) = p.domain_fault() {
        faults.push(format!(
            "the plan's parameters (mass {m} kg, grasp force {n} N, finger friction {mu}) are not valid: {why}"
        ));
        return faults;
    }
    match task.physical_parameters() {
        None => faults.push(
            "the plan assumes a mass, grasp force and finger friction, but the task does not give all three"
                .to_string(),
        ),
        Some(t) => {
            let same = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
            if !(same(m, t.mass) && same(n, t.grasp_force) && same(mu, t.finger_friction)) {
                faults.push(format!(
                    "the plan assumes mass {m} kg, grasp force {n} N, finger friction {mu}, but the task gives {} kg, {} N, {}",
                    t.mass, t.grasp_force, t.finger_friction
                ));
            }
        }
    }
    faults
}

/// Whether two configurations join (mm, and degrees wrapped).
pub fn joined(a: [f64; 3], b: [f64; 3]) -> bool {
    (a[0] - b[0]).abs() <= JOIN_TOLERANCE
        && (a[1] - b[1]).abs() <= JOIN_TOLERANCE
        && crate::se2::wrap_angle((a[2] - b[2]).to_radians()).abs() <= JOIN_TOLERANCE.to_radians()
}

/// Checks an in-memory `plan` against `task`: solved, and
/// [`mechanics`].
pub fn verify(task: &Task, plan: &Plan) -> VerifyReport {
    let mut faults = Vec::new();
    if !plan.solved {
        faults.push("the plan is not solved".to_string());
    }
    mechanics(task, plan, &mut faults);
    VerifyReport { faults }
}

/// Every check of a plan but whether it is solved, for in-memory plans and
/// plan files alike ([`crate::io::PlanFile::verify`] adds the file's own
/// fields): the parameters or box it assumes against the task's, every
/// step's mechanics and transfer ([`StepChecker`]), the chain from the
/// task's start, and, for a solved plan, the goal.
pub fn mechanics(task: &Task, plan: &Plan, faults: &mut Vec<String>) {
    if let Some(p) = plan.parameters() {
        faults.extend(parameters_mismatch(task, p));
    }
    faults.extend(uncertainty_faults(
        task,
        plan.propagation(),
        plan.uncertainty(),
    ));
    let checker = StepChecker::of(task, plan.model);
    for (i, st) in plan.steps.iter().enumerate() {
        let n = i + 1;
        checker.check(n, st, faults);
        checker.check_transfer(
            n,
            st,
            i.checked_sub(1).map(|k| plan.steps[k].pusher),
            faults,
        );
        let from = st.from.to_mm_deg();
        if i == 0 {
            let start = task.start.to_mm_deg();
            if !joined(start, from) {
                faults.push(format!(
                    "step 1 starts at {from:?}, not at the task's start {start:?}"
                ));
            }
        } else {
            let end = plan.steps[i - 1].to.to_mm_deg();
            if !joined(end, from) {
                faults.push(format!(
                    "step {n} starts at {from:?} but step {i} ends at {end:?}: the chain is broken"
                ));
            }
        }
    }
    if plan.solved {
        let end = plan.steps.last().map(|s| s.to).unwrap_or(task.start);
        faults.extend(goal_fault(task, end));
    }
}

/// A plan that passed every check against the task it borrows
/// ([`verified`], [`crate::io::PlanFile::verified`]): what
/// [`crate::execute::execute`], [`crate::sweep`] and the pictures take, so
/// none of them checks it again and none runs a plan `verify` rejects.
#[derive(Debug, Clone)]
pub struct VerifiedPlan<'t> {
    task: &'t Task,
    plan: Plan,
}

impl<'t> VerifiedPlan<'t> {
    /// A plan the caller has just verified against `task`.
    pub(crate) fn checked(task: &'t Task, plan: Plan) -> Self {
        VerifiedPlan { task, plan }
    }

    /// The task it was verified against.
    pub fn task(&self) -> &'t Task {
        self.task
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The plan, given back.
    pub fn into_plan(self) -> Plan {
        self.plan
    }
}

/// `plan`, verified against `task` ([`verify`]); the report of its faults
/// when it fails.
pub fn verified(task: &Task, plan: Plan) -> Result<VerifiedPlan<'_>, VerifyReport> {
    let report = verify(task, &plan);
    if report.ok() {
        Ok(VerifiedPlan::checked(task, plan))
    } else {
        Err(report)
    }
}
