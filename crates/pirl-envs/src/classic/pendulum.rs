use super::{observe, uniform};
use pirl_core::{Action, ActionSpace, BoxSpace, Env, EnvError, SplitMix64, Step};
use std::f64::consts::PI;

const MAX_SPEED: f64 = 8.0;
const MAX_TORQUE: f64 = 2.0;
const DT: f64 = 0.05;
const G: f64 = 10.0;
const M: f64 = 1.0;
const L: f64 = 1.0;

/// The inverted pendulum swing-up, Gymnasium's `Pendulum`: the sanity task for continuous
/// oracles.
///
/// Observation: `cos_theta`, `sin_theta`, `theta_dot`. Action: one torque `torque` in [-2, 2]
/// (clipped). Reward: minus the cost `angle² + 0.1·theta_dot² + 0.001·torque²`. It never
/// terminates; a time limit ends it.
#[derive(Clone, Debug)]
pub struct Pendulum {
    observation_space: BoxSpace,
    action_space: ActionSpace,
    rng: SplitMix64,
    state: [f64; 2],
    started: bool,
}

impl Default for Pendulum {
    fn default() -> Self {
        Self::new()
    }
}

impl Pendulum {
    /// A pendulum before its first reset.
    pub fn new() -> Self {
        Self {
            observation_space: BoxSpace::new(
                ["cos_theta", "sin_theta", "theta_dot"],
                vec![-1.0, -1.0, -MAX_SPEED],
                vec![1.0, 1.0, MAX_SPEED],
            )
            .expect("valid space"),
            action_space: ActionSpace::Continuous(
                BoxSpace::new(["torque"], vec![-MAX_TORQUE], vec![MAX_TORQUE]).expect("valid space"),
            ),
            rng: SplitMix64::new(0),
            state: [0.0; 2],
            started: false,
        }
    }

    /// The float64 state `[theta, theta_dot]`.
    pub fn state(&self) -> [f64; 2] {
        self.state
    }

    /// Puts the pendulum in `state`, writing its observation.
    pub fn set_state(&mut self, state: [f64; 2], observation: &mut [f64]) {
        self.state = state;
        self.started = true;
        let [theta, theta_dot] = state;
        observation[0] = observe(theta.cos());
        observation[1] = observe(theta.sin());
        observation[2] = observe(theta_dot);
    }
}

/// Gymnasium's `angle_normalize`: into [-π, π), with Python's floored modulo.
fn angle_normalize(x: f64) -> f64 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

impl Env for Pendulum {
    fn id(&self) -> &str {
        "Pendulum"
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
        let theta = uniform(&mut self.rng, -PI, PI);
        let theta_dot = uniform(&mut self.rng, -1.0, 1.0);
        self.set_state([theta, theta_dot], observation);
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let u = match action {
            Action::Continuous(u) if u.len() == 1 && !u[0].is_nan() => u[0].clamp(-MAX_TORQUE, MAX_TORQUE),
            other => {
                return Err(EnvError::InvalidAction {
                    env: self.id().into(),
                    action: other.clone(),
                })
            }
        };
        if !self.started {
            return Err(EnvError::NeedsReset(self.id().into()));
        }
        let [th, thdot] = self.state;
        let costs = angle_normalize(th).powi(2) + 0.1 * thdot.powi(2) + 0.001 * u.powi(2);
        let newthdot = thdot + (3.0 * G / (2.0 * L) * th.sin() + 3.0 / (M * L.powi(2)) * u) * DT;
        let newthdot = newthdot.clamp(-MAX_SPEED, MAX_SPEED);
        let newth = th + newthdot * DT;
        self.set_state([newth, newthdot], observation);
        Ok(Step {
            reward: -costs,
            terminated: false,
            truncated: false,
        })
    }
}
