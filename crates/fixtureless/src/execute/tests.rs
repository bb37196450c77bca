//! Tests of execution in the world.

use super::*;
use crate::examples::EXAMPLES;
use crate::io::task_from_toml;
use crate::model::{PlanStep, Task};
use crate::planner::TrrtStar;
use crate::verify::verified;

fn motion(k: usize) -> (Task, Plan, Motion) {
    let loaded = EXAMPLES[k].load().unwrap();
    let task = loaded.task;
    let out = TrrtStar::new(task.clone(), loaded.settings)
        .unwrap()
        .solve();
    let plan = out.plan;
    let m = execute(
        &verified(&task, plan.clone()).unwrap(),
        &ExecuteSettings::default(),
    )
    .unwrap();
    (task, plan, m)
}

#[test]
fn placement_turns_the_normal_up_and_puts_the_midpoint_on_the_ledge() {
    let text = EXAMPLES[2].toml.replace(
        "[task]",
        "[feature]\nposition = [10, 5]\nwidth = 100\n\n[task]",
    );
    let task = task_from_toml(&text, "t.toml").unwrap();
    for j in 0..task.pushers.len() {
        let g = object_pose_on_feature(&task, j);
        let n = g.rotate_vector(task.pushers[j].normal());
        assert!(n[0].abs() < 1e-12 && (n[1] - 1.0).abs() < 1e-12);
        let m = g.transform_point(task.pushers[j].midpoint());
        assert!((m[0] - 10.0).abs() < 1e-9 && (m[1] - 5.0).abs() < 1e-9);
    }
    // docs/design.md §7: bottom 0°, left face −90°, right face +90°, top 180°.
    let deg = |j: usize| object_pose_on_feature(&task, j).theta.to_degrees();
    assert!(deg(0).abs() < 1e-9);
    assert!((deg(1) + 90.0).abs() < 1e-9);
    assert!((deg(2) - 90.0).abs() < 1e-9);
    assert!((deg(3).abs() - 180.0).abs() < 1e-9);
}

#[test]
fn during_pushes_the_object_is_still_with_its_pusher_on_the_ledge() {
    for k in 0..3 {
        let (task, _, m) = motion(k);
        for w in m.waypoints.iter().filter(|w| w.phase == Phase::Push) {
            let p = &task.pushers[w.pusher];
            for c in p.contacts() {
                let wc = w.object.transform_point(c);
                let f = &m.features[p.feature()];
                assert!((wc[1] - f.position[1]).abs() < 1e-9);
                assert!((wc[0] - f.position[0]).abs() <= f.width / 2.0 + 1e-9);
            }
            // The gripper's pose composed with q gives the object.
            let g_inv = w.gripper.inverse().compose(w.object);
            assert!(task.object.polygon.contains_disk(
                g_inv.finger_center(),
                task.fingers.radius,
                1e-6
            ));
        }
    }
}

#[test]
fn transfers_keep_every_vertex_above_the_ledge() {
    for k in 0..3 {
        let (task, _, m) = motion(k);
        for w in &m.waypoints {
            for v in task.object.polygon.vertices() {
                let z = w.object.transform_point(*v)[1];
                assert!(
                    z >= m.features[0].position[1] - 1e-9,
                    "{:?} at {}",
                    w.phase,
                    w.t
                );
            }
        }
    }
}

#[test]
fn gripper_path_is_continuous_and_time_increases() {
    for k in 0..3 {
        let (_, _, m) = motion(k);
        for pair in m.waypoints.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            assert!(b.t > a.t);
            let d =
                ((b.gripper.x - a.gripper.x).powi(2) + (b.gripper.z - a.gripper.z).powi(2)).sqrt();
            let r = (b.gripper.theta - a.gripper.theta).abs().to_degrees();
            // The waypoint spacing bound holds on every phase.
            assert!(
                d <= 2.0 + 1e-6 && r <= 2.0 + 1e-6,
                "{d} mm, {r}° in {:?}",
                b.phase
            );
            // Speeds respect the limits (5 mm/s, 10°/s).
            let dt = b.t - a.t;
            assert!(d / dt <= 5.0 * 1.5 + 1e-6 && r / dt <= 10.0 * 1.5 + 1e-6);
        }
    }
}

