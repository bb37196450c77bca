//! `execute`: a verified plan run in the world, as `motion.json`'s data.

use crate::errors::IntoPy;
use crate::plan::Plan;
use crate::task::Task;
use fixtureless::execute::{execute as core_execute, ExecuteSettings};
use fixtureless::io::MotionFile;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The plan run in the world against the task's features, as `fixtureless
/// execute` does: a dict of `"t"` (`np.ndarray (m,)`, s), `"gripper"` and
/// `"object"` (`np.ndarray (m, 3)`, world poses x mm, z mm, θ deg),
/// `"phase"`, `"pusher"` and `"on_feature"` (lists of `m` str: the
/// feature each waypoint's pusher rests on), `"task"`, `"features"` (every
/// feature) and `"feature"` (the first): the data of `motion.json`; and
/// `"transfers"`, one dict per transfer (the approach first) as `execute`
/// prints them: `"transfer"`, `"lift_height"` (mm), `"grasp_margin"`,
/// `"holds"` and `"least_grasp_force"` (N; the last three `None` without
/// mass, grasp force and finger friction). A plan that does not verify
/// raises `PlanError`.
#[pyfunction]
pub fn execute<'py>(
    py: Python<'py>,
    task: &Bound<'py, Task>,
    plan: &Bound<'py, Plan>,
) -> PyResult<Bound<'py, PyDict>> {
    let t = &task.get().task;
    // The same checks as `verify` and the CLI's `execute`: a plan that
    // `verify` rejects (another task's, a wrong cost or switch count) is
    // refused with its faults, not run.
    let core_plan = plan.get().file.verified(t, "<plan>").py()?;
    let motion = core_execute(&core_plan, &ExecuteSettings::default()).py()?;
    let file = MotionFile::new(t, &motion);
    let m = file.waypoints.len();
    let out = PyDict::new(py);
    out.set_item("task", &file.task)?;
    let feature = serde_json::to_string(&file.features[0]).expect("features serialise");
    out.set_item("feature", crate::json::loads(py, &feature)?)?;
    let features = serde_json::to_string(&file.features).expect("features serialise");
    out.set_item("features", crate::json::loads(py, &features)?)?;
    let ts: Vec<f64> = file.waypoints.iter().map(|w| w.t).collect();
    out.set_item("t", PyArray1::from_vec(py, ts))?;
    for (key, pick) in [
        (
            "gripper",
            (|w| w.gripper) as fn(&fixtureless::io::WaypointRecord) -> [f64; 3],
        ),
        ("object", |w| w.object),
    ] {
        let flat: Vec<f64> = file.waypoints.iter().flat_map(pick).collect();
        out.set_item(key, PyArray1::from_vec(py, flat).reshape([m, 3])?)?;
    }
    let phases: Vec<String> = file
        .waypoints
        .iter()
        .map(|w| {
            serde_json::to_value(w.phase)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default()
        })
        .collect();
    out.set_item("phase", phases)?;
    let pushers: Vec<String> = file.waypoints.iter().map(|w| w.pusher.clone()).collect();
    out.set_item("pusher", pushers)?;
    let on: Vec<String> = file.waypoints.iter().map(|w| w.feature.clone()).collect();
    out.set_item("on_feature", on)?;
    let transfers = serde_json::to_string(&motion.transfers).expect("transfers serialise");
    out.set_item("transfers", crate::json::loads(py, &transfers)?)?;
    Ok(out)
}
