//! Tests of eq. (7) and its box corners.

use super::*;
use crate::cone::MotionCone;
use proptest::prelude::*;

fn fingers() -> FingerLimitSurface {
    FingerLimitSurface::new(8.0, 0.6)
}

fn pushers() -> Vec<Pusher> {
    vec![
        Pusher::line("left", [-50.0, 12.5], [-50.0, -12.5], 0.2, 30.0).unwrap(),
        Pusher::line("right", [50.0, -12.5], [50.0, 12.5], 0.5, 30.0).unwrap(),
        Pusher::line("bottom", [-50.0, -12.5], [50.0, -12.5], 0.3, 30.0).unwrap(),
        Pusher::line("top", [50.0, 12.5], [-50.0, 12.5], 0.8, 30.0).unwrap(),
    ]
}

proptest! {
    #[test]
    fn the_least_margin_is_the_least_of_the_single_checks(
        a in params(), b in params(),
        (vx, vz, w) in (-5.0..5.0f64, -5.0..5.0f64, -0.2..0.2f64),
        (px, pz) in (-20.0..20.0f64, -10.0..10.0f64),
        theta in -3.0..3.0f64,
        j in 0usize..4,
    ) {
        let p = &pushers()[j];
        let v = Twist::new(vx, vz, w);
        let g = upright_gravity_direction(theta);
        let (c, com) = ([px, pz], [1.0, -2.0]);
        let single = |q| stable_push_check(p, fingers(), c, com, g, q, v).margin;
        let least = least_stable_push_margin(p, fingers(), c, com, g, &[a, b], v, f64::NEG_INFINITY);
        prop_assert_eq!(least, single(a).min(single(b)));
        // Stopping early returns the first margin below the threshold.
        let first = least_stable_push_margin(p, fingers(), c, com, g, &[a, b], v, 1e9);
        prop_assert_eq!(first, single(a));
    }
}

proptest! {
    /// The sign test decides only what the margin would: where it says
    /// stable, the least margin is non-negative (to rounding), and where
    /// the least margin is clearly positive it says so; a NaN parameter is
    /// never sure.
    #[test]
    fn surely_stable_agrees_with_the_least_margin(
        a in params(), b in params(),
        (vx, vz, w) in (-5.0..5.0f64, -5.0..5.0f64, -0.2..0.2f64),
        (px, pz) in (-20.0..20.0f64, -10.0..10.0f64),
        theta in -3.0..3.0f64,
        j in 0usize..4,
        broken: bool,
    ) {
        let p = &pushers()[j];
        let v = Twist::new(vx, vz, w);
        let g = upright_gravity_direction(theta);
        let (c, com) = ([px, pz], [1.0, -2.0]);
        let b = if broken { PhysicalParameters { mass: f64::NAN, ..b } } else { b };
        let least = least_stable_push_margin(p, fingers(), c, com, g, &[a, b], v, f64::NEG_INFINITY);
        let sure = surely_stable(p, fingers(), c, com, g, &[a, b], v);
        if sure {
            prop_assert!(least >= -1e-12, "sure, yet margin {least}");
        }
        if least > 1e-12 {
            prop_assert!(sure, "margin {least}, yet not sure");
        }
        if broken {
            prop_assert!(!sure);
        }
    }
}

#[test]
fn a_nan_margin_is_kept_not_dropped() {
    // `f64::min` keeps the number of a (number, NaN) pair: a corner whose
    // arithmetic failed would have been ignored.
    let p = &pushers()[2];
    let ok = PhysicalParameters {
        mass: 0.1,
        grasp_force: 20.0,
        finger_friction: 0.8,
    };
    let broken = PhysicalParameters {
        mass: f64::NAN,
        ..ok
    };
    let g = gravity_balancing_direction(p);
    let v = Twist::new(1.0, 0.0, 0.0);
    let least = |params: &[PhysicalParameters]| {
        least_stable_push_margin(
            p,
            fingers(),
            [0.0, 0.0],
            [0.0, 0.0],
            g,
            params,
            v,
            f64::NEG_INFINITY,
        )
    };
    assert!(least(&[ok]).is_finite());
    assert!(least(&[ok, broken]).is_nan());
    assert!(least(&[broken, ok]).is_nan());
}

