//! Tests of the cone kernel.

use super::*;
use proptest::prelude::*;

fn pyramid() -> PolyCone {
    PolyCone::new(&[
        [1.0, 1.0, 1.0],
        [-1.0, 1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [1.0, -1.0, 1.0],
    ])
    .unwrap()
}

#[test]
fn pyramid_membership() {
    let k = pyramid();
    assert_eq!(k.rank(), 3);
    assert!(k.contains([0.0, 0.0, 1.0], 1e-9));
    assert!(k.contains([1.0, 1.0, 1.0], 1e-9));
    assert!(!k.contains([0.0, 0.0, -1.0], 1e-9));
    assert!(!k.contains([1.1, 0.0, 1.0], 1e-9));
}

#[test]
fn flat_fan_membership() {
    let k = PolyCone::new(&[[1.0, 0.0, 1.0], [-1.0, 0.0, 1.0]]).unwrap();
    assert_eq!(k.rank(), 2);
    assert!(k.contains([0.5, 0.0, 1.0], 1e-9));
    assert!(!k.contains([0.5, 1e-6, 1.0], 1e-9));
    assert!(!k.contains([2.0, 0.0, 1.0], 1e-9));
}

#[test]
fn not_pointed_is_rejected() {
    assert!(PolyCone::new(&[[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]]).is_none());
    assert!(PolyCone::new(&[]).is_none());
}

#[test]
fn projection_onto_face() {
    let k = pyramid();
    let p = k.project([0.0, 0.0, -1.0], [1.0; 3], 1e-9);
    assert!(!p.inside);
    assert!(norm3(p.point) < 1e-12);
    let p = k.project([3.0, 0.0, 1.0], [1.0; 3], 1e-9);
    // Nearest point on the facet x = z.
    assert!((p.point[0] - 2.0).abs() < 1e-12 && (p.point[2] - 2.0).abs() < 1e-12);
}

fn vec3() -> impl Strategy<Value = Vec3> {
    prop::array::uniform3(-10.0..10.0f64)
}

proptest! {
    #![proptest_config(crate::testing::proptest_config())]

    /// KKT conditions of `min |x − Gλ|²_W, λ ≥ 0`: the projection is in the
    /// cone, the residual `r = W (x − p)` has `g_i · r ≤ 0` for every
    /// generator, and `p · r = 0`.
    #[test]
    fn projection_satisfies_kkt(x in vec3(), w0 in 0.1..10.0f64, w2 in 0.1..1000.0f64,
                                tilt in -0.9..0.9f64) {
        let k = PolyCone::new(&[
            [1.0 + tilt, 0.3, 1.0],
            [-0.7, 1.0, 1.0],
            [-1.0, -1.0 + tilt, 1.0],
            [0.8, -1.0, 1.0 + tilt],
        ]).unwrap();
        let w = [w0, 1.0, w2];
        let p = k.project(x, w, 1e-9);
        prop_assert!(k.contains(p.point, 1e-9));
        let r = [w[0] * (x[0] - p.point[0]), w[1] * (x[1] - p.point[1]), w[2] * (x[2] - p.point[2])];
        let scale = norm3(x).max(1.0) * (w0.max(w2).max(1.0));
        for g in k.generators() {
            prop_assert!(dot3(*g, r) <= 1e-9 * scale * norm3(*g), "g·r = {}", dot3(*g, r));
        }
        prop_assert!(dot3(p.point, r).abs() <= 1e-9 * scale * norm3(x).max(1.0));
    }
}

#[test]
fn a_vector_that_is_not_finite_is_in_no_cone() {
    // The facet slacks of a NaN vector are NaN, and a `min` over them said
    // `+∞`: strictly inside. That certified box plans whose eq. (7)
    // overflowed.
    let k = PolyCone::new(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    assert!(k.contains([1.0, 1.0, 1.0], 1e-9));
    for x in [
        [f64::NAN, 1.0, 1.0],
        [f64::INFINITY, 1.0, 1.0],
        [1e308, 1e308, 1.0],
    ] {
        assert!(k.margin(x).is_nan(), "{x:?}");
        assert!(!k.contains(x, 1e-9), "{x:?}");
    }
}
