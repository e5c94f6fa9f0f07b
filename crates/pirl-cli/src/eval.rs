//! `pirl eval`: a program's return over seeded episodes of an environment.

use crate::show::read_source;
use crate::verify::HistoryFile;
use crate::InputError;
use anyhow::Context;
use pirl_core::{rollout, EnvFactory, History, ReturnStats};
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{parse_program, BindError, EvalError, Program, ProgramPolicy, Scope};
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The environment id, e.g. CartPole-v0 (default: the program header's `env`).
    #[arg(long)]
    env: Option<String>,
    /// The program file, or `-` for standard input.
    #[arg(long)]
    policy: PathBuf,
    /// How many episodes to play.
    #[arg(long, default_value_t = 100, value_parser = crate::args::episodes)]
    episodes: usize,
    /// The run's seed: episode i is seeded from it and i.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Truncate episodes after this many steps instead of the environment's own limit.
    #[arg(long, value_parser = crate::args::count)]
    max_steps: Option<usize>,
    /// For Racing-v0: the track, by name or file (default g-track-1).
    #[arg(long)]
    track: Option<String>,
    /// Instead of playing episodes, print the program's outputs on this history (as
    /// `pirl verify --counterexamples` writes them): on its first `window` readings, and at
    /// the next step too when there is one more.
    #[arg(long, conflicts_with_all = ["episodes", "seed", "max_steps"])]
    history: Option<PathBuf>,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
}

/// What `--json` prints.
#[derive(Serialize)]
struct Report<'a> {
    env: &'a str,
    episodes: usize,
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    mean: f64,
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    std: f64,
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    min: f64,
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    max: f64,
    #[serde(serialize_with = "pirl_core::round_to::list::<4, _>")]
    returns: Vec<f64>,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let (name, text) = read_source(&args.policy)?;
    let program = parse_program(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
    if let Some(path) = &args.history {
        return on_history(&program, path, args.json);
    }
    let id = match (&args.env, &program.header.env) {
        (Some(id), _) | (None, Some(id)) => id.clone(),
        (None, None) => {
            return Err(InputError(format!(
                "{name}: say which environment with --env (the program has no `#! env=` header)"
            ))
            .into())
        }
    };
    let options = EnvOptions {
        max_steps: args.max_steps,
        track: args.track.clone(),
        ..EnvOptions::default()
    };
    let spec = EnvSpec::new(&id, &options).map_err(|e| InputError(e.to_string()))?;
    let probe = spec.make();
    let policy =
        ProgramPolicy::new(&program, probe.observation_space(), probe.action_space()).map_err(|e| {
            InputError(format!(
                "{name}: {}",
                explain(&e, probe.observation_space().names(), &id)
            ))
        })?;
    let episodes = rollout(|| spec.make(), &policy, args.episodes, args.seed)?;
    let stats = ReturnStats::of(&episodes).expect("at least one episode");
    let returns: Vec<f64> = episodes.iter().map(|e| e.total_reward).collect();
    if args.json {
        let report = Report {
            env: spec.id(),
            episodes: episodes.len(),
            mean: stats.mean,
            std: stats.std,
            min: stats.min,
            max: stats.max,
            returns,
        };
        outln!("{}", serde_json::to_string(&report)?);
    } else {
        outln!(
            "{}: {} episodes, mean return {:.2} ± {:.2} (min {:.2}, max {:.2})",
            spec.id(),
            episodes.len(),
            stats.mean,
            stats.std,
            stats.min,
            stats.max
        );
    }
    Ok(())
}

/// The outputs of `program` on the history in `path`, now and at the next step.
fn on_history(program: &Program, path: &PathBuf, json: bool) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let file: HistoryFile =
        serde_json::from_str(&text).map_err(|e| InputError(format!("{}: {e}", path.display())))?;
    let window = program.header.window.unwrap_or(pirl_core::DEFAULT_WINDOW);
    let length = file.readings.first().map_or(0, Vec::len);
    if file.sensors.len() != file.readings.len() || file.readings.iter().any(|r| r.len() != length) {
        return Err(InputError(format!(
            "{}: one row of readings per sensor, all of one length, is needed",
            path.display()
        ))
        .into());
    }
    if length < window {
        return Err(InputError(format!(
            "{}: {length} readings per sensor, but the program's window is {window}",
            path.display()
        ))
        .into());
    }
    let outputs_from = |start: usize| -> anyhow::Result<Vec<f64>> {
        let mut history = History::new(file.sensors.len(), window);
        let at = |i: usize| {
            file.readings
                .iter()
                .map(|row| row[start + i])
                .collect::<Vec<f64>>()
        };
        history.reset(&at(0));
        for i in 1..window {
            history.push(&at(i));
        }
        let scope = Scope {
            history: &history,
            sensor_names: &file.sensors,
            params: &[],
        };
        program
            .outputs
            .iter()
            .map(|o| {
                o.body
                    .eval(&scope)
                    .map_err(|e| InputError(format!("{}: {e}", path.display())).into())
            })
            .collect()
    };
    let now = outputs_from(0)?;
    let next = if length > window {
        Some(outputs_from(length - window)?)
    } else {
        None
    };
    let names: Vec<String> = program
        .outputs
        .iter()
        .map(|o| o.name.clone().unwrap_or_else(|| "out".into()))
        .collect();
    if json {
        let named = |values: &[f64]| -> std::collections::BTreeMap<String, f64> {
            names.iter().cloned().zip(values.iter().copied()).collect()
        };
        let report = serde_json::json!({
            "outputs": named(&now),
            "next_outputs": next.as_deref().map(named),
        });
        outln!("{report}");
    } else {
        let shown = |values: &[f64]| {
            names
                .iter()
                .zip(values)
                .map(|(n, v)| format!("{n} = {}", crate::verify::decimal(*v)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        outln!("now: {}", shown(&now));
        if let Some(next) = &next {
            outln!("at the next step: {}", shown(next));
        }
    }
    Ok(())
}

/// A binding error, with the environment's sensors where the program named a wrong one.
fn explain(error: &BindError, sensors: &[String], id: &str) -> String {
    match error {
        BindError::Reads(EvalError::UnknownSensor(_)) => {
            let listed: Vec<String> = sensors
                .iter()
                .enumerate()
                .map(|(i, n)| format!("h{i} = h_{n}"))
                .collect();
            format!("{error}; {id}'s sensors are {}", listed.join(", "))
        }
        _ => error.to_string(),
    }
}
