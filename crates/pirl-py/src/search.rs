//! NDPS from Python, on pirl's environments or on Python ones, imitating a Python oracle or
//! one of pirl's networks.
//!
//! A Python environment is reached through an adapter the package's Python half builds
//! (`pirl._search`): `reset(seed)` and `step(action)` in plain floats, one adapter per worker
//! thread, each made by calling the factory. A Python oracle is a callable from an
//! observation (float64 array) to an action (a whole number, or a list of floats); a
//! `NeuralOracle` is imitated in Rust, its Q-values weighing the mismatches as in the paper. Python's code runs
//! under the interpreter's lock; the search itself runs without it, on a thread of its own,
//! while the calling thread watches for Ctrl-C: a `KeyboardInterrupt` stops the search at
//! its next safe point, and the best program so far comes back with `stop = "interrupted"`.
//! The first Python exception raised by the environment, the oracle or the hook stops the
//! search too, and is raised again from `search`.

use crate::errors::pirl_error;
use crate::options::env_spec;
use crate::oracle::NeuralOracle;
use crate::program::Program;
use crate::signals::{run_watching_signals, FirstError};
use numpy::PyArray1;
use pirl_core::{
    env_factory, Action, ActionSpace, BoxSpace, Env, EnvError, EnvFactory, History, Oracle, Step,
};
use pirl_lang::{Sketch, MAX_WINDOW};
use pirl_ndps::paper::{self, ClassicFitter};
use pirl_ndps::{Found, Iteration, Runner, SearchConfig, StopReason, Weighting};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList};
use std::ops::ControlFlow;

/// A Python environment behind its adapter, as a pirl environment.
struct PyEnv {
    id: String,
    adapter: Option<Py<PyAny>>,
    observations: BoxSpace,
    actions: ActionSpace,
    errors: FirstError,
}

impl PyEnv {
    fn fail(&self, error: PyErr) -> EnvError {
        EnvError::Failed {
            env: self.id.clone(),
            message: self.errors.keep(error),
        }
    }
}

impl Env for PyEnv {
    fn id(&self) -> &str {
        &self.id
    }

    fn observation_space(&self) -> &BoxSpace {
        &self.observations
    }

    fn action_space(&self) -> &ActionSpace {
        &self.actions
    }

    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
        let Some(adapter) = &self.adapter else {
            observation.fill(0.0);
            return;
        };
        let read = Python::attach(|py| -> PyResult<Vec<f64>> {
            adapter.call_method1(py, "reset", (seed,))?.extract(py)
        });
        match read.and_then(|values| fill(observation, &values)) {
            Ok(()) => {}
            Err(error) => {
                // `reset` cannot fail: the search learns of it at the next step.
                self.errors.keep(error);
                self.adapter = None;
                observation.fill(0.0);
            }
        }
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let Some(adapter) = &self.adapter else {
            return Err(EnvError::Failed {
                env: self.id.clone(),
                message: "its reset failed".into(),
            });
        };
        let stepped = Python::attach(|py| -> PyResult<Step> {
            let action = match action {
                Action::Discrete(i) => i.into_pyobject(py)?.into_any(),
                Action::Continuous(values) => PyList::new(py, values)?.into_any(),
            };
            let (values, reward, terminated, truncated): (Vec<f64>, f64, bool, bool) =
                adapter.call_method1(py, "step", (action,))?.extract(py)?;
            fill(observation, &values)?;
            Ok(Step {
                reward,
                terminated,
                truncated,
            })
        });
        stepped.map_err(|e| self.fail(e))
    }
}

/// Copies an observation from Python, checking its length.
fn fill(observation: &mut [f64], values: &[f64]) -> PyResult<()> {
    if values.len() != observation.len() {
        return Err(pirl_error(format!(
            "the environment observed {} values, but its observation space has {}",
            values.len(),
            observation.len()
        )));
    }
    observation.copy_from_slice(values);
    Ok(())
}

