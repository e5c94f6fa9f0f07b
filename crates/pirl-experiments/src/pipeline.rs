//! One reproduction pipeline for every table: a run is a sequence of stages (train an oracle,
//! run a search, evaluate), each keeping its results in its own folder with `stage.json`, the
//! serialised configuration it ran with. A later run reuses a stage whose folder holds a
//! finished result for the same key, unless it is run `fresh`; anything else (another seed,
//! budget, sketch, or an oracle the stage depended on that changed) runs it again. So an
//! interrupted run picks up where it stopped and a finished one re-prints at once.

use crate::error::{ExperimentError, Result};
use crate::record::train_fresh;
use pirl_core::{ActionSpace, EnvFactory, SplitMix64};
use pirl_lang::Sketch;
use pirl_ndps::{Iteration, SearchConfig, Watcher};
use pirl_neural::{load_oracle, NeuralPolicy, OracleConfig, Progress};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// How long one stage took, and whether it was reused from an earlier run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stage {
    /// What the stage did, in words.
    pub stage: String,
    /// Its seconds (an earlier run's, if reused).
    #[serde(serialize_with = "pirl_core::round_to::one::<1, _>")]
    pub seconds: f64,
    /// Whether an earlier run's result was reused.
    pub reused: bool,
}

/// What a pipeline tells whoever watches it: every method does nothing unless overridden.
/// Stop requests are not its to answer: the stages stop at `pirl_core::stop`.
pub trait Observer {
    /// A stage that has no result to reuse starts.
    fn stage_started(&mut self, _stage: &str, _place: Place) {}
    /// A stage is reused from an earlier run's results.
    fn stage_reused(&mut self, _stage: &str, _place: Place) {}
    /// An oracle's training made progress.
    fn training(&mut self, _env: &str, _progress: &Progress) {}
    /// An oracle's training ended.
    fn training_ended(&mut self) {}
    /// A search finished a step.
    fn iteration(&mut self, _stage: &str, _step: &Iteration) {}
    /// A loop of lift and project finished a round (or scored its start, round 0).
    fn round(&mut self, _stage: &str, _round: &pirl_propel::Round) {}
    /// Something to tell of a search's work within its steps, from the worker threads that do
    /// it (templates fitted, candidates simulated), or nothing.
    fn watcher(&mut self, _stage: &str) -> Option<Watcher<'static>> {
        None
    }
}

/// Where a stage stands in its run: its number, and how many the run plans if it said.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Place {
    /// The stage's number, from 1.
    pub number: usize,
    /// The stages the run plans ([`Pipeline::plan`]).
    pub planned: Option<usize>,
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.planned {
            Some(planned) => write!(f, "stage {} of {planned}", self.number),
            None => write!(f, "stage {}", self.number),
        }
    }
}

/// Watches nothing.
impl Observer for () {}

/// The file in a stage's folder that holds its key.
pub const STAGE_FILE: &str = "stage.json";

/// What `stage.json` holds.
#[derive(Serialize, Deserialize)]
struct StageRecord {
    key: serde_json::Value,
    seconds: f64,
}

/// A run's stages, under one output directory.
pub struct Pipeline<'o> {
    out: PathBuf,
    fresh: bool,
    stages: Vec<Stage>,
    planned: Option<usize>,
    observer: &'o mut dyn Observer,
}

impl<'o> Pipeline<'o> {
    /// A pipeline writing under `out`; `fresh` reruns every stage.
    pub fn new(out: impl Into<PathBuf>, fresh: bool, observer: &'o mut dyn Observer) -> Self {
        Self {
            out: out.into(),
            fresh,
            stages: Vec::new(),
            planned: None,
            observer,
        }
    }

    /// Says how many stages the run will have, so that each is shown as `stage k of n`.
    pub fn plan(&mut self, stages: usize) {
        self.planned = Some(stages);
    }

    /// The place of the stage about to start.
    fn next_place(&self) -> Place {
        Place {
            number: self.stages.len() + 1,
            planned: self.planned,
        }
    }

