//! TD3 (Fujimoto et al., 2018) and DDPG (Lillicrap et al., 2016), the paper's oracle for
//! racing, in one file to read top to bottom.
//!
//! An actor maps a normalised observation to an action in [-1, 1]^d (scaled to the action
//! bounds at the environment); critics map (observation, action) to Q. DDPG is TD3 without its
//! three changes: one critic instead of the minimum of two, actor updates every step instead of
//! every `policy_delay`, and no smoothing noise on the target action. The environment loop is
//! shared with the other algorithms ([`crate::train`]).

use crate::adam::{clip_grad_norm, Adam};
use crate::checkpoint::{agent_meta, CheckpointError, Store};
use crate::dqn::{normalize_rows, soft_update};
use crate::mlp::{Activations, Mlp, OutputActivation};
use crate::normalize::Normalizer;
use crate::policy::Network;
use crate::replay::{Batch, Replay};
use crate::train::{Agent, LoopConfig, Model};
use pirl_core::{Action, SplitMix64};
use serde::{Deserialize, Serialize};

/// Exploration noise added to the actor's action while training.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Noise {
    /// Independent Gaussian noise of this standard deviation (in units of half the action range).
    Gaussian {
        /// Standard deviation.
        sigma: f32,
    },
    /// Ornstein–Uhlenbeck noise, DDPG's original choice: temporally correlated.
    OrnsteinUhlenbeck {
        /// Standard deviation of the driving noise.
        sigma: f32,
        /// Rate of return to zero.
        theta: f32,
    },
}

/// The hyperparameters of a TD3 or DDPG run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActorCriticConfig {
    /// Environment steps to train for.
    pub total_steps: usize,
    /// Hidden layer widths of the actor.
    pub actor_hidden: Vec<usize>,
    /// Hidden layer widths of each critic.
    pub critic_hidden: Vec<usize>,
    /// The actor's learning rate.
    pub actor_lr: f32,
    /// The critics' learning rate.
    pub critic_lr: f32,
    /// Discount factor.
    pub gamma: f32,
    /// Minibatch size.
    pub batch: usize,
    /// Replay capacity.
    pub buffer: usize,
    /// Random steps before learning starts.
    pub learning_starts: usize,
    /// Polyak factor of the target networks.
    pub tau: f32,
    /// Exploration noise.
    pub noise: Noise,
    /// Two critics and their minimum (TD3) or one (DDPG).
    pub twin_critics: bool,
    /// Critic updates per actor update (TD3: 2, DDPG: 1).
    pub policy_delay: usize,
    /// Standard deviation of the target action's smoothing noise (TD3: 0.2, DDPG: 0).
    pub target_noise: f32,
    /// Bound on the smoothing noise.
    pub target_noise_clip: f32,
    /// Steps folded into each transition's return.
    #[serde(default = "one")]
    pub n_step: usize,
    /// Gradient norm clip.
    pub max_grad_norm: f32,
    /// Whether to normalise observations (fitted on the first `learning_starts` steps).
    pub normalize: bool,
    /// Rewards are learned from multiplied by this: racing's are speeds in km/h, and critics
    /// learn better with returns of order one.
    #[serde(default = "unscaled")]
    pub reward_scale: f64,
    /// Added to the actor's output biases at initialisation, one per action (before the tanh):
    /// a racing oracle with a brake starts with it released instead of half on.
    #[serde(default)]
    pub output_bias: Vec<f32>,
    /// Whether the actor's output layer starts at zero, so that its first actions are the
    /// middle of the action space: a residual on a program starts as no change to it.
    #[serde(default)]
    pub zero_output: bool,
}

fn one() -> usize {
    1
}

fn unscaled() -> f64 {
    1.0
}

/// A trained actor and what it needs to act.
#[derive(Clone, Debug, PartialEq)]
pub struct Actor {
    /// Outputs an action in [-1, 1]^d.
    pub net: Mlp,
    /// Applied to raw observations first.
    pub normalizer: Normalizer,
    /// The action space's lower bounds.
    pub low: Vec<f64>,
    /// The action space's upper bounds.
    pub high: Vec<f64>,
}

impl Actor {
    /// Scales a unit action into the action bounds.
    pub fn scale(&self, unit: &[f32]) -> Vec<f64> {
        unit.iter()
            .zip(self.low.iter().zip(&self.high))
            .map(|(u, (lo, hi))| lo + (f64::from(*u) + 1.0) * 0.5 * (hi - lo))
            .collect()
    }
}

