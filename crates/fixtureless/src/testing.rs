//! Test support: property tests run from a fixed seed so that they are
//! deterministic (never flaky); change the seed here to explore further.

use proptest::test_runner::{Config, RngSeed};

/// The configuration every property test of the crate uses.
pub(crate) fn proptest_config() -> Config {
    Config {
        cases: 512,
        rng_seed: RngSeed::Fixed(0x5EED_F1C5),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A U section of the given outer width and height (mm), centred on the
/// origin, its arms `arm` and its floor `floor` thick, the groove open
/// towards `+z`.
pub(crate) fn u_section(width: f64, height: f64, arm: f64, floor: f64) -> crate::geometry::Polygon {
    let (w, h) = (0.5 * width, 0.5 * height);
    crate::geometry::Polygon::new(vec![
        [-w, -h],
        [w, -h],
        [w, h],
        [w - arm, h],
        [w - arm, -h + floor],
        [-w + arm, -h + floor],
        [-w + arm, h],
        [-w, h],
    ])
    .expect("a U section with arms and floor thinner than the block is a valid polygon")
}
