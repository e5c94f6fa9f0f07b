//! What the racing experiment reports: `racing.json`'s records, `racing.md`'s tables with the
//! paper's figures beside ours, and Figures 3–4.

use super::evaluate::PAPER_PROGRAM;
use super::{BLOCKED, FAULT_SEEDS, TRACKS};
use crate::plot::{LineChart, Series};
use crate::reproduce::Stage;
use pirl_envs::racing::race::RaceReport;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;

/// One driver's races on one training track.
#[derive(Serialize)]
pub(super) struct Entry {
    pub(super) track: String,
    pub(super) driver: &'static str,
    /// The program, for the searches.
    pub(super) program: Option<String>,
    pub(super) ifs: Option<usize>,
    /// The 3-lap race from a standing start.
    pub(super) race: RaceReport,
    /// The paper's lap time and reward per step, if it gives them (absent: its timeout).
    pub(super) paper: Option<(f64, f64)>,
}

/// Races with `sensors` blocked with probability `p`, one per fault seed.
#[derive(Serialize)]
pub(super) struct Blocked {
    pub(super) track: String,
    pub(super) driver: &'static str,
    pub(super) sensors: Vec<&'static str>,
    pub(super) p: f64,
    /// Metres raced, one per fault seed.
    pub(super) distances: Vec<f64>,
    /// Their mean.
    pub(super) distance: f64,
    /// How many of the races were finished.
    pub(super) finished: usize,
    pub(super) paper: Option<f64>,
}

/// A race on a track the driver never saw.
#[derive(Serialize)]
pub(super) struct Transfer {
    pub(super) trained_on: String,
    pub(super) track: String,
    pub(super) driver: &'static str,
    pub(super) race: RaceReport,
    /// The paper: where DRL crashed (m), or NDPS's lap time (s) and reward.
    pub(super) paper: (Option<f64>, Option<(f64, f64)>),
}

/// How much of the oracle's controls a program reproduces on the oracle's own race.
#[derive(Serialize)]
pub(super) struct Imitation {
    pub(super) track: String,
    pub(super) driver: &'static str,
    /// R² of the steering.
    pub(super) steer_r2: f64,
    /// R² of the throttle.
    pub(super) accel_r2: f64,
}

/// What `racing.json` holds.
#[derive(Serialize)]
pub(super) struct Report {
    pub(super) seed: u64,
    pub(super) budget: &'static str,
    pub(super) laps: usize,
    pub(super) evaluation_seed: u64,
    pub(super) table1: Vec<Entry>,
    pub(super) imitation: Vec<Imitation>,
    pub(super) table3: Vec<Blocked>,
    pub(super) figure4: Vec<Blocked>,
    pub(super) transfer: Vec<Transfer>,
    pub(super) stages: Vec<Stage>,
    pub(super) seconds: f64,
}

/// Figure 3: the steering of the oracle and of the NDPS program over their first lap.
pub(super) fn figure3(out: &Path, track: &str, steering: &[(&str, Vec<(f64, f64)>)]) -> anyhow::Result<()> {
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
pub(super) fn figure4(out: &Path, track: &str, sweep: &[Blocked]) -> anyhow::Result<()> {
    let colors = [[214, 39, 40], [255, 127, 14], [31, 119, 180], [44, 160, 44]];
    let mut labels = Vec::new();
    for driver in ["DRL", "NDPS"] {
        for sensor in BLOCKED {
            labels.push((driver, sensor, format!("{driver} {sensor}")));
        }
    }
    let title = format!("Figure 4: crash distance, {track}");
    let y_label = format!("metres raced, mean of {FAULT_SEEDS} races");
    LineChart {
        title: &title,
        x_label: "probability that a reading of the sensor is blocked",
        y_label: &y_label,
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

pub(super) fn markdown(report: &Report) -> String {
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
    let drivers = ["DRL", "Naive", "NoAug", "NoSketch", "NoIF", "NDPS", PAPER_PROGRAM];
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
        "\n## Imitation: R² of each program's steering / throttle against the oracle's\n\n\
         Over every step of the oracle's race of Table 1, each program given the same histories: \
         1 copies the oracle, 0 is no closer than the oracle's mean action.\n"
    );
    let _ = writeln!(md, "| | {} |", tracks.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(tracks.len()));
    for driver in &drivers[1..drivers.len() - 1] {
        let cells: Vec<String> = tracks
            .iter()
            .map(|track| {
                report
                    .imitation
                    .iter()
                    .find(|i| i.track == *track && i.driver == *driver)
                    .map_or(String::new(), |i| {
                        format!("{:.2} / {:.2}", i.steer_r2, i.accel_r2)
                    })
            })
            .collect();
        let _ = writeln!(md, "| {driver} | {} |", cells.join(" | "));
    }
    let _ = writeln!(
        md,
        "\n## Table 3: metres before a crash with RPM and TrackPos blocked\n\n\
         The mean over {FAULT_SEEDS} races, each with its own faults; `k/{FAULT_SEEDS} ✓`: k \
         of them finished (and count their whole distance).\n"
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
                let finished = if b.finished > 0 {
                    format!(" {}/{FAULT_SEEDS} ✓", b.finished)
                } else {
                    String::new()
                };
                format!("{:.0}{finished} ({:.0})", b.distance, b.paper.unwrap_or(f64::NAN))
            })
            .collect();
        let _ = writeln!(md, "| {driver} | {} |", cells.join(" | "));
    }
    let _ = writeln!(md, "\n## Tables 4–5: transfer to tracks neither saw\n");
    let _ = writeln!(md, "| trained on | track | DRL | NDPS | {PAPER_PROGRAM} |");
    let _ = writeln!(md, "|---|---|---|---|---|");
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
                "| {} | {track} | {} (crash after {:.0} m) | {} ({} / {:.2}) | {} |",
                t.name,
                cell("DRL"),
                paper.0,
                cell("NDPS"),
                lap(paper.1),
                paper.2,
                cell(PAPER_PROGRAM)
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
