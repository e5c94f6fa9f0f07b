//! The budget of pirl's fuzz targets (each crate's `tests/fuzz.rs`), in one place.
//!
//! The test command runs each target on a fixed number of cases drawn from a fixed seed, so that
//! the suite passes or fails the same way every time: an input that breaks something is found by
//! a longer run, kept in the target's `fuzz.proptest-regressions`, and from then on replayed first
//! by every run. To fuzz longer, set `PROPTEST_CASES`: the cases are then drawn afresh (or from
//! `PROPTEST_RNG_SEED`).

#![warn(missing_docs)]

use proptest::test_runner::{Config, RngSeed};

/// The seed of the test command's fuzz cases.
pub const CI_SEED: u64 = 0x7069_726c_667a_7a31;

/// The configuration of a target whose test-command budget is `ci` cases and whose cases cost
/// about `cost` times an ordinary one's: `PROPTEST_CASES / cost` fresh cases when that is set.
pub fn budget(ci: u32, cost: u32) -> Config {
    match std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse::<u32>().ok())
    {
        Some(cases) => Config {
            cases: (cases / cost.max(1)).max(1),
            ..Config::default()
        },
        None => Config {
            cases: ci,
            rng_seed: RngSeed::Fixed(CI_SEED),
            ..Config::default()
        },
    }
}
