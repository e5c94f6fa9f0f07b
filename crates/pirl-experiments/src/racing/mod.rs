//! The paper's racing experiment, its main results: Tables 1–5 and Figures 3–4.
//!
//! On each training track (CG Speedway number 1, Aalborg) a TD3 oracle learns to drive
//! `Racing-v0` from the 29 sensors, and five searches find programs: NDPS over the PID sketch,
//! and the ablations NoIF (the sketch without conditionals), NoAug (no history augmentation),
//! NoSketch (the unrestricted grammar, same budget) and Naive (no oracle: θ chosen for the lap
//! time directly). Every driver races 3 laps from a standing start; the oracle and NDPS also race
//! with RPM and TrackPos blocked (Table 3, Figure 4) and on two tracks they never saw (Tables
//! 4–5).
//!
//! DIR receives:
//! - `oracles/Racing-<track>/`: each oracle, as `pirl train-oracle` writes it (reused when one
//!   trained with the same configuration and seed is there);
//! - `search/<track>-<variant>/`: each search's record and `summary.json` (reused likewise);
//! - `programs/<track>-<variant>.pirl`: the programs found;
//! - `figure3-<track>.png`, `figure4-<track>.png`: steering against distance, oracle and program;
//!   metres before a crash against the blocking probability;
//! - `racing.md` and `racing.json`: the tables with the paper's figures, and the time per stage.

mod evaluate;
mod report;

use super::{oracle_in, reused_search, save_search, SearchRecord, Stage};
use crate::search::{record_search, search_into};
use crate::show::read_source;
use crate::InputError;
use evaluate::evaluate_track;
use pirl_core::EnvFactory;
use pirl_envs::racing::race::LapTime;
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{Program, Sketch, PID_SKETCH, UNRESTRICTED_SKETCH};
use pirl_ndps::{naive_search, paper, SearchConfig};
use pirl_neural::{NeuralPolicy, OracleConfig};
use report::{markdown, Report};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// Where the oracles, searches, programs, figures and tables go.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// The seed of oracle training and of the searches.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Redo every stage instead of reusing what an earlier run finished.
    #[arg(long)]
    fresh: bool,
    /// A smoke run on tiny budgets, to check the pipeline end to end; its numbers mean nothing.
    #[arg(long)]
    quick: bool,
    /// Only this training track (`g-track-1` or `aalborg`), with its transfer tracks.
    #[arg(long)]
    track: Option<String>,
    /// A sketch file for NDPS, NoAug, NoIF (without its conditionals) and Naive instead of the
    /// built-in PID sketch.
    #[arg(long)]
    sketch: Option<PathBuf>,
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
        paper_program: include_str!("../../../../../examples/policies/cg-speedway-1.pirl"),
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
        paper_program: include_str!("../../../../../examples/policies/aalborg.pirl"),
    },
];

/// The searches, in Table 1's order after DRL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Variant {
    Naive,
    NoAug,
    NoSketch,
    NoIf,
    Ndps,
}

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
        }
    }

    fn label(self) -> &'static str {
        match self {
            Variant::Naive => "Naive",
            Variant::NoAug => "NoAug",
            Variant::NoSketch => "NoSketch",
            Variant::NoIf => "NoIF",
            Variant::Ndps => "NDPS",
        }
    }
}

/// Laps of every race, as the paper races.
const LAPS: usize = 3;
/// Faults, sensor dropouts and the races' seed: apart from the seeds training and search use.
const EVALUATION_SEED: u64 = 12_345;
/// Races with blocked sensors, each with its own fault sequence, averaged for every point of
/// Table 3 and Figure 4 (seeds `EVALUATION_SEED`, `EVALUATION_SEED + 1`, …).
const FAULT_SEEDS: u64 = 5;
/// The sensors Table 3 blocks.
const BLOCKED: [&str; 2] = ["rpm", "trackPos"];
/// A race is given up after this long (s), far beyond any finished one.
const MAX_SECONDS: f64 = 900.0;

