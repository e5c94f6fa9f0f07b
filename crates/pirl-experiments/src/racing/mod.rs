//! The paper's racing experiment, its main results: Tables 1–5 and Figures 3–4.
//!
//! On each training track (CG Speedway number 1, Aalborg) a TD3 oracle learns to drive
//! `Racing-v0` from the 29 sensors, and five searches find programs: NDPS over the PID sketch,
//! and the ablations NoIF (the sketch without conditionals), NoAug (no history augmentation),
//! NoSketch (the unrestricted grammar, same budget) and Naive (no oracle: θ chosen for the lap
//! time directly). Beyond the paper, every search but Naive's ends by tuning its program's θ on
//! the lap time (`pirl_ndps::Tuning`: the structure imitation chose, θ moved around the fitted
//! values) with a tenth less and a tenth more grip too ([`TUNING_GRIP_MARGIN`]), and lift and
//! project (PROPEL, `pirl_propel`) starts from the NDPS program and improves it. Every driver
//! races 3 laps from a standing start; the oracle,
//! NDPS and PROPEL also race with RPM and TrackPos blocked (Table 3, Figure 4 for the first two)
//! and on two tracks they never saw (Tables 4–5).
//!
//! The pipeline's directory receives:
//! - `oracles/Racing-<track>/`: each oracle, as `pirl train-oracle` writes it;
//! - `search/<track>-<variant>/`: each search's record, as `pirl search` writes it;
//! - `propel/<track>/`: the rounds of lift and project from the NDPS program, as `pirl propel`
//!   writes them;
//! - `programs/<track>-<variant>.pirl`: the programs found, and `<track>-<variant>-rounded.pirl`
//!   the same with their constants rounded;
//! - `figure3-<track>.png`, `figure4-<track>.png`: steering against distance, oracle and program;
//!   metres before a crash against the blocking probability;
//! - `racing.md` and `racing.json`: the tables with the paper's figures, and the time per stage.

mod evaluate;
mod report;

use crate::error::{ExperimentError, Result};
use crate::pipeline::{oracle_stages, search_key, OracleStage, Pipeline};
use crate::propel::PropelStage;
use crate::record::{finished_programs, search_into, write, write_program};
use crate::{budget_name, read_programs, shipped_oracle_config, Programs, EVALUATION_SEED};
use evaluate::evaluate_track;
use pirl_core::{EnvFactory, Objective};
use pirl_envs::racing::race::RaceScore;
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{Program, Sketch, PID_SKETCH, UNRESTRICTED_SKETCH};
use pirl_ndps::{paper, Perturbation, Runner, SearchConfig, Tuning};
use pirl_neural::{NeuralPolicy, OracleConfig};
use pirl_propel::store::LoopIdentity;
use pirl_propel::PropelConfig;
pub use report::{Blocked, Entry, Imitation, PaperRow, RacingReport, Transfer};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// A run of the racing tables: the seed, the budget, which training tracks, which sketch, and
/// the objective and grip margin of its searches.
#[derive(Clone, Debug, PartialEq)]
pub struct RacingTables {
    /// The seed of oracle training and of the searches.
    pub seed: u64,
    /// A smoke run on tiny budgets, to check the pipeline end to end; its numbers mean nothing.
    pub quick: bool,
    /// Only this training track (`g-track-1` or `aalborg`), with its transfer tracks.
    pub track: Option<String>,
    /// A sketch for NDPS, NoAug, NoIF (without its conditionals) and Naive instead of the
    /// built-in PID sketch: its name (for errors) and text.
    pub sketch: Option<(String, String)>,
    /// Race every program the searches score with the tyres' grip this fraction below and
    /// above the car's too, and score it by the slowest race ([`grip_perturbations`]; 0, the
    /// tables': the paper's search, on the car as it is).
    pub grip_margin: f64,
    /// What the searches maximise.
    pub objective: RaceObjective,
    /// Programs each search but Naive's tries when it tunes the program it found
    /// (`pirl_ndps::Tuning`): `None` the budget's own (120 races, 4 on the smoke budget), 0
    /// no tuning, the paper's searches.
    pub tuning: Option<usize>,
    /// The tuning races every program it tries with the tyres' grip this fraction below and
    /// above the car's too ([`TUNING_GRIP_MARGIN`] in the tables; 0: on the car alone).
    pub tuning_grip_margin: f64,
}

