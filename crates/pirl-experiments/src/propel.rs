//! Lift and project as a run with a folder: the loop's budgets per environment, a loop run
//! into a directory that holds its rounds (`pirl_propel::store`), a chart of them, and resumes,
//! and a loop as a stage of a table's pipeline.

use crate::error::{ExperimentError, Result};
use crate::pipeline::{key_of, Pipeline};
use crate::plot::{LineChart, Series};
use crate::racing::{race_search, RaceObjective};
use crate::table6::classic_projection;
use crate::{read_programs, Programs};
use pirl_core::{ActionSpace, EnvFactory};
use pirl_envs::EnvSpec;
use pirl_lang::{Program, Sketch, Style};
use pirl_ndps::paper::ClassicFitter;
use pirl_neural::{OracleConfig, QNetwork};
use pirl_propel::store::{self, LoopIdentity, StoreError, ROUNDS_FILE};
use pirl_propel::{Propel, PropelConfig, PropelError, PropelStop, Propelled};
use std::ops::ControlFlow;
use std::path::Path;
use std::sync::Arc;

/// The chart of a loop's rounds, beside its round log.
pub const ROUNDS_CHART: &str = "rounds.png";

/// The loop `pirl propel` runs on `spec`: `rounds` rounds with lifts of `lift_steps`, the
/// environment's shipped oracle configuration as the residual's learner, and as projection
/// the search `pirl search` runs there (the racing tables' for a race; Table 6's otherwise,
/// by MaxSMT over the classic sketch for discrete actions and by Bayesian optimisation over
/// the continuous-control sketch for continuous ones, each projection ending by tuning its
/// program's θ on the return, `table6::classic_projection`), or its smoke budget if `smoke`.
pub fn propel_config(
    spec: &EnvSpec,
    rounds: usize,
    lift_steps: usize,
    seed: u64,
    smoke: bool,
) -> Result<PropelConfig> {
    let learner = OracleConfig::default_for(spec.id())?;
    let projection = if spec.make_race().is_some() {
        race_search(spec, RaceObjective::LapTime, Sketch::pid(), seed, smoke)
    } else {
        let actions = spec.make().action_space().clone();
        let fitter = match actions {
            ActionSpace::Discrete { .. } => ClassicFitter::MaxSmt,
            ActionSpace::Continuous(_) => ClassicFitter::Bayes,
        };
        classic_projection(&actions, fitter, seed, smoke).0
    };
    Ok(PropelConfig {
        lift_steps,
        ..PropelConfig::new(learner, projection, rounds, seed)
    })
}

/// Runs `propel` on `env` into `dir`: from `start` (and the oracle's `q`), or, with `resume`,
/// from the rounds `dir` holds. After every round the directory holds the round log and the
/// best program; a stop (Ctrl-C) leaves them as the last round left them, and a run with
/// `resume` goes on from there. The chart of the rounds' scores is drawn when the run ends,
/// stopped or not (the mixed policies' returns, in the environment's units rather than the
/// objective's, are in the log only). A directory that holds rounds is resumed, never
/// overwritten: without `resume` it is refused.
pub fn propel_into(
    dir: &Path,
    identity: &LoopIdentity,
    propel: Propel<'_>,
    env: Arc<dyn EnvFactory + Send>,
    (start, q): (Program, Option<QNetwork>),
    resume: bool,
) -> Result<Propelled> {
    std::fs::create_dir_all(dir).map_err(ExperimentError::io(dir))?;
    let saved = store::load(dir, identity).map_err(stored)?;
    if saved.is_some() && !resume {
        return Err(ExperimentError::Input(format!(
            "{} holds a loop's rounds: pass --resume to go on with them, or give another --out",
            dir.display()
        )));
    }
    let propel = propel.with_hook(|state| {
        let _landing = pirl_core::stop::hold();
        store::save(dir, identity, state)?;
        Ok(ControlFlow::Continue(()))
    });
    let done = match saved {
        Some(state) => propel.resume(env, state),
        None => propel.run(env, start, q),
    }
    .map_err(propelled)?;
    chart(&done.state).write_png(&dir.join(ROUNDS_CHART))?;
    Ok(done)
}

