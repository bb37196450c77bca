//! Tests of the pusher and its wrench cone.

use super::*;

#[test]
fn left_face_generators_in_documented_order() {
    let p = Pusher::line("left", [-50.0, 12.5], [-50.0, -12.5], 0.2, 30.0).unwrap();
    assert_eq!(p.normal(), [1.0, 0.0]);
    assert_eq!(p.tangent(), [0.0, -1.0]);
    let g = p.wrench_generators();
    assert_eq!(g.len(), 4);
    // contact a, n + μt = (1, −0.2): m = a_z f_x − a_x f_z = 12.5 − 10.
    assert_eq!(g[0], [1.0, -0.2, 12.5 * 1.0 - (-50.0) * -0.2]);
    assert_eq!(g[1], [1.0, 0.2, 12.5 * 1.0 - (-50.0) * 0.2]);
    assert_eq!(g[2][1], -0.2);
    assert_eq!(g[3][1], 0.2);
}

/// A face 1e-6 (the shortest accepted) to 3e-4 of the part's size
/// long builds its cone at
/// every friction a margin uses (half to all of μ_p), and unless it is
/// built flat the cone holds every conic combination of its generators: a 1e-6 mm
/// face panicked
/// when the planner held it to a margin (the unit normal of its thin
/// facet was off by more than the rank tolerance).
#[test]
fn a_short_faces_cone_builds_at_every_friction_a_margin_uses() {
    for r in [1.001e-6, 3e-6, 1e-5, 1e-4, 3e-4] {
        for mu in [0.01, 0.05, 0.3, 1.0, 10.0] {
            for k in 0..=20 {
                for a in [[20.0, 0.0], [20.0, 7.3], [-3.0, 11.0]] {
                    let l = 12.9;
                    let b = [a[0], a[1] + r * l];
                    let f = mu * (0.5 + 0.025 * k as f64);
                    let p = Pusher::line("short", a, b, f, l).unwrap();
                    let held = p.with_margin(0.49);
                    let g = p.wrench_generators();
                    // Thinner than about 1e-7 (length relative to the
                    // part times friction) the cone is built flat, its
                    // generators within 1e-8 of its plane.
                    let combos: &[[f64; 4]] = if r * f < 1e-7 {
                        &[]
                    } else {
                        &[
                            [1.0, 0.0, 0.0, 0.0],
                            [0.1, 0.2, 0.3, 0.4],
                            [0.0, 0.0, 0.5, 0.5],
                        ]
                    };
                    for w in combos {
                        let x = (0..3)
                            .map(|c| (0..4).map(|i| w[i] * g[i][c]).sum())
                            .collect::<Vec<f64>>();
                        assert!(
                            p.contains_wrench([x[0], x[1], x[2]], 1e-9),
                            "{r} {mu} {k} {a:?} {w:?}"
                        );
                    }
                    // A pull away from the face is in neither cone.
                    let n = p.normal();
                    assert!(!held.contains_wrench([-n[0], -n[1], 0.0], 1e-9));
                    assert!(!p.contains_wrench([-n[0], -n[1], 0.0], 1e-9));
                }
            }
        }
    }
}

#[test]
fn a_face_shorter_than_a_millionth_of_the_part_is_too_short() {
    let e = Pusher::line("tiny", [20.0, 0.0], [20.0, 1e-6], 0.3, 12.9).unwrap_err();
    assert_eq!(e, PusherError::TooShort(1e-6));
    assert!(e
        .to_string()
        .contains("too short against the object's size"));
    assert!(Pusher::line("short", [20.0, 0.0], [20.0, 2e-5], 0.3, 12.9).is_ok());
}

#[test]
fn point_pusher_balance_needs_alignment() {
    let p = Pusher::point("tip", [0.0, -12.5], [0.0, 2.0], 0.5, 30.0).unwrap();
    assert_eq!(p.normal(), [0.0, 1.0]);
    assert!(p.gravity_balance([0.0, 0.0], 1e-9).balanced);
    let off = p.gravity_balance([1.0, 0.0], 1e-9);
    assert!(!off.balanced && (off.offset + 1.0).abs() < 1e-12);
}

#[test]
fn rejects_bad_pushers() {
    assert_eq!(
        Pusher::line("x", [0.0, 0.0], [0.0, 0.0], 0.2, 1.0).unwrap_err(),
        PusherError::ZeroLength
    );
    assert_eq!(
        Pusher::point("x", [0.0, 0.0], [0.0, 0.0], 0.2, 1.0).unwrap_err(),
        PusherError::ZeroNormal
    );
    assert!(matches!(
        Pusher::line("x", [0.0, 0.0], [1.0, 0.0], -0.1, 1.0).unwrap_err(),
        PusherError::NegativeFriction(_)
    ));
    for mu in [1e6, 1e12, 1e300] {
        assert_eq!(
            Pusher::line("x", [0.0, 0.0], [1.0, 0.0], mu, 1.0).unwrap_err(),
            PusherError::FrictionTooLarge(mu)
        );
        assert!(Pusher::point("x", [0.0, 0.0], [0.0, 1.0], mu, 1.0).is_err());
    }
    // Large but representable.
    assert!(Pusher::line("x", [0.0, 0.0], [1.0, 0.0], 1e4, 1.0).is_ok());
}
