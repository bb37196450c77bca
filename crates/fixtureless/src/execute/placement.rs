//! Where the object sits on its feature during each push, and the
//! gripper's pose along the push (docs/design.md §7, "Pushes").

use crate::model::{Plan, Task};
use crate::se2::{unwrap_near, Pose};

pub use crate::model::object_pose_on_feature;

/// The lowest world `z` of the object's vertices at world pose `g`.
pub(crate) fn lowest(task: &Task, g: Pose) -> f64 {
    task.object
        .polygon
        .vertices()
        .iter()
        .map(|v| g.transform_point(*v)[1])
        .fold(f64::INFINITY, f64::min)
}

/// World poses of the object on its feature, one per push, angles
/// unwrapped to stay continuous (each pusher was found to rest on its
/// feature by `verify`).
pub(crate) fn placements(task: &Task, plan: &Plan) -> Vec<Pose> {
    let mut placements: Vec<Pose> = Vec::with_capacity(plan.steps.len());
    let mut prev_angle = 0.0;
    let mut prev_pusher = None;
    for (i, st) in plan.steps.iter().enumerate() {
        let j = st.pusher;
        let mut g = object_pose_on_feature(task, j);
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
    placements
}

/// The gripper's world pose at fraction `s` of push `i` (angle continuous
/// with the placement's).
pub(crate) fn gripper_at(plan: &Plan, placements: &[Pose], i: usize, s: f64) -> Pose {
    let q = plan.steps[i].at(s);
    let mut g = placements[i].compose(q.inverse());
    g.theta = placements[i].theta - q.theta;
    g
}
