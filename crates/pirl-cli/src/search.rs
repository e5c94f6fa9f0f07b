//! `pirl search`: NDPS from a trained oracle, writing the program and the search's record.
//!
//! DIR receives `program.pirl` (with its `#!` header), `program.json` and `program-rounded.pirl`
//! (its constants rounded for a reader), `search.jsonl` (one
//! JSON line per iteration, written as it happens), and `reward.png` and `distance.png` (per
//! iteration).

use crate::progress::Reporter;
use crate::show::read_source;
use crate::{experiment_error, InputError, Interrupted};
use pirl_core::{ActionSpace, EnvFactory};
use pirl_envs::DEFAULT_TRACK;
use pirl_experiments::racing::{
    grip_perturbations, race_search, race_spec, tuning_with_grip_margin, RaceObjective, TUNING_GRIP_MARGIN,
};
use pirl_experiments::record::search_into;
use pirl_lang::{Sketch, Style};
use pirl_ndps::paper::{self, ClassicFitter};
use pirl_ndps::{Runner, SearchConfig, StopReason};
use pirl_neural::{env_spec, load_oracle, NeuralPolicy};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The environment id (default: the oracle's).
    #[arg(long)]
    env: Option<String>,
    /// The directory of a trained oracle (`pirl train-oracle --out`).
    #[arg(long)]
    oracle: PathBuf,
    /// How template parameters are fitted (default: smt for discrete actions; continuous ones,
    /// a race's steering and throttle among them, by Bayesian optimisation, as the racing
    /// tables fit them).
    #[arg(long, value_enum)]
    fitter: Option<FitterArg>,
    /// The search's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Where the program and the record go.
    #[arg(long)]
    out: PathBuf,
    /// A sketch file (default: the classic-control sketch for discrete actions, the
    /// continuous-control sketch for continuous ones, the PID sketch for a race).
    #[arg(long)]
    sketch: Option<PathBuf>,
    /// Iterations at most (default: the paper's budget, 10 for Table 6's tasks, 20 for a race).
    #[arg(long, value_parser = crate::args::count)]
    iterations: Option<usize>,
    /// Episodes each program's reward is averaged over (default: 500; 1 for a race from the
    /// grid, which is deterministic).
    #[arg(long, value_parser = crate::args::episodes)]
    reward_episodes: Option<usize>,
    /// For a race: every program is also raced with the tyres' grip this fraction below and
    /// above the car's, and scored by the slowest race (default: 0, on the car as it is, as
    /// the racing tables).
    #[arg(long, value_parser = crate::args::fraction)]
    grip_margin: Option<f64>,
    /// For a race: what the search maximises over the races it must finish (default:
    /// lap-time, as the racing tables).
    #[arg(long, value_enum)]
    objective: Option<ObjectiveArg>,
    /// Programs tried in tuning the program found on the objective (each scored as the search
    /// scores one: a race, or the reward episodes), its θ moved around the values imitation
    /// fitted (default: 120 for a race, as the racing tables tune; none for the other tasks,
    /// as Table 6's NDPS rows, whose PROPEL projections tune with 400 in a box twice as wide,
    /// and from the best program without an `if` too where the one found has some); 0 returns
    /// θ as imitation fitted them, the paper's search.
    #[arg(long, value_parser = crate::args::evaluations)]
    tune: Option<usize>,
    /// For a race: the tuning races every program it tries with the tyres' grip this
    /// fraction below and above the car's too (default: 0.1, as the racing tables; 0: on the
    /// car alone).
    #[arg(long, value_parser = crate::args::fraction)]
    tune_grip_margin: Option<f64>,
    /// Every template parameter is searched within ±this (default: 2).
    #[arg(long, value_parser = crate::args::positive)]
    bound: Option<f64>,
    /// Print the result as JSON: `{"env", "objective", "score", "episodes", "iterations",
    /// "stop", "program", "removed", "rounded": {"program", "score"}, "out"}`.
    #[arg(long)]
    json: bool,
}

/// The fitter, as the command line names it.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FitterArg {
    /// MaxSMT with Z3 (the paper's NDPS-SMT).
    Smt,
    /// Bayesian optimisation (the paper's NDPS-BOPT).
    Bayes,
}

/// What a racing search maximises, as the command line names it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum ObjectiveArg {
    /// The average lap.
    #[default]
    LapTime,
    /// The reward per step: speed along the track's axis, less its part across the axis and
    /// off it.
    RewardPerStep,
}

