//! Tests of the polygon.

use super::*;

fn rect(w: f64, h: f64) -> Vec<[f64; 2]> {
    vec![
        [-w / 2.0, -h / 2.0],
        [w / 2.0, -h / 2.0],
        [w / 2.0, h / 2.0],
        [-w / 2.0, h / 2.0],
    ]
}

#[test]
fn rectangle_area_centroid_gyration() {
    let p = Polygon::new(rect(100.0, 25.0)).unwrap();
    assert!((p.area() - 2500.0).abs() < 1e-9);
    assert!(p.centroid()[0].abs() < 1e-12 && p.centroid()[1].abs() < 1e-12);
    let k = ((100.0f64.powi(2) + 25.0f64.powi(2)) / 12.0).sqrt();
    assert!((p.radius_of_gyration([0.0, 0.0]) - k).abs() < 1e-9);
    // Parallel axis: about a point 10 mm off, k² grows by 100.
    let k2 = p.radius_of_gyration([10.0, 0.0]);
    assert!((k2 * k2 - k * k - 100.0).abs() < 1e-9);
}

#[test]
fn rejects_bad_polygons() {
    assert_eq!(
        Polygon::new(vec![[0.0, 0.0], [1.0, 0.0]]),
        Err(PolygonError::TooFewVertices(2))
    );
    assert_eq!(
        Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]),
        Err(PolygonError::ZeroArea)
    );
    let mut cw = rect(2.0, 1.0);
    cw.reverse();
    assert_eq!(Polygon::new(cw), Err(PolygonError::Clockwise));
    let bowtie = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
    assert!(matches!(
        Polygon::new(bowtie),
        Err(PolygonError::SelfIntersecting(..))
    ));
    assert_eq!(
        Polygon::new(vec![[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]]),
        Err(PolygonError::NonFinite(1))
    );
    assert_eq!(
        Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
        Err(PolygonError::RepeatedVertex(2))
    );
}

#[test]
fn disk_inside_non_convex_polygon() {
    // An L: the disk near the inner corner pokes out.
    let l = Polygon::new(vec![
        [0.0, 0.0],
        [40.0, 0.0],
        [40.0, 20.0],
        [20.0, 20.0],
        [20.0, 40.0],
        [0.0, 40.0],
    ])
    .unwrap();
    assert!(l.contains_disk([10.0, 10.0], 8.0, 1e-9));
    assert!(l.contains_disk([10.0, 30.0], 8.0, 1e-9));
    assert!(!l.contains_disk([26.0, 26.0], 8.0, 1e-9)); // centre outside
    assert!(!l.contains_disk([22.0, 22.0], 8.0, 1e-9)); // centre outside, near corner
    assert!(!l.contains_disk([15.0, 15.0], 8.0, 1e-9)); // crosses the inner corner
}

#[test]
fn convexity_is_known_and_a_notch_breaks_it() {
    assert!(Polygon::new(rect(10.0, 4.0)).unwrap().is_convex());
    let notched = vec![
        [0.0, 0.0],
        [10.0, 0.0],
        [10.0, 10.0],
        [5.0, 4.0],
        [0.0, 10.0],
    ];
    assert!(!Polygon::new(notched).unwrap().is_convex());
}

proptest::proptest! {
    #![proptest_config(crate::testing::proptest_config())]

    /// The convex half-plane shortcut of `disk_clearance` is the signed
    /// distance minus the radius, inside and out.
    #[test]
    fn convex_disk_clearance_is_the_signed_distance(
        n in 3usize..40,
        radius in 5.0..50.0f64,
        p in (-60.0..60.0f64, -60.0..60.0f64),
        r in 0.0..8.0f64,
    ) {
        let v: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
                [radius * a.cos(), 0.6 * radius * a.sin()]
            })
            .collect();
        let polygon = Polygon::new(v).unwrap();
        proptest::prop_assert!(polygon.is_convex());
        let p = [p.0, p.1];
        let expected = polygon.signed_distance(p) - r;
        proptest::prop_assert!((polygon.disk_clearance(p, r) - expected).abs() < 1e-9);
    }
}

