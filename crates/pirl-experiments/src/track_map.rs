//! A track seen from above, with a race's trajectory drawn on it coloured by speed and a
//! colour scale to read the speeds from: what `pirl render` writes, as PNG or SVG.
//!
//! The trajectory is one unbroken line, one segment per control step, each segment in the
//! colour of the speed at its start (viridis, a scale that reads in grey too).

use crate::error::{ExperimentError, Result};
use crate::plot::{encode_png, register_font, FAMILY};
use pirl_envs::racing::track::Track;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Metres between the points that draw the track's edges.
const EDGE_STEP: f64 = 2.0;
/// The image's longer side, in pixels.
const LONG_SIDE: u32 = 1200;
/// The shorter side at least, so that a long thin track still has room for its scale.
const SHORT_SIDE: u32 = 480;
/// The colour scale's column on the right, in pixels.
const SCALE_WIDTH: u32 = 110;
/// The edges' colour.
pub const EDGE_COLOUR: [u8; 3] = [140, 140, 140];

/// Where the car was at one control step, and how fast it went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Its position on the track's plane, in metres.
    pub position: [f64; 2],
    /// Its speed in km/h.
    pub speed_kmh: f64,
}

/// A track's map, with a trajectory on it or not.
pub struct TrackMap {
    title: String,
    left: Vec<[f64; 2]>,
    right: Vec<[f64; 2]>,
    path: Vec<Sample>,
}

impl TrackMap {
    /// The map of `track`: its two edges, titled with its name and length.
    pub fn of(track: &Track) -> TrackMap {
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
        TrackMap {
            title: format!("{}, {:.0} m", track.name, track.length),
            left: edge(half),
            right: edge(-half),
            path: Vec::new(),
        }
    }

    /// The same map with `path` drawn on it.
    pub fn with_path(self, path: Vec<Sample>) -> TrackMap {
        TrackMap { path, ..self }
    }

    /// The image's size in pixels: the track's aspect, with the scale's column beside it.
    pub fn size(&self) -> (u32, u32) {
        let ((x0, x1), (y0, y1)) = self.extent();
        let (w, h) = (x1 - x0, y1 - y0);
        let long = f64::from(LONG_SIDE - SCALE_WIDTH);
        let (w_px, h_px) = if w >= h {
            (long, (long * h / w).max(f64::from(SHORT_SIDE)))
        } else {
            ((long * w / h).max(f64::from(SHORT_SIDE)), long)
        };
        (w_px as u32 + SCALE_WIDTH, h_px as u32)
    }

    /// Writes the map to `path`: PNG or SVG by its extension (atomically).
    pub fn write(&self, path: &Path) -> Result<()> {
        let (width, height) = self.size();
        let bytes = match path.extension().and_then(|e| e.to_str()) {
            Some("png") => encode_png(&self.render()?, width, height)?,
            Some("svg") => {
                let mut text = String::new();
                {
                    let root = SVGBackend::with_string(&mut text, (width, height)).into_drawing_area();
                    self.draw(&root)
                        .map_err(|e| ExperimentError::Chart(e.to_string()))?;
                }
                text.into_bytes()
            }
            _ => {
                return Err(ExperimentError::Input(format!(
                    "{}: a map is written as PNG or SVG; name the file *.png or *.svg",
                    path.display()
                )))
            }
        };
        crate::record::write(path, &bytes)
    }

    /// The map as RGB pixels, row by row, of [`TrackMap::size`].
    pub fn render(&self) -> Result<Vec<u8>> {
        let (width, height) = self.size();
        let mut pixels = vec![0u8; (width * height * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, (width, height)).into_drawing_area();
            self.draw(&root)
                .map_err(|e| ExperimentError::Chart(e.to_string()))?;
        }
        Ok(pixels)
    }

