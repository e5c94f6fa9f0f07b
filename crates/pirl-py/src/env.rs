//! One environment stepped from Python: [`NativeEnv`], and what the vector environment shares
//! with it (an environment that may be a race, the observation's dtype, the action read from
//! Python).

use crate::errors::{pirl_error, StepError};
use crate::options::env_spec;
use numpy::PyArray1;
use pirl_core::{Action, ActionSpace, Env, EnvFactory, Step, TimeLimit};
use pirl_envs::racing::env::Racing;
use pirl_envs::EnvSpec;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::sync::Mutex;

/// An environment of the registry: a race kept as itself, so that its readings can go into
/// Gymnasium's `info`, and every other environment behind the trait.
pub enum Holder {
    /// `Racing-v0`.
    Race(Box<TimeLimit<Racing>>),
    /// Any other environment.
    Other(Box<dyn Env>),
}

impl Holder {
    /// A fresh environment of `spec`.
    pub fn new(spec: &EnvSpec) -> Self {
        match spec.make_race() {
            Some(race) => Self::Race(Box::new(race)),
            None => Self::Other(spec.make()),
        }
    }

    /// The environment.
    pub fn env(&mut self) -> &mut dyn Env {
        match self {
            Self::Race(race) => race.as_mut(),
            Self::Other(env) => env.as_mut(),
        }
    }

    /// The race, for `Racing-v0`.
    pub fn race(&self) -> Option<&Racing> {
        match self {
            Self::Race(race) => Some(race.inner()),
            Self::Other(_) => None,
        }
    }
}

/// The dtype observations reach Python in: Gymnasium's classic control observes in float32
/// (pirl's observations of them are float32 values already, as Gymnasium rounds them), and a
/// race's readings are float64.
pub fn float32_observations(id: &str) -> bool {
    id != "Racing-v0"
}

/// An action from Python, of `space`'s kind: a whole number for a discrete space, a sequence of
/// floats for a continuous one.
pub fn read_action(space: &ActionSpace, action: &Bound<'_, PyAny>) -> PyResult<Action> {
    match space {
        ActionSpace::Discrete { names } => {
            let index: i64 = action.extract().map_err(|_| {
                StepError::new_err(format!(
                    "the action must be a whole number 0..{}, not {action}",
                    names.len()
                ))
            })?;
            usize::try_from(index)
                .ok()
                .filter(|&i| i < names.len())
                .map(Action::Discrete)
                .ok_or_else(|| StepError::new_err(format!("action {index} is not one of 0..{}", names.len())))
        }
        ActionSpace::Continuous(bounds) => {
            let values: Vec<f64> = action.extract().map_err(|_| {
                StepError::new_err(format!(
                    "the action must be {} floats ({}), not {action}",
                    bounds.dim(),
                    bounds.names().join(", ")
                ))
            })?;
            if values.len() != bounds.dim() {
                return Err(StepError::new_err(format!(
                    "the action has {} values; this environment takes {} ({})",
                    values.len(),
                    bounds.dim(),
                    bounds.names().join(", ")
                )));
            }
            Ok(Action::Continuous(values))
        }
    }
}

/// An environment of pirl's registry, stepped from Python: what `pirl.PirlEnv` wraps.
#[pyclass(module = "pirl._pirl")]
pub struct NativeEnv {
    id: &'static str,
    max_steps: usize,
    float32: bool,
    actions: ActionSpace,
    observation_names: Vec<String>,
    observation_low: Vec<f64>,
    observation_high: Vec<f64>,
    /// The environment and its observation buffer; a lock, since Python may call from any thread.
    state: Mutex<(Holder, Vec<f64>)>,
}

#[pymethods]
impl NativeEnv {
    /// Environment `id` (`CartPole-v1`, `Racing-v0`, …) with `options` (`max_steps`, `track`,
    /// `laps`, `brake`, `random_start`, `grip`).
    #[new]
    #[pyo3(signature = (id, **options))]
    fn new(id: &str, options: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let spec = env_spec(id, options)?;
        let mut holder = Holder::new(&spec);
        let env = holder.env();
        let observation = env.observation_space().clone();
        let actions = env.action_space().clone();
        Ok(Self {
            id: spec.id(),
            max_steps: spec.max_steps(),
            float32: float32_observations(spec.id()),
            actions,
            observation_names: observation.names().to_vec(),
            observation_low: observation.low().to_vec(),
            observation_high: observation.high().to_vec(),
            state: Mutex::new((holder, vec![0.0; observation.dim()])),
        })
    }

