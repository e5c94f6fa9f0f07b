//! Neurally directed program search (NDPS, the paper's Algorithm 1): imitation-guided local
//! search over the programs of a sketch.
//!
//! The pieces so far: [`LabelledHistories`], the histories the search imitates the oracle on
//! (from the oracle's rollouts, then DAgger-like from the program's); the imitation distance
//! ([`discrete_distance`], [`continuous_distance`]); and exact least squares for the
//! parameters a template is linear in ([`linear_params`], [`least_squares`]).

#![warn(missing_docs)]

mod distance;
mod histories;
mod least_squares;

pub use distance::{continuous_distance, discrete_distance, Weighting};
pub use histories::{HistoryError, LabelledHistories, Labels};
pub use least_squares::{least_squares, linear_params};
