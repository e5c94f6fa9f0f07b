//! Neurally directed program search (NDPS, the paper's Algorithm 1): imitation-guided local
//! search over the programs of a sketch.
//!
//! The pieces so far: [`LabelledHistories`], the histories the search imitates the oracle on
//! (from the oracle's rollouts, then DAgger-like from the program's); the imitation distance
//! ([`discrete_distance`], [`continuous_distance`]); and exact least squares for the
//! parameters a template is linear in ([`linear_params`], [`least_squares`]); and Bayesian
//! optimisation in a box ([`minimize`]) for the rest; the [`Fitter`]s, which fit a template's
//! θ by Bayesian optimisation ([`BayesFitter`]) or MaxSMT ([`MaxSmtFitter`]); and the
//! [`Runner`], which runs the loop of Algorithm 1 over a sketch's templates (or the paper's
//! Naive ablation), with hooks on every step.
//!
//! The search takes any source of environments ([`pirl_core::EnvFactory`]: a registry entry,
//! or `pirl_core::env_factory` over a closure) and any oracle ([`pirl_core::Oracle`]: a trained
//! network, or a closure from a history to an action). `examples/own_env.rs` brings both of its
//! own: a room with a heater, and a thermostat written by hand, which NDPS turns into a program.

#![warn(missing_docs)]

mod bayes;
mod distance;
mod fit;
mod histories;
mod least_squares;
mod linalg;
mod naive;
pub mod paper;
mod progress;
mod round;
mod run;
mod scale;
mod search;
mod tune;

pub use bayes::{minimize, BayesConfig, Minimum};
pub use distance::{continuous_distance, discrete_distance, Weighting};
pub use fit::{BayesFitter, Fit, FitError, FitProblem, Fitter, MaxSmtFitter};
pub use histories::{HistoryError, LabelledHistories, Labels};
pub use least_squares::{least_squares, linear_params};
pub use pirl_core::{MeanReturn, Objective};
pub use pirl_smt::MaxSmtOptions;
pub use progress::{Phase, Watcher, Work};
pub use round::{Rounded, Rounding};
pub use run::{Hook, Runner};
pub use scale::parameter_scales;
pub use search::{Candidate, Found, Iteration, Part, Perturbation, SearchConfig, SearchError, StopReason};
pub use tune::Tuning;

/// The search's revision: raised whenever a change to the search makes it answer differently
/// on the same configuration, oracle and environment, so that a stage kept on disk from an
/// earlier revision (whose key holds this) is searched again rather than reused. Revision 2:
/// a neighbour may grow the current template into a branch of an `if`. Revision 3: fits of a
/// continuous output compare the program's outputs as the environment clips them.
pub const SEARCH_REVISION: u32 = 3;
