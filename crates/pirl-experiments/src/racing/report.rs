//! What the racing experiment reports: `racing.json`'s records, the tables of `racing.md` with
//! the paper's figures beside ours, and Figures 3–4.

use super::evaluate::PAPER_PROGRAM;
use super::{BLOCKED, FAULT_SEEDS, TRACKS};
use crate::error::Result;
use crate::pipeline::Stage;
use crate::plot::{LineChart, Series};
use crate::table::{Document, Listing, Table};
use pirl_envs::racing::faults::FaultMode;
use pirl_envs::racing::race::RaceReport;
use serde::Serialize;
use std::path::Path;

/// One driver's races on one training track.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Entry {
    /// The training track.
    pub track: String,
    /// DRL, a search's variant, or the paper's printed program.
    pub driver: &'static str,
    /// The program, for the searches: with its constants rounded, as the tables print it.
    pub program: Option<String>,
    /// The search's answer, unrounded.
    pub unrounded: Option<String>,
    /// How many `if`s it has.
    pub ifs: Option<usize>,
    /// The 3-lap race from a standing start (of the unrounded program, for the searches).
    pub race: RaceReport,
    /// The same race of the rounded program.
    pub rounded_race: Option<RaceReport>,
    /// What the paper reports for this row.
    pub paper: PaperRow,
}

/// What the paper's Table 1 reports for a row.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PaperRow {
    /// A lap time (s) and reward per step.
    Lap(f64, f64),
    /// Its search ran out of time.
    Timeout,
    /// A row the paper does not have (PROPEL came after it).
    Absent,
}

/// Races with `sensors` blocked with probability `p`, one per fault seed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Blocked {
    /// The training track, raced on.
    pub track: String,
    /// DRL, NDPS, PROPEL or the paper's printed program.
    pub driver: &'static str,
    /// The sensors blocked.
    pub sensors: Vec<String>,
    /// The probability that a reading is blocked.
    pub p: f64,
    /// What a blocked reading reads.
    pub mode: FaultMode,
    /// Metres raced, one per fault seed.
    #[serde(serialize_with = "pirl_core::round_to::list::<2, _>")]
    pub distances: Vec<f64>,
    /// Their mean.
    #[serde(serialize_with = "pirl_core::round_to::one::<2, _>")]
    pub distance: f64,
    /// How many of the races were finished.
    pub finished: usize,
    /// The paper's figure, for Table 3's cells.
    pub paper: Option<f64>,
}

/// A race on a track the driver never saw.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Transfer {
    /// The track the driver was trained (or found) on.
    pub trained_on: String,
    /// The track raced.
    pub track: String,
    /// DRL, NDPS, PROPEL, or the paper's printed program.
    pub driver: &'static str,
    /// The race.
    pub race: RaceReport,
    /// The paper: where DRL crashed (m), or NDPS's lap time (s) and reward.
    pub paper: (Option<f64>, Option<(f64, f64)>),
}

/// How much of the oracle's controls a program reproduces on the oracle's own race.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Imitation {
    /// The training track.
    pub track: String,
    /// The search's variant.
    pub driver: &'static str,
    /// R² of the steering.
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    pub steer_r2: f64,
    /// R² of the throttle.
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    pub accel_r2: f64,
}

/// What `racing.json` holds.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct RacingReport {
    /// The run's seed.
    pub seed: u64,
    /// `default` or `quick`.
    pub budget: &'static str,
    /// Laps of every race.
    pub laps: usize,
    /// The seed of the races (and the first fault seed).
    pub evaluation_seed: u64,
    /// The grip margin the searches' tunings raced every program they tried with (0: the car
    /// alone).
    pub tuning_grip_margin: f64,
    /// Tables 1 and 2: every driver's race on its training track.
    pub table1: Vec<Entry>,
    /// How closely each program copies the oracle.
    pub imitation: Vec<Imitation>,
    /// Table 3: RPM and TrackPos blocked.
    pub table3: Vec<Blocked>,
    /// Figure 4: one sensor blocked, over a sweep of probabilities.
    pub figure4: Vec<Blocked>,
    /// Tables 4–5: the transfer tracks.
    pub transfer: Vec<Transfer>,
    /// How long each stage took.
    pub stages: Vec<Stage>,
    /// The run's seconds.
    #[serde(serialize_with = "pirl_core::round_to::one::<1, _>")]
    pub seconds: f64,
    /// The report as it reads: the tables rendered to `racing.md`.
    pub document: Document,
}

