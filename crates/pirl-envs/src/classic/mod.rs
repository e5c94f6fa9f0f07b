//! Gymnasium's classic-control environments.

mod acrobot;
mod cartpole;
mod mountain_car;
mod pendulum;

pub use acrobot::Acrobot;
pub use cartpole::CartPole;
pub use mountain_car::MountainCar;
pub use pendulum::Pendulum;

use pirl_core::{Action, EnvError, SplitMix64};

/// A uniform draw from [low, high), as `np_random.uniform` computes it from a unit draw.
fn uniform(rng: &mut SplitMix64, low: f64, high: f64) -> f64 {
    low + (high - low) * rng.next_f64()
}

/// Gymnasium returns float32 observations of a float64 state.
fn observe(value: f64) -> f64 {
    f64::from(value as f32)
}

/// The index of a discrete action below `n`, or the error naming the environment.
fn discrete(env: &str, action: &Action, n: usize) -> Result<usize, EnvError> {
    match action {
        Action::Discrete(i) if *i < n => Ok(*i),
        other => Err(EnvError::InvalidAction {
            env: env.to_string(),
            action: other.clone(),
        }),
    }
}
