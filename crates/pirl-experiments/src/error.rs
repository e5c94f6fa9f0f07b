//! Why an experiment failed.

use std::path::PathBuf;
use thiserror::Error;

/// Why an experiment, or the record of a run, failed.
#[derive(Debug, Error)]
pub enum ExperimentError {
    /// The experiment's input is wrong (a track the paper does not train on, a sketch that
    /// does not parse, a program that does not fit its environment): the user's to fix.
    #[error("{0}")]
    Input(String),
    /// A stop was asked for (`pirl_core::stop`, Ctrl-C); what was finished is saved, and a
    /// run with the same settings resumes from it.
    #[error("interrupted")]
    Interrupted,
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        source: std::io::Error,
    },
    /// An oracle's configuration is missing or wrong.
    #[error(transparent)]
    Config(#[from] pirl_neural::ConfigError),
    /// Training an oracle failed.
    #[error(transparent)]
    Train(#[from] pirl_neural::TrainError),
    /// A search failed.
    #[error(transparent)]
    Search(#[from] pirl_ndps::SearchError),
    /// An environment refused a step.
    #[error(transparent)]
    Env(#[from] pirl_core::EnvError),
    /// A chart could not be drawn.
    #[error("drawing a chart: {0}")]
    Chart(String),
    /// A chart could not be encoded.
    #[error("encoding a chart: {0}")]
    Png(#[from] png::EncodingError),
    /// A record did not serialise.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
}

impl ExperimentError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Self::Io { path, source }
    }
}

/// What the experiments return.
pub type Result<T, E = ExperimentError> = std::result::Result<T, E>;
