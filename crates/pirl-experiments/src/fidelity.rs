//! The racing simulator against real TORCS, recording by recording, as `pirl fidelity`
//! reports it: each recorded race driven again here by the same driver and judged by what the
//! fidelity targets name (lap times, crash points, speeds and gears), and the recorded actions
//! replayed open loop, to show how long the two simulators stay together on the same inputs:
//! from the grid, and for a second from the recorded car's motion every five seconds, which
//! holds the car model to TORCS's wherever the races go on the track, a slide included; and
//! handed TORCS's car's motion every second and driven on by the recording's own driver, to
//! show whether the two cars leave the track at the same moments of a race.

use crate::error::{ExperimentError, Result};
use pirl_core::Env;
use pirl_envs::racing::driver::ReferenceDriver;
use pirl_envs::racing::env::Racing;
use pirl_envs::racing::race::{self, Driver, PolicyDriver};
use pirl_envs::racing::recording::{End, Recording, Row, Summary, Verdict};
use pirl_envs::racing::sensors::Readings;
use pirl_lang::{parse_program, ProgramPolicy};
use serde::Serialize;
use std::f64::consts::PI;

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
    /// How far ours is from TORCS's car a second after restarts from its motion.
    pub restarts: Restarts,
    /// Whether ours leaves the track where TORCS's car does, driven on from its motion.
    pub handoffs: Handoffs,
}

/// Messages between restarts from the recorded car's motion (5 s).
const RESTART_EVERY: usize = 250;
/// Messages driven from each restart (1 s).
const HORIZON: usize = 50;

/// How far our car is from TORCS's a second ([`HORIZON`] messages) after being put in its
/// place, moving as it moved, and driven with the recorded answers: the 90th percentile over
/// restarts every five seconds of the recording, where TORCS's car stayed on the track.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Restarts {
    /// Restarts that lasted the second.
    pub count: usize,
    /// The gap in forward speed (km/h).
    #[serde(serialize_with = "pirl_core::round_to::one::<3, _>")]
    pub speed: f64,
    /// The gap in sideways speed (km/h).
    #[serde(serialize_with = "pirl_core::round_to::one::<3, _>")]
    pub sideways: f64,
    /// The gap in the car's position across the track (m).
    #[serde(serialize_with = "pirl_core::round_to::one::<3, _>")]
    pub across: f64,
    /// The gap in the car's angle to the track (rad).
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    pub angle: f64,
}

impl Restarts {
    /// Restarts every [`RESTART_EVERY`] messages of `rows` in `race`.
    pub fn measure(race: &mut Racing, rows: &[Row]) -> Self {
        let half_width = race.track().width / 2.0;
        let mut gaps: [Vec<f64>; 4] = Default::default();
        for k in (1..rows.len().saturating_sub(HORIZON)).step_by(RESTART_EVERY) {
            // The car model's second, not the barriers': TORCS's car stays on the track.
            if rows[k..=k + HORIZON]
                .iter()
                .any(|r| r.readings.track_pos.abs() > 1.0)
            {
                continue;
            }
            let Some(ours) = Recording::replay_from(race, rows, k, HORIZON) else {
                continue;
            };
            if ours.len() < HORIZON {
                continue;
            }
            let (ours, theirs) = (&ours[HORIZON - 1], &rows[k + HORIZON].readings);
            let angle = (ours.angle - theirs.angle + PI).rem_euclid(2.0 * PI) - PI;
            for (gap, value) in gaps.iter_mut().zip([
                ours.speed[0] - theirs.speed[0],
                ours.speed[1] - theirs.speed[1],
                (ours.track_pos - theirs.track_pos) * half_width,
                angle,
            ]) {
                gap.push(value.abs());
            }
        }
        let count = gaps[0].len();
        let [speed, sideways, across, angle] = gaps.map(percentile_90);
        Self {
            count,
            speed,
            sideways,
            across,
            angle,
        }
    }
}

/// Messages between hand-offs (1 s).
const HANDOFF_EVERY: usize = 50;
/// Messages driven from each hand-off (10 s).
const HANDOFF_HORIZON: usize = 500;

/// Whether our car leaves the track for good (or its race ends otherwise) within ten seconds
/// ([`HANDOFF_HORIZON`] messages) of the moments TORCS's car does: put in TORCS's car's place
/// every second where that car was on the track, moving as it moved, and driven on by the
/// recording's own driver (its first answers the recorded ones, while the driver's history
/// fills). Where a race is decided by a slide, a kerb or a barrier, this shows whether the two
/// simulators decide it alike, which one whole race cannot: one race turns on its first
/// difference.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Handoffs {
    /// Hand-offs made.
    pub count: usize,
    /// Hand-offs after which both cars left the track, or both stayed on it.
    pub agree: usize,
    /// Hand-offs after which only ours left the track.
    pub ours_only: usize,
    /// Hand-offs after which only TORCS's car left the track.
    pub torcs_only: usize,
}

