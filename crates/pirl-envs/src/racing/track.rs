//! Tracks from TORCS's track files: the centre line built segment by segment as TORCS builds
//! it, and the queries a car needs (where am I along the track and across it, which way does
//! it run, how far is its edge along a ray).
//!
//! A segment is a straight (`str`, length `lg`) or a curve (`lft`/`rgt`, `radius`, `arc`, and
//! an optional `end radius`: TORCS builds such a curve as arcs of equal length whose radius
//! steps from the start radius to the end radius, and so does this, piece for piece). The first segment starts at the origin heading along
//! +x; the start line is at its beginning. The main track is `width` wide; beyond each edge a
//! border (kerb: `Left Border` / `Right Border`) and a side (verge, grass, sand: `Left Side` /
//! `Right Side`) extend it to the barriers, each per segment or inherited, the side widening or
//! narrowing along a segment from its `start width` to its `end width` as TORCS lays it out.
//! Heights and banking are TORCS's ([`super::profile`]).

use super::params::{self, ParamsError, Section};
use super::profile::{profile_steps, Elevation, Profile};
use std::f64::consts::{PI, TAU};
use std::path::Path;
use thiserror::Error;

/// Why a track could not be built.
#[derive(Debug, Error)]
pub enum TrackError {
    /// The file could not be read as a parameter file.
    #[error(transparent)]
    Params(#[from] ParamsError),
    /// The file is a parameter file but not a track TORCS could build.
    #[error("{path}: {message}")]
    Invalid {
        /// The file.
        path: String,
        /// What is wrong, and where.
        message: String,
    },
}

/// A piece of the centre line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SegmentShape {
    /// A straight.
    Straight,
    /// A circular arc around `center` of `radius`, turning left or right.
    Arc {
        /// The centre of the circle.
        center: [f64; 2],
        /// The centre line's radius.
        radius: f64,
        /// Whether it turns left (counter-clockwise).
        left: bool,
    },
}

/// One segment of the centre line.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// The name of the TORCS segment it belongs to.
    pub name: String,
    /// Its shape.
    pub shape: SegmentShape,
    /// Distance from the start line to its beginning, along the centre line.
    pub start: f64,
    /// Its length along the centre line.
    pub length: f64,
    /// Where it begins.
    pub origin: [f64; 2],
    /// The direction it begins in (radians, counter-clockwise from +x).
    pub heading: f64,
    /// Width of the verge beyond the main track, from its edge to the barrier (TORCS's border
    /// and side together), on the left and on the right, each at the segment's start and at
    /// its end: in between it changes linearly, as TORCS's sides do.
    pub sides: [[f64; 2]; 2],
    /// Width of the border on the left and on the right: the verge's first band, next to the
    /// main track (a kerb, a strip of gravel), of one width along the segment.
    pub borders: [f64; 2],
    /// The main track's surface.
    pub surface: Surface,
    /// The surfaces of the left and the right border.
    pub border_surfaces: [Surface; 2],
    /// For a left and a right border that is a kerb (TORCS's `curb` style), how high it rises
    /// at its outer edge (its `height`): TORCS ramps a kerb up from the road's edge, and its
    /// ripple with it. `None` for a flat border.
    pub kerbs: [Option<f64>; 2],
    /// The surfaces of the left and the right side, the verge beyond the border.
    pub side_surfaces: [Surface; 2],
    /// The barriers beyond the left and the right side.
    pub barriers: [Barrier; 2],
    /// The road's heights along it: its slope and banking.
    pub profile: Profile,
    /// A circle holding the whole segment with its sides, to skip it quickly.
    bound: ([f64; 2], f64),
    /// For an arc, its angular extent seen from its centre: the unit direction to its middle,
    /// and the cosine of the angle from there to either end, the closure slack included. A
    /// point on a circle about the centre lies within the arc if its direction is that close to
    /// the middle's; the range finders test every hit so, where an angle by `atan2` for each
    /// cost most of a step.
    extent: ([f64; 2], f64),
}

impl Segment {
    /// The verge's width (m) on `side` (0 left, 1 right), `along` metres into the segment.
    pub fn side_width(&self, side: usize, along: f64) -> f64 {
        let [start, end] = self.sides[side];
        let through = if self.length > 0.0 {
            (along / self.length).clamp(0.0, 1.0)
        } else {
            0.0
        };
        start + (end - start) * through
    }
}

