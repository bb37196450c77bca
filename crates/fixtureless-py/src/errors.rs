//! Library errors as Python exceptions: `TaskError` (a `ValueError`) for
//! invalid tasks and planner settings, `PlanError` (a `ValueError`) for
//! unreadable or invalid plans, each with `.file`, `.field` and `.problem`;
//! plain `ValueError` for a bad argument. The message is the CLI's.

use fixtureless::error::{Error, ErrorKind};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

pyo3::create_exception!(
    _fixtureless,
    TaskError,
    PyValueError,
    "An invalid task file or planner setting; `.file`, `.field` and `.problem` say which and why."
);
pyo3::create_exception!(
    _fixtureless,
    PlanError,
    PyValueError,
    "An unreadable or invalid plan; `.file`, `.field` and `.problem` say which and why."
);

/// The Python exception of a library error.
pub fn to_py(e: Error) -> PyErr {
    let message = e.to_string();
    let err = match e.kind() {
        ErrorKind::Task | ErrorKind::Setting => TaskError::new_err(message),
        ErrorKind::PlanFile | ErrorKind::Plan => PlanError::new_err(message),
        ErrorKind::Argument => PyValueError::new_err(message),
    };
    Python::attach(|py| {
        let value = err.value(py);
        // Attribute errors cannot happen on an exception instance.
        let _ = value.setattr("file", e.file());
        let _ = value.setattr("field", e.field());
        let _ = value.setattr("problem", e.problem());
    });
    err
}

/// `Result<T, Error>` into `PyResult<T>`.
pub trait IntoPy<T> {
    /// The value, or the Python exception of the error.
    fn py(self) -> PyResult<T>;
}

impl<T> IntoPy<T> for Result<T, Error> {
    fn py(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}
