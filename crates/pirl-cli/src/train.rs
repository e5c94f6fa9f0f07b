//! `pirl train-oracle`: trains a neural oracle, showing progress, and writes its record.
//!
//! DIR receives the oracle (`oracle.json`, `oracle.safetensors`), the resumable state
//! (`train-state.*`), the learning curve (`curve.csv`, `curve.png`) and the final
//! 100-episode greedy evaluation (`eval.json`). Ctrl-C stops at the end of the current episode
//! after a checkpoint; `--resume` continues the run exactly where it stopped.

use crate::plot::{LineChart, Series};
use crate::{interrupt, InputError, Interrupted};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use pirl_neural::{
    resume_oracle, train_oracle, Algo, OracleConfig, Progress, RunOptions, TrainedOracle, TrainingOutcome,
};
use serde::Serialize;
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
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum AlgoArg {
    Dqn,
    Ddpg,
    Td3,
}

/// What `eval.json` holds.
#[derive(Serialize)]
struct EvalReport<'a> {
    env: &'a str,
    algo: &'static str,
    seed: u64,
    steps: usize,
    seconds: f64,
    episodes: usize,
    mean: f64,
    std: f64,
    min: f64,
    max: f64,
    returns: &'a [f64],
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
        let trained = train_with_progress(&config, &args.out, args.checkpoint_every, |options| {
            resume_oracle(options, args.steps)
        })?;
        (config, trained)
    } else {
        let config = configuration(args)?;
        let trained = train_with_progress(&config, &args.out, args.checkpoint_every, |options| {
            train_oracle(&config, args.seed, options)
        })?;
        (config, trained)
    };
    let seconds = started.elapsed().as_secs_f64();
    write_record(&args.out, &config, args.seed, seconds, &trained)?;
    let e = &trained.evaluation;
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

/// Trains a fresh oracle per `config` into `dir` and writes its record: what `pirl reproduce`
/// does for each oracle it lacks.
pub fn train_and_record(config: &OracleConfig, seed: u64, dir: &Path) -> anyhow::Result<TrainedOracle> {
    let started = Instant::now();
    let trained = train_with_progress(config, dir, 10_000, |options| train_oracle(config, seed, options))?;
    write_record(dir, config, seed, started.elapsed().as_secs_f64(), &trained)?;
    Ok(trained)
}

/// Runs `start` with a progress bar and Ctrl-C as a request to stop after a checkpoint.
fn train_with_progress(
    config: &OracleConfig,
    dir: &Path,
    checkpoint_every: usize,
    start: impl FnOnce(RunOptions) -> Result<TrainingOutcome, pirl_neural::TrainError>,
) -> anyhow::Result<TrainedOracle> {
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} steps {per_sec} {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let mut progress = |p: &Progress| {
        if p.step.is_multiple_of(250) || p.step == p.total {
            bar.set_length(p.total as u64);
            bar.set_position(p.step as u64);
            let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
            bar.set_message(format!(
                "{} return {} | eval {}",
                config.env,
                show(p.recent_return),
                show(p.eval_return)
            ));
        }
        !interrupt::requested()
    };
    let options = RunOptions {
        dir,
        checkpoint_every,
        final_episodes: 100,
        progress: &mut progress,
    };
    // A checkpoint that does not read back (damaged, or not pirl's) is the user's to fix.
    let outcome = start(options).map_err(|e| match e {
        pirl_neural::TrainError::Checkpoint(
            e
            @ (pirl_neural::CheckpointError::Manifest { .. } | pirl_neural::CheckpointError::Tensors { .. }),
        ) => InputError(e.to_string()).into(),
        e => anyhow::Error::from(e),
    })?;
    bar.finish_and_clear();
    match outcome {
        TrainingOutcome::Interrupted { step } => {
            eprintln!(
                "interrupted at step {step}; continue with: pirl train-oracle --env {} --out {} --resume",
                config.env,
                dir.display()
            );
            Err(Interrupted.into())
        }
        TrainingOutcome::Trained(trained) => Ok(*trained),
    }
}

/// The configuration of the run in `dir`.
fn resumed_config(dir: &Path) -> anyhow::Result<OracleConfig> {
    #[derive(serde::Deserialize)]
    struct Head {
        config: OracleConfig,
    }
    let path = dir.join(format!("{}.json", pirl_neural::TRAIN_STATE_FILE));
    let text = std::fs::read_to_string(&path).map_err(|e| {
        InputError(format!(
            "{}: cannot read it ({e}): --resume needs the directory of a checkpointed run",
            path.display()
        ))
    })?;
    let head: Head =
        serde_json::from_str(&text).map_err(|e| InputError(format!("{}: {e}", path.display())))?;
    Ok(head.config)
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

fn write_record(
    dir: &Path,
    config: &OracleConfig,
    seed: u64,
    seconds: f64,
    trained: &TrainedOracle,
) -> anyhow::Result<()> {
    let mut csv = String::from("step,episodes,train_return,eval_return\n");
    for p in &trained.curve {
        csv.push_str(&format!(
            "{},{},{},{}\n",
            p.step, p.episodes, p.train_return, p.eval_return
        ));
    }
    let csv_path = dir.join("curve.csv");
    pirl_core::write_atomically(&csv_path, csv.as_bytes())
        .with_context(|| format!("writing {}", csv_path.display()))?;
    let points = |f: fn(&pirl_neural::CurvePoint) -> f64| {
        trained.curve.iter().map(|p| (p.step as f64, f(p))).collect()
    };
    let title = format!("{} {} seed {seed}", config.env, config.algo.name());
    LineChart {
        title: &title,
        x_label: "environment steps",
        y_label: "return",
        series: vec![
            Series {
                label: "training (last 10)",
                color: [150, 150, 150],
                points: points(|p| p.train_return),
            },
            Series {
                label: "greedy evaluation",
                color: [31, 119, 180],
                points: points(|p| p.eval_return),
            },
        ],
    }
    .write_png(&dir.join("curve.png"))?;
    let e = &trained.evaluation;
    let report = EvalReport {
        env: &config.env,
        algo: config.algo.name(),
        seed,
        steps: trained.steps,
        seconds,
        episodes: trained.returns.len(),
        mean: e.mean,
        std: e.std,
        min: e.min,
        max: e.max,
        returns: &trained.returns,
    };
    let eval_path = dir.join("eval.json");
    pirl_core::write_atomically(&eval_path, &serde_json::to_vec_pretty(&report)?)
        .with_context(|| format!("writing {}", eval_path.display()))
}
