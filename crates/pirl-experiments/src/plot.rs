//! Line charts as PNG images: axes with numeric ticks, one polyline per series, a legend.
//!
//! Self-contained on purpose: a 5×7 bitmap font covers the few characters charts need, so no
//! font file or system library is involved.

use crate::error::Result;
use std::path::Path;

const WIDTH: usize = 800;
const HEIGHT: usize = 480;
const LEFT: usize = 80;
const RIGHT: usize = 20;
const TOP: usize = 40;
const BOTTOM: usize = 60;

/// An RGB colour.
pub type Rgb = [u8; 3];

/// One line of a chart.
pub struct Series<'a> {
    /// Its legend label.
    pub label: &'a str,
    /// Its colour.
    pub color: Rgb,
    /// Its points, in x order; non-finite values leave a gap.
    pub points: Vec<(f64, f64)>,
}

/// A chart to draw.
pub struct LineChart<'a> {
    /// Above the plot.
    pub title: &'a str,
    /// Under the x axis.
    pub x_label: &'a str,
    /// Beside the y axis.
    pub y_label: &'a str,
    /// The lines.
    pub series: Vec<Series<'a>>,
}

impl LineChart<'_> {
    /// Renders the chart and writes it to `path` as a PNG (atomically).
    pub fn write_png(&self, path: &Path) -> Result<()> {
        let mut canvas = Canvas::new();
        self.draw(&mut canvas);
        let mut bytes = Vec::new();
        {
            let mut encoder = png::Encoder::new(&mut bytes, WIDTH as u32, HEIGHT as u32);
            encoder.set_color(png::ColorType::Rgb);
            encoder.set_depth(png::BitDepth::Eight);
            let mut writer = encoder.write_header()?;
            writer.write_image_data(&canvas.pixels)?;
        }
        crate::record::write(path, &bytes)
    }

    fn draw(&self, canvas: &mut Canvas) {
        let finite = |v: &f64| v.is_finite();
        let xs = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0))
            .filter(finite);
        let ys = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .filter(finite);
        let (x0, x1) = padded_range(xs, 0.0);
        let (y0, y1) = padded_range(ys, 0.05);
        let (plot_w, plot_h) = ((WIDTH - LEFT - RIGHT) as f64, (HEIGHT - TOP - BOTTOM) as f64);
        let to_px = |x: f64, y: f64| {
            (
                LEFT as f64 + (x - x0) / (x1 - x0) * plot_w,
                TOP as f64 + (1.0 - (y - y0) / (y1 - y0)) * plot_h,
            )
        };
        let grey = [200, 200, 200];
        for tick in ticks(y0, y1) {
            let (_, py) = to_px(x0, tick);
            canvas.line(LEFT as f64, py, (WIDTH - RIGHT) as f64, py, grey);
            let label = format_tick(tick);
            canvas.text(
                LEFT.saturating_sub(8 + 6 * label.len()),
                py as usize - 3,
                &label,
                [0, 0, 0],
            );
        }
        for tick in ticks(x0, x1) {
            let (px, _) = to_px(tick, y0);
            canvas.line(px, TOP as f64, px, (HEIGHT - BOTTOM) as f64, grey);
            let label = format_tick(tick);
            canvas.text(
                (px as usize).saturating_sub(3 * label.len()),
                HEIGHT - BOTTOM + 8,
                &label,
                [0, 0, 0],
            );
        }
        let black = [0, 0, 0];
        canvas.line(
            LEFT as f64,
            TOP as f64,
            LEFT as f64,
            (HEIGHT - BOTTOM) as f64,
            black,
        );
        canvas.line(
            LEFT as f64,
            (HEIGHT - BOTTOM) as f64,
            (WIDTH - RIGHT) as f64,
            (HEIGHT - BOTTOM) as f64,
            black,
        );
        for series in &self.series {
            for pair in series.points.windows(2) {
                let (a, b) = (pair[0], pair[1]);
                if [a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
                    let (ax, ay) = to_px(a.0, a.1);
                    let (bx, by) = to_px(b.0, b.1);
                    canvas.thick_line(ax, ay, bx, by, series.color);
                }
            }
        }
        canvas.text(LEFT, 14, self.title, black);
        canvas.text(
            LEFT + (WIDTH - LEFT - RIGHT) / 2 - 3 * self.x_label.len(),
            HEIGHT - 24,
            self.x_label,
            black,
        );
        canvas.text(8, TOP - 16, self.y_label, black);
        let mut legend_x = WIDTH - RIGHT - 10;
        for series in self.series.iter().rev() {
            legend_x -= 6 * series.label.len() + 30;
            canvas.fill(legend_x, 14, 14, 7, series.color);
            canvas.text(legend_x + 18, 14, series.label, black);
        }
    }
}

