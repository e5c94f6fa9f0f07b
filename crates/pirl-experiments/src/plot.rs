//! Line charts as PNG images, drawn by plotters: a title, axes with their labels and ticks
//! (whole numbers only where every x is one, as iterations and steps are), one line per
//! series with markers where it has few points (a series of one point is a marker, not
//! nothing), and a legend.
//!
//! Text is set in DejaVu Sans (`fonts/`, its licence beside it), built into the binary, so no
//! font file or system library is needed at run time.

use crate::error::{ExperimentError, Result};
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

const WIDTH: u32 = 800;
const HEIGHT: u32 = 480;
/// The font family charts ask for, registered from the built-in font.
pub(crate) const FAMILY: &str = "sans-serif";
/// Series with at most this many points get a marker at each.
const MARKED: usize = 30;
/// Series with more points than the plot has pixel columns are drawn as their envelope, one
/// vertical stroke per column from the column's lowest to its highest value: what a line
/// through them shows, without the near-vertical strokes that plotters' rasteriser draws past
/// the plot's edges (an oracle's zig-zagging steering).
const COLUMNS: usize = 700;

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
        crate::record::write(path, &encode_png(&self.render()?, WIDTH, HEIGHT)?)
    }

    /// The chart as `WIDTH × HEIGHT` RGB pixels, row by row.
    pub fn render(&self) -> Result<Vec<u8>> {
        register_font();
        let mut pixels = vec![0u8; (WIDTH * HEIGHT * 3) as usize];
        self.draw(&mut pixels)
            .map_err(|e| ExperimentError::Chart(e.to_string()))?;
        Ok(pixels)
    }

    fn draw(&self, pixels: &mut [u8]) -> std::result::Result<(), Box<dyn std::error::Error + '_>> {
        let root = BitMapBackend::with_buffer(pixels, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let finite = |v: &f64| v.is_finite();
        let all = || self.series.iter().flat_map(|s| s.points.iter());
        let (x0, x1) = padded_range(all().map(|p| p.0).filter(finite), 0.0);
        let (y0, y1) = padded_range(all().map(|p| p.1).filter(finite), 0.05);
        let whole_x = all().map(|p| p.0).filter(finite).all(|x| x.fract() == 0.0);
        let mut chart = ChartBuilder::on(&root)
            .caption(self.title, (FAMILY, 20))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let x_ticks = if whole_x {
            ((x1 - x0).floor() as usize + 1).clamp(2, 11)
        } else {
            10
        };
        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 15))
            .x_labels(x_ticks)
            .x_label_formatter(&|x| tick_label(*x, whole_x))
            .y_label_formatter(&|y| tick_label(*y, false))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        for series in &self.series {
            let color = RGBColor(series.color[0], series.color[1], series.color[2]);
            let segments = finite_segments(&series.points);
            let style = color.stroke_width(2);
            let legend = move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style);
            if series.points.len() > COLUMNS {
                let strokes = segments
                    .iter()
                    .flat_map(|segment| envelope(segment, (x0, x1), COLUMNS))
                    .map(|(x, low, high)| PathElement::new(vec![(x, low), (x, high)], color.stroke_width(1)));
                chart.draw_series(strokes)?.label(series.label).legend(legend);
                continue;
            }
            let mut labelled = false;
            for segment in &segments {
                let drawn = chart.draw_series(LineSeries::new(segment.iter().copied(), style))?;
                if !labelled {
                    drawn.label(series.label).legend(legend);
                    labelled = true;
                }
            }
            let count: usize = segments.iter().map(Vec::len).sum();
            if count <= MARKED || segments.iter().any(|s| s.len() == 1) {
                chart.draw_series(
                    segments
                        .iter()
                        .flatten()
                        .map(|&point| Circle::new(point, 3, color.filled())),
                )?;
            }
        }
        chart
            .configure_series_labels()
            .label_font((FAMILY, 13))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(self.legend_corner((x0, x1), (y0, y1)))
            .draw()?;
        root.present()?;
        Ok(())
    }
}

