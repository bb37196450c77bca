//! The segments of a motion: the approach, each push, and each transfer
//! between pushers — lift until the object, turning, clears the ledge;
//! turn and shift at that height; descend to contact (docs/design.md §7,
//! "Transfers"). Transfers are carried by the grasp alone, so each reports
//! its grasp margin when the task gives the parameters.

use super::placement::{gripper_at, lowest};
use super::{ExecuteSettings, Feature, Phase, Segment, TransferGrip};
use crate::dynamics::{PhysicalParameters, GRAVITY};
use crate::model::{Plan, Task};
use crate::se2::Pose;

/// Points at which a turn is sampled for its lowest vertex and worst grasp.
const TURN_SAMPLES: usize = 400;

/// The grasp margin of carrying the object in grasp `q` with the gripper at
/// world pose `g_wg`: the weight and its torque about the pads against the
/// pads' limit surface. `None` without mass, grasp force and finger
/// friction.
pub fn grasp_margin(task: &Task, g_wg: Pose, q: Pose) -> Option<f64> {
    let prm = task.physical_parameters()?;
    Some(holding_margin(task, &prm, lever_arm(task, g_wg, q)))
}

/// The weight's lever arm about the pads (mm): how far the centre of mass
/// lies from the pads horizontally, with the gripper at world pose `g_wg`
/// and the object at `q` in the grasp.
pub fn lever_arm(task: &Task, g_wg: Pose, q: Pose) -> f64 {
    let c = g_wg.compose(q).transform_point(task.object.center_of_mass);
    (c[0] - g_wg.x).abs()
}

/// The grasp margin of carrying the weight at lever arm `lever` (mm) with
/// the parameters `prm`.
pub fn holding_margin(task: &Task, prm: &PhysicalParameters, lever: f64) -> f64 {
    let weight = prm.mass * GRAVITY;
    task.limit_surface().holding_margin(
        weight,
        lever * weight,
        prm.finger_friction,
        prm.grasp_force,
    )
}

fn up(g: Pose, h: f64) -> Pose {
    Pose::new(g.x, g.z + h, g.theta)
}

/// Every segment of the motion, in order, and every transfer's grip.
pub(crate) fn segments<'a>(
    task: &'a Task,
    plan: &'a Plan,
    placements: &'a [Pose],
    settings: &ExecuteSettings,
) -> (Vec<Segment<'a>>, Vec<TransferGrip>) {
    let mut segments: Vec<Segment> = Vec::new();
    let mut transfers = vec![approach(task, plan, placements, settings, &mut segments)];
    let ground = Ground {
        top: task.highest_top(),
        floor: task.floor(),
        finger_top: task
            .finger_blocking_features()
            .iter()
            .map(Feature::top)
            .fold(f64::NEG_INFINITY, f64::max),
    };
    for i in 0..plan.steps.len() {
        let j = plan.steps[i].pusher;
        if i > 0 && plan.steps[i - 1].pusher != j {
            transfers.push(between(
                task,
                plan,
                placements,
                i,
                ground,
                settings,
                &mut segments,
            ));
        }
        let g_wo = placements[i];
        segments.push(Segment {
            phase: Phase::Push,
            pusher: j,
            step: i,
            at: Box::new(move |s| (gripper_at(plan, placements, i, s), g_wo)),
        });
    }
    (segments, transfers)
}

/// From hovering above the first contact down to the clearance height, then
/// down to contact.
fn approach<'a>(
    task: &Task,
    plan: &'a Plan,
    placements: &'a [Pose],
    settings: &ExecuteSettings,
    segments: &mut Vec<Segment<'a>>,
) -> TransferGrip {
    let q0 = plan.steps[0].at(0.0);
    let g0 = gripper_at(plan, placements, 0, 0.0);
    let h = settings.clearance;
    let start = up(g0, 2.0 * h);
    let j = plan.steps[0].pusher;
    segments.push(Segment::carried(Phase::Approach, j, 0, q0, move |s| {
        Pose::new(start.x, start.z + (g0.z + h - start.z) * s, start.theta)
    }));
    segments.push(Segment::carried(Phase::Descend, j, 0, q0, move |s| {
        up(g0, h * (1.0 - s))
    }));
    let lever = lever_arm(task, start, q0);
    TransferGrip::new(task, "approach".to_string(), 2.0 * h, lever)
}

/// What a transfer must clear: the highest feature's top (the object,
/// which may pass over every feature), the floor when a feature's height
/// gives it, and the highest top of the features the fingers cannot pass
/// beside (the fingers: `−∞` when there is none).
#[derive(Debug, Clone, Copy)]
struct Ground {
    top: f64,
    floor: Option<f64>,
    finger_top: f64,
}

/// The transfer from push `i − 1` to push `i`: lift, turn, descend.
fn between<'a>(
    task: &Task,
    plan: &'a Plan,
    placements: &'a [Pose],
    i: usize,
    ground: Ground,
    settings: &ExecuteSettings,
    segments: &mut Vec<Segment<'a>>,
) -> TransferGrip {
    let j = plan.steps[i].pusher;
    let a = gripper_at(plan, placements, i - 1, 1.0);
    let b = gripper_at(plan, placements, i, 0.0);
    let q = plan.steps[i].at(0.0);
    let turn = move |s: f64| {
        Pose::new(
            a.x + (b.x - a.x) * s,
            a.z + (b.z - a.z) * s,
            a.theta + (b.theta - a.theta) * s,
        )
    };
    // Lift height: the lowest vertex during the turn, at height 0, over
    // the highest top; the fingers' lowest point over the floor and over
    // the top of every feature they cannot pass beside.
    let reach = task.object.polygon.diameter();
    let mut low = f64::INFINITY;
    let mut lever: f64 = 0.0;
    for k in 0..=TURN_SAMPLES {
        let g = turn(k as f64 / TURN_SAMPLES as f64);
        low = low.min(lowest(task, g.compose(q)) - ground.top);
        // The fingers run from the pads (the gripper's origin) along its
        // +z for the object's diameter, as wide as the pads.
        let finger = g.z.min(g.z + reach * g.theta.cos()) - task.fingers.radius;
        if let Some(floor) = ground.floor {
            low = low.min(finger - floor);
        }
        low = low.min(finger - ground.finger_top);
        lever = lever.max(lever_arm(task, g, q));
    }
    let h = (settings.clearance - low).max(settings.clearance);
    segments.push(Segment::carried(Phase::Lift, j, i, q, move |s| {
        up(a, h * s)
    }));
    segments.push(Segment::carried(Phase::Turn, j, i, q, move |s| {
        up(turn(s), h)
    }));
    segments.push(Segment::carried(Phase::Descend, j, i, q, move |s| {
        up(b, h * (1.0 - s))
    }));
    let transfer = format!(
        "{} → {}",
        task.pushers[plan.steps[i - 1].pusher].name(),
        task.pushers[j].name()
    );
    TransferGrip::new(task, transfer, h, lever)
}
