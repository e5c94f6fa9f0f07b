use super::{discrete, observe, observe_all, symmetric, uniform, Classic, Physics};
use pirl_core::{Action, ActionSpace, BoxSpace, SplitMix64};
use std::f64::consts::PI;

const LINK_LENGTH_1: f64 = 1.0;
const LINK_MASS_1: f64 = 1.0;
const LINK_MASS_2: f64 = 1.0;
const LINK_COM_POS_1: f64 = 0.5;
const LINK_COM_POS_2: f64 = 0.5;
const LINK_MOI: f64 = 1.0;
const MAX_VEL_1: f64 = 4.0 * PI;
const MAX_VEL_2: f64 = 9.0 * PI;
const AVAIL_TORQUE: [f64; 3] = [-1.0, 0.0, 1.0];
const DT: f64 = 0.2;
const G: f64 = 9.8;

/// A two-link pendulum actuated at the elbow (Sutton, 1996; Geramifard et al., 2015),
/// Gymnasium's `Acrobot` with its "book" dynamics and 4th-order Runge–Kutta steps.
///
/// Observation: `cos1`, `sin1`, `cos2`, `sin2` of the two joint angles, and the angular
/// velocities `dtheta1`, `dtheta2`. Actions: torque -1, 0, +1 on the elbow. Reward -1 per step
/// until the tip swings above the bar (reward 0 on that step).
pub type Acrobot = Classic<AcrobotPhysics>;

/// The dynamics of [`Acrobot`]; the state is `[theta1, theta2, dtheta1, dtheta2]`.
#[derive(Clone, Copy, Debug)]
pub struct AcrobotPhysics;

/// The time derivative of `[theta1, theta2, dtheta1, dtheta2, torque]`.
fn dsdt(s: [f64; 5]) -> [f64; 5] {
    let (m1, m2, l1, lc1, lc2, i1, i2) = (
        LINK_MASS_1,
        LINK_MASS_2,
        LINK_LENGTH_1,
        LINK_COM_POS_1,
        LINK_COM_POS_2,
        LINK_MOI,
        LINK_MOI,
    );
    let [theta1, theta2, dtheta1, dtheta2, a] = s;
    let d1 = m1 * lc1.powi(2) + m2 * (l1.powi(2) + lc2.powi(2) + 2.0 * l1 * lc2 * theta2.cos()) + i1 + i2;
    let d2 = m2 * (lc2.powi(2) + l1 * lc2 * theta2.cos()) + i2;
    let phi2 = m2 * lc2 * G * (theta1 + theta2 - PI / 2.0).cos();
    let phi1 = -m2 * l1 * lc2 * dtheta2.powi(2) * theta2.sin()
        - 2.0 * m2 * l1 * lc2 * dtheta2 * dtheta1 * theta2.sin()
        + (m1 * lc1 + m2 * l1) * G * (theta1 - PI / 2.0).cos()
        + phi2;
    let ddtheta2 = (a + d2 / d1 * phi1 - m2 * l1 * lc2 * dtheta1.powi(2) * theta2.sin() - phi2)
        / (m2 * lc2.powi(2) + i2 - d2.powi(2) / d1);
    let ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
    [dtheta1, dtheta2, ddtheta1, ddtheta2, 0.0]
}

/// One Runge–Kutta step of length `dt`, in Gymnasium's order of operations.
fn rk4(y0: [f64; 5], dt: f64) -> [f64; 5] {
    let add = |y: [f64; 5], h: f64, k: [f64; 5]| std::array::from_fn(|i| y[i] + h * k[i]);
    let dt2 = dt / 2.0;
    let k1 = dsdt(y0);
    let k2 = dsdt(add(y0, dt2, k1));
    let k3 = dsdt(add(y0, dt2, k2));
    let k4 = dsdt(add(y0, dt, k3));
    std::array::from_fn(|i| y0[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// Gymnasium's `wrap`: shifts `x` by whole periods into [low, high].
fn wrap(mut x: f64, low: f64, high: f64) -> f64 {
    let diff = high - low;
    while x > high {
        x -= diff;
    }
    while x < low {
        x += diff;
    }
    x
}

impl Physics for AcrobotPhysics {
    type State = [f64; 4];
    type Control = usize;
    const NAME: &'static str = "Acrobot";

    fn spaces() -> (BoxSpace, ActionSpace) {
        let observation = symmetric(
            &["cos1", "sin1", "cos2", "sin2", "dtheta1", "dtheta2"],
            &[1.0, 1.0, 1.0, 1.0, MAX_VEL_1, MAX_VEL_2],
        );
        let actions =
            ActionSpace::discrete(["torque_minus", "no_torque", "torque_plus"]).expect("valid space");
        (observation, actions)
    }

    fn initial_state(rng: &mut SplitMix64) -> [f64; 4] {
        // Gymnasium draws the initial state as float32.
        [0; 4].map(|_| observe(uniform(rng, -0.1, 0.1)))
    }

    fn observe(state: &[f64; 4], observation: &mut [f64]) {
        let [t1, t2, d1, d2] = *state;
        observe_all(&[t1.cos(), t1.sin(), t2.cos(), t2.sin(), d1, d2], observation);
    }

    fn control(action: &Action) -> Option<usize> {
        discrete(action, 3)
    }

    fn advance(state: &[f64; 4], action: usize) -> ([f64; 4], f64, bool) {
        let [t1, t2, d1, d2] = *state;
        let ns = rk4([t1, t2, d1, d2, AVAIL_TORQUE[action]], DT);
        let state = [
            wrap(ns[0], -PI, PI),
            wrap(ns[1], -PI, PI),
            ns[2].clamp(-MAX_VEL_1, MAX_VEL_1),
            ns[3].clamp(-MAX_VEL_2, MAX_VEL_2),
        ];
        let terminated = -state[0].cos() - (state[1] + state[0]).cos() > 1.0;
        (state, if terminated { 0.0 } else { -1.0 }, terminated)
    }
}
