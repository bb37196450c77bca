//! Task files: the TOML format ([`mod@file`]) and its validation into a [`Task`]
//! that the mechanics and the planner can trust.

mod error;
pub mod file;

pub use error::TaskError;

use crate::contact::{FingerLimitSurface, GravityBalance, Pusher, PusherGeometry};
use crate::dynamics::PhysicalParameters;
use crate::geometry::{Polygon, PolygonError};
use crate::planner::PlannerSettings;
use crate::se2::{Metric, Pose};
use file::{PusherSection, TaskFile};
use std::path::Path;

/// Default pressure constant `c` of a uniformly pressed circular pad.
pub const DEFAULT_PRESSURE_CONSTANT: f64 = 0.6;
/// Default goal position tolerance, mm.
pub const DEFAULT_POSITION_TOLERANCE: f64 = 0.5;
/// Default goal angle tolerance, degrees.
pub const DEFAULT_ANGLE_TOLERANCE_DEG: f64 = 0.5;

/// The held object.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectModel {
    /// Its cross-section in the grasp plane, in O.
    pub polygon: Polygon,
    /// Centre of mass `c` in O, mm.
    pub center_of_mass: [f64; 2],
    /// Whether the task gave the centre of mass (else the area centroid).
    pub center_of_mass_given: bool,
    /// Mass, kg.
    pub mass: Option<f64>,
    /// `L` of the metric, mm.
    pub characteristic_length: f64,
    /// Whether the task gave `L` (else the radius of gyration about `c`).
    pub characteristic_length_given: bool,
    /// Thickness between the jaws, mm.
    pub thickness: Option<f64>,
}

/// The finger pads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fingers {
    /// Pad radius `r`, mm.
    pub radius: f64,
    /// Pressure constant `c`.
    pub pressure_constant: f64,
    /// Finger friction `μ_c`.
    pub friction: Option<f64>,
    /// Grasp force `N`, newtons.
    pub grasp_force: Option<f64>,
}

impl Fingers {
    /// The pads' limit surface.
    pub fn limit_surface(&self) -> FingerLimitSurface {
        FingerLimitSurface::new(self.radius, self.pressure_constant)
    }
}

/// A validated task.
#[derive(Debug, Clone)]
pub struct Task {
    /// Task name.
    pub name: String,
    /// Where it was read from (for messages).
    pub source: String,
    /// The object.
    pub object: ObjectModel,
    /// The pads.
    pub fingers: Fingers,
    /// All pushers, in file order (balanced or not).
    pub pushers: Vec<Pusher>,
    /// Start configuration `q = pose_g_o`.
    pub start: Pose,
    /// Goal configuration.
    pub goal: Pose,
    /// Goal position tolerance, mm.
    pub position_tolerance: f64,
    /// Goal angle tolerance, radians.
    pub angle_tolerance: f64,
    /// The `[planner]` settings (defaults where the file is silent).
    pub planner: PlannerSettings,
    /// The `[feature]` as written: position and width of the ledge.
    pub feature_position: Option<[f64; 2]>,
    /// Ledge width, mm, as written.
    pub feature_width: Option<f64>,
}

/// Pad fit at one configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadFit {
    /// Finger centre in O.
    pub finger_center: [f64; 2],
    /// Distance from the pad's rim to the object's boundary, mm (negative
    /// when the pad leaves the object).
    pub clearance: f64,
}

impl PadFit {
    /// Whether the whole pad disk is on the object.
    pub fn fits(&self) -> bool {
        self.clearance >= -GEOMETRY_TOLERANCE
    }
}

/// Absolute tolerance (mm) for pad fit.
pub const GEOMETRY_TOLERANCE: f64 = 1e-9;

