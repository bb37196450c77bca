//! One module per subcommand.

pub mod aim;
pub mod bench;
pub mod check;
pub mod cone;
pub mod execute;
pub mod import;
pub mod interrupt;
pub mod map;
pub mod plan;
pub mod planner_args;
pub mod render;
pub mod sweep;
pub mod verify;

use anyhow::Result;
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::model::Task;
use fixtureless::verify::VerifiedPlan;
use std::path::Path;

/// Loads and validates a task file with its `[planner]` settings; the error
/// names file, field and problem.
pub fn load(path: &Path) -> Result<LoadedTask> {
    Ok(fixtureless::examples::load_or_built_in(path)?)
}

pub use aim::{load_aimed, Aim};

/// Loads and validates a task file.
pub fn load_task(path: &Path) -> Result<Task> {
    Ok(load(path)?.task)
}

/// Loads a plan file; the error names the file.
pub fn load_plan(path: &Path) -> Result<PlanFile> {
    Ok(PlanFile::load(path)?)
}

/// The plan file, verified against its task, then resolved: commands that
/// act on a plan (execute, render, sweep) refuse one that `verify` rejects,
/// with its faults. `shown` names the plan file.
pub fn verified<'t>(plan: &PlanFile, task: &'t Task, shown: &str) -> Result<VerifiedPlan<'t>> {
    Ok(plan.verified(task, shown)?)
}

/// What the commands that plan get besides their arguments: how much to
/// say on stderr, and the flag Ctrl-C raises.
#[derive(Debug, Clone)]
pub struct Session {
    /// `--quiet`.
    pub chatter: Chatter,
    /// Ctrl-C.
    pub interrupt: interrupt::Interrupt,
}

/// What a command prints besides its answer: warnings (pushers left out
/// of planning) and notes (hints), both on stderr; `--quiet` silences
/// both (errors always print).
#[derive(Debug, Clone, Copy, Default)]
pub struct Chatter {
    /// `--quiet`.
    pub quiet: bool,
}

impl Chatter {
    /// Prints the task's warnings to stderr.
    pub fn warnings(&self, task: &Task) {
        if self.quiet {
            return;
        }
        for w in task.warnings() {
            eprintln!("warning: {}: {w}", task.source);
        }
    }

    /// Prints a warning of `source` to stderr.
    pub fn warn(&self, source: &str, what: &str) {
        if !self.quiet {
            eprintln!("warning: {source}: {what}");
        }
    }

    /// Prints a note (a hint) to stderr.
    pub fn note(&self, what: &str) {
        if !self.quiet {
            eprintln!("note: {what}");
        }
    }
}
