//! Execution in the world (docs/design.md §7): a plan in the grasp becomes
//! the gripper's motion against a fixed ledge.
//!
//! World frame W: `x` right, `z` up, gravity `−z`, the same `θ_y`
//! convention. The ledge's top surface is `z = z_F` with its top centre at
//! the feature position `F`.
//!
//! - **Pushes** ([`placement`]). While pusher `j` is in use the object does
//!   not move in the world: `g_WO,j` turns `n_j` to `+z` (`cos φ_j = n_z`,
//!   `sin φ_j = −n_x`) and puts the pusher's contact midpoint on `F`. The
//!   gripper follows `g_WG = g_WO,j · q⁻¹` as the plan's configuration `q`
//!   moves.
//! - **Transfers** ([`transfer`]: the approach and every change of pusher):
//!   lift along `+z` until the object, turning about the gripper origin,
//!   clears the ledge by the clearance at every instant of the turn; turn
//!   and shift at that height to above the next contact; descend along `−z`
//!   ending exactly at contact. The push that follows starts along its own
//!   twist (the in-cone preload), never with a straight-down overshoot.
//! - **Timing** (`timing.rs`). Every segment starts and ends at rest with a
//!   smoothstep profile `s(τ) = 3τ² − 2τ³` (peak speed 1.5× the mean); its
//!   duration is set by the slower of the translation and rotation limits.

pub mod placement;
mod timing;
pub mod transfer;

pub use crate::model::Feature;
pub use placement::object_pose_on_feature;

use crate::error::Error;
use crate::limits;
use crate::model::Plan;
use crate::se2::Pose;
use crate::verify::VerifiedPlan;
use serde::Serialize;

/// The phase of motion arriving at a waypoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// From the start state to just above the first contact.
    Approach,
    /// Down along `−z` to contact.
    Descend,
    /// Pushing: object still, gripper moving.
    Push,
    /// Up along `+z` off the ledge.
    Lift,
    /// Turning and shifting at the lift height.
    Turn,
}

/// Execution settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExecuteSettings {
    /// Gripper origin speed limit, mm/s.
    pub linear_speed: f64,
    /// Gripper rotation speed limit, deg/s.
    pub angular_speed: f64,
    /// Clearance above the ledge during transfers, mm.
    pub clearance: f64,
    /// Largest distance between waypoints along a push, mm.
    pub max_waypoint_distance: f64,
    /// Largest rotation between waypoints along a push, deg.
    pub max_waypoint_angle: f64,
}

impl Default for ExecuteSettings {
    fn default() -> Self {
        ExecuteSettings {
            linear_speed: 5.0,
            angular_speed: 10.0,
            clearance: 10.0,
            max_waypoint_distance: 2.0,
            max_waypoint_angle: 2.0,
        }
    }
}

/// One waypoint of the gripper's motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Waypoint {
    /// Time, s.
    pub t: f64,
    /// The motion arriving here.
    pub phase: Phase,
    /// The pusher that motion serves (the next one, during transfers).
    pub pusher: usize,
    /// The plan step that motion serves (the next one, during transfers).
    pub step: usize,
    /// Gripper pose in the world (angle continuous).
    pub gripper: Pose,
    /// Where the plan expects the object in the world (angle continuous).
    pub object: Pose,
}

/// Whether the grasp alone holds the object during a transfer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransferGrip {
    /// `approach` or `pusher A → pusher B`.
    pub transfer: String,
    /// Lift height above contact, mm.
    pub lift_height: f64,
    /// `1 − sqrt((f/f_max)² + (τ/τ_max)²)` at its worst instant: the weight
    /// and its torque about the pads against the pads' limit surface
    /// (positive: the grasp holds). `None` without mass, grasp force and
    /// finger friction.
    pub grasp_margin: Option<f64>,
    /// `grasp_margin > 0`.
    pub holds: Option<bool>,
    /// The least grasp force (N) with which the grasp alone holds the
    /// object through the transfer, at the task's mass and finger friction:
    /// both ratios of the margin scale as `1/N`, so it is `(1 − margin)·N`.
    /// `None` without mass, grasp force and finger friction.
    pub least_grasp_force: Option<f64>,
    /// The weight's largest lever arm about the pads over the transfer
    /// (mm): what its margin at any mass, grasp force and finger friction
    /// follows from ([`TransferGrip::margin_at`]).
    pub lever_arm: f64,
}

impl TransferGrip {
    /// The grip of transfer `transfer` (lifting `lift_height` mm) whose
    /// weight's largest lever arm about the pads is `lever_arm`, at
    /// `task`'s mass, grasp force and finger friction.
    pub(crate) fn new(
        task: &crate::model::Task,
        transfer: String,
        lift_height: f64,
        lever_arm: f64,
    ) -> Self {
        let grasp_margin = task
            .physical_parameters()
            .map(|prm| transfer::holding_margin(task, &prm, lever_arm));
        let force = task.fingers.grasp_force;
        TransferGrip {
            transfer,
            lift_height,
            grasp_margin,
            holds: grasp_margin.map(|m| m > 0.0),
            least_grasp_force: grasp_margin.zip(force).map(|(m, n)| (1.0 - m) * n),
            lever_arm,
        }
    }

