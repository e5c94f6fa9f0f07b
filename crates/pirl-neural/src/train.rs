//! The training loop every algorithm shares, and what it shares around it: periodic greedy
//! evaluation that keeps the best model, the learning curve, progress reports, and
//! checkpoints from which a run resumes exactly where it was.
//!
//! An algorithm is an [`Agent`]: it chooses actions and learns from the replay buffer; the
//! loop steps the environment, folds n-step returns, fits the normaliser, evaluates and
//! checkpoints. Checkpoints are taken between episodes, so that the environment's state is
//! never needed: the next episode starts from its own seed either way.

use crate::checkpoint::{CheckpointError, Store};
use crate::normalize::Normalizer;
use crate::nstep::NStep;
use crate::policy::{Network, NeuralPolicy};
use crate::replay::{Replay, ReplayMeta};
use pirl_core::{episode_seed, rollout, Action, Env, EnvError, EnvFactory, ReturnStats, SplitMix64};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use std::sync::Arc;
use thiserror::Error;

/// Why training failed.
#[derive(Debug, Error)]
pub enum TrainError {
    /// The environment refused a step.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The algorithm does not fit the environment (e.g. DQN on continuous actions).
    #[error("{0}")]
    Unsuitable(String),
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
}

/// Where a run stands, for progress displays.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress {
    /// Environment steps taken.
    pub step: usize,
    /// Environment steps the run is budgeted.
    pub total: usize,
    /// Training episodes finished.
    pub episodes: usize,
    /// Mean return of the last (up to) ten training episodes.
    pub recent_return: Option<f64>,
    /// Mean return of the latest greedy evaluation.
    pub eval_return: Option<f64>,
}

/// One row of the learning curve.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Environment steps taken.
    pub step: usize,
    /// Training episodes finished.
    pub episodes: usize,
    /// Mean return of the last ten training episodes (NaN before the first ends).
    pub train_return: f64,
    /// Mean greedy return over the evaluation episodes.
    pub eval_return: f64,
}

/// How and how often a run evaluates its greedy policy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalConfig {
    /// Steps between evaluations.
    pub every: usize,
    /// Episodes per evaluation.
    pub episodes: usize,
    /// Stop early once an evaluation reaches this mean return.
    #[serde(default)]
    pub stop_at: Option<f64>,
    /// For races: evaluate on a race of this many laps from the grid, the race the oracle will
    /// be judged by, rather than on an episode as long as the training ones.
    #[serde(default)]
    pub laps: Option<usize>,
    /// The evaluation episodes' step limit, if not the training episodes'.
    #[serde(default)]
    pub max_steps: Option<usize>,
    /// Episodes of the final evaluation, if not as many as the caller asks: a race from the
    /// grid is the same race every time, so one says all that a hundred would.
    #[serde(default)]
    pub final_episodes: Option<usize>,
}

/// The part of an algorithm's hyperparameters the loop uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LoopConfig {
    pub total_steps: usize,
    pub learning_starts: usize,
    pub buffer: usize,
    pub n_step: usize,
    pub gamma: f32,
    pub normalize: bool,
    /// Rewards are multiplied by this before they are learned from (returns are reported
    /// unscaled).
    pub reward_scale: f64,
}

/// A trained model: a network kind the evaluator can roll out and checkpoints can hold.
pub trait Model: Clone {
    /// The model as a [`Network`].
    fn to_network(&self) -> Network;
    /// The model from a [`Network`] of its kind.
    fn from_network(network: Network) -> Option<Self>;
}

/// What an algorithm brings to the loop.
pub(crate) trait Agent {
    /// What the agent trains.
    type Model: Model;
    /// The loop's schedule.
    fn schedule(&self) -> LoopConfig;
    /// How many numbers an action takes in the replay buffer.
    fn action_width(&self) -> usize;
    /// The action to take at `step` after observing `raw`, exploring as the algorithm does;
    /// writes the action's replay form into `stored`.
    fn act(&mut self, raw: &[f64], step: usize, rng: &mut SplitMix64, stored: &mut [f32]) -> Action;
    /// An episode ended.
    fn end_episode(&mut self);
    /// Installs the observation normaliser fitted on the first experience.
    fn set_normalizer(&mut self, normalizer: Normalizer);
    /// Learns at `step` from `replay`.
    fn learn(&mut self, step: usize, replay: &Replay, rng: &mut SplitMix64);
    /// The model as it is now.
    fn model(&self) -> Self::Model;
    /// Puts the agent's state into `store`; returns what the manifest must hold of it.
    fn save(&self, store: &mut Store) -> serde_json::Value;
    /// Restores what [`Agent::save`] saved.
    fn restore(&mut self, meta: serde_json::Value, store: &mut Store) -> Result<(), CheckpointError>;
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Finish {
    /// The budget was spent or the evaluation target reached.
    Done,
    /// Stopped on request after checkpointing, at this step.
    Interrupted {
        /// The step the run stopped at (the next one to take when resumed).
        step: usize,
    },
}

/// The loop's own state in a checkpoint manifest.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LoopMeta {
    step: usize,
    episode: u64,
    rng: u64,
    replay: ReplayMeta,
    agent: serde_json::Value,
    evaluator: EvaluatorMeta,
}

