//! Python bindings of `fixtureless` (PyO3): `Task`, `Plan`, `plan`,
//! `plan_many`, `verify`, `execute` and the exceptions `TaskError` and
//! `PlanError`. The pure-Python package `fixtureless` re-exports them;
//! `python/fixtureless/_fixtureless.pyi` types them.

mod cancel;
mod errors;
mod json;
mod motion;
mod part;
mod plan;
mod planning;
mod region;
mod settings;
mod task;
mod task_aim;
mod task_text;

use pyo3::prelude::*;

/// The native module `fixtureless._fixtureless`.
#[pymodule]
fn _fixtureless(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<task::Task>()?;
    m.add_class::<plan::Plan>()?;
    m.add_function(wrap_pyfunction!(planning::plan, m)?)?;
    m.add_function(wrap_pyfunction!(planning::plan_many, m)?)?;
    m.add_function(wrap_pyfunction!(planning::verify, m)?)?;
    m.add_function(wrap_pyfunction!(motion::execute, m)?)?;
    m.add_function(wrap_pyfunction!(part::import_part, m)?)?;
    m.add_function(wrap_pyfunction!(planning::_atlas, m)?)?;
    m.add("TaskError", py.get_type::<errors::TaskError>())?;
    m.add("PlanError", py.get_type::<errors::PlanError>())?;
    Ok(())
}
