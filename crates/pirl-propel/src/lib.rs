//! Lift and project (PROPEL; Verma, Le, Yue and Chaudhuri, NeurIPS 2019): programs that get as
//! good as a neural policy can make them, by alternating a neural update near the program and
//! a projection back onto programs.
//!
//! NDPS imitates a fixed oracle, which may do what no program of the sketch can. Here the
//! oracle is rebuilt each round around the program: a [`MixedPolicy`] (the program plus a
//! small, trained [`Residual`]) only ever asks for what the program nearly does, and NDPS,
//! started from the program, projects it back. [`Propel`] runs the loop with hooks, as
//! `pirl_ndps::Runner` runs a search; [`store`] keeps its rounds in a directory to resume from.

#![warn(missing_docs)]

mod mixed;
mod propel;
mod residual_env;
pub mod store;

pub use mixed::{MixedPolicy, Residual};
pub use propel::{Propel, PropelConfig, PropelState, PropelStop, Propelled, Round, RoundHook};
pub use residual_env::{ResidualEnv, ResidualFactory};

use thiserror::Error;

/// Why a loop failed.
#[derive(Debug, Error)]
pub enum PropelError {
    /// The program does not drive the environment.
    #[error(transparent)]
    Bind(#[from] pirl_lang::BindError),
    /// A residual cannot be made for this environment.
    #[error("{0}")]
    Unsuitable(String),
    /// A lift failed.
    #[error(transparent)]
    Train(#[from] pirl_neural::TrainError),
    /// The environment refused a step of the mixed policy's evaluation after a lift.
    #[error(transparent)]
    Env(#[from] pirl_core::EnvError),
    /// A projection failed.
    #[error(transparent)]
    Search(#[from] pirl_ndps::SearchError),
    /// The loop was stopped before its start program was scored.
    #[error("the loop was stopped before its start program was scored")]
    Stopped,
    /// The saved loop could not be written or read.
    #[error(transparent)]
    Store(#[from] store::StoreError),
}