/// Where a point is relative to the track.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Location {
    /// The segment it is beside.
    pub segment: usize,
    /// Distance from the start line along the centre line, in `[0, length)`.
    pub from_start: f64,
    /// Signed distance from the centre line, positive to the left.
    pub to_middle: f64,
    /// The track's direction there (radians).
    pub heading: f64,
}

/// A track.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// Its name (`Header/name`).
    pub name: String,
    /// The main track's width.
    pub width: f64,
    /// The centre line.
    pub segments: Vec<Segment>,
    /// The length of the centre line.
    pub length: f64,
    /// Whether the left and the right verge carry on the road's banking (TORCS's `banking
    /// type` of a side, `tangent`) rather than lying level from the road's edge (`level`, its
    /// default).
    pub verges_banked: [bool; 2],
}

/// How far beyond its ends a segment still answers for a point (m): more than the largest gap
/// where a TORCS track's loop closes (0.08 m over Debian's tracks).
const CLOSURE_SLACK: f64 = 0.1;

/// What a barrier does to a car that hits it, from its surface (TORCS's `kFriction` and
/// `kRebound`): of the speed into it, the share `friction` is taken at each contact, and
/// `rebound` of it thrown back; the speed along it is kept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Barrier {
    /// See the type.
    pub friction: f64,
    /// See the type.
    pub rebound: f64,
}

/// TORCS's ripple on a surface's height (`RtTrackHeightL`): its `roughness` halved, times the
/// sines of the distances across (from the surface's right edge) and along (from the start of
/// the segment's span: TORCS builds each span of a segment's profile as a segment of its own)
/// in its `roughness wavelength`. It is what a car's suspension feels of a rough surface.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ripple {
    /// The ripple's height at its crests (m).
    pub amplitude: f64,
    /// Radians of the sines per metre: 2π over the wavelength.
    pub wave_number: f64,
}

impl Ripple {
    /// The ripple's height `across` metres from the surface's right edge and `along` metres
    /// from the start of the span.
    pub fn height(&self, across: f64, along: f64) -> f64 {
        if self.amplitude == 0.0 {
            return 0.0;
        }
        self.amplitude * (self.wave_number * across).sin() * (self.wave_number * along).sin()
    }

    /// The ripple on a kerb, `outward` of the way from the road's edge to the kerb's outer
    /// edge and `along` metres from the start of the span: TORCS's wave along the kerb alone,
    /// growing from nothing at the road's edge.
    pub fn along_kerb(&self, outward: f64, along: f64) -> f64 {
        self.amplitude * (self.wave_number * along).sin() * outward
    }
}

/// What a surface is, for a car on it (TORCS's `tTrackSurface`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// The factor on the tyres' grip.
    pub friction: f64,
    /// Rolling resistance, a fraction of the load on a wheel.
    pub rolling: f64,
    /// The ripple on the road's height.
    pub ripple: Ripple,
}

/// The surface at a point, and the road's height there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceAt {
    /// The surface.
    pub surface: Surface,
    /// Its ripple's height at the point (m).
    pub ripple: f64,
    /// The road's height at the point (m, in the track's frame), as TORCS's `RtTrackHeightL`
    /// gives it: the profile's, a kerb's rise and the ripple included.
    pub height: f64,
}

/// A barrier whose surface the track does not describe: TORCS's defaults.
const DEFAULT_BARRIER: Barrier = Barrier {
    friction: 0.8,
    rebound: 0.5,
};

/// The surface TORCS gives a side or a border whose surface the file does not name.
const DEFAULT_VERGE: &str = "grass";
/// Friction of a surface not found in the file's surface list: asphalt's.
const DEFAULT_FRICTION: f64 = 1.0;
/// Rolling resistance of a surface not found in the file's surface list: asphalt's.
const DEFAULT_ROLLING: f64 = 0.001;

impl Track {
    /// Reads the TORCS track file at `path`.
    pub fn load(path: &Path) -> Result<Self, TrackError> {
        let top = params::read(path)?;
        Self::from_params(&top, &path.display().to_string())
    }

