//! An environment's options as Python passes them (keyword arguments), read into
//! [`EnvOptions`]: an unknown option or a value of the wrong kind is an error that names it.

use crate::errors::pirl_error;
use pirl_envs::{EnvOptions, EnvSpec};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The options every environment takes, as keyword arguments.
const KNOWN: &str = "max_steps, track, laps, brake, random_start, grip";

/// Reads `options` (keyword arguments; `None` for none).
pub fn env_options(options: Option<&Bound<'_, PyDict>>) -> PyResult<EnvOptions> {
    let mut read = EnvOptions::default();
    let Some(options) = options else {
        return Ok(read);
    };
    for (key, value) in options.iter() {
        let key: String = key.extract()?;
        if value.is_none() {
            continue;
        }
        let wrong = |kind: &str| pirl_error(format!("option `{key}` must be {kind}, not {value}"));
        match key.as_str() {
            "max_steps" => {
                read.max_steps = Some(value.extract().map_err(|_| wrong("a positive whole number"))?)
            }
            "track" => read.track = Some(value.extract().map_err(|_| wrong("a track's name or file"))?),
            "laps" => read.laps = Some(value.extract().map_err(|_| wrong("a positive whole number"))?),
            "brake" => read.brake = Some(value.extract().map_err(|_| wrong("True or False"))?),
            "random_start" => read.random_start = Some(value.extract().map_err(|_| wrong("True or False"))?),
            "grip" => read.grip = Some(value.extract().map_err(|_| wrong("a positive number"))?),
            _ => return Err(pirl_error(format!("unknown option `{key}`; known: {KNOWN}"))),
        }
    }
    if read.max_steps == Some(0) || read.laps == Some(0) {
        return Err(pirl_error("`max_steps` and `laps` must be at least 1"));
    }
    if read.grip.is_some_and(|g| !(g.is_finite() && g > 0.0)) {
        return Err(pirl_error("`grip` must be a positive number"));
    }
    Ok(read)
}

/// The checked spec of environment `id` with `options`.
pub fn env_spec(id: &str, options: Option<&Bound<'_, PyDict>>) -> PyResult<EnvSpec> {
    EnvSpec::new(id, &env_options(options)?).map_err(pirl_error)
}
