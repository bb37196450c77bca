//! `[uncertainty]`: what the user knows only to within bounds (the
//! gripper's orientation error, the box of mass, grasp force and finger
//! friction for box cones).

use super::schema::UncertaintySection;
use super::values::{bounded, friction_spec, ordered};
use crate::error::Error;
use crate::model::Uncertainty;

/// The largest `[uncertainty] orientation_error`, degrees.
pub const MAX_ORIENTATION_ERROR_DEG: f64 = 45.0;

/// The orientation error (rad; 0 when not given) and the parameter ranges.
pub(super) fn uncertainty(
    file: &str,
    u: Option<&UncertaintySection>,
) -> Result<(f64, Uncertainty), Error> {
    let orientation_error = match u.and_then(|u| u.orientation_error) {
        None => 0.0,
        Some(deg) => {
            if !(deg.is_finite() && (0.0..=MAX_ORIENTATION_ERROR_DEG).contains(&deg)) {
                return Err(Error::task(
                    file,
                    "uncertainty.orientation_error",
                    format!(
                        "must be from 0 to {MAX_ORIENTATION_ERROR_DEG} degrees, got {}",
                        crate::limits::show(deg)
                    ),
                ));
            }
            deg.to_radians()
        }
    };
    Ok((orientation_error, ranges(file, u)?))
}

/// `[uncertainty]`'s parameter ranges: each `[low, high]` within the
/// parameter's domain, low not above high.
fn ranges(file: &str, u: Option<&UncertaintySection>) -> Result<Uncertainty, Error> {
    let Some(u) = u else {
        return Ok(crate::model::Uncertainty::default());
    };
    let range =
        |field: &str, v: Option<super::schema::Exact<2>>, domain: (f64, f64), unit: &str| {
            v.map(|r| {
                let [lo, hi] = r.0;
                let lo = bounded(file, field, lo, domain, unit)?;
                let hi = bounded(file, field, hi, domain, unit)?;
                ordered(file, field, lo, hi)
            })
            .transpose()
        };
    // The same rules as a pusher's friction interval.
    let friction = u
        .finger_friction
        .map(|r| {
            let [lo, hi] = r.0;
            let spec = super::schema::FrictionSpec::Range(lo, hi);
            Ok::<_, Error>(
                friction_spec(file, "uncertainty.finger_friction", spec)?
                    .1
                    .expect("a range"),
            )
        })
        .transpose()?;
    Ok(crate::model::Uncertainty {
        mass: range("uncertainty.mass", u.mass, crate::limits::MASS, " kg")?,
        grasp_force: range(
            "uncertainty.grasp_force",
            u.grasp_force,
            crate::limits::GRASP_FORCE,
            " N",
        )?,
        finger_friction: friction,
    })
}