    /// Builds a track from a parsed parameter file (`path` for messages).
    pub fn from_params(top: &Section, path: &str) -> Result<Self, TrackError> {
        let invalid = |message: String| TrackError::Invalid {
            path: path.to_string(),
            message,
        };
        let main = top
            .section("Main Track")
            .ok_or_else(|| invalid("no `Main Track` section".into()))?;
        let width = main.number("width").filter(|w| *w > 0.0).ok_or_else(|| {
            invalid(format!(
                "line {}: `Main Track` has no positive `width`",
                main.line
            ))
        })?;
        let list = main
            .section("Track Segments")
            .or_else(|| main.section("segments"))
            .ok_or_else(|| {
                invalid(format!(
                    "line {}: no `Track Segments` (or `segments`) section",
                    main.line
                ))
            })?;
        if list.sections.is_empty() {
            return Err(invalid(format!("line {}: the track has no segments", list.line)));
        }
        let surfaces = Surfaces::of(top);
        // TORCS's `addSides`: a side starts at its `start width`, else as wide as the last one
        // ended, and ends at its `end width`, else its `width`, else as wide as it starts; a
        // border keeps the last one's width unless it gives its own.
        let side_widths = |section: Option<&Section>, last_end: f64| {
            let number = |name: &str| section.and_then(|s| s.number(name));
            let start = number("start width").unwrap_or(last_end);
            let width = number("width").unwrap_or(start);
            [start, number("end width").unwrap_or(width)]
        };
        let border_width = |section: Option<&Section>, inherited: f64| {
            section.and_then(|s| s.number("width")).unwrap_or(inherited)
        };
        let side_surface = |section: Option<&Section>, inherited: Surface| {
            section
                .and_then(|s| s.string("surface"))
                .map_or(inherited, |name| surfaces.of_surface(name))
        };
        let side_sections = ["Left Side", "Right Side"];
        let border_sections = ["Left Border", "Right Border"];
        let mut side_ends =
            side_sections.map(|name| main.section(name).and_then(|s| s.number("width")).unwrap_or(0.0));
        let mut borders = border_sections.map(|name| border_width(main.section(name), 0.0));
        let verge = surfaces.of_surface(DEFAULT_VERGE);
        let barrier = |section: Option<&Section>, inherited: Barrier| {
            section
                .and_then(|s| s.string("surface"))
                .map_or(inherited, |name| surfaces.barrier(name))
        };
        let mut barriers = [
            barrier(main.section("Left Barrier"), DEFAULT_BARRIER),
            barrier(main.section("Right Barrier"), DEFAULT_BARRIER),
        ];
        let asphalt = Surface {
            friction: DEFAULT_FRICTION,
            rolling: DEFAULT_ROLLING,
            ripple: Ripple::default(),
        };
        let mut surface = main.string("surface").map_or(asphalt, |n| surfaces.of_surface(n));
        let mut side_surfaces = side_sections.map(|name| side_surface(main.section(name), verge));
        let mut border_surfaces = border_sections.map(|name| side_surface(main.section(name), verge));
        // A border's style and height carry on from segment to segment until one gives its own,
        // from the main track's, as TORCS's `addSides` reads them.
        let kerb_of = |section: Option<&Section>, (curb, height): (bool, f64)| {
            let curb = section
                .and_then(|s| s.string("style"))
                .map_or(curb, |style| style == "curb");
            (curb, section.and_then(|s| s.number("height")).unwrap_or(height))
        };
        let mut kerb_styles = border_sections.map(|name| kerb_of(main.section(name), (false, 0.0)));
        let verges_banked = side_sections.map(|name| {
            main.section(name)
                .and_then(|s| s.string("banking type"))
                .is_some_and(|t| t != "level")
        });
        let global_step = main.number("profil steps length").unwrap_or(0.0);
        let mut elevation = Elevation::default();
        let mut segments = Vec::new();
        let (mut origin, mut heading, mut start) = ([0.0, 0.0], 0.0f64, 0.0);
        for section in &list.sections {
            let at = |message: &str| {
                invalid(format!(
                    "line {}: segment `{}` {message}",
                    section.line, section.name
                ))
            };
            let side_spans: [[f64; 2]; 2] = std::array::from_fn(|k| {
                borders[k] = border_width(section.section(border_sections[k]), borders[k]);
                let [start, end] = side_widths(section.section(side_sections[k]), side_ends[k]);
                side_ends[k] = end;
                [start + borders[k], end + borders[k]]
            });
            surface = section
                .string("surface")
                .map_or(surface, |n| surfaces.of_surface(n));
            for k in 0..2 {
                side_surfaces[k] = side_surface(section.section(side_sections[k]), side_surfaces[k]);
                border_surfaces[k] = side_surface(section.section(border_sections[k]), border_surfaces[k]);
                kerb_styles[k] = kerb_of(section.section(border_sections[k]), kerb_styles[k]);
            }
            barriers = [
                barrier(section.section("Left Barrier"), barriers[0]),
                barrier(section.section("Right Barrier"), barriers[1]),
            ];
            let kerbs = kerb_styles.map(|(curb, height)| curb.then_some(height));
            let kind = section.string("type").ok_or_else(|| at("has no `type`"))?;
            // The pieces of this TORCS segment: shape, length, end heading, end point.
            let mut pieces: Vec<(SegmentShape, f64, f64, [f64; 2])> = Vec::new();
            // Its length as TORCS reads it, by which its heights are laid out.
            let nominal = match kind {
                "str" => {
                    let length = section
                        .number("lg")
                        .filter(|l| *l > 0.0)
                        .ok_or_else(|| at("is a straight without a positive `lg`"))?;
                    let end = [
                        origin[0] + length * heading.cos(),
                        origin[1] + length * heading.sin(),
                    ];
                    pieces.push((SegmentShape::Straight, length, heading, end));
                    length
                }
                "lft" | "rgt" => {
                    let left = kind == "lft";
                    let radius = section
                        .number("radius")
                        .filter(|r| *r > 0.0)
                        .ok_or_else(|| at("is a curve without a positive `radius`"))?;
                    let end_radius = section
                        .number("end radius")
                        .filter(|r| *r > 0.0)
                        .unwrap_or(radius);
                    let arc = section
                        .number("arc")
                        .filter(|a| *a > 0.0)
                        .ok_or_else(|| at("is a curve without a positive `arc`"))?;
                    // Pieces of one radius each, as TORCS makes them: their number is the
                    // segment's elevation-profile steps; they are of equal length, the
                    // radius moving in equal steps from the start radius to the end radius,
                    // the length chosen so that together they turn through `arc`.
                    let length = (radius + end_radius) / 2.0 * arc;
                    let steps = if end_radius == radius {
                        1
                    } else {
                        profile_steps(section, global_step, length).map_err(|e| at(&e))?
                    };
                    let (piece, change) = if steps > 1 {
                        let change = (end_radius - radius) / (steps - 1) as f64;
                        let turned: f64 = (0..steps)
                            .map(|k| length / steps as f64 / (radius + k as f64 * change))
                            .sum();
                        (length / steps as f64 * arc / turned, change)
                    } else {
                        (length, 0.0)
                    };
                    let sign = if left { 1.0 } else { -1.0 };
                    let (mut from, mut towards) = (origin, heading);
                    for k in 0..steps {
                        let r = radius + k as f64 * change;
                        let step_arc = piece / r;
                        let normal = [-towards.sin() * sign, towards.cos() * sign];
                        let center = [from[0] + r * normal[0], from[1] + r * normal[1]];
                        let end_heading = towards + sign * step_arc;
                        let end = [
                            center[0] + r * end_heading.sin() * sign,
                            center[1] - r * end_heading.cos() * sign,
                        ];
                        pieces.push((
                            SegmentShape::Arc {
                                center,
                                radius: r,
                                left,
                            },
                            piece,
                            end_heading,
                            end,
                        ));
                        (from, towards) = (end, end_heading);
                    }
                    length
                }
                other => return Err(at(&format!("has the unknown type `{other}` (str, lft or rgt)"))),
            };
            let profile = elevation
                .next(section, nominal, width, global_step)
                .map_err(|e| at(&e))?;
            let count = pieces.len();
            for (k, (shape, length, end_heading, end)) in pieces.into_iter().enumerate() {
                // The pieces are of equal length: each takes its share of the sides' change.
                let sides = side_spans.map(|[start, end]| {
                    let at = |j: usize| start + (end - start) * j as f64 / count as f64;
                    [at(k), at(k + 1)]
                });
                segments.push(Segment {
                    profile: profile.piece(k, count),
                    name: section.name.clone(),
                    shape,
                    start,
                    length,
                    origin,
                    heading,
                    sides,
                    borders,
                    surface,
                    border_surfaces,
                    kerbs,
                    side_surfaces,
                    barriers,
                    bound: ([0.0, 0.0], 0.0),
                    extent: ([0.0, 0.0], -1.0),
                });
                start += length;
                (origin, heading) = (end, end_heading);
            }
        }
        let mut track = Track {
            name: top
                .at("Header")
                .and_then(|h| h.string("name"))
                .unwrap_or(&top.name)
                .to_string(),
            width,
            segments,
            length: start,
            verges_banked,
        };
        for i in 0..track.segments.len() {
            track.segments[i].bound = track.bounding_circle(i);
            track.segments[i].extent = angular_extent(&track.segments[i]);
        }
        Ok(track)
    }

