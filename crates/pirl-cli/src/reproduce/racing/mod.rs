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

use super::{finished, oracle_in, save_search, Stage};
use crate::plot::{LineChart, Series};
use crate::race::{drive, oracle_driver, program_driver, RaceReport};
use crate::search::{record_search, search_into};
use crate::InputError;
use pirl_envs::racing::env::RacingOptions;
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{Program, Sketch, Style};
use pirl_ndps::{naive_search, BayesConfig, Fitter, Objective, SearchConfig, Weighting};
use pirl_neural::{NeuralPolicy, OracleConfig};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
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
/// The sensors Table 3 blocks.
const BLOCKED: [&str; 2] = ["rpm", "trackPos"];
/// A race is given up after this long (s), far beyond any finished one.
const MAX_SECONDS: f64 = 900.0;

impl Args {
    fn budget(&self) -> &'static str {
        if self.quick {
            "quick"
        } else {
            "default"
        }
    }

    fn oracle_config(&self, track: &str) -> anyhow::Result<OracleConfig> {
        let mut config = OracleConfig::default_for("Racing-v0")?;
        config.track = Some(track.to_string());
        if self.quick {
            config.set_total_steps(3_000);
        }
        Ok(config)
    }

    /// The search of `variant`: the oracle's race creates the histories, the program's race
    /// augments them at each iteration and scores it, by its average lap. (The paper drives one
    /// lap for each; a lap from a standing start is not the laps that follow it, and programs
    /// that finish the first crashed in the second.)
    fn search_config(&self, variant: Variant) -> SearchConfig {
        let sketch = match variant {
            Variant::NoIf => Sketch::pid().with_max_ifs(0),
            Variant::NoSketch => Sketch::unrestricted(),
            _ => Sketch::pid(),
        };
        let quick = self.quick;
        SearchConfig {
            sketch,
            window: pirl_core::DEFAULT_WINDOW,
            capacity: 30_000,
            create_episodes: 1,
            update_episodes: usize::from(variant != Variant::NoAug),
            reward_episodes: 1,
            initial_templates: if quick { 4 } else { 40 },
            initial_simulated: if quick { 2 } else { 64 },
            pool_size: if quick { 4 } else { 40 },
            simulated_per_iteration: if quick { 2 } else { 40 },
            max_iterations: if quick { 1 } else { 15 },
            patience: if quick { 0 } else { 5 },
            fitter: Fitter::Bayes(BayesConfig {
                initial: if quick { 4 } else { 10 },
                iterations: if quick { 4 } else { 30 },
                candidates: 500,
                seed: 0,
            }),
            weighting: Weighting::Uniform,
            bound: 2.0,
            objective: Objective::LapTime { laps: LAPS },
            ridge: 1e-2,
            seed: self.seed,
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
    seconds: f64,
    score: f64,
}

/// One driver's races on one training track.
#[derive(Serialize)]
struct Entry {
    track: String,
    driver: &'static str,
    /// The program, for the searches.
    program: Option<String>,
    ifs: Option<usize>,
    /// The 3-lap race from a standing start.
    race: RaceReport,
    /// The paper's lap time and reward per step, if it gives them (absent: its timeout).
    paper: Option<(f64, f64)>,
}

/// A race with RPM and TrackPos blocked with probability `p`.
#[derive(Serialize)]
struct Blocked {
    track: String,
    driver: &'static str,
    sensors: Vec<&'static str>,
    p: f64,
    distance: f64,
    finished: bool,
    paper: Option<f64>,
}

/// A race on a track the driver never saw.
#[derive(Serialize)]
struct Transfer {
    trained_on: String,
    track: String,
    driver: &'static str,
    race: RaceReport,
    /// The paper: where DRL crashed (m), or NDPS's lap time (s) and reward.
    paper: (Option<f64>, Option<(f64, f64)>),
}

/// What `racing.json` holds.
#[derive(Serialize)]
struct Report {
    seed: u64,
    budget: &'static str,
    laps: usize,
    evaluation_seed: u64,
    table1: Vec<Entry>,
    table3: Vec<Blocked>,
    figure4: Vec<Blocked>,
    transfer: Vec<Transfer>,
    stages: Vec<Stage>,
    seconds: f64,
}

/// What each training track's stages produced.
struct Trained {
    track: &'static TrainingTrack,
    oracle: NeuralPolicy,
    programs: Vec<(Variant, Program)>,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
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
    let mut trained = Vec::new();
    for track in TRACKS
        .iter()
        .filter(|t| args.track.as_ref().is_none_or(|only| only == t.name))
    {
        let (oracle, reused) = oracle(args, track.name, &mut stages)?;
        let spec = search_spec(track.name)?;
        let mut programs = Vec::new();
        for variant in VARIANTS {
            let reuse = reused && !args.fresh;
            let program = program(args, &spec, &oracle, track.name, variant, reuse, &mut stages)?;
            programs.push((variant, program));
        }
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
/// from a standing start), steering and throttle only (the oracle's actions and the programs'
/// outputs).
fn search_spec(track: &str) -> anyhow::Result<EnvSpec> {
    let options = EnvOptions {
        track: Some(track.to_string()),
        brake: Some(false),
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

/// The program `variant` finds on `track`: reused, if `reuse`, when an earlier run with this
/// seed and budget finished it.
fn program(
    args: &Args,
    spec: &EnvSpec,
    oracle: &NeuralPolicy,
    track: &str,
    variant: Variant,
    reuse: bool,
    stages: &mut Vec<Stage>,
) -> anyhow::Result<Program> {
    let path = program_path(&args.out, track, variant);
    let dir = args
        .out
        .join("search")
        .join(format!("{track}-{}", variant.name()));
    let summary_path = dir.join("summary.json");
    let stage = format!("search {track} {}", variant.label());
    if reuse {
        if let Some((summary, program)) = finished::<SearchSummary>(&summary_path, &path) {
            if summary.seed == args.seed && summary.budget == args.budget() {
                stages.push(Stage {
                    stage,
                    seconds: summary.seconds,
                    reused: true,
                });
                return Ok(program);
            }
        }
    }
    let started = Instant::now();
    let config = args.search_config(variant);
    let found = match variant {
        Variant::Naive => record_search(spec, &config, &dir, &mut |report| {
            naive_search(spec, &config, report)
        })?,
        _ => search_into(spec, oracle, &config, &dir)?,
    };
    let seconds = started.elapsed().as_secs_f64();
    let summary = SearchSummary {
        track: track.to_string(),
        variant: variant.name().to_string(),
        seed: args.seed,
        budget: args.budget().to_string(),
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

/// Who drives a race: the oracle or a program.
#[derive(Clone, Copy)]
enum Who<'a> {
    Oracle(&'a NeuralPolicy),
    Program(&'a Program),
}

/// A race of `LAPS` laps on `track` with `sensors` blocked with probability `p`; `watch` sees
/// every step.
fn race(
    track: &str,
    who: Who,
    sensors: &[&str],
    p: f64,
    watch: &mut dyn FnMut(&pirl_envs::racing::env::Racing),
) -> anyhow::Result<RaceReport> {
    let options = RacingOptions {
        laps: LAPS,
        faults: (sensors.iter().map(|s| s.to_string()).collect(), p),
        ..RacingOptions::default()
    };
    let mut race = pirl_envs::racing::race_on(track, options).map_err(|e| InputError(e.to_string()))?;
    let mut driver = match who {
        Who::Oracle(oracle) => oracle_driver(oracle.clone()),
        Who::Program(program) => program_driver(program, &race).map_err(|e| InputError(e.to_string()))?,
    };
    Ok(drive(
        &mut race,
        &mut *driver,
        EVALUATION_SEED,
        MAX_SECONDS,
        watch,
    ))
}

fn evaluate_track(args: &Args, t: &Trained, report: &mut Report) -> anyhow::Result<()> {
    let track = t.track;
    let ndps = &t
        .programs
        .iter()
        .find(|(v, _)| *v == Variant::Ndps)
        .expect("NDPS ran")
        .1;
    // Table 1 (and 2): every driver on its training track; Figure 3 from the same races.
    let mut steering: Vec<(&str, Vec<(f64, f64)>)> = Vec::new();
    let drivers: Vec<(&'static str, Who, Option<&Program>)> =
        std::iter::once(("DRL", Who::Oracle(&t.oracle), None))
            .chain(
                t.programs
                    .iter()
                    .map(|(v, p)| (v.label(), Who::Program(p), Some(p))),
            )
            .collect();
    for (k, (label, who, program)) in drivers.into_iter().enumerate() {
        let mut trace = Vec::new();
        let result = race(track.name, who, &[], 0.0, &mut |r| {
            if r.record().laps.is_empty() {
                trace.push((r.readings().dist_raced.max(0.0), r.controls().steer));
            }
        })?;
        if label == "DRL" || label == "NDPS" {
            steering.push((label, trace));
        }
        report.table1.push(Entry {
            track: track.name.to_string(),
            driver: label,
            program: program.map(|p| p.to_text(Style::Paper).trim_end().to_string()),
            ifs: program.map(|p| p.outputs.iter().map(|o| o.body.if_count()).sum()),
            race: result,
            paper: track.table1[k],
        });
    }
    figure3(&args.out, track.name, &steering)?;

    // Table 3 and Figure 4: RPM and TrackPos blocked.
    for (d, (label, who)) in [("DRL", Who::Oracle(&t.oracle)), ("NDPS", Who::Program(ndps))]
        .into_iter()
        .enumerate()
    {
        for (i, p) in [0.5, 0.9].into_iter().enumerate() {
            let result = race(track.name, who, &BLOCKED, p, &mut |_| {})?;
            report.table3.push(Blocked {
                track: track.name.to_string(),
                driver: label,
                sensors: BLOCKED.to_vec(),
                p,
                distance: result.distance,
                finished: result.avg_lap.is_some(),
                paper: Some(track.table3[d][i]),
            });
        }
        let sweep: &[f64] = if args.quick {
            &[0.5]
        } else {
            &[0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
        };
        for sensor in BLOCKED {
            for &p in sweep {
                let result = race(track.name, who, &[sensor], p, &mut |_| {})?;
                report.figure4.push(Blocked {
                    track: track.name.to_string(),
                    driver: label,
                    sensors: vec![sensor],
                    p,
                    distance: result.distance,
                    finished: result.avg_lap.is_some(),
                    paper: None,
                });
            }
        }
    }
    figure4(&args.out, track.name, &report.figure4)?;

    // Tables 4–5: the tracks neither saw.
    for (transfer, paper) in track.transfer.iter().zip(track.transfer_paper) {
        for (label, who) in [("DRL", Who::Oracle(&t.oracle)), ("NDPS", Who::Program(ndps))] {
            let result = race(transfer, who, &[], 0.0, &mut |_| {})?;
            report.transfer.push(Transfer {
                trained_on: track.name.to_string(),
                track: transfer.to_string(),
                driver: label,
                race: result,
                paper: if label == "DRL" {
                    (Some(paper.0), None)
                } else {
                    (None, Some((paper.1, paper.2)))
                },
            });
        }
    }
    Ok(())
}

/// Figure 3: the steering of the oracle and of the NDPS program over their first lap.
fn figure3(out: &Path, track: &str, steering: &[(&str, Vec<(f64, f64)>)]) -> anyhow::Result<()> {
    let colors = [[214, 39, 40], [31, 119, 180]];
    let title = format!("Figure 3: steering on {track}, first lap");
    LineChart {
        title: &title,
        x_label: "distance raced (m)",
        y_label: "steer",
        series: steering
            .iter()
            .zip(colors)
            .map(|((label, points), color)| Series {
                label,
                color,
                points: points.clone(),
            })
            .collect(),
    }
    .write_png(&out.join(format!("figure3-{track}.png")))
}

/// Figure 4: metres before a crash against the probability that one sensor is blocked.
fn figure4(out: &Path, track: &str, sweep: &[Blocked]) -> anyhow::Result<()> {
    let colors = [[214, 39, 40], [255, 127, 14], [31, 119, 180], [44, 160, 44]];
    let mut labels = Vec::new();
    for driver in ["DRL", "NDPS"] {
        for sensor in BLOCKED {
            labels.push((driver, sensor, format!("{driver} {sensor}")));
        }
    }
    let title = format!("Figure 4: crash distance, {track}");
    LineChart {
        title: &title,
        x_label: "probability that a reading of the sensor is blocked",
        y_label: "metres",
        series: labels
            .iter()
            .zip(colors)
            .map(|((driver, sensor, label), color)| Series {
                label,
                color,
                points: sweep
                    .iter()
                    .filter(|b| b.track == track && b.driver == *driver && b.sensors == [*sensor])
                    .map(|b| (b.p, b.distance))
                    .collect(),
            })
            .collect(),
    }
    .write_png(&out.join(format!("figure4-{track}.png")))
}

/// `m:ss.ss` as the paper writes lap times.
fn lap(seconds: f64) -> String {
    let minutes = (seconds / 60.0).floor();
    if minutes > 0.0 {
        format!("{}:{:05.2}", minutes as u64, seconds - 60.0 * minutes)
    } else {
        format!("{seconds:.2} s")
    }
}

/// A race as the tables show it: the average lap and reward per step, or where it crashed.
fn race_cell(race: &RaceReport) -> String {
    match (race.avg_lap, race.crashed_at) {
        (Some(avg), _) => format!("{} / {:.2}", lap(avg), race.reward_per_step),
        (None, Some(_)) => format!("crash after {:.0} m", race.distance),
        (None, None) => format!("unfinished after {:.0} m", race.distance),
    }
}

fn markdown(report: &Report) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# The racing experiment: Tables 1–5
"
    );
    let _ = writeln!(
        md,
        "Ours, with the paper's figure in parentheses. Every race is {} laps from a standing start \
         (seed {}); a lap time is the race's average lap. Seed {}, {} budgets; a variant whose \
         program does not finish the race is reported as the paper reports a search that ran out \
         of budget, TIMEOUT, with where it crashed.\n",
        report.laps, report.evaluation_seed, report.seed, report.budget
    );
    let tracks: Vec<&str> = TRACKS
        .iter()
        .map(|t| t.name)
        .filter(|t| report.table1.iter().any(|e| e.track == *t))
        .collect();
    let _ = writeln!(md, "## Table 1: lap time / reward per step\n");
    let _ = writeln!(md, "| | {} |", tracks.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(tracks.len()));
    let drivers = ["DRL", "Naive", "NoAug", "NoSketch", "NoIF", "NDPS"];
    for driver in drivers {
        let cells: Vec<String> = tracks
            .iter()
            .map(|track| {
                let Some(entry) = report
                    .table1
                    .iter()
                    .find(|e| e.track == *track && e.driver == driver)
                else {
                    return String::new();
                };
                let ours = if entry.race.avg_lap.is_none() && driver != "DRL" {
                    format!("TIMEOUT ({})", race_cell(&entry.race))
                } else {
                    race_cell(&entry.race)
                };
                let paper = match entry.paper {
                    Some((t, r)) => format!("{} / {r:.2}", lap(t)),
                    None => "timeout".into(),
                };
                format!("{ours} ({paper})")
            })
            .collect();
        let _ = writeln!(md, "| {driver} | {} |", cells.join(" | "));
    }
    let _ = writeln!(
        md,
        "\n## Table 2: smoothness, steering standard deviation over the race\n"
    );
    let _ = writeln!(md, "| | {} |", tracks.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(tracks.len()));
    for (d, driver) in ["DRL", "NDPS"].into_iter().enumerate() {
        let cells: Vec<String> = TRACKS
            .iter()
            .filter(|t| tracks.contains(&t.name))
            .map(|t| {
                let entry = report
                    .table1
                    .iter()
                    .find(|e| e.track == t.name && e.driver == driver);
                entry.map_or(String::new(), |e| {
                    format!("{:.4} ({:.4})", e.race.steer_std, t.table2[d])
                })
            })
            .collect();
        let _ = writeln!(md, "| {driver} | {} |", cells.join(" | "));
    }
    let _ = writeln!(
        md,
        "\n## Table 3: metres before a crash with RPM and TrackPos blocked\n\n\
         A finished race is marked ✓ (its whole distance).\n"
    );
    let _ = writeln!(
        md,
        "| | {} |",
        tracks
            .iter()
            .flat_map(|t| [format!("{t} p=50%"), format!("{t} p=90%")])
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(md, "|---|{}", "---|".repeat(2 * tracks.len()));
    for driver in ["DRL", "NDPS"] {
        let cells: Vec<String> = report
            .table3
            .iter()
            .filter(|b| b.driver == driver)
            .map(|b| {
                format!(
                    "{:.0}{} ({:.0})",
                    b.distance,
                    if b.finished { " ✓" } else { "" },
                    b.paper.unwrap_or(f64::NAN)
                )
            })
            .collect();
        let _ = writeln!(md, "| {driver} | {} |", cells.join(" | "));
    }
    let _ = writeln!(md, "\n## Tables 4–5: transfer to tracks neither saw\n");
    let _ = writeln!(md, "| trained on | track | DRL | NDPS |");
    let _ = writeln!(md, "|---|---|---|---|");
    for t in TRACKS.iter().filter(|t| tracks.contains(&t.name)) {
        for (track, paper) in t.transfer.iter().zip(t.transfer_paper) {
            let cell = |driver: &str| {
                report
                    .transfer
                    .iter()
                    .find(|x| x.trained_on == t.name && x.track == *track && x.driver == driver)
                    .map_or(String::new(), |x| race_cell(&x.race))
            };
            let _ = writeln!(
                md,
                "| {} | {track} | {} (crash after {:.0} m) | {} ({} / {:.2}) |",
                t.name,
                cell("DRL"),
                paper.0,
                cell("NDPS"),
                lap(paper.1),
                paper.2
            );
        }
    }
    let _ = writeln!(md, "\n## The programs\n");
    for entry in report.table1.iter().filter(|e| e.program.is_some()) {
        let _ = writeln!(
            md,
            "{} {} ({} `if`s):\n```\n{}\n```\n",
            entry.track,
            entry.driver,
            entry.ifs.unwrap_or(0),
            entry.program.as_deref().unwrap_or_default()
        );
    }
    let _ = writeln!(md, "## Time per stage\n");
    let _ = writeln!(md, "| stage | seconds |");
    let _ = writeln!(md, "|---|---|");
    for stage in &report.stages {
        let reused = if stage.reused { " (reused)" } else { "" };
        let _ = writeln!(md, "| {}{reused} | {:.1} |", stage.stage, stage.seconds);
    }
    let _ = writeln!(md, "| total, this run | {:.1} |", report.seconds);
    md
}
