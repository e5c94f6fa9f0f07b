//! The exceptions the package raises. All are `ValueError`s, so code that catches bad input
//! the usual way catches pirl's too.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    pirl,
    PirlError,
    PyValueError,
    "Bad input to pirl: the message says what and where."
);
create_exception!(
    pirl,
    ParseError,
    PirlError,
    "A program's text does not parse: the message gives the line and column."
);
create_exception!(pirl, BindError, PirlError, "A program cannot act in an environment: it reads a sensor the environment lacks, or its outputs are not the environment's actions.");
create_exception!(pirl, StepError, PirlError, "An environment refused a step: an action outside its action space, or a step before `reset` or after the episode ended.");

/// Adds the exceptions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("PirlError", py.get_type::<PirlError>())?;
    m.add("ParseError", py.get_type::<ParseError>())?;
    m.add("BindError", py.get_type::<BindError>())?;
    m.add("StepError", py.get_type::<StepError>())?;
    Ok(())
}

/// `error` as a [`PirlError`].
pub fn pirl_error(error: impl std::fmt::Display) -> PyErr {
    PirlError::new_err(error.to_string())
}
