//! Dueling double DQN (Mnih et al., 2015; van Hasselt et al., 2016; Wang et al., 2016), the
//! paper's oracle for classic control.
//!
//! The network maps a normalised observation to a state value V and one advantage A per
//! action; Q = V + A - mean(A). Targets are double-Q: the online network chooses the next
//! action, the target network values it. Transitions carry n-step returns; the loss is
//! Huber's. Exploration is ε-greedy, optionally temporally extended. The environment loop
//! itself is shared with the other algorithms ([`crate::train`]).

use crate::adam::{clip_grad_norm, Adam};
use crate::checkpoint::{agent_meta, CheckpointError, Store};
use crate::mlp::{Activations, Mlp, OutputActivation};
use crate::normalize::Normalizer;
use crate::policy::Network;
use crate::replay::{Batch, Replay};
use crate::train::{Agent, LoopConfig, Model};
use pirl_core::{Action, SplitMix64};
use serde::{Deserialize, Serialize};

/// The hyperparameters of a DQN run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DqnConfig {
    /// Environment steps to train for.
    pub total_steps: usize,
    /// Hidden layer widths.
    pub hidden: Vec<usize>,
    /// Adam's learning rate.
    pub lr: f32,
    /// Discount factor.
    pub gamma: f32,
    /// Minibatch size.
    pub batch: usize,
    /// Replay capacity.
    pub buffer: usize,
    /// Random steps before learning starts (the normaliser is fitted on them).
    pub learning_starts: usize,
    /// Environment steps between updates.
    pub train_every: usize,
    /// Gradient steps per update.
    pub gradient_steps: usize,
    /// Steps between updates of the target network.
    pub target_update: usize,
    /// How far each target update moves the target network toward the online one: 1 copies it
    /// (the classic hard update), smaller values average (Polyak).
    #[serde(default = "one_f32")]
    pub target_tau: f32,
    /// Exploration rate at the start.
    pub epsilon_start: f32,
    /// Exploration rate at the end of the schedule.
    pub epsilon_end: f32,
    /// Fraction of `total_steps` over which epsilon falls linearly.
    pub epsilon_fraction: f32,
    /// Temporally extended ε-greedy (Dabney et al., 2021): an exploratory action is held for a
    /// duration drawn uniformly from 1 to this many steps (1: plain ε-greedy). Tasks where
    /// progress needs momentum, like MountainCar, are explored far better this way.
    #[serde(default = "one")]
    pub explore_hold: usize,
    /// Steps folded into each transition's return.
    pub n_step: usize,
    /// Gradient norm clip.
    pub max_grad_norm: f32,
    /// Huber loss threshold.
    pub huber_delta: f32,
    /// Whether to normalise observations (fitted on the first `learning_starts` steps).
    pub normalize: bool,
}

fn one() -> usize {
    1
}

fn one_f32() -> f32 {
    1.0
}

/// A trained dueling Q-network and what it needs to act.
#[derive(Clone, Debug, PartialEq)]
pub struct QNetwork {
    /// Outputs V then one advantage per action.
    pub net: Mlp,
    /// Applied to raw observations first.
    pub normalizer: Normalizer,
}

impl QNetwork {
    /// The number of actions.
    pub fn actions(&self) -> usize {
        self.net.outputs() - 1
    }

    /// Q-values of a batch of normalised observations, `batch × actions`, into `q`.
    pub fn q_values(&self, input: &[f32], batch: usize, acts: &mut Activations, q: &mut Vec<f32>) {
        self.net.forward(input, batch, acts);
        dueling(acts.output(), self.actions(), q);
    }
}

impl Model for QNetwork {
    fn to_network(&self) -> Network {
        Network::Q(self.clone())
    }

    fn from_network(network: Network) -> Option<Self> {
        match network {
            Network::Q(q) => Some(q),
            Network::Actor(_) => None,
        }
    }
}

/// Q = V + A - mean(A), row by row.
fn dueling(heads: &[f32], actions: usize, q: &mut Vec<f32>) {
    q.clear();
    for row in heads.chunks_exact(actions + 1) {
        let (value, advantages) = (row[0], &row[1..]);
        let mean = advantages.iter().sum::<f32>() / actions as f32;
        q.extend(advantages.iter().map(|a| value + a - mean));
    }
}

fn argmax(values: &[f32]) -> usize {
    let mut best = 0;
    for (i, v) in values.iter().enumerate() {
        if *v > values[best] {
            best = i;
        }
    }
    best
}

