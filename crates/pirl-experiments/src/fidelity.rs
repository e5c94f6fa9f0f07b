//! The racing simulator against real TORCS, recording by recording, as `pirl fidelity`
//! reports it: each recorded race driven again here by the same driver and judged by what the
//! fidelity targets name (lap times, crash points, speeds and gears), and the recorded actions
//! replayed open loop, to show how long the two simulators stay together on the same inputs.

use crate::error::{ExperimentError, Result};
use pirl_core::Env;
use pirl_envs::racing::driver::ReferenceDriver;
use pirl_envs::racing::race::{self, Driver, PolicyDriver};
use pirl_envs::racing::recording::{End, Recording, Row, Summary, Verdict};
use pirl_envs::racing::sensors::Readings;
use pirl_lang::{parse_program, ProgramPolicy};
use serde::Serialize;

/// One recording's comparison.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// The recording's name.
    pub name: String,
    /// The race in real TORCS.
    pub torcs: Summary,
    /// The same driver's race here.
    pub ours: Summary,
    /// How ours compares.
    pub verdict: Verdict,
    /// Seconds after the green light for which the replayed actions keep our speed within 5%
    /// (and 1 km/h) of TORCS's.
    #[serde(serialize_with = "pirl_core::round_to::one::<3, _>")]
    pub replay_agrees_for: f64,
}

/// The recording, its driver's race here, and the replay of its actions.
pub fn compare(recording: &Recording) -> Result<Comparison> {
    let input = |e: &dyn std::fmt::Display| ExperimentError::Input(format!("{}: {e}", recording.name));
    let rows = recording.rows().map_err(|e| input(&e))?;
    let mut race = recording.race().map_err(|e| input(&e))?;
    let mut racer: Box<dyn Driver> = match recording.program_path() {
        None => Box::new(ReferenceDriver::new(race.track(), race.car_spec())),
        Some(path) => {
            let text = std::fs::read_to_string(&path).map_err(ExperimentError::io(&path))?;
            let program = parse_program(&text).map_err(|e| input(&e))?;
            let policy = ProgramPolicy::new(&program, race.observation_space(), race.action_space())
                .map_err(|e| input(&e))?;
            Box::new(PolicyDriver(policy))
        }
    };
    let mut seen = Vec::new();
    let report = race::run(&mut race, &mut *racer, 0, recording.max_seconds, &mut |race| {
        seen.push(race.readings().clone())
    });
    let end = if report.crashed {
        End::Crashed
    } else if report.avg_lap.is_some() {
        End::Finished
    } else {
        End::Cap
    };
    let ours = Summary::of(&seen, report.laps.clone(), end, report.distance);
    let torcs = recording.summary(&rows);
    let verdict = ours.judge(&torcs, recording.lap_tolerance());
    let mut replayed = recording.race().map_err(|e| input(&e))?;
    let replay = recording.replay(&mut replayed, &rows);
    Ok(Comparison {
        name: recording.name.clone(),
        torcs,
        ours,
        verdict,
        replay_agrees_for: agreement(&rows, &replay),
    })
}

/// How long (s after the green light) the replay's speed stays within 5% and 1 km/h of the
/// recording's.
fn agreement(rows: &[Row], replay: &[Readings]) -> f64 {
    let mut agreed = 0.0;
    for (row, ours) in rows.iter().zip(replay) {
        let theirs = &row.readings;
        if theirs.cur_lap_time < 0.0 && agreed == 0.0 {
            continue;
        }
        let gap = (ours.speed[0] - theirs.speed[0]).abs();
        if gap > 1.0 && gap > 0.05 * theirs.speed[0].abs() {
            break;
        }
        agreed = theirs.cur_lap_time.max(agreed);
    }
    agreed
}