/// Figure 3: the steering of the oracle and of the NDPS and PROPEL programs over their first
/// lap.
pub(super) fn figure3(out: &Path, track: &str, steering: &[(&str, Vec<(f64, f64)>)]) -> Result<()> {
    let colors = [[214, 39, 40], [31, 119, 180], [44, 160, 44]];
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
pub(super) fn figure4(out: &Path, track: &str, sweep: &[Blocked]) -> Result<()> {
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

impl RacingReport {
    /// The training tracks this report has races on, in the paper's order.
    fn tracks(&self) -> Vec<&'static str> {
        TRACKS
            .iter()
            .map(|t| t.name)
            .filter(|t| self.table1.iter().any(|e| e.track == *t))
            .collect()
    }

    /// The report as it reads: Tables 1–5 and the imitation table, the programs, the stages.
    pub fn document(&self) -> Document {
        Document {
            title: "The racing experiment: Tables 1–5".into(),
            intro: format!(
                "Ours, with the paper's figure in parentheses. Every race is {} laps from a \
                 standing start (seed {}); a lap time is the race's average lap. Seed {}, {} \
                 budgets; a variant whose program does not finish the race is reported as the \
                 paper reports a search that ran out of budget, TIMEOUT, with where it crashed. \
                 Beyond the paper, every search but Naive's ends by tuning its program's \
                 constants on the lap time, its structure kept, {} (each search's record logs \
                 the tuning as its last step).",
                self.laps,
                self.evaluation_seed,
                self.seed,
                self.budget,
                if self.tuning_grip_margin > 0.0 {
                    let percent = pirl_core::trimmed_decimal(self.tuning_grip_margin * 100.0, 2);
                    format!("each program it tries raced with {percent}% less and {percent}% more grip too")
                } else {
                    "on the car alone".to_string()
                }
            ),
            tables: vec![
                self.table1(),
                self.table2(),
                self.imitation_table(),
                self.table3(),
                self.transfer_table(),
            ],
            programs: self
                .table1
                .iter()
                .filter_map(|entry| {
                    let rounded = entry.rounded_race.as_ref()?;
                    Some(Listing {
                        caption: format!(
                            "{} {} ({} `if`s; constants rounded as printed: {}, unrounded {}):",
                            entry.track,
                            entry.driver,
                            entry.ifs.unwrap_or(0),
                            race_cell(rounded),
                            race_cell(&entry.race)
                        ),
                        text: entry.program.clone()?,
                    })
                })
                .collect(),
            stages: Table::of_stages(&self.stages, self.seconds),
        }
    }

    /// A header row: an empty corner, then the training tracks.
    fn by_track(&self) -> Table {
        let mut header = vec![String::new()];
        header.extend(self.tracks().into_iter().map(String::from));
        Table::new(header)
    }

    fn table1(&self) -> Table {
        let mut table = self.by_track().titled("Table 1: lap time / reward per step");
        let drivers = [
            "DRL",
            "Naive",
            "NoAug",
            "NoSketch",
            "NoIF",
            "NDPS",
            "PROPEL",
            PAPER_PROGRAM,
        ];
        for driver in drivers {
            let mut row = vec![driver.to_string()];
            row.extend(self.tracks().into_iter().map(|track| {
                let Some(entry) = self
                    .table1
                    .iter()
                    .find(|e| e.track == track && e.driver == driver)
                else {
                    return String::new();
                };
                let ours = if entry.race.avg_lap.is_none() && driver != "DRL" {
                    format!("TIMEOUT ({})", race_cell(&entry.race))
                } else {
                    race_cell(&entry.race)
                };
                match entry.paper {
                    PaperRow::Lap(t, r) => format!("{ours} ({} / {r:.2})", lap(t)),
                    PaperRow::Timeout => format!("{ours} (timeout)"),
                    PaperRow::Absent => ours,
                }
            }));
            table.push(row);
        }
        table
    }

    fn table2(&self) -> Table {
        let mut table = self
            .by_track()
            .titled("Table 2: smoothness, steering standard deviation over the race");
        let tracks = self.tracks();
        for (d, driver) in ["DRL", "NDPS", "PROPEL"].into_iter().enumerate() {
            let mut row = vec![driver.to_string()];
            row.extend(TRACKS.iter().filter(|t| tracks.contains(&t.name)).map(|t| {
                let entry = self
                    .table1
                    .iter()
                    .find(|e| e.track == t.name && e.driver == driver);
                entry.map_or(String::new(), |e| match t.table2.get(d) {
                    Some(paper) => format!("{:.4} ({paper:.4})", e.race.steer_std),
                    None => format!("{:.4}", e.race.steer_std),
                })
            }));
            table.push(row);
        }
        table
    }

    fn imitation_table(&self) -> Table {
        let mut table = self
            .by_track()
            .titled("Imitation: R² of each program's steering / throttle against the oracle's")
            .noted(
                "Over every step of the oracle's race of Table 1, each program given the same \
                 histories: 1 copies the oracle, 0 is no closer than the oracle's mean action.",
            );
        for driver in ["Naive", "NoAug", "NoSketch", "NoIF", "NDPS", "PROPEL"] {
            let mut row = vec![driver.to_string()];
            row.extend(self.tracks().into_iter().map(|track| {
                self.imitation
                    .iter()
                    .find(|i| i.track == track && i.driver == driver)
                    .map_or(String::new(), |i| {
                        format!("{:.2} / {:.2}", i.steer_r2, i.accel_r2)
                    })
            }));
            table.push(row);
        }
        table
    }

    fn table3(&self) -> Table {
        let mut header = vec![String::new()];
        header.extend(
            self.tracks()
                .into_iter()
                .flat_map(|t| [format!("{t} p=50%"), format!("{t} p=90%")]),
        );
        let mut table = Table::new(header)
            .titled("Table 3: metres before a crash with RPM and TrackPos blocked")
            .noted(format!(
                "The mean over {FAULT_SEEDS} races, each with its own faults; `k/{FAULT_SEEDS} ✓`: \
                 k of them finished (and count their whole distance). The paper says a blocked \
                 sensor returns a null reading: here it reads 0, or the last reading that got \
                 through is held (as an SCR client keeps a sensor missing from a message); the \
                 same readings fail either way. The paper's printed program is beside the \
                 paper's NDPS figure; the paper has no PROPEL."
            ));
        for mode in FaultMode::ALL {
            for driver in ["DRL", "NDPS", "PROPEL", PAPER_PROGRAM] {
                let cells: Vec<String> = self
                    .table3
                    .iter()
                    .filter(|b| b.driver == driver && b.mode == mode)
                    .map(|b| {
                        let finished = if b.finished > 0 {
                            format!(" {}/{FAULT_SEEDS} ✓", b.finished)
                        } else {
                            String::new()
                        };
                        match b.paper {
                            Some(paper) => format!("{:.0}{finished} ({paper:.0})", b.distance),
                            None => format!("{:.0}{finished}", b.distance),
                        }
                    })
                    .collect();
                if !cells.is_empty() {
                    let mut row = vec![format!("{driver}, {}", mode.describe())];
                    row.extend(cells);
                    table.push(row);
                }
            }
        }
        table
    }

    fn transfer_table(&self) -> Table {
        let header = ["trained on", "track", "DRL", "NDPS", "PROPEL", PAPER_PROGRAM];
        let mut table = Table::new(header.map(String::from).to_vec())
            .titled("Tables 4–5: transfer to tracks neither saw");
        let tracks = self.tracks();
        for t in TRACKS.iter().filter(|t| tracks.contains(&t.name)) {
            for (track, paper) in t.transfer.iter().zip(t.transfer_paper) {
                let cell = |driver: &str| {
                    self.transfer
                        .iter()
                        .find(|x| x.trained_on == t.name && x.track == *track && x.driver == driver)
                        .map_or(String::new(), |x| race_cell(&x.race))
                };
                table.push(vec![
                    t.name.to_string(),
                    track.to_string(),
                    format!("{} (crash after {:.0} m)", cell("DRL"), paper.0),
                    format!("{} ({} / {:.2})", cell("NDPS"), lap(paper.1), paper.2),
                    cell("PROPEL"),
                    cell(PAPER_PROGRAM),
                ]);
            }
        }
        table
    }
}
