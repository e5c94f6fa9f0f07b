//! `pirl._pirl`, the native half of the `pirl` Python package: pirl's environments stepped in
//! Rust (one at a time, or many across threads); programs parsed, printed, run as policies and
//! verified; neural oracles trained and loaded; and NDPS on pirl's or Python's environments,
//! imitating pirl's or Python's oracles. The package's Python half (`python/pirl`) makes these Gymnasium environments and
//! registers them; users import `pirl`, not this module.

mod env;
mod errors;
mod options;
mod oracle;
mod program;
mod search;
mod signals;
mod vector;
mod verify;

use pyo3::prelude::*;

/// The module `pirl._pirl`.
#[pymodule]
fn _pirl(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    m.add_class::<env::NativeEnv>()?;
    m.add_class::<vector::NativeVecEnv>()?;
    m.add_class::<program::Program>()?;
    m.add_class::<program::NativePolicy>()?;
    m.add_function(wrap_pyfunction!(program::evaluate, m)?)?;
    m.add_class::<oracle::NeuralOracle>()?;
    m.add_function(wrap_pyfunction!(oracle::train_oracle, m)?)?;
    m.add_function(wrap_pyfunction!(oracle::load, m)?)?;
    m.add_class::<search::SearchResult>()?;
    m.add_function(wrap_pyfunction!(search::search, m)?)?;
    m.add_class::<verify::Verification>()?;
    m.add_function(wrap_pyfunction!(verify::verify, m)?)?;
    m.add_function(wrap_pyfunction!(env::catalog_json, m)?)?;
    m.add_function(wrap_pyfunction!(env::env_ids, m)?)?;
    m.add_function(wrap_pyfunction!(program::episode_seed, m)?)?;
    Ok(())
}
