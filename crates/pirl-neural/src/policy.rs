//! Neural networks as [`Policy`]s, so an oracle can label histories and be rolled out like any
//! program.

use crate::dqn::{greedy, QNetwork};
use crate::mlp::Activations;
use crate::td3::Actor;
use pirl_core::{Action, ActionSpace, History, Oracle, Policy};

/// A trained network and the scratch memory it acts with.
#[derive(Clone, Debug)]
pub struct NeuralPolicy {
    network: Network,
    acts: Activations,
    input: Vec<f32>,
    scratch: Vec<f32>,
}

/// The networks pirl trains.
#[derive(Clone, Debug, PartialEq)]
pub enum Network {
    /// A dueling Q-network: acts greedily.
    Q(QNetwork),
    /// A deterministic actor (TD3, DDPG).
    Actor(Actor),
}

impl Network {
    /// How many observation values it reads.
    pub fn inputs(&self) -> usize {
        match self {
            Network::Q(q) => q.net.inputs(),
            Network::Actor(actor) => actor.net.inputs(),
        }
    }

    /// How many numbers it gives: a Q-network's actions, an actor's outputs.
    pub fn outputs(&self) -> usize {
        match self {
            Network::Q(q) => q.actions(),
            Network::Actor(actor) => actor.net.outputs(),
        }
    }

    /// Whether it acts in an environment of `observations` values and `actions`: a Q-network
    /// over discrete actions, an actor over continuous ones, of the right sizes.
    pub fn fits(&self, observations: usize, actions: &ActionSpace) -> bool {
        self.inputs() == observations
            && match (actions, self) {
                (ActionSpace::Discrete { names }, Network::Q(_)) => names.len() == self.outputs(),
                (ActionSpace::Continuous(bounds), Network::Actor(_)) => bounds.dim() == self.outputs(),
                _ => false,
            }
    }
}

impl From<QNetwork> for NeuralPolicy {
    fn from(q: QNetwork) -> Self {
        Self::new(Network::Q(q))
    }
}

impl From<Actor> for NeuralPolicy {
    fn from(actor: Actor) -> Self {
        Self::new(Network::Actor(actor))
    }
}

impl NeuralPolicy {
    /// A policy acting with `network`.
    pub fn new(network: Network) -> Self {
        Self {
            network,
            acts: Activations::default(),
            input: Vec::new(),
            scratch: Vec::new(),
        }
    }

    /// The network.
    pub fn network(&self) -> &Network {
        &self.network
    }

    /// The Q-values of the latest observation, for a Q-network (`None` otherwise).
    pub fn q_values(&mut self, history: &History) -> Option<&[f32]> {
        let Network::Q(q) = &self.network else {
            return None;
        };
        self.input.resize(q.net.inputs(), 0.0);
        q.normalizer.apply(history.latest(), &mut self.input);
        q.q_values(&self.input, 1, &mut self.acts, &mut self.scratch);
        Some(&self.scratch)
    }
}

impl Policy for NeuralPolicy {
    /// Networks read the latest observation only.
    fn window(&self) -> usize {
        1
    }

    fn act(&mut self, history: &History) -> Action {
        match &self.network {
            Network::Q(q) => {
                self.input.resize(q.net.inputs(), 0.0);
                q.normalizer.apply(history.latest(), &mut self.input);
                Action::Discrete(greedy(q, &self.input, &mut self.acts, &mut self.scratch))
            }
            Network::Actor(actor) => {
                self.input.resize(actor.net.inputs(), 0.0);
                actor.normalizer.apply(history.latest(), &mut self.input);
                actor.net.forward(&self.input, 1, &mut self.acts);
                Action::Continuous(actor.scale(self.acts.output()))
            }
        }
    }
}

/// A network is the oracle NDPS imitates: its action, and a Q-network's action values.
impl Oracle for NeuralPolicy {
    fn act(&mut self, history: &History) -> Action {
        Policy::act(self, history)
    }

    fn action_values(&mut self, history: &History) -> Option<Vec<f32>> {
        self.q_values(history).map(<[f32]>::to_vec)
    }
}