/// The greedy action of `q` for one normalised observation.
pub fn greedy(q: &QNetwork, input: &[f32], acts: &mut Activations, scratch: &mut Vec<f32>) -> usize {
    q.q_values(input, 1, acts, scratch);
    argmax(scratch)
}

/// A DQN learner: the online and target networks, the optimiser, and exploration.
pub(crate) struct DqnAgent {
    config: DqnConfig,
    online: QNetwork,
    target: Mlp,
    adam: Adam,
    actions: usize,
    /// An exploratory action still being held, and for how many more steps.
    held: Option<(usize, usize)>,
    input: Vec<f32>,
    acts: Activations,
    q: Vec<f32>,
    batch: Batch,
    scratch: Scratch,
}

/// What a DQN agent's manifest holds; the networks and moments go in the tensor file.
#[derive(Serialize, Deserialize)]
struct DqnMeta {
    normalizer: Normalizer,
    adam_steps: i32,
}

impl DqnAgent {
    /// A fresh agent for observations of `obs_dim` and `actions` actions.
    pub(crate) fn new(config: DqnConfig, obs_dim: usize, actions: usize, rng: &mut SplitMix64) -> Self {
        let sizes = [vec![obs_dim], config.hidden.clone(), vec![actions + 1]].concat();
        let net = Mlp::new(&sizes, OutputActivation::Linear, rng);
        Self {
            target: net.clone(),
            adam: Adam::new(net.params.len(), config.lr),
            online: QNetwork {
                net,
                normalizer: Normalizer::identity(obs_dim),
            },
            config,
            actions,
            held: None,
            input: vec![0.0; obs_dim],
            acts: Activations::default(),
            q: Vec::new(),
            batch: Batch::default(),
            scratch: Scratch::default(),
        }
    }
}

impl DqnAgent {
    /// The agent with `q` as its online and target network and its normaliser kept (learning
    /// goes on from `q` instead of from random weights), exploring as a run ends: a trained
    /// network is fine-tuned, not trained again from random actions.
    pub(crate) fn starting_from(mut self, q: &QNetwork) -> Self {
        self.config.normalize = false;
        self.config.epsilon_start = self.config.epsilon_end;
        self.target = q.net.clone();
        self.adam = Adam::new(q.net.params.len(), self.config.lr);
        self.online = q.clone();
        self
    }
}

impl Agent for DqnAgent {
    type Model = QNetwork;

    fn schedule(&self) -> LoopConfig {
        let c = &self.config;
        LoopConfig {
            total_steps: c.total_steps,
            learning_starts: c.learning_starts,
            buffer: c.buffer,
            n_step: c.n_step,
            gamma: c.gamma,
            normalize: c.normalize,
            reward_scale: 1.0,
        }
    }

    fn action_width(&self) -> usize {
        1
    }

    fn act(&mut self, raw: &[f64], step: usize, rng: &mut SplitMix64, stored: &mut [f32]) -> Action {
        let c = &self.config;
        let decay = (c.epsilon_fraction * c.total_steps as f32).max(1.0);
        let epsilon = c.epsilon_start + (c.epsilon_end - c.epsilon_start) * (step as f32 / decay).min(1.0);
        let action = if let Some((action, left)) = self.held.filter(|(_, left)| *left > 0) {
            self.held = Some((action, left - 1));
            action
        } else if step < c.learning_starts || (rng.next_f64() as f32) < epsilon {
            let action = (rng.next_u64() % self.actions as u64) as usize;
            let hold = (rng.next_u64() % c.explore_hold.max(1) as u64) as usize;
            self.held = Some((action, hold));
            action
        } else {
            self.online.normalizer.apply(raw, &mut self.input);
            greedy(&self.online, &self.input, &mut self.acts, &mut self.q)
        };
        stored[0] = action as f32;
        Action::Discrete(action)
    }

    fn end_episode(&mut self) {
        self.held = None;
    }

    fn set_normalizer(&mut self, normalizer: Normalizer) {
        self.online.normalizer = normalizer;
    }

    fn learn(&mut self, step: usize, replay: &Replay, rng: &mut SplitMix64) {
        if step.is_multiple_of(self.config.train_every.max(1)) {
            for _ in 0..self.config.gradient_steps {
                replay.sample(rng, self.config.batch, &mut self.batch);
                update(
                    &mut self.online,
                    &self.target,
                    &mut self.adam,
                    &self.batch,
                    &self.config,
                    &mut self.scratch,
                );
            }
        }
        if step.is_multiple_of(self.config.target_update.max(1)) {
            soft_update(
                &mut self.target.params,
                &self.online.net.params,
                self.config.target_tau,
            );
        }
    }

