//! pirl's environments.
//!
//! The classic-control tasks of the paper's appendix, numerically the same as Gymnasium 1.4.0:
//! the state evolves in float64 with Gymnasium's integration order, clipping, wrapping and
//! thresholds, and observations are rounded to float32 as Gymnasium returns them. Initial states
//! come from pirl's own portable generator, so a seed gives the same episode on every machine
//! (not the episode Gymnasium's NumPy generator would give). And `Racing-v0` ([`racing`]), car
//! racing on TORCS's tracks through the SCR sensors. [`make`] builds any of them by id;
//! [`catalog`] lists them, their sensors and the shipped tracks.

#![warn(missing_docs)]

pub mod catalog;
pub mod classic;
pub mod racing;
mod registry;

pub use registry::{make, EnvOptions, EnvSpec, SpecError, UnknownEnv, DEFAULT_TRACK, ENV_IDS};