/// A Python callable as the oracle: from the latest observation to an action.
struct PyOracle {
    act: Py<PyAny>,
    discrete: bool,
    outputs: usize,
    errors: FirstError,
}

impl Oracle for PyOracle {
    fn act(&mut self, history: &History) -> Action {
        let acted = Python::attach(|py| -> PyResult<Action> {
            let observation = PyArray1::from_slice(py, history.latest());
            let action = self.act.call1(py, (observation,))?;
            if self.discrete {
                let index: i64 = action.extract(py)?;
                usize::try_from(index)
                    .map(Action::Discrete)
                    .map_err(|_| pirl_error(format!("the oracle chose action {index}")))
            } else {
                let values: Vec<f64> = action.extract(py)?;
                if values.len() != self.outputs {
                    return Err(pirl_error(format!(
                        "the oracle gave {} outputs; the environment takes {}",
                        values.len(),
                        self.outputs
                    )));
                }
                Ok(Action::Continuous(values))
            }
        });
        acted.unwrap_or_else(|error| {
            self.errors.keep(error);
            if self.discrete {
                Action::Discrete(0)
            } else {
                Action::Continuous(vec![0.0; self.outputs])
            }
        })
    }
}

/// The largest count an override may set, as the command line bounds its counts: beyond it, a
/// search runs for days.
const MAX_OVERRIDE: usize = 1_000_000_000;

/// The search configuration of `budget` (`paper`: Table 6's; `quick`: a tenth of its
/// episodes and templates, for environments stepped in Python; `smoke`: a pipeline check)
/// over `sketch` with `fitter`, with `overrides` (field name to value) applied.
fn config(
    budget: &str,
    sketch: Sketch,
    fitter: &str,
    seed: u64,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<SearchConfig> {
    let fitter = match fitter {
        "smt" => ClassicFitter::MaxSmt,
        "bayes" => ClassicFitter::Bayes,
        _ => {
            return Err(pirl_error(format!(
                "unknown fitter `{fitter}`; known: smt, bayes"
            )))
        }
    };
    let mut config = match budget {
        "paper" => paper::classic(fitter, sketch, seed),
        "quick" => SearchConfig {
            create_episodes: 5,
            update_episodes: 2,
            reward_episodes: 30,
            initial_templates: 60,
            initial_simulated: 20,
            pool_size: 20,
            simulated_per_iteration: 5,
            max_iterations: 5,
            patience: 1,
            ..paper::classic(fitter, sketch, seed)
        },
        "smoke" => SearchConfig {
            sketch: sketch.with_max_size(16).with_max_ifs(1),
            ..paper::classic_smoke(fitter, seed)
        },
        _ => {
            return Err(pirl_error(format!(
                "unknown budget `{budget}`; known: paper, quick, smoke"
            )))
        }
    };
    if let Some(overrides) = overrides {
        for (key, value) in overrides.iter() {
            let key: String = key.extract()?;
            let count: usize = value
                .extract()
                .ok()
                .filter(|&n| n <= MAX_OVERRIDE)
                .ok_or_else(|| {
                    pirl_error(format!(
                        "override `{key}` must be a whole number up to {MAX_OVERRIDE}, not {value}"
                    ))
                })?;
            if key == "tuning" {
                // Programs tried in tuning the program found, as `pirl search --tune` tunes a
                // classic task's; 0: none, the paper's search.
                config.tuning = paper::CLASSIC_TUNING.with_evaluations(count);
                continue;
            }
            let field = match key.as_str() {
                "window" => &mut config.window,
                "capacity" => &mut config.capacity,
                "create_episodes" => &mut config.create_episodes,
                "update_episodes" => &mut config.update_episodes,
                "reward_episodes" => &mut config.reward_episodes,
                "initial_templates" => &mut config.initial_templates,
                "initial_simulated" => &mut config.initial_simulated,
                "pool_size" => &mut config.pool_size,
                "simulated_per_iteration" => &mut config.simulated_per_iteration,
                "max_iterations" => &mut config.max_iterations,
                "patience" => &mut config.patience,
                _ => return Err(pirl_error(format!(
                    "unknown override `{key}`; known: window, capacity, create_episodes, update_episodes, reward_episodes, initial_templates, initial_simulated, pool_size, simulated_per_iteration, max_iterations, patience, tuning"
                ))),
            };
            *field = count;
        }
    }
    if config.window == 0 || config.reward_episodes == 0 || config.create_episodes == 0 {
        return Err(pirl_error(
            "`window`, `reward_episodes` and `create_episodes` must be at least 1",
        ));
    }
    if config.window > MAX_WINDOW {
        return Err(pirl_error(format!(
            "`window` must be at most {MAX_WINDOW}, as a program's header's"
        )));
    }
    Ok(config)
}

/// A sketch by name (`classic`, `control`, `pid`, `unrestricted`) or as a sketch file's text.
fn sketch(sketch: &str) -> PyResult<Sketch> {
    match sketch {
        "classic" => Ok(Sketch::classic()),
        "pid" => Ok(Sketch::pid()),
        "control" => Ok(Sketch::control()),
        "unrestricted" => Ok(Sketch::unrestricted()),
        text => Sketch::parse(text).map_err(|e| pirl_error(format!("the sketch: {e}"))),
    }
}

/// A Python environment's shape, as the package's Python half reads it from its spaces.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct Shape {
    id: String,
    max_steps: usize,
    max_return: Option<f64>,
    observation_names: Vec<String>,
    observation_low: Vec<f64>,
    observation_high: Vec<f64>,
    action_names: Vec<String>,
    action_low: Vec<f64>,
    action_high: Vec<f64>,
    continuous: bool,
}