    fn bounding_circle(&self, i: usize) -> ([f64; 2], f64) {
        let segment = &self.segments[i];
        let reach = self.width / 2.0 + segment.sides.iter().flatten().fold(0.0f64, |a, &b| a.max(b));
        let middle = self.point(i, segment.length / 2.0, 0.0);
        let half = segment.length / 2.0;
        (
            [middle[0], middle[1]],
            (half * half + reach * reach).sqrt() + reach,
        )
    }

    /// The normal (unit, world frame, pointing into the track) of the barrier on `side` (0
    /// left, 1 right) beside the point `along` metres into segment `i`, as TORCS takes it for
    /// collisions: square to the chord of the verge's outer edge from the start to the end of
    /// the span of the segment's profile there (TORCS builds each span as a segment of its
    /// own, and gives each barrier one normal), so that round a bend it turns span by span.
    pub fn barrier_normal(&self, i: usize, side: usize, along: f64) -> [f64; 2] {
        let segment = &self.segments[i];
        let sign = if side == 0 { 1.0 } else { -1.0 };
        let [start, end] = segment.profile.span_bounds(along, segment.length);
        let [from, to] = [start, end]
            .map(|at| self.point(i, at, sign * (self.width / 2.0 + segment.side_width(side, at))));
        let chord = [to[0] - from[0], to[1] - from[1]];
        let length = chord[0].hypot(chord[1]).max(1e-12);
        // The chord turned a quarter to the right for the left barrier, to the left for the
        // right one: towards the track either way.
        [sign * chord[1] / length, -sign * chord[0] / length]
    }

