//! Training an oracle from a configuration: choosing the agent, checkpointing to a directory,
//! resuming, the final evaluation, and loading a trained oracle back.
//!
//! A run directory holds `train-state.{json,safetensors}` (everything needed to resume,
//! rewritten at each checkpoint) and, once training is done, `oracle.{json,safetensors}` (the
//! network and what it was trained on).

use crate::checkpoint::{CheckpointError, NetworkMeta, Store};
use crate::config::{Algo, OracleConfig};
use crate::dqn::DqnAgent;
use crate::policy::{Network, NeuralPolicy};
use crate::td3::Td3Agent;
use crate::train::{
    run, Agent, Control, CurvePoint, Evaluator, Finish, LoopMeta, Model, Progress, Snapshot, TrainError,
};
use pirl_core::{rollout, ActionSpace, Env, EnvFactory, ReturnStats, SplitMix64};
use pirl_envs::{EnvOptions, EnvSpec};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Seeds of evaluation episodes are drawn apart from training ones.
const EVAL_SALT: u64 = 0x0e7a_1ba5_e5ee_d000;
/// The final evaluation uses other episodes again than the periodic ones.
const FINAL_SALT: u64 = 0xf1a1_0000_5eed_0001;
/// Network initialisation draws from its own stream.
const INIT_SALT: u64 = 0x1417_0000_0000_0001;
/// The checkpoint format version this build writes and reads.
const FORMAT_VERSION: u32 = 1;

/// The stem of a trained oracle's files.
pub const ORACLE_FILE: &str = "oracle";
/// The stem of the resumable training state's files.
pub const TRAIN_STATE_FILE: &str = "train-state";

/// What `oracle.json` says.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OracleManifest {
    /// Always `pirl-oracle`.
    pub format: String,
    /// The format version.
    pub version: u32,
    /// The pirl version that wrote it.
    pub pirl: String,
    /// The training configuration (environment, algorithm, hyperparameters).
    pub config: OracleConfig,
    /// The run's seed.
    pub seed: u64,
    /// Environment steps trained.
    pub step: usize,
    /// The network.
    pub network: NetworkMeta,
}

/// What `train-state.json` says.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrainStateManifest {
    format: String,
    version: u32,
    pirl: String,
    config: OracleConfig,
    seed: u64,
    state: LoopMeta,
}

/// How a run went.
#[derive(Clone, Debug)]
pub enum TrainingOutcome {
    /// Training finished: the oracle is written and evaluated.
    Trained(Box<TrainedOracle>),
    /// Training stopped on request; `train-state` holds the run at `step`.
    Interrupted {
        /// Where the run stopped.
        step: usize,
    },
}

/// A trained oracle with its record.
#[derive(Clone, Debug)]
pub struct TrainedOracle {
    /// The network (the best of the periodic evaluations).
    pub network: Network,
    /// The learning curve.
    pub curve: Vec<CurvePoint>,
    /// Environment steps taken.
    pub steps: usize,
    /// The final greedy evaluation.
    pub evaluation: ReturnStats,
    /// Its episode returns.
    pub returns: Vec<f64>,
}

/// How a run is driven.
pub struct RunOptions<'a> {
    /// Where checkpoints and the oracle go.
    pub dir: &'a Path,
    /// Steps between checkpoints.
    pub checkpoint_every: usize,
    /// Episodes of the final evaluation, unless the configuration's `[eval]` sets them.
    pub final_episodes: usize,
    /// Progress reports; returning false stops the run at the end of the episode.
    pub progress: &'a mut dyn FnMut(&Progress) -> bool,
}

/// The environment a configuration's oracle acts in.
pub fn env_spec(config: &OracleConfig) -> Result<EnvSpec, TrainError> {
    spec_of(config, false, config.max_steps, None)
}

/// The environment it trains on: the same, with random starts if the configuration asks.
fn training_spec(config: &OracleConfig) -> Result<EnvSpec, TrainError> {
    let random_start = config.random_start.unwrap_or(false);
    spec_of(config, random_start, config.max_steps, None)
}

