//! The mixed policy: a program plus a neural residual on it.
//!
//! For continuous actions the residual is an actor that reads the observation and the
//! program's action and adds at most `bound` to each output, the sum clipped to the action
//! space: `action = clip(clip(program(history)) + bound * f(obs, program action))`. For discrete
//! actions it is a Q-network that overrules the program only where it values another action
//! more than the program's by more than `gap`. With no residual ([`Residual::Zero`]) the mixed
//! policy acts exactly as its program.

use pirl_core::{Action, ActionSpace, BoxSpace, History, Oracle, Policy};
use pirl_lang::{BindError, Program, ProgramPolicy};
use pirl_neural::{Activations, Actor, NeuralPolicy, QNetwork};

/// What a mixed policy adds to its program.
#[derive(Clone, Debug, PartialEq)]
pub enum Residual {
    /// Nothing: the program alone.
    Zero,
    /// An actor over the observation followed by the program's (clipped) action, whose unit
    /// outputs are scaled by `bound`, one bound per action output.
    Actor {
        /// The actor, acting in [-1, 1] per output.
        actor: Actor,
        /// How far it may move each output.
        bound: Vec<f64>,
    },
    /// A Q-network that chooses its own greedy action instead of the program's where that
    /// action's value exceeds the program's action's by more than `gap`.
    Q {
        /// The Q-network.
        q: QNetwork,
        /// The value gap the program's choice is kept within.
        gap: f32,
    },
}

/// A program and a residual acting together, as a [`Policy`] and as the [`Oracle`] a
/// projection imitates. Its window is the program's.
#[derive(Clone, Debug)]
pub struct MixedPolicy {
    program: ProgramPolicy,
    residual: Residual,
    actions: ActionSpace,
    q: Option<NeuralPolicy>,
    input: Vec<f64>,
    unit_input: Vec<f32>,
    acts: Activations,
}

impl MixedPolicy {
    /// `program` plus `residual` in an environment of `observation` and `actions`.
    pub fn new(
        program: &Program,
        residual: Residual,
        observation: &BoxSpace,
        actions: &ActionSpace,
    ) -> Result<Self, BindError> {
        let q = match &residual {
            Residual::Q { q, .. } => Some(NeuralPolicy::from(q.clone())),
            _ => None,
        };
        Ok(Self {
            program: ProgramPolicy::new(program, observation, actions)?,
            residual,
            actions: actions.clone(),
            q,
            input: Vec::new(),
            unit_input: Vec::new(),
            acts: Activations::default(),
        })
    }

    /// The residual.
    pub fn residual(&self) -> &Residual {
        &self.residual
    }
}

/// The observation followed by the program's action clipped to `space`, into `out` (as long
/// as both): what a residual actor reads.
pub(crate) fn residual_input(observation: &[f64], program_action: &[f64], space: &BoxSpace, out: &mut [f64]) {
    let (head, tail) = out.split_at_mut(observation.len());
    head.copy_from_slice(observation);
    tail.iter_mut()
        .zip(clipped(program_action, space))
        .for_each(|(o, a)| *o = a);
}

/// The program's action moved by `unit * bound`, each output clipped to `space` before and after.
pub(crate) fn mix(program_action: &[f64], unit: &[f64], bound: &[f64], space: &BoxSpace) -> Vec<f64> {
    let moved: Vec<f64> = clipped(program_action, space)
        .zip(unit.iter().zip(bound))
        .map(|(a, (u, b))| a + u.clamp(-1.0, 1.0) * b)
        .collect();
    clipped(&moved, space).collect()
}

fn clipped<'a>(action: &'a [f64], space: &'a BoxSpace) -> impl Iterator<Item = f64> + 'a {
    action
        .iter()
        .zip(space.low().iter().zip(space.high()))
        .map(|(a, (lo, hi))| a.clamp(*lo, *hi))
}

impl Policy for MixedPolicy {
    fn window(&self) -> usize {
        self.program.window()
    }

    fn act(&mut self, history: &History) -> Action {
        let own = self.program.act(history);
        match (&self.residual, own, &self.actions) {
            (Residual::Zero, own, _) => own,
            (Residual::Actor { actor, bound }, Action::Continuous(own), ActionSpace::Continuous(space)) => {
                self.input.resize(history.latest().len() + own.len(), 0.0);
                residual_input(history.latest(), &own, space, &mut self.input);
                self.unit_input.resize(actor.net.inputs(), 0.0);
                actor.normalizer.apply(&self.input, &mut self.unit_input);
                actor.net.forward(&self.unit_input, 1, &mut self.acts);
                let unit: Vec<f64> = self.acts.output().iter().map(|u| f64::from(*u)).collect();
                Action::Continuous(mix(&own, &unit, bound, space))
            }
            (Residual::Q { gap, .. }, Action::Discrete(own), _) => {
                let q = self.q.as_mut().expect("a Q residual keeps its network");
                let values = q.q_values(history).expect("a Q-network has values");
                let greedy = (0..values.len())
                    .reduce(|best, k| if values[k] > values[best] { k } else { best })
                    .unwrap_or(own);
                let kept = values.get(own).is_some_and(|v| values[greedy] - v <= *gap);
                Action::Discrete(if kept { own } else { greedy })
            }
            // A residual of the other kind than the actions (ruled out by the loop that makes
            // them) leaves the program's action as it is.
            (_, own, _) => own,
        }
    }

    fn reset(&mut self) {
        self.program.reset();
    }
}

/// The mixed policy labels a projection's histories: its action, and a Q residual's values.
impl Oracle for MixedPolicy {
    fn act(&mut self, history: &History) -> Action {
        Policy::act(self, history)
    }

    fn action_values(&mut self, history: &History) -> Option<Vec<f32>> {
        self.q.as_mut()?.q_values(history).map(<[f32]>::to_vec)
    }
}
