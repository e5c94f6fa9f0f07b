//! Programs as policies: checked once against an environment's spaces, then run on its
//! histories through the compiled evaluator.

use crate::ast::{Expr, Program};
use crate::batch::{CompiledExpr, HistoryBatch, Workspace};
use crate::interp::EvalError;
use pirl_core::{Action, ActionSpace, BoxSpace, History, Policy, DEFAULT_WINDOW};
use thiserror::Error;

/// Why a program cannot drive an environment.
#[derive(Debug, Error, PartialEq)]
pub enum BindError {
    /// The program reads outside the environment's sensors or the history window.
    #[error(transparent)]
    Reads(#[from] EvalError),
    /// The program still has parameters: it is a template.
    #[error("the program is a template: parameter ?{0} has no value")]
    Unfilled(usize),
    /// A discrete environment needs a program whose results are all actions.
    #[error("this environment takes discrete actions 0..{actions}, so the program must be one expression whose every result is an action (as in `if … then 1 else 0`)")]
    NotDiscrete {
        /// How many actions the environment has.
        actions: usize,
    },
    /// A result names an action the environment does not have.
    #[error("the program returns action {action}, but this environment's actions are 0..{actions}")]
    ActionOutOfRange {
        /// The action written.
        action: usize,
        /// How many actions the environment has.
        actions: usize,
    },
    /// A named output is not one of the environment's action outputs.
    #[error("output `{name}` is not an action of this environment (its actions are: {known})")]
    UnknownOutput {
        /// The output's name.
        name: String,
        /// The environment's action names, comma-separated.
        known: String,
    },
    /// An unnamed output where the environment has several action outputs.
    #[error("this environment has {dims} action outputs ({known}): name each output, as in `{first} = …`")]
    NeedsNames {
        /// How many outputs the environment takes.
        dims: usize,
        /// Their names, comma-separated.
        known: String,
        /// The first of them.
        first: String,
    },
}

/// A program ready to act in one environment.
#[derive(Clone, Debug)]
pub struct ProgramPolicy {
    /// Each output's channel in the action vector and its compiled expression.
    outputs: Vec<(usize, CompiledExpr)>,
    /// `None` for a discrete policy, else the number of action outputs.
    continuous: Option<usize>,
    window: usize,
    batch: HistoryBatch,
    workspace: Workspace,
}

impl ProgramPolicy {
    /// Checks `program` against an environment's spaces and compiles it. The history window is
    /// the program header's, or [`DEFAULT_WINDOW`].
    pub fn new(program: &Program, observation: &BoxSpace, actions: &ActionSpace) -> Result<Self, BindError> {
        let window = program.header.window.unwrap_or(DEFAULT_WINDOW);
        for output in &program.outputs {
            let params = output.body.param_count();
            if params > 0 {
                return Err(BindError::Unfilled(params - 1));
            }
        }
        let compile = |body: &Expr| CompiledExpr::new(body, observation.names(), window);
        let (outputs, continuous) = match actions {
            ActionSpace::Discrete { names } => {
                if !program.is_discrete() {
                    return Err(BindError::NotDiscrete { actions: names.len() });
                }
                let body = &program.outputs[0].body;
                if let Some(action) = largest_action(body).filter(|&a| a >= names.len()) {
                    return Err(BindError::ActionOutOfRange {
                        action,
                        actions: names.len(),
                    });
                }
                (vec![(0, compile(body)?)], None)
            }
            ActionSpace::Continuous(space) => {
                let known = space.names().join(", ");
                let mut outputs = Vec::new();
                for output in &program.outputs {
                    let channel = match &output.name {
                        Some(name) => space.index_of(name).ok_or_else(|| BindError::UnknownOutput {
                            name: name.clone(),
                            known: known.clone(),
                        })?,
                        None if space.dim() == 1 => 0,
                        None => {
                            return Err(BindError::NeedsNames {
                                dims: space.dim(),
                                known,
                                first: space.names()[0].clone(),
                            })
                        }
                    };
                    outputs.push((channel, compile(&output.body)?));
                }
                (outputs, Some(space.dim()))
            }
        };
        Ok(Self {
            outputs,
            continuous,
            window,
            batch: HistoryBatch::new(observation.dim(), window),
            workspace: Workspace::new(),
        })
    }
}

fn largest_action(expr: &Expr) -> Option<usize> {
    let mut largest = None;
    expr.visit(&mut |node| {
        if let crate::ast::Node::Expr(Expr::Action(k)) = node {
            largest = largest.max(Some(*k));
        }
    });
    largest
}

impl Policy for ProgramPolicy {
    fn window(&self) -> usize {
        self.window
    }

    fn act(&mut self, history: &History) -> Action {
        self.batch.clear();
        self.batch.push(history);
        let mut value = [0.0];
        match self.continuous {
            None => {
                let (_, expr) = &self.outputs[0];
                expr.eval(&self.batch, &[], &mut self.workspace, &mut value);
                Action::Discrete(value[0] as usize)
            }
            Some(dims) => {
                let mut action = vec![0.0; dims];
                for (channel, expr) in &self.outputs {
                    expr.eval(&self.batch, &[], &mut self.workspace, &mut value);
                    action[*channel] = value[0];
                }
                Action::Continuous(action)
            }
        }
    }
}
