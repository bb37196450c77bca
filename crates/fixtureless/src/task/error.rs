//! Errors for invalid task files: one message naming the file, the field and
//! the problem.

/// An invalid task: `{file}: {field}: {problem}`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", self.render())]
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

    fn render(&self) -> String {
        if self.field.is_empty() {
            format!("{}: {}", self.file, self.problem)
        } else {
            format!("{}: {}: {}", self.file, self.field, self.problem)
        }
    }
}
