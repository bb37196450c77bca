//! Tests of the motion validator.

use super::*;
use crate::contact::Pusher;
use crate::examples::EXAMPLES;
use crate::se2::{Pose, Twist};
use proptest::prelude::*;

/// Dense sampling, for comparison with the exact checks.
fn sampled_cone_ok(val: &MotionValidator, from: Pose, v: Twist, p: &Pusher, n: usize) -> bool {
    (0..=n).all(|i| {
        let s = i as f64 / n as f64;
        val.cone(p, from.step(v.scale(s))).margin(v) >= -1e-9
    })
}

/// `size` times the mixture `Σ λ_k g_k` of the unit generators of
/// `pusher`'s cone at `from`: a twist inside the cone at the start.
fn twist_in_cone(
    val: &MotionValidator,
    pusher: &Pusher,
    from: Pose,
    lambda: [f64; 4],
    size: f64,
) -> Twist {
    let mut a = [0.0; 3];
    for (g, l) in val.cone(pusher, from).unit_generators().iter().zip(lambda) {
        for k in 0..3 {
            a[k] += l * g[k];
        }
    }
    Twist::from_array(a).scale(size)
}

#[test]
fn straight_offset_push_is_valid_with_the_left_face() {
    let task = EXAMPLES[0].task().unwrap();
    let val = MotionValidator::new(&task);
    let v = task.start.twist_to(task.goal);
    assert!(val.check_motion(task.start, v, &task.pushers[0]).is_ok());
    // The right face pushes the other way.
    assert!(matches!(
        val.check_motion(task.start, v, &task.pushers[1]),
        Err(MotionFault::OutsideCone { .. })
    ));
}

#[test]
fn pad_dragged_across_the_t_inner_corner_is_caught() {
    let task = EXAMPLES[2].task().unwrap();
    let val = MotionValidator::new(&task);
    let v = task.start.twist_to(task.goal);
    // Both ends fit, the middle does not.
    assert!(val.state_valid(task.start) && val.state_valid(task.goal));
    assert!(matches!(
        val.check_pad(task.start, v),
        Err(MotionFault::PadOff { s, .. }) if s > 0.0 && s < 1.0
    ));
}

proptest! {
    #![proptest_config(crate::testing::proptest_config())]

    /// The exact cone check agrees with dense sampling: it never accepts
    /// a motion that a sample shows leaving the cone, and whenever it
    /// rejects, the fault it names is a real violation.
    #[test]
    fn exact_cone_check_agrees_with_sampling(
        which in 0usize..3, x in -20.0..20.0f64, z in -3.0..3.0f64, th in -0.5..0.5f64,
        lambda in prop::array::uniform4(0.0..1.0f64), size in 0.1..40.0f64)
    {
        // Twists inside the cone at the start, of varied length, so the
        // interesting part is what happens along the motion.
        let task = EXAMPLES[0].task().unwrap();
        let val = MotionValidator::new(&task);
        let p = &task.pushers[which];
        let from = Pose::new(x, z, th);
        let v = twist_in_cone(&val, p, from, lambda, size);
        prop_assume!(val.cone(p, from).contains(v));
        match val.check_cone(from, v, p) {
            Ok(()) => prop_assert!(sampled_cone_ok(&val, from, v, p, 2000)),
            Err(MotionFault::OutsideCone { s, margin }) => {
                prop_assert!(margin < -1e-9);
                let m = val.cone(p, from.step(v.scale(s))).margin(v);
                prop_assert!((m - margin).abs() < 1e-12);
            }
            Err(e) => prop_assert!(false, "unexpected {e}"),
        }
    }
}

#[test]
fn a_pad_sliding_exactly_along_an_edge_is_refused_quickly_not_bisected_forever() {
    // The square prism's pad (radius 8) tangent to the bottom face, pushed
    // 20 mm along it: the clearance is 0 all the way, which bisection with
    // a Lipschitz bound cannot prove; the check gives up after its budget
    // (it once ran for billions of evaluations).
    let task = EXAMPLES[0].task().unwrap();
    let val = MotionValidator::new(&task);
    let from = Pose::new(0.0, 4.5, 0.0);
    assert!(val.clearance(from).abs() < 1e-12);
    match val.check_pad(from, Twist::new(20.0, 0.0, 0.0)) {
        Err(MotionFault::PadUnproven { s }) => assert!(s > 0.0 && s < 1.0),
        other => panic!("{other:?}"),
    }
    // A millimetre inside, the same push is proved at once.
    assert!(val
        .check_pad(Pose::new(0.0, 3.5, 0.0), Twist::new(20.0, 0.0, 0.0))
        .is_ok());
}

