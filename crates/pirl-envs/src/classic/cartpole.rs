use super::{discrete, observe, uniform};
use pirl_core::{Action, ActionSpace, BoxSpace, Env, EnvError, SplitMix64, Step};

const GRAVITY: f64 = 9.8;
const MASS_CART: f64 = 1.0;
const MASS_POLE: f64 = 0.1;
const TOTAL_MASS: f64 = MASS_POLE + MASS_CART;
/// Half the pole's length.
const LENGTH: f64 = 0.5;
const POLE_MASS_LENGTH: f64 = MASS_POLE * LENGTH;
const FORCE_MAG: f64 = 10.0;
const TAU: f64 = 0.02;
const THETA_THRESHOLD: f64 = 12.0 * 2.0 * std::f64::consts::PI / 360.0;
const X_THRESHOLD: f64 = 2.4;

/// A pole balanced on a cart (Barto, Sutton and Anderson, 1983), Gymnasium's `CartPole`.
///
/// Observation: cart position `x`, cart velocity `x_dot`, pole angle `theta`, pole angular
/// velocity `theta_dot`. Actions: 0 pushes left, 1 pushes right. Reward 1 per step, including
/// the step that ends the episode (pole beyond 12°, cart beyond 2.4).
#[derive(Clone, Debug)]
pub struct CartPole {
    observation_space: BoxSpace,
    action_space: ActionSpace,
    rng: SplitMix64,
    state: [f64; 4],
    terminated: bool,
}

impl Default for CartPole {
    fn default() -> Self {
        Self::new()
    }
}

impl CartPole {
    /// A cart-pole before its first reset.
    pub fn new() -> Self {
        let unbounded = f64::from(f32::MAX);
        let high = [X_THRESHOLD * 2.0, unbounded, THETA_THRESHOLD * 2.0, unbounded].map(observe);
        Self {
            observation_space: BoxSpace::new(
                ["x", "x_dot", "theta", "theta_dot"],
                high.iter().map(|h| -h).collect(),
                high.to_vec(),
            )
            .expect("valid space"),
            action_space: ActionSpace::discrete(["push_left", "push_right"]).expect("valid space"),
            rng: SplitMix64::new(0),
            state: [0.0; 4],
            terminated: true,
        }
    }

    /// The float64 state `[x, x_dot, theta, theta_dot]`.
    pub fn state(&self) -> [f64; 4] {
        self.state
    }

    /// Puts the system in `state` (as Gymnasium's `env.unwrapped.state = …`), writing its
    /// observation.
    pub fn set_state(&mut self, state: [f64; 4], observation: &mut [f64]) {
        self.state = state;
        self.terminated = false;
        self.observe(observation);
    }

    fn observe(&self, observation: &mut [f64]) {
        for (o, s) in observation.iter_mut().zip(self.state) {
            *o = observe(s);
        }
    }
}

impl Env for CartPole {
    fn id(&self) -> &str {
        "CartPole"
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
        let state = [0; 4].map(|_| uniform(&mut self.rng, -0.05, 0.05));
        self.set_state(state, observation);
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let action = discrete(self.id(), action, 2)?;
        if self.terminated {
            return Err(EnvError::NeedsReset(self.id().into()));
        }
        let [mut x, mut x_dot, mut theta, mut theta_dot] = self.state;
        let force = if action == 1 { FORCE_MAG } else { -FORCE_MAG };
        let costheta = theta.cos();
        let sintheta = theta.sin();
        let temp = (force + POLE_MASS_LENGTH * (theta_dot * theta_dot) * sintheta) / TOTAL_MASS;
        let thetaacc = (GRAVITY * sintheta - costheta * temp)
            / (LENGTH * (4.0 / 3.0 - MASS_POLE * (costheta * costheta) / TOTAL_MASS));
        let xacc = temp - POLE_MASS_LENGTH * thetaacc * costheta / TOTAL_MASS;
        x += TAU * x_dot;
        x_dot += TAU * xacc;
        theta += TAU * theta_dot;
        theta_dot += TAU * thetaacc;
        self.state = [x, x_dot, theta, theta_dot];
        // Gymnasium's comparisons, not a range test: a NaN state does not terminate there.
        #[allow(clippy::manual_range_contains)]
        let terminated =
            x < -X_THRESHOLD || x > X_THRESHOLD || theta < -THETA_THRESHOLD || theta > THETA_THRESHOLD;
        self.terminated = terminated;
        self.observe(observation);
        Ok(Step {
            reward: 1.0,
            terminated: self.terminated,
            truncated: false,
        })
    }
}