/// A whole run's state: the loop's manifest part and the tensors.
pub struct Snapshot {
    /// What the manifest holds.
    pub meta: LoopMeta,
    /// Every tensor.
    pub store: Store,
}

/// What a run reports to and asks of its caller.
pub struct Control<'a> {
    /// Called after every step; returning false asks the run to stop (it checkpoints at the end
    /// of the current episode, then returns [`Finish::Interrupted`]).
    pub progress: &'a mut dyn FnMut(&Progress) -> bool,
    /// Steps between checkpoints (taken at the first episode end after each interval).
    pub checkpoint_every: usize,
    /// Called with each checkpoint.
    pub checkpoint: &'a mut dyn FnMut(&Snapshot) -> Result<(), CheckpointError>,
}

/// Runs `agent` on `spec` from `seed`, or from `resume`, until its budget is spent, the
/// evaluation target is reached, or `control` asks it to stop.
pub(crate) fn run<A: Agent>(
    spec: &dyn EnvFactory,
    agent: &mut A,
    seed: u64,
    evaluator: &mut Evaluator<A::Model>,
    control: &mut Control,
    resume: Option<Snapshot>,
) -> Result<Finish, TrainError> {
    let schedule = agent.schedule();
    let mut env = spec.make();
    let obs_dim = env.observation_space().dim();
    let (mut step, mut episode, mut rng, mut replay) = match resume {
        None => (
            0,
            0,
            SplitMix64::new(seed),
            Replay::new(schedule.buffer, obs_dim, agent.action_width()),
        ),
        Some(Snapshot { meta, mut store }) => {
            let replay = Replay::restore(&meta.replay, &mut store)?;
            agent.restore(meta.agent, &mut store)?;
            evaluator.restore(meta.evaluator, &mut store)?;
            (meta.step, meta.episode, SplitMix64::new(meta.rng), replay)
        }
    };
    let mut nstep = NStep::new(schedule.n_step, schedule.gamma);
    let mut raw = vec![0.0; obs_dim];
    let mut obs = vec![0.0f32; obs_dim];
    let mut next = vec![0.0f32; obs_dim];
    let mut stored = vec![0.0f32; agent.action_width()];
    let mut episode_return = 0.0;
    let mut last_checkpoint = step;
    let mut stopping = false;
    env.reset(Some(episode_seed(seed, episode)), &mut raw);
    to_f32(&raw, &mut obs);
    while step < schedule.total_steps {
        let action = agent.act(&raw, step, &mut rng, &mut stored);
        let outcome = env.step(&action, &mut raw)?;
        to_f32(&raw, &mut next);
        episode_return += outcome.reward;
        let learned = pirl_core::Step {
            reward: outcome.reward * schedule.reward_scale,
            ..outcome
        };
        nstep.push(&mut replay, &obs, &stored, &next, learned);
        step += 1;
        if step == schedule.learning_starts && schedule.normalize {
            agent.set_normalizer(Normalizer::fit(replay.observations(), obs_dim));
        }
        if step > schedule.learning_starts {
            agent.learn(step, &replay, &mut rng);
        }
        let reached =
            evaluator.is_due(step, schedule.total_steps) && evaluator.evaluate(step, &agent.model());
        stopping |= !(control.progress)(&evaluator.progress(step, schedule.total_steps));
        if reached {
            return Ok(Finish::Done);
        }
        if outcome.done() {
            evaluator.record_episode(episode_return);
            agent.end_episode();
            episode += 1;
            episode_return = 0.0;
            let due = step - last_checkpoint >= control.checkpoint_every.max(1);
            if (due || stopping) && step < schedule.total_steps {
                let mut store = Store::default();
                let meta = LoopMeta {
                    step,
                    episode,
                    rng: rng.state(),
                    replay: replay.save(&mut store),
                    agent: agent.save(&mut store),
                    evaluator: evaluator.save(&mut store),
                };
                (control.checkpoint)(&Snapshot { meta, store })?;
                last_checkpoint = step;
                if stopping {
                    return Ok(Finish::Interrupted { step });
                }
            }
            env.reset(Some(episode_seed(seed, episode)), &mut raw);
            to_f32(&raw, &mut next);
        }
        obs.copy_from_slice(&next);
    }
    Ok(Finish::Done)
}