#[test]
fn a_push_written_a_whole_turn_off_the_one_before_keeps_the_gripper_continuous() {
    // A plan may write a push's start angle 2π off the end of the push
    // before (the square turned 180° against a deep ledge, seed 1, wrote
    // 198.85° after -161.15°, the same pusher): the gripper turned a whole
    // turn in one waypoint during a push, and in MuJoCo swept its finger
    // through the ledge (moving the object's placement instead made the
    // object's angle jump a whole turn). Here every step of the T's plan (a switch), and of
    // the same plan with its first push split in two (the same pusher), is
    // written 2π·k further on: the motion is the same.
    let (task, plan, _) = motion(2);
    let mut split = plan.clone();
    let first = split.steps[0];
    let half = first.twist.scale(0.5);
    let mid = first.from.step(half);
    split.steps[0] = PlanStep {
        to: mid,
        twist: half,
        ..first
    };
    split.steps.insert(
        1,
        PlanStep {
            from: mid,
            twist: half,
            ..first
        },
    );
    let turn = 2.0 * std::f64::consts::PI;
    for plan in [plan, split] {
        let run =
            |p: Plan| execute(&verified(&task, p).unwrap(), &ExecuteSettings::default()).unwrap();
        let mut shifted = plan.clone();
        for (k, st) in shifted.steps.iter_mut().enumerate() {
            st.from.theta += turn * k as f64;
            st.to.theta += turn * k as f64;
        }
        let (m, m2) = (run(plan), run(shifted));
        assert_eq!(m2.waypoints.len(), m.waypoints.len());
        let off = m2.waypoints[0].gripper.theta - m.waypoints[0].gripper.theta;
        for (a, b) in m.waypoints.iter().zip(&m2.waypoints) {
            assert!((a.gripper.x - b.gripper.x).abs() < 1e-9);
            assert!((a.gripper.z - b.gripper.z).abs() < 1e-9);
            let d = b.gripper.theta - a.gripper.theta - off;
            assert!(d.abs() < 1e-9, "{d} rad off at {} s", b.t);
            // The object's angle in the world too (MuJoCo's replay
            // interpolates it between waypoints).
            assert!((a.object.theta - b.object.theta).abs() < 1e-9);
        }
    }
}

#[test]
fn the_t_shape_transfer_lifts_high_enough_and_the_grasp_holds() {
    let (_, plan, m) = motion(2);
    assert_eq!(plan.pusher_switches(), 1);
    assert_eq!(m.transfers.len(), 2);
    let t = &m.transfers[1];
    assert!(t.lift_height >= 10.0);
    assert_eq!(t.holds, Some(true), "{t:?}");
    let phases: Vec<Phase> = m.waypoints.iter().map(|w| w.phase).collect();
    for p in [
        Phase::Approach,
        Phase::Descend,
        Phase::Push,
        Phase::Lift,
        Phase::Turn,
    ] {
        assert!(phases.contains(&p), "{p:?}");
    }
}

#[test]
fn refuses_a_point_pusher_on_a_flat_ledge() {
    let (_, plan, _) = motion(0);
    // A point pusher needs a narrow feature, not a flat ledge.
    let text = EXAMPLES[0].toml.to_string()
        + "\n[[pusher]]\nname = \"tip\"\npoint = [0, -12.5]\nnormal = [0, 1]\nfriction = 0.5\n";
    let task = task_from_toml(&text, "tip.toml").unwrap();
    let mut plan = plan.clone();
    plan.steps[0].pusher = task.pusher_index("tip").unwrap();
    // Verify refuses it, so execute never sees it, and says why.
    let e = verified(&task, plan).unwrap_err().faults.join("; ");
    assert!(
        e.contains("point pusher") && e.contains("narrow feature"),
        "{e}"
    );
}

/// The least grasp force a transfer reports is where its margin crosses
/// zero: a thousandth above it every transfer holds, a thousandth below
/// it the transfer that needs it most does not.
#[test]
fn a_transfer_holds_just_above_its_least_grasp_force_and_not_below() {
    let (task, plan, m) = motion(2);
    let need = m
        .transfers
        .iter()
        .map(|t| t.least_grasp_force.unwrap())
        .fold(0.0, f64::max);
    assert!(
        need > 0.0 && need < task.fingers.grasp_force.unwrap(),
        "{need}"
    );
    for (factor, holds) in [(1.001, true), (0.999, false)] {
        let mut weaker = task.clone();
        weaker.fingers.grasp_force = Some(need * factor);
        let again = execute(
            &verified(&weaker, plan.clone()).unwrap(),
            &ExecuteSettings::default(),
        )
        .unwrap();
        let all = again.transfers.iter().all(|t| t.holds == Some(true));
        assert_eq!(all, holds, "{factor}: {:?}", again.transfers);
    }
}
