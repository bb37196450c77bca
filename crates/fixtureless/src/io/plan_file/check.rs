//! Checking a plan file against its task: the file's own fields, then its
//! names resolved ([`PlanFile::resolve`]), then the same checks as an
//! in-memory plan's ([`crate::verify::mechanics`]). One path: `verify`,
//! and every command that acts on a plan through [`PlanFile::verified`].

use super::PlanFile;
use crate::error::Error;
use crate::model::{Plan, PlanStep, Propagation, PushModel, Task};
use crate::verify::{goal_fault, parameters_fault, StepChecker, VerifiedPlan, VerifyReport};

impl PlanFile {
    /// How the file says the plan was made, or why that cannot be: a
    /// sampled-dynamics plan without its parameters, a box-cones plan
    /// without its box.
    pub(super) fn model(&self) -> Result<PushModel, String> {
        let propagation = self.propagation();
        PushModel::of(
            propagation,
            self.parameters.map(Into::into),
            self.uncertainty.map(Into::into),
        )
        .ok_or_else(|| match propagation {
            Propagation::BoxCones => {
                "the plan is a box-cones plan but records no uncertainty box".to_string()
            }
            _ => parameters_fault(propagation, false)
                .unwrap_or_else(|| "the plan records no parameters".to_string()),
        })
    }

    /// The plan, verified against `task` ([`PlanFile::verify`]) and
    /// resolved: what every command that acts on a plan (`execute`,
    /// `render`, `sweep`, Python's `execute`) takes, so none runs a plan
    /// that `verify` rejects and none checks it twice. `source` names the
    /// plan file; the error lists every fault.
    pub fn verified<'t>(&self, task: &'t Task, source: &str) -> Result<VerifiedPlan<'t>, Error> {
        let report = self.verify(task);
        if !report.ok() {
            return Err(Error::plan_file(
                source,
                "",
                format!(
                    "the plan does not verify against {} (`fixtureless verify` lists the faults): {}",
                    task.source,
                    report.faults.join("; ")
                ),
            ));
        }
        let plan = self.resolve(task, source)?;
        Ok(VerifiedPlan::checked(task, plan))
    }

    /// Checks the plan file against `task`: the file's own fields (task
    /// name, solved, how it was made, the recorded cost, switch count,
    /// bound and margin), its names and numbers (every step), and then the
    /// in-memory plan's checks ([`crate::verify::mechanics`]: the
    /// parameters or box against the task's, every step's mechanics, the
    /// joins and the goal). Every fault is listed; none stops the others.
    pub fn verify(&self, task: &Task) -> VerifyReport {
        let mut faults = Vec::new();
        if self.task != task.name {
            faults.push(format!(
                "the plan is for task \"{}\", not \"{}\"",
                self.task, task.name
            ));
        }
        if !self.solved {
            faults.push(format!(
                "the plan is not solved ({})",
                self.status.as_deref().unwrap_or("no status given")
            ));
        }
        // A robust plan that records parameters: the model ignores them,
        // the file is still wrong.
        faults.extend(parameters_fault(
            self.propagation(),
            self.parameters.is_some(),
        ));
        let model = match self.model() {
            Ok(m) => Some(m),
            Err(why) => {
                if !faults.contains(&why) {
                    faults.push(why);
                }
                None
            }
        };
        if let Some(m) = self.cone_margin.filter(|m| !(0.0..0.5).contains(m)) {
            faults.push(format!("cone_margin is {m}; it must be in [0, 0.5)"));
        }
        let steps = self.resolved_steps(task, &mut faults);
        match (steps, model) {
            (Some(steps), Some(model)) => {
                let plan = Plan {
                    solved: self.solved,
                    steps,
                    model,
                };
                crate::verify::mechanics(task, &plan, &mut faults);
                self.recorded_faults(task, &plan, &mut faults);
            }
            _ => {
                // What can still be said without the names or the model.
                if self.solved {
                    let end = self.steps.last().map(|s| s.to_pose()).unwrap_or(task.start);
                    faults.extend(goal_fault(task, end));
                }
            }
        }
        VerifyReport { faults }
    }

    /// The steps with the task's pusher indices, a fault for each step
    /// whose numbers are not finite or whose pusher the task lacks; `None`
    /// when any step has one.
    fn resolved_steps(&self, task: &Task, faults: &mut Vec<String>) -> Option<Vec<PlanStep>> {
        let mut steps = Vec::with_capacity(self.steps.len());
        let mut ok = true;
        for (i, st) in self.steps.iter().enumerate() {
            let n = i + 1;
            if !st.is_finite() {
                faults.push(format!("step {n}: a number is not finite"));
                ok = false;
                continue;
            }
            match task.pusher_index(&st.pusher) {
                Some(j) => steps.push(st.to_step(j)),
                None => {
                    faults.push(format!(
                        "step {n}: the task has no pusher \"{}\"",
                        st.pusher
                    ));
                    ok = false;
                }
            }
        }
        ok.then_some(steps)
    }

    /// The recorded numbers against the resolved plan: the margin every
    /// push claims to keep, the switch count, the switch bound, the cost.
    fn recorded_faults(&self, task: &Task, plan: &Plan, faults: &mut Vec<String>) {
        if let Some(m) = self.cone_margin.filter(|m| (0.0..0.5).contains(m)) {
            let checker = StepChecker::of(task, plan.model);
            for (i, step) in plan.steps.iter().enumerate() {
                if !checker.keeps_margin(step, m) {
                    faults.push(format!(
                        "step {} (pusher \"{}\"): the plan claims cone_margin {m}, but this push keeps only {:.4}",
                        i + 1,
                        self.steps[i].pusher,
                        checker.kept_margin(step).unwrap_or(0.0)
                    ));
                }
            }
        }
        let switches = plan.pusher_switches();
        if switches != self.pusher_switches {
            faults.push(format!(
                "pusher_switches is {}, but the steps change pusher {switches} times",
                self.pusher_switches
            ));
        }
        if let Some(b) = self.switch_lower_bound {
            let robust = plan.propagation() == Propagation::RobustCones;
            faults.extend(crate::planner::space::switch_bound_fault(
                task,
                robust,
                b,
                self.solved.then_some(switches),
            ));
        }
        let cost = plan.cost();
        let off = (cost - self.cost).abs();
        if off.is_nan() || off > 1e-9 * cost.max(1.0) {
            faults.push(format!(
                "cost is {}, but the steps cost {cost:.3}",
                self.cost
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::examples::EXAMPLES;
    use crate::io::PlanFile;
    use crate::planner::TrrtStar;

    /// A plan file that names its propagation without what it needs is a
    /// fault in `verify` and an error in `resolve`, not a plan.
    #[test]
    fn a_propagation_without_what_it_needs_is_a_fault_not_a_plan() {
        let l = EXAMPLES[2].load().unwrap();
        let out = TrrtStar::new(l.task.clone(), l.settings).unwrap().solve();
        let mut f = PlanFile::from_outcome(&l.task, 1, &out);
        assert!(f.verify(&l.task).ok());
        f.propagation = Some(crate::model::Propagation::BoxCones);
        let report = f.verify(&l.task);
        assert!(
            report
                .faults
                .iter()
                .any(|x| x.contains("records no uncertainty box")),
            "{report:?}"
        );
        assert_eq!(
            f.resolve(&l.task, "p.json").unwrap_err().field(),
            "propagation"
        );
        assert!(f.verified(&l.task, "p.json").is_err());
    }
}