fn finite(file: &str, field: &str, v: &[f64]) -> Result<(), TaskError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(TaskError::new(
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

fn positive(file: &str, field: &str, v: f64, unit: &str) -> Result<f64, TaskError> {
    finite(file, field, &[v])?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(TaskError::new(
            file,
            field,
            format!("must be > 0{unit}, got {v}"),
        ))
    }
}

fn non_negative(file: &str, field: &str, v: f64) -> Result<f64, TaskError> {
    finite(file, field, &[v])?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(TaskError::new(
            file,
            field,
            format!("is negative ({v}); it must be >= 0"),
        ))
    }
}

impl Task {
    /// Reads and validates a task file.
    pub fn load(path: &Path) -> Result<Task, TaskError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| TaskError::new(&name, "", format!("cannot read the file: {e}")))?;
        Task::from_toml_str(&text, &name)
    }

    /// Parses and validates a task from TOML text; `source` names it in
    /// messages.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Task, TaskError> {
        let raw: TaskFile = toml::from_str(text).map_err(|e| {
            TaskError::new(source, "", e.to_string().trim_end().replace('\n', "\n  "))
        })?;
        Task::validate(raw, source)
    }

    /// Validates a parsed task file.
    pub fn validate(raw: TaskFile, file: &str) -> Result<Task, TaskError> {
        if raw.name.trim().is_empty() {
            return Err(TaskError::new(file, "name", "is empty"));
        }
        // Object.
        let polygon = Polygon::new(raw.object.polygon.clone()).map_err(|e| {
            let field = match e {
                PolygonError::NonFinite(i) => format!("object.polygon[{i}]"),
                _ => "object.polygon".to_string(),
            };
            TaskError::new(file, field, format!("the polygon {e}"))
        })?;
        let (com, com_given) = match raw.object.center_of_mass {
            Some(c) => {
                finite(file, "object.center_of_mass", &c)?;
                (c, true)
            }
            None => (polygon.centroid(), false),
        };
        let mass = raw
            .object
            .mass
            .map(|m| positive(file, "object.mass", m, " kg"))
            .transpose()?;
        let (length, length_given) = match raw.object.characteristic_length {
            Some(l) => (
                positive(file, "object.characteristic_length", l, " mm")?,
                true,
            ),
            None => (polygon.radius_of_gyration(com), false),
        };
        let thickness = raw
            .object
            .thickness
            .map(|t| positive(file, "object.thickness", t, " mm"))
            .transpose()?;
        let object = ObjectModel {
            polygon,
            center_of_mass: com,
            center_of_mass_given: com_given,
            mass,
            characteristic_length: length,
            characteristic_length_given: length_given,
            thickness,
        };

        // Fingers.
        let f = &raw.fingers;
        let radius = positive(file, "fingers.radius", f.radius, " mm")?;
        let c = match f.pressure_constant {
            Some(c) => {
                positive(file, "fingers.pressure_constant", c, "")?;
                if c > 1.0 {
                    return Err(TaskError::new(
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
        let fingers = Fingers {
            radius,
            pressure_constant: c,
            friction,
            grasp_force,
        };

        // Pushers.
        if raw.pusher.is_empty() {
            return Err(TaskError::new(
                file,
                "pusher",
                "no [[pusher]] given; a task needs at least one",
            ));
        }
        let mut pushers: Vec<Pusher> = Vec::with_capacity(raw.pusher.len());
        for (i, sec) in raw.pusher.iter().enumerate() {
            let p = validate_pusher(file, i, sec, &object)?;
            if let Some(j) = pushers.iter().position(|q| q.name() == p.name()) {
                return Err(TaskError::new(
                    file,
                    format!("pusher[{i}].name"),
                    format!("duplicate pusher name \"{}\" (also pusher[{j}])", p.name()),
                ));
            }
            pushers.push(p);
        }

        // Start, goal, tolerances.
        let t = &raw.task;
        finite(file, "task.start", &t.start)?;
        finite(file, "task.goal", &t.goal)?;
        let start = Pose::from_mm_deg(t.start);
        let goal = Pose::from_mm_deg(t.goal);
        let position_tolerance = match t.position_tolerance {
            Some(v) => positive(file, "task.position_tolerance", v, " mm")?,
            None => DEFAULT_POSITION_TOLERANCE,
        };
        let angle_tolerance = match t.angle_tolerance {
            Some(v) => positive(file, "task.angle_tolerance", v, " deg")?,
            None => DEFAULT_ANGLE_TOLERANCE_DEG,
        }
        .to_radians();

        let planner = match raw.planner {
            None => PlannerSettings::default(),
            Some(table) => {
                let settings: PlannerSettings =
                    table.try_into().map_err(|e: toml::de::Error| {
                        TaskError::new(file, "planner", e.message().trim_end().to_string())
                    })?;
                settings
                    .validate()
                    .map_err(|(field, problem)| TaskError::new(file, field, problem))?;
                settings
            }
        };
        let (feature_position, feature_width) = match &raw.feature {
            None => (None, None),
            Some(f) => {
                if let Some(p) = f.position {
                    finite(file, "feature.position", &p)?;
                }
                let w = f
                    .width
                    .map(|w| positive(file, "feature.width", w, " mm"))
                    .transpose()?;
                (f.position, w)
            }
        };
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
            planner,
            feature_position,
            feature_width,
        };
        for (field, q) in [("task.start", start), ("task.goal", goal)] {
            let fit = task.pad_fit(q);
            if !fit.fits() {
                return Err(TaskError::new(
                    file,
                    field,
                    format!(
                        "the finger pad (radius {} mm) centred at ({:.3}, {:.3}) mm in the object frame does not fit inside the object: it crosses the boundary by {:.3} mm",
                        radius,
                        fit.finger_center[0],
                        fit.finger_center[1],
                        -fit.clearance
                    ),
                ));
            }
        }
        Ok(task)
    }

    /// The planner's metric, with this task's `L`.
    pub fn metric(&self) -> Metric {
        Metric::new(self.object.characteristic_length)
    }

    /// The pads' limit surface.
    pub fn limit_surface(&self) -> FingerLimitSurface {
        self.fingers.limit_surface()
    }

    /// Pad fit at configuration `q`.
    pub fn pad_fit(&self, q: Pose) -> PadFit {
        let p = q.finger_center();
        PadFit {
            finger_center: p,
            clearance: self.object.polygon.disk_clearance(p, self.fingers.radius),
        }
    }

    /// Tolerance (mm) for gravity balance: relative 1e-9 of the object size.
    pub fn balance_tolerance(&self) -> f64 {
        1e-9 * self.object.polygon.diameter()
    }

    /// Gravity balance of pusher `j`.
    pub fn balance(&self, j: usize) -> GravityBalance {
        self.pushers[j].gravity_balance(self.object.center_of_mass, self.balance_tolerance())
    }

    /// Indices of the gravity-balanced pushers: those robust planning uses.
    pub fn usable_pushers(&self) -> Vec<usize> {
        (0..self.pushers.len())
            .filter(|&j| self.balance(j).balanced)
            .collect()
    }

    /// Warnings about the task: pushers left out of robust planning.
    pub fn warnings(&self) -> Vec<String> {
        (0..self.pushers.len())
            .filter_map(|j| {
                let b = self.balance(j);
                (!b.balanced).then(|| {
                    format!(
                        "pusher \"{}\" is not gravity-balanced ({}); it is left out of robust planning",
                        self.pushers[j].name(),
                        describe_balance(&self.pushers[j], b)
                    )
                })
            })
            .collect()
    }

    /// Mass, grasp force and finger friction, when the task gives all three.
    pub fn physical_parameters(&self) -> Option<PhysicalParameters> {
        Some(PhysicalParameters {
            mass: self.object.mass?,
            grasp_force: self.fingers.grasp_force?,
            finger_friction: self.fingers.friction?,
        })
    }
}

/// A sentence on a pusher's gravity balance.
pub fn describe_balance(p: &Pusher, b: GravityBalance) -> String {
    match (p.geometry(), b.balanced) {
        (PusherGeometry::Line { .. }, true) => format!(
            "the line through the centre of mass along the normal crosses the segment {:.3} mm from its nearer end",
            b.offset
        ),
        (PusherGeometry::Line { .. }, false) => format!(
            "the line through the centre of mass along the normal misses the segment by {:.3} mm",
            -b.offset
        ),
        (PusherGeometry::Point { .. }, true) => {
            "the centre of mass lies on the line through the point along the normal".to_string()
        }
        (PusherGeometry::Point { .. }, false) => format!(
            "the centre of mass is {:.3} mm off the line through the point along the normal",
            -b.offset
        ),
    }
}

/// Whether edges of `polygon` on the line of `a → b`, running the same way
/// (or the opposite way), cover the whole segment within `tol` mm.
fn segment_coverage(polygon: &Polygon, a: [f64; 2], b: [f64; 2], tol: f64, same_way: bool) -> bool {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
    let u = [d[0] / len, d[1] / len];
    let along = |p: [f64; 2]| (p[0] - a[0]) * u[0] + (p[1] - a[1]) * u[1];
    let off = |p: [f64; 2]| ((p[0] - a[0]) * u[1] - (p[1] - a[1]) * u[0]).abs();
    let mut spans: Vec<(f64, f64)> = polygon
        .edges()
        .filter(|(e0, e1)| off(*e0) <= tol && off(*e1) <= tol)
        .filter_map(|(e0, e1)| {
            let (t0, t1) = (along(e0), along(e1));
            (if same_way { t1 > t0 } else { t1 < t0 }).then(|| (t0.min(t1), t0.max(t1)))
        })
        .collect();
    spans.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut reached = 0.0;
    for (lo, hi) in spans {
        if lo > reached + tol {
            break;
        }
        reached = f64::max(reached, hi);
    }
    reached >= len - tol
}

fn validate_pusher(
    file: &str,
    i: usize,
    sec: &PusherSection,
    object: &ObjectModel,
) -> Result<Pusher, TaskError> {
    let label = if sec.name.trim().is_empty() {
        return Err(TaskError::new(
            file,
            format!("pusher[{i}].name"),
            "is empty",
        ));
    } else {
        format!("pusher[{i}] \"{}\"", sec.name)
    };
    let field = |f: &str| format!("{label}.{f}");
    let mu = non_negative(file, &field("friction"), sec.friction)?;
    let polygon = &object.polygon;
    let tol = 1e-6 * polygon.diameter();
    let scale = object.characteristic_length;
    match (sec.a, sec.b, sec.point, sec.normal) {
        (Some(a), Some(b), None, None) => {
            finite(file, &field("a"), &a)?;
            finite(file, &field("b"), &b)?;
            if a == b {
                return Err(TaskError::new(
                    file,
                    field("b"),
                    "equals a (a line pusher needs two distinct endpoints)",
                ));
            }
            for (name, s) in [("a", a), ("b", b)] {
                let (d, k) = polygon.distance_to_boundary(s);
                if d > tol {
                    return Err(TaskError::new(
                        file,
                        field(name),
                        format!(
                            "({}, {}) is not on the object's boundary (nearest: edge {k}, {d:.4} mm away)",
                            s[0], s[1]
                        ),
                    ));
                }
            }
            // The segment must lie along the boundary, in the polygon's
            // order: covered by edges on its line (one edge, or several
            // collinear ones) running the same way.
            let coverage = |same_way: bool| segment_coverage(polygon, a, b, tol, same_way);
            if !coverage(true) {
                let problem = if coverage(false) {
                    "the normal points out of the object: a → b runs against the polygon's counter-clockwise order; swap a and b"
                        .to_string()
                } else {
                    "the segment a → b leaves the boundary; a line pusher must lie along an edge of the polygon (or along collinear neighbouring edges)".to_string()
                };
                return Err(TaskError::new(file, label.clone(), problem));
            }
            Pusher::line(sec.name.clone(), a, b, mu, scale)
                .map_err(|e| TaskError::new(file, label.clone(), e.to_string()))
        }
        (None, None, Some(s), Some(n)) => {
            finite(file, &field("point"), &s)?;
            finite(file, &field("normal"), &n)?;
            let (d, k) = polygon.distance_to_boundary(s);
            if d > tol {
                return Err(TaskError::new(
                    file,
                    field("point"),
                    format!(
                        "({}, {}) is not on the object's boundary (nearest: edge {k}, {d:.4} mm away)",
                        s[0], s[1]
                    ),
                ));
            }
            let len = (n[0] * n[0] + n[1] * n[1]).sqrt();
            if len == 0.0 {
                return Err(TaskError::new(file, field("normal"), "is the zero vector"));
            }
            let nu = [n[0] / len, n[1] / len];
            // Into the object: every edge through the point has it on its
            // inner side, and a small step along it enters the polygon.
            let mut into = true;
            for (e0, e1) in polygon.edges() {
                if crate::geometry::segment_distance(s, e0, e1) <= tol {
                    let t = [e1[0] - e0[0], e1[1] - e0[1]];
                    let inward = [-t[1], t[0]];
                    let interior = crate::geometry::segment_distance(s, e0, e0) > tol
                        && crate::geometry::segment_distance(s, e1, e1) > tol;
                    if interior && inward[0] * nu[0] + inward[1] * nu[1] <= 0.0 {
                        into = false;
                    }
                }
            }
            let eps = 1e-4 * polygon.diameter();
            if !polygon.contains([s[0] + eps * nu[0], s[1] + eps * nu[1]]) {
                into = false;
            }
            if !into {
                return Err(TaskError::new(
                    file,
                    field("normal"),
                    format!(
                        "({}, {}) points out of the object; give the inward normal",
                        n[0], n[1]
                    ),
                ));
            }
            Pusher::point(sec.name.clone(), s, n, mu, scale)
                .map_err(|e| TaskError::new(file, label.clone(), e.to_string()))
        }
        _ => Err(TaskError::new(
            file,
            label.clone(),
            "give either a and b (a line pusher) or point and normal (a point pusher)",
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPLIT_FACE: &str = r#"
name = "split-face"
[object]
polygon = [[-50,-12.5],[0,-12.5],[50,-12.5],[50,12.5],[-50,12.5]]
[fingers]
radius = 8.0
[[pusher]]
name = "bottom"
a = [-50, -12.5]
b = [50, -12.5]
friction = 0.2
[task]
start = [0, 0, 0]
goal = [0, 3, 0]
"#;

    #[test]
    fn line_pusher_may_span_collinear_edges() {
        let t = Task::from_toml_str(SPLIT_FACE, "split.toml").unwrap();
        assert_eq!(t.pushers[0].normal(), [0.0, 1.0]);
    }

    #[test]
    fn line_pusher_must_stay_on_the_boundary() {
        let text = SPLIT_FACE.replace("b = [50, -12.5]", "b = [50, 12.5]");
        let e = Task::from_toml_str(&text, "x.toml").unwrap_err();
        assert!(e.problem.contains("leaves the boundary"), "{e}");
        let text = SPLIT_FACE.replace(
            "a = [-50, -12.5]\nb = [50, -12.5]",
            "a = [50, -12.5]\nb = [-50, -12.5]",
        );
        let e = Task::from_toml_str(&text, "x.toml").unwrap_err();
        assert!(e.problem.contains("swap a and b"), "{e}");
    }

    #[test]
    fn default_centre_of_mass_and_length_follow_the_polygon() {
        let t = Task::from_toml_str(SPLIT_FACE, "split.toml").unwrap();
        assert!(!t.object.center_of_mass_given && !t.object.characteristic_length_given);
        let k = ((100.0f64.powi(2) + 25.0f64.powi(2)) / 12.0).sqrt();
        assert!((t.object.characteristic_length - k).abs() < 1e-9);
        assert_eq!(t.planner, PlannerSettings::default());
    }
}