    /// The point `along` metres into segment `i`, `across` metres left of the centre line.
    pub fn point(&self, i: usize, along: f64, across: f64) -> [f64; 2] {
        let segment = &self.segments[i];
        match segment.shape {
            SegmentShape::Straight => {
                let (s, c) = segment.heading.sin_cos();
                [
                    segment.origin[0] + along * c - across * s,
                    segment.origin[1] + along * s + across * c,
                ]
            }
            SegmentShape::Arc { center, radius, left } => {
                let sign = if left { 1.0 } else { -1.0 };
                let heading = segment.heading + sign * along / radius;
                let r = radius - sign * across;
                [
                    center[0] + r * heading.sin() * sign,
                    center[1] - r * heading.cos() * sign,
                ]
            }
        }
    }

    /// How far into its segment `location` is, along the centre line: slightly negative for a
    /// point in the gap just before the segment's start (where the loop closes), which belongs
    /// to it too.
    pub fn along_segment(&self, location: &Location) -> f64 {
        let segment = &self.segments[location.segment];
        let along = (location.from_start - segment.start).rem_euclid(self.length);
        // Wrapped round the track, a point just before the start reads as one far beyond the
        // segment's end, whose widths and slope are the far end's.
        if along > segment.length + CLOSURE_SLACK {
            along - self.length
        } else {
            along
        }
    }

    /// The road's slope (rise per metre) at `location`, in the track's direction: its
    /// segment's profile at the point's offset, over the distance the point travels there
    /// (on a curve, longer outside the centre line and shorter inside).
    pub fn slope_at(&self, location: &Location) -> f64 {
        let segment = &self.segments[location.segment];
        let along = self.along_segment(location);
        let rise = segment
            .profile
            .slope(along, segment.length, location.to_middle, self.width);
        match segment.shape {
            SegmentShape::Straight => rise,
            SegmentShape::Arc { radius, left, .. } => {
                let sign = if left { 1.0 } else { -1.0 };
                rise * radius / (radius - sign * location.to_middle).max(1.0)
            }
        }
    }

