//! `pirl render`: an SVG of a track, and of a race driven on it coloured by speed.

use crate::race::{driver, race_on};
use crate::InputError;
use anyhow::Context;
use pirl_envs::racing::race;
use std::fmt::Write as _;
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
    /// The SVG file to write.
    #[arg(long)]
    out: PathBuf,
}

/// Metres between the points that draw the track's edges.
const EDGE_STEP: f64 = 2.0;

pub fn run(args: &Args) -> anyhow::Result<()> {
    if args.out.extension().and_then(|e| e.to_str()) != Some("svg") {
        return Err(InputError(format!(
            "{}: pirl render writes SVG; name the file *.svg",
            args.out.display()
        ))
        .into());
    }
    let mut race = race_on(&args.track, args.laps)?;
    let mut path: Vec<([f64; 2], f64)> = Vec::new();
    if args.driver != "none" {
        let mut who = driver(&args.driver, &race)?;
        race::run(&mut race, &mut *who, 0, 900.0, &mut |race| {
            path.push((race.car().position, race.car().speed() * 3.6));
        });
    }
    let track = race.track();
    let half = track.width / 2.0;
    let edge = |across: f64| -> Vec<[f64; 2]> {
        let steps = (track.length / EDGE_STEP).ceil() as usize;
        (0..=steps)
            .map(|k| {
                let (i, along) = track.segment_at(k as f64 * EDGE_STEP);
                track.point(i, along, across)
            })
            .collect()
    };
    let (left, right) = (edge(half), edge(-half));
    let all = left.iter().chain(&right).chain(path.iter().map(|(p, _)| p));
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in all {
        for d in 0..2 {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    let margin = 20.0;
    let (width, height) = (hi[0] - lo[0] + 2.0 * margin, hi[1] - lo[1] + 2.0 * margin);
    // SVG's y grows downwards; the track's grows upwards.
    let at = |p: &[f64; 2]| (p[0] - lo[0] + margin, hi[1] - p[1] + margin);
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {width:.0} {height:.0}" width="{:.0}" height="{:.0}">"#,
        width.min(1600.0),
        height * width.min(1600.0) / width
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(svg, "<title>{}</title>", escape(&track.name));
    for edge in [&left, &right] {
        let points: Vec<String> = edge
            .iter()
            .map(|p| {
                let (x, y) = at(p);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        let _ = writeln!(
            svg,
            r#"<polyline fill="none" stroke="rgb(85,85,85)" stroke-width="1" points="{}"/>"#,
            points.join(" ")
        );
    }
    let top = path.iter().map(|(_, v)| *v).fold(1.0, f64::max);
    for pair in path.windows(2).step_by(2) {
        let ((a, v), (b, _)) = (pair[0], pair[1]);
        let u = (v / top).clamp(0.0, 1.0);
        let colour = format!("rgb({:.0},{:.0},{:.0})", 255.0 * u, 60.0, 255.0 * (1.0 - u));
        let ((x1, y1), (x2, y2)) = (at(&a), at(&b));
        let _ = writeln!(
            svg,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="1.5"/>"#
        );
    }
    let _ = writeln!(
        svg,
        r#"<text x="10" y="20" font-family="sans-serif" font-size="14">{} — {:.0} m; speed from blue (0) to red ({top:.0} km/h)</text>"#,
        escape(&track.name),
        track.length
    );
    svg.push_str("</svg>\n");
    pirl_core::write_atomically(&args.out, svg.as_bytes())
        .with_context(|| format!("writing {}", args.out.display()))?;
    outln!("{}: wrote {}", track.name, args.out.display());
    Ok(())
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