/// The grip margin the tables' tunings race with: a tenth below and above the car's grip.
/// Tuned on the car alone, the NDPS programs of seeds 0–2 on CG Speedway 1 crashed there with
/// 0.95 of its grip and on both tracks they had never seen; tuned with this margin, 5 of the 6
/// CG Speedway programs of NDPS and PROPEL over those seeds lapped both transfer tracks in
/// real TORCS, and all 12 of NDPS's and PROPEL's programs lapped their training tracks there.
pub const TUNING_GRIP_MARGIN: f64 = 0.1;

/// `tuning` with the race on `track` (with the brake as an action if `brake`) with the tyres'
/// grip a fraction `margin` below and above the car's among its environments
/// ([`grip_perturbations`]).
pub fn tuning_with_grip_margin(
    tuning: Option<Tuning>,
    track: &str,
    brake: bool,
    margin: f64,
) -> Result<Option<Tuning>> {
    let perturbations = grip_perturbations(track, brake, margin)?;
    Ok(tuning.map(|tuning| Tuning {
        perturbations,
        ..tuning
    }))
}

/// What a racing search maximises over a program's races, all of which it must finish.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RaceObjective {
    /// The average lap: the paper's tables' first column.
    #[default]
    LapTime,
    /// The reward per step: the paper's tables' second column, the
    /// reward of its Algorithm 1's `collect_reward`, which pays for speed along the track's
    /// axis less the speed's part across it and off it.
    RewardPerStep,
}

impl RaceObjective {
    /// The objective for races in `spec`.
    pub fn for_race(self, spec: &EnvSpec) -> Arc<dyn Objective> {
        let max_steps = spec.max_steps();
        Arc::new(match self {
            RaceObjective::LapTime => RaceScore::lap_time(LAPS, max_steps),
            RaceObjective::RewardPerStep => RaceScore::reward_per_step(max_steps),
        })
    }
}

/// A training track, its two transfer tracks, and the paper's figures for it.
struct TrainingTrack {
    name: &'static str,
    transfer: [&'static str; 2],
    /// Table 1: lap time (s) and reward per step of DRL, Naive, NoAug, NoSketch, NoIF and NDPS
    /// (`None`: the paper's timeout).
    table1: [Option<(f64, f64)>; 6],
    /// Table 2: steering standard deviation of DRL and NDPS.
    table2: [f64; 2],
    /// Table 3: metres before a crash of DRL and NDPS at p = 50% and 90%.
    table3: [[f64; 2]; 2],
    /// Tables 4–5: on each transfer track, where DRL crashed (m), and NDPS's lap and reward.
    transfer_paper: [(f64, f64, f64); 2],
    /// The program the paper prints as NDPS's for this track, raced beside ours.
    paper_program: &'static str,
}

const TRACKS: [TrainingTrack; 2] = [
    TrainingTrack {
        name: "g-track-1",
        transfer: ["g-track-2", "eroad"],
        table1: [
            Some((54.27, 118.39)),
            Some((127.09, 58.72)),
            None,
            None,
            Some((61.60, 115.25)),
            Some((61.56, 115.32)),
        ],
        table2: [0.5981, 0.1312],
        table3: [[21.0, 17.0], [1976.0, 200.0]],
        transfer_paper: [(1608.0, 100.57, 110.18), (1902.0, 111.59, 98.21)],
        paper_program: include_str!("../../../../examples/policies/cg-speedway-1.pirl"),
    },
    TrainingTrack {
        name: "aalborg",
        transfer: ["alpine-2", "ruudskogen"],
        table1: [
            Some((109.66, 71.23)),
            None,
            None,
            None,
            Some((165.13, 52.81)),
            Some((158.87, 54.91)),
        ],
        table2: [0.9008, 0.2483],
        table3: [[71.0, 20.0], [1477.0, 287.0]],
        transfer_paper: [(1688.0, 196.68, 67.49), (3232.0, 199.77, 57.69)],
        paper_program: include_str!("../../../../examples/policies/aalborg.pirl"),
    },
];

/// The searches, in Table 1's order after DRL, and PROPEL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Variant {
    Naive,
    NoAug,
    NoSketch,
    NoIf,
    Ndps,
    /// Not a search of the paper's: lift and project from the NDPS program.
    Propel,
}

