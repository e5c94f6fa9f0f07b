//! `pirl fidelity`: the racing simulator against real TORCS, recording by recording
//! (`pirl_experiments::fidelity` compares; this picks the recordings and prints).

use crate::{experiment_error, InputError};
use pirl_envs::racing::recording::{recordings, recordings_dir, End, Recording, Summary};
use pirl_experiments::fidelity::{compare, Handoffs};
use rayon::prelude::*;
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
    // Each recording is compared on its own: in parallel, in the recordings' order.
    let comparisons = chosen
        .par_iter()
        .map(|recording| compare(recording))
        .collect::<Result<Vec<_>, _>>()
        .map_err(experiment_error)?;
    if args.json {
        outln!("{}", serde_json::to_string(&comparisons)?);
        return Ok(());
    }
    outln!(
        "{:<32} {:>22} {:>22} {:>7}  {:<30} {:>7}  {:<22} {:<11}",
        "recording",
        "real TORCS",
        "pirl",
        "error",
        "speed at 2/5/10/20 s (T/pirl)",
        "replay",
        "1 s on: km/h, km/h, m",
        "left: P/T/n"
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
        let (r, h) = (&c.restarts, &c.handoffs);
        outln!(
            "{:<32} {:>22} {:>22} {:>7}  {:<30} {:>6.1}s  {:<22} {:<11} {}",
            c.name,
            outcome(&c.torcs),
            outcome(&c.ours),
            error,
            speeds.join(" "),
            c.replay_agrees_for,
            format!("{:.2} {:.2} {:.2}", r.speed, r.sideways, r.across),
            format!("{}/{}/{}", h.ours_only, h.torcs_only, h.count),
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
    outln!(
        "1 s on: how far ours is from TORCS's car a second after restarts from its motion every \
         5 s, in forward speed, sideways speed and across the track (90th percentile)"
    );
    let all = comparisons
        .iter()
        .fold(Handoffs::default(), |sum, c| sum.add(&c.handoffs));
    outln!(
        "left: hand-offs of TORCS's car's motion every second, driven on 10 s by the \
         recording's driver, after which only pirl's car left the track (P), only TORCS's (T), \
         of all (n); in all, {} of {} alike, {} P and {} T",
        all.agree,
        all.count,
        all.ours_only,
        all.torcs_only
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