pub(crate) fn to_f32(raw: &[f64], out: &mut [f32]) {
    out.iter_mut().zip(raw).for_each(|(o, r)| *o = *r as f32);
}

/// Evaluates a run's model now and then, keeps the best one, and records the curve.
pub struct Evaluator<M> {
    spec: Arc<dyn EnvFactory + Send>,
    config: EvalConfig,
    seed: u64,
    recent: VecDeque<f64>,
    episodes: usize,
    best: Option<(f64, M)>,
    last_eval: Option<f64>,
    /// The learning curve so far.
    pub curve: Vec<CurvePoint>,
}

/// An evaluator's state in a checkpoint manifest (the best model's parameters go in the
/// tensor file).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvaluatorMeta {
    recent: Vec<f64>,
    episodes: usize,
    best: Option<(f64, crate::checkpoint::NetworkMeta)>,
    last_eval: Option<f64>,
    curve: Vec<CurvePoint>,
}

impl<M: Model> Evaluator<M> {
    /// Evaluations of `spec` per `config`, on episodes seeded from `seed` (the same episodes at
    /// every evaluation, so that they compare like with like).
    pub fn new(spec: impl EnvFactory + Send + 'static, config: EvalConfig, seed: u64) -> Self {
        Self {
            spec: Arc::new(spec),
            config,
            seed,
            recent: VecDeque::new(),
            episodes: 0,
            best: None,
            last_eval: None,
            curve: Vec::new(),
        }
    }

    fn record_episode(&mut self, ret: f64) {
        self.episodes += 1;
        self.recent.push_back(ret);
        if self.recent.len() > 10 {
            self.recent.pop_front();
        }
    }

    /// Whether an evaluation falls on `step`.
    fn is_due(&self, step: usize, total: usize) -> bool {
        step.is_multiple_of(self.config.every.max(1)) || step == total
    }

    /// Evaluates `model` at `step`; says whether the target is reached.
    fn evaluate(&mut self, step: usize, model: &M) -> bool {
        let policy = NeuralPolicy::new(model.to_network());
        let episodes = rollout(
            || self.spec.make(),
            &policy,
            self.config.episodes.max(1),
            self.seed,
        )
        .expect("a network acts within its environment's space");
        let mean = ReturnStats::of(&episodes).map_or(f64::NEG_INFINITY, |s| s.mean);
        self.last_eval = Some(mean);
        if self.best.as_ref().is_none_or(|(best, _)| mean > *best) {
            self.best = Some((mean, model.clone()));
        }
        self.curve.push(CurvePoint {
            step,
            episodes: self.episodes,
            train_return: self.recent_mean().unwrap_or(f64::NAN),
            eval_return: mean,
        });
        self.config.stop_at.is_some_and(|target| mean >= target)
    }

    fn progress(&self, step: usize, total: usize) -> Progress {
        Progress {
            step,
            total,
            episodes: self.episodes,
            recent_return: self.recent_mean(),
            eval_return: self.last_eval,
        }
    }

    fn recent_mean(&self) -> Option<f64> {
        (!self.recent.is_empty()).then(|| self.recent.iter().sum::<f64>() / self.recent.len() as f64)
    }

    /// The best model evaluated, or `model` if none was.
    pub fn best_or(&self, model: M) -> M {
        self.best.as_ref().map_or(model, |(_, best)| best.clone())
    }

    fn save(&self, store: &mut Store) -> EvaluatorMeta {
        EvaluatorMeta {
            recent: self.recent.iter().copied().collect(),
            episodes: self.episodes,
            best: self
                .best
                .as_ref()
                .map(|(score, model)| (*score, model.to_network().save(store, "best"))),
            last_eval: self.last_eval,
            curve: self.curve.clone(),
        }
    }

    fn restore(&mut self, meta: EvaluatorMeta, store: &mut Store) -> Result<(), CheckpointError> {
        self.recent = meta.recent.into();
        self.episodes = meta.episodes;
        self.last_eval = meta.last_eval;
        self.curve = meta.curve;
        self.best = match meta.best {
            None => None,
            Some((score, network)) => {
                let network = Network::load(&network, store, "best")?;
                let model = M::from_network(network).ok_or_else(|| CheckpointError::Tensors {
                    path: "best".into(),
                    message: "the best model is of another kind than this algorithm trains".into(),
                })?;
                Some((score, model))
            }
        };
        Ok(())
    }
}