/// The range of `values`, widened by `pad` of its span (and to a unit span if flat).
fn padded_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        return (lo - 0.5, hi + 0.5);
    }
    let margin = (hi - lo) * pad;
    (lo - margin, hi + margin)
}

/// Round tick positions, about five across the range.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let raw = (hi - lo) / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(magnitude * 10.0);
    let mut tick = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while tick <= hi + step * 1e-9 && out.len() < 20 {
        out.push(if tick.abs() < step * 1e-9 { 0.0 } else { tick });
        tick += step;
    }
    out
}

fn format_tick(v: f64) -> String {
    if v.abs() >= 10_000.0 && (v / 1000.0).fract() == 0.0 {
        format!("{}k", v / 1000.0)
    } else if v.fract() == 0.0 {
        format!("{v}")
    } else {
        format!("{v:.2}").trim_end_matches('0').to_string()
    }
}

struct Canvas {
    pixels: Vec<u8>,
}

impl Canvas {
    fn new() -> Self {
        Self {
            pixels: vec![255; WIDTH * HEIGHT * 3],
        }
    }

    fn set(&mut self, x: i64, y: i64, color: Rgb) {
        if (0..WIDTH as i64).contains(&x) && (0..HEIGHT as i64).contains(&y) {
            let at = (y as usize * WIDTH + x as usize) * 3;
            self.pixels[at..at + 3].copy_from_slice(&color);
        }
    }

    fn fill(&mut self, x: usize, y: usize, w: usize, h: usize, color: Rgb) {
        for dy in 0..h {
            for dx in 0..w {
                self.set((x + dx) as i64, (y + dy) as i64, color);
            }
        }
    }

    fn line(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, color: Rgb) {
        let steps = (x1 - x0).abs().max((y1 - y0).abs()).ceil().max(1.0) as usize;
        for i in 0..=steps {
            let t = i as f64 / steps as f64;
            self.set(
                (x0 + t * (x1 - x0)).round() as i64,
                (y0 + t * (y1 - y0)).round() as i64,
                color,
            );
        }
    }

    fn thick_line(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, color: Rgb) {
        for (dx, dy) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] {
            self.line(x0 + dx, y0 + dy, x1 + dx, y1 + dy, color);
        }
    }

    /// Draws `text` with its top-left corner at (x, y); characters without a glyph are skipped.
    fn text(&mut self, x: usize, y: usize, text: &str, color: Rgb) {
        for (i, c) in text.chars().enumerate() {
            if let Some(rows) = glyph(c) {
                for (row, bits) in rows.iter().enumerate() {
                    for col in 0..5 {
                        if bits & (0b10000 >> col) != 0 {
                            self.set((x + 6 * i + col) as i64, (y + row) as i64, color);
                        }
                    }
                }
            }
        }
    }
}

/// A 5×7 glyph, one row per byte, leftmost pixel in bit 4.
fn glyph(c: char) -> Option<[u8; 7]> {
    Some(match c.to_ascii_lowercase() {
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        ',' => [0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08],
        ':' => [0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '/' => [0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        'a' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'b' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'c' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'd' => [0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E],
        'e' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'f' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'g' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'h' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'i' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'j' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'k' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'l' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'm' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'n' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'o' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'p' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'r' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        's' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        't' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'u' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'v' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'w' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'x' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'y' => [0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04],
        'z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        assert_eq!(ticks(0.0, 100.0), vec![0.0, 20.0, 40.0, 60.0, 80.0, 100.0]);
        // A span of 140 wants steps of about 28: the round step is 50.
        assert_eq!(ticks(-200.0, -60.0), vec![-200.0, -150.0, -100.0]);
        assert_eq!(format_tick(50_000.0), "50k");
        assert_eq!(format_tick(0.25), "0.25");
    }
}
