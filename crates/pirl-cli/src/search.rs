//! `pirl search`: NDPS from a trained oracle, writing the program and the search's record.
//!
//! DIR receives `program.pirl` (with its `#!` header) and `program.json`, `search.jsonl` (one
//! JSON line per iteration, written as it happens), and `reward.png` and `distance.png` (per
//! iteration).

use crate::plot::{LineChart, Series};
use crate::reproduce::racing::{race_search, race_spec};
use crate::show::read_source;
use crate::{interrupt, InputError, Interrupted};
use anyhow::Context;
use pirl_core::Oracle;
use pirl_envs::EnvSpec;
use pirl_envs::DEFAULT_TRACK;
use pirl_lang::{Sketch, Style};
use pirl_ndps::paper::{self, ClassicFitter};
use pirl_ndps::{search, Found, Iteration, SearchConfig, SearchError, StopReason};
use pirl_neural::{env_spec, load_oracle, NeuralPolicy};
use std::io::Write;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// The environment id (default: the oracle's).
    #[arg(long)]
    env: Option<String>,
    /// The directory of a trained oracle (`pirl train-oracle --out`).
    #[arg(long)]
    oracle: PathBuf,
    /// How template parameters are fitted (default: smt; a race's steering and throttle are
    /// fitted by Bayesian optimisation, as the racing tables fit them).
    #[arg(long, value_enum)]
    fitter: Option<FitterArg>,
    /// The search's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Where the program and the record go.
    #[arg(long)]
    out: PathBuf,
    /// A sketch file (default: the classic-control sketch for discrete actions, the PID sketch
    /// for a race).
    #[arg(long)]
    sketch: Option<PathBuf>,
    /// Iterations at most (default: the paper's budget, 10 for Table 6's tasks, 15 for a race).
    #[arg(long, value_parser = crate::args::count)]
    iterations: Option<usize>,
    /// Episodes each program's reward is averaged over (default: 500; 1 for a race from the
    /// grid, which is deterministic).
    #[arg(long, value_parser = crate::args::episodes)]
    reward_episodes: Option<usize>,
    /// Every template parameter is searched within ±this (default: 2).
    #[arg(long, value_parser = crate::args::positive)]
    bound: Option<f64>,
}

/// The fitter, as the command line names it.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FitterArg {
    /// MaxSMT with Z3 (the paper's NDPS-SMT).
    Smt,
    /// Bayesian optimisation (the paper's NDPS-BOPT).
    Bayes,
}

impl From<FitterArg> for ClassicFitter {
    fn from(fitter: FitterArg) -> Self {
        match fitter {
            FitterArg::Smt => ClassicFitter::MaxSmt,
            FitterArg::Bayes => ClassicFitter::Bayes,
        }
    }
}

impl FitterArg {
    /// The name in file names and tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Smt => "smt",
            Self::Bayes => "bayes",
        }
    }
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let _out = crate::lock_out(&args.out)?;
    let (manifest, network) = load_oracle(&args.oracle).map_err(|e| InputError(e.to_string()))?;
    if let Some(env) = &args.env {
        if *env != manifest.config.env {
            return Err(InputError(format!(
                "the oracle in {} was trained on {}, not {env}",
                args.oracle.display(),
                manifest.config.env
            ))
            .into());
        }
    }
    let sketch = match &args.sketch {
        Some(path) => {
            let (name, text) = read_source(path)?;
            Some(Sketch::parse(&text).map_err(|e| InputError(format!("{name}:{e}")))?)
        }
        None => None,
    };
    // A racing oracle is imitated on the race the racing tables judge, by their search.
    let (spec, paper_config) = if manifest.config.env == "Racing-v0" {
        let track = manifest.config.track.as_deref().unwrap_or(DEFAULT_TRACK);
        if args.fitter == Some(FitterArg::Smt) {
            return Err(InputError(
                "MaxSMT fits discrete actions; a race's steering and throttle are fitted with \
                 --fitter bayes"
                    .into(),
            )
            .into());
        }
        let sketch = sketch.unwrap_or_else(Sketch::pid);
        // The oracle's own actions: with the brake unless it was trained without.
        let spec = race_spec(track, manifest.config.brake.unwrap_or(true))?;
        let config = race_search(&spec, sketch, args.seed, false);
        (spec, config)
    } else {
        let sketch = sketch.unwrap_or_else(Sketch::classic);
        let fitter = args.fitter.unwrap_or(FitterArg::Smt);
        let config = paper::classic(fitter.into(), sketch, args.seed);
        (env_spec(&manifest.config)?, config)
    };
    let config = SearchConfig {
        max_iterations: args.iterations.unwrap_or(paper_config.max_iterations),
        reward_episodes: args.reward_episodes.unwrap_or(paper_config.reward_episodes),
        bound: args.bound.unwrap_or(paper_config.bound),
        ..paper_config
    };
    let found = search_into(&spec, &mut NeuralPolicy::new(network), &config, &args.out)?;
    let episodes = match config.reward_episodes {
        1 => "1 episode".to_string(),
        n => format!("{n} episodes"),
    };
    outln!(
        "{}: {} ({episodes}; the search ended: {})\n{}",
        spec.id(),
        config.objective.describe(found.reward),
        found.stop,
        found.program.to_text(Style::Paper).trim_end()
    );
    Ok(())
}

