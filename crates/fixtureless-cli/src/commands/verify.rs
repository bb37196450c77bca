//! `fixtureless verify TASK PLAN.json [--goal X,Z,THETA | --goal-region XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX]`.

use anyhow::Result;
use std::path::Path;
use std::process::ExitCode;

/// Re-checks every invariant of the plan; exit 0 only when all hold.
pub fn run(task_path: &Path, plan_path: &Path, aim: &super::Aim) -> Result<ExitCode> {
    let task = super::load_aimed(task_path, aim)?.task;
    let plan = super::load_plan(plan_path)?;
    let report = plan.verify(&task);
    if report.ok() {
        println!(
            "plan verified: {} step{}, {} pusher switch{}, cost {}",
            plan.steps.len(),
            if plan.steps.len() == 1 { "" } else { "s" },
            plan.pusher_switches,
            if plan.pusher_switches == 1 { "" } else { "es" },
            plan.cost
        );
        Ok(ExitCode::SUCCESS)
    } else {
        println!(
            "plan {} FAILED verification against {}:",
            plan_path.display(),
            task.source
        );
        for f in &report.faults {
            println!("  - {f}");
        }
        Ok(ExitCode::from(2))
    }
}
