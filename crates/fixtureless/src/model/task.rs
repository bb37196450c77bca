//! The validated task: the object, the pads, the pushers, start and goal,
//! and the ledge it is executed against. Every value here has been checked
//! (by [`crate::io::task_file`] for files); the mechanics and the planner
//! trust it.

use super::feature::Feature;
use super::goal::GoalRegion;
use crate::contact::{FingerLimitSurface, GravityBalance, Pusher, PusherGeometry};
use crate::dynamics::PhysicalParameters;
use crate::geometry::Polygon;
use crate::se2::{Metric, Pose};

/// Default pressure constant `c` of a uniformly pressed circular pad.
pub const DEFAULT_PRESSURE_CONSTANT: f64 = 0.6;
/// Default goal position tolerance, mm.
pub const DEFAULT_POSITION_TOLERANCE: f64 = 0.5;
/// Default goal angle tolerance, degrees.
pub const DEFAULT_ANGLE_TOLERANCE_DEG: f64 = 0.5;
/// Absolute tolerance (mm) for pad fit.
pub const GEOMETRY_TOLERANCE: f64 = 1e-9;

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
    /// Goal configuration (for a goal region: its pose where the pad fits
    /// nearest the region's centre, planned towards).
    pub goal: Pose,
    /// `[task] goal_region`: any pose of this box will do (with the
    /// tolerances); `None` for a goal pose.
    pub goal_box: Option<super::GoalBox>,
    /// Goal position tolerance, mm.
    pub position_tolerance: f64,
    /// Goal angle tolerance, radians.
    pub angle_tolerance: f64,
    /// The features the pushers rest on (at least one): the `[feature]`
    /// table, or each `[[feature]]`, with defaults filled in. Each pusher
    /// names its own ([`Pusher::feature`]).
    pub features: Vec<Feature>,
    /// How far (rad) gravity may be off its planned direction in the
    /// gripper frame (`[uncertainty] orientation_error`; 0 when not given):
    /// a pusher is usable robustly only if it tolerates this much
    /// ([`Task::orientation_tolerance`]).
    pub orientation_error: f64,
    /// `[uncertainty]`'s parameter ranges (for box cones).
    pub uncertainty: Uncertainty,
}

/// `[uncertainty]`'s parameter ranges, each `[low, high]` when given.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Uncertainty {
    /// Object mass, kg.
    pub mass: Option<[f64; 2]>,
    /// Grasp force, N.
    pub grasp_force: Option<[f64; 2]>,
    /// Finger friction.
    pub finger_friction: Option<[f64; 2]>,
}

impl Uncertainty {
    /// The box, when all three ranges are given; else the field of the
    /// first missing one.
    pub fn parameter_box(&self) -> Result<crate::dynamics::ParameterBox, &'static str> {
        Ok(crate::dynamics::ParameterBox {
            mass: self.mass.ok_or("uncertainty.mass")?,
            grasp_force: self.grasp_force.ok_or("uncertainty.grasp_force")?,
            finger_friction: self.finger_friction.ok_or("uncertainty.finger_friction")?,
        })
    }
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

impl Task {
    /// The goal region: the goal pose within the task's tolerances.
    pub fn goal_region(&self) -> GoalRegion {
        GoalRegion::new(self.goal, self.position_tolerance, self.angle_tolerance)
            .with_bounds(self.goal_box)
    }

    /// The same task with another goal (mm, rad), a pose (a goal region is
    /// dropped). The pad need not fit there: the planner then reports an
    /// invalid goal.
    pub fn with_goal(&self, goal: Pose) -> Task {
        Task {
            goal,
            goal_box: None,
            ..self.clone()
        }
    }

    /// The same task with the goal region `b` (a goal pose is dropped),
    /// planned towards its pose where the pad fits nearest its centre;
    /// `None` when the pad fits at no pose of it
    /// ([`Task::region_pose`]).
    pub fn with_goal_region(&self, b: super::GoalBox) -> Option<Task> {
        Some(Task {
            goal: self.region_pose(&b)?,
            goal_box: Some(b),
            ..self.clone()
        })
    }

    /// A goal region's pose where the pad fits nearest its centre, on a
    /// 9 × 9 × 9 grid of the box in the task's metric (the centre itself
    /// when the pad fits there); `None` when it fits at none.
    pub fn region_pose(&self, b: &super::GoalBox) -> Option<Pose> {
        const GRID: usize = 9;
        let centre = b.centre();
        if self.pad_fit(centre).fits() {
            return Some(centre);
        }
        let metric = self.metric();
        let at = |r: [f64; 2], k: usize| r[0] + (r[1] - r[0]) * k as f64 / (GRID - 1) as f64;
        let mut best: Option<(f64, Pose)> = None;
        for i in 0..GRID {
            for j in 0..GRID {
                for k in 0..GRID {
                    let q = Pose::new(at(b.x, i), at(b.z, j), at(b.theta, k));
                    let d = metric.distance(q, centre);
                    if best.is_none_or(|(bd, _)| d < bd) && self.pad_fit(q).fits() {
                        best = Some((d, q));
                    }
                }
            }
        }
        best.map(|(_, q)| q)
    }

