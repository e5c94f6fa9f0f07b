//! `pirl eval`: a program's return over seeded episodes of an environment.

use crate::show::read_source;
use crate::InputError;
use pirl_core::{rollout, ReturnStats};
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{parse_program, BindError, EvalError, ProgramPolicy};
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
    #[arg(long, default_value_t = 100)]
    episodes: usize,
    /// The run's seed: episode i is seeded from it and i.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Truncate episodes after this many steps instead of the environment's own limit.
    #[arg(long)]
    max_steps: Option<usize>,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
}

/// What `--json` prints.
#[derive(Serialize)]
struct Report<'a> {
    env: &'a str,
    episodes: usize,
    mean: f64,
    std: f64,
    min: f64,
    max: f64,
    returns: Vec<f64>,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let (name, text) = read_source(&args.policy)?;
    let program = parse_program(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
    let id = match (&args.env, &program.header.env) {
        (Some(id), _) | (None, Some(id)) => id.clone(),
        (None, None) => {
            return Err(InputError(format!(
                "{name}: say which environment with --env (the program has no `#! env=` header)"
            ))
            .into())
        }
    };
    if args.episodes == 0 {
        return Err(InputError("--episodes must be at least 1".into()).into());
    }
    let options = EnvOptions {
        max_steps: args.max_steps,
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
