//! A racing line: the path across the track's width that TORCS's faster robots drive, cutting
//! to the inside of each bend from the outside so that the car turns through it on a wider
//! radius and a shorter way than on the centre line.
//!
//! The line is the closed path of points `centre + offset × normal`, one every couple of metres
//! along the centre line, that minimises the sum of squared second differences with every offset
//! kept `margin` inside the edges. A second difference is the curvature times the squared
//! spacing, and the points of a bend's inside lie closer together than its outside's, so the sum
//! penalises both bending and length: the line is a compromise between the one of least
//! curvature and the shortest, as racing lines are. Coordinate descent on that quadratic
//! converges slowly for the long, smooth shapes that matter, so it is solved on a coarse
//! sampling first and refined.

use super::track::Track;

/// A closed racing line sampled along the track.
#[derive(Clone, Debug, PartialEq)]
pub struct RacingLine {
    /// Distance from the start line (along the centre line) of each point.
    from_start: Vec<f64>,
    /// Offset of each point from the centre line, positive to the left.
    offsets: Vec<f64>,
    /// Signed curvature of the line at each point (1/m, positive turning left).
    curvature: Vec<f64>,
    /// Length of the line from each point to the next.
    steps: Vec<f64>,
    /// The track's length.
    length: f64,
}

/// The finest spacing of the line's points, along the centre line (m).
const SPACING: f64 = 2.0;
/// Coordinate-descent sweeps at each refinement.
const SWEEPS: usize = 1500;
/// Refinements, each halving the spacing, down to `SPACING`.
const LEVELS: u32 = 5;

impl RacingLine {
    /// The line of least curvature on `track` keeping `margin` metres inside each edge.
    pub fn new(track: &Track, margin: f64) -> Self {
        let half = (track.width / 2.0 - margin).max(0.0);
        let mut sampling = Sampling::new(track, SPACING * f64::from(1 << LEVELS));
        let mut offsets = vec![0.0; sampling.len()];
        sampling.least_curvature(&mut offsets, half);
        for level in (0..LEVELS).rev() {
            let finer = Sampling::new(track, SPACING * f64::from(1 << level));
            offsets = finer
                .from_start
                .iter()
                .map(|&s| interpolate(&sampling.from_start, &offsets, s, track.length))
                .collect();
            finer.least_curvature(&mut offsets, half);
            sampling = finer;
        }
        let points = sampling.points(&offsets);
        let n = points.len();
        let curvature = (0..n)
            .map(|i| menger(points[(i + n - 1) % n], points[i], points[(i + 1) % n]))
            .collect();
        let steps = (0..n).map(|i| distance(points[i], points[(i + 1) % n])).collect();
        Self {
            from_start: sampling.from_start,
            offsets,
            curvature,
            steps,
            length: track.length,
        }
    }

    /// The line's offset from the centre line `from_start` metres along the track.
    pub fn offset_at(&self, from_start: f64) -> f64 {
        interpolate(&self.from_start, &self.offsets, from_start, self.length)
    }

    /// The index of the last point at or before `from_start`.
    pub fn index_at(&self, from_start: f64) -> usize {
        let d = from_start.rem_euclid(self.length);
        self.from_start.partition_point(|&s| s <= d).saturating_sub(1)
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.offsets.len()
    }

    /// Whether the line has no points (never, for a loaded track).
    pub fn is_empty(&self) -> bool {
        self.offsets.is_empty()
    }

    /// Distance from the start line, along the centre line, of point `i`.
    pub fn from_start(&self, i: usize) -> f64 {
        self.from_start[i % self.len()]
    }

    /// The signed curvature at point `i` (1/m, positive turning left).
    pub fn curvature(&self, i: usize) -> f64 {
        self.curvature[i % self.len()]
    }

    /// The length of the line from point `i` to the next.
    pub fn step(&self, i: usize) -> f64 {
        self.steps[i % self.len()]
    }
}

/// The centre line sampled evenly, with the normal at each sample.
struct Sampling {
    from_start: Vec<f64>,
    centres: Vec<[f64; 2]>,
    normals: Vec<[f64; 2]>,
}

