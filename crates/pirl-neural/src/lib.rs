//! pirl's neural oracles: the deep-RL policies NDPS imitates.
//!
//! Networks are plain multi-layer perceptrons ([`Mlp`]) with hand-written backpropagation over
//! a single-threaded sgemm, one flat parameter vector each: small networks train fastest on
//! one core this way, and every run is deterministic for its seed. [`dqn`] trains the paper's
//! classic-control oracle, a dueling double DQN; [`td3`] trains TD3 and DDPG, the racing oracle's
//! family. A trained network acts through
//! [`NeuralPolicy`], which implements `pirl_core::Policy`.

#![warn(missing_docs)]

mod adam;
mod checkpoint;
mod config;
pub mod dqn;
mod matrix;
mod mlp;
mod normalize;
mod nstep;
mod oracle;
mod own_env;
mod policy;
mod replay;
pub mod td3;
mod train;

pub use adam::{clip_grad_norm, Adam};
pub use checkpoint::{CheckpointError, NetworkMeta, Store};
pub use config::{Algo, ConfigError, OracleConfig};
pub use dqn::{DqnConfig, QNetwork};
pub use mlp::{Activations, Mlp, OutputActivation};
pub use normalize::Normalizer;
pub use nstep::NStep;
pub use oracle::{
    checkpointed_config, env_spec, load_oracle, resume_oracle, save_oracle, train_oracle, OracleManifest,
    RunOptions, TrainedOracle, TrainingOutcome, ORACLE_FILE, TRAIN_STATE_FILE,
};
pub use own_env::{train_actor, train_q, Trained};
pub use policy::{Network, NeuralPolicy};
pub use replay::{Batch, Replay};
pub use td3::{Actor, ActorCriticConfig, Noise};
pub use train::Finish;
pub use train::{
    CurvePoint, EvalConfig, Evaluator, EvaluatorMeta, LoopMeta, Model, Progress, Snapshot, TrainError,
};
