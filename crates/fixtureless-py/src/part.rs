//! `fx.import_part`: a mesh (STL, OBJ) sliced by the grasp plane, or a
//! drawing (SVG, DXF), made a task, as `fixtureless import` does.

use crate::errors::IntoPy;
use crate::task::Task;
use fixtureless::cad::{import, ImportSettings, ALUMINIUM_DENSITY};
use pyo3::prelude::*;

/// The task of the part at `path` (`.stl`, binary or ASCII, `.obj`, or a
/// drawing, `.svg` or `.dxf`, `thickness` mm thick, its curves flattened
/// to `tolerance` mm, a DXF's `units` (`"mm"`, `"in"`, …) instead of the
/// file's):
/// sliced by the plane `normal` through `point` (default: through the
/// solid's centroid, normal to its thinnest principal axis), `density`
/// kg/m³ for the mass (aluminium's by default), `pad_radius` mm (default 5,
/// or the largest pad that fits), `friction` of `[auto_pushers]`,
/// `simplify` a distance (mm) to simplify the section to. `Task.to_toml()`
/// is the file `fixtureless import` writes. Raises `TaskError` naming the
/// file and the problem.
#[pyfunction]
#[pyo3(signature = (path, *, normal = None, point = None, density = ALUMINIUM_DENSITY, pad_radius = None, friction = 0.5, simplify = None, thickness = None, tolerance = 0.05, units = None))]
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
    units: Option<String>,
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
    let units = match units {
        None => None,
        Some(u) => Some(fixtureless::cad::units::unit_mm(&u).ok_or_else(|| {
            pyo3::exceptions::PyValueError::new_err(format!(
                "units: expected one of mm, cm, dm, m, in, ft, mil, um, got {u:?}"
            ))
        })?),
    };
    let settings = ImportSettings {
        units,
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
