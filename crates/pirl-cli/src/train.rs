//! `pirl train-oracle`: trains a neural oracle, showing progress, and writes its record.
//!
//! DIR receives the oracle (`oracle.json`, `oracle.safetensors`), the resumable state
//! (`train-state.*`), the learning curve (`curve.csv`, `curve.png`) and the final
//! 100-episode greedy evaluation (`eval.json`). Ctrl-C stops at the end of the current episode
//! after a checkpoint; `--resume` continues the run exactly where it stopped.

use crate::progress::Reporter;
use crate::{experiment_error, InputError, Interrupted};
use pirl_experiments::record::{train_into, Trained};
use pirl_neural::{
    checkpointed_config, resume_oracle, train_oracle, Algo, CheckpointError, OracleConfig, RunOptions,
    TrainingOutcome,
};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// The environment id.
    #[arg(long)]
    env: String,
    /// The run's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Directory for the oracle, checkpoints, learning curve and evaluation.
    #[arg(long)]
    out: PathBuf,
    /// The algorithm (default: the configuration's).
    #[arg(long, value_enum)]
    algo: Option<AlgoArg>,
    /// A configuration file instead of the environment's default.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Override the step budget.
    #[arg(long, value_parser = crate::args::count)]
    steps: Option<usize>,
    /// For Racing-v0: the track to train on, instead of the configuration's.
    #[arg(long)]
    track: Option<String>,
    /// Continue the run checkpointed in --out.
    #[arg(long)]
    resume: bool,
    /// Steps between checkpoints.
    #[arg(long, default_value_t = 10_000, value_parser = crate::args::count)]
    checkpoint_every: usize,
    /// Print the result as JSON: `{"env", "algo", "seed", "steps", "seconds", "out",
    /// "evaluation": {"episodes", "mean", "std", "min", "max"}}`.
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum AlgoArg {
    Dqn,
    Ddpg,
    Td3,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let started = Instant::now();
    let _out = crate::lock_out(&args.out)?;
    let (config, trained) = if args.resume {
        if args.config.is_some() || args.algo.is_some() {
            return Err(InputError(
                "--resume continues the saved run with its own configuration: drop --config and --algo"
                    .into(),
            )
            .into());
        }
        let config = resumed_config(&args.out)?;
        if config.env != args.env {
            return Err(InputError(format!(
                "{} holds a run on {}, not {}",
                args.out.display(),
                config.env,
                args.env
            ))
            .into());
        }
        let trained = train_with_progress(&config, args.seed, &args.out, args.checkpoint_every, |options| {
            resume_oracle(options, args.steps)
        })?;
        (config, trained)
    } else {
        let config = configuration(args)?;
        let trained = train_with_progress(&config, args.seed, &args.out, args.checkpoint_every, |options| {
            train_oracle(&config, args.seed, options)
        })?;
        (config, trained)
    };
    let seconds = started.elapsed().as_secs_f64();
    let e = &trained.evaluation;
    if args.json {
        let r = |v: f64| pirl_core::rounded(v, 4);
        let report = serde_json::json!({
            "env": config.env,
            "algo": config.algo.name(),
            "seed": args.seed,
            "steps": trained.steps,
            "seconds": pirl_core::rounded(seconds, 2),
            "out": args.out.display().to_string(),
            "evaluation": {
                "episodes": trained.returns.len(),
                "mean": r(e.mean),
                "std": r(e.std),
                "min": r(e.min),
                "max": r(e.max),
            },
        });
        outln!("{report}");
        return Ok(());
    }
    outln!(
        "{} {} seed {}: {} steps in {seconds:.1} s; greedy over 100 episodes: {:.2} ± {:.2} (min {:.2}, max {:.2})",
        config.env,
        config.algo.name(),
        args.seed,
        trained.steps,
        e.mean,
        e.std,
        e.min,
        e.max
    );
    Ok(())
}

/// Runs `start` with a progress bar, Ctrl-C as a request to stop after a checkpoint, and the
/// oracle's record written at the end.
fn train_with_progress(
    config: &OracleConfig,
    seed: u64,
    dir: &Path,
    checkpoint_every: usize,
    start: impl FnOnce(RunOptions) -> Result<TrainingOutcome, pirl_neural::TrainError>,
) -> anyhow::Result<pirl_neural::TrainedOracle> {
    let trained = train_into(
        config,
        seed,
        dir,
        checkpoint_every,
        &mut Reporter::default(),
        start,
    )
    .map_err(experiment_error)?;
    match trained {
        Trained::Interrupted { step } => {
            eprintln!(
                "interrupted at step {step}; continue with: pirl train-oracle --env {} --out {} --resume",
                config.env,
                dir.display()
            );
            Err(Interrupted.into())
        }
        Trained::Done(trained) => Ok(*trained),
    }
}

/// The configuration of the run in `dir`.
fn resumed_config(dir: &Path) -> anyhow::Result<OracleConfig> {
    checkpointed_config(dir).map_err(|e| {
        match e {
            CheckpointError::Io { path, source } => InputError(format!(
                "{}: cannot read it ({source}): --resume needs the directory of a checkpointed run",
                path.display()
            )),
            e => InputError(e.to_string()),
        }
        .into()
    })
}

/// The configuration a fresh run uses: the file or the default, with the overrides.
fn configuration(args: &Args) -> anyhow::Result<OracleConfig> {
    let mut config = match &args.config {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| InputError(format!("{}: cannot read it: {e}", path.display())))?;
            OracleConfig::from_toml(&text).map_err(|e| InputError(format!("{}: {e}", path.display())))?
        }
        None => OracleConfig::default_for(&args.env).map_err(|e| InputError(e.to_string()))?,
    };
    if config.env != args.env {
        return Err(InputError(format!(
            "the configuration is for {}, not {}",
            config.env, args.env
        ))
        .into());
    }
    if let Some(algo) = args.algo {
        let algo = match algo {
            AlgoArg::Dqn => Algo::Dqn,
            AlgoArg::Ddpg => Algo::Ddpg,
            AlgoArg::Td3 => Algo::Td3,
        };
        config = config.with_algo(algo).map_err(|e| InputError(e.to_string()))?;
    }
    if args.track.is_some() {
        config.track = args.track.clone();
    }
    if let Some(steps) = args.steps {
        config.set_total_steps(steps);
    }
    Ok(config)
}
