//! `pirl reproduce`: the paper's tables re-run here, our numbers printed beside the paper's.
//!
//! Each table is a module. A table's run keeps everything it makes under one directory and
//! reuses what an earlier run of the same settings finished (trained oracles, programs found),
//! so an interrupted run picks up where it stopped and a finished one re-prints at once.

pub(crate) mod racing;
mod table6;

use crate::train::train_and_record;
use anyhow::Context;
use pirl_lang::{parse_program, Program, Style};
use pirl_neural::{load_oracle, Network, OracleConfig};
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// How long one stage took, and whether it was reused from an earlier run.
#[derive(Serialize)]
pub struct Stage {
    stage: String,
    seconds: f64,
    reused: bool,
}

/// The name of a run's budgets, which a reused stage must have been run with.
fn budget(quick: bool) -> &'static str {
    if quick {
        "quick"
    } else {
        "default"
    }
}

/// The shipped oracle configuration of `env`, cut to 3,000 steps for a quick run.
fn shipped_oracle_config(env: &str, quick: bool) -> anyhow::Result<OracleConfig> {
    let mut config = OracleConfig::default_for(env)?;
    if quick {
        config.set_total_steps(3_000);
    }
    Ok(config)
}

/// The oracle in `dir` if it was trained there with `config` and `seed` (and `fresh` is not
/// asked), trained into it otherwise; and whether it was reused. The stage goes into `stages`
/// as `name`.
fn oracle_in(
    dir: &Path,
    config: &OracleConfig,
    seed: u64,
    fresh: bool,
    name: String,
    stages: &mut Vec<Stage>,
) -> anyhow::Result<(Network, bool)> {
    let started = Instant::now();
    let reusable = match load_oracle(dir) {
        Ok((manifest, network)) if !fresh && manifest.config == *config && manifest.seed == seed => {
            Some(network)
        }
        _ => None,
    };
    let reused = reusable.is_some();
    let network = match reusable {
        Some(network) => network,
        None => {
            eprintln!("training {name} into {}", dir.display());
            train_and_record(config, seed, dir)?.network
        }
    };
    stages.push(Stage {
        stage: name,
        seconds: started.elapsed().as_secs_f64(),
        reused,
    });
    Ok((network, reused))
}

/// Writes a finished search's program (creating its folder) and summary, and records its
/// stage.
fn save_search<S: Serialize>(
    program: &Program,
    program_path: &Path,
    summary: &S,
    summary_path: &Path,
    stage: String,
    seconds: f64,
    stages: &mut Vec<Stage>,
) -> anyhow::Result<()> {
    if let Some(dir) = program_path.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    pirl_core::write_atomically(program_path, program.to_text(Style::Paper).as_bytes())?;
    pirl_core::write_atomically(summary_path, &serde_json::to_vec_pretty(summary)?)?;
    stages.push(Stage {
        stage,
        seconds,
        reused: false,
    });
    Ok(())
}

/// What a search's `summary.json` must tell for the search to be reused.
trait SearchRecord: DeserializeOwned {
    /// How long the search took.
    fn seconds(&self) -> f64;
}

/// An earlier run's program for `stage`, if its summary and program are there, readable, and
/// accepted by `same`; then the stage goes into `stages` as reused.
fn reused_search<S: SearchRecord>(
    summary_path: &Path,
    program_path: &Path,
    stage: &str,
    stages: &mut Vec<Stage>,
    same: impl FnOnce(&S, &Program) -> bool,
) -> Option<Program> {
    let summary: S = serde_json::from_slice(&std::fs::read(summary_path).ok()?).ok()?;
    let program = parse_program(&std::fs::read_to_string(program_path).ok()?).ok()?;
    if !same(&summary, &program) {
        return None;
    }
    stages.push(Stage {
        stage: stage.to_string(),
        seconds: summary.seconds(),
        reused: true,
    });
    Some(program)
}

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    table: Table,
}

#[derive(clap::Subcommand)]
enum Table {
    /// Table 6: NDPS-SMT and NDPS-BOPT against the DQN oracle on classic control.
    Table6(table6::Args),
    /// The racing experiment: Tables 1–5 and Figures 3–4 on TORCS's tracks.
    Racing(racing::Args),
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    match &args.table {
        Table::Table6(args) => table6::run(args),
        Table::Racing(args) => racing::run(args),
    }
}