    /// The surface at a point of `segment`, `along` metres into it and `to_middle` metres left
    /// of the centre line, as TORCS finds the band of road a wheel is on (the main track, else
    /// the border beside it, else the side beyond: the outermost band there is, even past the
    /// barrier), with the height of its ripple there and the road's height (TORCS's
    /// `RtTrackHeightL`: the banked road, a kerb's ramp, a verge level from the road's edge or
    /// banked on with it).
    pub fn surface_at(&self, segment: usize, along: f64, to_middle: f64) -> SurfaceAt {
        let piece = &self.segments[segment];
        let (surface, across) = self.band_at(piece, along, to_middle);
        let in_span = piece.profile.into_span(along, piece.length);
        let half = self.width / 2.0;
        let edge = to_middle.clamp(-half, half);
        let mut height = piece.profile.height_at(along, piece.length, edge, self.width);
        let beyond = to_middle.abs() - half;
        let ripple = if beyond > 0.0 {
            let side = usize::from(to_middle < 0.0);
            if self.verges_banked[side] {
                let bank = piece.profile.banking(along, piece.length, self.width);
                height += (to_middle - edge) * bank.tan();
            }
            let border = piece.borders[side];
            match piece.kerbs[side] {
                // TORCS's kerb: a ramp up to its height at the outer edge, its ripple a wave
                // along that grows with the ramp.
                Some(kerb) if beyond <= border => {
                    height += beyond * kerb.atan2(border);
                    surface.ripple.along_kerb(beyond / border, in_span)
                }
                _ => surface.ripple.height(across, in_span),
            }
        } else {
            surface.ripple.height(across, in_span)
        };
        SurfaceAt {
            surface,
            ripple,
            height: height + ripple,
        }
    }

    /// The surface of the band of road at a point, and how far the point is across the band
    /// from its right edge, where TORCS measures its ripple from (each band is a segment of its
    /// own in TORCS).
    fn band_at(&self, segment: &Segment, along: f64, to_middle: f64) -> (Surface, f64) {
        let half = self.width / 2.0;
        let beyond = to_middle.abs() - half;
        let main = (segment.surface, half + to_middle);
        if beyond <= 0.0 {
            return main;
        }
        let side = usize::from(to_middle < 0.0);
        let border = segment.borders[side];
        let has_side = segment.sides[side].iter().any(|w| *w > border);
        // On the left a band's right edge is the one nearer the track, on the right the one
        // nearer the barrier.
        if border > 0.0 && (beyond <= border || !has_side) {
            let across = if side == 0 { beyond } else { border - beyond };
            (segment.border_surfaces[side], across)
        } else if has_side {
            let across = if side == 0 {
                beyond - border
            } else {
                segment.side_width(side, along) - beyond
            };
            (segment.side_surfaces[side], across)
        } else {
            main
        }
    }

    /// The road's ripple (`Ripple`) at a point of `segment`, `along` metres into it and
    /// `to_middle` metres left of the centre line, on whichever surface is there
    /// (`surface_at`).
    pub fn ripple_at(&self, segment: usize, along: f64, to_middle: f64) -> f64 {
        self.surface_at(segment, along, to_middle).ripple
    }

    /// The segment holding the point `from_start` metres along the track (wrapped into a lap),
    /// and how far into it that point is.
    pub fn segment_at(&self, from_start: f64) -> (usize, f64) {
        let d = from_start.rem_euclid(self.length);
        let i = self.segments.partition_point(|s| s.start <= d).saturating_sub(1);
        (i, (d - self.segments[i].start).min(self.segments[i].length))
    }

    /// The track's direction `along` metres into segment `i`.
    pub fn heading_at(&self, i: usize, along: f64) -> f64 {
        let segment = &self.segments[i];
        match segment.shape {
            SegmentShape::Straight => segment.heading,
            SegmentShape::Arc { radius, left, .. } => {
                segment.heading + if left { 1.0 } else { -1.0 } * along / radius
            }
        }
    }

    /// Where `p` is, searching from segment `hint` (the last answer, for speed) outwards.
    pub fn locate(&self, p: [f64; 2], hint: usize) -> Location {
        let n = self.segments.len();
        let mut best: Option<(f64, Location)> = None;
        // Near the hint first: a car moves less than a segment per step.
        for offset in [0, 1, n.saturating_sub(1), 2, n.saturating_sub(2)] {
            let i = (hint + offset) % n;
            if let Some(found) = self.project(i, p) {
                let score = found.1;
                if best.as_ref().is_none_or(|(b, _)| score < *b) {
                    best = Some((score, found.0));
                }
                if score <= self.width / 2.0 {
                    return found.0;
                }
            }
        }
        for i in 0..n {
            if let Some(found) = self.project(i, p) {
                if best.as_ref().is_none_or(|(b, _)| found.1 < *b) {
                    best = Some((found.1, found.0));
                }
            }
        }
        best.map(|(_, l)| l).unwrap_or_else(|| self.nearest_end(p))
    }