#[test]
fn a_box_outside_the_domain_says_which_bound() {
    let good = ParameterBox {
        mass: [0.05, 0.15],
        grasp_force: [15.0, 25.0],
        finger_friction: [0.7, 0.9],
    };
    assert_eq!(good.domain_fault(), None);
    let wide = ParameterBox {
        grasp_force: [15.0, 1e308],
        ..good
    };
    let why = wide.domain_fault().unwrap();
    assert!(why.contains("grasp force 1e308 N"), "{why}");
    let nan = ParameterBox {
        mass: [f64::NAN, 0.1],
        ..good
    };
    assert!(nan.domain_fault().unwrap().contains("mass NaN"));
    let reversed = ParameterBox {
        finger_friction: [0.9, 0.7],
        ..good
    };
    assert!(reversed
        .domain_fault()
        .unwrap()
        .contains("finger friction range"));
}

#[test]
fn upright_gravity_is_minus_z_at_zero() {
    assert_eq!(upright_gravity_direction(0.0), [0.0, -1.0]);
}

#[test]
fn heavy_object_slips_on_a_side_pusher_when_upright() {
    // Pushing the left face with the gripper upright: gravity pulls along
    // the face, which friction 0.2 cannot hold once the weight dominates.
    let p = &pushers()[0];
    let v = Twist::new(1.0, 0.0, 0.0);
    let light = PhysicalParameters {
        mass: 0.01,
        grasp_force: 20.0,
        finger_friction: 0.8,
    };
    let heavy = PhysicalParameters {
        mass: 5.0,
        grasp_force: 20.0,
        finger_friction: 0.8,
    };
    let g = upright_gravity_direction(0.0);
    assert!(stable_push_check(p, fingers(), [0.0, 0.0], [0.0, 0.0], g, light, v).stable);
    assert!(!stable_push_check(p, fingers(), [0.0, 0.0], [0.0, 0.0], g, heavy, v).stable);
    // Turned to balance gravity, the heavy one sticks too.
    let gb = gravity_balancing_direction(p);
    assert!(stable_push_check(p, fingers(), [0.0, 0.0], [0.0, 0.0], gb, heavy, v).stable);
}

fn params() -> impl Strategy<Value = PhysicalParameters> {
    (1e-3..50.0f64, 1e-2..500.0f64, 1e-2..3.0f64).prop_map(|(m, n, mu)| PhysicalParameters {
        mass: m,
        grasp_force: n,
        finger_friction: mu,
    })
}

proptest! {
    #![proptest_config(crate::testing::proptest_config())]

    /// The paper's invariance (§IV-C): for a gravity-balanced pusher, every
    /// twist of the robust motion cone is a stable push for any mass,
    /// grasp force and finger friction.
    #[test]
    fn robust_cone_twists_pass_eq7_for_any_parameters(
        which in 0usize..4, px in -30.0..30.0f64, pz in -4.0..4.0f64,
        lambda in prop::array::uniform4(0.0..1.0f64), prm in params(),
        cx in -20.0..20.0f64, cz in -5.0..5.0f64)
    {
        let ps = pushers();
        let p = &ps[which];
        let com = [cx, cz];
        prop_assert!(p.gravity_balance(com, 1e-9).balanced);
        let cone = MotionCone::new(p, fingers(), [px, pz]);
        let mut v = [0.0; 3];
        for (g, l) in cone.generators().iter().zip(lambda) {
            for k in 0..3 { v[k] += l * g[k]; }
        }
        let v = Twist::from_array(v);
        prop_assume!(v.vx.abs() + v.vz.abs() + v.omega.abs() > 1e-6);
        prop_assert!(cone.contains(v));
        let chk = stable_push_check(p, fingers(), [px, pz], com,
            gravity_balancing_direction(p), prm, v);
        prop_assert!(chk.stable, "margin {}", chk.margin);
    }

    /// And a twist outside the cone fails eq. (7) for some parameters:
    /// when gravity is negligible against the finger friction.
    #[test]
    fn twists_outside_the_cone_fail_eq7_for_some_parameters(
        which in 0usize..4, px in -30.0..30.0f64, pz in -4.0..4.0f64,
        v in prop::array::uniform3(-1.0..1.0f64))
    {
        let ps = pushers();
        let p = &ps[which];
        let cone = MotionCone::new(p, fingers(), [px, pz]);
        let v = Twist::from_array(v);
        prop_assume!(cone.margin(v) < -1e-6);
        let prm = PhysicalParameters { mass: 1e-6, grasp_force: 100.0, finger_friction: 1.0 };
        let chk = stable_push_check(p, fingers(), [px, pz], [0.0, 0.0],
            gravity_balancing_direction(p), prm, v);
        prop_assert!(!chk.stable, "margin {}", chk.margin);
    }
}
