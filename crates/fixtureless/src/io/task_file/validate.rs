//! Validation of a parsed task file into a [`Task`], section by section,
//! in the file's order (so the first problem reported is the first in the
//! file).

use super::features::Draft;
use super::pusher::validate_pusher;
use super::schema::{Exact, FingersSection, ObjectSection, PusherSection, TaskFile};
use super::values::{bounded, bounded_with, coordinates, finite, friction, length, positive};
use super::LoadedTask;
use crate::contact::Pusher;
use crate::error::Error;
use crate::geometry::{Polygon, PolygonError};
use crate::limits::{self, printable};
use crate::model::{Fingers, ObjectModel, Task, DEFAULT_PRESSURE_CONSTANT};
use crate::planner::PlannerSettings;

/// Validates a parsed task file.
pub(super) fn validate(raw: TaskFile, file: &str) -> Result<LoadedTask, Error> {
    if raw.name.trim().is_empty() {
        return Err(Error::task(file, "name", "is empty"));
    }
    if !printable(&raw.name) {
        return Err(Error::task(
            file,
            "name",
            format!(
                "{:?} contains control characters; names must be printable",
                raw.name
            ),
        ));
    }
    let object = object(file, &raw.object)?;
    let fingers = fingers(file, &raw.fingers)?;
    let (drafts, many) = super::features::drafts(file, raw.feature.as_ref())?;
    super::features::check_pusher_features(file, &raw.pusher, &drafts, many)?;
    let (pushers, features) =
        super::features::pushers_on_features(file, &raw, &object, &drafts, many)?;
    let super::goal::Ends {
        start,
        goal,
        goal_box,
        position_tolerance,
        angle_tolerance,
    } = super::goal::start_and_goal(file, &raw.task)?;
    let settings = planner(file, raw.planner)?;
    if let Some(d) = drafts.iter().find(|d| d.depth.is_some()) {
        if object.thickness.is_none() {
            return Err(Error::task(
                file,
                format!("{}.depth", d.field),
                "needs the object's thickness (`[object] thickness`, mm along Y): the fingers pass beside a feature thinner than the object and must stay out of one at least as deep",
            ));
        }
    }
    let (orientation_error, uncertainty) =
        super::uncertainty::uncertainty(file, raw.uncertainty.as_ref())?;
    let mut task = Task {
        name: raw.name,
        source: file.to_string(),
        object,
        fingers,
        pushers,
        start,
        goal,
        goal_box,
        position_tolerance,
        angle_tolerance,
        features,
        orientation_error,
        uncertainty,
    };
    if let Some(b) = &goal_box {
        task.goal = task.region_pose(b).ok_or_else(|| {
            Error::task(
                file,
                "task.goal_region",
                format!(
                    "the finger pad (radius {} mm) fits inside the object at no pose of the region (searched on a grid of it)",
                    task.fingers.radius
                ),
            )
        })?;
    }
    for (field, q) in [("task.start", start), ("task.goal", task.goal)] {
        if let Some(why) = task.pad_fit_fault(q) {
            return Err(Error::task(file, field, why));
        }
    }
    Ok(LoadedTask { task, settings })
}

