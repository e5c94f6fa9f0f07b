//! `pirl render`: a map of a track (PNG or SVG), with a race driven on it coloured by speed.

use crate::race::{driver, race_on};
use crate::{experiment_error, InputError};
use pirl_envs::racing::race;
use pirl_experiments::track_map::{Sample, TrackMap};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The track: a name (`g-track-1`, `aalborg`, …) or a TORCS track file.
    #[arg(long, default_value = "g-track-1")]
    track: String,
    /// Who drives the trajectory drawn: `reference`, a program file, a trained oracle's
    /// directory, or `none` for the track alone.
    #[arg(long, default_value = "reference")]
    driver: String,
    /// Laps to drive.
    #[arg(long, default_value_t = 1, value_parser = crate::args::laps)]
    laps: usize,
    /// The image to write: `*.png` or `*.svg`.
    #[arg(long)]
    out: PathBuf,
    /// Print what was drawn as JSON.
    #[arg(long)]
    json: bool,
}

/// What `--json` prints.
#[derive(serde::Serialize)]
struct Rendered<'a> {
    track: &'a str,
    length_m: f64,
    file: String,
    width: u32,
    height: u32,
    /// Control steps drawn (0 for the track alone).
    steps: usize,
    /// The scale's top, the fastest speed driven.
    top_speed_kmh: Option<f64>,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    if !matches!(args.out.extension().and_then(|e| e.to_str()), Some("png" | "svg")) {
        return Err(InputError(format!(
            "{}: pirl render writes PNG or SVG; name the file *.png or *.svg",
            args.out.display()
        ))
        .into());
    }
    let mut race = race_on(&args.track, args.laps)?;
    let mut path = Vec::new();
    if args.driver != "none" {
        let mut who = driver(&args.driver, &race)?;
        race::run(&mut race, &mut *who, 0, 900.0, &mut |race| {
            path.push(Sample {
                position: race.car().position,
                speed_kmh: race.car().speed() * 3.6,
            });
        });
    }
    let track = race.track();
    let steps = path.len();
    let top_speed_kmh = path.iter().map(|s| s.speed_kmh).reduce(f64::max);
    let map = TrackMap::of(track).with_path(path);
    map.write(&args.out).map_err(experiment_error)?;
    if args.json {
        let (width, height) = map.size();
        let rendered = Rendered {
            track: &track.name,
            length_m: pirl_core::rounded(track.length, 2),
            file: args.out.display().to_string(),
            width,
            height,
            steps,
            top_speed_kmh: top_speed_kmh.map(|v| pirl_core::rounded(v, 2)),
        };
        outln!("{}", serde_json::to_string(&rendered)?);
    } else {
        outln!("{}: wrote {}", track.name, args.out.display());
    }
    Ok(())
}
