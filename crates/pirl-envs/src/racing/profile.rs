//! The road's heights along the track, as TORCS builds them (`track4.cpp`'s `CreateSegRing`).
//!
//! Each segment of a track file gives the heights of its ends (`z start`/`z end`, per edge or
//! both, or a `grade` that holds on once set) and its banking (`banking start`/`banking end`);
//! between its ends TORCS lays each edge on a cubic (Hermite) spline whose tangents the file
//! may give (`profil start tangent`, `profil end tangent`, per edge or both) and otherwise
//! carries on from the segment before, and cuts the segment into `profil steps` equal spans
//! (one per `profil steps length`, plus one), each a flat quadrilateral between the spline's
//! points. A `linear` profile is one span. So a track's slope changes smoothly from segment to
//! segment: Aalborg's grid stands on a 1.4% rise where the straight segment it is in climbs
//! 6.9% on average.

use super::params::Section;

/// The road's heights along one segment: each edge's height at knots evenly spaced from the
/// segment's beginning to its end, the road flat between two knots.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// The left and the right edge's heights at each knot, the first at the segment's
    /// beginning and the last at its end; at least two.
    knots: Vec<[f64; 2]>,
}

impl Profile {
    /// The left and the right edge's heights at each knot, the first at the segment's
    /// beginning and the last at its end; at least two.
    pub fn knots(&self) -> &[[f64; 2]] {
        &self.knots
    }

    /// The span `along` metres into a segment `length` long: its first knot's index, how far
    /// through it `along` is (0 to 1), and its length.
    fn span(&self, along: f64, length: f64) -> (usize, f64, f64) {
        let spans = self.knots.len() - 1;
        let step = length / spans as f64;
        let position = (along / step).clamp(0.0, spans as f64);
        let k = (position as usize).min(spans - 1);
        (k, position - k as f64, step)
    }

    /// Where the span holding the point `along` metres into a segment `length` long starts and
    /// ends, in metres from the segment's start.
    pub fn span_bounds(&self, along: f64, length: f64) -> [f64; 2] {
        let (k, _, step) = self.span(along, length);
        [k as f64 * step, (k + 1) as f64 * step]
    }

    /// How far `along` metres into a segment `length` long is into its span: TORCS builds each
    /// span as a segment of its own, and measures what lies along it from the span's start.
    pub fn into_span(&self, along: f64, length: f64) -> f64 {
        let (k, _, step) = self.span(along, length);
        along - k as f64 * step
    }

    /// The centre line's height `along` metres into a segment `length` long.
    pub fn height(&self, along: f64, length: f64) -> f64 {
        let (k, u, _) = self.span(along, length);
        let centre = |[left, right]: [f64; 2]| (left + right) / 2.0;
        centre(self.knots[k]) * (1.0 - u) + centre(self.knots[k + 1]) * u
    }

    /// The road's height `along` metres into a segment `length` long and `to_middle` metres
    /// left of the centre of a road `width` wide, as TORCS's `RtTrackHeightL` finds it on its
    /// span: the right edge's height, straight along the span, and from there the banking's
    /// rise across, the banking's angle itself straight along the span.
    pub fn height_at(&self, along: f64, length: f64, to_middle: f64, width: f64) -> f64 {
        let (k, u, _) = self.span(along, length);
        let ([l0, r0], [l1, r1]) = (self.knots[k], self.knots[k + 1]);
        let right = r0 * (1.0 - u) + r1 * u;
        // A span banked alike at both ends (most are) rises across as its ends do, without
        // the trigonometry of a banking that changes along it.
        let rise = if l0 - r0 == l1 - r1 {
            (l0 - r0) / width
        } else {
            self.banking(along, length, width).tan()
        };
        right + (width / 2.0 + to_middle) * rise
    }