    /// The output directory.
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// The stage `name`, keeping its results in `dir`: reused, with what `load` reads from
    /// `dir`, if an earlier run finished it with the same `key` (and `load` can read it), else
    /// run by `make` into `dir` and its key recorded. Also whether it was reused.
    pub fn stage<T>(
        &mut self,
        name: String,
        dir: &Path,
        key: &impl Serialize,
        load: impl FnOnce(&Path) -> Option<T>,
        make: impl FnOnce(&Path, &mut dyn Observer) -> Result<T>,
    ) -> Result<(T, bool)> {
        let key = key_of(key)?;
        let record_path = dir.join(STAGE_FILE);
        if !self.fresh {
            let earlier = std::fs::read(&record_path)
                .ok()
                .and_then(|bytes| serde_json::from_slice::<StageRecord>(&bytes).ok())
                .filter(|record| record.key == key);
            if let Some(record) = earlier {
                if let Some(value) = load(dir) {
                    self.observer.stage_reused(&name, self.next_place());
                    self.stages.push(Stage {
                        stage: name,
                        seconds: record.seconds,
                        reused: true,
                    });
                    return Ok((value, true));
                }
            }
        }
        self.observer.stage_started(&name, self.next_place());
        let started = Instant::now();
        std::fs::create_dir_all(dir).map_err(ExperimentError::io(dir))?;
        // A stage's earlier key goes first: its results are about to change.
        match std::fs::remove_file(&record_path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                return Err(ExperimentError::io(&record_path)(e));
            }
            _ => {}
        }
        let value = make(dir, &mut *self.observer)?;
        let seconds = started.elapsed().as_secs_f64();
        let record = serde_json::to_vec_pretty(&StageRecord { key, seconds })?;
        pirl_core::write_atomically(&record_path, &record).map_err(ExperimentError::io(&record_path))?;
        self.stages.push(Stage {
            stage: name,
            seconds,
            reused: false,
        });
        Ok((value, false))
    }

    /// A stage that is always run (an evaluation, which is cheap beside what it evaluates).
    pub fn always<T>(&mut self, name: String, run: impl FnOnce() -> Result<T>) -> Result<T> {
        self.observer.stage_started(&name, self.next_place());
        let started = Instant::now();
        let value = run()?;
        self.stages.push(Stage {
            stage: name,
            seconds: started.elapsed().as_secs_f64(),
            reused: false,
        });
        Ok(value)
    }

    /// The stages so far, in order.
    pub fn stages(&self) -> &[Stage] {
        &self.stages
    }
}

/// `value` as a key, as `stage.json` holds it: through text, where an f32 is its shortest
/// decimal (`serde_json::to_value` and `json!` widen it to an f64 other than the one the
/// file reads back, and no key with one would ever match).
pub fn key_of(value: &impl Serialize) -> Result<serde_json::Value> {
    Ok(serde_json::from_str(&serde_json::to_string(value)?)?)
}

/// The key of an oracle's stage: its configuration, seed and environment.
#[derive(Serialize)]
struct OracleKey<'a> {
    config: &'a OracleConfig,
    seed: u64,
    env: String,
}

/// Steps of an environment's fingerprint: past a race's countdown, its start and first gear.
const FINGERPRINT_STEPS: usize = 1000;

/// A fingerprint of what the environments `spec` makes do: a hash of their observations,
/// rewards and ends over [`FINGERPRINT_STEPS`] steps from seeded resets, under actions drawn
/// from a fixed seed. Stage keys carry it, so that a run after a change to an environment (a
/// car model made more like TORCS's) trains and searches again instead of reusing what the
/// earlier environment produced.
pub fn env_fingerprint(spec: &dyn EnvFactory) -> String {
    let mut env = spec.make();
    let mut observation = vec![0.0; env.observation_space().dim()];
    let mut draws = SplitMix64::new(0x00f1_4e39_0000_0001);
    let mut hash = Fnv::default();
    let mut episode = 0;
    env.reset(Some(episode), &mut observation);
    for _ in 0..FINGERPRINT_STEPS {
        hash.write(&observation);
        let action = env.action_space().sample(&mut draws);
        match env.step(&action, &mut observation) {
            Ok(step) => {
                hash.write(&[
                    step.reward,
                    f64::from(u8::from(step.terminated)),
                    f64::from(u8::from(step.truncated)),
                ]);
                if step.done() {
                    episode += 1;
                    env.reset(Some(episode), &mut observation);
                }
            }
            Err(_) => hash.write(&[f64::NAN]),
        }
    }
    format!("{:016x}", hash.0)
}