    fn model(&self) -> QNetwork {
        self.online.clone()
    }

    fn save(&self, store: &mut Store) -> serde_json::Value {
        store.put("online", &self.online.net.params);
        store.put("target", &self.target.params);
        let meta = DqnMeta {
            normalizer: self.online.normalizer.clone(),
            adam_steps: self.adam.save(store, "adam"),
        };
        serde_json::to_value(meta).expect("plain data serialises")
    }

    fn restore(&mut self, meta: serde_json::Value, store: &mut Store) -> Result<(), CheckpointError> {
        let meta: DqnMeta = agent_meta(meta)?;
        let count = self.online.net.params.len();
        self.online.net.params = store.take("online", Some(count))?;
        self.target.params = store.take("target", Some(count))?;
        self.online.normalizer = meta.normalizer;
        self.adam.restore(store, "adam", meta.adam_steps)
    }
}

/// Buffers one update reuses.
#[derive(Default)]
struct Scratch {
    obs: Vec<f32>,
    next: Vec<f32>,
    acts: Activations,
    next_acts: Activations,
    target_acts: Activations,
    q: Vec<f32>,
    next_q: Vec<f32>,
    target_q: Vec<f32>,
    grad_heads: Vec<f32>,
    grads: Vec<f32>,
}

/// One gradient step of the Huber loss between Q(s, a) and the double-Q target.
fn update(
    online: &mut QNetwork,
    target: &Mlp,
    adam: &mut Adam,
    batch: &Batch,
    config: &DqnConfig,
    s: &mut Scratch,
) {
    let n = batch.rewards.len();
    let actions = online.actions();
    let obs_dim = online.net.inputs();
    normalize_rows(&online.normalizer, &batch.obs, obs_dim, &mut s.obs);
    normalize_rows(&online.normalizer, &batch.next_obs, obs_dim, &mut s.next);

    // Double Q: the online network picks the next action, the target network values it.
    online.q_values(&s.next, n, &mut s.next_acts, &mut s.next_q);
    target.forward(&s.next, n, &mut s.target_acts);
    dueling(s.target_acts.output(), actions, &mut s.target_q);

    online.net.forward(&s.obs, n, &mut s.acts);
    dueling(s.acts.output(), actions, &mut s.q);

    s.grad_heads.clear();
    s.grad_heads.resize(n * (actions + 1), 0.0);
    for i in 0..n {
        let best = argmax(&s.next_q[i * actions..(i + 1) * actions]);
        let y = batch.rewards[i] + batch.discount[i] * s.target_q[i * actions + best];
        let a = batch.actions[i] as usize;
        let error = s.q[i * actions + a] - y;
        let d = error.clamp(-config.huber_delta, config.huber_delta) / n as f32;
        // Back through Q_a = V + A_a - mean(A).
        let row = &mut s.grad_heads[i * (actions + 1)..(i + 1) * (actions + 1)];
        row[0] = d;
        for (j, g) in row[1..].iter_mut().enumerate() {
            *g = d * (f32::from(u8::from(j == a)) - 1.0 / actions as f32);
        }
    }
    s.grads.clear();
    s.grads.resize(online.net.params.len(), 0.0);
    online
        .net
        .backward(&mut s.acts, &s.grad_heads, &mut s.grads, None);
    clip_grad_norm(&mut s.grads, config.max_grad_norm);
    adam.step(&mut online.net.params, &s.grads);
}

/// Moves `target` a fraction `tau` of the way to `online`; `tau >= 1` copies it exactly.
pub(crate) fn soft_update(target: &mut [f32], online: &[f32], tau: f32) {
    if tau >= 1.0 {
        target.copy_from_slice(online);
    } else {
        target
            .iter_mut()
            .zip(online)
            .for_each(|(t, o)| *t += tau * (o - *t));
    }
}

/// Normalises rows of raw f32 observations.
pub(crate) fn normalize_rows(normalizer: &Normalizer, rows: &[f32], dim: usize, out: &mut Vec<f32>) {
    out.clear();
    for row in rows.chunks_exact(dim) {
        out.extend(
            row.iter()
                .zip(&normalizer.mean)
                .zip(&normalizer.std)
                .map(|((v, m), s)| (v - m) / s),
        );
    }
}