    /// The road's slope (rise per metre) `along` metres into a segment `length` long and
    /// `to_middle` metres left of the centre of a road `width` wide: where the banking
    /// changes, the road rises or falls more towards one edge than at the centre.
    pub fn slope(&self, along: f64, length: f64, to_middle: f64, width: f64) -> f64 {
        let (k, _, step) = self.span(along, length);
        let ([l0, r0], [l1, r1]) = (self.knots[k], self.knots[k + 1]);
        let leftwards = to_middle / width + 0.5;
        ((r1 - r0) + ((l1 - l0) - (r1 - r0)) * leftwards) / step
    }

    /// The banking (rad, positive when the left edge is higher) `along` metres into a segment
    /// `length` long, on a road `width` wide: its span's banking at each end, in proportion.
    pub fn banking(&self, along: f64, length: f64, width: f64) -> f64 {
        let (k, u, _) = self.span(along, length);
        let bank = |[left, right]: [f64; 2]| (left - right).atan2(width);
        bank(self.knots[k]) * (1.0 - u) + bank(self.knots[k + 1]) * u
    }

    /// The part of this profile over the `k`th of `pieces` equal parts of its segment, where
    /// the segment's spans are its pieces (a curve whose radius changes, which TORCS builds
    /// span by span) or all of it is one piece.
    pub(super) fn piece(&self, k: usize, pieces: usize) -> Profile {
        if pieces == 1 {
            return self.clone();
        }
        debug_assert_eq!(pieces + 1, self.knots.len());
        Profile {
            knots: self.knots[k..=k + 1].to_vec(),
        }
    }
}

/// What TORCS carries from segment to segment while it reads a track's heights: each edge's
/// height at the end of the last segment, the last grade given (which holds until another is),
/// and each edge's tangent at the last segment's end (where the next one's spline starts).
#[derive(Default)]
pub(super) struct Elevation {
    left: f64,
    right: f64,
    grade: Option<f64>,
    tangent: [f64; 2],
}

impl Elevation {
    /// The profile of `section`, `length` long on a road `width` wide, whose track gives
    /// `global_step` as its `profil steps length`; then carries its end on.
    pub(super) fn next(
        &mut self,
        section: &Section,
        length: f64,
        width: f64,
        global_step: f64,
    ) -> Result<Profile, String> {
        let edge = |name: &str, carried: f64| section.number(name).unwrap_or(carried);
        let (mut start_left, mut start_right) =
            (edge("z start left", self.left), edge("z start right", self.right));
        let (mut end_left, mut end_right) = (edge("z end left", self.left), edge("z end right", self.right));
        self.grade = section.number("grade").or(self.grade);
        let start = match section.number("z start") {
            Some(z) => {
                (start_left, start_right) = (z, z);
                z
            }
            None => (start_left + start_right) / 2.0,
        };
        let end = match (section.number("z end"), self.grade) {
            (Some(z), _) => {
                (end_left, end_right) = (z, z);
                z
            }
            (None, Some(grade)) => start + length * grade,
            (None, None) => (end_left + end_right) / 2.0,
        };
        // The banking, given or from the edges' heights, sets the edges about the centre.
        let banking_start = edge("banking start", (start_left - start_right).atan2(width));
        let banking_end = edge("banking end", (end_left - end_right).atan2(width));
        let (rise_start, rise_end) = (banking_start.tan() * width / 2.0, banking_end.tan() * width / 2.0);
        let from = [start + rise_start, start - rise_start];
        let to = [end + rise_end, end - rise_end];

        let steps = profile_steps(section, global_step, length)?;
        let (start_tangent, end_tangent) = if is_spline(section) {
            let both = |name: &str, sided: [&str; 2], carried: [f64; 2]| match section.number(name) {
                Some(t) => [t, t],
                None => [edge(sided[0], carried[0]), edge(sided[1], carried[1])],
            };
            (
                both(
                    "profil start tangent",
                    ["profil start tangent left", "profil start tangent right"],
                    self.tangent,
                ),
                both(
                    "profil end tangent",
                    ["profil end tangent left", "profil end tangent right"],
                    self.tangent,
                ),
            )
        } else {
            let slopes = [(to[0] - from[0]) / length, (to[1] - from[1]) / length];
            (slopes, slopes)
        };
        (self.left, self.right) = (to[0], to[1]);
        self.tangent = end_tangent;
        let knots = (0..=steps)
            .map(|k| {
                let t = k as f64 / steps as f64;
                std::array::from_fn(|side| {
                    hermite(
                        from[side],
                        to[side],
                        start_tangent[side] * length,
                        end_tangent[side] * length,
                        t,
                    )
                })
            })
            .collect();
        Ok(Profile { knots })
    }
}

