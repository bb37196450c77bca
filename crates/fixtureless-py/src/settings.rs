//! Planner settings from Python: the task file's `[planner]` table with
//! keyword overrides, through the library's one override path
//! (`PlannerSettings::with_overrides`, the same as the CLI's flags), each
//! validated and named by its own key.

use crate::errors::{to_py, IntoPy};
use crate::task::Task;
use fixtureless::error::Error;
use fixtureless::planner::PlannerSettings;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The task's settings with `overrides` (a dict of `[planner]` keys), the
/// seed and the time limit; every value is validated (a `TaskError` names
/// `planner.<key>`).
pub fn settings(
    task: &Task,
    seed: u64,
    time_limit: Option<f64>,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<PlannerSettings> {
    let mut keys: Vec<(String, serde_json::Value)> = Vec::new();
    for (k, v) in overrides.into_iter().flat_map(|d| d.iter()) {
        let key: String = k.extract()?;
        keys.push((key.clone(), value(&key, &v)?));
    }
    keys.push(("seed".into(), seed.into()));
    if let Some(t) = time_limit {
        keys.push(("time_limit".into(), finite("time_limit", t)?));
    }
    // The library's one override path, as the CLI's flags take.
    task.settings.with_overrides(keys).py()
}

/// A keyword's value as JSON, named by its key when it cannot be one (a
/// NaN or an infinity, which JSON has no number for, or an object that is
/// not data).
fn value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<serde_json::Value> {
    if v.is_instance_of::<pyo3::types::PyFloat>() {
        return finite(key, v.extract()?);
    }
    let text = crate::json::dumps(v).map_err(|e| {
        to_py(Error::setting(
            format!("planner.{key}"),
            format!("{key} is not a number, string, bool or list: {e}"),
        ))
    })?;
    serde_json::from_str(&text).map_err(|e| {
        to_py(Error::setting(
            format!("planner.{key}"),
            format!("{key} = {text} is not a finite value: {e}"),
        ))
    })
}

/// A float as JSON, or the key's error when it is not finite.
fn finite(key: &str, x: f64) -> PyResult<serde_json::Value> {
    if x.is_finite() {
        Ok(x.into())
    } else {
        Err(to_py(Error::setting(
            format!("planner.{key}"),
            format!("{x} is not a finite number"),
        )))
    }
}