impl Handoffs {
    /// Hand-offs every [`HANDOFF_EVERY`] messages of `rows` in `race`, to a fresh driver from
    /// `driver` each time; `ended_off` says whether the recorded race ended with the car off
    /// the track (the crash rule ending it).
    pub fn measure(
        race: &mut Racing,
        rows: &[Row],
        ended_off: bool,
        driver: &mut dyn FnMut(&Racing) -> Result<Box<dyn Driver>>,
    ) -> Result<Self> {
        let mut handoffs = Self::default();
        for k in (1..rows.len().saturating_sub(1)).step_by(HANDOFF_EVERY) {
            if rows[k].readings.track_pos.abs() > 1.0 {
                continue;
            }
            let Some(snapshot) = Recording::snapshot(rows, k) else {
                continue;
            };
            let mut observation = vec![0.0; race.observation_space().dim()];
            if race.restart_at(&snapshot, &mut observation).is_err() {
                continue;
            }
            let mut racer = driver(race)?;
            let ours = leaves_track(race, &mut *racer, &rows[k..], observation);
            // The recordings' crash rule is `Racing-v0`'s: so many messages off the track.
            let theirs = torcs_leaves_track(&rows[k + 1..], ended_off, race.options().off_track_steps);
            handoffs.count += 1;
            match (ours, theirs) {
                (true, false) => handoffs.ours_only += 1,
                (false, true) => handoffs.torcs_only += 1,
                _ => handoffs.agree += 1,
            }
        }
        Ok(handoffs)
    }

    /// The sum of two counts.
    pub fn add(&self, other: &Self) -> Self {
        Self {
            count: self.count + other.count,
            agree: self.agree + other.agree,
            ours_only: self.ours_only + other.ours_only,
            torcs_only: self.torcs_only + other.torcs_only,
        }
    }
}

/// Whether `race`, just put in motion, leaves the track for good (its crash rule ends it) or
/// its race ends otherwise within the horizon, driven by `racer`, the answers of `recorded`
/// coming first while its history fills.
fn leaves_track(
    race: &mut Racing,
    racer: &mut dyn Driver,
    recorded: &[Row],
    mut observation: Vec<f64>,
) -> bool {
    let window = racer.window();
    let mut history = pirl_core::History::new(observation.len(), window);
    history.reset(&observation);
    for i in 0..HANDOFF_HORIZON {
        let controls = match recorded.get(i).and_then(|r| r.action) {
            Some(action) if i < window => action,
            _ => racer.controls(race.readings(), &history),
        };
        let Ok(step) = race.step_controls(&controls, &mut observation) else {
            return false;
        };
        history.push(&observation);
        if step.done() {
            return step.terminated;
        }
    }
    false
}

/// Whether TORCS's car leaves the track for good within the horizon of `after`, the messages
/// after a hand-off: off it for `off_track` messages in a row (the crash rule), or at the
/// recording's end when that race ended off the track.
fn torcs_leaves_track(after: &[Row], ended_off: bool, off_track: usize) -> bool {
    let mut off = 0;
    for (i, row) in after.iter().take(HANDOFF_HORIZON).enumerate() {
        off = if row.readings.track_pos.abs() > 1.0 {
            off + 1
        } else {
            0
        };
        if off >= off_track || (ended_off && off > 0 && i + 1 == after.len()) {
            return true;
        }
    }
    false
}

/// The recording's driver in `race`: the reference driver, or its program.
fn driver_of(recording: &Recording, race: &Racing) -> Result<Box<dyn Driver>> {
    let input = |e: &dyn std::fmt::Display| ExperimentError::Input(format!("{}: {e}", recording.name));
    Ok(match recording.program_path() {
        None => Box::new(ReferenceDriver::new(race.track(), race.car_spec())),
        Some(path) => {
            let text = std::fs::read_to_string(&path).map_err(ExperimentError::io(&path))?;
            let program = parse_program(&text).map_err(|e| input(&e))?;
            let policy = ProgramPolicy::new(&program, race.observation_space(), race.action_space())
                .map_err(|e| input(&e))?;
            Box::new(PolicyDriver(policy))
        }
    })
}

/// The recording, its driver's race here, the replay of its actions, and hand-offs.
pub fn compare(recording: &Recording) -> Result<Comparison> {
    let input = |e: &dyn std::fmt::Display| ExperimentError::Input(format!("{}: {e}", recording.name));
    let rows = recording.rows().map_err(|e| input(&e))?;
    let mut race = recording.race().map_err(|e| input(&e))?;
    let mut racer = driver_of(recording, &race)?;
    let mut seen = Vec::new();
    let report = race::run(
        &mut race,
        &mut *racer,
        recording.seed(),
        recording.max_seconds,
        &mut |race| seen.push(race.readings().clone()),
    );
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
    let restarts = Restarts::measure(&mut replayed, &rows);
    let ended_off = rows.last().is_some_and(|r| r.readings.track_pos.abs() > 1.0);
    let handoffs = Handoffs::measure(&mut replayed, &rows, ended_off, &mut |race| {
        driver_of(recording, race)
    })?;
    Ok(Comparison {
        name: recording.name.clone(),
        torcs,
        ours,
        verdict,
        replay_agrees_for: agreement(&rows, &replay),
        restarts,
        handoffs,
    })
}

/// The 90th percentile of `values` (the nearest rank), 0 for none.
fn percentile_90(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    match values.len() {
        0 => 0.0,
        n => values[(n * 9).div_ceil(10) - 1],
    }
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
