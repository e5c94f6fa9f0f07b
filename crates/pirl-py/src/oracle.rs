//! pirl's neural oracles from Python: trained on one of pirl's environments (dueling double
//! DQN, DDPG, TD3, as `pirl train-oracle` trains them), loaded from a run directory, called on
//! observations, and imitated by `pirl.search` in Rust, Q-values and all.

use crate::errors::pirl_error;
use crate::signals::run_watching_signals;
use numpy::{AllowTypeChange, PyArray1, PyArrayLike1};
use pirl_core::{lock_dir, stop, Action, ActionSpace, History, Oracle, Policy, ReturnStats};
use pirl_neural::{
    checkpointed_config, load_oracle, resume_oracle, save_oracle, train_oracle as train, Algo,
    CheckpointError, CurvePoint, Network, NeuralPolicy, OracleConfig, RunOptions, TrainError,
    TrainingOutcome,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// A trained network, as Python calls it: from an observation to an action.
#[pyclass(module = "pirl._pirl", frozen)]
pub struct NeuralOracle {
    config: OracleConfig,
    seed: u64,
    steps: usize,
    network: Network,
    /// The network with its scratch memory, behind a lock: Python may call from any thread.
    policy: Mutex<NeuralPolicy>,
    evaluation: Option<ReturnStats>,
    returns: Vec<f64>,
    curve: Vec<CurvePoint>,
}

impl NeuralOracle {
    fn new(config: OracleConfig, seed: u64, steps: usize, network: Network) -> Self {
        Self {
            policy: Mutex::new(NeuralPolicy::new(network.clone())),
            config,
            seed,
            steps,
            network,
            evaluation: None,
            returns: Vec::new(),
            curve: Vec::new(),
        }
    }

    /// The network as an oracle the search imitates in Rust.
    pub fn policy(&self) -> NeuralPolicy {
        NeuralPolicy::new(self.network.clone())
    }

    /// Checks that it reads `observations` values and acts in `actions`.
    pub fn fits(&self, observations: usize, actions: &ActionSpace) -> PyResult<()> {
        if self.network.fits(observations, actions) {
            Ok(())
        } else {
            Err(pirl_error(format!(
                "the oracle, trained on {}, does not fit this environment's observations and actions",
                self.config.env
            )))
        }
    }

    /// A one-step history holding `observation`, checked against the network's inputs.
    fn history(&self, observation: &PyArrayLike1<'_, f64, AllowTypeChange>) -> PyResult<History> {
        let values = observation.as_slice()?;
        if values.len() != self.network.inputs() {
            return Err(pirl_error(format!(
                "the oracle reads {} observation values, not {}",
                self.network.inputs(),
                values.len()
            )));
        }
        let mut history = History::new(values.len(), 1);
        history.push(values);
        Ok(history)
    }
}

#[pymethods]
impl NeuralOracle {
    /// The action for `observation`: a whole number (DQN), or a float64 array (DDPG, TD3).
    fn __call__<'py>(
        &self,
        py: Python<'py>,
        observation: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let history = self.history(&observation)?;
        let action = Policy::act(&mut *self.lock(), &history);
        Ok(match action {
            Action::Discrete(index) => index.into_pyobject(py)?.into_any(),
            Action::Continuous(values) => PyArray1::from_vec(py, values).into_any(),
        })
    }

    /// A DQN oracle's action values for `observation` (`None` for an actor).
    fn q_values<'py>(
        &self,
        py: Python<'py>,
        observation: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Option<Bound<'py, PyArray1<f32>>>> {
        let history = self.history(&observation)?;
        let values = self.lock().action_values(&history);
        Ok(values.map(|v| PyArray1::from_vec(py, v)))
    }

    /// The environment it acts in.
    #[getter]
    fn env(&self) -> &str {
        &self.config.env
    }

    /// The options of the environment it was trained for (`max_steps`, `track`, `brake`,
    /// where its configuration sets them): a search on `env` imitates it there.
    #[getter]
    fn env_options<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        if let Some(max_steps) = self.config.max_steps {
            d.set_item("max_steps", max_steps)?;
        }
        if let Some(track) = &self.config.track {
            d.set_item("track", track)?;
        }
        if let Some(brake) = self.config.brake {
            d.set_item("brake", brake)?;
        }
        Ok(d)
    }

    /// The algorithm that trained it: `dqn`, `ddpg` or `td3`.
    #[getter]
    fn algo(&self) -> &'static str {
        self.config.algo.name()
    }

    /// The training run's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }

    /// Environment steps it was trained for.
    #[getter]
    fn steps(&self) -> usize {
        self.steps
    }

    /// The final greedy evaluation (`episodes`, `mean`, `std`, `min`, `max`), for an oracle
    /// trained in this session; `None` for a loaded one.
    #[getter]
    fn evaluation<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(e) = &self.evaluation else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("episodes", self.returns.len())?;
        d.set_item("mean", e.mean)?;
        d.set_item("std", e.std)?;
        d.set_item("min", e.min)?;
        d.set_item("max", e.max)?;
        Ok(Some(d))
    }

    /// The learning curve: dicts of `step`, `episodes`, `train_return` and `eval_return`.
    #[getter]
    fn curve<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.curve
            .iter()
            .map(|point| {
                let d = PyDict::new(py);
                d.set_item("step", point.step)?;
                d.set_item("episodes", point.episodes)?;
                d.set_item("train_return", point.train_return)?;
                d.set_item("eval_return", point.eval_return)?;
                Ok(d)
            })
            .collect()
    }

    /// Writes it to `dir` (`oracle.json`, `oracle.safetensors`), as `pirl train-oracle` does,
    /// for `load_oracle` and the command line (`pirl search --oracle DIR`).
    fn save(&self, dir: PathBuf) -> PyResult<()> {
        std::fs::create_dir_all(&dir).map_err(|e| pirl_error(format!("creating {}: {e}", dir.display())))?;
        save_oracle(&dir, &self.config, self.seed, self.steps, &self.network)
            .map_err(|e| pirl_error(format!("{}: {e}", dir.display())))
    }

    fn __repr__(&self) -> String {
        format!(
            "NeuralOracle(env={:?}, algo={:?}, steps={})",
            self.config.env,
            self.config.algo.name(),
            self.steps
        )
    }
}