/// A loop of lift and project as a stage of a table's pipeline: its rounds in `dir`, reused
/// by a later run with the same start, budget, learner and projection (whose key,
/// `projection_key`, is the projection search's stage key), resumed by it if a stop request
/// ended the loop, and run afresh otherwise.
pub struct PropelStage {
    /// The stage's name in the run's progress and report.
    pub name: String,
    /// Where its rounds go.
    pub dir: std::path::PathBuf,
    /// What the loop is, as its directory records it.
    pub identity: LoopIdentity,
    /// The loop.
    pub config: PropelConfig,
    /// The projection's search key (`pipeline::search_key`): its sketch, budget and
    /// environment.
    pub projection_key: serde_json::Value,
    /// The environment.
    pub env: Arc<dyn EnvFactory + Send>,
}

impl PropelStage {
    /// The best program of the loop from `start` (and, for discrete actions, the oracle's
    /// `q`, whose stage key is `q_key`), and its rounded form.
    pub fn run(
        self,
        pipeline: &mut Pipeline,
        start: &Program,
        (q, q_key): (Option<QNetwork>, &serde_json::Value),
    ) -> Result<Programs> {
        let config = &self.config;
        let key = serde_json::json!({
            "start": start.to_text(Style::Paper),
            "q": q_key,
            "rounds": config.rounds,
            "lift_steps": config.lift_steps,
            "residual_bound": config.residual_bound,
            "penalty": config.penalty,
            "q_gap": f64::from(config.q_gap),
            "learner": key_of(&config.learner)?,
            "projection": self.projection_key,
            "seed": config.seed,
        });
        let identity = self.identity.with_key(key.clone());
        let (env, config, name) = (self.env, self.config, self.name.clone());
        let (programs, _) = pipeline.stage(self.name, &self.dir, &key, read_programs, |dir, observer| {
            // The same loop, stopped, goes on; another's rounds go (a folder without a round
            // log holds no loop), and this one starts afresh.
            let resume = match store::load(dir, &identity) {
                Ok(saved) => saved.is_some(),
                Err(StoreError::Io { path, source }) if source.kind() != std::io::ErrorKind::NotFound => {
                    return Err(ExperimentError::Io { path, source })
                }
                Err(_) => {
                    let log = dir.join(ROUNDS_FILE);
                    std::fs::remove_file(&log).map_err(ExperimentError::io(&log))?;
                    false
                }
            };
            let propel = Propel::new(config).with_hook(|state| {
                if let Some(round) = state.rounds.last() {
                    observer.round(&name, round);
                }
                Ok(ControlFlow::Continue(()))
            });
            let done = propel_into(dir, &identity, propel, env, (start.clone(), q), resume)?;
            match done.stop {
                PropelStop::Interrupted => Err(ExperimentError::Interrupted),
                PropelStop::Rounds => Ok(Programs {
                    program: done.state.best,
                    rounded: done.state.rounded,
                }),
            }
        })?;
        Ok(programs)
    }
}

fn chart(state: &pirl_propel::PropelState) -> LineChart<'static> {
    let points = |value: fn(&pirl_propel::Round) -> f64| -> Vec<(f64, f64)> {
        state.rounds.iter().map(|r| (r.round as f64, value(r))).collect()
    };
    LineChart {
        title: "Lift and project",
        x_label: "round",
        y_label: "score (the projection's objective)",
        series: vec![
            Series {
                label: "the round's program",
                color: [31, 119, 180],
                points: points(|r| r.reward),
            },
            Series {
                label: "the best program",
                color: [214, 39, 40],
                points: points(|r| r.best_reward),
            },
        ],
    }
}

fn stored(error: StoreError) -> ExperimentError {
    match error {
        StoreError::Io { path, source } => ExperimentError::Io { path, source },
        other => ExperimentError::Input(other.to_string()),
    }
}

fn propelled(error: PropelError) -> ExperimentError {
    match error {
        PropelError::Train(e) => ExperimentError::Train(e),
        PropelError::Search(e) => ExperimentError::Search(e),
        PropelError::Env(e) => ExperimentError::Env(e),
        PropelError::Stopped => ExperimentError::Interrupted,
        PropelError::Store(e) => stored(e),
        e @ (PropelError::Bind(_) | PropelError::Unsuitable(_)) => ExperimentError::Input(e.to_string()),
    }
}