/// FNV-1a over the bits of numbers: a fingerprint, not a defence against anyone. Written out
/// rather than std's `DefaultHasher`, whose algorithm may change between Rust releases: a key
/// kept on disk must not.
struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    fn write(&mut self, values: &[f64]) {
        for value in values {
            self.write_bytes(&value.to_bits().to_le_bytes());
        }
    }

    fn write_bytes(&mut self, bytes: &[u8]) {
        for &byte in bytes {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// A fingerprint of the templates `sketch` gives for `env`'s sensors and actions, in their
/// order: a search's stage key holds it, so that a change in how templates are enumerated
/// (not only in the sketch's text) makes the search run again.
pub fn templates_fingerprint(sketch: &Sketch, env: &dyn EnvFactory) -> String {
    let env = env.make();
    let actions = match env.action_space() {
        ActionSpace::Discrete { names } => names.len(),
        ActionSpace::Continuous(_) => 0,
    };
    let mut hash = Fnv::default();
    match sketch.templates(env.observation_space().names(), actions) {
        Ok(templates) => {
            for template in templates {
                hash.write_bytes(template.expr.to_string().as_bytes());
                hash.write_bytes(b"\n");
            }
        }
        Err(error) => hash.write_bytes(error.to_string().as_bytes()),
    }
    format!("{:016x}", hash.0)
}

/// The oracle trained per `config` and `seed` into `dir` as the stage `name` (or reused from
/// an earlier run's), and the stage's key, which the searches that imitate it include in
/// theirs.
pub fn oracle_stage(
    pipeline: &mut Pipeline,
    name: String,
    dir: &Path,
    config: &OracleConfig,
    seed: u64,
) -> Result<(NeuralPolicy, serde_json::Value)> {
    let env = env_fingerprint(&pirl_neural::env_spec(config)?);
    let key = key_of(&OracleKey { config, seed, env })?;
    let (network, _) = pipeline.stage(
        name,
        dir,
        &key,
        |dir| load_oracle(dir).ok().map(|(_, network)| network),
        |dir, observer| Ok(train_fresh(config, seed, dir, observer)?.network),
    )?;
    Ok((NeuralPolicy::new(network), key))
}

/// The key of a search stage: every choice of `config`, with its sketch as `sketch_text` (the
/// text it was parsed from) and as the templates it gives ([`templates_fingerprint`]), the
/// search's [`pirl_ndps::SEARCH_REVISION`], what the search imitates (`oracle`: the oracle
/// stage's key, or null for a search without one), and the environment it races in (`env`, by
/// its [`env_fingerprint`]).
pub fn search_key(
    config: &SearchConfig,
    sketch_text: &str,
    oracle: &serde_json::Value,
    env: &dyn EnvFactory,
) -> serde_json::Value {
    // No f32 here: every number is an f64 or an integer, which `json!` keeps.
    serde_json::json!({
        "oracle": oracle,
        "env": env_fingerprint(env),
        "search_revision": pirl_ndps::SEARCH_REVISION,
        "sketch": sketch_text,
        "templates": templates_fingerprint(&config.sketch, env),
        "max_size": config.sketch.max_size(),
        "max_ifs": config.sketch.max_ifs(),
        "window": config.window,
        "capacity": config.capacity,
        "create_episodes": config.create_episodes,
        "update_episodes": config.update_episodes,
        "reward_episodes": config.reward_episodes,
        "initial_templates": config.initial_templates,
        "initial_simulated": config.initial_simulated,
        "pool_size": config.pool_size,
        "simulated_per_iteration": config.simulated_per_iteration,
        "max_iterations": config.max_iterations,
        "patience": config.patience,
        "fitter": format!("{:?}", config.fitter),
        "weighting": format!("{:?}", config.weighting),
        "bound": config.bound,
        "objective": format!("{:?}", config.objective),
        "ridge": config.ridge,
        "perturbations": format!("{:?}", config.perturbations),
        "tuning": config.tuning.as_ref().map(|t| serde_json::json!({
            "evaluations": t.evaluations,
            "reach": t.reach,
            "perturbations": format!("{:?}", t.perturbations),
            "starts": t.starts,
            "min_step": t.min_step,
        })),
        "seed": config.seed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stage that writes `value` to `dir/value` and counts its runs.
    fn counted(
        pipeline: &mut Pipeline,
        dir: &Path,
        key: &str,
        value: &str,
        runs: &mut usize,
    ) -> Result<(String, bool)> {
        pipeline.stage(
            "count".into(),
            dir,
            &key,
            |dir| std::fs::read_to_string(dir.join("value")).ok(),
            |dir, _| {
                *runs += 1;
                std::fs::write(dir.join("value"), value).map_err(ExperimentError::io(dir))?;
                Ok(value.to_string())
            },
        )
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("pirl-pipeline-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn an_environments_fingerprint_repeats_and_tells_environments_apart() {
        use pirl_envs::{EnvOptions, EnvSpec};
        let spec = |id: &str, options: EnvOptions| EnvSpec::new(id, &options).unwrap();
        let cartpole = spec("CartPole-v1", EnvOptions::default());
        assert_eq!(env_fingerprint(&cartpole), env_fingerprint(&cartpole));
        let acrobot = spec("Acrobot-v1", EnvOptions::default());
        assert_ne!(env_fingerprint(&cartpole), env_fingerprint(&acrobot));
        let race = |grip| {
            spec(
                "Racing-v0",
                EnvOptions {
                    grip: Some(grip),
                    ..EnvOptions::default()
                },
            )
        };
        assert_ne!(
            env_fingerprint(&race(1.0)),
            env_fingerprint(&race(0.999)),
            "a car that grips a little less is another car"
        );
    }

    #[test]
    fn a_stage_is_reused_for_its_key_and_rerun_for_another_or_when_fresh() {
        let out = scratch("keys");
        let dir = out.join("stage");
        let mut runs = 0;
        let mut observer = ();
        let mut pipeline = Pipeline::new(&out, false, &mut observer);
        assert_eq!(
            counted(&mut pipeline, &dir, "a", "1", &mut runs).unwrap(),
            ("1".into(), false)
        );
        assert_eq!(
            counted(&mut pipeline, &dir, "a", "2", &mut runs).unwrap(),
            ("1".into(), true)
        );
        assert_eq!(
            counted(&mut pipeline, &dir, "b", "3", &mut runs).unwrap(),
            ("3".into(), false)
        );
        assert_eq!(runs, 2);
        let reused: Vec<bool> = pipeline.stages().iter().map(|s| s.reused).collect();
        assert_eq!(reused, [false, true, false]);
        let mut fresh = Pipeline::new(&out, true, &mut observer);
        assert_eq!(
            counted(&mut fresh, &dir, "b", "4", &mut runs).unwrap(),
            ("4".into(), false)
        );
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn a_key_with_single_precision_numbers_matches_itself_read_back() {
        let out = scratch("floats");
        let dir = out.join("stage");
        let mut observer = ();
        let mut pipeline = Pipeline::new(&out, false, &mut observer);
        let key = (0.995_f32, 3e-4_f32, 0.1_f64);
        let make = |_: &Path, _: &mut dyn Observer| Ok(());
        assert!(
            !pipeline
                .stage("a".into(), &dir, &key, |_| Some(()), make)
                .unwrap()
                .1
        );
        assert!(
            pipeline
                .stage("a".into(), &dir, &key, |_| Some(()), make)
                .unwrap()
                .1
        );
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn a_stage_that_failed_or_whose_result_is_gone_runs_again() {
        let out = scratch("failed");
        let dir = out.join("stage");
        let mut observer = ();
        let mut pipeline = Pipeline::new(&out, false, &mut observer);
        let mut runs = 0;
        counted(&mut pipeline, &dir, "a", "1", &mut runs).unwrap();
        // A failed rerun (another key) leaves no key behind: the next run starts over.
        let failed: Result<((), bool)> = pipeline.stage(
            "fail".into(),
            &dir,
            &"b",
            |_| Some(()),
            |_, _| Err(ExperimentError::Interrupted),
        );
        assert!(matches!(failed, Err(ExperimentError::Interrupted)));
        assert!(!dir.join(STAGE_FILE).exists());
        assert_eq!(
            counted(&mut pipeline, &dir, "a", "2", &mut runs).unwrap(),
            ("2".into(), false)
        );
        // A result that no longer reads is made again.
        std::fs::remove_file(dir.join("value")).unwrap();
        assert_eq!(
            counted(&mut pipeline, &dir, "a", "3", &mut runs).unwrap(),
            ("3".into(), false)
        );
        assert_eq!(runs, 3);
        std::fs::remove_dir_all(&out).unwrap();
    }
}
