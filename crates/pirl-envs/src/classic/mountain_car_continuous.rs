use super::mountain_car::{valley_observations, MAX_POSITION, MAX_SPEED, MIN_POSITION};
use super::{observe, uniform, Classic, Physics};
use pirl_core::{Action, ActionSpace, BoxSpace, SplitMix64};

const MIN_ACTION: f64 = -1.0;
const MAX_ACTION: f64 = 1.0;
const GOAL_POSITION: f64 = 0.45;
const POWER: f64 = 0.0015;

/// The mountain car with a continuous throttle, Gymnasium's `MountainCarContinuous`.
///
/// Observation: `position`, `velocity`. Action: one `force` in [-1, 1] (clipped). Reward
/// +100 on reaching the flag at 0.45, minus `0.1·force²` every step.
///
/// Gymnasium keeps this task's state in float32 after the first step (its reset draws it in
/// float64), and NumPy 2 computes with float32 wherever a float32 meets a Python float: the
/// step below follows the same arithmetic value by value ([`Num`]), so that trajectories agree
/// exactly, not only to float32's precision.
pub type MountainCarContinuous = Classic<MountainCarContinuousPhysics>;

/// The dynamics of [`MountainCarContinuous`].
#[derive(Clone, Copy, Debug)]
pub struct MountainCarContinuousPhysics;

/// The state `[position, velocity]`, and whether Gymnasium holds it in float32 (after a
/// step) or float64 (after a reset, or as a replay puts it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContinuousCarState {
    values: [f64; 2],
    float32: bool,
}

impl ContinuousCarState {
    /// A float64 state, as Gymnasium's reset leaves it.
    pub fn new(position: f64, velocity: f64) -> Self {
        Self {
            values: [position, velocity],
            float32: false,
        }
    }

    fn component(&self, i: usize) -> Num {
        if self.float32 {
            Num::Single(self.values[i] as f32)
        } else {
            Num::Double(self.values[i])
        }
    }
}

impl AsRef<[f64]> for ContinuousCarState {
    fn as_ref(&self) -> &[f64] {
        &self.values
    }
}

impl TryFrom<&[f64]> for ContinuousCarState {
    type Error = std::array::TryFromSliceError;

    /// A float64 state from its two values.
    fn try_from(values: &[f64]) -> Result<Self, Self::Error> {
        let [position, velocity] = <[f64; 2]>::try_from(values)?;
        Ok(Self::new(position, velocity))
    }
}

/// A number as NumPy 2 holds it in Gymnasium's step: a `float32` or `float64` scalar, or a
/// Python `float` (which NumPy converts to the other operand's type: NEP 50's "weak" scalar).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Num {
    Single(f32),
    Double(f64),
    Python(f64),
}

impl Num {
    fn value(self) -> f64 {
        match self {
            Self::Single(v) => f64::from(v),
            Self::Double(v) | Self::Python(v) => v,
        }
    }

    /// Whether NumPy computes `self ∘ other` in float32: a float32 met by a float32 or a
    /// Python float.
    fn single_with(self, other: Num) -> bool {
        use Num::*;
        matches!(
            (self, other),
            (Single(_), Single(_) | Python(_)) | (Python(_), Single(_))
        )
    }

    /// `self ∘ other` in the type NumPy computes it in.
    fn combine(self, other: Num, op: impl Fn(f64, f64) -> f64, op32: impl Fn(f32, f32) -> f32) -> Num {
        let (a, b) = (self.value(), other.value());
        match (self, other) {
            _ if self.single_with(other) => Num::Single(op32(a as f32, b as f32)),
            (Num::Python(_), Num::Python(_)) => Num::Python(op(a, b)),
            _ => Num::Double(op(a, b)),
        }
    }

    fn add(self, other: Num) -> Num {
        self.combine(other, |x, y| x + y, |x, y| x + y)
    }

    fn sub(self, other: Num) -> Num {
        self.combine(other, |x, y| x - y, |x, y| x - y)
    }

    fn mul(self, other: Num) -> Num {
        self.combine(other, |x, y| x * y, |x, y| x * y)
    }

    /// `self` and `other` in the type NumPy compares them in.
    fn compared(self, other: Num) -> (f64, f64) {
        let (a, b) = (self.value(), other.value());
        if self.single_with(other) {
            (f64::from(a as f32), f64::from(b as f32))
        } else {
            (a, b)
        }
    }

    fn gt(self, other: Num) -> bool {
        let (a, b) = self.compared(other);
        a > b
    }

    fn ge(self, other: Num) -> bool {
        let (a, b) = self.compared(other);
        a >= b
    }

    fn eq(self, other: Num) -> bool {
        let (a, b) = self.compared(other);
        a == b
    }
}

impl Physics for MountainCarContinuousPhysics {
    type State = ContinuousCarState;
    /// The force, as the float32 a Gymnasium agent acts with.
    type Control = f32;
    const NAME: &'static str = "MountainCarContinuous";

    fn spaces() -> (BoxSpace, ActionSpace) {
        let force = BoxSpace::new(["force"], vec![MIN_ACTION], vec![MAX_ACTION]).expect("valid space");
        (valley_observations(), ActionSpace::Continuous(force))
    }

    fn initial_state(rng: &mut SplitMix64) -> ContinuousCarState {
        ContinuousCarState::new(uniform(rng, -0.6, -0.4), 0.0)
    }

    fn observe(state: &ContinuousCarState, observation: &mut [f64]) {
        for (o, v) in observation.iter_mut().zip(state.values) {
            *o = observe(v);
        }
    }

    fn control(action: &Action) -> Option<f32> {
        match action {
            Action::Continuous(u) if u.len() == 1 && !u[0].is_nan() => Some(u[0] as f32),
            _ => None,
        }
    }

    fn advance(state: &ContinuousCarState, action: f32) -> (ContinuousCarState, f64, bool) {
        use Num::Python;
        let mut position = state.component(0);
        let mut velocity = state.component(1);
        let action = Num::Single(action);
        // `min(max(action[0], min_action), max_action)`: Python's builtins hand back the
        // bound itself, a Python float, when they clip.
        let mut force = action;
        if Python(MIN_ACTION).gt(force) {
            force = Python(MIN_ACTION);
        }
        if force.gt(Python(MAX_ACTION)) {
            force = Python(MAX_ACTION);
        }
        let pull = Python(0.0025 * (Python(3.0).mul(position).value()).cos());
        velocity = velocity.add(force.mul(Python(POWER)).sub(pull));
        if velocity.gt(Python(MAX_SPEED)) {
            velocity = Python(MAX_SPEED);
        }
        if Python(-MAX_SPEED).gt(velocity) {
            velocity = Python(-MAX_SPEED);
        }
        position = position.add(velocity);
        if position.gt(Python(MAX_POSITION)) {
            position = Python(MAX_POSITION);
        }
        if Python(MIN_POSITION).gt(position) {
            position = Python(MIN_POSITION);
        }
        if position.eq(Python(MIN_POSITION)) && Python(0.0).gt(velocity) {
            velocity = Python(0.0);
        }
        let terminated = position.ge(Python(GOAL_POSITION)) && velocity.ge(Python(0.0));
        let bonus = if terminated { 100.0 } else { 0.0 };
        let reward = bonus - action.value().powi(2) * 0.1;
        let next = ContinuousCarState {
            values: [
                f64::from(position.value() as f32),
                f64::from(velocity.value() as f32),
            ],
            float32: true,
        };
        (next, reward, terminated)
    }
}