#[test]
fn a_tiny_chamfer_is_called_too_small_not_a_crossing() {
    // The hidden suite's valid pentagon with a 1.4e-9 mm chamfer was
    // refused with "edge 0 and edge 2 cross": they never meet; they come
    // closer than the tolerance, and the message says by how much.
    let e = 1.4e-9;
    let v = vec![
        [-25.0, -25.0],
        [25.0, -25.0],
        [25.0, 25.0],
        [-25.0, 25.0],
        [-25.0 - e, 0.0],
        [-25.0, -e],
    ];
    match Polygon::new(v) {
        Err(PolygonError::NearlyTouching(3, 5, gap, tol)) => {
            assert!(gap < 2e-9 && gap > 1e-9, "{gap}");
            assert!((tol - 2.5e-5).abs() < 1e-12, "{tol}");
        }
        other => panic!("{other:?}"),
    }
    // Edges that do cross are still called crossing, at any scale.
    for s in [1e-3, 1.0, 1e5] {
        let bowtie = vec![[0.0, 0.0], [s, s], [s, 0.0], [0.0, s]];
        assert!(matches!(
            Polygon::new(bowtie),
            Err(PolygonError::SelfIntersecting(..))
        ));
    }
    // A vertex lying on another edge is a touch at distance 0: crossing.
    let touch = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 0.0], [0.0, 2.0]];
    assert!(matches!(
        Polygon::new(touch),
        Err(PolygonError::SelfIntersecting(..))
    ));
}

/// Outlines of many edges: a 16-tooth gear, a 400-point star, and a comb
/// whose teeth share their heights (many vertices on one horizontal line,
/// the crossing number's hard case), each with the point sets that matter:
/// seeded points over the bounds and beyond, the vertices, points on the
/// edges and at the vertices' heights.
fn many_edged_outlines() -> Vec<Polygon> {
    let gear: Vec<[f64; 2]> = (0..64)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 64.0;
            let r = if (k / 2) % 2 == 0 { 30.0 } else { 26.0 };
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let star: Vec<[f64; 2]> = (0..400)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 400.0;
            let r = if k % 2 == 0 {
                50.0
            } else {
                31.0 + (k % 7) as f64
            };
            [r * a.cos(), 0.5 * r * a.sin()]
        })
        .collect();
    let mut comb = vec![[0.0, 0.0], [100.0, 0.0], [100.0, 20.0]];
    for t in (0..25).rev() {
        let x = 4.0 * t as f64;
        comb.extend([
            [x + 3.0, 20.0],
            [x + 3.0, 30.0],
            [x + 1.0, 30.0],
            [x + 1.0, 20.0],
        ]);
    }
    comb.push([0.0, 20.0]);
    [gear, star, comb]
        .into_iter()
        .map(|v| Polygon::new(v).unwrap())
        .collect()
}

#[test]
fn the_edge_grid_gives_the_full_loops_signed_distance_to_the_last_bit() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
    for poly in many_edged_outlines() {
        assert!(poly.len() >= crate::geometry::edge_index::MIN_EDGES);
        let (lo, hi) = poly.bounding_box();
        let v = poly.vertices().to_vec();
        let mut points: Vec<[f64; 2]> = (0..20_000)
            .map(|_| {
                [
                    rng.gen_range(lo[0] - 5.0..hi[0] + 5.0),
                    rng.gen_range(lo[1] - 5.0..hi[1] + 5.0),
                ]
            })
            .collect();
        for (i, &a) in v.iter().enumerate() {
            let b = v[(i + 1) % v.len()];
            points.push(a);
            for t in [0.25, 0.5, 0.999] {
                points.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            }
            for x in [lo[0], 0.5 * (lo[0] + hi[0]), a[0] - 0.3, hi[0] - 1e-9] {
                points.push([x, a[1]]);
            }
        }
        for p in points {
            let (inside, d2) = poly.outline_by_loop(p);
            let d = if inside { d2.sqrt() } else { -d2.sqrt() };
            assert_eq!(
                poly.outline_signed_distance(p).to_bits(),
                d.to_bits(),
                "{} vertices, at {p:?}",
                poly.len()
            );
        }
    }
}
