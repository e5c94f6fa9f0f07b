use super::{discrete, observe, observe_all, uniform, Classic, Physics};
use pirl_core::{Action, ActionSpace, BoxSpace, SplitMix64};

/// The valley's bounds, which both mountain cars share.
pub(super) const MIN_POSITION: f64 = -1.2;
pub(super) const MAX_POSITION: f64 = 0.6;
pub(super) const MAX_SPEED: f64 = 0.07;
const GOAL_POSITION: f64 = 0.5;
const FORCE: f64 = 0.001;
const GRAVITY: f64 = 0.0025;

/// An underpowered car in a valley (Moore, 1991), Gymnasium's `MountainCar`.
///
/// Observation: `position`, `velocity`. Actions: 0 accelerates left, 1 coasts, 2 accelerates
/// right. Reward -1 per step; the episode ends when the car reaches the flag at 0.5.
pub type MountainCar = Classic<MountainCarPhysics>;

/// The dynamics of [`MountainCar`]; the state is `[position, velocity]`.
#[derive(Clone, Copy, Debug)]
pub struct MountainCarPhysics;

impl Physics for MountainCarPhysics {
    type State = [f64; 2];
    type Control = usize;
    const NAME: &'static str = "MountainCar";

    fn spaces() -> (BoxSpace, ActionSpace) {
        let actions = ActionSpace::discrete(["left", "coast", "right"]).expect("valid space");
        (valley_observations(), actions)
    }

    fn initial_state(rng: &mut SplitMix64) -> [f64; 2] {
        [uniform(rng, -0.6, -0.4), 0.0]
    }

    fn observe(state: &[f64; 2], observation: &mut [f64]) {
        observe_all(state, observation);
    }

    fn control(action: &Action) -> Option<usize> {
        discrete(action, 3)
    }

    fn advance(state: &[f64; 2], action: usize) -> ([f64; 2], f64, bool) {
        let [mut position, mut velocity] = *state;
        velocity += (action as f64 - 1.0) * FORCE + (3.0 * position).cos() * (-GRAVITY);
        velocity = velocity.clamp(-MAX_SPEED, MAX_SPEED);
        position += velocity;
        position = position.clamp(MIN_POSITION, MAX_POSITION);
        if position == MIN_POSITION && velocity < 0.0 {
            velocity = 0.0;
        }
        let terminated = position >= GOAL_POSITION && velocity >= 0.0;
        ([position, velocity], -1.0, terminated)
    }
}

/// What both mountain cars observe: `position` and `velocity`, within the valley's bounds.
pub(super) fn valley_observations() -> BoxSpace {
    BoxSpace::new(
        ["position", "velocity"],
        vec![observe(MIN_POSITION), observe(-MAX_SPEED)],
        vec![observe(MAX_POSITION), observe(MAX_SPEED)],
    )
    .expect("valid space")
}
