//! The environment a residual learns in: the task with its program acting, the learner's
//! action a bounded correction on top.
//!
//! A step of [`ResidualEnv`] takes a unit action `u` in [-1, 1]^d, acts in the task with the
//! mixed action ([`crate::mixed`]'s `clip(clip(program) + bound * u)`), and observes the task's
//! observation followed by the program's next action, so that an off-the-shelf TD3 learns the
//! residual with the program fixed. Its reward is the task's less `penalty * mean(u²)`: the
//! regulariser that keeps the residual small, on top of the trust region `bound` already is.

use crate::mixed::{mix, residual_input};
use crate::PropelError;
use pirl_core::{Action, ActionSpace, BoxSpace, Env, EnvError, EnvFactory, History, Policy, Step};
use pirl_lang::{Program, ProgramPolicy};
use std::sync::Arc;

/// Environments of a task with a program acting in them and a residual to learn: an
/// [`EnvFactory`], as trainers take.
#[derive(Clone)]
pub struct ResidualFactory {
    task: Arc<dyn EnvFactory + Send>,
    program: Program,
    bound: Vec<f64>,
    penalty: f64,
    id: String,
}

impl ResidualFactory {
    /// `task`'s environments with `program` acting, a residual moving each action output by at
    /// most `bound`, and `penalty` on its mean squared unit action. Fails if the program does
    /// not drive the task, or if the task's actions are not continuous.
    pub fn new(
        task: Arc<dyn EnvFactory + Send>,
        program: Program,
        bound: Vec<f64>,
        penalty: f64,
    ) -> Result<Self, PropelError> {
        // Binding once checks the program against the task before any environment is made.
        let probe = task.make();
        ProgramPolicy::new(&program, probe.observation_space(), probe.action_space())?;
        if !matches!(probe.action_space(), ActionSpace::Continuous(space) if space.dim() == bound.len()) {
            return Err(PropelError::Unsuitable(format!(
                "a residual on {} needs continuous actions and one bound per output ({} given)",
                task.id(),
                bound.len()
            )));
        }
        let id = format!("{} with a residual", task.id());
        Ok(Self {
            task,
            program,
            bound,
            penalty,
            id,
        })
    }

    /// The same environments without the penalty: what the mixed policy scores in the task.
    pub fn unpenalised(&self) -> Self {
        Self {
            penalty: 0.0,
            ..self.clone()
        }
    }
}

impl EnvFactory for ResidualFactory {
    fn id(&self) -> &str {
        &self.id
    }

    fn make(&self) -> Box<dyn Env> {
        let task = self.task.make();
        let ActionSpace::Continuous(actions) = task.action_space().clone() else {
            unreachable!("the factory was made for continuous actions");
        };
        let observed = task.observation_space();
        let names = observed
            .names()
            .iter()
            .cloned()
            .chain(actions.names().iter().map(|n| format!("program_{n}")));
        let low = [observed.low(), actions.low()].concat();
        let high = [observed.high(), actions.high()].concat();
        let observation =
            BoxSpace::new(names, low, high).expect("the task's names with a prefix stay unique");
        let unit = BoxSpace::new(
            actions.names().iter().cloned(),
            vec![-1.0; actions.dim()],
            vec![1.0; actions.dim()],
        )
        .expect("the task's action names");
        let program = ProgramPolicy::new(&self.program, task.observation_space(), task.action_space())
            .expect("checked when the factory was made");
        let window = program.window();
        Box::new(ResidualEnv {
            id: self.id.clone(),
            history: History::new(observed.dim(), window),
            task_observation: vec![0.0; observed.dim()],
            program_action: Vec::new(),
            task,
            program,
            actions,
            observation,
            unit: ActionSpace::Continuous(unit),
            bound: self.bound.clone(),
            penalty: self.penalty,
        })
    }

    fn max_steps(&self) -> usize {
        self.task.max_steps()
    }

    fn max_return(&self) -> Option<f64> {
        self.task.max_return()
    }
}

/// One environment of a [`ResidualFactory`].
pub struct ResidualEnv {
    id: String,
    task: Box<dyn Env>,
    program: ProgramPolicy,
    history: History,
    task_observation: Vec<f64>,
    program_action: Vec<f64>,
    actions: BoxSpace,
    observation: BoxSpace,
    unit: ActionSpace,
    bound: Vec<f64>,
    penalty: f64,
}

impl ResidualEnv {
    /// Asks the program for its action on the history so far and writes the observation.
    fn observe(&mut self, observation: &mut [f64]) {
        let Action::Continuous(own) = self.program.act(&self.history) else {
            unreachable!("a program bound to continuous actions gives continuous ones");
        };
        self.program_action = own;
        residual_input(
            &self.task_observation,
            &self.program_action,
            &self.actions,
            observation,
        );
    }
}

impl Env for ResidualEnv {
    fn id(&self) -> &str {
        &self.id
    }

    fn observation_space(&self) -> &BoxSpace {
        &self.observation
    }

    fn action_space(&self) -> &ActionSpace {
        &self.unit
    }

    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
        self.task.reset(seed, &mut self.task_observation);
        self.history.reset(&self.task_observation);
        self.program.reset();
        self.observe(observation);
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let unit = match action {
            Action::Continuous(unit) if self.unit.contains(action) => unit,
            _ => {
                return Err(EnvError::InvalidAction {
                    env: self.id.clone(),
                    action: action.clone(),
                })
            }
        };
        let mixed = mix(&self.program_action, unit, &self.bound, &self.actions);
        let step = self
            .task
            .step(&Action::Continuous(mixed), &mut self.task_observation)?;
        let size = unit.iter().map(|u| u * u).sum::<f64>() / unit.len().max(1) as f64;
        self.history.push(&self.task_observation);
        self.observe(observation);
        Ok(Step {
            reward: step.reward - self.penalty * size,
            ..step
        })
    }
}
