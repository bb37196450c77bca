//! `[task] goal` or `goal_region` (docs/design.md §6, "goal regions").

use super::schema::TaskSection;
use super::values::{bounded, configuration, length};
use crate::error::Error;
use crate::model::{GoalBox, Task, DEFAULT_ANGLE_TOLERANCE_DEG, DEFAULT_POSITION_TOLERANCE};
use crate::se2::Pose;

/// Poses per axis of the grid on which a goal region is searched for a
/// pose where the pad fits.
const FIT_GRID: usize = 9;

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
            for (axis, v) in [("x", r.x.0), ("z", r.z.0), ("theta", r.theta.0)] {
                let field = format!("task.goal_region.{axis}");
                // Both ends as a configuration's coordinate or angle.
                let q = match axis {
                    "theta" => [0.0, 0.0, v[0]],
                    _ => [v[0], 0.0, 0.0],
                };
                configuration(file, &field, q)?;
                let q = match axis {
                    "theta" => [0.0, 0.0, v[1]],
                    _ => [v[1], 0.0, 0.0],
                };
                configuration(file, &field, q)?;
                if v[0] > v[1] {
                    return Err(Error::task(
                        file,
                        &field,
                        format!("[{}, {}]: the minimum is above the maximum", v[0], v[1]),
                    ));
                }
            }
            let span = r.theta.0[1] - r.theta.0[0];
            if span > 360.0 {
                return Err(Error::task(
                    file,
                    "task.goal_region.theta",
                    format!("spans {span}°; at most 360° (a whole turn) makes sense"),
                ));
            }
            let b = GoalBox {
                x: r.x.0,
                z: r.z.0,
                theta: [r.theta.0[0].to_radians(), r.theta.0[1].to_radians()],
            };
            Ok((b.centre(), Some(b)))
        }
    }
}

/// A goal region's pose where the pad fits nearest its centre (on a
/// `FIT_GRID`³ grid of the box, in the task's metric), which the planner
/// aims at; `None` when the pad fits at no pose of the grid.
pub(super) fn fitting_pose(task: &Task, b: &GoalBox) -> Option<Pose> {
    let centre = b.centre();
    if task.pad_fit(centre).fits() {
        return Some(centre);
    }
    let metric = task.metric();
    let at = |r: [f64; 2], k: usize| r[0] + (r[1] - r[0]) * k as f64 / (FIT_GRID - 1) as f64;
    let mut best: Option<(f64, Pose)> = None;
    for i in 0..FIT_GRID {
        for j in 0..FIT_GRID {
            for k in 0..FIT_GRID {
                let q = Pose::new(at(b.x, i), at(b.z, j), at(b.theta, k));
                let d = metric.distance(q, centre);
                if best.is_none_or(|(bd, _)| d < bd) && task.pad_fit(q).fits() {
                    best = Some((d, q));
                }
            }
        }
    }
    best.map(|(_, q)| q)
}