fn object(file: &str, o: &ObjectSection) -> Result<ObjectModel, Error> {
    if o.polygon.len() > limits::MAX_VERTICES {
        return Err(Error::task(
            file,
            "object.polygon",
            format!(
                "has {} vertices; at most {} are supported",
                o.polygon.len(),
                limits::MAX_VERTICES
            ),
        ));
    }
    let vertices: Vec<[f64; 2]> = o.polygon.iter().map(|v| v.0).collect();
    for (i, v) in vertices.iter().enumerate() {
        if v.iter().all(|c| c.is_finite()) {
            coordinates(file, &format!("object.polygon[{i}]"), v)?;
        }
    }
    let holes: Vec<Vec<[f64; 2]>> = o
        .holes
        .iter()
        .map(|h| h.iter().map(|v| v.0).collect())
        .collect();
    let total = vertices.len() + holes.iter().map(Vec::len).sum::<usize>();
    if total > limits::MAX_VERTICES {
        return Err(Error::task(
            file,
            "object.holes",
            format!(
                "the outline and the holes have {total} vertices; at most {} are supported",
                limits::MAX_VERTICES
            ),
        ));
    }
    for (k, h) in holes.iter().enumerate() {
        for (i, v) in h.iter().enumerate() {
            if v.iter().all(|c| c.is_finite()) {
                coordinates(file, &format!("object.holes[{k}][{i}]"), v)?;
            }
        }
    }
    let polygon = Polygon::with_holes(vertices, holes).map_err(|e| {
        let (field, problem) = match &e {
            PolygonError::NonFinite(i) => {
                (format!("object.polygon[{i}]"), format!("the polygon {e}"))
            }
            PolygonError::Hole(k, inner) => match **inner {
                PolygonError::NonFinite(i) => (format!("object.holes[{k}][{i}]"), e.to_string()),
                _ => (format!("object.holes[{k}]"), e.to_string()),
            },
            PolygonError::HoleOutside(k, _)
            | PolygonError::HoleTouchesOutline(k, _, _)
            | PolygonError::HolesTouch(_, k) => (format!("object.holes[{k}]"), e.to_string()),
            _ => ("object.polygon".to_string(), format!("the polygon {e}")),
        };
        Error::task(file, field, problem)
    })?;
    let (com, com_given) = match o.center_of_mass {
        Some(Exact(c)) => {
            finite(file, "object.center_of_mass", &c)?;
            coordinates(file, "object.center_of_mass", &c)?;
            if !polygon.hull_contains(c, 1e-9 * polygon.diameter()) {
                return Err(Error::task(
                    file,
                    "object.center_of_mass",
                    format!(
                        "({}, {}) lies outside the object's convex hull, where no rigid body's centre of mass can be",
                        c[0], c[1]
                    ),
                ));
            }
            (c, true)
        }
        None => (polygon.centroid(), false),
    };
    let mass = o
        .mass
        .map(|m| bounded(file, "object.mass", m, limits::MASS, " kg"))
        .transpose()?;
    let d = polygon.diameter();
    let (lo, hi) = limits::CHARACTERISTIC_LENGTH_RATIO;
    let (char_length, length_given) = match o.characteristic_length {
        Some(l) => (
            bounded_with(
                file,
                "object.characteristic_length",
                l,
                (lo * d, hi * d),
                " mm",
                " (1e-3 to 1e3 times the object's diameter)",
            )?,
            true,
        ),
        None => (polygon.radius_of_gyration(com), false),
    };
    let thickness = o
        .thickness
        .map(|t| length(file, "object.thickness", t))
        .transpose()?;
    Ok(ObjectModel {
        polygon,
        center_of_mass: com,
        center_of_mass_given: com_given,
        mass,
        characteristic_length: char_length,
        characteristic_length_given: length_given,
        thickness,
    })
}

fn fingers(file: &str, f: &FingersSection) -> Result<Fingers, Error> {
    let radius = length(file, "fingers.radius", f.radius)?;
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
        .map(|m| friction(file, "fingers.friction", m))
        .transpose()?;
    let grasp_force = f
        .grasp_force
        .map(|n| bounded(file, "fingers.grasp_force", n, limits::GRASP_FORCE, " N"))
        .transpose()?;
    Ok(Fingers {
        radius,
        pressure_constant: c,
        friction,
        grasp_force,
    })
}

