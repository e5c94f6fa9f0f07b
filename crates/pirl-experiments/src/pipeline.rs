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
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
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
/// Stop requests are not its to answer: the stages stop at `pirl_core::stop`. It is `Send`, since
/// the stages of [`Pipeline::side_by_side`] run on other threads too.
pub trait Observer: Send {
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

/// The observer of the job [`Pipeline::side_by_side`] runs on the calling thread: the run's,
/// told everything, through the lock the other jobs share.
struct Lead<'a, 'o>(&'a Mutex<&'o mut dyn Observer>);

/// The observer of a job [`Pipeline::side_by_side`] runs on another thread: which of its stages
/// start or are reused, told to the run's. What goes on within them (a training's progress, a
/// search's steps) only the calling thread's job shows, so that two do not draw over each other.
struct Beside<'a, 'o>(&'a Mutex<&'o mut dyn Observer>);

/// The observer behind `lock`, held until the call returns (a panic while it was held leaves it
/// as it was: it only shows progress).
fn observer<'a, 'o>(
    lock: &'a Mutex<&'o mut dyn Observer>,
) -> std::sync::MutexGuard<'a, &'o mut dyn Observer> {
    lock.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl Observer for Lead<'_, '_> {
    fn stage_started(&mut self, stage: &str, place: Place) {
        observer(self.0).stage_started(stage, place);
    }
    fn stage_reused(&mut self, stage: &str, place: Place) {
        observer(self.0).stage_reused(stage, place);
    }
    fn training(&mut self, env: &str, progress: &Progress) {
        observer(self.0).training(env, progress);
    }
    fn training_ended(&mut self) {
        observer(self.0).training_ended();
    }
    fn iteration(&mut self, stage: &str, step: &Iteration) {
        observer(self.0).iteration(stage, step);
    }
    fn round(&mut self, stage: &str, round: &pirl_propel::Round) {
        observer(self.0).round(stage, round);
    }
    fn watcher(&mut self, stage: &str) -> Option<Watcher<'static>> {
        observer(self.0).watcher(stage)
    }
}

impl Observer for Beside<'_, '_> {
    fn stage_started(&mut self, stage: &str, place: Place) {
        observer(self.0).stage_started(stage, place);
    }
    fn stage_reused(&mut self, stage: &str, place: Place) {
        observer(self.0).stage_reused(stage, place);
    }
}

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
    /// Stages numbered before this pipeline's first: those of the run before a job of
    /// [`Pipeline::side_by_side`], and of the jobs before it.
    numbered_before: usize,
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
            numbered_before: 0,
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
            number: self.numbered_before + self.stages.len() + 1,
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
        if let Some(value) = self.reuse(&name, dir, &key, load) {
            return Ok((value, true));
        }
        self.begin(&name, dir)?;
        let started = Instant::now();
        let value = make(dir, &mut *self.observer)?;
        self.finish(name, dir, key, started.elapsed().as_secs_f64())?;
        Ok((value, false))
    }

    /// What `load` reads from `dir` if an earlier run finished the stage `name` there with
    /// `key` (unless the pipeline is `fresh`), the stage then counted as reused.
    fn reuse<T>(
        &mut self,
        name: &str,
        dir: &Path,
        key: &serde_json::Value,
        load: impl FnOnce(&Path) -> Option<T>,
    ) -> Option<T> {
        if self.fresh {
            return None;
        }
        let record = std::fs::read(dir.join(STAGE_FILE))
            .ok()
            .and_then(|bytes| serde_json::from_slice::<StageRecord>(&bytes).ok())
            .filter(|record| &record.key == key)?;
        let value = load(dir)?;
        self.observer.stage_reused(name, self.next_place());
        self.stages.push(Stage {
            stage: name.to_string(),
            seconds: record.seconds,
            reused: true,
        });
        Some(value)
    }

    /// Starts the stage `name`: said to the observer, its folder made, and its earlier key
    /// removed first, since its results are about to change.
    fn begin(&mut self, name: &str, dir: &Path) -> Result<()> {
        self.observer.stage_started(name, self.next_place());
        std::fs::create_dir_all(dir).map_err(ExperimentError::io(dir))?;
        let record_path = dir.join(STAGE_FILE);
        match std::fs::remove_file(&record_path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(ExperimentError::io(&record_path)(e)),
            _ => Ok(()),
        }
    }

    /// Ends the stage `name`, which took `seconds`: its key recorded in `dir`, for a later run
    /// to reuse it.
    fn finish(&mut self, name: String, dir: &Path, key: serde_json::Value, seconds: f64) -> Result<()> {
        let record_path = dir.join(STAGE_FILE);
        let record = serde_json::to_vec_pretty(&StageRecord { key, seconds })?;
        pirl_core::write_atomically(&record_path, &record).map_err(ExperimentError::io(&record_path))?;
        self.stages.push(Stage {
            stage: name,
            seconds,
            reused: false,
        });
        Ok(())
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

    /// Runs `jobs` side by side, each a sequence of stages that needs nothing another makes (a
    /// training track's searches, a task's): as many at once as rayon has threads, each thread
    /// taking the next job when it is done with one. A job is how many stages it runs, so that
    /// they are numbered as one job after the other would number them, and the run itself, on
    /// a pipeline of its own under the same directory. Each job's results are those it gives
    /// alone, since every stage is seeded and thread-count independent. The observer sees every
    /// job's stages start, and what goes on within the calling thread's. The jobs' stages then
    /// follow this pipeline's, in the jobs' order, and their results are returned in it. An
    /// error is the first by that order, once every job has ended (a stop request ends each at
    /// its next stop point, and whatever stages finished are recorded, to be reused). The jobs
    /// beyond the calling thread's run on threads of their own, whose parallel work goes to
    /// rayon's global pool.
    pub fn side_by_side<T, J>(&mut self, jobs: Vec<(usize, J)>) -> Result<Vec<T>>
    where
        T: Send,
        J: FnOnce(&mut Pipeline<'_>) -> Result<T> + Send,
    {
        let count = jobs.len();
        let mut numbered_before = self.numbered_before + self.stages.len();
        let queue: Vec<Mutex<Option<(usize, J)>>> = jobs
            .into_iter()
            .map(|(stages, job)| {
                let first = numbered_before;
                numbered_before += stages;
                Mutex::new(Some((first, job)))
            })
            .collect();
        let next = AtomicUsize::new(0);
        let (out, fresh, planned) = (&self.out, self.fresh, self.planned);
        let work = |observer: &mut dyn Observer| {
            let mut done = Vec::new();
            loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(slot) = queue.get(i) else {
                    return done;
                };
                let taken = slot
                    .lock()
                    .unwrap_or_else(|poisoned| poisoned.into_inner())
                    .take();
                let (numbered_before, job) = taken.expect("each job is taken once");
                let mut pipeline = Pipeline {
                    out: out.clone(),
                    fresh,
                    stages: Vec::new(),
                    planned,
                    numbered_before,
                    observer: &mut *observer,
                };
                let result = job(&mut pipeline);
                done.push((i, result, pipeline.stages));
            }
        };
        let workers = rayon::current_num_threads().clamp(1, count.max(1));
        let observer: &mut dyn Observer = &mut *self.observer;
        let shared = Mutex::new(observer);
        let mut done = std::thread::scope(|scope| {
            let others: Vec<_> = (1..workers)
                .map(|_| scope.spawn(|| work(&mut Beside(&shared))))
                .collect();
            let mut done = work(&mut Lead(&shared));
            for other in others {
                done.extend(
                    other
                        .join()
                        .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
                );
            }
            done
        });
        done.sort_by_key(|(i, _, _)| *i);
        let mut results = Vec::with_capacity(count);
        let mut failed = None;
        for (_, result, stages) in done {
            self.stages.extend(stages);
            match result {
                Ok(value) => results.push(value),
                Err(error) => {
                    failed.get_or_insert(error);
                }
            }
        }
        match failed {
            Some(error) => Err(error),
            None => Ok(results),
        }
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

/// One of [`oracle_stages`]: the stage's name, its folder, and the oracle's configuration.
#[derive(Clone, Debug)]
pub struct OracleStage {
    /// What the stage is called in the run's report.
    pub name: String,
    /// Where the oracle is kept.
    pub dir: PathBuf,
    /// How it is trained.
    pub config: OracleConfig,
}

/// The oracles of `stages`, in order, each trained per its configuration and `seed` into its
/// folder (or reused from an earlier run's), with its stage's key, which the searches that
/// imitate it include in theirs. They are trained side by side ([`Pipeline::side_by_side`]): a
/// training runs on one core and needs nothing another makes, and each is the oracle it would
/// be trained alone, to the bit.
pub fn oracle_stages(
    pipeline: &mut Pipeline,
    stages: &[OracleStage],
    seed: u64,
) -> Result<Vec<(NeuralPolicy, serde_json::Value)>> {
    let jobs = stages
        .iter()
        .map(|stage| {
            (1, move |pipeline: &mut Pipeline<'_>| {
                oracle_stage(pipeline, stage, seed)
            })
        })
        .collect();
    pipeline.side_by_side(jobs)
}

/// The oracle of `stage`, trained with `seed` (or reused), and its stage's key.
fn oracle_stage(
    pipeline: &mut Pipeline,
    stage: &OracleStage,
    seed: u64,
) -> Result<(NeuralPolicy, serde_json::Value)> {
    let key = key_of(&OracleKey {
        config: &stage.config,
        seed,
        env: env_fingerprint(&pirl_neural::env_spec(&stage.config)?),
    })?;
    let (network, _) = pipeline.stage(
        stage.name.clone(),
        &stage.dir,
        &key,
        |dir| load_oracle(dir).ok().map(|(_, network)| network),
        |dir, observer| train_fresh(&stage.config, seed, dir, observer).map(|trained| trained.network),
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
        "tuning": config.tuning.as_ref().map(|t| {
            let mut key = serde_json::json!({
                "evaluations": t.evaluations,
                "reach": t.reach,
                "perturbations": format!("{:?}", t.perturbations),
                "starts": t.starts,
                "min_step": t.min_step,
            });
            // Only where it is on: the keys of the stages that tune without it stay as they were.
            if t.if_free_starts {
                key["if_free_starts"] = true.into();
            }
            key
        }),
        "seed": config.seed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use pirl_neural::Network;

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
    fn oracles_trained_side_by_side_are_those_trained_one_at_a_time_and_are_then_reused() {
        let stages = |out: &Path| -> Vec<OracleStage> {
            ["CartPole-v0", "Pendulum-v1", "MountainCar-v0"]
                .into_iter()
                .map(|env| {
                    let mut config = OracleConfig::default_for(env).unwrap();
                    config.set_total_steps(600);
                    config.eval.every = 300;
                    config.eval.episodes = 2;
                    config.eval.stop_at = None;
                    OracleStage {
                        name: format!("oracle {env}"),
                        dir: out.join(env),
                        config,
                    }
                })
                .collect()
        };
        let run = |out: &Path, threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let mut observer = ();
                let mut pipeline = Pipeline::new(out, false, &mut observer);
                let oracles = oracle_stages(&mut pipeline, &stages(out), 3).unwrap();
                let networks: Vec<Network> = oracles.iter().map(|(o, _)| o.network().clone()).collect();
                let keys: Vec<serde_json::Value> = oracles.into_iter().map(|(_, key)| key).collect();
                let reused: Vec<bool> = pipeline.stages().iter().map(|s| s.reused).collect();
                (networks, keys, reused)
            })
        };
        let alone = scratch("oracles-one-at-a-time");
        let (networks, keys, reused) = run(&alone, 1);
        assert_eq!(reused, [false; 3]);
        let out = scratch("oracles-side-by-side");
        let side_by_side = run(&out, 2);
        assert_eq!(side_by_side, (networks.clone(), keys.clone(), vec![false; 3]));
        assert_eq!(
            run(&out, 2),
            (networks, keys, vec![true; 3]),
            "a rerun reuses them all"
        );
        for dir in [alone, out] {
            std::fs::remove_dir_all(dir).unwrap();
        }
    }

    /// Watches which stages start, and their numbers.
    #[derive(Default)]
    struct Started(Vec<(String, usize)>);

    impl Observer for Started {
        fn stage_started(&mut self, stage: &str, place: Place) {
            self.0.push((stage.to_string(), place.number));
        }
    }

    #[test]
    fn jobs_side_by_side_give_their_stages_and_results_in_order_and_the_first_error() {
        let out = scratch("side-by-side");
        // Job k runs k + 1 stages, each writing its own value; job 1's last fails.
        let run = |threads: usize, fail: bool| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let mut observer = Started::default();
                let mut pipeline = Pipeline::new(&out, true, &mut observer);
                pipeline.always("first".into(), || Ok(())).unwrap();
                let jobs = (0..3)
                    .map(|k: usize| {
                        (k + 1, move |pipeline: &mut Pipeline<'_>| {
                            let mut values = Vec::new();
                            for j in 0..=k {
                                let name = format!("job {k} stage {j}");
                                let dir = pipeline.out().join(format!("{k}-{j}"));
                                let (value, _) = pipeline.stage(
                                    name,
                                    &dir,
                                    &"key",
                                    |_| None,
                                    |_, _| {
                                        if fail && k == 1 && j == 1 {
                                            return Err(ExperimentError::Input("job 1 fails".into()));
                                        }
                                        Ok(10 * k + j)
                                    },
                                )?;
                                values.push(value);
                            }
                            Ok(values)
                        })
                    })
                    .collect();
                let results = pipeline.side_by_side(jobs);
                let stages: Vec<String> = pipeline.stages().iter().map(|s| s.stage.clone()).collect();
                (results, stages, observer.0)
            })
        };
        let (results, stages, started) = run(1, false);
        assert_eq!(results.unwrap(), [vec![0], vec![10, 11], vec![20, 21, 22]]);
        let names = [
            "first",
            "job 0 stage 0",
            "job 1 stage 0",
            "job 1 stage 1",
            "job 2 stage 0",
            "job 2 stage 1",
            "job 2 stage 2",
        ];
        assert_eq!(stages, names);
        let numbered: Vec<(String, usize)> = names.iter().zip(1..).map(|(n, k)| (n.to_string(), k)).collect();
        assert_eq!(started, numbered, "numbered as one job after the other");

        let (results, stages, started) = run(2, false);
        assert_eq!(results.unwrap(), [vec![0], vec![10, 11], vec![20, 21, 22]]);
        assert_eq!(stages, names, "in the jobs' order, whichever thread ran them");
        let mut seen = started.clone();
        seen.sort_by_key(|(_, number)| *number);
        assert_eq!(
            seen, numbered,
            "every job's stages seen, with their numbers: {started:?}"
        );

        let (results, stages, _) = run(2, true);
        let error = results.unwrap_err();
        assert!(error.to_string().contains("job 1 fails"), "{error}");
        assert!(
            stages.contains(&"job 2 stage 2".to_string()),
            "the other jobs ran to their end: {stages:?}"
        );
        std::fs::remove_dir_all(&out).unwrap();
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