impl Args {
    fn budget(&self) -> &'static str {
        super::budget(self.quick)
    }

    fn oracle_config(&self, track: &str) -> anyhow::Result<OracleConfig> {
        let mut config = super::shipped_oracle_config("Racing-v0", self.quick)?;
        config.track = Some(track.to_string());
        Ok(config)
    }

    /// The search of `variant`: the oracle's race creates the histories, the program's race
    /// augments them at each iteration and scores it, by its average lap. (The paper drives one
    /// lap for each; a lap from a standing start is not the laps that follow it, and programs
    /// that finish the first crashed in the second.)
    fn search_config(&self, spec: &EnvSpec, variant: Variant, guide: &Guide) -> SearchConfig {
        let sketch = match variant {
            Variant::NoIf => guide.sketch.clone().with_max_ifs(0),
            Variant::NoSketch => Sketch::unrestricted(),
            _ => guide.sketch.clone(),
        };
        SearchConfig {
            update_episodes: usize::from(variant != Variant::NoAug),
            ..race_search(spec, sketch, self.seed, self.quick)
        }
    }
}

/// The tables' search over `sketch` (on the smoke budget if `quick`) in the race `spec`, by
/// its average lap.
pub(crate) fn race_search(spec: &EnvSpec, sketch: Sketch, seed: u64, quick: bool) -> SearchConfig {
    let objective = Arc::new(LapTime {
        laps: LAPS,
        max_steps: spec.max_steps(),
    });
    if quick {
        paper::racing_smoke(sketch, objective, seed)
    } else {
        paper::racing(sketch, objective, seed)
    }
}

/// The sketch that guides every search but NoSketch's, and its text.
struct Guide {
    sketch: Sketch,
    text: String,
}

impl Guide {
    /// `--sketch`'s file, or the built-in PID sketch.
    fn new(args: &Args) -> anyhow::Result<Self> {
        Ok(match &args.sketch {
            Some(path) => {
                let (name, text) = read_source(path)?;
                let sketch = Sketch::parse(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
                Self { sketch, text }
            }
            None => Self {
                sketch: Sketch::pid(),
                text: PID_SKETCH.to_string(),
            },
        })
    }

    /// The text of the sketch `variant` searches.
    fn text_for(&self, variant: Variant) -> &str {
        match variant {
            Variant::NoSketch => UNRESTRICTED_SKETCH,
            _ => &self.text,
        }
    }
}

/// What `search/<track>-<variant>/summary.json` holds: enough to reuse a finished search.
#[derive(Serialize, Deserialize)]
struct SearchSummary {
    track: String,
    variant: String,
    seed: u64,
    budget: String,
    /// The sketch searched, as written.
    sketch: String,
    seconds: f64,
    score: f64,
}

impl SearchRecord for SearchSummary {
    fn seconds(&self) -> f64 {
        self.seconds
    }
}

/// What each training track's stages produced.
struct Trained {
    track: &'static TrainingTrack,
    oracle: NeuralPolicy,
    programs: Vec<(Variant, Program)>,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let _out = crate::lock_out(&args.out)?;
    let started = Instant::now();
    let mut stages = Vec::new();
    if let Some(only) = &args.track {
        if !TRACKS.iter().any(|t| t.name == only) {
            return Err(InputError(format!(
                "--track {only}: the paper trains on g-track-1 and aalborg"
            ))
            .into());
        }
    }
    let guide = Guide::new(args)?;
    let mut trained = Vec::new();
    for track in TRACKS
        .iter()
        .filter(|t| args.track.as_ref().is_none_or(|only| only == t.name))
    {
        let (oracle, reused) = oracle(args, track.name, &mut stages)?;
        let searches = Searches {
            args,
            guide: &guide,
            track: track.name,
            spec: race_spec(track.name, false)?,
            oracle: &oracle,
            reuse: reused && !args.fresh,
        };
        let programs = VARIANTS
            .into_iter()
            .map(|variant| Ok((variant, searches.program(variant, &mut stages)?)))
            .collect::<anyhow::Result<Vec<_>>>()?;
        trained.push(Trained {
            track,
            oracle,
            programs,
        });
    }

