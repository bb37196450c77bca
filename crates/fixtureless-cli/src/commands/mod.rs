//! One module per subcommand.

pub mod bench;
pub mod check;
pub mod cone;
pub mod execute;
pub mod plan;
pub mod render;
pub mod sweep;
pub mod verify;

use anyhow::Result;
use fixtureless::task::Task;
use std::path::Path;

/// Loads and validates a task file; the error names file, field and problem.
pub fn load_task(path: &Path) -> Result<Task> {
    Ok(Task::load(path)?)
}

/// Prints the task's warnings to stderr.
pub fn print_warnings(task: &Task) {
    for w in task.warnings() {
        eprintln!("warning: {}: {w}", task.source);
    }
}
