use crate::{Action, ActionSpace, BoxSpace};
use thiserror::Error;

/// The outcome of one environment step, as Gymnasium reports it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The reward for this step.
    pub reward: f64,
    /// The episode reached a terminal state of the task (the pole fell, the car reached the goal).
    pub terminated: bool,
    /// The episode was cut short from outside the task, by a time limit.
    pub truncated: bool,
}

impl Step {
    /// Whether the episode is over, for either reason.
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// Why an environment refused a step.
#[derive(Debug, Error, PartialEq)]
pub enum EnvError {
    /// The action is not of the environment's action space.
    #[error("action {action:?} is not in the action space of {env}")]
    InvalidAction {
        /// The environment's id.
        env: String,
        /// The refused action.
        action: Action,
    },
    /// `step` was called on an episode that is over, or before the first `reset`.
    #[error("{0}: step called before reset or after the episode ended")]
    NeedsReset(String),
    /// An environment defined outside pirl (a Python one) failed in its own code.
    #[error("{env} failed: {message}")]
    Failed {
        /// The environment's id.
        env: String,
        /// Its own error, as text.
        message: String,
    },
}

/// An environment with Gymnasium's semantics.
///
/// Observations are written into a buffer the caller owns (`observation.len()` must equal
/// `observation_space().dim()`), so stepping allocates nothing.
pub trait Env: Send {
    /// The registry id, e.g. `CartPole-v0`.
    fn id(&self) -> &str;

    /// What the environment observes: one named channel per sensor.
    fn observation_space(&self) -> &BoxSpace;

    /// What the environment accepts.
    fn action_space(&self) -> &ActionSpace;

    /// Starts an episode. With `Some(seed)` the environment's generator is re-seeded first, so the
    /// episode is reproducible; with `None` it continues from where it was.
    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]);

    /// Applies `action` and writes the next observation.
    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError>;
}

impl<E: Env + ?Sized> Env for Box<E> {
    fn id(&self) -> &str {
        (**self).id()
    }
    fn observation_space(&self) -> &BoxSpace {
        (**self).observation_space()
    }
    fn action_space(&self) -> &ActionSpace {
        (**self).action_space()
    }
    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
        (**self).reset(seed, observation)
    }
    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        (**self).step(action, observation)
    }
}

/// Truncates episodes after `max_steps` steps, like Gymnasium's `TimeLimit` wrapper.
#[derive(Clone, Debug)]
pub struct TimeLimit<E> {
    env: E,
    max_steps: usize,
    elapsed: usize,
    id: Option<String>,
}

impl<E: Env> TimeLimit<E> {
    /// Wraps `env` so that its episodes last at most `max_steps` steps.
    pub fn new(env: E, max_steps: usize) -> Self {
        Self {
            env,
            max_steps,
            elapsed: 0,
            id: None,
        }
    }

    /// Reports `id` (a registry id such as `CartPole-v0`) instead of the wrapped env's.
    pub fn named(mut self, id: impl Into<String>) -> Self {
        self.id = Some(id.into());
        self
    }

    /// The step limit.
    pub fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// The wrapped environment.
    pub fn inner(&self) -> &E {
        &self.env
    }
}

impl<E: Env> Env for TimeLimit<E> {
    fn id(&self) -> &str {
        self.id.as_deref().unwrap_or_else(|| self.env.id())
    }
    fn observation_space(&self) -> &BoxSpace {
        self.env.observation_space()
    }
    fn action_space(&self) -> &ActionSpace {
        self.env.action_space()
    }
    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
        self.elapsed = 0;
        self.env.reset(seed, observation);
    }
    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let mut step = self.env.step(action, observation)?;
        self.elapsed += 1;
        if self.elapsed >= self.max_steps {
            step.truncated = true;
        }
        Ok(step)
    }
}
