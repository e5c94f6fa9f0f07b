//! The races the tables report: every driver on its training track, with blocked sensors and on
//! the transfer tracks, and how closely each program copies the oracle.

use super::report::{figure3, figure4, Blocked, Entry, Imitation, PaperRow, RacingReport, Transfer};
use super::{Trained, Variant, BLOCKED, FAULT_SEEDS, LAPS, MAX_SECONDS, VARIANTS};
use crate::error::{ExperimentError, Result};
use crate::{Programs, EVALUATION_SEED};
use pirl_core::{Env, History};
use pirl_envs::racing::env::{Racing, RacingOptions};
use pirl_envs::racing::faults::{FaultMode, Faults};
use pirl_envs::racing::race::{self, Driver, PolicyDriver, RaceReport};
use pirl_envs::racing::sensors::Readings;
use pirl_lang::{parse_program, Program, ProgramPolicy, Style};
use pirl_neural::NeuralPolicy;
use rayon::prelude::*;
use std::path::Path;

/// Who drives a race: the oracle or a program.
#[derive(Clone, Copy)]
enum Who<'a> {
    Oracle(&'a NeuralPolicy),
    Program(&'a Program),
}

/// A race of `LAPS` laps on `track` with `faults`, drawn from `seed`; `watch` sees every step.
fn race_of(
    track: &str,
    who: Who,
    faults: &Faults,
    seed: u64,
    watch: &mut dyn FnMut(&Racing),
) -> Result<RaceReport> {
    let options = RacingOptions {
        laps: LAPS,
        faults: faults.clone(),
        ..RacingOptions::default()
    };
    let mut race = race_on(track, options)?;
    let mut driver = driver_of(who, &race)?;
    Ok(race::run(&mut race, &mut *driver, seed, MAX_SECONDS, watch))
}

/// The race on `track` with the SCR car and `options`.
fn race_on(track: &str, options: RacingOptions) -> Result<Racing> {
    pirl_envs::racing::race_on(track, options).map_err(|e| ExperimentError::Input(e.to_string()))
}

/// The driver `who` is, for `race`.
fn driver_of(who: Who, race: &Racing) -> Result<Box<dyn Driver>> {
    Ok(match who {
        Who::Oracle(oracle) => Box::new(PolicyDriver(oracle.clone())),
        Who::Program(program) => {
            let policy = ProgramPolicy::new(program, race.observation_space(), race.action_space())
                .map_err(|e| ExperimentError::Input(e.to_string()))?;
            Box::new(PolicyDriver(policy))
        }
    })
}

/// How much of the oracle's steering and throttle each of `programs` reproduces: R² of the
/// program's controls against the oracle's over every step of the oracle's race (1 is a
/// perfect copy, 0 no better than the oracle's mean, below 0 worse).
fn imitation(track: &str, oracle: &NeuralPolicy, programs: &[(Variant, Programs)]) -> Result<Vec<[f64; 2]>> {
    let options = RacingOptions {
        laps: LAPS,
        ..RacingOptions::default()
    };
    let mut race = race_on(track, options)?;
    let mut copies = programs
        .iter()
        .map(|(_, p)| driver_of(Who::Program(&p.program), &race))
        .collect::<Result<Vec<_>>>()?;
    let mut teacher = PolicyDriver(oracle.clone());
    // Per step: the oracle's steering and throttle, then each program's.
    let mut steps: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut both = |readings: &Readings, history: &History| {
        let controls = teacher.controls(readings, history);
        let mut row = vec![[controls.steer, controls.accel]];
        row.extend(copies.iter_mut().map(|copy| {
            let c = copy.controls(readings, history);
            [c.steer, c.accel]
        }));
        steps.push(row);
        controls
    };
    race::run(&mut race, &mut both, EVALUATION_SEED, MAX_SECONDS, &mut |_| {});
    let r2 = |k: usize, output: usize| {
        let pairs: Vec<(f64, f64)> = steps.iter().map(|row| (row[0][output], row[k][output])).collect();
        r_squared(&pairs)
    };
    Ok((1..=programs.len()).map(|k| [r2(k, 0), r2(k, 1)]).collect())
}

/// The coefficient of determination of `(truth, estimate)` pairs: 1 - SSE / SST (1 when every
/// estimate is its truth, 0 when no closer than the truths' mean, negative when further).
fn r_squared(pairs: &[(f64, f64)]) -> f64 {
    let mean = pairs.iter().map(|p| p.0).sum::<f64>() / pairs.len().max(1) as f64;
    let total: f64 = pairs.iter().map(|p| (p.0 - mean).powi(2)).sum();
    let error: f64 = pairs.iter().map(|p| (p.1 - p.0).powi(2)).sum();
    1.0 - error / total.max(f64::MIN_POSITIVE)
}

/// The label of the paper's printed NDPS program, raced beside ours.
pub(super) const PAPER_PROGRAM: &str = "NDPS (paper's program)";

/// Every race of `t`'s drivers the tables report, into `report`, and its figures into `out`
/// (Figure 4 on one probability only if `quick`).
pub(super) fn evaluate_track(out: &Path, quick: bool, t: &Trained, report: &mut RacingReport) -> Result<()> {
    let track = t.track;
    let program_of = |variant| {
        &t.programs
            .iter()
            .find(|(v, _)| *v == variant)
            .expect("every variant ran")
            .1
            .program
    };
    let (ndps, propel) = (program_of(Variant::Ndps), program_of(Variant::Propel));
    let printed = parse_program(track.paper_program).unwrap_or_else(|e| {
        panic!(
            "the paper's program for {} is shipped and parses: {e}",
            track.name
        )
    });
    // Table 1 (and 2): every driver on its training track, the paper's printed program after
    // ours (with the paper's NDPS figure); Figure 3 from the same races.
    // The paper's rows are DRL's, then the searches' in `VARIANTS`' order; the printed program
    // stands beside NDPS's figure, and PROPEL, which came after the paper, has none.
    let paper_row = |label: &str| {
        let row = if label == PAPER_PROGRAM {
            Variant::Ndps.label()
        } else {
            label
        };
        let k = std::iter::once("DRL")
            .chain(VARIANTS.map(Variant::label))
            .position(|l| l == row);
        match k.map(|k| track.table1[k]) {
            Some(Some((lap, reward))) => PaperRow::Lap(lap, reward),
            Some(None) => PaperRow::Timeout,
            None => PaperRow::Absent,
        }
    };
    let mut steering: Vec<(&str, Vec<(f64, f64)>)> = Vec::new();
    // Each search's program is raced as it answered and with its constants rounded.
    let drivers: Vec<(&'static str, Who, Option<&Programs>)> =
        std::iter::once(("DRL", Who::Oracle(&t.oracle), None))
            .chain(
                t.programs
                    .iter()
                    .map(|(v, p)| (v.label(), Who::Program(&p.program), Some(p))),
            )
            .chain(std::iter::once((PAPER_PROGRAM, Who::Program(&printed), None)))
            .collect();
    // The races, side by side: each driver's as it is and rounded, and its steering on the
    // first lap.
    let races = drivers
        .par_iter()
        .map(|&(_, who, programs)| {
            let mut trace = Vec::new();
            let result = race_of(track.name, who, &Faults::default(), EVALUATION_SEED, &mut |r| {
                if r.record().laps.is_empty() {
                    trace.push((r.record().distance, r.controls().steer));
                }
            })?;
            let rounded_race = programs
                .map(|p| {
                    race_of(
                        track.name,
                        Who::Program(&p.rounded),
                        &Faults::default(),
                        EVALUATION_SEED,
                        &mut |_| {},
                    )
                })
                .transpose()?;
            Ok((result, trace, rounded_race))
        })
        .collect::<Result<Vec<_>>>()?;
    for ((label, who, programs), (result, trace, rounded_race)) in drivers.into_iter().zip(races) {
        if matches!(label, "DRL" | "NDPS" | "PROPEL") {
            steering.push((label, trace));
        }
        // A search's program is printed rounded; the paper's as the paper prints it.
        let printed_program = match (programs, who) {
            (Some(p), _) => Some(&p.rounded),
            (None, Who::Program(program)) => Some(program),
            (None, Who::Oracle(_)) => None,
        };
        report.table1.push(Entry {
            track: track.name.to_string(),
            driver: label,
            program: printed_program.map(|p| p.to_text(Style::Paper).trim_end().to_string()),
            unrounded: programs.map(|p| p.program.to_text(Style::Paper).trim_end().to_string()),
            ifs: printed_program.map(|p| p.outputs.iter().map(|o| o.body.if_count()).sum()),
            race: result,
            rounded_race,
            paper: paper_row(label),
        });
    }
    figure3(out, track.name, &steering)?;
    let fidelity = imitation(track.name, &t.oracle, &t.programs)?;
    for ((variant, _), [steer_r2, accel_r2]) in t.programs.iter().zip(fidelity) {
        report.imitation.push(Imitation {
            track: track.name.to_string(),
            driver: variant.label(),
            steer_r2,
            accel_r2,
        });
    }

    // Table 3: RPM and TrackPos blocked, a failed reading read either way; the paper's
    // printed program after ours, with the paper's NDPS figure.
    let blocked = [
        ("DRL", Who::Oracle(&t.oracle)),
        ("NDPS", Who::Program(ndps)),
        ("PROPEL", Who::Program(propel)),
        (PAPER_PROGRAM, Who::Program(&printed)),
    ];
    let mut cells = Vec::new();
    for mode in FaultMode::ALL {
        for (label, who) in blocked {
            for (i, p) in [0.5, 0.9].into_iter().enumerate() {
                let faults = Faults::new(&BLOCKED, p).reading(mode);
                let paper = match label {
                    "DRL" => Some(track.table3[0][i]),
                    "PROPEL" => None,
                    _ => Some(track.table3[1][i]),
                };
                cells.push((label, who, faults, paper));
            }
        }
    }
    report.table3.extend(Blocked::races(track.name, cells)?);
    // Figure 4: one sensor at a time over a sweep of probabilities, failed readings 0.
    let sweep: &[f64] = if quick {
        &[0.5]
    } else {
        &[0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    };
    let mut points = Vec::new();
    for (label, who) in &blocked[..2] {
        for sensor in BLOCKED {
            for &p in sweep {
                points.push((*label, *who, Faults::new(&[sensor], p), None));
            }
        }
    }
    report.figure4.extend(Blocked::races(track.name, points)?);
    figure4(out, track.name, &report.figure4)?;

    // Tables 4–5: the tracks neither saw.
    let transfers: Vec<_> = track
        .transfer
        .iter()
        .zip(track.transfer_paper)
        .flat_map(|(transfer, paper)| blocked.map(|(label, who)| (*transfer, paper, label, who)))
        .collect();
    let races = transfers
        .par_iter()
        .map(|&(transfer, _, _, who)| {
            race_of(transfer, who, &Faults::default(), EVALUATION_SEED, &mut |_| {})
        })
        .collect::<Result<Vec<_>>>()?;
    for ((transfer, paper, label, _), race) in transfers.into_iter().zip(races) {
        report.transfer.push(Transfer {
            trained_on: track.name.to_string(),
            track: transfer.to_string(),
            driver: label,
            race,
            paper: match label {
                "DRL" => (Some(paper.0), None),
                "PROPEL" => (None, None),
                _ => (None, Some((paper.1, paper.2))),
            },
        });
    }
    Ok(())
}

impl Blocked {
    /// Each of `cells` (a driver's label, the driver, the faults, and the paper's figure) raced
    /// on `track` as [`Blocked::race`] races it, side by side, in their order.
    fn races(track: &str, cells: Vec<(&'static str, Who, Faults, Option<f64>)>) -> Result<Vec<Self>> {
        cells
            .into_par_iter()
            .map(|(label, who, faults, paper)| Self::race(track, label, who, faults, paper))
            .collect()
    }

    /// `FAULT_SEEDS` races of `who` on `track` with `faults`.
    fn race(track: &str, driver: &'static str, who: Who, faults: Faults, paper: Option<f64>) -> Result<Self> {
        let races = (0..FAULT_SEEDS)
            .into_par_iter()
            .map(|k| race_of(track, who, &faults, EVALUATION_SEED + k, &mut |_| {}))
            .collect::<Result<Vec<_>>>()?;
        let distances: Vec<f64> = races.iter().map(|race| race.distance).collect();
        let finished = races.iter().filter(|race| race.avg_lap.is_some()).count();
        Ok(Self {
            track: track.to_string(),
            driver,
            sensors: faults.sensors,
            p: faults.p,
            mode: faults.mode,
            distance: distances.iter().sum::<f64>() / distances.len() as f64,
            distances,
            finished,
            paper,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::r_squared;

    #[test]
    fn r_squared_is_one_for_a_copy_and_zero_for_the_mean() {
        let truth = [1.0, -1.0, 0.5, 2.0];
        let copy: Vec<(f64, f64)> = truth.iter().map(|&t| (t, t)).collect();
        assert_eq!(r_squared(&copy), 1.0);
        let mean = truth.iter().sum::<f64>() / 4.0;
        let constant: Vec<(f64, f64)> = truth.iter().map(|&t| (t, mean)).collect();
        assert!(r_squared(&constant).abs() < 1e-12);
        let opposite: Vec<(f64, f64)> = truth.iter().map(|&t| (t, -t)).collect();
        assert!(r_squared(&opposite) < 0.0);
    }
}
