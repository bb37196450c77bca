//! `fx.import_part`: a mesh (STL, OBJ) sliced by the grasp plane into a
//! task, as `fixtureless import` does.

use crate::errors::IntoPy;
use crate::task::Task;
use fixtureless::cad::{import, ImportSettings, ALUMINIUM_DENSITY};
use pyo3::prelude::*;

/// The task of the part at `path` (`.stl`, binary or ASCII, or `.obj`):
/// sliced by the plane `normal` through `point` (default: through the
/// solid's centroid, normal to its thinnest principal axis), `density`
/// kg/m³ for the mass (aluminium's by default), `pad_radius` mm (default 5,
/// or the largest pad that fits), `friction` of `[auto_pushers]`,
/// `simplify` a distance (mm) to simplify the section to. `Task.to_toml()`
/// is the file `fixtureless import` writes. Raises `TaskError` naming the
/// file and the problem.
#[pyfunction]
#[pyo3(signature = (path, *, normal = None, point = None, density = ALUMINIUM_DENSITY, pad_radius = None, friction = 0.5, simplify = None, thickness = None, tolerance = 0.05))]
#[allow(clippy::too_many_arguments)]
pub fn import_part(
    path: std::path::PathBuf,
    normal: Option<[f64; 3]>,
    point: Option<[f64; 3]>,
    density: f64,
    pad_radius: Option<f64>,
    friction: f64,
    simplify: Option<f64>,
    thickness: Option<f64>,
    tolerance: f64,
) -> PyResult<Task> {
    let plane = match (normal, point) {
        (Some(n), Some(p)) => Some((n, p)),
        (None, None) => None,
        _ => return Err(pyo3::exceptions::PyValueError::new_err(
            "normal and point: give both (the plane through point, normal to normal) or neither",
        )),
    };
    for (name, v, ok) in [
        ("density", density, density.is_finite() && density > 0.0),
        (
            "friction",
            friction,
            friction.is_finite() && friction >= 0.0,
        ),
    ] {
        if !ok {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{name}: must be a positive finite number, got {v}"
            )));
        }
    }
    let settings = ImportSettings {
        plane,
        density,
        pad_radius,
        friction,
        simplify,
        thickness,
        tolerance,
    };
    let part = import(&path, &settings).py()?;
    Task::from_toml_text(part.toml, path.display().to_string())
}
