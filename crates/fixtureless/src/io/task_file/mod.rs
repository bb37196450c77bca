//! Task files (TOML): the format users write ([`schema`]), read and
//! validated into a [`Task`] and the [`PlannerSettings`] of its `[planner]`
//! table, which are read next to the task, not inside it. Every message
//! names the file, the field and the problem. Degrees become radians here,
//! once.

pub mod auto;
mod features;
mod goal;
mod pusher;
pub mod schema;
mod uncertainty;
mod validate;
mod values;

use crate::error::Error;
use crate::model::Task;
use crate::planner::PlannerSettings;
use schema::TaskFile;
use std::path::Path;

/// A task file, validated: the task and the planner settings it gives
/// (defaults where the file is silent).
#[derive(Debug, Clone)]
pub struct LoadedTask {
    /// The task.
    pub task: Task,
    /// The `[planner]` table.
    pub settings: PlannerSettings,
}

impl LoadedTask {
    /// Reads and validates a task file.
    pub fn load(path: &Path) -> Result<LoadedTask, Error> {
        let name = path.display().to_string();
        let text = super::read_text(path).map_err(|problem| Error::task(&name, "", problem))?;
        LoadedTask::from_toml_str(&text, &name)
    }

    /// Parses and validates a task from TOML text; `source` names it in
    /// messages.
    pub fn from_toml_str(text: &str, source: &str) -> Result<LoadedTask, Error> {
        // Every way in (a file, Python's `from_toml`) is bounded before the
        // parser runs.
        if let Some(why) = crate::limits::toml_size_fault(text) {
            return Err(Error::task(source, "", why));
        }
        // The parser's error says where in the text; the path says which
        // field (`pusher[0].friction`), so callers (Python's `.field`) can
        // name it as they name a value out of range.
        let raw: TaskFile = serde_path_to_error::deserialize(toml::Deserializer::new(text))
            .map_err(|e| {
                let field = toml_field(&e.path().to_string());
                let problem = e.into_inner().to_string();
                Error::task(source, field, problem.trim_end().replace('\n', "\n  "))
            })?;
        validate::validate(raw, source)
    }
}

/// The path of a field as `serde_path_to_error` writes it (`pusher[0].a`,
/// `.` for the whole file, `?` where it could not tell) as the task
/// format names fields; empty when there is no field to name.
fn toml_field(path: &str) -> String {
    if path == "." || path.contains('?') {
        String::new()
    } else {
        path.to_string()
    }
}

/// Reads and validates the task of a file (its `[planner]` table is
/// validated too, and dropped).
pub fn load_task(path: &Path) -> Result<Task, Error> {
    LoadedTask::load(path).map(|l| l.task)
}

/// Parses and validates a task from TOML text.
pub fn task_from_toml(text: &str, source: &str) -> Result<Task, Error> {
    LoadedTask::from_toml_str(text, source).map(|l| l.task)
}

#[cfg(test)]
mod tests;
