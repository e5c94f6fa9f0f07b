//! Programs from Python: parsed, printed, as JSON, as policies that keep their own history,
//! and evaluated over seeded episodes.

use crate::errors::{pirl_error, BindError, ParseError};
use crate::options::env_spec;
use crate::signals::run_watching_signals;
use numpy::PyArray1;
use pirl_core::{
    rollout_range, stop, Action, ActionSpace, BoxSpace, EnvFactory, History, Policy, ReturnStats,
};
use pirl_lang::{parse_program, ProgramPolicy, Style};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::sync::Mutex;

/// A program of pirl's policy language.
#[pyclass(module = "pirl._pirl", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct Program {
    program: pirl_lang::Program,
}

impl Program {
    /// The program itself.
    pub fn inner(&self) -> &pirl_lang::Program {
        &self.program
    }
}

impl From<pirl_lang::Program> for Program {
    fn from(program: pirl_lang::Program) -> Self {
        Self { program }
    }
}

#[pymethods]
impl Program {
    /// Parses `text` (either of the paper's notations); a `ParseError` gives the line and column.
    #[staticmethod]
    fn parse(text: &str) -> PyResult<Self> {
        parse_program(text)
            .map(|program| Self { program })
            .map_err(|e| ParseError::new_err(e.to_string()))
    }

    /// The program as text: `style` is `"paper"` (`peek(h, -1)`) or `"appendix"` (`hd(h)`).
    #[pyo3(signature = (style="paper"))]
    fn show(&self, style: &str) -> PyResult<String> {
        let style = match style {
            "paper" => Style::Paper,
            "appendix" => Style::Appendix,
            _ => {
                return Err(pirl_error(format!(
                    "unknown style `{style}`; known: paper, appendix"
                )))
            }
        };
        Ok(self.program.to_text(style))
    }

    /// The program's JSON form (its syntax tree), as `pirl show --json` prints it.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.program).map_err(pirl_error)
    }

    /// The environment the header names (`#! env=…`), if any.
    #[getter]
    fn env(&self) -> Option<String> {
        self.program.header.env.clone()
    }

    /// The history window the header gives (`#! window=…`), if any.
    #[getter]
    fn window(&self) -> Option<usize> {
        self.program.header.window
    }

    /// Each output's name (`steer`, `accel`), or `None` for a program of one unnamed output.
    #[getter]
    fn outputs(&self) -> Vec<Option<String>> {
        self.program.outputs.iter().map(|o| o.name.clone()).collect()
    }

    fn __str__(&self) -> String {
        self.program.to_text(Style::Paper)
    }

    fn __repr__(&self) -> String {
        format!("Program.parse({:?})", self.program.to_text(Style::Paper))
    }

    /// Pickled as its text, which parses back to the same program.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let parse = slf.get_type().getattr("parse")?;
        let text = slf.get().program.to_text(Style::Paper);
        Ok((parse, PyTuple::new(py, [text])?))
    }
}

/// A program bound to an environment's sensors and actions, with the history it acts on.
#[pyclass(module = "pirl._pirl")]
pub struct NativePolicy {
    sensors: usize,
    discrete: bool,
    state: Mutex<PolicyState>,
}

struct PolicyState {
    policy: ProgramPolicy,
    history: History,
    /// No observation since the last reset: the next fills the whole window.
    fresh: bool,
}

#[pymethods]
impl NativePolicy {
    /// `program` reading observations whose channels are `observation_names`, acting on
    /// `action_names`: the actions of a discrete space (`continuous=False`) or the outputs of
    /// a continuous one.
    #[new]
    #[pyo3(signature = (program, observation_names, action_names, continuous))]
    fn new(
        program: &Program,
        observation_names: Vec<String>,
        action_names: Vec<String>,
        continuous: bool,
    ) -> PyResult<Self> {
        let unbounded = |n: usize| (vec![f64::NEG_INFINITY; n], vec![f64::INFINITY; n]);
        let (low, high) = unbounded(observation_names.len());
        let observation = BoxSpace::new(observation_names, low, high)
            .map_err(|e| BindError::new_err(format!("observation: {e}")))?;
        let actions = if continuous {
            let (low, high) = unbounded(action_names.len());
            BoxSpace::new(action_names, low, high).map(ActionSpace::Continuous)
        } else {
            ActionSpace::discrete(action_names)
        }
        .map_err(|e| BindError::new_err(format!("actions: {e}")))?;
        let policy = ProgramPolicy::new(&program.program, &observation, &actions)
            .map_err(|e| BindError::new_err(explain(&e, observation.names())))?;
        let history = History::new(observation.dim(), policy.window());
        Ok(Self {
            sensors: observation.dim(),
            discrete: !continuous,
            state: Mutex::new(PolicyState {
                policy,
                history,
                fresh: true,
            }),
        })
    }

