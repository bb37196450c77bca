//! The switch bound's tests: the sweep on U sections and blocks, and on the
//! suite's U-channel against its plan.

use super::cones::PadCone;
use super::grid::segments_over;
use super::*;
use crate::testing::u_section;
use proptest::prelude::*;

/// The cone of a face whose inward normal is at `angle` (rad).
fn face(angle: f64, mu: f64) -> PadCone {
    let (s, c) = angle.sin_cos();
    ([c, s], [-s, c], mu)
}

/// Pads moving down, right and up (normals up, left, down), narrow.
fn down_right_up(mu: f64) -> Vec<PadCone> {
    use std::f64::consts::{FRAC_PI_2, PI};
    vec![face(FRAC_PI_2, mu), face(PI, mu), face(-FRAC_PI_2, mu)]
}

#[test]
fn a_u_channels_legs_and_floor_need_a_segment_each() {
    // 60 × 40, arms 12 and floor 16 thick: from the top of the left arm
    // to the top of the right one the pad goes down, across and up.
    let u = u_section(60.0, 40.0, 12.0, 16.0);
    let (start, goal) = ([-24.0, 14.0], [24.0, 14.0]);
    let cones = down_right_up(0.3);
    let k = segments_over(&u, 4.0, start, goal, 0.5, &cones);
    assert_eq!(k, Some(PadReach::Segments(3)));
    // Straight across the groove one cone would do, were the pad not
    // kept on the object.
    let right = [cones[1]];
    assert_eq!(
        segments_over(&u, 4.0, start, goal, 0.5, &right),
        Some(PadReach::Never)
    );
    // Along the floor, one segment.
    let k = segments_over(&u, 4.0, [-20.0, -14.0], [20.0, -13.0], 0.5, &cones);
    assert_eq!(k, Some(PadReach::Segments(1)));
    // At the goal already: none.
    let k = segments_over(&u, 4.0, goal, goal, 0.5, &cones);
    assert_eq!(k, Some(PadReach::Segments(0)));
}

