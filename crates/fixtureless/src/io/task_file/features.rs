//! `[feature]` and `[[feature]]`: the features a task's pushers rest on
//! (docs/design.md §7, docs/task-format.md). One `[feature]` table is the
//! task's single ledge, its pushers named as written; several
//! `[[feature]]` tables are named, and every face becomes one pusher per
//! feature, `face@feature` (a `[[pusher]]` with `feature = "fin"` only the
//! one on `fin`). All features stand on one floor: each height given must
//! put it at the same place, and a feature without one stands on it.

use super::schema::{FeatureSection, FeatureSections, FrictionSpec, PusherSection, TaskFile};
use super::values::{clearance, coordinates, finite, friction_spec, length};
use crate::contact::Pusher;
use crate::error::Error;
use crate::limits::{self, printable};
use crate::model::{Feature, FeatureKind, ObjectModel};

/// Most features in a task.
pub const MAX_FEATURES: usize = 64;

/// A feature as read, before its default width (which depends on the
/// pushers) is known.
#[derive(Debug, Clone)]
pub(super) struct Draft {
    /// `feature` or `feature[k]`, for messages.
    pub field: String,
    pub kind: FeatureKind,
    pub name: Option<String>,
    pub position: [f64; 2],
    pub width: Option<f64>,
    pub depth: Option<f64>,
    pub height: Option<f64>,
    /// As written, for the pushers that set none.
    pub friction: Option<FrictionSpec>,
    /// `[low, high]` of it, checked.
    pub friction_range: Option<[f64; 2]>,
    /// `side_clearance`, checked, or the default.
    pub side_clearance: f64,
}

/// The features of a task file, and whether they are `[[feature]]` tables
/// (whose pushers are named `face@feature`). No section: one ledge at the
/// origin.
pub(super) fn drafts(
    file: &str,
    raw: Option<&FeatureSections>,
) -> Result<(Vec<Draft>, bool), Error> {
    let (sections, many): (Vec<(String, &FeatureSection)>, bool) = match raw {
        None => {
            return Ok((
                vec![Draft {
                    field: "feature".to_string(),
                    kind: FeatureKind::default(),
                    name: None,
                    position: [0.0, 0.0],
                    width: None,
                    depth: None,
                    height: None,
                    friction: None,
                    friction_range: None,
                    side_clearance: Feature::DEFAULT_SIDE_CLEARANCE,
                }],
                false,
            ))
        }
        Some(FeatureSections::One(f)) => (vec![("feature".to_string(), f)], false),
        Some(FeatureSections::Many(v)) => (
            v.iter()
                .enumerate()
                .map(|(k, f)| (format!("feature[{k}]"), f))
                .collect(),
            true,
        ),
    };
    if sections.is_empty() {
        return Err(Error::task(
            file,
            "feature",
            "lists no feature: give at least one [[feature]] table (or leave it out for one ledge at the origin)",
        ));
    }
    if sections.len() > MAX_FEATURES {
        return Err(Error::task(
            file,
            "feature",
            format!(
                "{} features given; at most {MAX_FEATURES} are supported",
                sections.len()
            ),
        ));
    }
    let mut out: Vec<Draft> = Vec::with_capacity(sections.len());
    for (field, f) in sections {
        let name =
            match (&f.name, many) {
                (None, true) => return Err(Error::task(
                    file,
                    format!("{field}.name"),
                    "is missing: each [[feature]] needs a name (its pushers are named face@name)",
                )),
                (Some(n), _) => Some(feature_name(file, &field, n, &out)?),
                (None, false) => None,
            };
        let kind = match &f.kind {
            None => FeatureKind::default(),
            Some(k) => FeatureKind::from_name(k.trim()).ok_or_else(|| {
                let known: Vec<&str> = FeatureKind::ALL.iter().map(|k| k.name()).collect();
                Error::task(
                    file,
                    format!("{field}.kind"),
                    format!(
                        "{k:?} is not a kind of feature this version knows: {}",
                        known.join(", ")
                    ),
                )
            })?,
        };
        let position = f.position.map_or([0.0, 0.0], |p| p.0);
        finite(file, &format!("{field}.position"), &position)?;
        coordinates(file, &format!("{field}.position"), &position)?;
        let len = |key: &str, v: Option<f64>| {
            v.map(|v| length(file, &format!("{field}.{key}"), v))
                .transpose()
        };
        let (friction, friction_range) = match f.friction {
            Some(spec) => {
                let (lo, range) = friction_spec(file, &format!("{field}.friction"), spec)?;
                (Some(spec), Some(range.unwrap_or([lo, lo])))
            }
            None => (None, None),
        };
        out.push(Draft {
            kind,
            name,
            position,
            width: len("width", f.width)?,
            depth: len("depth", f.depth)?,
            height: len("height", f.height)?,
            friction,
            friction_range,
            side_clearance: f
                .side_clearance
                .map_or(Ok(Feature::DEFAULT_SIDE_CLEARANCE), |v| {
                    clearance(file, &format!("{field}.side_clearance"), v)
                })?,
            field,
        });
    }
    floor(file, &mut out)?;
    Ok((out, many))
}