/// Whether `section` lays its heights on TORCS's spline (its default) rather than a straight ramp.
fn is_spline(section: &Section) -> bool {
    section.string("profil").is_none_or(|p| p == "spline")
}

/// The most spans a segment may be cut into: a hundred times what the shipped tracks ask for
/// (91, on Alpine 2), few enough that a hostile file cannot exhaust the memory.
pub const MAX_SPANS: usize = 10_000;

/// How many spans TORCS divides a segment of `length` into: its `profil steps`, or one per
/// `profil steps length` (its own, or the track's `global`) plus one, for the default spline
/// profile; one for a linear profile. More than [`MAX_SPANS`] is refused, with what asked.
pub(super) fn profile_steps(section: &Section, global: f64, length: f64) -> Result<usize, String> {
    if !is_spline(section) {
        return Ok(1);
    }
    let asked = match section.number("profil steps") {
        Some(steps) if steps.max(1.0) as usize != 1 => steps,
        _ => match section.number("profil steps length").unwrap_or(global) {
            step if step > 0.0 => (length / step).floor() + 1.0,
            _ => 1.0,
        },
    };
    if asked > MAX_SPANS as f64 {
        return Err(format!(
            "asks for {asked} elevation-profile steps (`profil steps`, or its length over `profil steps length`), more than {MAX_SPANS}"
        ));
    }
    Ok(asked as usize)
}

/// The cubic from `p0` (with tangent `t0`) at `t` = 0 to `p1` (tangent `t1`) at 1, at `t`
/// (TORCS's `TrackSpline`).
fn hermite(p0: f64, p1: f64, t0: f64, t1: f64, t: f64) -> f64 {
    let (t2, t3) = (t * t, t * t * t);
    let h1 = 3.0 * t2 - 2.0 * t3;
    (1.0 - h1) * p0 + h1 * p1 + (t3 - 2.0 * t2 + t) * t0 + (t3 - t2) * t1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spline_meets_its_ends_with_their_tangents() {
        let (p0, p1, t0, t1) = (1.0, -2.6, 0.0, -4.8);
        assert_eq!(hermite(p0, p1, t0, t1, 0.0), p0);
        assert!((hermite(p0, p1, t0, t1, 1.0) - p1).abs() < 1e-15);
        let h = 1e-6;
        let d0 = (hermite(p0, p1, t0, t1, h) - p0) / h;
        let d1 = (p1 - hermite(p0, p1, t0, t1, 1.0 - h)) / h;
        assert!((d0 - t0).abs() < 1e-4 && (d1 - t1).abs() < 1e-4, "{d0} {d1}");
    }

    #[test]
    fn a_profile_is_flat_between_its_knots() {
        let profile = Profile {
            knots: vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]],
        };
        assert_eq!(profile.slope(1.0, 10.0, 0.0, 4.0), 0.1);
        assert_eq!(profile.slope(9.0, 10.0, 0.0, 4.0), 0.1);
        assert_eq!(profile.slope(1.0, 10.0, 2.0, 4.0), 0.2, "the left edge rises");
        assert_eq!(
            profile.slope(1.0, 10.0, -2.0, 4.0),
            0.0,
            "the right edge is level"
        );
        assert_eq!(profile.height(2.5, 10.0), 1.25);
        assert_eq!(profile.height(10.0, 10.0), 2.0);
        let banked = 1f64.atan2(4.0);
        assert!((profile.banking(5.0, 10.0, 4.0) - banked).abs() < 1e-15);
        assert!((profile.banking(7.5, 10.0, 4.0) - banked / 2.0).abs() < 1e-15);
        assert_eq!(profile.piece(1, 2).knots, vec![[2.0, 1.0], [2.0, 2.0]]);
    }
}
