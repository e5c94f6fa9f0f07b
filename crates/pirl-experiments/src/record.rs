//! The records of single runs, as `pirl train-oracle` and `pirl search` write them and every
//! table's stages reuse: an oracle's folder (the network, its checkpoints, the learning curve,
//! the final evaluation) and a search's folder (the log, written as it happens, the program
//! and its charts).

use crate::error::{ExperimentError, Result};
use crate::pipeline::Observer;
use crate::plot::{LineChart, Series};
use pirl_lang::Style;
use pirl_ndps::{Found, Iteration, Runner, SearchError, StopReason};
use pirl_neural::{OracleConfig, RunOptions, TrainError, TrainedOracle, TrainingOutcome};
use serde::Serialize;
use std::io::Write as _;
use std::ops::ControlFlow;
use std::path::Path;
use std::time::Instant;

/// How a training run ended: trained, or stopped (a stop request) at a step, with its
/// checkpoint in the folder to resume from.
pub enum Trained {
    /// The oracle, trained and recorded.
    Done(Box<TrainedOracle>),
    /// Stopped at this step, after a checkpoint.
    Interrupted {
        /// The step it stopped at.
        step: usize,
    },
}

/// Runs `start` (a fresh training run, or a resumed one) into `dir` with checkpoints every
/// `checkpoint_every` steps, progress to `observer` and a stop request as a stop after a
/// checkpoint; then writes its record (`curve.csv`, `curve.png`, `eval.json`). `seed` and
/// `config` are the run's, for the record.
pub fn train_into(
    config: &OracleConfig,
    seed: u64,
    dir: &Path,
    checkpoint_every: usize,
    observer: &mut dyn Observer,
    start: impl FnOnce(RunOptions) -> Result<TrainingOutcome, TrainError>,
) -> Result<Trained> {
    let started = Instant::now();
    let mut progress = |p: &pirl_neural::Progress| {
        observer.training(&config.env, p);
        !pirl_core::stop::requested()
    };
    let options = RunOptions {
        dir,
        checkpoint_every,
        final_episodes: 100,
        progress: &mut progress,
    };
    let outcome = start(options);
    observer.training_ended();
    match outcome? {
        TrainingOutcome::Interrupted { step } => Ok(Trained::Interrupted { step }),
        TrainingOutcome::Trained(trained) => {
            write_training_record(dir, config, seed, started.elapsed().as_secs_f64(), &trained)?;
            Ok(Trained::Done(trained))
        }
    }
}

/// A fresh oracle trained per `config` and `seed` into `dir`, as a table's stage trains it;
/// a stop request is [`ExperimentError::Interrupted`].
pub fn train_fresh(
    config: &OracleConfig,
    seed: u64,
    dir: &Path,
    observer: &mut dyn Observer,
) -> Result<TrainedOracle> {
    match train_into(config, seed, dir, 10_000, observer, |options| {
        pirl_neural::train_oracle(config, seed, options)
    })? {
        Trained::Done(trained) => Ok(*trained),
        Trained::Interrupted { .. } => Err(ExperimentError::Interrupted),
    }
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

fn write_training_record(
    dir: &Path,
    config: &OracleConfig,
    seed: u64,
    seconds: f64,
    trained: &TrainedOracle,
) -> Result<()> {
    let mut csv = String::from("step,episodes,train_return,eval_return\n");
    for p in &trained.curve {
        csv.push_str(&format!(
            "{},{},{},{}\n",
            p.step, p.episodes, p.train_return, p.eval_return
        ));
    }
    write(&dir.join("curve.csv"), csv.as_bytes())?;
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
    write(&dir.join("eval.json"), &serde_json::to_vec_pretty(&report)?)
}

/// Writes `program` to `path`, creating its folder.
pub(crate) fn write_program(path: &Path, program: &pirl_lang::Program) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(ExperimentError::io(dir))?;
    }
    write(path, program.to_text(Style::Paper).as_bytes())
}

/// Writes `bytes` to `path` whole or not at all.
pub(crate) fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    pirl_core::write_atomically(path, bytes).map_err(ExperimentError::io(path))
}

/// Runs `runner` (with NDPS, or the Naive ablation) into `out`, as `pirl search` does: each
/// step to `observer` as `stage` and to `out/search.jsonl` as it happens, then the program
/// (`program.pirl`, `program.json`, and `program-rounded.pirl` with its constants rounded) and
/// its charts (`reward.png`, `distance.png`). A stop
/// request ends it within the step under way; the best program so far is written all the same
/// (and the answer says `StopReason::Interrupted`; before the search had a program, it is the
/// search's `SearchError::Stopped`).
pub fn search_into(
    stage: &str,
    out: &Path,
    runner: Runner<'_>,
    observer: &mut dyn Observer,
    run: impl FnOnce(Runner<'_>) -> Result<Found, SearchError>,
) -> Result<Found> {
    std::fs::create_dir_all(out).map_err(ExperimentError::io(out))?;
    let log_path = out.join("search.jsonl");
    let mut log = std::fs::File::create(&log_path).map_err(ExperimentError::io(&log_path))?;
    let mut failure = None;
    let seed = runner.config().seed;
    let runner = match observer.watcher(stage) {
        Some(watcher) => runner.with_watcher(watcher),
        None => runner,
    };
    let found = run(runner.with_hook(|step: &Iteration| {
        observer.iteration(stage, step);
        let line = serde_json::to_string(step).expect("plain data serialises");
        if let Err(e) = writeln!(log, "{line}").and_then(|()| log.flush()) {
            failure.get_or_insert(e);
        }
        ControlFlow::Continue(())
    }));
    if let Some(e) = failure {
        return Err(ExperimentError::io(&log_path)(e));
    }
    let found = found?;
    // The program and its charts land whole even when a Ctrl-C's grace runs out meanwhile.
    let _landing = pirl_core::stop::hold();
    let text = found.program.to_text(Style::Paper);
    write(&out.join("program.pirl"), text.as_bytes())?;
    let rounded = found.rounded.program.to_text(Style::Paper);
    write(&out.join("program-rounded.pirl"), rounded.as_bytes())?;
    write(
        &out.join("program.json"),
        &serde_json::to_vec_pretty(&found.program)?,
    )?;
    let per_iteration =
        |f: fn(&Iteration) -> f64| found.log.iter().map(|s| (s.iteration as f64, f(s))).collect();
    let env = found.program.header.env.as_deref().unwrap_or("the environment");
    for (file, label, f) in [
        (
            "reward.png",
            "mean reward",
            (|s: &Iteration| s.reward) as fn(&Iteration) -> f64,
        ),
        ("distance.png", "imitation distance", |s: &Iteration| s.distance),
    ] {
        let title = format!("NDPS on {env} ({label} seed {seed})");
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
    Ok(found)
}

/// The programs of a search that ran to its end; an interrupted one is
/// [`ExperimentError::Interrupted`], for a stage that must not be taken as finished.
pub fn finished_programs(found: Found) -> Result<crate::Programs> {
    match found.stop {
        StopReason::Interrupted => Err(ExperimentError::Interrupted),
        _ => Ok(crate::Programs {
            program: found.program,
            rounded: found.rounded.program,
        }),
    }
}
