use super::{observe_all, symmetric, uniform, Classic, Physics};
use pirl_core::{Action, ActionSpace, BoxSpace, SplitMix64};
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
/// Observation: `cos_theta`, `sin_theta`, `theta_dot`. Action: one `torque`, clipped to
/// [-2, 2]. Reward: minus `angle² + 0.1·theta_dot² + 0.001·torque²`. It never terminates; a time
/// limit ends it.
pub type Pendulum = Classic<PendulumPhysics>;

/// The dynamics of [`Pendulum`]; the state is `[theta, theta_dot]`.
#[derive(Clone, Copy, Debug)]
pub struct PendulumPhysics;

/// Gymnasium's `angle_normalize`: into [-π, π), with Python's floored modulo.
fn angle_normalize(x: f64) -> f64 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

impl Physics for PendulumPhysics {
    type State = [f64; 2];
    type Control = f64;
    const NAME: &'static str = "Pendulum";

    fn spaces() -> (BoxSpace, ActionSpace) {
        let observation = symmetric(&["cos_theta", "sin_theta", "theta_dot"], &[1.0, 1.0, MAX_SPEED]);
        let torque = BoxSpace::new(["torque"], vec![-MAX_TORQUE], vec![MAX_TORQUE]).expect("valid space");
        (observation, ActionSpace::Continuous(torque))
    }

    fn initial_state(rng: &mut SplitMix64) -> [f64; 2] {
        let theta = uniform(rng, -PI, PI);
        [theta, uniform(rng, -1.0, 1.0)]
    }

    fn observe(state: &[f64; 2], observation: &mut [f64]) {
        let [theta, theta_dot] = *state;
        observe_all(&[theta.cos(), theta.sin(), theta_dot], observation);
    }

    fn control(action: &Action) -> Option<f64> {
        match action {
            Action::Continuous(u) if u.len() == 1 && !u[0].is_nan() => {
                Some(u[0].clamp(-MAX_TORQUE, MAX_TORQUE))
            }
            _ => None,
        }
    }

    fn advance(state: &[f64; 2], u: f64) -> ([f64; 2], f64, bool) {
        let [th, thdot] = *state;
        let costs = angle_normalize(th).powi(2) + 0.1 * thdot.powi(2) + 0.001 * u.powi(2);
        let newthdot = thdot + (3.0 * G / (2.0 * L) * th.sin() + 3.0 / (M * L.powi(2)) * u) * DT;
        let newthdot = newthdot.clamp(-MAX_SPEED, MAX_SPEED);
        let newth = th + newthdot * DT;
        ([newth, newthdot], -costs, false)
    }
}