    let evaluating = Instant::now();
    let mut report = Report {
        seed: args.seed,
        budget: args.budget(),
        laps: LAPS,
        evaluation_seed: EVALUATION_SEED,
        table1: Vec::new(),
        imitation: Vec::new(),
        table3: Vec::new(),
        figure4: Vec::new(),
        transfer: Vec::new(),
        stages: Vec::new(),
        seconds: 0.0,
    };
    for t in &trained {
        evaluate_track(args, t, &mut report)?;
    }
    stages.push(Stage {
        stage: "evaluate: every race, blocked sensors and transfer".into(),
        seconds: evaluating.elapsed().as_secs_f64(),
        reused: false,
    });
    report.stages = stages;
    report.seconds = started.elapsed().as_secs_f64();
    let markdown = markdown(&report);
    pirl_core::write_atomically(&args.out.join("racing.md"), markdown.as_bytes())?;
    pirl_core::write_atomically(
        &args.out.join("racing.json"),
        &serde_json::to_vec_pretty(&report)?,
    )?;
    outln!("{}", markdown.trim_end());
    Ok(())
}

/// The environment the searches imitate and race in: the race the tables judge (`LAPS` laps
/// from a standing start), with the brake as an action if `brake` (the tables' oracles and
/// programs steer and throttle only).
pub(crate) fn race_spec(track: &str, brake: bool) -> anyhow::Result<EnvSpec> {
    let options = EnvOptions {
        track: Some(track.to_string()),
        brake: Some(brake),
        laps: Some(LAPS),
        ..EnvOptions::default()
    };
    EnvSpec::new("Racing-v0", &options).map_err(|e| InputError(e.to_string()).into())
}

/// The oracle of `track`, reused or trained, and whether it was reused.
fn oracle(args: &Args, track: &str, stages: &mut Vec<Stage>) -> anyhow::Result<(NeuralPolicy, bool)> {
    let config = args.oracle_config(track)?;
    let dir = args.out.join("oracles").join(format!("Racing-{track}"));
    let name = format!("oracle {track} ({})", config.algo.name());
    let (network, reused) = oracle_in(&dir, &config, args.seed, args.fresh, name, stages)?;
    Ok((NeuralPolicy::new(network), reused))
}

fn program_path(out: &Path, track: &str, variant: Variant) -> PathBuf {
    out.join("programs")
        .join(format!("{track}-{}.pirl", variant.name()))
}

/// One training track's searches: what every variant's search shares.
struct Searches<'a> {
    args: &'a Args,
    guide: &'a Guide,
    track: &'static str,
    /// The race the searches imitate in and are scored by.
    spec: EnvSpec,
    oracle: &'a NeuralPolicy,
    /// Whether a finished search may be reused: not when its oracle was trained anew.
    reuse: bool,
}

impl Searches<'_> {
    /// The program `variant` finds: reused, when allowed, if an earlier run with this seed,
    /// budget and sketch finished it.
    fn program(&self, variant: Variant, stages: &mut Vec<Stage>) -> anyhow::Result<Program> {
        let (args, track) = (self.args, self.track);
        let path = program_path(&args.out, track, variant);
        let dir = args
            .out
            .join("search")
            .join(format!("{track}-{}", variant.name()));
        let summary_path = dir.join("summary.json");
        let stage = format!("search {track} {}", variant.label());
        let sketch = self.guide.text_for(variant);
        if self.reuse {
            let same = |summary: &SearchSummary, _: &Program| {
                summary.seed == args.seed && summary.budget == args.budget() && summary.sketch == sketch
            };
            if let Some(program) = reused_search(&summary_path, &path, &stage, stages, same) {
                return Ok(program);
            }
        }
        let started = Instant::now();
        let config = args.search_config(&self.spec, variant, self.guide);
        let spec = &self.spec;
        let found = match variant {
            Variant::Naive => record_search(spec, &config, &dir, &mut |report| {
                naive_search(spec, &config, report)
            })?,
            _ => search_into(spec, &mut self.oracle.clone(), &config, &dir)?,
        };
        let seconds = started.elapsed().as_secs_f64();
        let summary = SearchSummary {
            track: track.to_string(),
            variant: variant.name().to_string(),
            seed: args.seed,
            budget: args.budget().to_string(),
            sketch: sketch.to_string(),
            seconds,
            score: found.reward,
        };
        save_search(
            &found.program,
            &path,
            &summary,
            &summary_path,
            stage,
            seconds,
            stages,
        )?;
        Ok(found.program)
    }
}
