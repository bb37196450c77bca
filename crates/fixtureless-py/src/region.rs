//! The `goal_region` keyword of `fx.plan`: a dict of `(min, max)` pairs.

use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A `goal_region` keyword: a dict with `x`, `z` and `theta`, each
/// `(min, max)` (mm, mm, deg); a `ValueError` naming what is wrong.
pub fn region_of(d: &Bound<'_, PyDict>) -> PyResult<[[f64; 2]; 3]> {
    let mut out = [[0.0; 2]; 3];
    for (i, key) in ["x", "z", "theta"].into_iter().enumerate() {
        let v = d.get_item(key)?.ok_or_else(|| {
            pyo3::exceptions::PyValueError::new_err(format!(
                "goal_region: needs \"{key}\" (a (min, max) pair; x and z in mm, theta in deg)"
            ))
        })?;
        out[i] = v.extract().map_err(|_| {
            pyo3::exceptions::PyValueError::new_err(format!(
                "goal_region.{key}: must be a (min, max) pair of numbers"
            ))
        })?;
    }
    if d.len() > 3 {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "goal_region: only \"x\", \"z\" and \"theta\" are allowed",
        ));
    }
    Ok(out)
}