/// The environment it is evaluated on: the same, with the evaluation's laps and step limit if
/// the configuration sets them.
fn eval_spec(config: &OracleConfig) -> Result<EnvSpec, TrainError> {
    let max_steps = config.eval.max_steps.or(config.max_steps);
    spec_of(config, false, max_steps, config.eval.laps)
}

fn spec_of(
    config: &OracleConfig,
    random_start: bool,
    max_steps: Option<usize>,
    laps: Option<usize>,
) -> Result<EnvSpec, TrainError> {
    EnvSpec::new(
        &config.env,
        &EnvOptions {
            max_steps,
            track: config.track.clone(),
            brake: config.brake,
            random_start: random_start.then_some(true),
            laps,
            grip: None,
        },
    )
    .map_err(|e| TrainError::Unsuitable(e.to_string()))
}

/// Trains per `config` from `seed`, checkpointing into `options.dir`.
pub fn train_oracle(
    config: &OracleConfig,
    seed: u64,
    options: RunOptions,
) -> Result<TrainingOutcome, TrainError> {
    train_from(config, seed, options, None)
}

/// Resumes the run whose state is in `options.dir`, with its own configuration and seed (its
/// step budget replaced by `total_steps` if given).
pub fn resume_oracle(options: RunOptions, total_steps: Option<usize>) -> Result<TrainingOutcome, TrainError> {
    let (manifest, store): (TrainStateManifest, Store) = Store::read(options.dir, TRAIN_STATE_FILE)?;
    check_format(
        &manifest.format,
        manifest.version,
        "pirl-train-state",
        options.dir,
    )?;
    let mut config = manifest.config;
    if let Some(steps) = total_steps {
        config.set_total_steps(steps);
    }
    let snapshot = Snapshot {
        meta: manifest.state,
        store,
    };
    train_from(&config, manifest.seed, options, Some(snapshot))
}

fn check_format(format: &str, version: u32, expected: &str, dir: &Path) -> Result<(), CheckpointError> {
    if format != expected || version != FORMAT_VERSION {
        return Err(CheckpointError::Manifest {
            path: dir.to_path_buf(),
            message: format!(
                "expected {expected} version {FORMAT_VERSION}, found {format} version {version}"
            ),
        });
    }
    Ok(())
}

fn train_from(
    config: &OracleConfig,
    seed: u64,
    options: RunOptions,
    resume: Option<Snapshot>,
) -> Result<TrainingOutcome, TrainError> {
    let spec = env_spec(config)?;
    let probe = spec.make();
    let obs_dim = probe.observation_space().dim();
    let mut init = SplitMix64::new(seed ^ INIT_SALT);
    match (config.algo, probe.action_space().clone()) {
        (Algo::Dqn, ActionSpace::Discrete { names }) => {
            let dqn = config
                .dqn
                .clone()
                .ok_or_else(|| TrainError::Unsuitable("no [dqn] section".into()))?;
            let agent = DqnAgent::new(dqn, obs_dim, names.len(), &mut init);
            run_training(config, seed, agent, options, resume)
        }
        (Algo::Ddpg | Algo::Td3, ActionSpace::Continuous(bounds)) => {
            let ac = config
                .actor_critic()
                .cloned()
                .ok_or_else(|| TrainError::Unsuitable(format!("no [{}] section", config.algo.name())))?;
            let agent = Td3Agent::new(
                ac,
                obs_dim,
                bounds.low().to_vec(),
                bounds.high().to_vec(),
                &mut init,
            );
            run_training(config, seed, agent, options, resume)
        }
        (algo, _) => Err(TrainError::Unsuitable(format!(
            "{} cannot train on {}: DQN needs discrete actions, DDPG and TD3 continuous ones",
            algo.name(),
            spec.id()
        ))),
    }
}