impl From<ObjectiveArg> for RaceObjective {
    fn from(objective: ObjectiveArg) -> Self {
        match objective {
            ObjectiveArg::LapTime => RaceObjective::LapTime,
            ObjectiveArg::RewardPerStep => RaceObjective::RewardPerStep,
        }
    }
}

impl From<FitterArg> for ClassicFitter {
    fn from(fitter: FitterArg) -> Self {
        match fitter {
            FitterArg::Smt => ClassicFitter::MaxSmt,
            FitterArg::Bayes => ClassicFitter::Bayes,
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
        let brake = manifest.config.brake.unwrap_or(true);
        let spec = race_spec(track, brake).map_err(experiment_error)?;
        let margin = args.grip_margin.unwrap_or(0.0);
        let search = race_search(
            &spec,
            args.objective.unwrap_or_default().into(),
            sketch,
            args.seed,
            false,
        );
        let tuning = tuning_with_grip_margin(
            args.tune.map_or(search.tuning.clone(), |n| {
                paper::RACING_TUNING.with_evaluations(n)
            }),
            track,
            brake,
            args.tune_grip_margin.unwrap_or(TUNING_GRIP_MARGIN),
        )
        .map_err(experiment_error)?;
        let config = SearchConfig {
            perturbations: grip_perturbations(track, brake, margin).map_err(experiment_error)?,
            tuning,
            ..search
        };
        (spec, config)
    } else {
        if args.grip_margin.is_some() || args.objective.is_some() || args.tune_grip_margin.is_some() {
            return Err(InputError(
                "--grip-margin, --tune-grip-margin and --objective are for a race; this oracle's \
                 env is not one"
                    .into(),
            )
            .into());
        }
        let spec = env_spec(&manifest.config)?;
        let actions = spec.make().action_space().clone();
        let sketch = sketch.unwrap_or_else(|| Sketch::for_actions(&actions));
        // MaxSMT fits decision trees; PID gains are fitted best by least squares.
        let fitter = args.fitter.unwrap_or(match actions {
            ActionSpace::Discrete { .. } => FitterArg::Smt,
            ActionSpace::Continuous(_) => FitterArg::Bayes,
        });
        let config = SearchConfig {
            tuning: args.tune.and_then(|n| paper::CLASSIC_TUNING.with_evaluations(n)),
            ..paper::classic(fitter.into(), sketch, args.seed)
        };
        (spec, config)
    };
    let config = SearchConfig {
        max_iterations: args.iterations.unwrap_or(paper_config.max_iterations),
        reward_episodes: args.reward_episodes.unwrap_or(paper_config.reward_episodes),
        bound: args.bound.unwrap_or(paper_config.bound),
        ..paper_config
    };
    let stage = spec.id().to_string();
    let runner = Runner::new(config.clone());
    let mut oracle = NeuralPolicy::new(network);
    let found = search_into(&stage, &args.out, runner, &mut Reporter::default(), |runner| {
        runner.run(&spec, &mut oracle)
    })
    .map_err(|e| {
        if let pirl_experiments::ExperimentError::Search(pirl_ndps::SearchError::Stopped { iteration }) = &e {
            eprintln!(
                "stopped at iteration {iteration}, before the search had a program; {} holds the log",
                args.out.join("search.jsonl").display()
            );
        }
        experiment_error(e)
    })?;
    if found.stop == StopReason::Interrupted {
        eprintln!(
            "stopped after iteration {}; the best program so far is in {}",
            found.log.last().map_or(0, |step| step.iteration),
            args.out.join("program.pirl").display()
        );
        return Err(Interrupted.into());
    }
    if args.json {
        let report = serde_json::json!({
            "env": spec.id(),
            "objective": config.objective.describe(found.reward),
            "score": pirl_core::rounded(found.reward, 4),
            "episodes": config.reward_episodes,
            "iterations": found.log.last().map_or(0, |step| step.iteration),
            "stop": found.stop.to_string(),
            "program": found.program.to_text(Style::Paper),
            "removed": found.simplified,
            "rounded": {
                "program": found.rounded.program.to_text(Style::Paper),
                "score": pirl_core::rounded(found.rounded.score, 4),
            },
            "out": args.out.display().to_string(),
        });
        outln!("{report}");
        return Ok(());
    }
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
    for line in &found.simplified {
        outln!("# removed: {line}");
    }
    outln!(
        "# with its constants rounded ({}; in program-rounded.pirl):",
        config.objective.describe(found.rounded.score)
    );
    for line in found
        .rounded
        .program
        .to_text(Style::Paper)
        .lines()
        .filter(|l| !l.starts_with("#!"))
    {
        outln!("# {line}");
    }
    Ok(())
}