impl LineChart<'_> {
    /// The corner of the plot the legend covers least of the lines in: the one where the
    /// fewest points along the lines (16 between each two of a series') fall in a box of a
    /// third of the width and a quarter of the height (the upper right on a tie).
    fn legend_corner(&self, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> SeriesLabelPosition {
        let (w, h) = ((x1 - x0) / 3.0, (y1 - y0) / 4.0);
        let corners = [
            (SeriesLabelPosition::UpperRight, x1 - w..=x1, y1 - h..=y1),
            (SeriesLabelPosition::UpperLeft, x0..=x0 + w, y1 - h..=y1),
            (SeriesLabelPosition::LowerRight, x1 - w..=x1, y0..=y0 + h),
            (SeriesLabelPosition::LowerLeft, x0..=x0 + w, y0..=y0 + h),
        ];
        let along: Vec<(f64, f64)> = self
            .series
            .iter()
            .flat_map(|s| finite_segments(&s.points))
            .flat_map(|segment| {
                let ends = segment
                    .first()
                    .copied()
                    .into_iter()
                    .chain(segment.last().copied());
                let between = segment.windows(2).flat_map(|pair| {
                    let ((ax, ay), (bx, by)) = (pair[0], pair[1]);
                    (0..16).map(move |k| {
                        let t = f64::from(k) / 16.0;
                        (ax + t * (bx - ax), ay + t * (by - ay))
                    })
                });
                between.chain(ends).collect::<Vec<_>>()
            })
            .collect();
        corners
            .into_iter()
            .min_by_key(|(_, xs, ys)| {
                along
                    .iter()
                    .filter(|(x, y)| xs.contains(x) && ys.contains(y))
                    .count()
            })
            .map_or(SeriesLabelPosition::UpperRight, |(corner, _, _)| corner)
    }
}

/// `pixels` (RGB, row by row) as a PNG file's bytes.
pub(crate) fn encode_png(pixels: &[u8], width: u32, height: u32) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, width, height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.write_header()?.write_image_data(pixels)?;
    }
    Ok(bytes)
}

/// Registers the built-in font under [`FAMILY`], once per process.
pub(crate) fn register_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        let font: &'static [u8] = include_bytes!("../fonts/DejaVuSans.ttf");
        plotters::style::register_font(FAMILY, FontStyle::Normal, font)
            .unwrap_or_else(|_| panic!("the built-in font is a valid TrueType file"));
    });
}

/// The runs of finite points of `points`, split where a value is not finite.
fn finite_segments(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut segments = vec![Vec::new()];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            segments.last_mut().expect("never empty").push((x, y));
        } else if !segments.last().expect("never empty").is_empty() {
            segments.push(Vec::new());
        }
    }
    segments.retain(|s| !s.is_empty());
    segments
}