proptest! {
    #![proptest_config(crate::testing::proptest_config())]

    /// The fingers' check agrees with dense sampling of their clearance: it
    /// never accepts a push along which a sample runs into the ledge, and
    /// a fault it names is a real one. The square of `hard/` on a ledge
    /// deeper than it is thick, every face, pushes of any twist.
    #[test]
    fn finger_check_agrees_with_sampling(
        which in 0usize..4, x in -12.0..12.0f64, z in -12.0..12.0f64, th in -3.2..3.2f64,
        v in (-20.0..20.0f64, -20.0..20.0f64, -2.0..2.0f64))
    {
        let text = include_str!("../../../tasks/hard/square-turn-180.toml")
            .replace("[task]", "[feature]\ndepth = 30\n\n[task]");
        let task = crate::io::task_from_toml(&text, "square").unwrap();
        let val = MotionValidator::new(&task);
        prop_assert!(!val.finger_features().is_empty());
        let p = &task.pushers[which];
        let from = Pose::new(x, z, th);
        let v = Twist::new(v.0, v.1, v.2);
        let sampled = |s: f64| val.finger_clearance(from.step(v.scale(s)), p).unwrap();
        match val.check_fingers(from, v, p) {
            Ok(()) => {
                for i in 0..=2000 {
                    let s = i as f64 / 2000.0;
                    prop_assert!(sampled(s) >= -1e-9, "{s}: {}", sampled(s));
                }
            }
            Err(MotionFault::FingersInFeature { s, clearance }) => {
                prop_assert!((sampled(s) - clearance).abs() < 1e-9);
                prop_assert!(clearance < 1e-6);
            }
            Err(e) => prop_assert!(false, "unexpected {e}"),
        }
    }
}

proptest! {
    #![proptest_config(crate::testing::proptest_config())]

    /// A part of a push that held holds too (the long pushes' bisection
    /// checks only the pad of such parts): the full check of every part,
    /// from either end, finds no fault of the push, and the pad-only check
    /// agrees with it. The square of `hard/` on a ledge deeper than it is
    /// thick (so the fingers are checked too), every face, twists inside the cone at the start.
    #[test]
    fn every_part_of_a_push_that_held_holds(
        which in 0usize..4, x in -30.0..30.0f64, z in -30.0..30.0f64, th in -3.2..3.2f64,
        lambda in prop::array::uniform4(0.0..1.0f64), size in 0.1..12.0f64,
        part in 0.0..1.0f64, backward in any::<bool>())
    {
        let text = include_str!("../../../tasks/hard/square-turn-180.toml")
            .replace("[task]", "[feature]\ndepth = 30\n\n[task]");
        let task = crate::io::task_from_toml(&text, "square").unwrap();
        let val = MotionValidator::new(&task);
        let p = &task.pushers[which];
        let from = Pose::new(x, z, th);
        let v = twist_in_cone(&val, p, from, lambda, size);
        prop_assume!(val.check_push(from, v, p, PushModel::RobustCone).is_ok());
        // The part: its first `part` forwards, or its last `part`.
        let (q0, w) = if backward {
            (from.step(v.scale(1.0 - part)), v.scale(part))
        } else {
            (from, v.scale(part))
        };
        let full = val.check_part_push_and_pad(q0, w, p, PushModel::RobustCone, KnownPush::Nothing);
        let known = val.check_part_push_and_pad(q0, w, p, PushModel::RobustCone, KnownPush::Push);
        prop_assert!(!matches!(full, Err(PushAndPad::Push(_))), "{full:?}");
        prop_assert_eq!(full, known);
        prop_assert_eq!(full.is_ok(), val.check_push_and_pad(q0, w, p, PushModel::RobustCone).is_ok());
    }

    /// The long pushes' bisection computes the pads' clearance at its pose
    /// once and hands it to every push from there: the verdict, the fault
    /// and its place are those of the check that computes it itself
    /// (pushes from anywhere, also off the object, every face, both
    /// knowledge levels).
    #[test]
    fn a_start_clearance_known_to_the_caller_changes_no_verdict(
        which in 0usize..4, x in -60.0..60.0f64, z in -60.0..60.0f64, th in -3.2..3.2f64,
        lambda in prop::array::uniform4(0.0..1.0f64), size in 0.1..40.0f64,
        pad_only in any::<bool>())
    {
        let text = include_str!("../../../tasks/hard/square-turn-180.toml");
        let task = crate::io::task_from_toml(text, "square").unwrap();
        let val = MotionValidator::new(&task);
        let p = &task.pushers[which];
        let from = Pose::new(x, z, th);
        let v = twist_in_cone(&val, p, from, lambda, size);
        let known = if pad_only { KnownPush::Push } else { KnownPush::Nothing };
        let computed = val.check_part_push_and_pad(from, v, p, PushModel::RobustCone, known);
        let given = val.check_part_push_and_pad_from(
            from, Some(val.clearance(from)), v, p, PushModel::RobustCone, known);
        prop_assert_eq!(computed, given);
    }
}
