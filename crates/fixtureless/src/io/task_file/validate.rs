//! Validation of a parsed task file into a [`Task`], section by section,
//! in the file's order (so the first problem reported is the first in the
//! file).

use super::pusher::validate_pusher;
use super::schema::{FeatureSection, FingersSection, ObjectSection, TaskFile, TaskSection};
use super::LoadedTask;
use crate::contact::Pusher;
use crate::error::Error;
use crate::geometry::{Polygon, PolygonError};
use crate::model::{
    Fingers, ObjectModel, Task, DEFAULT_ANGLE_TOLERANCE_DEG, DEFAULT_POSITION_TOLERANCE,
    DEFAULT_PRESSURE_CONSTANT,
};
use crate::planner::PlannerSettings;
use crate::se2::Pose;

/// Validates a parsed task file.
pub(super) fn validate(raw: TaskFile, file: &str) -> Result<LoadedTask, Error> {
    if raw.name.trim().is_empty() {
        return Err(Error::task(file, "name", "is empty"));
    }
    let object = object(file, &raw.object)?;
    let fingers = fingers(file, &raw.fingers)?;
    let pushers = pushers(file, &raw, &object)?;
    let (start, goal, position_tolerance, angle_tolerance) = start_and_goal(file, &raw.task)?;
    let settings = planner(file, raw.planner)?;
    let (feature_position, feature_width) = feature(file, raw.feature.as_ref())?;
    let task = Task {
        name: raw.name,
        source: file.to_string(),
        object,
        fingers,
        pushers,
        start,
        goal,
        position_tolerance,
        angle_tolerance,
        feature_position,
        feature_width,
    };
    for (field, q) in [("task.start", start), ("task.goal", goal)] {
        let fit = task.pad_fit(q);
        if !fit.fits() {
            return Err(Error::task(
                file,
                field,
                format!(
                    "the finger pad (radius {} mm) centred at ({:.3}, {:.3}) mm in the object frame does not fit inside the object: it crosses the boundary by {:.3} mm",
                    task.fingers.radius,
                    fit.finger_center[0],
                    fit.finger_center[1],
                    -fit.clearance
                ),
            ));
        }
    }
    Ok(LoadedTask { task, settings })
}

fn object(file: &str, o: &ObjectSection) -> Result<ObjectModel, Error> {
    let polygon = Polygon::new(o.polygon.clone()).map_err(|e| {
        let field = match e {
            PolygonError::NonFinite(i) => format!("object.polygon[{i}]"),
            _ => "object.polygon".to_string(),
        };
        Error::task(file, field, format!("the polygon {e}"))
    })?;
    let (com, com_given) = match o.center_of_mass {
        Some(c) => {
            finite(file, "object.center_of_mass", &c)?;
            (c, true)
        }
        None => (polygon.centroid(), false),
    };
    let mass = o
        .mass
        .map(|m| positive(file, "object.mass", m, " kg"))
        .transpose()?;
    let (length, length_given) = match o.characteristic_length {
        Some(l) => (
            positive(file, "object.characteristic_length", l, " mm")?,
            true,
        ),
        None => (polygon.radius_of_gyration(com), false),
    };
    let thickness = o
        .thickness
        .map(|t| positive(file, "object.thickness", t, " mm"))
        .transpose()?;
    Ok(ObjectModel {
        polygon,
        center_of_mass: com,
        center_of_mass_given: com_given,
        mass,
        characteristic_length: length,
        characteristic_length_given: length_given,
        thickness,
    })
}

fn fingers(file: &str, f: &FingersSection) -> Result<Fingers, Error> {
    let radius = positive(file, "fingers.radius", f.radius, " mm")?;
    let c = match f.pressure_constant {
        Some(c) => {
            positive(file, "fingers.pressure_constant", c, "")?;
            if c > 1.0 {
                return Err(Error::task(
                    file,
                    "fingers.pressure_constant",
                    format!("must be in (0, 1], got {c}"),
                ));
            }
            c
        }
        None => DEFAULT_PRESSURE_CONSTANT,
    };
    let friction = f
        .friction
        .map(|m| non_negative(file, "fingers.friction", m))
        .transpose()?;
    let grasp_force = f
        .grasp_force
        .map(|n| positive(file, "fingers.grasp_force", n, " N"))
        .transpose()?;
    Ok(Fingers {
        radius,
        pressure_constant: c,
        friction,
        grasp_force,
    })
}

fn pushers(file: &str, raw: &TaskFile, object: &ObjectModel) -> Result<Vec<Pusher>, Error> {
    if raw.pusher.is_empty() {
        return Err(Error::task(
            file,
            "pusher",
            "no [[pusher]] given; a task needs at least one",
        ));
    }
    let mut pushers: Vec<Pusher> = Vec::with_capacity(raw.pusher.len());
    for (i, sec) in raw.pusher.iter().enumerate() {
        let p = validate_pusher(file, i, sec, object)?;
        if let Some(j) = pushers.iter().position(|q| q.name() == p.name()) {
            return Err(Error::task(
                file,
                format!("pusher[{i}].name"),
                format!("duplicate pusher name \"{}\" (also pusher[{j}])", p.name()),
            ));
        }
        pushers.push(p);
    }
    Ok(pushers)
}

/// Start, goal (degrees to radians) and tolerances.
fn start_and_goal(file: &str, t: &TaskSection) -> Result<(Pose, Pose, f64, f64), Error> {
    finite(file, "task.start", &t.start)?;
    finite(file, "task.goal", &t.goal)?;
    let position_tolerance = match t.position_tolerance {
        Some(v) => positive(file, "task.position_tolerance", v, " mm")?,
        None => DEFAULT_POSITION_TOLERANCE,
    };
    let angle_tolerance = match t.angle_tolerance {
        Some(v) => positive(file, "task.angle_tolerance", v, " deg")?,
        None => DEFAULT_ANGLE_TOLERANCE_DEG,
    }
    .to_radians();
    Ok((
        Pose::from_mm_deg(t.start),
        Pose::from_mm_deg(t.goal),
        position_tolerance,
        angle_tolerance,
    ))
}

/// The `[planner]` table: defaults for what it does not say.
fn planner(file: &str, table: Option<toml::Table>) -> Result<PlannerSettings, Error> {
    let Some(table) = table else {
        return Ok(PlannerSettings::default());
    };
    let settings: PlannerSettings = table.try_into().map_err(|e: toml::de::Error| {
        Error::task(file, "planner", e.message().trim_end().to_string())
    })?;
    settings.validate().map_err(|e| e.in_task_file(file))?;
    Ok(settings)
}

#[allow(clippy::type_complexity)]
fn feature(
    file: &str,
    f: Option<&FeatureSection>,
) -> Result<(Option<[f64; 2]>, Option<f64>), Error> {
    let Some(f) = f else {
        return Ok((None, None));
    };
    if let Some(p) = f.position {
        finite(file, "feature.position", &p)?;
    }
    let w = f
        .width
        .map(|w| positive(file, "feature.width", w, " mm"))
        .transpose()?;
    Ok((f.position, w))
}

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
    finite(file, field, &[v])?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(Error::task(
            file,
            field,
            format!("must be > 0{unit}, got {v}"),
        ))
    }
}

pub(super) fn non_negative(file: &str, field: &str, v: f64) -> Result<f64, Error> {
    finite(file, field, &[v])?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::task(
            file,
            field,
            format!("is negative ({v}); it must be >= 0"),
        ))
    }
}
