//! The paper's experiments as a library: what `pirl reproduce`, `pirl train-oracle` and
//! `pirl search` run, for code that wants the same runs and records.
//!
//! - [`pipeline`]: one reproduction pipeline for every table, its stages keyed by their
//!   serialised configuration, reused when an earlier run finished them.
//! - [`table6`] and [`racing`]: the paper's tables, each a value to run in a pipeline.
//! - [`table`]: the one table type they report in, rendered to Markdown and JSON.
//! - [`record`]: the folders of single runs (an oracle's training, a search), which the
//!   tables' stages are made of.
//! - [`plot`]: the charts of those records and of the paper's figures.
//! - [`track_map`]: a track from above with a race's trajectory coloured by speed.
//! - [`fidelity`]: the racing simulator against the recordings of real TORCS.
//! - [`propel`]: lift and project (`pirl_propel`) run into a folder, resumable, with its chart.
//!
//! `examples/table6_quick.rs` runs Table 6 on its smoke budget from code.

#![warn(missing_docs)]

mod error;
pub mod fidelity;
pub mod pipeline;
pub mod plot;
pub mod propel;
pub mod racing;
pub mod record;
pub mod table;
pub mod table6;
pub mod track_map;

pub use error::{ExperimentError, Result};

use pirl_lang::{parse_program, Program};
use pirl_neural::OracleConfig;
use std::path::Path;

/// Every table's evaluation episodes (and a race's faults) are seeded from this: apart from
/// the seeds training and search draw from, and what `pirl eval --seed` takes to replay a row.
pub const EVALUATION_SEED: u64 = 12_345;

/// The name of a run's budgets, in reports.
fn budget_name(quick: bool) -> &'static str {
    if quick {
        "quick"
    } else {
        "default"
    }
}

/// The shipped oracle configuration of `env`, cut to 3,000 steps for a quick run.
fn shipped_oracle_config(env: &str, quick: bool) -> Result<OracleConfig> {
    let mut config = OracleConfig::default_for(env)?;
    if quick {
        config.set_total_steps(3_000);
    }
    Ok(config)
}

/// A search stage's programs: the search's answer, and the same with its constants rounded
/// for a reader.
#[derive(Clone, Debug, PartialEq)]
pub struct Programs {
    /// The answer (`program.pirl`).
    pub program: Program,
    /// Its constants rounded (`program-rounded.pirl`).
    pub rounded: Program,
}

/// The programs a search stage left in `dir`, if they are there and parse.
fn read_programs(dir: &Path) -> Option<Programs> {
    let read = |file: &str| parse_program(&std::fs::read_to_string(dir.join(file)).ok()?).ok();
    Some(Programs {
        program: read("program.pirl")?,
        rounded: read("program-rounded.pirl")?,
    })
}
