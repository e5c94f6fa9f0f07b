//! TORCS's tracks as the simulator builds them: lengths equal TORCS's, geometry answers agree
//! with hand computation, and every track of an installed TORCS loads or is refused clearly.

use pirl_envs::racing::line::RacingLine;
use pirl_envs::racing::track::{Track, TrackError};
use pirl_envs::racing::{find_track, params};

fn shipped(name: &str) -> Track {
    find_track(name).expect("shipped").load().unwrap()
}

#[test]
fn track_lengths_are_torcss() {
    for (name, length) in [("g-track-1", 2057.6), ("aalborg", 2587.5), ("eroad", 3260.4)] {
        let track = shipped(name);
        assert!(
            (track.length - length).abs() < 0.05,
            "{name}: {} m, TORCS says {length} m",
            track.length
        );
    }
    for name in ["g-track-2", "alpine-2", "ruudskogen"] {
        let track = shipped(name);
        eprintln!("{name}: {:.1} m, {} pieces", track.length, track.segments.len());
    }
}

/// A track of one 100 m straight, a left half-circle of radius 50 m, a straight back and a
/// second half-circle: a stadium 10 m wide.
fn stadium() -> Track {
    let text = r#"<params name="stadium">
  <section name="Header"><attstr name="name" val="Stadium"/></section>
  <section name="Main Track">
    <attnum name="width" unit="m" val="10"/>
    <section name="Track Segments">
      <section name="s1"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="100"/></section>
      <section name="c1"><attstr name="type" val="lft"/><attnum name="radius" unit="m" val="50"/><attnum name="arc" unit="deg" val="180"/></section>
      <section name="s2"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="100"/></section>
      <section name="c2"><attstr name="type" val="lft"/><attnum name="radius" unit="m" val="50"/><attnum name="arc" unit="deg" val="180"/></section>
    </section>
  </section>
</params>"#;
    // One file per call: the tests run in parallel threads of one process.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("pirl-stadium-{}-{call}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("stadium.xml");
    std::fs::write(&file, text).unwrap();
    let track = Track::load(&file).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    track
}

#[test]
fn the_stadium_closes_and_has_the_length_of_its_parts() {
    let track = stadium();
    assert!((track.length - (200.0 + 100.0 * std::f64::consts::PI)).abs() < 1e-9);
    let last = track.segments.len() - 1;
    let end = track.point(last, track.segments[last].length, 0.0);
    assert!(
        end[0].abs() < 1e-9 && end[1].abs() < 1e-9,
        "the loop closes: {end:?}"
    );
}

