use crate::{Action, History};

/// Anything that chooses actions from a history: a program, a neural network, a script.
pub trait Policy {
    /// How many past observations the policy reads; rollouts keep a [`History`] of this length.
    fn window(&self) -> usize;

    /// The action to take after seeing `history`.
    fn act(&mut self, history: &History) -> Action;

    /// Called at the start of every episode; stateless policies need not override it.
    fn reset(&mut self) {}
}

impl<P: Policy + ?Sized> Policy for Box<P> {
    fn window(&self) -> usize {
        (**self).window()
    }
    fn act(&mut self, history: &History) -> Action {
        (**self).act(history)
    }
    fn reset(&mut self) {
        (**self).reset()
    }
}