impl NeuralOracle {
    fn lock(&self) -> std::sync::MutexGuard<'_, NeuralPolicy> {
        self.policy
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

/// The oracle trained into `dir`, or saved there.
#[pyfunction(name = "load_oracle")]
pub fn load(dir: PathBuf) -> PyResult<NeuralOracle> {
    let (manifest, network) = load_oracle(&dir).map_err(|e| pirl_error(format!("{}: {e}", dir.display())))?;
    Ok(NeuralOracle::new(
        manifest.config,
        manifest.seed,
        manifest.step,
        network,
    ))
}

/// The configuration of a fresh run: `config` (a configuration file's TOML text) or `env`'s
/// shipped one, with `algo`, `steps` and `track` overriding it.
fn configuration(
    env: &str,
    config: Option<&str>,
    algo: Option<&str>,
    steps: Option<usize>,
    track: Option<String>,
) -> PyResult<OracleConfig> {
    let mut config = match config {
        Some(text) => {
            OracleConfig::from_toml(text).map_err(|e| pirl_error(format!("the configuration: {e}")))?
        }
        None => OracleConfig::default_for(env)
            .map_err(|e| pirl_error(e.to_string().replace("--config", "config=")))?,
    };
    if config.env != env {
        return Err(pirl_error(format!(
            "the configuration is for {}, not {env}",
            config.env
        )));
    }
    if let Some(algo) = algo {
        let algo = match algo {
            "dqn" => Algo::Dqn,
            "ddpg" => Algo::Ddpg,
            "td3" => Algo::Td3,
            _ => {
                return Err(pirl_error(format!(
                    "unknown algo `{algo}`; known: dqn, ddpg, td3"
                )))
            }
        };
        config = config.with_algo(algo).map_err(|e| pirl_error(e.to_string()))?;
    }
    if let Some(steps) = steps {
        config.set_total_steps(steps);
    }
    if track.is_some() {
        config.track = track;
    }
    Ok(config)
}

/// Trains an oracle on pirl environment `env` into `dir` (checkpoints, then the oracle), from
/// `seed`, or continues the run checkpointed there (`resume`). Ctrl-C stops it at the end of
/// the current episode, after a checkpoint, and raises `KeyboardInterrupt`; `resume=True`
/// then continues it exactly where it stopped.
#[pyfunction]
#[pyo3(signature = (env, dir, algo=None, config=None, steps=None, seed=0, track=None, resume=false, checkpoint_every=10_000))]
#[allow(clippy::too_many_arguments)]
pub fn train_oracle(
    py: Python<'_>,
    env: &str,
    dir: PathBuf,
    algo: Option<&str>,
    config: Option<&str>,
    steps: Option<usize>,
    seed: u64,
    track: Option<String>,
    resume: bool,
    checkpoint_every: usize,
) -> PyResult<NeuralOracle> {
    if checkpoint_every == 0 || steps == Some(0) {
        return Err(pirl_error("steps and checkpoint_every must be at least 1"));
    }
    let fresh = if resume {
        if config.is_some() || algo.is_some() || track.is_some() {
            return Err(pirl_error(
                "resume=True continues the saved run with its own configuration: drop config, algo and track",
            ));
        }
        let saved = saved_env(&dir)?;
        if saved != env {
            return Err(pirl_error(format!(
                "{} holds a run on {saved}, not {env}",
                dir.display()
            )));
        }
        None
    } else {
        Some(configuration(env, config, algo, steps, track)?)
    };
    // One run at a time in a directory, as the command line keeps its `--out`.
    let _lock = lock_dir(&dir).map_err(|e| pirl_error(format!("{}: {e}", dir.display())))?;
    let (outcome, signal) = run_watching_signals(py, || {
        let mut progress = |_: &pirl_neural::Progress| !stop::requested();
        let options = RunOptions {
            dir: &dir,
            checkpoint_every,
            final_episodes: 100,
            progress: &mut progress,
        };
        match &fresh {
            Some(config) => train(config, seed, options),
            None => resume_oracle(options, steps),
        }
    })?;
    let located = |e: TrainError| pirl_error(format!("{}: {e}", dir.display()));
    match outcome.map_err(located)? {
        TrainingOutcome::Interrupted { step } => Err(signal.unwrap_or_else(|| {
            pirl_error(format!(
                "training stopped at step {step}; continue it with resume=True"
            ))
        })),
        TrainingOutcome::Trained(trained) => {
            let mut oracle = load(dir.clone())?;
            oracle.evaluation = Some(trained.evaluation);
            oracle.returns = trained.returns;
            oracle.curve = trained.curve;
            Ok(oracle)
        }
    }
}

/// The environment of the run checkpointed in `dir`.
fn saved_env(dir: &Path) -> PyResult<String> {
    match checkpointed_config(dir) {
        Ok(config) => Ok(config.env),
        Err(CheckpointError::Io { path, source }) => Err(pirl_error(format!(
            "{}: cannot read it ({source}): resume=True needs the directory of a checkpointed run",
            path.display()
        ))),
        Err(e) => Err(pirl_error(e)),
    }
}