#[test]
fn locations_on_the_stadium_are_hand_computable() {
    let track = stadium();
    // On the first straight, 30 m in, 5 m left: the left edge.
    let here = track.locate([30.0, 5.0], 0);
    assert_eq!(here.segment, 0);
    assert!((here.from_start - 30.0).abs() < 1e-12 && (here.to_middle / 5.0 - 1.0).abs() < 1e-12);
    assert!(here.heading.abs() < 1e-12, "along the axis");
    // At the apex of the first curve (centre (100, 50)), 2 m outside the centre line.
    let apex = track.locate([152.0, 50.0], 0);
    assert_eq!(apex.segment, 1);
    assert!((apex.from_start - (100.0 + 25.0 * std::f64::consts::PI)).abs() < 1e-9);
    assert!(
        (apex.to_middle + 2.0).abs() < 1e-9,
        "right of the centre line: {apex:?}"
    );
    assert!((apex.heading - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
}

#[test]
fn range_finders_measure_to_the_edges() {
    let track = stadium();
    let mut out = [0.0; 4];
    // From the middle of the first straight: 5 m to either side, 45° to the left 5√2.
    let angles = [
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        std::f64::consts::FRAC_PI_4,
        0.0,
    ];
    track.edge_distances([50.0, 0.0], &angles, 200.0, &mut out);
    assert!(
        (out[0] - 5.0).abs() < 1e-9 && (out[1] - 5.0).abs() < 1e-9,
        "{out:?}"
    );
    assert!((out[2] - 5.0 * 2f64.sqrt()).abs() < 1e-9, "{out:?}");
    // Straight ahead the ray leaves the straight into the curve and meets its outer edge,
    // the circle of radius 55 about (100, 50): at x = 100 + √(55² - 50²).
    assert!(
        (out[3] - (50.0 + (55.0f64.powi(2) - 50.0f64.powi(2)).sqrt())).abs() < 1e-9,
        "{out:?}"
    );
    // Inside the curve, towards its centre: to the inner edge, radius 45.
    let mut inward = [0.0];
    track.edge_distances(
        [100.0, 0.0 - 0.0 + 1.0],
        &[std::f64::consts::FRAC_PI_2],
        200.0,
        &mut inward,
    );
    assert!((inward[0] - 4.0).abs() < 1e-9, "{inward:?}");
}

#[test]
fn every_track_of_the_installed_torcs_loads_or_is_refused_with_a_reason() {
    let root = std::env::var_os("TORCS_DATA")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| "/usr/share/games/torcs".into());
    let mut loaded = 0;
    for category in std::fs::read_dir(root.join("tracks")).expect("torcs-data is installed") {
        for dir in std::fs::read_dir(category.unwrap().path()).unwrap() {
            let dir = dir.unwrap().path();
            let name = dir.file_name().unwrap().to_string_lossy().to_string();
            let file = dir.join(format!("{name}.xml"));
            match Track::load(&file) {
                Ok(track) => {
                    assert!(track.length > 100.0 && track.width > 3.0, "{name}: {track:?}");
                    loaded += 1;
                }
                Err(e) => {
                    eprintln!("{name}: refused: {e}");
                    assert!(!e.to_string().is_empty(), "{name}");
                }
            }
        }
    }
    assert!(loaded >= 37, "{loaded} tracks loaded");
    assert!(params::read(&root.join("tracks/road/nonexistent/nonexistent.xml")).is_err());
}

/// A track 10 m wide of `segments` (a track file's `Track Segments`), as read from `test.xml`.
fn build(segments: &str) -> Result<Track, TrackError> {
    let text = format!(
        r#"<params name="test"><section name="Main Track"><attnum name="width" unit="m" val="10"/>
  <section name="Track Segments">{segments}</section></section></params>"#
    );
    let top = params::read_text(&text, "test.xml", |_| None).unwrap();
    Track::from_params(&top, "test.xml")
}

/// The track of `segments`, which must build.
fn track_of(segments: &str) -> Track {
    build(segments).unwrap()
}

#[test]
fn heights_and_banking_are_read_as_torcs_reads_them() {
    let segments = r#"
      <section name="up"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="100"/><attnum name="z end" unit="m" val="5"/></section>
      <section name="graded"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="50"/><attnum name="grade" unit="%" val="-2"/></section>
      <section name="still graded"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="50"/></section>
      <section name="banked"><attstr name="type" val="lft"/><attnum name="radius" unit="m" val="50"/><attnum name="arc" unit="deg" val="90"/>
        <attnum name="banking end" unit="deg" val="5"/></section>
"#;
    let track = track_of(segments);
    // Without profile steps, each segment is one span: flat from end to end.
    let ends: Vec<[f64; 2]> = track
        .segments
        .iter()
        .map(|s| {
            [
                s.profile.height(0.0, s.length),
                s.profile.height(s.length, s.length),
            ]
        })
        .collect();
    assert_eq!(ends[0], [0.0, 5.0]);
    assert!(
        (ends[1][1] - 4.0).abs() < 1e-12 && (ends[2][1] - 3.0).abs() < 1e-12,
        "a grade holds on: {ends:?}"
    );
    let banked = &track.segments[3];
    let banking = [0.0, banked.length].map(|along| banked.profile.banking(along, banked.length, track.width));
    assert!(
        banking[0].abs() < 1e-12 && (banking[1] - 5f64.to_radians()).abs() < 1e-12,
        "{banking:?}"
    );
}

#[test]
fn heights_follow_torcss_spline_from_tangent_to_tangent() {
    // Aalborg's first segment: a 3% fall over 120 m, from level ground to a 4% fall, in spans
    // of at most 9 m; then a segment that carries the 4% on into level ground.
    let segments = r#"
      <section name="fall"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="120"/>
        <attnum name="z start" val="0"/><attnum name="grade" unit="%" val="-3"/>
        <attnum name="profil end tangent" unit="%" val="-4"/><attnum name="profil steps length" unit="m" val="9"/></section>
      <section name="level"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="60"/>
        <attnum name="grade" unit="%" val="0"/><attnum name="profil end tangent" unit="%" val="0"/>
        <attnum name="profil steps length" unit="m" val="9"/></section>
"#;
    let track = track_of(segments);
    let [fall, level] = [&track.segments[0], &track.segments[1]];
    assert_eq!(fall.profile.knots().len(), 120 / 9 + 2, "14 spans");
    assert_eq!(level.profile.knots().len(), 60 / 9 + 2, "7 spans");
    // Hermite's cubic from 0 m with tangent 0 to -3.6 m with tangent -4% (× 120 m).
    let cubic = |t: f64| -3.6 * (3.0 * t * t - 2.0 * t * t * t) - 4.8 * (t * t * t - t * t);
    for (k, [left, right]) in fall.profile.knots().iter().enumerate() {
        let t = k as f64 / 14.0;
        assert!(
            (left - cubic(t)).abs() < 1e-12 && left == right,
            "knot {k}: {left}"
        );
    }
    let first_span = fall.profile.slope(1.0, fall.length, 0.0, 10.0);
    assert!((first_span - cubic(1.0 / 14.0) / (120.0 / 14.0)).abs() < 1e-12);
    assert!((fall.profile.slope(100.0, fall.length, 0.0, 10.0) + 0.042).abs() < 0.001);
    // The next segment starts where the last ended, with its tangent: -4%, levelling out.
    assert!((level.profile.height(0.0, level.length) + 3.6).abs() < 1e-12);
    let start = level.profile.slope(0.0, level.length, 0.0, 10.0);
    assert!((-0.04..-0.025).contains(&start), "{start}");
    assert!(level.profile.slope(59.0, level.length, 0.0, 10.0).abs() < 0.01);
}

#[test]
fn the_racing_line_stays_inside_the_margin_takes_the_apexes_and_is_shorter() {
    let track = stadium();
    let margin = 2.0;
    let line = RacingLine::new(&track, margin);
    let half = track.width / 2.0 - margin;
    for i in 0..line.len() {
        let offset = line.offset_at(line.from_start(i));
        assert!(offset.abs() <= half + 1e-9, "point {i} at {offset} m");
    }
    // Both bends turn left: the line is at the right-hand edge halfway down each straight and
    // at the left-hand edge at each apex.
    for straight in [50.0, 307.1] {
        let offset = line.offset_at(straight);
        assert!((offset + half).abs() < 0.05, "{offset} m at {straight}");
    }
    for apex in [178.5, 435.6] {
        let offset = line.offset_at(apex);
        assert!((offset - half).abs() < 0.05, "{offset} m at {apex}");
    }
    let length: f64 = (0..line.len()).map(|i| line.step(i)).sum();
    assert!(
        length < track.length - 5.0,
        "{length} m against {} m",
        track.length
    );
}

#[test]
fn the_start_line_has_no_gap_where_the_loop_closes() {
    for name in pirl_envs::racing::SHIPPED_TRACKS {
        let track = shipped(name);
        let first = &track.segments[0];
        let last = track.segments.len() - 1;
        // Half-millimetre steps: the gap on CG track 2 is 2.6 mm long.
        for k in -200..=200 {
            let d = f64::from(k) * 0.0005;
            let p = [
                first.origin[0] + d * first.heading.cos(),
                first.origin[1] + d * first.heading.sin(),
            ];
            let found = track.locate(p, last);
            let along =
                (found.from_start - d + track.length / 2.0).rem_euclid(track.length) - track.length / 2.0;
            assert!(
                found.to_middle.abs() < 0.1 && along.abs() < 0.1,
                "{name}, {d} m from the line: {found:?}"
            );
        }
    }
}

#[test]
fn a_profile_cut_finer_than_any_track_is_refused_with_its_segment() {
    let segments = r#"<section name="fine"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="100"/>
        <attnum name="profil steps length" unit="m" val="0.000001"/></section>"#;
    let error = build(segments).unwrap_err().to_string();
    assert!(
        error.contains("test.xml") && error.contains("`fine`") && error.contains("profil steps"),
        "{error}"
    );
}

/// A segment of `track` of several profile spans whose asphalt is rough, and its index.
fn rough_segment(track: &Track) -> (usize, &pirl_envs::racing::track::Segment) {
    track
        .segments
        .iter()
        .enumerate()
        .find(|(_, s)| s.profile.knots().len() > 3 && s.surface.ripple.amplitude > 0.0)
        .expect("a rough segment of several spans")
}

#[test]
fn the_ripple_starts_again_at_each_span_of_the_profile() {
    // TORCS builds each span of a segment's profile as a segment of its own and measures the
    // ripple along it from the span's start: on CG Speedway's rough asphalt the ripple is 0 at
    // every span's start, and not between.
    let track = shipped("g-track-1");
    let (i, segment) = rough_segment(&track);
    let spans = segment.profile.knots().len() - 1;
    let step = segment.length / spans as f64;
    let across = 0.3;
    for k in 0..spans {
        let at_start = track.ripple_at(i, k as f64 * step + 1e-9, across);
        assert!(at_start.abs() < 1e-9, "span {k}: {at_start}");
    }
    let between = (0..200)
        .map(|j| track.ripple_at(i, step * j as f64 / 200.0, across).abs())
        .fold(0.0, f64::max);
    assert!(between > 0.5 * segment.surface.ripple.amplitude, "{between}");
}

#[test]
fn the_ripple_is_measured_from_the_right_edge() {
    // TORCS's ripple is the product of the sines of the distances along the span and from the
    // surface's right edge (`RtTrackHeightL`'s `toRight`).
    let track = shipped("g-track-1");
    let (i, segment) = rough_segment(&track);
    let ripple = segment.surface.ripple;
    for (along, from_right) in [(0.13, 0.2), (0.4, 1.3), (0.71, 4.05)] {
        let to_middle = from_right - track.width / 2.0;
        let expected = ripple.height(from_right, along);
        let ours = track.ripple_at(i, along, to_middle);
        assert!((ours - expected).abs() < 1e-12, "{ours} against {expected}");
        assert!(expected.abs() > 1e-4, "{expected}");
    }
}

#[test]
fn sides_widen_and_narrow_along_a_segment_and_borders_add_to_them() {
    // TORCS's `addSides`: a side starts at its `start width`, else as wide as the last one
    // ended, and ends at its `end width`, else its `width`, else as wide as it starts; a border
    // (kerb) lies between the track and the side, as wide as the last one unless it says
    // otherwise.
    let track = track_of(
        r#"<section name="a"><attstr name="type" val="str"/><attnum name="lg" val="100"/>
             <section name="Left Side"><attnum name="width" val="3"/></section>
             <section name="Right Side"><attnum name="width" val="2"/></section></section>
           <section name="b"><attstr name="type" val="str"/><attnum name="lg" val="100"/>
             <section name="Left Side"><attnum name="end width" val="15"/></section>
             <section name="Right Border"><attnum name="width" val="2"/></section>
             <section name="Right Side"><attnum name="start width" val="0"/></section></section>
           <section name="c"><attstr name="type" val="str"/><attnum name="lg" val="100"/></section>"#,
    );
    let widths = |name: &str| {
        let segment = track.segments.iter().find(|s| s.name == name).unwrap();
        [0.0, 50.0, 100.0].map(|along| [segment.side_width(0, along), segment.side_width(1, along)])
    };
    // A side that gives only its `width` ends that wide, starting from the last end (none
    // here, 0 m), as in TORCS.
    assert_eq!(widths("a"), [[0.0, 0.0], [1.5, 1.0], [3.0, 2.0]]);
    assert_eq!(widths("b"), [[3.0, 2.0], [9.0, 2.0], [15.0, 2.0]]);
    // The left side keeps its last end width; the right keeps its kerb and its width of 0.
    assert_eq!(widths("c"), [[15.0, 2.0]; 3]);
}

#[test]
fn aalborgs_verge_beyond_the_first_hairpin_narrows_as_torcss() {
    // Out of Aalborg's first hairpin the verge on the left narrows from 15 m to 2 m over 20 m;
    // real TORCS's car on pid3's run left the track there and reached 13.8 m from the centre
    // line (2.76 half-widths) before it met the barrier.
    let track = shipped("aalborg");
    let segment = track.segments.iter().find(|s| s.name == "30").unwrap();
    assert_eq!(segment.sides[0], [15.0, 2.0]);
    assert!((segment.side_width(0, 10.0) - 8.5).abs() < 1e-9);
}

#[test]
fn a_point_just_before_a_segment_reads_that_segments_start_not_its_end() {
    // Where a segment starts a little past where the one before it ended, a point in the gap
    // belongs to the later one, a few centimetres before its start: its verge is the start's.
    let track = shipped("aalborg");
    for (i, segment) in track.segments.iter().enumerate().skip(1) {
        let location = pirl_envs::racing::track::Location {
            segment: i,
            from_start: segment.start - 0.05,
            to_middle: 0.0,
            heading: segment.heading,
        };
        let along = track.along_segment(&location);
        assert!((along + 0.05).abs() < 1e-9, "segment {i}: {along} m along");
        for side in 0..2 {
            assert_eq!(
                segment.side_width(side, along),
                segment.sides[side][0],
                "segment {i}"
            );
        }
    }
}

#[test]
fn a_wheel_grips_as_the_band_of_road_under_it_does() {
    // Alpine 2's road has a border of half a metre of gravelled road each side, then 4 m of
    // gravel: TORCS finds each wheel's band and its surface's friction and rolling
    // resistance, the barrier's far side included (the outermost band).
    let track = shipped("alpine-2");
    let (i, segment) = track
        .segments
        .iter()
        .enumerate()
        .find(|(_, s)| s.borders == [0.5, 0.5])
        .unwrap();
    let [road, border, gravel] = [
        segment.surface,
        segment.border_surfaces[0],
        segment.side_surfaces[0],
    ];
    assert!(road.friction != border.friction && border.friction != gravel.friction);
    assert!(gravel.rolling > road.rolling);
    let half = track.width / 2.0;
    let verge = segment.side_width(0, 1.0);
    for (to_middle, surface) in [
        (0.0, road),
        (half - 0.1, road),
        (half + 0.25, border),
        (-half - 0.25, segment.border_surfaces[1]),
        (half + 0.75, gravel),
        (-half - 2.0, segment.side_surfaces[1]),
        (half + verge + 1.0, gravel),
    ] {
        assert_eq!(
            track.surface_at(i, 1.0, to_middle).surface,
            surface,
            "{to_middle} m"
        );
    }
}

#[test]
fn a_barriers_normal_is_square_to_the_chord_of_its_verge_span_by_span() {
    // TORCS takes one normal for each barrier of each span of a segment's profile (each a
    // segment of its own in TORCS), square to the chord of the verge's outer edge from the
    // span's start to its end, pointing into the track: across a straight, and, round a 90°
    // bend cut into spans of 10°, each span's middle direction.
    let track = track_of(
        r#"<section name="s"><attstr name="type" val="str"/><attnum name="lg" val="100"/></section>
           <section name="c"><attstr name="type" val="lft"/><attnum name="radius" val="50"/>
             <attnum name="arc" unit="deg" val="90"/><attnum name="profil steps" val="9"/></section>"#,
    );
    let close = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9;
    for along in [0.0, 50.0, 100.0] {
        let [left, right] = [0, 1].map(|side| track.barrier_normal(0, side, along));
        assert!(
            close(left, [0.0, -1.0]) && close(right, [0.0, 1.0]),
            "{left:?} {right:?}"
        );
    }
    let bend = &track.segments[1];
    for span in 0..9 {
        let along = (span as f64 + 0.3) * bend.length / 9.0;
        let middle = (5.0 + 10.0 * span as f64).to_radians();
        let left = track.barrier_normal(1, 0, along);
        assert!(
            close(left, [middle.sin(), -middle.cos()]),
            "span {span}: {left:?}"
        );
    }
}

#[test]
fn the_road_is_as_high_as_torcs_builds_it_across_the_road_a_kerb_and_the_verges() {
    // A straight 100 m long and 10 m wide, banked so that its left edge stands 1 m above its
    // right and rising 2 m along; a kerb 1 m wide on the left that rises 0.1 m to its outer
    // edge, a verge beyond it that carries on the banking (`tangent`), and on the right a verge
    // that lies level (TORCS's default). TORCS's `RtTrackHeightL`: the right edge's height, the
    // banking's rise across, a kerb's ramp, and a side at the height of the edge it starts from.
    let text = r#"<params name="banked">
  <section name="Main Track">
    <attnum name="width" unit="m" val="10"/>
    <section name="Left Side"><attnum name="width" unit="m" val="4"/><attstr name="banking type" val="tangent"/></section>
    <section name="Right Side"><attnum name="width" unit="m" val="4"/></section>
    <section name="Left Border"><attnum name="width" unit="m" val="1"/><attstr name="style" val="curb"/><attnum name="height" unit="m" val="0.1"/></section>
    <section name="Track Segments">
      <section name="s1"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="100"/>
        <attstr name="profil" val="linear"/>
        <attnum name="z start left" unit="m" val="1"/><attnum name="z start right" unit="m" val="0"/>
        <attnum name="z end left" unit="m" val="3"/><attnum name="z end right" unit="m" val="2"/>
      </section>
    </section>
  </section>
</params>"#;
    let top = params::read_text(text, "banked.xml", |_| None).unwrap();
    let track = Track::from_params(&top, "banked.xml").unwrap();
    let height = |along: f64, to_middle: f64| track.surface_at(0, along, to_middle).height;
    let bank = 1.0f64.atan2(10.0).tan();
    assert!(
        (height(50.0, -5.0) - 1.0).abs() < 1e-12,
        "the right edge, halfway up"
    );
    assert!((height(50.0, 0.0) - 1.5).abs() < 1e-12, "the centre");
    assert!((height(50.0, 5.0) - 2.0).abs() < 1e-12, "the left edge");
    let kerb_top = 2.0 + bank + 0.1f64.atan2(1.0);
    assert!(
        (height(50.0, 6.0) - kerb_top).abs() < 1e-12,
        "the kerb's outer edge"
    );
    assert!(
        (height(50.0, 5.5) - (2.0 + 0.5 * bank + 0.5 * 0.1f64.atan2(1.0))).abs() < 1e-12,
        "halfway up the kerb"
    );
    assert!(
        (height(50.0, 8.0) - (2.0 + 3.0 * bank)).abs() < 1e-12,
        "the banked verge"
    );
    assert!((height(50.0, -8.0) - 1.0).abs() < 1e-12, "the level verge");
}

#[test]
fn every_range_finder_reading_ends_on_the_tracks_edge_and_stays_on_the_track_before_it() {
    // Rays from every 20 m of the track but the line itself, where the loop closes within
    // centimetres, not exactly (the last segment's edge and the first one's are 1 cm apart on
    // Alpine 2, 7 cm on Ruudskogen); elsewhere, neighbouring segments' edges meet within a
    // tenth of a millimetre.
    const TOLERANCE: f64 = 1e-3;
    for name in [
        "g-track-1",
        "g-track-2",
        "eroad",
        "aalborg",
        "alpine-2",
        "ruudskogen",
    ] {
        let track = shipped(name);
        let half = track.width / 2.0;
        let angles: Vec<f64> = (0..19).map(|k| (k as f64 - 9.0) * 10f64.to_radians()).collect();
        let mut readings = vec![0.0; angles.len()];
        let mut hits = 0;
        for step in 1..(track.length / 20.0) as usize {
            for across in [-0.8 * half, 0.0, 0.6 * half] {
                let from_start = step as f64 * 20.0;
                let i = track
                    .segments
                    .iter()
                    .rposition(|s| s.start <= from_start)
                    .unwrap();
                let p = track.point(i, from_start - track.segments[i].start, across);
                let here = track.locate(p, i);
                let absolute: Vec<f64> = angles.iter().map(|a| here.heading + a).collect();
                track.edge_distances(p, &absolute, 200.0, &mut readings);
                for (angle, &reading) in absolute.iter().zip(&readings) {
                    let (dy, dx) = angle.sin_cos();
                    let at = |t: f64| [p[0] + t * dx, p[1] + t * dy];
                    for k in 1..10 {
                        let inside = track.locate(at(reading * k as f64 / 10.0), here.segment);
                        assert!(
                            inside.to_middle.abs() < half + TOLERANCE,
                            "{name} at {from_start} m, {across} m across, ray {angle}: off the track before its reading {reading}"
                        );
                    }
                    if reading < 200.0 {
                        let edge = track.locate(at(reading), here.segment);
                        assert!(
                            (edge.to_middle.abs() - half).abs() < TOLERANCE,
                            "{name} at {from_start} m, {across} m across, ray {angle}: {reading} m reaches {edge:?}"
                        );
                        hits += 1;
                    }
                }
            }
        }
        assert!(hits > 1000, "{name}: {hits}");
    }
}
