//! `pirl reproduce`: the paper's tables re-run here, our numbers printed beside the paper's.
//! The tables and their pipeline are `pirl_experiments`'; this parses the arguments, shows
//! progress and prints the tables.

use crate::progress::Reporter;
use crate::search::ObjectiveArg;
use crate::show::read_source;
use pirl_experiments::pipeline::Pipeline;
use pirl_experiments::racing::RacingTables;
use pirl_experiments::table6::Table6;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    table: Table,
}

/// What every table's run takes.
#[derive(clap::Args)]
struct Common {
    /// Where the oracles, searches, programs, figures and tables go.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// The seed of oracle training and of the searches.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Redo every stage instead of reusing what an earlier run finished.
    #[arg(long)]
    fresh: bool,
    /// A smoke run on tiny budgets, to check the pipeline end to end; its numbers mean nothing.
    #[arg(long)]
    quick: bool,
    /// Print the report as JSON (what `table6.json` or `racing.json` holds) instead of the
    /// tables.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Subcommand)]
enum Table {
    /// Table 6: NDPS-SMT and NDPS-BOPT against the DQN oracle on classic control.
    Table6 {
        #[command(flatten)]
        common: Common,
        /// Episodes each program and oracle is evaluated over.
        #[arg(long, default_value_t = 100, value_parser = crate::args::episodes)]
        episodes: usize,
    },
    /// The racing experiment: Tables 1–5 and Figures 3–4 on TORCS's tracks.
    Racing {
        #[command(flatten)]
        common: Common,
        /// Only this training track (`g-track-1` or `aalborg`), with its transfer tracks.
        #[arg(long)]
        track: Option<String>,
        /// A sketch file for NDPS, NoAug, NoIF (without its conditionals) and Naive instead of
        /// the built-in PID sketch.
        #[arg(long)]
        sketch: Option<PathBuf>,
        /// Race every program the searches score with the tyres' grip this fraction below and
        /// above the car's too (0.03: 0.97 and 1.03), and score it by the slowest race (0: on
        /// the car as it is, as the paper's search).
        #[arg(long, default_value_t = 0.0, value_parser = crate::args::fraction)]
        grip_margin: f64,
        /// What the searches maximise over the races they must finish.
        #[arg(long, value_enum, default_value_t)]
        objective: ObjectiveArg,
        /// Races each search but Naive's tries when it tunes its program's constants on the
        /// lap time, its structure kept (default: 120, 4 with --quick); 0 returns them as
        /// imitation fitted them, the paper's searches.
        #[arg(long, value_parser = crate::args::evaluations)]
        tune: Option<usize>,
        /// The tuning races every program it tries with the tyres' grip this fraction below
        /// and above the car's too, and keeps the program that finishes the most of the three
        /// races, then the one whose worst race is best (0: on the car alone).
        #[arg(long, default_value_t = pirl_experiments::racing::TUNING_GRIP_MARGIN, value_parser = crate::args::fraction)]
        tune_grip_margin: f64,
    },
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let common = match &args.table {
        Table::Table6 { common, .. } | Table::Racing { common, .. } => common,
    };
    let _out = crate::lock_out(&common.out)?;
    let mut reporter = Reporter::default();
    let mut pipeline = Pipeline::new(&common.out, common.fresh, &mut reporter);
    let (document, json) = match &args.table {
        Table::Table6 { episodes, .. } => {
            let table = Table6 {
                seed: common.seed,
                episodes: *episodes,
                quick: common.quick,
            };
            let report = table.run(&mut pipeline).map_err(crate::experiment_error)?;
            let json = serde_json::to_string(&report)?;
            (report.document, json)
        }
        Table::Racing {
            track,
            sketch,
            grip_margin,
            objective,
            tune,
            tune_grip_margin,
            ..
        } => {
            let tables = RacingTables {
                seed: common.seed,
                quick: common.quick,
                track: track.clone(),
                sketch: sketch.as_ref().map(read_source).transpose()?,
                grip_margin: *grip_margin,
                objective: (*objective).into(),
                tuning: *tune,
                tuning_grip_margin: *tune_grip_margin,
            };
            let report = tables.run(&mut pipeline).map_err(crate::experiment_error)?;
            let json = serde_json::to_string(&report)?;
            (report.document, json)
        }
    };
    if common.json {
        outln!("{json}");
    } else {
        outln!("{}", document.to_markdown().trim_end());
    }
    Ok(())
}
