//! `pirl fidelity`: the racing simulator against real TORCS, recording by recording. Each
//! recorded race is driven again here by the same driver, and judged by what the fidelity
//! targets name (lap times, crash points, speeds and gears); the recorded actions are also
//! replayed open loop, to show how long the two simulators stay together on the same inputs.

use crate::race::driver;
use crate::InputError;
use pirl_envs::racing::race;
use pirl_envs::racing::recording::{recordings, recordings_dir, End, Recording, Row, Summary, Verdict};
use pirl_envs::racing::sensors::Readings;
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The recordings' folder (an `index.json`, `programs/` and `traces/`); by default the
    /// checkout's `data/torcs-recordings`, where pirl was built from one that is still there.
    #[arg(long)]
    recordings: Option<PathBuf>,
    /// Only the recordings whose name contains this.
    #[arg(long)]
    only: Option<String>,
    /// Print the results as JSON.
    #[arg(long)]
    json: bool,
}

/// One recording's comparison, as `--json` prints it.
#[derive(Serialize)]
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
    pub replay_agrees_for: f64,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let dir = match &args.recordings {
        Some(dir) => dir.clone(),
        None if recordings_dir().is_dir() => recordings_dir(),
        None => {
            return Err(InputError(
                "the recordings of real TORCS are not built into pirl: give their folder (a \
                 checkout's data/torcs-recordings) with --recordings"
                    .into(),
            )
            .into())
        }
    };
    let all = recordings(&dir).map_err(|e| InputError(e.to_string()))?;
    let chosen: Vec<&Recording> = all
        .iter()
        .filter(|r| args.only.as_ref().is_none_or(|o| r.name.contains(o.as_str())))
        .collect();
    if chosen.is_empty() {
        return Err(InputError(format!(
            "no recording in {} has a name containing `{}`",
            dir.display(),
            args.only.as_deref().unwrap_or_default()
        ))
        .into());
    }
    let mut comparisons = Vec::new();
    for recording in chosen {
        comparisons.push(compare(recording)?);
    }
    if args.json {
        outln!("{}", serde_json::to_string(&comparisons)?);
        return Ok(());
    }
    outln!(
        "{:<32} {:>22} {:>22} {:>7}  {:<30} {:>7}",
        "recording",
        "real TORCS",
        "pirl",
        "error",
        "speed at 2/5/10/20 s (T/pirl)",
        "replay"
    );
    for c in &comparisons {
        let speeds: Vec<String> = c
            .torcs
            .at_times
            .iter()
            .zip(&c.ours.at_times)
            .map(|(t, o)| format!("{:.0}/{:.0}", t.1, o.1))
            .collect();
        let error = match c.verdict.lap_error {
            Some(e) => format!("{:+.1}%", 100.0 * e),
            None => format!("{:+.0}% m", 100.0 * c.verdict.distance_error),
        };
        outln!(
            "{:<32} {:>22} {:>22} {:>7}  {:<30} {:>6.1}s {}",
            c.name,
            outcome(&c.torcs),
            outcome(&c.ours),
            error,
            speeds.join(" "),
            c.replay_agrees_for,
            if c.verdict.within { "within" } else { "OUTSIDE" }
        );
        if c.ours.end == End::Cap || c.torcs.end == End::Cap {
            outln!("{:<32} gears {:?} / {:?}", "", c.torcs.gears, c.ours.gears);
        }
    }
    let within = comparisons.iter().filter(|c| c.verdict.within).count();
    outln!(
        "{within} of {} recordings within the fidelity targets",
        comparisons.len()
    );
    Ok(())
}

/// "finished 157.28 s", "crashed at 828 m", "cap at 459 m".
fn outcome(summary: &Summary) -> String {
    match summary.average_lap() {
        Some(lap) => format!("{} {lap:.2} s", summary.end),
        None => format!("{} at {:.0} m", summary.end, summary.distance),
    }
}

/// The recording, its driver's race here, and the replay of its actions.
pub fn compare(recording: &Recording) -> anyhow::Result<Comparison> {
    let rows = recording.rows().map_err(|e| InputError(e.to_string()))?;
    let mut race = recording.race().map_err(|e| InputError(e.to_string()))?;
    let who = recording
        .program_path()
        .map_or_else(|| "reference".to_string(), |p| p.display().to_string());
    let mut racer = driver(&who, &race)?;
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
    let mut replayed = recording.race().map_err(|e| InputError(e.to_string()))?;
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
