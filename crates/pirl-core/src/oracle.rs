//! What a program search imitates.

use crate::{Action, History};

/// The teacher a search imitates: a trained network, a controller written by hand, any closure
/// from a history to an action. It acts on the same histories programs read (a network reads
/// only the latest observation, `history.latest()`).
///
/// Any `FnMut(&History) -> Action` is an oracle:
///
/// ```
/// use pirl_core::{Action, History, Oracle};
/// // Push the cart towards where the pole leans.
/// let mut lean = |h: &History| Action::Discrete(usize::from(h.latest()[2] > 0.0));
/// let mut history = History::new(4, 1);
/// history.reset(&[0.0, 0.0, 0.05, 0.0]);
/// assert_eq!(lean.act(&history), Action::Discrete(1));
/// assert_eq!(lean.action_values(&history), None);
/// ```
pub trait Oracle {
    /// The action the oracle takes after seeing `history`.
    fn act(&mut self, history: &History) -> Action;

    /// For discrete actions, the value of each action after `history` (a Q-network's
    /// estimates), if the oracle has them: a search can then weigh a mismatch by what it
    /// costs. `None` by default.
    fn action_values(&mut self, _history: &History) -> Option<Vec<f32>> {
        None
    }
}

impl<F: FnMut(&History) -> Action> Oracle for F {
    fn act(&mut self, history: &History) -> Action {
        self(history)
    }
}
