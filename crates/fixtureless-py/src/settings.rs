//! Planner settings from Python: the task file's `[planner]` table with
//! keyword overrides, each validated and named by its own key.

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
    let mut s = task.settings.clone();
    if let Some(d) = overrides.filter(|d| !d.is_empty()) {
        let text = crate::json::dumps(d.as_any())?;
        let extra: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| to_py(Error::setting("planner", e.to_string())))?;
        let base = serde_json::to_value(&s).expect("settings serialise");
        let mut merged = base.clone();
        if let (Some(b), Some(x)) = (merged.as_object_mut(), extra.as_object()) {
            for (k, v) in x {
                if !b.contains_key(k) {
                    return Err(to_py(Error::setting(
                        format!("planner.{k}"),
                        "is not a planner setting (see docs/task-format.md, the [planner] table)",
                    )));
                }
                // Each keyword alone on the file's settings: a wrong type
                // is named by its own key, not by the whole table.
                let mut one = base.clone();
                one[k.as_str()] = v.clone();
                if let Err(e) = serde_json::from_value::<PlannerSettings>(one) {
                    return Err(to_py(Error::setting(
                        format!("planner.{k}"),
                        format!("{k}={v} has the wrong type: {e}"),
                    )));
                }
                b.insert(k.clone(), v.clone());
            }
        }
        s = serde_json::from_value(merged).map_err(|e| {
            to_py(Error::setting(
                "planner",
                format!("a keyword argument has the wrong type: {e}"),
            ))
        })?;
    }
    s.seed = seed;
    if let Some(t) = time_limit {
        s.time_limit = t;
    }
    s.validate().py()?;
    Ok(s)
}