    /// The history window: how many observations the program sees.
    #[getter]
    fn window(&self) -> PyResult<usize> {
        Ok(self.lock()?.policy.window())
    }

    /// Forgets the history: the next observation starts an episode.
    fn reset(&self) -> PyResult<()> {
        self.lock()?.fresh = true;
        Ok(())
    }

    /// The action for `observation`, which joins the history (the first after a reset fills
    /// it, as the search's histories start): a whole number, or a float64 array of outputs.
    fn act<'py>(&self, py: Python<'py>, observation: Vec<f64>) -> PyResult<Bound<'py, PyAny>> {
        if observation.len() != self.sensors {
            return Err(pirl_error(format!(
                "the observation has {} values; the policy reads {}",
                observation.len(),
                self.sensors
            )));
        }
        let mut state = self.lock()?;
        let state = &mut *state;
        if std::mem::take(&mut state.fresh) {
            state.history.reset(&observation);
        } else {
            state.history.push(&observation);
        }
        Ok(match state.policy.act(&state.history) {
            Action::Discrete(i) => i.into_pyobject(py)?.into_any(),
            Action::Continuous(values) => PyArray1::from_vec(py, values).into_any(),
        })
    }

    /// Whether actions are whole numbers.
    #[getter]
    fn discrete(&self) -> bool {
        self.discrete
    }
}

impl NativePolicy {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, PolicyState>> {
        self.state
            .lock()
            .map_err(|_| pirl_error("the policy was left broken by an earlier error"))
    }
}

/// A binding error, with the sensors there are where the program named another.
fn explain(error: &pirl_lang::BindError, sensors: &[String]) -> String {
    match error {
        pirl_lang::BindError::Reads(pirl_lang::EvalError::UnknownSensor(_)) => {
            format!("{error}; the sensors are {}", sensors.join(", "))
        }
        _ => error.to_string(),
    }
}

/// Episodes an evaluation may ask for, as `pirl eval --episodes` allows: beyond a million, an
/// evaluation takes days.
const MAX_EPISODES: usize = 1_000_000;

/// `program`'s returns over `episodes` episodes of environment `id` with `options`, episode
/// `i` seeded from `seed` and `i` as `pirl eval` seeds it, played in parallel: a dict of
/// `returns`, `lengths`, `mean`, `std`, `min` and `max`.
#[pyfunction]
#[pyo3(signature = (program, id=None, episodes=100, seed=0, **options))]
pub fn evaluate<'py>(
    py: Python<'py>,
    program: &Program,
    id: Option<String>,
    episodes: usize,
    seed: u64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let id = id
        .or_else(|| program.program.header.env.clone())
        .ok_or_else(|| pirl_error("say which environment: the program has no `#! env=` header"))?;
    if !(1..=MAX_EPISODES).contains(&episodes) {
        return Err(pirl_error(format!(
            "`episodes` must be a whole number from 1 to {MAX_EPISODES}"
        )));
    }
    let spec = env_spec(&id, options)?;
    let probe = spec.make();
    let policy = ProgramPolicy::new(&program.program, probe.observation_space(), probe.action_space())
        .map_err(|e| BindError::new_err(explain(&e, probe.observation_space().names())))?;
    // A few episodes per thread at a time, so that Ctrl-C stops a long evaluation within
    // seconds; the episodes and their seeds are the whole rollout's.
    let part = 8 * rayon::current_num_threads();
    let (played, signal) = run_watching_signals(py, || {
        let mut played = Vec::with_capacity(episodes.min(part));
        for start in (0..episodes).step_by(part) {
            if stop::requested() {
                return Ok(None);
            }
            let range = start..(start + part).min(episodes);
            played.extend(rollout_range(|| spec.make(), &policy, range, seed)?);
        }
        Ok(Some(played))
    })?;
    if let Some(signal) = signal {
        return Err(signal);
    }
    let played = match played.map_err(|e: pirl_core::EnvError| pirl_error(e))? {
        Some(played) => played,
        None => return Err(pirl_error("the evaluation was stopped")),
    };
    let stats = ReturnStats::of(&played).expect("at least one episode");
    let result = PyDict::new(py);
    result.set_item(
        "returns",
        played.iter().map(|e| e.total_reward).collect::<Vec<_>>(),
    )?;
    result.set_item("lengths", played.iter().map(|e| e.length).collect::<Vec<_>>())?;
    result.set_item("mean", stats.mean)?;
    result.set_item("std", stats.std)?;
    result.set_item("min", stats.min)?;
    result.set_item("max", stats.max)?;
    Ok(result)
}

/// The seed of episode `i` of a run seeded `seed`, as `evaluate` and pirl's CLI seed them.
#[pyfunction]
pub fn episode_seed(seed: u64, i: u64) -> u64 {
    pirl_core::episode_seed(seed, i)
}
