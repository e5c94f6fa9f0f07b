use super::{discrete, observe_all, symmetric, uniform, Classic, Physics};
use pirl_core::{Action, ActionSpace, BoxSpace, SplitMix64};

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
/// the step that ends the episode (pole beyond 12°, cart beyond 2.4). Explicit Euler steps.
pub type CartPole = Classic<CartPolePhysics>;

/// The dynamics of [`CartPole`]; the state is `[x, x_dot, theta, theta_dot]`.
#[derive(Clone, Copy, Debug)]
pub struct CartPolePhysics;

impl Physics for CartPolePhysics {
    type State = [f64; 4];
    type Control = usize;
    const NAME: &'static str = "CartPole";

    fn spaces() -> (BoxSpace, ActionSpace) {
        let unbounded = f64::from(f32::MAX);
        let observation = symmetric(
            &["x", "x_dot", "theta", "theta_dot"],
            &[X_THRESHOLD * 2.0, unbounded, THETA_THRESHOLD * 2.0, unbounded],
        );
        let actions = ActionSpace::discrete(["push_left", "push_right"]).expect("valid space");
        (observation, actions)
    }

    fn initial_state(rng: &mut SplitMix64) -> [f64; 4] {
        [0; 4].map(|_| uniform(rng, -0.05, 0.05))
    }

    fn observe(state: &[f64; 4], observation: &mut [f64]) {
        observe_all(state, observation);
    }

    fn control(action: &Action) -> Option<usize> {
        discrete(action, 2)
    }

    fn advance(state: &[f64; 4], action: usize) -> ([f64; 4], f64, bool) {
        let [mut x, mut x_dot, mut theta, mut theta_dot] = *state;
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
        // Gymnasium's comparisons, not a range test: a NaN state does not terminate there.
        #[allow(clippy::manual_range_contains)]
        let terminated =
            x < -X_THRESHOLD || x > X_THRESHOLD || theta < -THETA_THRESHOLD || theta > THETA_THRESHOLD;
        ([x, x_dot, theta, theta_dot], 1.0, terminated)
    }
}
