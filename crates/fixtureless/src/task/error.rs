//! Errors for invalid task files: one message naming the file, the field and
//! the problem.

use std::fmt;

/// An invalid task: `{file}: {field}: {problem}`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TaskError {
    /// The file (or source name) the task came from.
    pub file: String,
    /// The offending field, as a TOML path (`object.polygon`,
    /// `pusher[1] "tip".normal`), or empty for a file-level problem.
    pub field: String,
    /// What is wrong.
    pub problem: String,
}

impl TaskError {
    pub(crate) fn new(file: &str, field: impl Into<String>, problem: impl Into<String>) -> Self {
        TaskError {
            file: file.to_string(),
            field: field.into(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for TaskError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}: {}", self.file, self.problem)
        } else {
            write!(f, "{}: {}: {}", self.file, self.field, self.problem)
        }
    }
}

impl std::error::Error for TaskError {}