impl Sampling {
    fn new(track: &Track, spacing: f64) -> Self {
        let n = ((track.length / spacing).ceil() as usize).max(8);
        let from_start: Vec<f64> = (0..n).map(|i| i as f64 * track.length / n as f64).collect();
        let (centres, normals) = from_start
            .iter()
            .map(|&s| {
                let (i, along) = track.segment_at(s);
                let heading = track.heading_at(i, along);
                (track.point(i, along, 0.0), [-heading.sin(), heading.cos()])
            })
            .unzip();
        Self {
            from_start,
            centres,
            normals,
        }
    }

    fn len(&self) -> usize {
        self.centres.len()
    }

    fn points(&self, offsets: &[f64]) -> Vec<[f64; 2]> {
        self.centres
            .iter()
            .zip(&self.normals)
            .zip(offsets)
            .map(|((c, n), o)| [c[0] + o * n[0], c[1] + o * n[1]])
            .collect()
    }

    /// Minimises Σ |p(i-1) - 2 p(i) + p(i+1)|² over the offsets, each within `±half`.
    fn least_curvature(&self, offsets: &mut [f64], half: f64) {
        let n = self.len();
        let mut points = self.points(offsets);
        let second = |p: &[[f64; 2]], i: usize| {
            let (a, b, c) = (p[(i + n - 1) % n], p[i % n], p[(i + 1) % n]);
            [a[0] - 2.0 * b[0] + c[0], a[1] - 2.0 * b[1] + c[1]]
        };
        for _ in 0..SWEEPS {
            for i in 0..n {
                // The objective is quadratic in offset i, with curvature 6 |normal|² = 6, and
                // its gradient there is 2 normal · (d(i-1) - 2 d(i) + d(i+1)).
                let (before, here, after) = (
                    second(&points, i + n - 1),
                    second(&points, i),
                    second(&points, i + 1),
                );
                let normal = self.normals[i];
                let gradient = normal[0] * (before[0] - 2.0 * here[0] + after[0])
                    + normal[1] * (before[1] - 2.0 * here[1] + after[1]);
                offsets[i] = (offsets[i] - gradient / 6.0).clamp(-half, half);
                let (c, o) = (self.centres[i], offsets[i]);
                points[i] = [c[0] + o * normal[0], c[1] + o * normal[1]];
            }
        }
    }
}

/// Linear interpolation of a closed profile `values` sampled at increasing `at` over `length`.
fn interpolate(at: &[f64], values: &[f64], s: f64, length: f64) -> f64 {
    let n = at.len();
    if n == 0 {
        return 0.0;
    }
    let s = s.rem_euclid(length);
    let i = at.partition_point(|&a| a <= s).saturating_sub(1);
    let (next_at, next) = if i + 1 < n {
        (at[i + 1], values[i + 1])
    } else {
        (length + at[0], values[0])
    };
    let t = ((s - at[i]) / (next_at - at[i])).clamp(0.0, 1.0);
    values[i] + t * (next - values[i])
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// The signed curvature of the circle through `a`, `b` and `c`.
fn menger(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    let sides = distance(a, b) * distance(b, c) * distance(a, c);
    if sides > 0.0 {
        2.0 * cross / sides
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_wraps_around_the_start_line() {
        let at = [0.0, 10.0, 20.0];
        let values = [0.0, 1.0, 2.0];
        assert_eq!(interpolate(&at, &values, 5.0, 30.0), 0.5);
        assert_eq!(interpolate(&at, &values, 25.0, 30.0), 1.0);
        assert_eq!(interpolate(&at, &values, -5.0, 30.0), 1.0);
    }

    #[test]
    fn menger_curvature_of_a_circle() {
        let r = 50.0_f64;
        let p = |t: f64| [r * t.cos(), r * t.sin()];
        assert!((menger(p(0.0), p(0.1), p(0.2)) - 1.0 / r).abs() < 1e-12);
        assert!((menger(p(0.2), p(0.1), p(0.0)) + 1.0 / r).abs() < 1e-12);
    }
}