/// A `[[feature]]` name: printable, not empty, without `@`, unique.
fn feature_name(file: &str, field: &str, n: &str, before: &[Draft]) -> Result<String, Error> {
    let at = format!("{field}.name");
    if n.trim().is_empty() {
        return Err(Error::task(file, at, "is empty"));
    }
    if !printable(n) || n.contains('@') {
        return Err(Error::task(
            file,
            at,
            format!("{n:?} must be printable and without `@` (which joins a face to its feature: face@{n})"),
        ));
    }
    if let Some(d) = before.iter().find(|d| d.name.as_deref() == Some(n)) {
        return Err(Error::task(
            file,
            at,
            format!("duplicate feature name \"{n}\" (also {})", d.field),
        ));
    }
    Ok(n.to_string())
}

/// One floor for all: every height given puts it at the same `z`, and a
/// feature without a height stands on it (its height filled in).
fn floor(file: &str, drafts: &mut [Draft]) -> Result<(), Error> {
    let Some((first, z)) = drafts
        .iter()
        .find_map(|d| d.height.map(|h| (d.field.clone(), d.position[1] - h)))
    else {
        return Ok(());
    };
    let scale = drafts
        .iter()
        .map(|d| d.position[1].abs())
        .fold(1.0, f64::max);
    for d in drafts.iter_mut() {
        match d.height {
            Some(h) if (d.position[1] - h - z).abs() > 1e-9 * scale => {
                return Err(Error::task(
                    file,
                    format!("{}.height", d.field),
                    format!(
                        "puts the floor at z = {} mm, but {first} puts it at z = {} mm: all features stand on one floor",
                        limits::show(d.position[1] - h),
                        limits::show(z)
                    ),
                ));
            }
            Some(_) => {}
            None if d.position[1] - z <= 0.0 => {
                return Err(Error::task(
                    file,
                    format!("{}.position", d.field),
                    format!(
                        "its top (z = {} mm) is not above the floor {first} sets (z = {} mm)",
                        limits::show(d.position[1]),
                        limits::show(z)
                    ),
                ));
            }
            None => d.height = Some(d.position[1] - z),
        }
    }
    Ok(())
}

impl Draft {
    /// The feature, `width` mm wide when the file gives none.
    pub fn feature(&self, default_width: f64) -> Feature {
        Feature {
            kind: self.kind,
            name: self.name.clone(),
            position: self.position,
            width: self.width.unwrap_or(default_width),
            width_given: self.width.is_some(),
            depth: self.depth,
            height: self.height,
            friction: self.friction_range,
            side_clearance: self.side_clearance,
        }
    }

    /// Whether the explicit pusher `sec` rests on this feature (it names no
    /// feature, or this one).
    pub fn carries(&self, sec: &PusherSection) -> bool {
        sec.feature.is_none() || sec.feature == self.name
    }
}