    /// Where `p` is, among segment `hint` and the two either side of it only: for a point
    /// known to lie within a few metres of a location in `hint` (a corner of the car's body),
    /// where `locate` would search the whole track for a point beyond the main track.
    pub fn locate_near(&self, p: [f64; 2], hint: usize) -> Option<Location> {
        let n = self.segments.len();
        [0, 1, n.saturating_sub(1), 2, n.saturating_sub(2)]
            .into_iter()
            .filter_map(|offset| self.project((hint + offset) % n, p))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(location, _)| location)
    }

    /// Where `p` is, for a point within a segment or two of segment `hint` (a wheel of a car
    /// located in `hint`): in the first of `hint`, the segment after it, the one before, and
    /// the next ones out, whose length it falls within, as TORCS finds the segment under a
    /// wheel by walking from the car's. `None` if it falls within none of them.
    pub fn locate_beside(&self, p: [f64; 2], hint: usize) -> Option<Location> {
        let n = self.segments.len();
        [0, 1, n.saturating_sub(1), 2, n.saturating_sub(2)]
            .into_iter()
            .find_map(|offset| self.project((hint + offset) % n, p))
            .map(|(location, _)| location)
    }

    /// `p` projected on segment `i` if it falls within its length: the location and its
    /// distance from the centre line.
    fn project(&self, i: usize, p: [f64; 2]) -> Option<(Location, f64)> {
        let segment = &self.segments[i];
        let (along, to_middle) = match segment.shape {
            SegmentShape::Straight => {
                let (s, c) = segment.heading.sin_cos();
                let d = [p[0] - segment.origin[0], p[1] - segment.origin[1]];
                (d[0] * c + d[1] * s, -d[0] * s + d[1] * c)
            }
            SegmentShape::Arc { center, radius, left } => {
                let sign = if left { 1.0 } else { -1.0 };
                let d = [p[0] - center[0], p[1] - center[1]];
                let distance = (d[0] * d[0] + d[1] * d[1]).sqrt();
                // The angle of the radius to p, from the radius to the segment's origin.
                let start = [segment.origin[0] - center[0], segment.origin[1] - center[1]];
                let turned = (start[0] * d[1] - start[1] * d[0]).atan2(start[0] * d[0] + start[1] * d[1]);
                let mut angle = sign * turned;
                if angle < -PI / 2.0 {
                    angle += TAU;
                }
                (angle * radius, sign * (radius - distance))
            }
        };
        // The loop closes within centimetres, not exactly: a point in the gap between the last
        // segment's end and the first one's start must still belong to one of them.
        if along < -CLOSURE_SLACK || along > segment.length + CLOSURE_SLACK {
            return None;
        }
        let from_start = (segment.start + along).rem_euclid(self.length);
        Some((
            Location {
                segment: i,
                from_start,
                to_middle,
                heading: self.heading_at(i, along),
            },
            to_middle.abs(),
        ))
    }

    /// For a point beside no segment (outside a corner's joint): the nearest segment end.
    fn nearest_end(&self, p: [f64; 2]) -> Location {
        let (mut best, mut best_d) = (0, f64::INFINITY);
        for (i, segment) in self.segments.iter().enumerate() {
            let d = (p[0] - segment.origin[0]).hypot(p[1] - segment.origin[1]);
            if d < best_d {
                (best, best_d) = (i, d);
            }
        }
        let segment = &self.segments[best];
        let (s, c) = segment.heading.sin_cos();
        let d = [p[0] - segment.origin[0], p[1] - segment.origin[1]];
        Location {
            segment: best,
            from_start: segment.start,
            to_middle: -d[0] * s + d[1] * c,
            heading: segment.heading,
        }
    }

    /// For each direction of `angles` (radians, absolute), the distance from `p` to the main
    /// track's edge along it, at most `max`, into `out`.
    pub fn edge_distances(&self, p: [f64; 2], angles: &[f64], max: f64, out: &mut [f64]) {
        let half = self.width / 2.0;
        // The segments that could hold an edge within reach, nearest first.
        let mut near: Vec<(f64, usize)> = self
            .segments
            .iter()
            .enumerate()
            .filter_map(|(i, segment)| {
                let (c, r) = segment.bound;
                let gap = (c[0] - p[0]).hypot(c[1] - p[1]) - r;
                (gap <= max).then_some((gap.max(0.0), i))
            })
            .collect();
        near.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (angle, out) in angles.iter().zip(out.iter_mut()) {
            let (dy, dx) = angle.sin_cos();
            let mut best = max;
            for &(gap, i) in &near {
                if gap > best {
                    break;
                }
                for across in [half, -half] {
                    if let Some(t) = self.ray_hits_edge(i, p, [dx, dy], across) {
                        best = best.min(t);
                    }
                }
            }
            *out = best;
        }
    }

    /// Where the ray from `p` along unit `d` first crosses the edge `across` metres left of the
    /// centre line within segment `i`, as a distance along the ray.
    fn ray_hits_edge(&self, i: usize, p: [f64; 2], d: [f64; 2], across: f64) -> Option<f64> {
        let segment = &self.segments[i];
        match segment.shape {
            SegmentShape::Straight => {
                let (s, c) = segment.heading.sin_cos();
                let o = [segment.origin[0] - across * s, segment.origin[1] + across * c];
                let t_dir = [c, s];
                // p + t d = o + u t_dir
                let denominator = d[0] * t_dir[1] - d[1] * t_dir[0];
                if denominator.abs() < 1e-12 {
                    return None;
                }
                let w = [o[0] - p[0], o[1] - p[1]];
                let t = (w[0] * t_dir[1] - w[1] * t_dir[0]) / denominator;
                let u = (w[0] * d[1] - w[1] * d[0]) / denominator;
                (t > 0.0 && (0.0..=segment.length).contains(&u)).then_some(t)
            }
            SegmentShape::Arc { center, radius, left } => {
                let sign = if left { 1.0 } else { -1.0 };
                let r = radius - sign * across;
                let w = [p[0] - center[0], p[1] - center[1]];
                let b = w[0] * d[0] + w[1] * d[1];
                let c = w[0] * w[0] + w[1] * w[1] - r * r;
                let discriminant = b * b - c;
                if discriminant < 0.0 {
                    return None;
                }
                let root = discriminant.sqrt();
                let (middle, cos_half) = segment.extent;
                [-b - root, -b + root].into_iter().filter(|t| *t > 0.0).find(|t| {
                    // The hit's direction from the centre, times r.
                    let v = [w[0] + t * d[0], w[1] + t * d[1]];
                    v[0] * middle[0] + v[1] * middle[1] >= cos_half * r
                })
            }
        }
    }
}

