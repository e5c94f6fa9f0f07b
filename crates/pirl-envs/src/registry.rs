use crate::classic::{Acrobot, CartPole, MountainCar, Pendulum};
use pirl_core::{Env, TimeLimit};
use thiserror::Error;

/// The ids [`make`] knows, with Gymnasium's step limits.
pub const ENV_IDS: &[(&str, usize)] = &[
    ("CartPole-v0", 200),
    ("CartPole-v1", 500),
    ("Acrobot-v1", 500),
    ("MountainCar-v0", 200),
    ("Pendulum-v1", 200),
];

/// Options every environment takes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EnvOptions {
    /// Truncate episodes after this many steps instead of the id's own limit (the paper runs
    /// Acrobot-v1 for 200 steps).
    pub max_steps: Option<usize>,
}

/// An id that is not registered.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("unknown environment `{id}`; known: {known}")]
pub struct UnknownEnv {
    /// The id asked for.
    pub id: String,
    /// The registered ids, comma-separated.
    pub known: String,
}

/// The environment registered as `id`, with its time limit (or `options.max_steps`).
pub fn make(id: &str, options: &EnvOptions) -> Result<Box<dyn Env>, UnknownEnv> {
    let Some(&(_, limit)) = ENV_IDS.iter().find(|(known, _)| *known == id) else {
        return Err(UnknownEnv {
            id: id.to_string(),
            known: ENV_IDS.iter().map(|(id, _)| *id).collect::<Vec<_>>().join(", "),
        });
    };
    let max_steps = options.max_steps.unwrap_or(limit);
    let limited = |env: Box<dyn Env>| -> Box<dyn Env> { Box::new(TimeLimit::new(env, max_steps).named(id)) };
    Ok(match id.split('-').next() {
        Some("CartPole") => limited(Box::<CartPole>::default()),
        Some("Acrobot") => limited(Box::<Acrobot>::default()),
        Some("MountainCar") => limited(Box::<MountainCar>::default()),
        _ => limited(Box::<Pendulum>::default()),
    })
}
