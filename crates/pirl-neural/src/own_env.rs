//! Training on any environments, in memory: no configuration file and no run directory, for
//! a caller that brings its own environments (an [`EnvFactory`]) and keeps the network itself.
//! Lift-and-project's lift trains this way, on a program's residual.
//!
//! The loop is the one oracles train with ([`crate::train`]); only the checkpoints are left
//! out, so a run stopped by its progress report ends with the model it has at the end of the
//! episode under way.

use crate::dqn::{DqnAgent, DqnConfig, QNetwork};
use crate::td3::{ActorCriticConfig, Td3Agent};
use crate::train::{run, Agent, Control, CurvePoint, EvalConfig, Evaluator, Finish, Progress, TrainError};
use crate::{Actor, Snapshot};
use pirl_core::{ActionSpace, EnvFactory, SplitMix64};

/// Evaluation episodes are drawn apart from training ones, as an oracle's are.
const EVAL_SALT: u64 = 0x0e7a_1ba5_e5ee_d100;
/// Network initialisation draws from its own stream.
const INIT_SALT: u64 = 0x1417_0000_0000_0101;

/// What an in-memory run gives back.
#[derive(Clone, Debug)]
pub struct Trained<M> {
    /// The best model of the periodic evaluations, or the model at the end if none was made
    /// (a run of no steps returns the model it started with).
    pub model: M,
    /// The learning curve.
    pub curve: Vec<CurvePoint>,
    /// Whether the budget was spent or the run was stopped.
    pub finish: Finish,
}

/// Trains a TD3 or DDPG actor (as `config` says) on `env` from `seed`, evaluating it on
/// `evaluation` as `eval` says; `progress` sees every step and stops the run by returning false.
pub fn train_actor(
    env: &dyn EnvFactory,
    evaluation: impl EnvFactory + Send + 'static,
    config: ActorCriticConfig,
    eval: EvalConfig,
    seed: u64,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Trained<Actor>, TrainError> {
    let probe = env.make();
    let ActionSpace::Continuous(bounds) = probe.action_space() else {
        return Err(TrainError::Unsuitable(format!(
            "TD3 and DDPG need continuous actions, and {} has discrete ones",
            env.id()
        )));
    };
    let agent = Td3Agent::new(
        config,
        probe.observation_space().dim(),
        bounds.low().to_vec(),
        bounds.high().to_vec(),
        &mut SplitMix64::new(seed ^ INIT_SALT),
    );
    train_in_memory(env, evaluation, agent, eval, seed, progress)
}

/// Trains a dueling double DQN on `env` from `seed`, from `start`'s weights and normaliser if
/// given (from random weights otherwise), evaluating it on `evaluation` as `eval` says;
/// `progress` sees every step and stops the run by returning false.
pub fn train_q(
    env: &dyn EnvFactory,
    evaluation: impl EnvFactory + Send + 'static,
    config: DqnConfig,
    start: Option<&QNetwork>,
    eval: EvalConfig,
    seed: u64,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Trained<QNetwork>, TrainError> {
    let probe = env.make();
    let ActionSpace::Discrete { names } = probe.action_space() else {
        return Err(TrainError::Unsuitable(format!(
            "DQN needs discrete actions, and {} has continuous ones",
            env.id()
        )));
    };
    let obs_dim = probe.observation_space().dim();
    let fresh = DqnAgent::new(
        config,
        obs_dim,
        names.len(),
        &mut SplitMix64::new(seed ^ INIT_SALT),
    );
    let agent = match start {
        None => fresh,
        Some(q) if q.net.inputs() == obs_dim && q.actions() == names.len() => fresh.starting_from(q),
        Some(q) => {
            return Err(TrainError::Unsuitable(format!(
                "the Q-network reads {} values and has {} actions; {} has {obs_dim} and {}",
                q.net.inputs(),
                q.actions(),
                env.id(),
                names.len()
            )))
        }
    };
    train_in_memory(env, evaluation, agent, eval, seed, progress)
}

fn train_in_memory<A: Agent>(
    env: &dyn EnvFactory,
    evaluation: impl EnvFactory + Send + 'static,
    mut agent: A,
    eval: EvalConfig,
    seed: u64,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Trained<A::Model>, TrainError> {
    let mut evaluator = Evaluator::new(evaluation, eval, seed ^ EVAL_SALT);
    let mut no_checkpoints = |_: &Snapshot| Ok(());
    let mut control = Control {
        progress,
        checkpoint_every: usize::MAX,
        checkpoint: &mut no_checkpoints,
    };
    let finish = run(env, &mut agent, seed, &mut evaluator, &mut control, None)?;
    Ok(Trained {
        model: evaluator.best_or(agent.model()),
        curve: evaluator.curve,
        finish,
    })
}