/// The searches, in Table 1's order (PROPEL, after them, starts from NDPS's program).
const VARIANTS: [Variant; 5] = [
    Variant::Naive,
    Variant::NoAug,
    Variant::NoSketch,
    Variant::NoIf,
    Variant::Ndps,
];

impl Variant {
    fn name(self) -> &'static str {
        match self {
            Variant::Naive => "naive",
            Variant::NoAug => "noaug",
            Variant::NoSketch => "nosketch",
            Variant::NoIf => "noif",
            Variant::Ndps => "ndps",
            Variant::Propel => "propel",
        }
    }

    fn label(self) -> &'static str {
        match self {
            Variant::Naive => "Naive",
            Variant::NoAug => "NoAug",
            Variant::NoSketch => "NoSketch",
            Variant::NoIf => "NoIF",
            Variant::Ndps => "NDPS",
            Variant::Propel => "PROPEL",
        }
    }
}

/// Laps of every race, as the paper races.
pub const LAPS: usize = 3;
/// Races with blocked sensors, each with its own fault sequence, averaged for every point of
/// Table 3 and Figure 4 (seeds `EVALUATION_SEED`, `EVALUATION_SEED + 1`, …).
const FAULT_SEEDS: u64 = 5;
/// The sensors Table 3 blocks.
const BLOCKED: [&str; 2] = ["rpm", "trackPos"];
/// A race is given up after this long (s), far beyond any finished one.
const MAX_SECONDS: f64 = 900.0;
/// PROPEL's rounds of lift and project, and each lift's environment steps (a fifth of an
/// oracle's training), on the default budget and on the smoke budget.
const PROPEL_BUDGET: (usize, usize) = (3, 30_000);
const PROPEL_SMOKE_BUDGET: (usize, usize) = (1, 500);

/// The tables' search over `sketch` (on the smoke budget if `quick`) in the race `spec`, by
/// `objective`: the oracle's race creates the histories, the program's race augments them
/// at each iteration and scores it. (The paper drives one lap for each; a lap from a standing
/// start is not the laps that follow it, and programs that finish the first crashed in the
/// second.)
pub fn race_search(
    spec: &EnvSpec,
    objective: RaceObjective,
    sketch: Sketch,
    seed: u64,
    quick: bool,
) -> SearchConfig {
    let objective = objective.for_race(spec);
    if quick {
        paper::racing_smoke(sketch, objective, seed)
    } else {
        paper::racing(sketch, objective, seed)
    }
}

/// The race on `track` (with the brake as an action if `brake`) with the tyres' grip a
/// fraction `margin` below and above the car's, as two [`Perturbation`]s (none for a margin
/// of 0): a search given them scores each program by the slowest of its three races, and so
/// prefers programs that do not finish only on the car exactly as simulated. (With a margin of
/// 0.03 the tables' searches of seed 0 found programs that lap less often in real TORCS than
/// those found without one, and that drive less far with sensors blocked.)
pub fn grip_perturbations(track: &str, brake: bool, margin: f64) -> Result<Vec<Perturbation>> {
    if !(0.0..1.0).contains(&margin) {
        return Err(ExperimentError::Input(format!(
            "a grip margin is a fraction from 0 up to 1, not {margin}"
        )));
    }
    if margin == 0.0 {
        return Ok(Vec::new());
    }
    [1.0 - margin, 1.0 + margin]
        .into_iter()
        .map(|grip| {
            Ok(Perturbation {
                name: format!("grip {grip}"),
                env: Arc::new(race_spec_with(track, brake, grip)?),
            })
        })
        .collect()
}

/// The environment the searches imitate and race in: the race the tables judge (`LAPS` laps
/// from a standing start) on `track`, with the brake as an action if `brake` (the tables'
/// oracles and programs steer and throttle only).
pub fn race_spec(track: &str, brake: bool) -> Result<EnvSpec> {
    race_spec_with(track, brake, 1.0)
}

/// [`race_spec`] with the tyres' grip a factor `grip` on the car's.
fn race_spec_with(track: &str, brake: bool, grip: f64) -> Result<EnvSpec> {
    let options = EnvOptions {
        track: Some(track.to_string()),
        brake: Some(brake),
        laps: Some(LAPS),
        grip: Some(grip),
        ..EnvOptions::default()
    };
    EnvSpec::new("Racing-v0", &options).map_err(|e| ExperimentError::Input(e.to_string()))
}