/// Each of `columns` columns across `range` that `points` (a finite run, in x order) fall in:
/// its middle, and the lowest and highest value there, the run's value in the column before
/// included so that the strokes join.
fn envelope(points: &[(f64, f64)], (x0, x1): (f64, f64), columns: usize) -> Vec<(f64, f64, f64)> {
    let width = (x1 - x0) / columns as f64;
    let column_of = |x: f64| (((x - x0) / width) as usize).min(columns - 1);
    let mut strokes: Vec<(usize, f64, f64)> = Vec::new();
    let mut previous: Option<f64> = None;
    for &(x, y) in points {
        let column = column_of(x);
        match strokes.last_mut() {
            Some((c, low, high)) if *c == column => {
                *low = low.min(y);
                *high = high.max(y);
            }
            _ => {
                let from = previous.unwrap_or(y);
                strokes.push((column, from.min(y), from.max(y)));
            }
        }
        previous = Some(y);
    }
    strokes
        .into_iter()
        .map(|(c, low, high)| (x0 + (c as f64 + 0.5) * width, low, high))
        .collect()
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

/// A tick's text: `whole` axes label only whole numbers (the others' ticks are left bare);
/// thousands read `25k`; others with at most three decimals, trailing zeros dropped.
fn tick_label(v: f64, whole: bool) -> String {
    if whole {
        return if (v - v.round()).abs() < 1e-9 {
            format!("{}", v.round())
        } else {
            String::new()
        };
    }
    if v.abs() >= 10_000.0 && (v / 1000.0).fract() == 0.0 {
        return format!("{}k", v / 1000.0);
    }
    pirl_core::trimmed_decimal(v, 3)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether `pixels` hold `color` anywhere.
    fn has(pixels: &[u8], color: Rgb) -> bool {
        pixels.chunks_exact(3).any(|p| p == color)
    }

    #[test]
    fn every_series_is_drawn_even_of_one_point() {
        let (red, blue) = ([214, 39, 40], [31, 119, 180]);
        let chart = LineChart {
            title: "reward per iteration",
            x_label: "iteration",
            y_label: "reward",
            series: vec![
                Series {
                    label: "one point",
                    color: red,
                    points: vec![(0.0, 200.0)],
                },
                Series {
                    label: "a line with a gap",
                    color: blue,
                    points: vec![(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0), (3.0, 2.0)],
                },
            ],
        };
        let pixels = chart.render().unwrap();
        assert!(has(&pixels, red), "the one-point series has no pixel");
        assert!(has(&pixels, blue));
        // Text is drawn: some dark pixels beside the axes' black.
        assert!(pixels
            .chunks_exact(3)
            .any(|p| p[0] < 100 && p == [p[0]; 3] && p[0] > 0));
    }

    #[test]
    fn the_legend_goes_where_the_lines_are_not() {
        let series = |points| Series {
            label: "a",
            color: [0, 0, 0],
            points,
        };
        // High along the top, and falling at the left: the lower right is free.
        let chart = LineChart {
            title: "",
            x_label: "",
            y_label: "",
            series: vec![
                series(vec![(0.0, 10.0), (9.0, 10.0)]),
                series(vec![(0.0, 10.0), (2.0, 0.0)]),
            ],
        };
        assert!(matches!(
            chart.legend_corner((0.0, 9.0), (0.0, 10.0)),
            SeriesLabelPosition::LowerRight
        ));
        // Nothing anywhere: the upper right.
        let empty = LineChart {
            series: vec![],
            ..chart
        };
        assert!(matches!(
            empty.legend_corner((0.0, 1.0), (0.0, 1.0)),
            SeriesLabelPosition::UpperRight
        ));
    }

    #[test]
    fn whole_axes_label_only_whole_numbers() {
        assert_eq!(tick_label(3.0, true), "3");
        assert_eq!(tick_label(2.5, true), "");
        assert_eq!(tick_label(0.125, false), "0.125");
        assert_eq!(tick_label(25_000.0, false), "25k");
        assert_eq!(tick_label(-0.0001, false), "0");
    }

    #[test]
    fn a_dense_series_is_its_envelope_one_stroke_a_column() {
        let zigzag: Vec<(f64, f64)> = (0..2_000)
            .map(|i| (f64::from(i), if i % 2 == 0 { 1.0 } else { -1.0 }))
            .collect();
        let strokes = envelope(&zigzag, (0.0, 1_999.0), 100);
        assert_eq!(strokes.len(), 100);
        assert!(strokes.iter().all(|&(_, low, high)| low == -1.0 && high == 1.0));
        // Drawn, it stays inside the plot: no pixel of its colour below the x axis' labels.
        let red = [214, 39, 40];
        let chart = LineChart {
            title: "steering",
            x_label: "distance",
            y_label: "steer",
            series: vec![Series {
                label: "DRL",
                color: red,
                points: zigzag,
            }],
        };
        let pixels = chart.render().unwrap();
        let row = |y: u32| &pixels[(y * WIDTH * 3) as usize..((y + 1) * WIDTH * 3) as usize];
        assert!(
            (HEIGHT - 40..HEIGHT).all(|y| !has(row(y), red)),
            "strokes past the plot"
        );
    }

    #[test]
    fn gaps_split_a_series() {
        let points = [
            (0.0, 1.0),
            (1.0, f64::NAN),
            (2.0, 3.0),
            (3.0, 2.0),
            (4.0, f64::INFINITY),
        ];
        assert_eq!(
            finite_segments(&points),
            vec![vec![(0.0, 1.0)], vec![(2.0, 3.0), (3.0, 2.0)]]
        );
    }
}