    /// The colour of `speed` on a scale from 0 to `top` km/h.
    pub fn colour(speed: f64, top: f64) -> [u8; 3] {
        let RGBColor(r, g, b) = ViridisRGB::get_color_normalized(speed.clamp(0.0, top), 0.0, top);
        [r, g, b]
    }

    /// The scale's top and the step between its ticks: the fastest speed of the trajectory,
    /// rounded up to a whole step (50 km/h for fast runs, 20 for slower, 10 for crawlers).
    fn scale(&self) -> (f64, f64) {
        let fastest = self.path.iter().map(|s| s.speed_kmh).fold(0.0, f64::max);
        let step = match fastest {
            v if v > 150.0 => 50.0,
            v if v > 60.0 => 20.0,
            _ => 10.0,
        };
        (((fastest / step).ceil() * step).max(step), step)
    }

    /// The smallest box holding both edges and the trajectory, in metres.
    fn extent(&self) -> ((f64, f64), (f64, f64)) {
        let points = self
            .left
            .iter()
            .chain(&self.right)
            .chain(self.path.iter().map(|s| &s.position));
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points.filter(|p| p[0].is_finite() && p[1].is_finite()) {
            for d in 0..2 {
                lo[d] = lo[d].min(p[d]);
                hi[d] = hi[d].max(p[d]);
            }
        }
        if !lo[0].is_finite() {
            return ((0.0, 1.0), (0.0, 1.0));
        }
        ((lo[0], hi[0].max(lo[0] + 1.0)), (lo[1], hi[1].max(lo[1] + 1.0)))
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        register_font();
        root.fill(&WHITE)?;
        let (width, height) = root.dim_in_pixel();
        let (map, scale) = root.split_horizontally(width - SCALE_WIDTH);
        let ((x0, x1), (y0, y1)) = self.extent();
        // Equal metres per pixel across and up, the track centred in its area.
        let (map_w, map_h) = (f64::from(width - SCALE_WIDTH - 40), f64::from(height - 70));
        // A little more than fits, so that no edge touches the image's border.
        let metres_per_pixel = 1.04 * ((x1 - x0) / map_w).max((y1 - y0) / map_h);
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let (half_w, half_h) = (
            metres_per_pixel * f64::from(width - SCALE_WIDTH) / 2.0,
            metres_per_pixel * f64::from(height - 40) / 2.0,
        );
        let mut chart = ChartBuilder::on(&map)
            .caption(&self.title, (FAMILY, 20))
            .margin(6)
            .build_cartesian_2d(cx - half_w..cx + half_w, cy - half_h..cy + half_h)?;
        let [r, g, b] = EDGE_COLOUR;
        for edge in [&self.left, &self.right] {
            chart.draw_series(std::iter::once(PathElement::new(
                edge.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>(),
                // 1-pixel strokes are anti-aliased into dots where nearly level.
                RGBColor(r, g, b).stroke_width(2),
            )))?;
        }
        if self.path.is_empty() {
            return root.present();
        }
        let (top, step) = self.scale();
        chart.draw_series(self.path.windows(2).map(|pair| {
            let [r, g, b] = TrackMap::colour(pair[0].speed_kmh, top);
            PathElement::new(
                vec![
                    (pair[0].position[0], pair[0].position[1]),
                    (pair[1].position[0], pair[1].position[1]),
                ],
                RGBColor(r, g, b).stroke_width(2),
            )
        }))?;
        draw_scale(&scale, top, step)?;
        root.present()
    }
}