fn run_training<A: Agent>(
    config: &OracleConfig,
    seed: u64,
    mut agent: A,
    options: RunOptions,
    resume: Option<Snapshot>,
) -> Result<TrainingOutcome, TrainError> {
    let dir = options.dir;
    std::fs::create_dir_all(dir).map_err(|source| CheckpointError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let evaluation = eval_spec(config)?;
    let mut evaluator = Evaluator::new(evaluation.clone(), config.eval.clone(), seed ^ EVAL_SALT);
    let mut checkpoint = |snapshot: &Snapshot| {
        let manifest = TrainStateManifest {
            format: "pirl-train-state".into(),
            version: FORMAT_VERSION,
            pirl: env!("CARGO_PKG_VERSION").into(),
            config: config.clone(),
            seed,
            state: snapshot.meta.clone(),
        };
        snapshot.store.write(dir, TRAIN_STATE_FILE, &manifest)
    };
    let mut control = Control {
        progress: options.progress,
        checkpoint_every: options.checkpoint_every,
        checkpoint: &mut checkpoint,
    };
    let finish = run(
        &training_spec(config)?,
        &mut agent,
        seed,
        &mut evaluator,
        &mut control,
        resume,
    )?;
    if let Finish::Interrupted { step } = finish {
        return Ok(TrainingOutcome::Interrupted { step });
    }
    let steps = evaluator.curve.last().map_or(0, |p| p.step);
    let network = evaluator.best_or(agent.model()).to_network();
    save_oracle(dir, config, seed, steps, &network)?;
    let policy = NeuralPolicy::new(network.clone());
    let episodes = rollout(
        || evaluation.make(),
        &policy,
        config
            .eval
            .final_episodes
            .unwrap_or(options.final_episodes)
            .max(1),
        seed ^ FINAL_SALT,
    )?;
    Ok(TrainingOutcome::Trained(Box::new(TrainedOracle {
        network,
        curve: evaluator.curve,
        steps,
        evaluation: ReturnStats::of(&episodes).expect("at least one episode"),
        returns: episodes.iter().map(|e| e.total_reward).collect(),
    })))
}

/// Writes `dir/oracle.{json,safetensors}`.
pub fn save_oracle(
    dir: &Path,
    config: &OracleConfig,
    seed: u64,
    step: usize,
    network: &Network,
) -> Result<(), CheckpointError> {
    let mut store = Store::default();
    let manifest = OracleManifest {
        format: "pirl-oracle".into(),
        version: FORMAT_VERSION,
        pirl: env!("CARGO_PKG_VERSION").into(),
        config: config.clone(),
        seed,
        step,
        network: network.save(&mut store, "params"),
    };
    store.write(dir, ORACLE_FILE, &manifest)
}

/// Reads the oracle in `dir`, checking its format and that its network fits its environment.
pub fn load_oracle(dir: &Path) -> Result<(OracleManifest, Network), TrainError> {
    let (manifest, mut store): (OracleManifest, Store) = Store::read(dir, ORACLE_FILE)?;
    check_format(&manifest.format, manifest.version, "pirl-oracle", dir)?;
    let network = Network::load(&manifest.network, &mut store, "params")?;
    let spec = env_spec(&manifest.config)?;
    let env = spec.make();
    let (inputs, outputs) = (network.inputs(), network.outputs());
    if !network.fits(env.observation_space().dim(), env.action_space()) {
        return Err(CheckpointError::Manifest {
            path: dir.join(format!("{ORACLE_FILE}.json")),
            message: format!(
                "its network ({inputs} inputs, {outputs} outputs) does not fit {}",
                spec.id()
            ),
        }
        .into());
    }
    Ok((manifest, network))
}

/// The configuration of the run checkpointed in `dir`, read from its `train-state.json` alone
/// (not its tensors): what a resumed run will train, for a caller to check before resuming.
pub fn checkpointed_config(dir: &Path) -> Result<OracleConfig, CheckpointError> {
    #[derive(Deserialize)]
    struct Head {
        config: OracleConfig,
    }
    let path = dir.join(format!("{TRAIN_STATE_FILE}.json"));
    let text = std::fs::read_to_string(&path).map_err(|source| CheckpointError::Io {
        path: path.clone(),
        source,
    })?;
    let head: Head = serde_json::from_str(&text).map_err(|e| CheckpointError::Manifest {
        path,
        message: e.to_string(),
    })?;
    Ok(head.config)
}