#[test]
fn a_zig_zag_down_a_thin_arm_counts_its_legs() {
    // A 10 × 60 arm, pad radius 3: the pad's centre moves in x ∈ [3, 7]. With
    // only the two side faces (μ = 0.25) each leg across the arm goes down
    // at most 1 mm, so 40 mm down takes 40 legs (a path of exactly 40
    // exists). The free cells' optimism (a third of a cell a side) allows
    // a few fewer: 34; passing the sets between the two sides as cells,
    // rounded at each switch, allowed 29.
    let arm =
        crate::geometry::Polygon::new(vec![[0.0, 0.0], [10.0, 0.0], [10.0, 60.0], [0.0, 60.0]])
            .unwrap();
    let sides = [face(0.0, 0.25), face(std::f64::consts::PI, 0.25)];
    match segments_over(&arm, 3.0, [3.0, 50.0], [3.0, 10.0], 0.01, &sides) {
        Some(PadReach::Segments(k)) => assert!((32..=40).contains(&k), "{k} segments"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_cone_no_grid_axis_can_sweep_proves_nothing() {
    // μ = 1.5: 112° wide, pointing at 45°: no axis has both rays ahead.
    let wide = face(std::f64::consts::FRAC_PI_4 + std::f64::consts::PI, 1.5);
    let u = u_section(60.0, 40.0, 12.0, 16.0);
    assert_eq!(
        segments_over(&u, 4.0, [-24.0, 14.0], [24.0, 14.0], 0.5, &[wide]),
        None
    );
}

#[test]
fn the_suites_u_channel_needs_many_switches_and_its_plan_has_more() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tasks/hard/u-channel.toml");
    let t = crate::io::load_task(std::path::Path::new(path)).unwrap();
    let bound = switch_lower_bound(&t, &t.goal_region(), &t.usable_pushers());
    // The straight bound says 1; the pad must zig-zag out of the groove.
    assert!(bound >= 5, "{bound}");
    let settings = crate::planner::PlannerSettings {
        seed: 1,
        ..Default::default()
    };
    let out = crate::planner::TrrtStar::new(t, settings).unwrap().solve();
    assert!(out.plan.solved);
    assert_eq!(out.switch_lower_bound, bound);
    assert!(out.plan.pusher_switches() >= bound);
}

proptest! {
    #![proptest_config(crate::testing::proptest_config())]

    /// Two segments through a convex block: whenever the pad's
    /// displacement splits into a move in one cone and then one in
    /// another, with the corner on the block, no more than two
    /// segments are claimed (a sweep in the wrong direction, or slopes
    /// of the wrong sign, would claim more).
    #[test]
    fn a_path_of_two_segments_in_a_block_is_never_ruled_out(
        w in 30.0..90.0f64,
        h in 20.0..60.0f64,
        a0 in 0.0..std::f64::consts::TAU,
        a1 in 0.0..std::f64::consts::TAU,
        mu0 in 0.1..0.9f64,
        mu1 in 0.1..0.9f64,
        s in (0.0..1.0f64, 0.0..1.0f64),
        f0 in (-1.0..1.0f64, 0.0..1.0f64),
        f1 in (-1.0..1.0f64, 0.0..1.0f64),
    ) {
        let block = crate::geometry::Polygon::new(vec![
            [0.0, 0.0], [w, 0.0], [w, h], [0.0, h],
        ]).unwrap();
        let r = 3.0;
        let cones = [face(a0, mu0), face(a1, mu1)];
        // A move inside each cone: along −n, across by at most μ.
        let step = |c: &PadCone, f: (f64, f64), len: f64| {
            let (n, t, mu) = *c;
            let across = f.0 * mu;
            [len * (-n[0] + across * t[0]), len * (-n[1] + across * t[1])]
        };
        let start = [r + s.0 * (w - 2.0 * r), r + s.1 * (h - 2.0 * r)];
        let d0 = step(&cones[0], f0, f0.1 * 20.0);
        let mid = [start[0] + d0[0], start[1] + d0[1]];
        let d1 = step(&cones[1], f1, f1.1 * 20.0);
        let goal = [mid[0] + d1[0], mid[1] + d1[1]];
        let inside = |p: [f64; 2]| p[0] >= r && p[0] <= w - r && p[1] >= r && p[1] <= h - r;
        prop_assume!(inside(mid) && inside(goal));
        match segments_over(&block, r, start, goal, 0.01, &cones) {
            Some(PadReach::Segments(k)) => prop_assert!(k <= 2, "{k} segments claimed"),
            Some(PadReach::Never) => prop_assert!(false, "claimed unreachable"),
            None => {}
        }
        // The first move alone reaches its end.
        match segments_over(&block, r, start, mid, 0.01, &cones) {
            Some(PadReach::Segments(k)) => prop_assert!(k <= 1, "{k} segments claimed"),
            Some(PadReach::Never) => prop_assert!(false, "claimed unreachable"),
            None => {}
        }
    }

    /// Another cone never raises the count (it only adds paths).
    #[test]
    fn another_cone_never_raises_the_bound(
        width in 40.0..90.0f64,
        height in 30.0..70.0f64,
        wall in 9.0..14.0f64,
        angles in proptest::collection::vec(0.0..std::f64::consts::TAU, 1..5),
        extra in 0.0..std::f64::consts::TAU,
        mu in 0.2..0.8f64,
    ) {
        let u = u_section(width, height, wall, wall);
        let (w, h) = (0.5 * width, 0.5 * height);
        let start = [-w + 0.5 * wall, h - 6.0];
        let goal = [w - 0.5 * wall, h - 6.0];
        let few: Vec<PadCone> = angles.iter().map(|&a| face(a, mu)).collect();
        let mut more = few.clone();
        more.push(face(extra, mu));
        let count = |c: &[PadCone]| match segments_over(&u, 4.0, start, goal, 0.5, c) {
            Some(PadReach::Segments(k)) => Some(k),
            Some(PadReach::Never) => Some(usize::MAX),
            None => None,
        };
        if let (Some(a), Some(b)) = (count(&few), count(&more)) {
            prop_assert!(b <= a, "{b} > {a}");
        }
    }
}
