//! Checks of single values against their domains ([`crate::limits`]); each
//! error names the file and the field.

use crate::error::Error;
use crate::limits;

pub(super) fn finite(file: &str, field: &str, v: &[f64]) -> Result<(), Error> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::task(
            file,
            field,
            format!("{} is not a finite number", fmt_list(v)),
        ))
    }
}

fn fmt_list(v: &[f64]) -> String {
    if v.len() == 1 {
        format!("{}", v[0])
    } else {
        let parts: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
        format!("[{}]", parts.join(", "))
    }
}

pub(super) fn positive(file: &str, field: &str, v: f64, unit: &str) -> Result<f64, Error> {
    let vs = limits::show(v);
    finite(file, field, &[v])?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(Error::task(
            file,
            field,
            format!("must be > 0{unit}, got {vs}"),
        ))
    }
}

pub(super) fn non_negative(file: &str, field: &str, v: f64) -> Result<f64, Error> {
    let vs = limits::show(v);
    finite(file, field, &[v])?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::task(
            file,
            field,
            format!("is negative ({vs}); it must be >= 0"),
        ))
    }
}

/// A clearance, mm: not negative, at most `limits::MAX_LENGTH`.
pub(super) fn clearance(file: &str, field: &str, v: f64) -> Result<f64, Error> {
    let v = non_negative(file, field, v)?;
    if v > limits::MAX_LENGTH {
        return Err(Error::task(
            file,
            field,
            format!(
                "must be at most {:e} mm, got {}",
                limits::MAX_LENGTH,
                limits::show(v)
            ),
        ));
    }
    Ok(v)
}

/// Every coordinate within `±limits::MAX_COORDINATE` mm.
pub(super) fn coordinates(file: &str, field: &str, v: &[f64]) -> Result<(), Error> {
    match v.iter().find(|c| c.abs() > limits::MAX_COORDINATE) {
        Some(c) => Err(Error::task(
            file,
            field,
            format!(
                "coordinate {} mm is outside ±{} mm, the range in which lengths are exact enough",
                limits::show(*c),
                limits::MAX_COORDINATE
            ),
        )),
        None => Ok(()),
    }
}

/// A configuration `[x mm, z mm, θ deg]`: finite, the position within the
/// coordinate limit, the angle within `±limits::MAX_ANGLE_DEG`
/// ([`limits::configuration_fault`], shared with every other way in).
pub(super) fn configuration(file: &str, field: &str, q: [f64; 3]) -> Result<(), Error> {
    match limits::configuration_fault(q) {
        Some(why) => Err(Error::task(file, field, why)),
        None => Ok(()),
    }
}

/// A positive value within `(lo, hi)`, inclusive (`lo` may be 0, meaning
/// only "> 0").
pub(super) fn bounded(
    file: &str,
    field: &str,
    v: f64,
    (lo, hi): (f64, f64),
    unit: &str,
) -> Result<f64, Error> {
    bounded_with(file, field, v, (lo, hi), unit, "")
}

/// [`bounded`] with a note after the range.
pub(super) fn bounded_with(
    file: &str,
    field: &str,
    v: f64,
    (lo, hi): (f64, f64),
    unit: &str,
    note: &str,
) -> Result<f64, Error> {
    let vs = limits::show(v);
    let v = positive(file, field, v, unit)?;
    if v < lo || v > hi {
        return Err(Error::task(
            file,
            field,
            format!(
                "must be in [{}, {}]{unit}{note}, got {vs}",
                short(lo),
                short(hi)
            ),
        ));
    }
    Ok(v)
}

/// A positive length of at most `limits::MAX_LENGTH` mm.
pub(super) fn length(file: &str, field: &str, v: f64) -> Result<f64, Error> {
    let vs = limits::show(v);
    let v = positive(file, field, v, " mm")?;
    if v > limits::MAX_LENGTH {
        return Err(Error::task(
            file,
            field,
            format!("must be at most {:e} mm, got {vs}", limits::MAX_LENGTH),
        ));
    }
    Ok(v)
}

/// A pusher friction as a file gives it: the value the mechanics uses (the
/// number, or the interval's low end, the worst) and the interval, if any.
pub(super) fn friction_spec(
    file: &str,
    field: &str,
    v: super::schema::FrictionSpec,
) -> Result<(f64, Option<[f64; 2]>), Error> {
    use super::schema::FrictionSpec;
    match v {
        FrictionSpec::One(mu) => Ok((friction(file, field, mu)?, None)),
        FrictionSpec::Range(lo, hi) => {
            let (lo, hi) = (friction(file, field, lo)?, friction(file, field, hi)?);
            Ok((lo, Some(ordered(file, field, lo, hi)?)))
        }
    }
}

/// `[lo, hi]`, or an error when the interval runs backwards.
pub(super) fn ordered(file: &str, field: &str, lo: f64, hi: f64) -> Result<[f64; 2], Error> {
    if lo > hi {
        return Err(Error::task(
            file,
            field,
            format!(
                "the interval [{}, {}] runs backwards: give [low, high]",
                limits::show(lo),
                limits::show(hi)
            ),
        ));
    }
    Ok([lo, hi])
}

/// A friction coefficient in `[0, limits::MAX_FRICTION]`.
pub(super) fn friction(file: &str, field: &str, v: f64) -> Result<f64, Error> {
    let vs = limits::show(v);
    let v = non_negative(file, field, v)?;
    if v > limits::MAX_FRICTION {
        return Err(Error::task(
            file,
            field,
            format!("must be at most {}, got {vs}", limits::MAX_FRICTION),
        ));
    }
    Ok(v)
}

/// A bound as people write it: `1e-6`, `1e4`, or four decimals.
fn short(v: f64) -> String {
    let e = format!("{v:e}");
    if e.len() <= 6 {
        e
    } else {
        format!("{v:.4}")
    }
}
