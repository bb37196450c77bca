//! The library's one error type: invalid input, never an algorithmic
//! outcome (those are statuses: [`crate::planner::PlannerStatus`], a
//! [`crate::verify::VerifyReport`]'s faults).
//!
//! Every variant carries the problem as a sentence and, where one applies,
//! the file and the field (a TOML or JSON path such as `object.polygon`,
//! `pusher[1] "tip".normal`, `planner.step`, `steps[2].pusher`), so a caller
//! can match on the cause or read the field instead of parsing text.

use std::fmt;

/// Invalid input to the library.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    /// An invalid task file or task: `{file}: {field}: {problem}`.
    #[error("{}", with_file(file, field, problem))]
    Task {
        /// The file (or source name) the task came from.
        file: String,
        /// The offending field, or empty for a file-level problem.
        field: String,
        /// What is wrong.
        problem: String,
    },
    /// An invalid planner setting: `{field}: {problem}` (`planner.step`, …).
    #[error("{field}: {problem}")]
    Setting {
        /// The setting, as a task-file path (`planner.step`).
        field: String,
        /// What is wrong.
        problem: String,
    },
    /// A plan file that cannot be read or does not fit its task:
    /// `{file}: {problem}`.
    #[error("{file}: {problem}")]
    PlanFile {
        /// The plan file.
        file: String,
        /// The offending field (`steps[0].pusher`), or empty.
        field: String,
        /// What is wrong.
        problem: String,
    },
    /// A plan that an algorithm cannot use (executing an unsolved plan, a
    /// point pusher on a flat ledge, drawing a plan without steps).
    #[error("{problem}")]
    Plan {
        /// The offending part (`solved`, `steps`, `steps[1].pusher`).
        field: String,
        /// What is wrong.
        problem: String,
    },
    /// An invalid argument of an algorithm (a speed, a clearance, a sweep
    /// grid value).
    #[error("{problem}")]
    Argument {
        /// The argument (`clearance`, `mass`).
        field: String,
        /// What is wrong.
        problem: String,
    },
}

fn with_file(file: &str, field: &str, problem: &str) -> String {
    if field.is_empty() {
        format!("{file}: {problem}")
    } else {
        format!("{file}: {field}: {problem}")
    }
}

impl Error {
    /// An invalid task.
    pub fn task(file: &str, field: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::Task {
            file: file.to_string(),
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// An invalid setting.
    pub fn setting(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::Setting {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// A plan file that cannot be used.
    pub fn plan_file(file: &str, field: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::PlanFile {
            file: file.to_string(),
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// A plan an algorithm cannot use.
    pub fn plan(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::Plan {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// An invalid argument.
    pub fn argument(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::Argument {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// The file the error is about, if any.
    pub fn file(&self) -> Option<&str> {
        match self {
            Error::Task { file, .. } | Error::PlanFile { file, .. } => Some(file),
            _ => None,
        }
    }

    /// The field the error is about; empty for a file-level problem.
    pub fn field(&self) -> &str {
        match self {
            Error::Task { field, .. }
            | Error::Setting { field, .. }
            | Error::PlanFile { field, .. }
            | Error::Plan { field, .. }
            | Error::Argument { field, .. } => field,
        }
    }

    /// What is wrong, as a sentence.
    pub fn problem(&self) -> &str {
        match self {
            Error::Task { problem, .. }
            | Error::Setting { problem, .. }
            | Error::PlanFile { problem, .. }
            | Error::Plan { problem, .. }
            | Error::Argument { problem, .. } => problem,
        }
    }

    /// The same problem as an error of the task file `file` (a setting read
    /// from a task's `[planner]` table, a field a propagation needs).
    pub fn in_task_file(self, file: &str) -> Self {
        match self {
            Error::Setting { field, problem }
            | Error::Argument { field, problem }
            | Error::Plan { field, problem } => Error::Task {
                file: file.to_string(),
                field,
                problem,
            },
            other => other,
        }
    }

    /// A short name of the kind (`task`, `setting`, `plan-file`, `plan`,
    /// `argument`), for bindings that map kinds to exception classes.
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::Task { .. } => ErrorKind::Task,
            Error::Setting { .. } => ErrorKind::Setting,
            Error::PlanFile { .. } => ErrorKind::PlanFile,
            Error::Plan { .. } => ErrorKind::Plan,
            Error::Argument { .. } => ErrorKind::Argument,
        }
    }
}

/// The kind of an [`Error`], without its data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// [`Error::Task`].
    Task,
    /// [`Error::Setting`].
    Setting,
    /// [`Error::PlanFile`].
    PlanFile,
    /// [`Error::Plan`].
    Plan,
    /// [`Error::Argument`].
    Argument,
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ErrorKind::Task => "task",
            ErrorKind::Setting => "setting",
            ErrorKind::PlanFile => "plan-file",
            ErrorKind::Plan => "plan",
            ErrorKind::Argument => "argument",
        })
    }
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn task_errors_name_file_field_and_problem() {
        let e = Error::task("t.toml", "object.mass", "must be > 0 kg, got -1");
        assert_eq!(e.to_string(), "t.toml: object.mass: must be > 0 kg, got -1");
        assert_eq!(e.file(), Some("t.toml"));
        assert_eq!(e.field(), "object.mass");
        let e = Error::task("t.toml", "", "cannot read the file");
        assert_eq!(e.to_string(), "t.toml: cannot read the file");
    }

    #[test]
    fn a_setting_read_from_a_task_file_names_the_file() {
        let e = Error::setting("planner.step", "must be > 0, got -1").in_task_file("t.toml");
        assert_eq!(e.to_string(), "t.toml: planner.step: must be > 0, got -1");
        assert_eq!(e.kind(), ErrorKind::Task);
    }
}
