//! Where the object sits on the ledge during each push, and the gripper's
//! pose along the push (docs/design.md §7, "Pushes").

use super::Feature;
use crate::error::Error;
use crate::model::{not_provided_on, MotionValidator, Plan, Task};
use crate::se2::Pose;
use std::f64::consts::PI;

pub use crate::model::object_pose_on_feature;

/// The angle `a + 2πk` nearest `reference`.
fn unwrap_near(a: f64, reference: f64) -> f64 {
    a + 2.0 * PI * ((reference - a) / (2.0 * PI)).round()
}

/// The lowest world `z` of the object's vertices at world pose `g`.
pub(crate) fn lowest(task: &Task, g: Pose) -> f64 {
    task.object
        .polygon
        .vertices()
        .iter()
        .map(|v| g.transform_point(*v)[1])
        .fold(f64::INFINITY, f64::min)
}

/// Every pusher of the plan can rest on the ledge: a line pusher no longer
/// than the ledge is wide; a point pusher needs a narrow feature instead.
pub(crate) fn check_pushers(task: &Task, plan: &Plan, feature: &Feature) -> Result<(), Error> {
    for (i, st) in plan.steps.iter().enumerate() {
        if let Some(why) = not_provided_on(task, st.pusher, feature) {
            return Err(Error::plan(
                format!("steps[{i}].pusher"),
                format!(
                    "pusher \"{}\" cannot rest on the ledge: {why}",
                    task.pushers[st.pusher].name()
                ),
            ));
        }
    }
    Ok(())
}

/// When the ledge is at least as deep as the object is thick, the fingers
/// cannot pass beside it: every push must keep the pads, and the fingers
/// reaching up from them, out of it (docs/design.md §7, "Fingers and the
/// feature"). Checked against the ledge given, which may differ from the
/// task's.
pub(crate) fn check_fingers(task: &Task, plan: &Plan, feature: &Feature) -> Result<(), Error> {
    let blocks = feature.blocks_fingers(task.object.thickness);
    if !blocks && feature.floor().is_none() {
        return Ok(());
    }
    let validator = MotionValidator::new(task)
        .with_finger_feature(blocks.then_some(*feature))
        .with_floor(Some(*feature));
    let show = crate::limits::show;
    for (i, st) in plan.steps.iter().enumerate() {
        let pusher = &task.pushers[st.pusher];
        if let Err(fault) = validator.check_fingers(st.from, st.twist, pusher) {
            let why = match fault {
                crate::model::MotionFault::FingersBelowFloor { .. } => format!(
                    "the ledge is {} mm tall",
                    show(feature.height.unwrap_or(0.0))
                ),
                _ => format!(
                    "the ledge is {} mm deep, the object {} mm thick",
                    show(feature.depth.unwrap_or(0.0)),
                    show(task.object.thickness.unwrap_or(0.0)),
                ),
            };
            return Err(Error::plan(
                format!("steps[{i}]"),
                format!("pusher \"{}\": {fault} ({why})", pusher.name()),
            ));
        }
    }
    Ok(())
}

/// World poses of the object on the ledge, one per push, angles unwrapped
/// to stay continuous (each was checked by [`check_pushers`]).
pub(crate) fn placements(task: &Task, plan: &Plan, feature: &Feature) -> Result<Vec<Pose>, Error> {
    let mut placements: Vec<Pose> = Vec::with_capacity(plan.steps.len());
    let mut prev_angle = 0.0;
    let mut prev_pusher = None;
    for (i, st) in plan.steps.iter().enumerate() {
        let j = st.pusher;
        let mut g = object_pose_on_feature(task, j, feature);
        if i == 0 {
            prev_angle = g.theta;
        }
        if prev_pusher == Some(j) {
            g = *placements.last().expect("a previous placement");
        } else {
            g.theta = unwrap_near(g.theta, prev_angle);
        }
        prev_angle = g.theta;
        prev_pusher = Some(j);
        placements.push(g);
    }
    Ok(placements)
}

/// The gripper's world pose at fraction `s` of push `i` (angle continuous
/// with the placement's).
pub(crate) fn gripper_at(plan: &Plan, placements: &[Pose], i: usize, s: f64) -> Pose {
    let q = plan.steps[i].at(s);
    let mut g = placements[i].compose(q.inverse());
    g.theta = placements[i].theta - q.theta;
    g
}
