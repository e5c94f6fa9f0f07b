//! Gymnasium's classic-control environments.
//!
//! Each task is a [`Physics`]: its spaces, initial state, observation and one step of dynamics.
//! [`Classic`] turns any of them into an [`Env`], with seeding, action checking and the
//! reset discipline in one place.

mod acrobot;
mod cartpole;
mod mountain_car;
mod mountain_car_continuous;
mod pendulum;

pub use acrobot::{Acrobot, AcrobotPhysics};
pub use cartpole::{CartPole, CartPolePhysics};
pub use mountain_car::{MountainCar, MountainCarPhysics};
pub use mountain_car_continuous::{ContinuousCarState, MountainCarContinuous, MountainCarContinuousPhysics};
pub use pendulum::{Pendulum, PendulumPhysics};

use pirl_core::{Action, ActionSpace, BoxSpace, Env, EnvError, SplitMix64, Step};

/// The dynamics of one classic-control task, as Gymnasium computes them.
pub trait Physics: Send + 'static {
    /// The float64 state, as Gymnasium's `env.unwrapped.state`.
    type State: Copy + std::fmt::Debug + Send;
    /// An action once checked (a discrete index, or a clipped torque).
    type Control;

    /// The task's name, e.g. `CartPole`.
    const NAME: &'static str;

    /// The observation and action spaces.
    fn spaces() -> (BoxSpace, ActionSpace);

    /// A random initial state, drawn as Gymnasium's `reset` draws it.
    fn initial_state(rng: &mut SplitMix64) -> Self::State;

    /// Writes what the agent observes of `state` (float32-rounded, as Gymnasium returns it).
    fn observe(state: &Self::State, observation: &mut [f64]);

    /// The control an action stands for, or `None` if the task does not accept it.
    fn control(action: &Action) -> Option<Self::Control>;

    /// One step: the next state, the reward, and whether the episode terminated.
    fn advance(state: &Self::State, control: Self::Control) -> (Self::State, f64, bool);
}

/// A classic-control task as an [`Env`].
#[derive(Clone, Debug)]
pub struct Classic<P: Physics> {
    observation_space: BoxSpace,
    action_space: ActionSpace,
    rng: SplitMix64,
    state: P::State,
    /// No step is possible: before the first reset, or after termination.
    over: bool,
}

impl<P: Physics> Default for Classic<P> {
    fn default() -> Self {
        Self::new()
    }
}

impl<P: Physics> Classic<P> {
    /// The task before its first reset.
    pub fn new() -> Self {
        let (observation_space, action_space) = P::spaces();
        let mut rng = SplitMix64::new(0);
        let state = P::initial_state(&mut rng);
        Self {
            observation_space,
            action_space,
            rng,
            state,
            over: true,
        }
    }

    /// The float64 state.
    pub fn state(&self) -> P::State {
        self.state
    }

    /// Puts the system in `state` (as Gymnasium's `env.unwrapped.state = …`) and writes its
    /// observation; the episode goes on from there.
    pub fn set_state(&mut self, state: P::State, observation: &mut [f64]) {
        self.state = state;
        self.over = false;
        P::observe(&self.state, observation);
    }
}

impl<P: Physics> Env for Classic<P> {
    fn id(&self) -> &str {
        P::NAME
    }

    fn observation_space(&self) -> &BoxSpace {
        &self.observation_space
    }

    fn action_space(&self) -> &ActionSpace {
        &self.action_space
    }

    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
        if let Some(seed) = seed {
            self.rng = SplitMix64::new(seed);
        }
        let state = P::initial_state(&mut self.rng);
        self.set_state(state, observation);
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let control = P::control(action).ok_or_else(|| EnvError::InvalidAction {
            env: P::NAME.to_string(),
            action: action.clone(),
        })?;
        if self.over {
            return Err(EnvError::NeedsReset(P::NAME.to_string()));
        }
        let (state, reward, terminated) = P::advance(&self.state, control);
        self.set_state(state, observation);
        self.over = terminated;
        Ok(Step {
            reward,
            terminated,
            truncated: false,
        })
    }
}

/// A uniform draw from [low, high), as `np_random.uniform` computes it from a unit draw.
fn uniform(rng: &mut SplitMix64, low: f64, high: f64) -> f64 {
    low + (high - low) * rng.next_f64()
}

/// Gymnasium returns float32 observations of a float64 state.
fn observe(value: f64) -> f64 {
    f64::from(value as f32)
}

/// Writes the float32 rounding of each value.
fn observe_all(values: &[f64], observation: &mut [f64]) {
    for (o, v) in observation.iter_mut().zip(values) {
        *o = observe(*v);
    }
}

/// The index of a discrete action below `n`.
fn discrete(action: &Action, n: usize) -> Option<usize> {
    match action {
        Action::Discrete(i) if *i < n => Some(*i),
        _ => None,
    }
}

/// A box space symmetric about zero, with float32-rounded bounds.
fn symmetric(names: &[&str], high: &[f64]) -> BoxSpace {
    let high: Vec<f64> = high.iter().map(|&h| observe(h)).collect();
    BoxSpace::new(names.iter().copied(), high.iter().map(|h| -h).collect(), high).expect("valid space")
}
