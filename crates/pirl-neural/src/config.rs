//! Oracle training configurations: TOML files, with a tuned default per environment.

use crate::dqn::DqnConfig;
use crate::td3::{ActorCriticConfig, Noise};
use crate::train::EvalConfig;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The shipped default configurations, by environment id.
const DEFAULTS: &[(&str, &str)] = &[
    ("CartPole-v0", include_str!("../configs/CartPole-v0.toml")),
    ("Acrobot-v1", include_str!("../configs/Acrobot-v1.toml")),
    ("MountainCar-v0", include_str!("../configs/MountainCar-v0.toml")),
    (
        "MountainCarContinuous-v0",
        include_str!("../configs/MountainCarContinuous-v0.toml"),
    ),
    ("Pendulum-v1", include_str!("../configs/Pendulum-v1.toml")),
    ("Racing-v0", include_str!("../configs/Racing-v0.toml")),
];

/// Which algorithm trains the oracle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Algo {
    /// Dueling double DQN, for discrete actions.
    Dqn,
    /// DDPG, for continuous actions.
    Ddpg,
    /// TD3, for continuous actions.
    Td3,
}

impl Algo {
    /// The algorithm's name, as configurations write it.
    pub fn name(self) -> &'static str {
        match self {
            Algo::Dqn => "dqn",
            Algo::Ddpg => "ddpg",
            Algo::Td3 => "td3",
        }
    }
}

/// A whole oracle training run: the environment, the algorithm and its hyperparameters, and how
/// to evaluate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OracleConfig {
    /// The environment id.
    pub env: String,
    /// Truncate episodes at this many steps instead of the environment's own limit.
    #[serde(default)]
    pub max_steps: Option<usize>,
    /// For `Racing-v0`: the track to train on (the registry's default if not given).
    #[serde(default)]
    pub track: Option<String>,
    /// For `Racing-v0`: whether the brake is an action (it is unless told otherwise).
    #[serde(default)]
    pub brake: Option<bool>,
    /// For `Racing-v0`: whether training episodes start at random places along the track.
    /// Evaluations race from the grid.
    #[serde(default)]
    pub random_start: Option<bool>,
    /// The algorithm.
    pub algo: Algo,
    /// DQN's hyperparameters (with `algo = "dqn"`).
    #[serde(default)]
    pub dqn: Option<DqnConfig>,
    /// DDPG's hyperparameters (with `algo = "ddpg"`).
    #[serde(default)]
    pub ddpg: Option<ActorCriticConfig>,
    /// TD3's hyperparameters (with `algo = "td3"`).
    #[serde(default)]
    pub td3: Option<ActorCriticConfig>,
    /// Periodic greedy evaluation.
    pub eval: EvalConfig,
}

/// A configuration that cannot be used.
#[derive(Debug, Error)]
pub enum ConfigError {
    /// The TOML does not parse or does not fit the schema.
    #[error("{0}")]
    Parse(#[from] toml::de::Error),
    /// Hyperparameters for the chosen algorithm are missing.
    #[error("algo = \"{algo}\" needs a [{algo}] section")]
    MissingSection {
        /// The algorithm's name.
        algo: &'static str,
    },
    /// No default configuration exists for this environment.
    #[error("no default oracle configuration for `{env}` (defaults exist for {known}); pass --config")]
    NoDefault {
        /// The environment asked for.
        env: String,
        /// Environments with defaults, comma-separated.
        known: String,
    },
}

impl OracleConfig {
    /// Parses and checks a configuration.
    pub fn from_toml(text: &str) -> Result<Self, ConfigError> {
        let config: Self = toml::from_str(text)?;
        let present = match config.algo {
            Algo::Dqn => config.dqn.is_some(),
            Algo::Ddpg => config.ddpg.is_some(),
            Algo::Td3 => config.td3.is_some(),
        };
        if present {
            Ok(config)
        } else {
            Err(ConfigError::MissingSection {
                algo: config.algo.name(),
            })
        }
    }

    /// The shipped configuration for `env`.
    pub fn default_for(env: &str) -> Result<Self, ConfigError> {
        let Some((_, text)) = DEFAULTS.iter().find(|(id, _)| *id == env) else {
            return Err(ConfigError::NoDefault {
                env: env.to_string(),
                known: DEFAULTS.iter().map(|(id, _)| *id).collect::<Vec<_>>().join(", "),
            });
        };
        Ok(Self::from_toml(text).expect("shipped configurations parse"))
    }

    /// The same run with another algorithm. Between DDPG and TD3 the hyperparameters carry
    /// over, with each algorithm's defining settings: TD3's twin critics, delayed actor and
    /// target smoothing, or DDPG's single critic, every-step actor and Ornstein–Uhlenbeck noise.
    pub fn with_algo(mut self, algo: Algo) -> Result<Self, ConfigError> {
        if algo == self.algo {
            return Ok(self);
        }
        let section = match algo {
            Algo::Dqn => None,
            Algo::Ddpg | Algo::Td3 => self.actor_critic().cloned(),
        };
        let Some(mut ac) = section else {
            return Err(ConfigError::MissingSection { algo: algo.name() });
        };
        if algo == Algo::Td3 {
            ac.twin_critics = true;
            ac.policy_delay = 2;
            ac.target_noise = 0.2;
            ac.target_noise_clip = 0.5;
            ac.noise = Noise::Gaussian { sigma: 0.1 };
            self.td3 = Some(ac);
        } else {
            ac.twin_critics = false;
            ac.policy_delay = 1;
            ac.target_noise = 0.0;
            ac.noise = Noise::OrnsteinUhlenbeck {
                sigma: 0.2,
                theta: 0.15,
            };
            self.ddpg = Some(ac);
        }
        self.algo = algo;
        Ok(self)
    }

    /// The actor-critic hyperparameters of a DDPG or TD3 configuration.
    pub fn actor_critic(&self) -> Option<&ActorCriticConfig> {
        match self.algo {
            Algo::Dqn => None,
            Algo::Ddpg => self.ddpg.as_ref(),
            Algo::Td3 => self.td3.as_ref(),
        }
    }

    /// Sets the step budget.
    pub fn set_total_steps(&mut self, steps: usize) {
        for total in [
            self.dqn.as_mut().map(|c| &mut c.total_steps),
            self.ddpg.as_mut().map(|c| &mut c.total_steps),
            self.td3.as_mut().map(|c| &mut c.total_steps),
        ]
        .into_iter()
        .flatten()
        {
            *total = steps;
        }
    }
}