/// The colour scale: a bar from 0 (bottom) to `top` km/h, with a tick every `step`.
fn draw_scale<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    top: f64,
    step: f64,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (_, height) = area.dim_in_pixel();
    let (bar_top, bar_bottom) = (40i32, height as i32 - 40);
    let (bar_left, bar_right) = (10i32, 34i32);
    let span = f64::from(bar_bottom - bar_top);
    for y in bar_top..bar_bottom {
        let speed = top * f64::from(bar_bottom - y) / span;
        let [r, g, b] = TrackMap::colour(speed, top);
        area.draw(&Rectangle::new(
            [(bar_left, y), (bar_right, y + 1)],
            RGBColor(r, g, b).filled(),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(bar_left, bar_top), (bar_right, bar_bottom)],
        BLACK,
    ))?;
    let label = (FAMILY, 13).into_font().color(&BLACK);
    let ticks = (top / step).round() as i32;
    for k in 0..=ticks {
        let speed = step * f64::from(k);
        let y = bar_bottom - (span * speed / top).round() as i32;
        area.draw(&PathElement::new(vec![(bar_right, y), (bar_right + 5, y)], BLACK))?;
        area.draw(&Text::new(
            format!("{speed:.0}"),
            (bar_right + 8, y - 7),
            label.clone(),
        ))?;
    }
    area.draw(&Text::new("km/h", (bar_left, bar_top - 24), label))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use pirl_envs::racing::find_track;

    fn has(pixels: &[u8], colour: [u8; 3]) -> bool {
        pixels.chunks_exact(3).any(|p| p == colour)
    }

    /// A lap's worth of samples along the centre line, slow to fast.
    fn centre_line(track: &Track, samples: usize) -> Vec<Sample> {
        (0..samples)
            .map(|k| {
                let along = track.length * k as f64 / samples as f64;
                let (i, at) = track.segment_at(along);
                Sample {
                    position: track.point(i, at, 0.0),
                    speed_kmh: 200.0 * k as f64 / samples as f64,
                }
            })
            .collect()
    }

    #[test]
    fn edges_trajectory_and_scale_all_have_pixels() {
        let track = find_track("g-track-1").unwrap().load().unwrap();
        let map = TrackMap::of(&track).with_path(centre_line(&track, 2_000));
        let pixels = map.render().unwrap();
        assert!(has(&pixels, EDGE_COLOUR), "no edge drawn");
        let (top, step) = map.scale();
        assert_eq!((top, step), (200.0, 50.0));
        // The trajectory is unbroken: the colours of the slow start, the middle and the fast
        // end each appear, drawn by the line as well as in the scale.
        let (width, _) = map.size();
        let in_map = |colour: [u8; 3]| {
            pixels
                .chunks_exact(3)
                .enumerate()
                .any(|(i, p)| p == colour && (i as u32 % width) < width - SCALE_WIDTH)
        };
        for sample in [10, 1_000, 1_990] {
            let colour = TrackMap::colour(map.path[sample].speed_kmh, top);
            assert!(
                in_map(colour),
                "sample {sample}'s colour {colour:?} not on the map"
            );
        }
        // The scale's column runs from the bottom colour to the top one.
        let near = |p: &[u8], colour: [u8; 3]| p.iter().zip(colour).all(|(&a, b)| a.abs_diff(b) <= 8);
        let in_scale = |colour: [u8; 3]| {
            pixels
                .chunks_exact(3)
                .enumerate()
                .any(|(i, p)| near(p, colour) && (i as u32 % width) >= width - SCALE_WIDTH)
        };
        assert!(in_scale(TrackMap::colour(0.0, top)), "no slow end on the scale");
        assert!(in_scale(TrackMap::colour(top, top)), "no fast end on the scale");
    }

    #[test]
    fn the_track_alone_and_svg_are_written() {
        let track = find_track("aalborg").unwrap().load().unwrap();
        let dir = std::env::temp_dir().join(format!("pirl-map-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let map = TrackMap::of(&track);
        map.write(&dir.join("a.png")).unwrap();
        map.with_path(centre_line(&track, 300))
            .write(&dir.join("a.svg"))
            .unwrap();
        let svg = std::fs::read_to_string(dir.join("a.svg")).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("km/h"));
        assert!(std::fs::read(dir.join("a.png")).unwrap().starts_with(b"\x89PNG"));
        let wrong = TrackMap::of(&track).write(&dir.join("a.jpg"));
        assert!(matches!(wrong, Err(ExperimentError::Input(_))));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
