//! Where the object sits on the ledge during each push, and the gripper's
//! pose along the push (docs/design.md §7, "Pushes").

use super::Feature;
use crate::error::Error;
use crate::model::{Plan, Task};
use crate::se2::Pose;
use std::f64::consts::PI;

/// `g_WO,j`: the object's world pose while pusher `j` pushes: its normal
/// turned to `+z`, its contact midpoint on the ledge's top centre.
pub fn object_pose_on_feature(task: &Task, j: usize, feature: &Feature) -> Pose {
    let p = &task.pushers[j];
    let n = p.normal();
    let phi = (-n[0]).atan2(n[1]);
    let m = p.midpoint();
    let r = Pose::new(0.0, 0.0, phi).transform_point(m);
    Pose::new(feature.position[0] - r[0], feature.position[1] - r[1], phi)
}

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
        let p = &task.pushers[st.pusher];
        let field = format!("steps[{i}].pusher");
        if p.is_point() {
            return Err(Error::plan(
                field,
                format!(
                    "pusher \"{}\" is a point pusher: it needs a narrow feature (a rod, a knife edge), not a flat ledge",
                    p.name()
                ),
            ));
        }
        let c = p.contacts();
        let len = ((c[1][0] - c[0][0]).powi(2) + (c[1][1] - c[0][1]).powi(2)).sqrt();
        if len > feature.width + 1e-9 {
            return Err(Error::plan(
                field,
                format!(
                    "pusher \"{}\" is {len:.3} mm long but the ledge is {:.3} mm wide: the whole segment must rest on it",
                    p.name(),
                    feature.width
                ),
            ));
        }
    }
    Ok(())
}

/// World poses of the object on the ledge, one per push, angles unwrapped
/// to stay continuous; refuses a placement that puts part of the object
/// below the ledge's top.
pub(crate) fn placements(task: &Task, plan: &Plan, feature: &Feature) -> Result<Vec<Pose>, Error> {
    let top = feature.position[1];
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
        if lowest(task, g) < top - 1e-6 {
            return Err(Error::plan(
                format!("steps[{i}].pusher"),
                format!(
                    "with pusher \"{}\" on the ledge part of the object would be below the ledge's top",
                    task.pushers[j].name()
                ),
            ));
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