/// Every explicit pusher that names a feature names one of the task's
/// (`[[feature]]` only); no explicit name holds `@` when the names get a
/// feature's.
pub(super) fn check_pusher_features(
    file: &str,
    pushers: &[PusherSection],
    drafts: &[Draft],
    many: bool,
) -> Result<(), Error> {
    for (i, sec) in pushers.iter().enumerate() {
        if many && sec.name.contains('@') {
            return Err(Error::task(
                file,
                format!("pusher[{i}].name"),
                format!(
                    "\"{}\" holds `@`, which joins a face to its feature: name the face, and give `feature = \"…\"` to put it on one feature only",
                    sec.name
                ),
            ));
        }
        let Some(f) = &sec.feature else { continue };
        if !many {
            return Err(Error::task(
                file,
                format!("pusher[{i}].feature"),
                format!("names feature \"{f}\", but the task has one [feature] table, on which every pusher rests; give [[feature]] tables, each with a name, for several"),
            ));
        }
        if !drafts.iter().any(|d| d.name.as_deref() == Some(f.as_str())) {
            let names: Vec<String> = drafts
                .iter()
                .filter_map(|d| d.name.as_ref().map(|n| format!("\"{n}\"")))
                .collect();
            return Err(Error::task(
                file,
                format!("pusher[{i}].feature"),
                format!(
                    "\"{f}\" is not a feature of the task; the features are {}",
                    names.join(", ")
                ),
            ));
        }
    }
    Ok(())
}

/// The length of the longest line pusher, mm (0 without one): a feature's
/// default width.
pub(super) fn longest_line(pushers: &[Pusher]) -> f64 {
    pushers.iter().map(Pusher::length).fold(0.0, f64::max)
}

/// Every pusher on every feature, each trimmed to its feature's width
/// ([`rest_on_ledge`]), and the features with their default widths.
pub(super) fn pushers_on_features(
    file: &str,
    raw: &TaskFile,
    object: &ObjectModel,
    drafts: &[Draft],
    many: bool,
) -> Result<(Vec<Pusher>, Vec<Feature>), Error> {
    let mut all: Vec<Pusher> = Vec::new();
    let mut features = Vec::with_capacity(drafts.len());
    for (k, d) in drafts.iter().enumerate() {
        let on: Vec<usize> = (0..raw.pusher.len())
            .filter(|&i| d.carries(&raw.pusher[i]))
            .collect();
        let mine = super::validate::pushers(file, raw, &on, object, d)?;
        let feature = d.feature(longest_line(&mine).max(1.0));
        let mine = match d.width {
            Some(w) => rest_on_ledge(file, mine, w, d.side_clearance, object)?,
            None => mine,
        };
        let suffix = |p: Pusher| match (&d.name, many) {
            (Some(n), true) => {
                let name = format!("{}@{n}", p.name());
                p.with_name(name)
            }
            _ => p,
        };
        all.extend(mine.into_iter().map(|p| suffix(p).on_feature(k)));
        if all.len() > limits::MAX_PUSHERS {
            return Err(Error::task(
                file,
                "feature",
                format!(
                    "the faces on {} features make more than {} pushers, the most supported: give fewer features or fewer faces",
                    k + 1,
                    limits::MAX_PUSHERS
                ),
            ));
        }
        features.push(feature);
    }
    Ok((all, features))
}

/// A line pusher longer than the ledge is wide rests on part of its face:
/// the ledge-wide stretch nearest the one centred under the centre of mass
/// (clamped to the face) that keeps the rest of the object `side_clearance`
/// off the ledge's sides ([`crate::model::ledge_stretch_start`]), whose
/// ends become the pusher's contacts and friction cone (docs/design.md §7).
fn rest_on_ledge(
    file: &str,
    pushers: Vec<Pusher>,
    width: f64,
    side_clearance: f64,
    object: &ObjectModel,
) -> Result<Vec<Pusher>, Error> {
    let tol = 1e-6 * object.polygon.diameter();
    pushers
        .into_iter()
        .map(|p| {
            let crate::contact::PusherGeometry::Line { a, b } = *p.geometry() else {
                return Ok(p);
            };
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = d[0].hypot(d[1]);
            if len <= width + 1e-9 {
                return Ok(p);
            }
            let t = [d[0] / len, d[1] / len];
            let s0 = crate::model::ledge_stretch_start(
                object.polygon.vertices(),
                [a, b],
                p.normal(),
                width,
                side_clearance,
                object.center_of_mass,
                tol,
            );
            let at = |s: f64| [a[0] + s * t[0], a[1] + s * t[1]];
            Pusher::line(
                p.name().to_string(),
                at(s0),
                at(s0 + width),
                p.friction(),
                object.characteristic_length,
            )
            .map(|q| match p.friction_range() {
                Some(r) => q.with_friction_range(r),
                None => q,
            })
            .map_err(|e| Error::task(file, format!("pusher \"{}\"", p.name()), e.to_string()))
        })
        .collect()
}