    /// The transfer's grasp margin with the parameters `prm` instead of the
    /// task's (positive: the grasp alone carries it).
    pub fn margin_at(
        &self,
        task: &crate::model::Task,
        prm: &crate::dynamics::PhysicalParameters,
    ) -> f64 {
        transfer::holding_margin(task, prm, self.lever_arm)
    }
}

/// The motion of a plan in the world.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    /// The task's features (each waypoint's pusher rests on one of them:
    /// [`crate::contact::Pusher::feature`]).
    pub features: Vec<Feature>,
    /// The waypoints, the first the start state.
    pub waypoints: Vec<Waypoint>,
    /// Each transfer (the approach first).
    pub transfers: Vec<TransferGrip>,
}

/// A segment of motion: the gripper and object poses along `s ∈ [0, 1]`.
pub(crate) struct Segment<'a> {
    pub phase: Phase,
    pub pusher: usize,
    pub step: usize,
    pub at: Box<dyn Fn(f64) -> (Pose, Pose) + 'a>,
}

impl<'a> Segment<'a> {
    /// A segment in which the gripper carries the object in a fixed grasp
    /// `q` along `gripper(s)`: the object is at `gripper(s) · q`.
    pub fn carried(
        phase: Phase,
        pusher: usize,
        step: usize,
        q: Pose,
        gripper: impl Fn(f64) -> Pose + 'a,
    ) -> Self {
        Segment {
            phase,
            pusher,
            step,
            at: Box::new(move |s| {
                let g = gripper(s);
                (g, g.compose(q))
            }),
        }
    }
}

/// Refuses what cannot be executed: an unsolved or empty plan, speeds and
/// clearance that are not positive.
fn check_inputs(plan: &Plan, settings: &ExecuteSettings) -> Result<(), Error> {
    if !plan.solved {
        return Err(Error::plan(
            "solved",
            "the plan is not solved; only a solved plan can be executed",
        ));
    }
    if plan.steps.is_empty() {
        return Err(Error::plan(
            "steps",
            "the plan has no steps: nothing to execute",
        ));
    }
    let (lo, hi) = limits::SPEED;
    for (field, name, v, lo, hi) in [
        (
            "linear_speed",
            "linear speed",
            settings.linear_speed,
            lo,
            hi,
        ),
        (
            "angular_speed",
            "angular speed",
            settings.angular_speed,
            lo,
            hi,
        ),
        (
            "clearance",
            "clearance",
            settings.clearance,
            0.0,
            limits::MAX_CLEARANCE,
        ),
        (
            "max_waypoint_distance",
            "waypoint distance",
            settings.max_waypoint_distance,
            lo,
            limits::MAX_LENGTH,
        ),
        (
            "max_waypoint_angle",
            "waypoint angle",
            settings.max_waypoint_angle,
            lo,
            limits::MAX_ANGLE_DEG,
        ),
    ] {
        if !v.is_finite() {
            return Err(Error::argument(
                field,
                format!(
                    "the {name} must be a finite number from {lo:e} to {hi:e}, got {}",
                    limits::show(v)
                ),
            ));
        }
        if v <= 0.0 {
            return Err(Error::argument(
                field,
                format!("the {name} must be > 0, got {}", limits::show(v)),
            ));
        }
        if v > hi {
            return Err(Error::argument(
                field,
                format!("the {name} must be at most {hi:e}, got {}", limits::show(v)),
            ));
        }
        if v < lo {
            return Err(Error::argument(
                field,
                format!(
                    "the {name} must be at least {lo:e}, got {}",
                    limits::show(v)
                ),
            ));
        }
    }
    Ok(())
}

/// Turns a verified plan into the gripper's motion against the task's
/// features (the plan is not checked again: [`VerifiedPlan`] is only made
/// by verifying, which finds each pusher resting on its feature and the
/// fingers clear of the features and the floor).
pub fn execute(verified: &VerifiedPlan<'_>, settings: &ExecuteSettings) -> Result<Motion, Error> {
    let (task, plan) = (verified.task(), verified.plan());
    check_inputs(plan, settings)?;
    // A whole turn read into a plan's angles would turn the gripper a
    // whole turn in one waypoint (the plan of another version, or written
    // by hand: the planner's own are continuous already).
    let mut plan = plan.clone();
    crate::model::continuous_angles(&mut plan.steps);
    let plan = &plan;
    let placements = placement::placements(task, plan);
    let (segments, transfers) = transfer::segments(task, plan, &placements, settings);
    let waypoints = timing::waypoints(&segments, settings)?;
    Ok(Motion {
        features: task.features.clone(),
        waypoints,
        transfers,
    })
}

#[cfg(test)]
mod tests;
