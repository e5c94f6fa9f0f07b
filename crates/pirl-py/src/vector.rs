//! Many environments stepped together, across threads: what `pirl.PirlVectorEnv` wraps.
//! Episodes restart as Gymnasium's vector environments restart them by default (its
//! `AutoresetMode.NEXT_STEP`): the step after an episode ends resets that environment, with a
//! reward of 0 and neither flag set.

use crate::env::{float32_observations, read_action, Holder};
use crate::errors::{pirl_error, StepError};
use crate::options::env_spec;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pirl_core::{Action, ActionSpace, EnvError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use std::sync::Mutex;

/// Roughly what one step costs on one core (ns), as `pirl bench` measures it: a race's step
/// is worth spreading over threads even for two environments, a classic task's only for
/// thousands.
fn step_cost_ns(id: &str) -> usize {
    match id {
        "Racing-v0" => 20_000,
        "Acrobot-v1" => 500,
        _ => 50,
    }
}

/// The most environments one vector holds: far past what a machine steps usefully, and short
/// of exhausting its memory.
const MAX_ENVS: usize = 100_000;

/// Below this much work per step (ns), handing environments to threads costs more than it saves.
const PARALLEL_WORK_NS: usize = 50_000;

/// One environment of the vector, with its own observation.
struct Slot {
    holder: Holder,
    observation: Vec<f64>,
    /// Its episode ended at the last step: the next step resets it.
    ended: bool,
}

impl Slot {
    /// The step the vector takes in this environment: `action`, or a reset if its episode ended.
    fn advance(&mut self, action: &Action) -> Result<(f64, bool, bool), EnvError> {
        if self.ended {
            self.holder.env().reset(None, &mut self.observation);
            self.ended = false;
            return Ok((0.0, false, false));
        }
        let step = self.holder.env().step(action, &mut self.observation)?;
        self.ended = step.done();
        Ok((step.reward, step.terminated, step.truncated))
    }
}

/// `num_envs` environments of one id and options.
#[pyclass(module = "pirl._pirl")]
pub struct NativeVecEnv {
    id: &'static str,
    float32: bool,
    dim: usize,
    actions: ActionSpace,
    parallel: bool,
    /// The environments, and whether `reset` has been called.
    state: Mutex<(Vec<Slot>, bool)>,
}

#[pymethods]
impl NativeVecEnv {
    /// `num_envs` environments `id` with `options`, as `NativeEnv` takes them.
    #[new]
    #[pyo3(signature = (id, num_envs, **options))]
    fn new(id: &str, num_envs: usize, options: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        if !(1..=MAX_ENVS).contains(&num_envs) {
            return Err(pirl_error(format!(
                "`num_envs` must be a whole number from 1 to {MAX_ENVS}"
            )));
        }
        let spec = env_spec(id, options)?;
        let slots: Vec<Slot> = (0..num_envs)
            .map(|_| {
                let mut holder = Holder::new(&spec);
                let dim = holder.env().observation_space().dim();
                Slot {
                    holder,
                    observation: vec![0.0; dim],
                    ended: false,
                }
            })
            .collect();
        let mut first = Holder::new(&spec);
        Ok(Self {
            id: spec.id(),
            float32: float32_observations(spec.id()),
            dim: first.env().observation_space().dim(),
            actions: first.env().action_space().clone(),
            parallel: num_envs * step_cost_ns(spec.id()) >= PARALLEL_WORK_NS,
            state: Mutex::new((slots, false)),
        })
    }

    /// How many environments.
    #[getter]
    fn num_envs(&self) -> PyResult<usize> {
        Ok(self.lock()?.0.len())
    }

    /// Whether steps are spread over threads (decided by the work a step is).
    #[getter]
    fn parallel(&self) -> bool {
        self.parallel
    }

    /// Resets every environment, environment `i` with `seed + i` (as Gymnasium's vector
    /// environments seed them), or each continuing its own generator; returns the observations,
    /// one row per environment.
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(&self, py: Python<'py>, seed: Option<u64>) -> PyResult<Bound<'py, PyAny>> {
        let mut state = self.lock()?;
        let (slots, started) = &mut *state;
        let parallel = self.parallel;
        py.detach(|| {
            let reset = |(i, slot): (usize, &mut Slot)| {
                let seed = seed.map(|s| s.wrapping_add(i as u64));
                slot.holder.env().reset(seed, &mut slot.observation);
                slot.ended = false;
            };
            if parallel {
                slots.par_iter_mut().enumerate().for_each(reset);
            } else {
                slots.iter_mut().enumerate().for_each(reset);
            }
        });
        *started = true;
        self.observations(py, slots)
    }

    /// Steps every environment with its row of `actions` (a whole number each for a discrete
    /// space, one row of floats each for a continuous one); returns the observations, rewards,
    /// and the terminated and truncated flags.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<bool>>,
    )> {
        let mut state = self.lock()?;
        let (slots, started) = &mut *state;
        if !*started {
            return Err(StepError::new_err(format!("{}: call reset before step", self.id)));
        }
        let actions = self.read_actions(py, actions, slots.len())?;
        let parallel = self.parallel;
        let outcomes: Vec<Result<(f64, bool, bool), EnvError>> = py.detach(|| {
            if parallel {
                slots
                    .par_iter_mut()
                    .zip(&actions)
                    .map(|(slot, a)| slot.advance(a))
                    .collect()
            } else {
                slots
                    .iter_mut()
                    .zip(&actions)
                    .map(|(slot, a)| slot.advance(a))
                    .collect()
            }
        });
        let mut rewards = Vec::with_capacity(slots.len());
        let mut terminated = Vec::with_capacity(slots.len());
        let mut truncated = Vec::with_capacity(slots.len());
        for (i, outcome) in outcomes.into_iter().enumerate() {
            let (reward, term, trunc) =
                outcome.map_err(|e| StepError::new_err(format!("environment {i}: {e}")))?;
            rewards.push(reward);
            terminated.push(term);
            truncated.push(trunc);
        }
        Ok((
            self.observations(py, slots)?,
            PyArray1::from_vec(py, rewards),
            PyArray1::from_vec(py, terminated),
            PyArray1::from_vec(py, truncated),
        ))
    }
}

impl NativeVecEnv {
    /// One action per environment, each checked against the action space: from a NumPy array
    /// of the package's dtypes (int64 actions, float64 rows) read in place, or from any
    /// sequence of actions.
    fn read_actions(&self, py: Python<'_>, actions: &Bound<'_, PyAny>, envs: usize) -> PyResult<Vec<Action>> {
        let count = |n: usize| {
            if n == envs {
                Ok(())
            } else {
                Err(StepError::new_err(format!(
                    "{n} actions for {envs} environments: give one per environment"
                )))
            }
        };
        match &self.actions {
            ActionSpace::Discrete { names } => {
                if let Ok(array) = actions.cast::<PyArray1<i64>>() {
                    let array = array.readonly();
                    let values = array.as_slice()?;
                    count(values.len())?;
                    return values
                        .iter()
                        .enumerate()
                        .map(|(i, &a)| {
                            usize::try_from(a)
                                .ok()
                                .filter(|&a| a < names.len())
                                .map(Action::Discrete)
                                .ok_or_else(|| {
                                    StepError::new_err(format!(
                                        "environment {i}: action {a} is not one of 0..{}",
                                        names.len()
                                    ))
                                })
                        })
                        .collect();
                }
            }
            ActionSpace::Continuous(space) => {
                if let Ok(array) = actions.cast::<PyArray2<f64>>() {
                    let array = array.readonly();
                    let view = array.as_array();
                    count(view.nrows())?;
                    if view.ncols() != space.dim() {
                        return Err(StepError::new_err(format!(
                            "each row of actions needs {} values ({}), not {}",
                            space.dim(),
                            space.names().join(", "),
                            view.ncols()
                        )));
                    }
                    return Ok(view
                        .rows()
                        .into_iter()
                        .map(|row| Action::Continuous(row.to_vec()))
                        .collect());
                }
            }
        }
        let rows: Vec<Bound<'_, PyAny>> = actions.try_iter()?.collect::<PyResult<_>>()?;
        count(rows.len())?;
        rows.iter()
            .enumerate()
            .map(|(i, row)| {
                read_action(&self.actions, row)
                    .map_err(|e| StepError::new_err(format!("environment {i}: {}", e.value(py))))
            })
            .collect()
    }

    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, (Vec<Slot>, bool)>> {
        self.state
            .lock()
            .map_err(|_| pirl_error("the environments were left broken by an earlier error"))
    }

    /// The observations as one `(num_envs, dim)` array, filled where NumPy will keep it.
    fn observations<'py>(&self, py: Python<'py>, slots: &[Slot]) -> PyResult<Bound<'py, PyAny>> {
        let shape = [slots.len(), self.dim];
        let rows = slots.iter().flat_map(|s| s.observation.iter().copied());
        Ok(if self.float32 {
            PyArray1::from_vec(py, rows.map(|v| v as f32).collect())
                .reshape(shape)?
                .into_any()
        } else {
            PyArray1::from_vec(py, rows.collect()).reshape(shape)?.into_any()
        })
    }
}