    /// The registry id.
    #[getter]
    fn id(&self) -> &'static str {
        self.id
    }

    /// Steps after which an episode is truncated (a race's include its countdown).
    #[getter]
    fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// `"float32"` or `"float64"`: the observations' dtype.
    #[getter]
    fn dtype(&self) -> &'static str {
        if self.float32 {
            "float32"
        } else {
            "float64"
        }
    }

    /// The observation's channels: the names programs read them by.
    #[getter]
    fn observation_names(&self) -> Vec<String> {
        self.observation_names.clone()
    }

    /// Each channel's lowest reading (`-inf` where there is none).
    #[getter]
    fn observation_low(&self) -> Vec<f64> {
        self.observation_low.clone()
    }

    /// Each channel's highest reading (`inf` where there is none).
    #[getter]
    fn observation_high(&self) -> Vec<f64> {
        self.observation_high.clone()
    }

    /// `"discrete"` or `"continuous"`.
    #[getter]
    fn action_kind(&self) -> &'static str {
        match self.actions {
            ActionSpace::Discrete { .. } => "discrete",
            ActionSpace::Continuous(_) => "continuous",
        }
    }

    /// The actions' names: one per action of a discrete space, one per output of a
    /// continuous one.
    #[getter]
    fn action_names(&self) -> Vec<String> {
        match &self.actions {
            ActionSpace::Discrete { names } => names.clone(),
            ActionSpace::Continuous(space) => space.names().to_vec(),
        }
    }

    /// A continuous space's lowest values (empty for a discrete space).
    #[getter]
    fn action_low(&self) -> Vec<f64> {
        match &self.actions {
            ActionSpace::Discrete { .. } => Vec::new(),
            ActionSpace::Continuous(space) => space.low().to_vec(),
        }
    }

    /// A continuous space's highest values (empty for a discrete space).
    #[getter]
    fn action_high(&self) -> Vec<f64> {
        match &self.actions {
            ActionSpace::Discrete { .. } => Vec::new(),
            ActionSpace::Continuous(space) => space.high().to_vec(),
        }
    }

    /// Starts an episode (re-seeded with `seed`, or continuing the environment's generator)
    /// and returns its first observation.
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(&self, py: Python<'py>, seed: Option<u64>) -> PyResult<Bound<'py, PyAny>> {
        let mut state = self.lock()?;
        let (holder, observation) = &mut *state;
        holder.env().reset(seed, observation);
        Ok(self.observation(py, observation))
    }

    /// Applies `action`: returns the observation, the reward, and whether the episode
    /// terminated or was truncated.
    fn step<'py>(
        &self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<(Bound<'py, PyAny>, f64, bool, bool)> {
        let action = read_action(&self.actions, action)?;
        let mut state = self.lock()?;
        let (holder, observation) = &mut *state;
        let step: Step = holder
            .env()
            .step(&action, observation)
            .map_err(|e| StepError::new_err(e.to_string()))?;
        Ok((
            self.observation(py, observation),
            step.reward,
            step.terminated,
            step.truncated,
        ))
    }

    /// For a race, every SCR reading of the last step (SCR's names and units) and the race so
    /// far (`laps`, `distance`, `crashed_at`); `None` for other environments.
    fn readings<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let state = self.lock()?;
        state.0.race().map(|race| readings_dict(py, race)).transpose()
    }
}

impl NativeEnv {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, (Holder, Vec<f64>)>> {
        self.state
            .lock()
            .map_err(|_| pirl_error("the environment was left broken by an earlier error"))
    }

    fn observation<'py>(&self, py: Python<'py>, observation: &[f64]) -> Bound<'py, PyAny> {
        if self.float32 {
            let values: Vec<f32> = observation.iter().map(|&v| v as f32).collect();
            PyArray1::from_vec(py, values).into_any()
        } else {
            PyArray1::from_slice(py, observation).into_any()
        }
    }
}

/// A race's readings in SCR's names and units, and its record.
fn readings_dict<'py>(py: Python<'py>, race: &Racing) -> PyResult<Bound<'py, PyDict>> {
    let r = race.readings();
    let d = PyDict::new(py);
    d.set_item("angle", r.angle)?;
    d.set_item("curLapTime", r.cur_lap_time)?;
    d.set_item("damage", r.damage)?;
    d.set_item("distFromStart", r.dist_from_start)?;
    d.set_item("distRaced", r.dist_raced)?;
    d.set_item("focus", PyList::new(py, r.focus)?)?;
    d.set_item("fuel", r.fuel)?;
    d.set_item("gear", r.gear)?;
    d.set_item("lastLapTime", r.last_lap_time)?;
    d.set_item("racePos", r.race_pos)?;
    d.set_item("rpm", r.rpm)?;
    d.set_item("speedX", r.speed[0])?;
    d.set_item("speedY", r.speed[1])?;
    d.set_item("speedZ", r.speed[2])?;
    d.set_item("track", PyList::new(py, r.track)?)?;
    d.set_item("trackPos", r.track_pos)?;
    d.set_item("wheelSpinVel", PyList::new(py, r.wheel_spin)?)?;
    d.set_item("z", r.z)?;
    let record = race.record();
    d.set_item("laps", PyList::new(py, &record.laps)?)?;
    d.set_item("distance", record.distance)?;
    d.set_item("crashed_at", record.crashed_at)?;
    Ok(d)
}

/// pirl's catalog as JSON: `what` is `envs`, `tracks`, or `sensors` (of environment `id`).
#[pyfunction]
#[pyo3(signature = (what, id=None))]
pub fn catalog_json(what: &str, id: Option<&str>) -> PyResult<String> {
    use pirl_envs::catalog;
    let json = match (what, id) {
        ("envs", _) => serde_json::to_string(&catalog::envs()),
        ("tracks", _) => serde_json::to_string(&catalog::tracks().map_err(pirl_error)?),
        ("sensors", Some(id)) => serde_json::to_string(&catalog::sensors(id).map_err(pirl_error)?),
        _ => return Err(pirl_error(format!("no catalog of `{what}`"))),
    };
    json.map_err(pirl_error)
}

/// The ids of pirl's environments, as `NativeEnv` takes them.
#[pyfunction]
pub fn env_ids() -> Vec<&'static str> {
    pirl_envs::ENV_IDS.iter().map(|(id, _)| *id).collect()
}
