//! `[task] goal` or `goal_region` (docs/design.md §6, "goal regions").

use super::schema::TaskSection;
use super::values::{bounded, configuration, length};
use crate::error::Error;
use crate::model::{GoalBox, DEFAULT_ANGLE_TOLERANCE_DEG, DEFAULT_POSITION_TOLERANCE};
use crate::se2::Pose;

/// `[task]`'s start, goal and tolerances (degrees to radians).
pub(super) struct Ends {
    /// Start.
    pub start: Pose,
    /// The goal pose (a region's pose planned towards is fixed later).
    pub goal: Pose,
    /// The goal region's box.
    pub goal_box: Option<GoalBox>,
    /// mm.
    pub position_tolerance: f64,
    /// rad.
    pub angle_tolerance: f64,
}

/// Start, goal (degrees to radians) and tolerances.
pub(super) fn start_and_goal(file: &str, t: &TaskSection) -> Result<Ends, Error> {
    configuration(file, "task.start", t.start.0)?;
    let position_tolerance = match t.position_tolerance {
        Some(v) => length(file, "task.position_tolerance", v)?,
        None => DEFAULT_POSITION_TOLERANCE,
    };
    let angle_tolerance = match t.angle_tolerance {
        Some(v) => bounded(file, "task.angle_tolerance", v, (0.0, 180.0), " deg")?,
        None => DEFAULT_ANGLE_TOLERANCE_DEG,
    }
    .to_radians();
    let (goal, goal_box) = goal(file, t)?;
    Ok(Ends {
        start: Pose::from_mm_deg(t.start.0),
        goal,
        goal_box,
        position_tolerance,
        angle_tolerance,
    })
}

/// The goal pose, or a goal region's box and its centre (degrees to
/// radians). Exactly one of `goal` and `goal_region` must be given.
fn goal(file: &str, t: &TaskSection) -> Result<(Pose, Option<GoalBox>), Error> {
    match (&t.goal, &t.goal_region) {
        (Some(_), Some(_)) => Err(Error::task(
            file,
            "task.goal_region",
            "is given with task.goal; give one: a goal pose, or a region any pose of which will do",
        )),
        (None, None) => Err(Error::task(
            file,
            "task.goal",
            "is missing: give `goal = [x, z, theta]` (mm, mm, deg) or `goal_region = { x = [min, max], z = [min, max], theta = [min, max] }`",
        )),
        (Some(g), None) => {
            configuration(file, "task.goal", g.0)?;
            Ok((Pose::from_mm_deg(g.0), None))
        }
        (None, Some(r)) => {
            let b = GoalBox::from_mm_deg(r.x.0, r.z.0, r.theta.0)
                .map_err(|(axis, problem)| {
                    Error::task(file, format!("task.goal_region.{axis}"), problem)
                })?;
            Ok((b.centre(), Some(b)))
        }
    }
}