/// The sketch that guides every search but NoSketch's, and its text.
struct Guide {
    sketch: Sketch,
    text: String,
}

impl Guide {
    /// The run's sketch, or the built-in PID sketch.
    fn new(run: &RacingTables) -> Result<Self> {
        Ok(match &run.sketch {
            Some((name, text)) => {
                let sketch =
                    Sketch::parse(text).map_err(|e| ExperimentError::Input(format!("{name}:{e}")))?;
                Self {
                    sketch,
                    text: text.clone(),
                }
            }
            None => Self {
                sketch: Sketch::pid(),
                text: PID_SKETCH.to_string(),
            },
        })
    }

    /// The sketch `variant` searches, and its text.
    fn for_variant(&self, variant: Variant) -> (Sketch, &str) {
        match variant {
            Variant::NoIf => (self.sketch.clone().with_max_ifs(0), &self.text),
            Variant::NoSketch => (Sketch::unrestricted(), UNRESTRICTED_SKETCH),
            _ => (self.sketch.clone(), &self.text),
        }
    }
}

/// What each training track's stages produced.
struct Trained {
    track: &'static TrainingTrack,
    oracle: NeuralPolicy,
    programs: Vec<(Variant, Programs)>,
}

impl RacingTables {
    /// The search of `variant` in the race `spec` on `track`.
    fn search_config(
        &self,
        track: &str,
        spec: &EnvSpec,
        variant: Variant,
        guide: &Guide,
    ) -> Result<SearchConfig> {
        let (sketch, _) = guide.for_variant(variant);
        let search = race_search(spec, self.objective, sketch, self.seed, self.quick);
        let initial_simulated = match variant {
            Variant::Naive if !self.quick => paper::RACING_NAIVE_COMBINATIONS,
            _ => search.initial_simulated,
        };
        Ok(SearchConfig {
            update_episodes: usize::from(variant != Variant::NoAug),
            initial_simulated,
            // The Naive search has nothing but the objective to begin with.
            tuning: tuning_with_grip_margin(
                match self.tuning {
                    _ if variant == Variant::Naive => None,
                    None => search.tuning.clone(),
                    Some(evaluations) => paper::RACING_TUNING.with_evaluations(evaluations),
                },
                track,
                false,
                self.tuning_grip_margin,
            )?,
            perturbations: grip_perturbations(track, false, self.grip_margin)?,
            ..search
        })
    }

