//! `pirl propel`: lift and project from a program or a trained oracle, writing its rounds.
//!
//! DIR receives `program.pirl` (the best program so far), `rounds.jsonl` (one JSON line per
//! round, the start's first), `propel.json` (the loop's environment and seed) and, for discrete
//! actions, the last round's Q-network (`q.json`, `q.safetensors`), all rewritten after every
//! round, and `rounds.png` (each round's score and the best so far) when the run ends;
//! `--resume` goes on from them.

use crate::show::read_source;
use crate::{experiment_error, InputError, Interrupted};
use pirl_core::EnvFactory;
use pirl_envs::{EnvOptions, EnvSpec, DEFAULT_TRACK};
use pirl_experiments::propel::{propel_config, propel_into};
use pirl_experiments::racing::race_spec;
use pirl_lang::{parse_program, Program, ProgramPolicy, Style};
use pirl_ndps::Runner;
use pirl_neural::{env_spec, load_oracle, Network, NeuralPolicy, QNetwork};
use pirl_propel::store::LoopIdentity;
use pirl_propel::{Propel, PropelStop};
use std::path::PathBuf;
use std::sync::Arc;

#[derive(clap::Args)]
pub struct Args {
    /// The environment id (default: the oracle's).
    #[arg(long)]
    env: Option<String>,
    /// For Racing-v0: the track (default: the oracle's, or the registry's).
    #[arg(long)]
    track: Option<String>,
    /// The program to start from (a `.pirl` file, or - for standard input).
    #[arg(long = "from", required_unless_present = "oracle")]
    from: Option<PathBuf>,
    /// A trained oracle (`pirl train-oracle --out`): without --from, the loop starts from the
    /// sketch's template that imitates it best; for discrete actions, its Q-network is the one
    /// the first lift goes on training.
    #[arg(long)]
    oracle: Option<PathBuf>,
    /// Rounds of lift and project.
    #[arg(long, default_value_t = 5, value_parser = crate::args::count)]
    rounds: usize,
    /// Environment steps each lift trains its residual for (0: none).
    #[arg(long, default_value_t = 10_000)]
    lift_steps: usize,
    /// How far a continuous residual may move each action output, as a fraction of half its
    /// range.
    #[arg(long, default_value_t = 0.3, value_parser = crate::args::fraction)]
    residual_bound: f64,
    /// For discrete actions: how much more the Q-network must value its greedy action than
    /// the program's to overrule it (0: wherever it prefers another).
    #[arg(long, default_value_t = 1.0, value_parser = crate::args::non_negative)]
    q_gap: f64,
    /// The seed of the lifts and the projections.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Projections on a budget that only checks the pipeline (a small sketch, 2 iterations).
    #[arg(long)]
    smoke: bool,
    /// Go on with the rounds DIR holds.
    #[arg(long)]
    resume: bool,
    /// Where the rounds go.
    #[arg(long)]
    out: PathBuf,
    /// Print the result as JSON: `{"env", "rounds": [...], "program", "score", "stop", "out"}`.
    #[arg(long)]
    json: bool,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let _out = crate::lock_out(&args.out)?;
    let oracle = match &args.oracle {
        Some(dir) => Some(load_oracle(dir).map_err(|e| InputError(e.to_string()))?),
        None => None,
    };
    let start_text = match &args.from {
        Some(path) => {
            let (name, text) = read_source(path)?;
            let program = parse_program(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
            Some((name, program))
        }
        None => None,
    };
    let spec = match (&oracle, &args.env) {
        (Some((manifest, _)), env) => {
            if env.as_ref().is_some_and(|env| *env != manifest.config.env) {
                return Err(InputError(format!(
                    "the oracle was trained on {}, not {}",
                    manifest.config.env,
                    env.as_deref().unwrap_or_default()
                ))
                .into());
            }
            if manifest.config.env == "Racing-v0" {
                let track = args.track.as_deref().or(manifest.config.track.as_deref());
                race_spec(
                    track.unwrap_or(DEFAULT_TRACK),
                    manifest.config.brake.unwrap_or(true),
                )
                .map_err(experiment_error)?
            } else {
                env_spec(&manifest.config)?
            }
        }
        (None, Some(env)) if env == "Racing-v0" => {
            // The brake is an action of the race if the program drives it, as the paper's
            // printed programs do not.
            let brake = match &start_text {
                Some((_, program)) => program
                    .outputs
                    .iter()
                    .any(|o| o.name.as_deref().is_some_and(|n| n.eq_ignore_ascii_case("brake"))),
                None => true,
            };
            race_spec(args.track.as_deref().unwrap_or(DEFAULT_TRACK), brake).map_err(experiment_error)?
        }
        (None, Some(env)) => {
            EnvSpec::new(env, &EnvOptions::default()).map_err(|e| InputError(e.to_string()))?
        }
        (None, None) => {
            return Err(InputError("--from needs --env: the environment to search in".into()).into())
        }
    };
    let mut config = propel_config(&spec, args.rounds, args.lift_steps, args.seed, args.smoke)
        .map_err(experiment_error)?;
    config.residual_bound = args.residual_bound;
    config.q_gap = args.q_gap as f32;
    let env: Arc<dyn EnvFactory + Send> = Arc::new(spec.clone());
    let q: Option<QNetwork> = match &oracle {
        Some((_, Network::Q(q))) => Some(q.clone()),
        _ => None,
    };
    let start: Program = match (start_text, &oracle) {
        (Some((name, program)), _) => {
            let probe = spec.make();
            ProgramPolicy::new(&program, probe.observation_space(), probe.action_space())
                .map_err(|e| InputError(format!("{name}: {e}")))?;
            program
        }
        (None, Some((_, network))) => {
            let runner = Runner::new(config.projection.clone()).with_iteration_limit(0);
            let found = runner
                .run(&spec, &mut NeuralPolicy::new(network.clone()))
                .map_err(|e| experiment_error(e.into()))?;
            found.program
        }
        (None, None) => unreachable!("clap requires --from or --oracle"),
    };
    // What shapes the rounds besides the environment and seed; not `--rounds`, which a resume
    // may raise to go on, nor `--lift-steps`, which each round logs.
    let identity = LoopIdentity::new(stage_name(&spec), args.seed).with_key(serde_json::json!({
        "start": start.to_text(Style::Paper),
        "residual_bound": args.residual_bound,
        "q_gap": args.q_gap,
        "smoke": args.smoke,
    }));
    let mut reporter = |state: &pirl_propel::PropelState| {
        if let Some(round) = state.rounds.last() {
            eprintln!("{}", round_line(round));
        }
        Ok(std::ops::ControlFlow::Continue(()))
    };
    let objective = config.projection.objective.clone();
    let propel = Propel::new(config).with_hook(&mut reporter);
    let done =
        propel_into(&args.out, &identity, propel, env, (start, q), args.resume).map_err(experiment_error)?;
    let state = &done.state;
    if done.stop == PropelStop::Interrupted {
        eprintln!(
            "stopped after round {}; {} holds the rounds, and --resume goes on",
            state.rounds.len().saturating_sub(1),
            args.out.display()
        );
        return Err(Interrupted.into());
    }
    if args.json {
        let report = serde_json::json!({
            "env": spec.id(),
            "rounds": state.rounds,
            "program": state.best.to_text(Style::Paper),
            "score": pirl_core::rounded(state.best_reward(), 4),
            "objective": objective.describe(state.best_reward()),
            "stop": "rounds",
            "out": args.out.display().to_string(),
        });
        outln!("{report}");
        return Ok(());
    }
    outln!(
        "{}: {} after {} rounds (the start: {})\n{}",
        spec.id(),
        objective.describe(state.best_reward()),
        state.rounds.len() - 1,
        objective.describe(state.rounds[0].reward),
        state.best.to_text(Style::Paper).trim_end()
    );
    Ok(())
}

/// A round as progress shows it: its score, the best so far, and the mixed policy's return.
pub fn round_line(round: &pirl_propel::Round) -> String {
    format!(
        "round {}: {:.4} (best {:.4}){}",
        round.round,
        round.reward,
        round.best_reward,
        round
            .lift_return
            .map_or(String::new(), |r| format!("; the mixed policy {r:.4}"))
    )
}

/// The loop's environment as its directory records it: the id, and a race's track.
fn stage_name(spec: &EnvSpec) -> String {
    match spec.make_race() {
        Some(race) => format!("{} on {}", spec.id(), race.inner().track().name),
        None => spec.id().to_string(),
    }
}