/// The pushers `raw.pusher[i]` for `i` in `explicit` (those on feature
/// `d`) and `raw`'s automatic ones, with `d`'s friction where they set
/// none.
pub(super) fn pushers(
    file: &str,
    raw: &TaskFile,
    explicit: &[usize],
    object: &ObjectModel,
    d: &Draft,
) -> Result<Vec<Pusher>, Error> {
    if raw.pusher.len() > limits::MAX_PUSHERS {
        return Err(Error::task(
            file,
            "pusher",
            format!(
                "{} pushers given; at most {} are supported",
                raw.pusher.len(),
                limits::MAX_PUSHERS
            ),
        ));
    }
    if raw.pusher.is_empty() && raw.auto_pushers.is_none() {
        return Err(Error::task(
            file,
            "pusher",
            "no [[pusher]] given; a task needs at least one (or [auto_pushers])",
        ));
    }
    // The feature's friction (checked under its own name) for every
    // pusher that does not set one.
    let ledge_friction = d.friction;
    let mut pushers: Vec<Pusher> = Vec::with_capacity(explicit.len());
    // Names to indices: a duplicate is found in O(1), not by a scan of all
    // the pushers before it (10,000 faces).
    let mut names: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    for &i in explicit {
        let p = validate_pusher(file, i, &raw.pusher[i], object, ledge_friction)?;
        if let Some(&j) = names.get(p.name()) {
            return Err(Error::task(
                file,
                format!("pusher[{i}].name"),
                format!("duplicate pusher name \"{}\" (also pusher[{j}])", p.name()),
            ));
        }
        names.insert(p.name().to_string(), i);
        pushers.push(p);
    }
    if let Some(sec) = &raw.auto_pushers {
        // The explicit pushers on this feature replace automatic ones on
        // the same face.
        let on: std::borrow::Cow<[PusherSection]> = if explicit.len() == raw.pusher.len() {
            std::borrow::Cow::Borrowed(&raw.pusher)
        } else {
            explicit.iter().map(|&i| raw.pusher[i].clone()).collect()
        };
        let auto = super::auto::auto_pushers(
            file,
            sec,
            &object.polygon,
            &on,
            object.characteristic_length,
            ledge_friction,
        )?;
        for p in auto {
            if let Some(&j) = names.get(p.name()) {
                return Err(Error::task(
                    file,
                    format!("pusher[{j}].name"),
                    format!(
                        "\"{}\" is also the name of an automatic pusher; rename it",
                        p.name()
                    ),
                ));
            }
            pushers.push(p);
        }
        if pushers.is_empty() {
            return Err(Error::task(
                file,
                "auto_pushers",
                "makes no pusher: set edges = true or vertices = true",
            ));
        }
        if pushers.len() > limits::MAX_PUSHERS {
            return Err(Error::task(
                file,
                "auto_pushers",
                format!(
                    "makes {} pushers; at most {} are supported",
                    pushers.len(),
                    limits::MAX_PUSHERS
                ),
            ));
        }
    }
    Ok(pushers)
}

/// The `[planner]` table: defaults for what it does not say.
fn planner(file: &str, table: Option<toml::Table>) -> Result<PlannerSettings, Error> {
    let Some(table) = table else {
        return Ok(PlannerSettings::default());
    };
    // Key by key first, so that a bad value is reported with its key.
    let known = toml::Table::try_from(PlannerSettings::default()).expect("settings serialise");
    for (key, value) in &table {
        if !known.contains_key(key) {
            let names: Vec<&str> = known.keys().map(String::as_str).collect();
            return Err(Error::task(
                file,
                format!("planner.{key}"),
                format!(
                    "unknown field `{key}`; the settings are {}",
                    names.join(", ")
                ),
            ));
        }
        let one: toml::Table = [(key.clone(), value.clone())].into_iter().collect();
        one.try_into::<PlannerSettings>().map_err(|e| {
            Error::task(
                file,
                format!("planner.{key}"),
                e.message().trim_end().to_string(),
            )
        })?;
    }
    let settings: PlannerSettings = table.try_into().map_err(|e: toml::de::Error| {
        Error::task(file, "planner", e.message().trim_end().to_string())
    })?;
    settings.validate().map_err(|e| e.in_task_file(file))?;
    Ok(settings)
}