    /// Runs the tables' stages in `pipeline` (reusing what an earlier run finished), races
    /// every driver, draws the figures, and writes `racing.md` and `racing.json` into its
    /// directory.
    pub fn run(&self, pipeline: &mut Pipeline) -> Result<RacingReport> {
        let started = Instant::now();
        if let Some(only) = &self.track {
            if !TRACKS.iter().any(|t| t.name == only) {
                return Err(ExperimentError::Input(format!(
                    "training track {only}: the paper trains on g-track-1 and aalborg"
                )));
            }
        }
        let guide = Guide::new(self)?;
        let tracks: Vec<&TrainingTrack> = TRACKS
            .iter()
            .filter(|t| self.track.as_ref().is_none_or(|only| only == t.name))
            .collect();
        // The oracles, trained side by side; then each track's searches and PROPEL, the two
        // tracks side by side (a search fits on every core only now and then, and races one
        // car at a time); then the evaluation.
        let per_track = VARIANTS.len() + 1;
        pipeline.plan(tracks.len() * (1 + per_track) + 1);
        let oracles = self.oracles(pipeline, &tracks)?;
        let guide = &guide;
        let jobs = tracks
            .into_iter()
            .zip(oracles)
            .map(|(track, (oracle, oracle_key))| {
                (per_track, move |pipeline: &mut Pipeline<'_>| {
                    self.track_stages(pipeline, guide, track, oracle, &oracle_key)
                })
            })
            .collect();
        let trained: Vec<Trained> = pipeline.side_by_side(jobs)?;
        let out = pipeline.out().to_path_buf();
        let mut report = RacingReport {
            seed: self.seed,
            budget: budget_name(self.quick),
            laps: LAPS,
            evaluation_seed: EVALUATION_SEED,
            tuning_grip_margin: self.tuning_grip_margin,
            ..RacingReport::default()
        };
        pipeline.always(
            "evaluate: every race, blocked sensors and transfer".into(),
            || {
                trained
                    .iter()
                    .try_for_each(|t| evaluate_track(&out, self.quick, t, &mut report))
            },
        )?;
        report.stages = pipeline.stages().to_vec();
        report.seconds = started.elapsed().as_secs_f64();
        report.document = report.document();
        write(&out.join("racing.md"), report.document.to_markdown().as_bytes())?;
        write(&out.join("racing.json"), &serde_json::to_vec_pretty(&report)?)?;
        Ok(report)
    }

    /// `track`'s searches, one variant after another, then PROPEL from NDPS's program: with
    /// `oracle` (whose stage's key is `oracle_key`), what the track's tables race.
    fn track_stages(
        &self,
        pipeline: &mut Pipeline,
        guide: &Guide,
        track: &'static TrainingTrack,
        oracle: NeuralPolicy,
        oracle_key: &serde_json::Value,
    ) -> Result<Trained> {
        let searches = Searches {
            run: self,
            guide,
            track: track.name,
            spec: race_spec(track.name, false)?,
            oracle: &oracle,
            oracle_key,
        };
        let mut programs = VARIANTS
            .into_iter()
            .map(|variant| Ok((variant, searches.program(pipeline, variant)?)))
            .collect::<Result<Vec<_>>>()?;
        let ndps = &programs.last().expect("NDPS is the last search").1.program;
        let propelled = searches.propel(pipeline, ndps)?;
        programs.push((Variant::Propel, propelled));
        Ok(Trained {
            track,
            oracle,
            programs,
        })
    }

    /// The oracle of each of `tracks` (trained, side by side, or reused if one trained with
    /// the same configuration and seed is there), and its stage's key.
    fn oracles(
        &self,
        pipeline: &mut Pipeline,
        tracks: &[&TrainingTrack],
    ) -> Result<Vec<(NeuralPolicy, serde_json::Value)>> {
        let stages = tracks
            .iter()
            .map(|track| {
                let config = self.oracle_config(track.name)?;
                Ok(OracleStage {
                    name: format!("oracle {} ({})", track.name, config.algo.name()),
                    dir: pipeline
                        .out()
                        .join("oracles")
                        .join(format!("Racing-{}", track.name)),
                    config,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        oracle_stages(pipeline, &stages, self.seed)
    }

    fn oracle_config(&self, track: &str) -> Result<OracleConfig> {
        let mut config = shipped_oracle_config("Racing-v0", self.quick)?;
        config.track = Some(track.to_string());
        Ok(config)
    }
}

/// Where a program goes: `suffix` is empty for the search's answer, `-rounded` for it rounded.
fn program_path(out: &Path, track: &str, variant: Variant, suffix: &str) -> PathBuf {
    out.join("programs")
        .join(format!("{track}-{}{suffix}.pirl", variant.name()))
}

/// One training track's searches: what every variant's search shares.
struct Searches<'a> {
    run: &'a RacingTables,
    guide: &'a Guide,
    track: &'static str,
    /// The race the searches imitate in and are scored by.
    spec: EnvSpec,
    oracle: &'a NeuralPolicy,
    /// The oracle stage's key: a search of another oracle is another search.
    oracle_key: &'a serde_json::Value,
}

impl Searches<'_> {
    /// The program `variant` finds (reused if an earlier run with the same oracle and search
    /// finished it), also written to `programs/`.
    fn program(&self, pipeline: &mut Pipeline, variant: Variant) -> Result<Programs> {
        let track = self.track;
        let dir = pipeline
            .out()
            .join("search")
            .join(format!("{track}-{}", variant.name()));
        let stage = format!("search {track} {}", variant.label());
        let config = self.run.search_config(track, &self.spec, variant, self.guide)?;
        let (_, sketch_text) = self.guide.for_variant(variant);
        // Naive imitates nothing: its key names no oracle.
        let key = match variant {
            Variant::Naive => search_key(&config, sketch_text, &serde_json::Value::Null, &self.spec),
            _ => search_key(&config, sketch_text, self.oracle_key, &self.spec),
        };
        let spec = &self.spec;
        let optimiser = if self.run.quick {
            paper::RACING_SMOKE_BAYES
        } else {
            paper::RACING_BAYES
        };
        let (program, _) = pipeline.stage(stage.clone(), &dir, &key, read_programs, |dir, observer| {
            let runner = Runner::new(config);
            let found = search_into(&stage, dir, runner, observer, |runner| match variant {
                Variant::Naive => runner.run_naive(spec, &optimiser),
                _ => runner.run(spec, &mut self.oracle.clone()),
            })?;
            finished_programs(found)
        })?;
        write_program(
            &program_path(pipeline.out(), track, variant, ""),
            &program.program,
        )?;
        write_program(
            &program_path(pipeline.out(), track, variant, "-rounded"),
            &program.rounded,
        )?;
        Ok(program)
    }

    /// PROPEL from `start` (the NDPS program): lifts by TD3 from the oracle's configuration,
    /// projections by NDPS's search (reused if an earlier run with the same start and budget
    /// finished it), its programs also written to `programs/`.
    fn propel(&self, pipeline: &mut Pipeline, start: &Program) -> Result<Programs> {
        let track = self.track;
        let (rounds, lift_steps) = if self.run.quick {
            PROPEL_SMOKE_BUDGET
        } else {
            PROPEL_BUDGET
        };
        let projection = self
            .run
            .search_config(track, &self.spec, Variant::Propel, self.guide)?;
        let (_, sketch_text) = self.guide.for_variant(Variant::Propel);
        let config = PropelConfig {
            lift_steps,
            ..PropelConfig::new(
                self.run.oracle_config(track)?,
                projection.clone(),
                rounds,
                self.run.seed,
            )
        };
        let program = PropelStage {
            name: format!("propel {track} from NDPS"),
            dir: pipeline.out().join("propel").join(track),
            identity: LoopIdentity::new(format!("Racing-v0 on {track}"), config.seed),
            projection_key: search_key(&projection, sketch_text, &serde_json::Value::Null, &self.spec),
            config,
            env: Arc::new(self.spec.clone()),
        }
        .run(pipeline, start, (None, &serde_json::Value::Null))?;
        for (suffix, written) in [("", &program.program), ("-rounded", &program.rounded)] {
            write_program(
                &program_path(pipeline.out(), track, Variant::Propel, suffix),
                written,
            )?;
        }
        Ok(program)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grip_margin_is_a_race_with_less_grip_and_one_with_more() {
        let races = grip_perturbations("g-track-1", false, 0.03).unwrap();
        let names: Vec<&str> = races.iter().map(|race| race.name.as_str()).collect();
        assert_eq!(names, ["grip 0.97", "grip 1.03"]);
        assert_eq!(races[0].env.id(), "Racing-v0");
        assert!(grip_perturbations("g-track-1", false, 0.0).unwrap().is_empty());
        for margin in [1.0, -0.1, f64::NAN] {
            let error = grip_perturbations("g-track-1", false, margin).unwrap_err();
            assert!(error.to_string().contains("grip margin"), "{error}");
        }
    }

    #[test]
    fn the_tables_tune_with_a_tenth_less_and_a_tenth_more_grip_and_naive_does_not_tune() {
        let tables = RacingTables {
            seed: 0,
            quick: false,
            track: None,
            sketch: None,
            grip_margin: 0.0,
            objective: RaceObjective::LapTime,
            tuning: None,
            tuning_grip_margin: TUNING_GRIP_MARGIN,
        };
        let guide = Guide::new(&tables).unwrap();
        let spec = race_spec("aalborg", false).unwrap();
        let config =
            |tables: &RacingTables, variant| tables.search_config("aalborg", &spec, variant, &guide).unwrap();
        let tuning = config(&tables, Variant::Ndps).tuning.unwrap();
        assert_eq!(tuning.evaluations, paper::RACING_TUNING.evaluations);
        let names: Vec<&str> = tuning.perturbations.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["grip 0.9", "grip 1.1"]);
        assert!(
            config(&tables, Variant::Ndps).perturbations.is_empty(),
            "the search itself races the car alone"
        );
        assert!(config(&tables, Variant::Naive).tuning.is_none());
        let alone = RacingTables {
            tuning_grip_margin: 0.0,
            ..tables.clone()
        };
        assert!(config(&alone, Variant::Propel)
            .tuning
            .unwrap()
            .perturbations
            .is_empty());
        let key = |tables: &RacingTables| {
            let config = config(tables, Variant::Ndps);
            search_key(&config, PID_SKETCH, &serde_json::Value::Null, &spec)
        };
        assert_ne!(key(&tables), key(&alone), "the margin is in the stage's key");
    }
}