impl Model for Actor {
    fn to_network(&self) -> Network {
        Network::Actor(self.clone())
    }

    fn from_network(network: Network) -> Option<Self> {
        match network {
            Network::Actor(actor) => Some(actor),
            Network::Q(_) => None,
        }
    }
}

/// A normal draw (Box–Muller).
fn gaussian(rng: &mut SplitMix64) -> f32 {
    let u1 = rng.next_f64().max(1e-300);
    let u2 = rng.next_f64();
    ((-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()) as f32
}

/// A TD3 or DDPG learner: actor, critics, their targets and optimisers, and exploration noise.
pub(crate) struct Td3Agent {
    config: ActorCriticConfig,
    actor: Actor,
    critic: Vec<Mlp>,
    target_actor: Mlp,
    target_critic: Vec<Mlp>,
    actor_adam: Adam,
    critic_adam: Vec<Adam>,
    /// Ornstein–Uhlenbeck state, one per action dimension.
    ou: Vec<f32>,
    updates: usize,
    input: Vec<f32>,
    acts: Activations,
    batch: Batch,
    scratch: Scratch,
}

/// What a TD3 agent's manifest holds; networks and moments go in the tensor file.
#[derive(Serialize, Deserialize)]
struct Td3Meta {
    normalizer: Normalizer,
    updates: usize,
    actor_adam_steps: i32,
    critic_adam_steps: Vec<i32>,
}

impl Td3Agent {
    /// A fresh agent for observations of `obs_dim` and actions within `low..high`.
    pub(crate) fn new(
        config: ActorCriticConfig,
        obs_dim: usize,
        low: Vec<f64>,
        high: Vec<f64>,
        rng: &mut SplitMix64,
    ) -> Self {
        let act_dim = low.len();
        let layers = |input, hidden: &[usize], output| [vec![input], hidden.to_vec(), vec![output]].concat();
        let mut net = Mlp::new(
            &layers(obs_dim, &config.actor_hidden, act_dim),
            OutputActivation::Tanh,
            rng,
        );
        let biases = net.params.len() - act_dim;
        if config.zero_output {
            let last_layer = biases - act_dim * config.actor_hidden.last().copied().unwrap_or(obs_dim);
            net.params[last_layer..].iter_mut().for_each(|w| *w = 0.0);
        }
        for (b, shift) in net.params[biases..].iter_mut().zip(&config.output_bias) {
            *b += shift;
        }
        let actor = Actor {
            net,
            normalizer: Normalizer::identity(obs_dim),
            low,
            high,
        };
        let critics = if config.twin_critics { 2 } else { 1 };
        let critic: Vec<Mlp> = (0..critics)
            .map(|_| {
                Mlp::new(
                    &layers(obs_dim + act_dim, &config.critic_hidden, 1),
                    OutputActivation::Linear,
                    rng,
                )
            })
            .collect();
        Self {
            target_actor: actor.net.clone(),
            target_critic: critic.clone(),
            actor_adam: Adam::new(actor.net.params.len(), config.actor_lr),
            critic_adam: critic
                .iter()
                .map(|c| Adam::new(c.params.len(), config.critic_lr))
                .collect(),
            actor,
            critic,
            config,
            ou: vec![0.0; act_dim],
            updates: 0,
            input: vec![0.0; obs_dim],
            acts: Activations::default(),
            batch: Batch::default(),
            scratch: Scratch::default(),
        }
    }
}

impl Agent for Td3Agent {
    type Model = Actor;

    fn schedule(&self) -> LoopConfig {
        let c = &self.config;
        LoopConfig {
            total_steps: c.total_steps,
            learning_starts: c.learning_starts,
            buffer: c.buffer,
            n_step: c.n_step,
            gamma: c.gamma,
            normalize: c.normalize,
            reward_scale: c.reward_scale,
        }
    }

    fn action_width(&self) -> usize {
        self.actor.net.outputs()
    }

    fn act(&mut self, raw: &[f64], step: usize, rng: &mut SplitMix64, unit: &mut [f32]) -> Action {
        if step < self.config.learning_starts {
            unit.iter_mut()
                .for_each(|u| *u = rng.next_f64() as f32 * 2.0 - 1.0);
        } else {
            self.actor.normalizer.apply(raw, &mut self.input);
            self.actor.net.forward(&self.input, 1, &mut self.acts);
            unit.copy_from_slice(self.acts.output());
            for (u, o) in unit.iter_mut().zip(&mut self.ou) {
                let noise = match self.config.noise {
                    Noise::Gaussian { sigma } => sigma * gaussian(rng),
                    Noise::OrnsteinUhlenbeck { sigma, theta } => {
                        *o += -theta * *o + sigma * gaussian(rng);
                        *o
                    }
                };
                *u = (*u + noise).clamp(-1.0, 1.0);
            }
        }
        Action::Continuous(self.actor.scale(unit))
    }

    fn end_episode(&mut self) {
        self.ou.iter_mut().for_each(|o| *o = 0.0);
    }

    fn set_normalizer(&mut self, normalizer: Normalizer) {
        self.actor.normalizer = normalizer;
    }

    fn learn(&mut self, _step: usize, replay: &Replay, rng: &mut SplitMix64) {
        replay.sample(rng, self.config.batch, &mut self.batch);
        let update_actor = self.updates.is_multiple_of(self.config.policy_delay.max(1));
        let nets = Nets {
            actor: &mut self.actor,
            critic: &mut self.critic,
            target_actor: &mut self.target_actor,
            target_critic: &mut self.target_critic,
            actor_adam: &mut self.actor_adam,
            critic_adam: &mut self.critic_adam,
        };
        update(
            nets,
            &self.batch,
            &self.config,
            update_actor,
            rng,
            &mut self.scratch,
        );
        self.updates += 1;
    }

    fn model(&self) -> Actor {
        self.actor.clone()
    }

    fn save(&self, store: &mut Store) -> serde_json::Value {
        store.put("actor", &self.actor.net.params);
        store.put("target_actor", &self.target_actor.params);
        for (i, (critic, target)) in self.critic.iter().zip(&self.target_critic).enumerate() {
            store.put(&format!("critic{i}"), &critic.params);
            store.put(&format!("target_critic{i}"), &target.params);
        }
        let meta = Td3Meta {
            normalizer: self.actor.normalizer.clone(),
            updates: self.updates,
            actor_adam_steps: self.actor_adam.save(store, "actor_adam"),
            critic_adam_steps: self
                .critic_adam
                .iter()
                .enumerate()
                .map(|(i, adam)| adam.save(store, &format!("critic_adam{i}")))
                .collect(),
        };
        serde_json::to_value(meta).expect("plain data serialises")
    }

    fn restore(&mut self, meta: serde_json::Value, store: &mut Store) -> Result<(), CheckpointError> {
        let meta: Td3Meta = agent_meta(meta)?;
        let actor_len = self.actor.net.params.len();
        self.actor.net.params = store.take("actor", Some(actor_len))?;
        self.target_actor.params = store.take("target_actor", Some(actor_len))?;
        for (i, (critic, target)) in self.critic.iter_mut().zip(&mut self.target_critic).enumerate() {
            let len = critic.params.len();
            critic.params = store.take(&format!("critic{i}"), Some(len))?;
            target.params = store.take(&format!("target_critic{i}"), Some(len))?;
        }
        if meta.critic_adam_steps.len() != self.critic_adam.len() {
            return Err(CheckpointError::Manifest {
                path: "the agent's state".into(),
                message: format!(
                    "{} critics saved, {} configured",
                    meta.critic_adam_steps.len(),
                    self.critic_adam.len()
                ),
            });
        }
        self.actor.normalizer = meta.normalizer;
        self.updates = meta.updates;
        self.actor_adam
            .restore(store, "actor_adam", meta.actor_adam_steps)?;
        for (i, (adam, steps)) in self
            .critic_adam
            .iter_mut()
            .zip(meta.critic_adam_steps)
            .enumerate()
        {
            adam.restore(store, &format!("critic_adam{i}"), steps)?;
        }
        Ok(())
    }
}

/// The networks and optimisers one update changes.
struct Nets<'a> {
    actor: &'a mut Actor,
    critic: &'a mut [Mlp],
    target_actor: &'a mut Mlp,
    target_critic: &'a mut [Mlp],
    actor_adam: &'a mut Adam,
    critic_adam: &'a mut [Adam],
}