/// Runs the search, logging each iteration to stderr and to `out/search.jsonl` as it happens,
/// then writes the program and the plots into `out` (see [`record_search`] for Ctrl-C).
pub fn search_into(
    spec: &EnvSpec,
    oracle: &mut dyn Oracle,
    config: &SearchConfig,
    out: &Path,
) -> anyhow::Result<Found> {
    record_search(spec, config, out, &mut |report| {
        search(spec, oracle, config, report)
    })
}

/// What runs a search, given where to report each iteration.
pub type Run<'a> =
    dyn FnMut(&mut dyn FnMut(&Iteration) -> ControlFlow<()>) -> Result<Found, SearchError> + 'a;

/// Runs `run` as [`search_into`] runs NDPS: each iteration logged to stderr and to
/// `out/search.jsonl`, the program and the plots written into `out` at the end. Ctrl-C stops
/// it within the iteration under way; the best program so far is written all the same, and the
/// answer is then [`Interrupted`].
pub fn record_search(
    spec: &EnvSpec,
    config: &SearchConfig,
    out: &Path,
    run: &mut Run,
) -> anyhow::Result<Found> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let log_path = out.join("search.jsonl");
    let mut log =
        std::fs::File::create(&log_path).with_context(|| format!("writing {}", log_path.display()))?;
    let mut failure = None;
    let found = run(&mut |step: &Iteration| {
        eprintln!(
            "{} iteration {}: {} histories, {} candidates, distance {:.1}, reward {:.2}: {}",
            spec.id(),
            step.iteration,
            step.histories,
            step.candidates,
            step.distance,
            step.reward,
            step.program
        );
        let line = serde_json::to_string(step).expect("plain data serialises");
        if let Err(e) = writeln!(log, "{line}").and_then(|()| log.flush()) {
            failure.get_or_insert(e);
        }
        if interrupt::requested() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    if let Some(e) = failure {
        return Err(e).with_context(|| format!("writing {}", log_path.display()));
    }
    let found = match found {
        Ok(found) => found,
        Err(SearchError::Stopped { iteration }) => {
            eprintln!(
                "stopped at iteration {iteration}, before the search had a program; {} holds \
                 the log",
                log_path.display()
            );
            return Err(Interrupted.into());
        }
        Err(e) => return Err(InputError(e.to_string()).into()),
    };
    // The program and its plots land whole even when a Ctrl-C's grace runs out meanwhile.
    let _landing = pirl_core::stop::hold();
    let text = found.program.to_text(Style::Paper);
    pirl_core::write_atomically(&out.join("program.pirl"), text.as_bytes())?;
    pirl_core::write_atomically(
        &out.join("program.json"),
        &serde_json::to_vec_pretty(&found.program)?,
    )?;
    let per_iteration =
        |f: fn(&Iteration) -> f64| found.log.iter().map(|s| (s.iteration as f64, f(s))).collect();
    for (file, label, f) in [
        (
            "reward.png",
            "mean reward",
            (|s: &Iteration| s.reward) as fn(&Iteration) -> f64,
        ),
        ("distance.png", "imitation distance", |s: &Iteration| s.distance),
    ] {
        let title = format!("NDPS on {} ({} seed {})", spec.id(), label, config.seed);
        LineChart {
            title: &title,
            x_label: "iteration",
            y_label: label,
            series: vec![Series {
                label,
                color: [31, 119, 180],
                points: per_iteration(f),
            }],
        }
        .write_png(&out.join(file))?;
    }
    if found.stop == StopReason::Interrupted {
        eprintln!(
            "stopped after iteration {}; the best program so far is in {}",
            found.log.last().map_or(0, |step| step.iteration),
            out.join("program.pirl").display()
        );
        return Err(Interrupted.into());
    }
    Ok(found)
}