/// An arc's angular extent from its centre (`Segment::extent`); nothing for a straight.
fn angular_extent(segment: &Segment) -> ([f64; 2], f64) {
    let SegmentShape::Arc { center, radius, left } = segment.shape else {
        return ([0.0, 0.0], -1.0);
    };
    let sign = if left { 1.0 } else { -1.0 };
    let sweep = segment.length / radius;
    let start = (segment.origin[1] - center[1]).atan2(segment.origin[0] - center[0]);
    let (s, c) = (start + sign * sweep / 2.0).sin_cos();
    let half = (sweep / 2.0 + CLOSURE_SLACK / radius).min(PI);
    ([c, s], half.cos())
}

/// The surfaces a track file defines (through `&default-surfaces;`), by name.
struct Surfaces<'a> {
    list: Option<&'a Section>,
}

impl<'a> Surfaces<'a> {
    fn of(top: &'a Section) -> Self {
        Self {
            list: top.section("Surfaces"),
        }
    }

    /// What a barrier of the surface called `name` does to a car.
    fn barrier(&self, name: &str) -> Barrier {
        let surface = self.list.and_then(|l| l.section(name));
        let number = |key: &str, default: f64| surface.and_then(|s| s.number(key)).unwrap_or(default);
        Barrier {
            friction: number("friction", DEFAULT_BARRIER.friction),
            rebound: number("rebound", DEFAULT_BARRIER.rebound),
        }
    }

    /// The friction, rolling resistance and ripple of the surface called `name`.
    fn of_surface(&self, name: &str) -> Surface {
        let surface = self.list.and_then(|l| l.section(name));
        let number = |key: &str, default: f64| surface.and_then(|s| s.number(key)).unwrap_or(default);
        Surface {
            friction: number("friction", DEFAULT_FRICTION),
            rolling: number("rolling resistance", DEFAULT_ROLLING),
            ripple: Ripple {
                amplitude: number("roughness", 0.0) / 2.0,
                wave_number: 2.0 * std::f64::consts::PI / number("roughness wavelength", 1.0),
            },
        }
    }
}
