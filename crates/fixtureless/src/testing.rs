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
