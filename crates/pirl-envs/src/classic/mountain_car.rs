use super::{discrete, observe, uniform};
use pirl_core::{Action, ActionSpace, BoxSpace, Env, EnvError, SplitMix64, Step};

const MIN_POSITION: f64 = -1.2;
const MAX_POSITION: f64 = 0.6;
const MAX_SPEED: f64 = 0.07;
const GOAL_POSITION: f64 = 0.5;
const FORCE: f64 = 0.001;
const GRAVITY: f64 = 0.0025;

/// An underpowered car in a valley (Moore, 1991), Gymnasium's `MountainCar`.
///
/// Observation: `position`, `velocity`. Actions: 0 accelerates left, 1 coasts, 2 accelerates
/// right. Reward -1 per step; the episode ends when the car reaches the flag at 0.5.
#[derive(Clone, Debug)]
pub struct MountainCar {
    observation_space: BoxSpace,
    action_space: ActionSpace,
    rng: SplitMix64,
    state: [f64; 2],
    terminated: bool,
}

impl Default for MountainCar {
    fn default() -> Self {
        Self::new()
    }
}

impl MountainCar {
    /// A mountain car before its first reset.
    pub fn new() -> Self {
        Self {
            observation_space: BoxSpace::new(
                ["position", "velocity"],
                vec![observe(MIN_POSITION), observe(-MAX_SPEED)],
                vec![observe(MAX_POSITION), observe(MAX_SPEED)],
            )
            .expect("valid space"),
            action_space: ActionSpace::discrete(["left", "coast", "right"]).expect("valid space"),
            rng: SplitMix64::new(0),
            state: [0.0; 2],
            terminated: true,
        }
    }

    /// The float64 state `[position, velocity]`.
    pub fn state(&self) -> [f64; 2] {
        self.state
    }

    /// Puts the car in `state`, writing its observation.
    pub fn set_state(&mut self, state: [f64; 2], observation: &mut [f64]) {
        self.state = state;
        self.terminated = false;
        observation[0] = observe(state[0]);
        observation[1] = observe(state[1]);
    }
}

impl Env for MountainCar {
    fn id(&self) -> &str {
        "MountainCar"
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
        let position = uniform(&mut self.rng, -0.6, -0.4);
        self.set_state([position, 0.0], observation);
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let action = discrete(self.id(), action, 3)?;
        if self.terminated {
            return Err(EnvError::NeedsReset(self.id().into()));
        }
        let [mut position, mut velocity] = self.state;
        velocity += (action as f64 - 1.0) * FORCE + (3.0 * position).cos() * (-GRAVITY);
        velocity = velocity.clamp(-MAX_SPEED, MAX_SPEED);
        position += velocity;
        position = position.clamp(MIN_POSITION, MAX_POSITION);
        if position == MIN_POSITION && velocity < 0.0 {
            velocity = 0.0;
        }
        let terminated = position >= GOAL_POSITION && velocity >= 0.0;
        self.set_state([position, velocity], observation);
        self.terminated = terminated;
        Ok(Step {
            reward: -1.0,
            terminated: self.terminated,
            truncated: false,
        })
    }
}