/// What a search returns to Python: the program, the rounded program, its score, why it
/// stopped, and every step.
#[pyclass(module = "pirl._pirl", frozen, get_all)]
pub struct SearchResult {
    /// The best program, simplified.
    program: Program,
    /// It with its constants rounded for a reader (as good by the objective).
    rounded: Program,
    /// Its score by the objective on the search's reward episodes.
    reward: f64,
    /// Why the search ended: `budget`, `patience`, `ceiling` or `interrupted`.
    stop: String,
    /// Every step, as dicts of `iteration`, `histories`, `candidates`, `tuned`, `distance`,
    /// `program` and `reward`.
    log: Vec<Py<PyDict>>,
}

fn step_dict<'py>(py: Python<'py>, step: &Iteration) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("iteration", step.iteration)?;
    d.set_item("histories", step.histories)?;
    d.set_item("candidates", step.candidates)?;
    d.set_item("tuned", step.tuned)?;
    d.set_item("distance", step.distance)?;
    d.set_item("program", &step.program)?;
    d.set_item("reward", step.reward)?;
    Ok(d)
}

/// Runs NDPS: on pirl environment `env` (an id, with `options`), or on the Python
/// environments `make_adapter` makes (with `shape`); imitating `oracle`; over `sketch` with
/// `fitter` on `budget` (with `overrides`), seeded by `seed`; `on_iteration` sees every step
/// as a dict and stops the search by returning `False`.
#[pyfunction]
#[pyo3(signature = (env, oracle, shape=None, options=None, sketch_name="classic", fitter="smt", budget="quick", seed=0, overrides=None, on_iteration=None))]
#[allow(clippy::too_many_arguments)]
pub fn search(
    py: Python<'_>,
    env: &Bound<'_, PyAny>,
    oracle: Py<PyAny>,
    shape: Option<Shape>,
    options: Option<&Bound<'_, PyDict>>,
    sketch_name: &str,
    fitter: &str,
    budget: &str,
    seed: u64,
    overrides: Option<&Bound<'_, PyDict>>,
    on_iteration: Option<Py<PyAny>>,
) -> PyResult<SearchResult> {
    let config = config(budget, sketch(sketch_name)?, fitter, seed, overrides)?;
    let errors = FirstError::default();
    let factory: Box<dyn EnvFactory + Send> = match &shape {
        None => Box::new(env_spec(&env.extract::<String>()?, options)?),
        Some(shape) => {
            let observations = BoxSpace::new(
                shape.observation_names.clone(),
                shape.observation_low.clone(),
                shape.observation_high.clone(),
            )
            .map_err(|e| pirl_error(format!("the observation space: {e}")))?;
            let actions = if shape.continuous {
                BoxSpace::new(
                    shape.action_names.clone(),
                    shape.action_low.clone(),
                    shape.action_high.clone(),
                )
                .map(ActionSpace::Continuous)
            } else {
                ActionSpace::discrete(shape.action_names.clone())
            }
            .map_err(|e| pirl_error(format!("the action space: {e}")))?;
            let make = env.clone().unbind();
            let (id, errors) = (shape.id.clone(), errors.clone());
            let factory = env_factory(shape.id.clone(), shape.max_steps, move || {
                let adapter = Python::attach(|py| make.call0(py))
                    .map_err(|e| errors.keep(e))
                    .ok();
                PyEnv {
                    id: id.clone(),
                    adapter,
                    observations: observations.clone(),
                    actions: actions.clone(),
                    errors: errors.clone(),
                }
            });
            match shape.max_return {
                Some(max) => Box::new(factory.with_max_return(max)),
                None => Box::new(factory),
            }
        }
    };
    let probe = factory.make();
    let (mut oracle, weighting): (Box<dyn Oracle + Send>, Weighting) =
        match oracle.bind(py).cast::<NeuralOracle>() {
            Ok(native) => {
                let native = native.get();
                native.fits(probe.observation_space().dim(), probe.action_space())?;
                (Box::new(native.policy()), config.weighting)
            }
            // A Python oracle has no Q-values to weigh mismatches by.
            Err(_) => (
                Box::new(PyOracle {
                    act: oracle,
                    discrete: matches!(probe.action_space(), ActionSpace::Discrete { .. }),
                    outputs: probe.action_space().outputs(),
                    errors: errors.clone(),
                }),
                Weighting::Uniform,
            ),
        };
    drop(probe);
    let config = SearchConfig { weighting, ..config };
    let hook_errors = errors.clone();
    let (found, signal) = run_watching_signals(py, move || {
        let mut runner = Runner::new(config);
        if let Some(hook) = &on_iteration {
            runner = runner.with_hook(move |step| {
                // `False` stops the search; anything else (`None` included) lets it go on.
                let go_on = Python::attach(|py| -> PyResult<bool> {
                    let answer = hook.call1(py, (step_dict(py, step)?,))?;
                    Ok(!answer.bind(py).is(PyBool::new(py, false).as_any()))
                });
                match go_on {
                    Ok(true) => ControlFlow::Continue(()),
                    Ok(false) => ControlFlow::Break(()),
                    Err(error) => {
                        hook_errors.keep(error);
                        ControlFlow::Break(())
                    }
                }
            });
        }
        runner.run(factory.as_ref(), oracle.as_mut())
    })?;
    if let Some(error) = errors.take() {
        return Err(error);
    }
    let found: Found = match (found, signal) {
        (Ok(found), _) => found,
        // Interrupted before it had a program: the signal's own exception, as Python expects.
        (Err(_), Some(signal)) => return Err(signal),
        (Err(error), None) => return Err(pirl_error(error)),
    };
    let log = found
        .log
        .iter()
        .map(|step| step_dict(py, step).map(Bound::unbind))
        .collect::<PyResult<_>>()?;
    let stop = match found.stop {
        StopReason::Budget => "budget",
        StopReason::Patience => "patience",
        StopReason::Ceiling => "ceiling",
        StopReason::Interrupted => "interrupted",
    };
    Ok(SearchResult {
        program: Program::from(found.program),
        rounded: Program::from(found.rounded.program),
        reward: found.reward,
        stop: stop.to_string(),
        log,
    })
}