    /// The index of the pusher called `name`.
    pub fn pusher_index(&self, name: &str) -> Option<usize> {
        self.pushers.iter().position(|p| p.name() == name)
    }

    /// The feature pusher `p` rests on.
    pub fn feature_of(&self, p: &Pusher) -> &Feature {
        &self.features[p.feature()]
    }

    /// The floor's height, world `z`, mm, when a feature's height gives it
    /// (every feature with a height puts it at the same place).
    pub fn floor(&self) -> Option<f64> {
        self.features.iter().find_map(Feature::floor)
    }

    /// The features the fingers must stay out of ([`Feature::blocks_fingers`]).
    pub fn finger_blocking_features(&self) -> Vec<Feature> {
        self.features
            .iter()
            .filter(|f| f.blocks_fingers(self.object.thickness))
            .cloned()
            .collect()
    }

    /// The highest top of the features, world `z`, mm: what a transfer
    /// lifts the object clear of.
    pub fn highest_top(&self) -> f64 {
        self.features
            .iter()
            .map(Feature::top)
            .fold(f64::NEG_INFINITY, f64::max)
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

    /// Indices of the pushers the feature can provide
    /// ([`super::not_provided`]): those any planning may use.
    pub fn provided_pushers(&self) -> Vec<usize> {
        (0..self.pushers.len())
            .filter(|&j| super::not_provided(self, j).is_none())
            .collect()
    }

    /// Indices of the pushers robust planning uses: gravity-balanced and
    /// provided by the feature.
    pub fn usable_pushers(&self) -> Vec<usize> {
        (0..self.pushers.len())
            .filter(|&j| self.is_usable(j))
            .collect()
    }

    /// Whether robust planning may use pusher `j`: gravity-balanced within
    /// the orientation error, and provided by its feature.
    pub fn is_usable(&self, j: usize) -> bool {
        self.balance(j).balanced
            && self.tolerates_orientation_error(j)
            && super::not_provided(self, j).is_none()
    }

    /// The largest orientation error (rad) pusher `j` tolerates while
    /// balancing gravity alone, or `None` when it does not balance it
    /// ([`Pusher::orientation_tolerance`], exact).
    pub fn orientation_tolerance(&self, j: usize) -> Option<f64> {
        self.pushers[j].orientation_tolerance(self.object.center_of_mass, self.balance_tolerance())
    }

    /// Whether pusher `j` balances gravity for every orientation within the
    /// task's `orientation_error`.
    pub fn tolerates_orientation_error(&self, j: usize) -> bool {
        self.orientation_error == 0.0
            || self
                .orientation_tolerance(j)
                .is_some_and(|d| d >= self.orientation_error - 1e-12)
    }

    /// Warnings about the task: pushers left out of planning. More than
    /// [`WARNINGS_NAMED_ONE_BY_ONE`] pushers left out for one reason (the
    /// faces of a curved, imported outline) make one warning naming them
    /// all; `check` says why for each.
    pub fn warnings(&self) -> Vec<String> {
        // (reason kind, pusher name, sentence), in pusher order.
        let mut found: Vec<(usize, String, String)> = Vec::new();
        for j in 0..self.pushers.len() {
            let name = self.pushers[j].name();
            if let Some(why) = super::not_provided(self, j) {
                found.push((0, name.to_string(), format!(
                    "pusher \"{name}\" cannot rest on the feature ({why}); it is left out of planning"
                )));
                continue;
            }
            let b = self.balance(j);
            if !b.balanced {
                found.push((1, name.to_string(), format!(
                    "pusher \"{name}\" is not gravity-balanced ({}); it is left out of robust planning",
                    describe_balance(&self.pushers[j], b)
                )));
                continue;
            }
            if !self.tolerates_orientation_error(j) {
                found.push((2, name.to_string(), format!(
                    "pusher \"{name}\" balances gravity only within {:.3}° of its planned direction, less than the task's orientation error of {:.3}°; it is left out of robust planning",
                    self.orientation_tolerance(j).unwrap_or(0.0).to_degrees(),
                    self.orientation_error.to_degrees()
                )));
            }
        }
        let summary = [
            "cannot rest on the feature; they are left out of planning",
            "are not gravity-balanced; they are left out of robust planning",
            "do not balance gravity over the task's orientation error; they are left out of robust planning",
        ];
        let mut out = Vec::new();
        for (kind, what) in summary.iter().enumerate() {
            let of_kind: Vec<&(usize, String, String)> =
                found.iter().filter(|f| f.0 == kind).collect();
            if of_kind.len() <= WARNINGS_NAMED_ONE_BY_ONE {
                out.extend(of_kind.iter().map(|f| f.2.clone()));
            } else {
                let names: Vec<String> = of_kind.iter().map(|f| format!("\"{}\"", f.1)).collect();
                out.push(format!(
                    "{} pushers {what} (`check` says why for each): {}",
                    names.len(),
                    names.join(", ")
                ));
            }
        }
        out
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

/// How many pushers left out for one reason are warned of one by one; more
/// make one warning ([`Task::warnings`]).
pub const WARNINGS_NAMED_ONE_BY_ONE: usize = 3;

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
