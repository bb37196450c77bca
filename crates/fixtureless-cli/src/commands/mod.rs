//! One module per subcommand.

pub mod bench;
pub mod check;
pub mod cone;
pub mod execute;
pub mod map;
pub mod plan;
pub mod planner_args;
pub mod render;
pub mod sweep;
pub mod verify;

use anyhow::Result;
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::model::{Plan, Task};
use std::path::Path;

/// Loads and validates a task file with its `[planner]` settings; the error
/// names file, field and problem.
pub fn load(path: &Path) -> Result<LoadedTask> {
    Ok(LoadedTask::load(path)?)
}

/// Loads and validates a task file.
pub fn load_task(path: &Path) -> Result<Task> {
    Ok(load(path)?.task)
}

/// Loads a plan file; the error names the file.
pub fn load_plan(path: &Path) -> Result<PlanFile> {
    Ok(PlanFile::load(path)?)
}

/// The plan file resolved against its task (pusher names to indices);
/// `context` prefixes the message of a step the task cannot resolve.
pub fn resolve(plan: &PlanFile, task: &Task, context: &str) -> Result<Plan> {
    plan.resolve(task, context)
        .map_err(|e| anyhow::anyhow!("{context}: {}", e.problem()))
}

/// The plan file, verified against its task, then resolved: commands that
/// act on a plan (execute, render, sweep) refuse one that `verify` rejects,
/// with its faults. `shown` names the plan file.
pub fn verified(plan: &PlanFile, task: &Task, shown: &str) -> Result<Plan> {
    let report = plan.verify(task);
    if !report.ok() {
        anyhow::bail!(
            "{shown}: the plan does not verify against {} (`fixtureless verify` lists the faults): {}",
            task.source,
            report.faults.join("; ")
        );
    }
    resolve(plan, task, shown)
}

/// Prints the task's warnings to stderr.
pub fn print_warnings(task: &Task) {
    for w in task.warnings() {
        eprintln!("warning: {}: {w}", task.source);
    }
}