#[derive(Default)]
struct Scratch {
    obs: Vec<f32>,
    next: Vec<f32>,
    next_action: Vec<f32>,
    critic_input: Vec<f32>,
    y: Vec<f32>,
    acts: Activations,
    actor_acts: Activations,
    grad: Vec<f32>,
    grads: Vec<f32>,
    grad_input: Vec<f32>,
    grad_action: Vec<f32>,
}

/// Concatenates rows of observations and actions into critic inputs.
fn join(obs: &[f32], actions: &[f32], obs_dim: usize, act_dim: usize, out: &mut Vec<f32>) {
    out.clear();
    for (o, a) in obs.chunks_exact(obs_dim).zip(actions.chunks_exact(act_dim)) {
        out.extend_from_slice(o);
        out.extend_from_slice(a);
    }
}

fn update(
    nets: Nets,
    batch: &Batch,
    config: &ActorCriticConfig,
    update_actor: bool,
    rng: &mut SplitMix64,
    s: &mut Scratch,
) {
    let n = batch.rewards.len();
    let obs_dim = nets.actor.net.inputs();
    let act_dim = nets.actor.net.outputs();
    normalize_rows(&nets.actor.normalizer, &batch.obs, obs_dim, &mut s.obs);
    normalize_rows(&nets.actor.normalizer, &batch.next_obs, obs_dim, &mut s.next);

    // The target: r + discount * min over target critics of Q(s', smoothed target action).
    nets.target_actor.forward(&s.next, n, &mut s.acts);
    s.next_action.clear();
    s.next_action.extend_from_slice(s.acts.output());
    for a in &mut s.next_action {
        let noise =
            (config.target_noise * gaussian(rng)).clamp(-config.target_noise_clip, config.target_noise_clip);
        *a = (*a + noise).clamp(-1.0, 1.0);
    }
    join(&s.next, &s.next_action, obs_dim, act_dim, &mut s.critic_input);
    s.y.clear();
    s.y.resize(n, f32::INFINITY);
    for target in nets.target_critic.iter() {
        target.forward(&s.critic_input, n, &mut s.acts);
        s.y.iter_mut()
            .zip(s.acts.output())
            .for_each(|(y, q)| *y = y.min(*q));
    }
    for (i, y) in s.y.iter_mut().enumerate() {
        *y = batch.rewards[i] + batch.discount[i] * *y;
    }

    // Critics: mean squared error to the target.
    join(&s.obs, &batch.actions, obs_dim, act_dim, &mut s.critic_input);
    for (critic, adam) in nets.critic.iter_mut().zip(nets.critic_adam.iter_mut()) {
        critic.forward(&s.critic_input, n, &mut s.acts);
        s.grad.clear();
        s.grad.extend(
            s.acts
                .output()
                .iter()
                .zip(&s.y)
                .map(|(q, y)| 2.0 * (q - y) / n as f32),
        );
        s.grads.clear();
        s.grads.resize(critic.params.len(), 0.0);
        critic.backward(&mut s.acts, &s.grad, &mut s.grads, None);
        clip_grad_norm(&mut s.grads, config.max_grad_norm);
        adam.step(&mut critic.params, &s.grads);
    }
    if !update_actor {
        return;
    }

    // Actor: ascend Q1(s, π(s)), the gradient reaching the actor through the critic's input.
    nets.actor.net.forward(&s.obs, n, &mut s.actor_acts);
    join(
        &s.obs,
        s.actor_acts.output(),
        obs_dim,
        act_dim,
        &mut s.critic_input,
    );
    let critic = &nets.critic[0];
    critic.forward(&s.critic_input, n, &mut s.acts);
    s.grad.clear();
    s.grad.resize(n, -1.0 / n as f32);
    s.grads.clear();
    s.grads.resize(critic.params.len(), 0.0);
    critic.backward(&mut s.acts, &s.grad, &mut s.grads, Some(&mut s.grad_input));
    s.grad_action.clear();
    for row in s.grad_input.chunks_exact(obs_dim + act_dim) {
        s.grad_action.extend_from_slice(&row[obs_dim..]);
    }
    s.grads.clear();
    s.grads.resize(nets.actor.net.params.len(), 0.0);
    nets.actor
        .net
        .backward(&mut s.actor_acts, &s.grad_action, &mut s.grads, None);
    clip_grad_norm(&mut s.grads, config.max_grad_norm);
    nets.actor_adam.step(&mut nets.actor.net.params, &s.grads);

    soft_update(&mut nets.target_actor.params, &nets.actor.net.params, config.tau);
    for (target, critic) in nets.target_critic.iter_mut().zip(nets.critic.iter()) {
        soft_update(&mut target.params, &critic.params, config.tau);
    }
}
