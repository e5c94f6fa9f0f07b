//! Verification against hand-checked answers: bounds equal their analytic values, true
//! properties are proved, false ones are refuted by histories that really violate them.

use pirl_lang::{parse_program, Program};
use pirl_smt::{bounds, prove, smoothness, Extremum, Outcome, Property, Subject, VerifyError};

/// The appendix's Figure 5: the steering NDPS found on Aalborg.
const FIGURE_5: &str = "steer = 0.97 * (0.0 - hd(h_TrackPos)) + 0.05 * fold(+, h_TrackPos)
        + 49.98 * (hd(tl(h_TrackPos)) - hd(h_TrackPos))";

const TRACK_POS_BOUNDS: &str = "assume forall i: -1 <= h_TrackPos[i] <= 1\n";

fn program(text: &str) -> Program {
    parse_program(text).unwrap()
}

fn subject<'a>(program: &'a Program, sensors: &'a [String]) -> Subject<'a> {
    Subject {
        program,
        sensors,
        window: 5,
    }
}

fn sensors(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}

#[test]
fn figure_5_steering_is_bounded_by_its_coefficients_absolute_sum() {
    let (p, s) = (program(FIGURE_5), sensors(&["TrackPos"]));
    let property = Property::parse(TRACK_POS_BOUNDS).unwrap();
    let ranges = bounds(&subject(&p, &s), &property.assumptions, 10_000).unwrap();
    // |-0.97 + 0.05 - 49.98| + |0.05 + 49.98| + 3 * 0.05, the paper's ±101.08.
    assert_eq!(ranges.len(), 1);
    assert_eq!(ranges[0].quantity, "steer");
    assert_eq!(ranges[0].high, Extremum::Attained(101.08));
    assert_eq!(ranges[0].low, Extremum::Attained(-101.08));
}

#[test]
fn a_true_bound_is_proved_and_a_false_one_refuted_by_a_real_violation() {
    let (p, s) = (program(FIGURE_5), sensors(&["TrackPos"]));
    let text = format!("{TRACK_POS_BOUNDS}prove -101.08 <= steer <= 101.08\nprove |steer| < 101\n");
    let property = Property::parse(&text).unwrap();
    let verdicts = prove(&subject(&p, &s), &property, 10_000).unwrap();
    assert_eq!(verdicts[0].outcome, Outcome::Proved, "{verdicts:?}");
    assert_eq!(verdicts[0].goal, "-101.08 <= steer <= 101.08");
    let Outcome::Refuted(counterexample) = &verdicts[1].outcome else {
        panic!("{verdicts:?}")
    };
    assert!(counterexample.replay_violates);
    assert!(counterexample.outputs[0].abs() >= 101.0, "{counterexample:?}");
    assert!(counterexample.readings[0]
        .iter()
        .all(|r| (-1.0..=1.0).contains(r)));
    // The interpreter on the counterexample's current history gives the reported output.
    let mut history = pirl_core::History::new(1, 5);
    history.reset(&[counterexample.readings[0][0]]);
    for r in &counterexample.readings[0][1..5] {
        history.push(&[*r]);
    }
    let scope = pirl_lang::Scope {
        history: &history,
        sensor_names: &s,
        params: &[],
    };
    assert_eq!(p.outputs[0].body.eval(&scope).unwrap(), counterexample.outputs[0]);
}

#[test]
fn smoothness_bounds_the_change_between_steps() {
    // steer = -2 * peek(h, -1) + peek(h, -2): its change is -2 d4 + d3 with d the reading
    // differences, so under sum |d| < 0.01 it stays below 0.02 in size, approached but never
    // reached because the premise is strict.
    let p = program("steer = -2 * peek(h_x, -1) + peek(h_x, -2)");
    let s = sensors(&["x"]);
    let property = Property::parse("assume sum i in 0..5: |h_x[i+1] - h_x[i]| < 0.01\n").unwrap();
    let ranges = smoothness(&subject(&p, &s), &property.assumptions, 10_000).unwrap();
    assert_eq!(ranges[0].quantity, "steer' - steer");
    assert_eq!(ranges[0].high, Extremum::Approached(0.02));
    assert_eq!(ranges[0].low, Extremum::Approached(-0.02));
    let goals = Property::parse(
        "assume sum i in 0..5: |h_x[i+1] - h_x[i]| < 0.01\nprove |steer' - steer| < 0.02\nprove |steer' - steer| < 0.019\n",
    )
    .unwrap();
    let verdicts = prove(&subject(&p, &s), &goals, 10_000).unwrap();
    assert_eq!(verdicts[0].outcome, Outcome::Proved);
    assert!(matches!(&verdicts[1].outcome, Outcome::Refuted(c) if c.replay_violates));
}

#[test]
fn outputs_without_assumptions_are_unbounded_and_branches_are_followed() {
    let p = program("if peek(h_x, -1) > 0 then 1 else 0");
    let s = sensors(&["x"]);
    let ranges = bounds(&subject(&p, &s), &[], 10_000).unwrap();
    assert_eq!(
        (ranges[0].low, ranges[0].high),
        (Extremum::Attained(0.0), Extremum::Attained(1.0))
    );
    let p = program("peek(h_x, -1) * 3");
    let ranges = bounds(&subject(&p, &s), &[], 10_000).unwrap();
    assert_eq!(
        (ranges[0].low, ranges[0].high),
        (Extremum::Unbounded, Extremum::Unbounded)
    );
    let property =
        Property::parse("assume forall i in 0..5: 0 <= h_x[i] < 1\nprove out != 1.5 => out < 3\n").unwrap();
    let ranges = bounds(&subject(&p, &s), &property.assumptions, 10_000).unwrap();
    assert_eq!(
        (ranges[0].low, ranges[0].high),
        (Extremum::Attained(0.0), Extremum::Approached(3.0))
    );
    let verdicts = prove(&subject(&p, &s), &property, 10_000).unwrap();
    assert_eq!(verdicts[0].outcome, Outcome::Proved);
}

#[test]
fn property_files_with_errors_say_where() {
    let cases = [
        (
            "prove steer < ",
            "1:15: expected a term, found the end of the file",
        ),
        ("assume forall i 0 <= h_x[i]", "1:17: expected `:`, found `0`"),
        ("prove |steer < 1", "1:14: expected `|`, found `<`"),
        (
            "assume x[0] > 1",
            "1:8: `x[…]`: readings are written `h_Name[i]` or `h3[i]`",
        ),
        (
            "prove steer",
            "1:12: expected a comparison (`<`, `<=`, `>`, `>=`, `=`, `!=`), found the end of the file",
        ),
        (
            "check steer < 1",
            "1:1: expected `assume` or `prove`, found `check`",
        ),
        (
            "prove 1 < 2 3",
            "1:13: expected the end of the statement, found `3`",
        ),
        ("prove a ? b", "1:9: unexpected character `?`"),
        (
            "assume sum i in 0..: h_x[i] < 1",
            "1:20: expected a whole number, found `:`",
        ),
    ];
    for (text, message) in cases {
        assert_eq!(Property::parse(text).unwrap_err().to_string(), message, "{text}");
    }
}

#[test]
fn names_and_indices_outside_the_program_are_refused_with_their_place() {
    let (p, s) = (program(FIGURE_5), sensors(&["TrackPos"]));
    let cases = [
        (
            "prove accel < 1",
            "1:7: the program has no output `accel`; its outputs are steer",
        ),
        (
            "assume h_RPM[0] < 1\nprove steer < 1",
            "1:8: the program's histories have no sensor `h_RPM`; they hold h_TrackPos",
        ),
        (
            "assume h_TrackPos[6] < 1\nprove steer < 1",
            "1:8: reading index 6 is outside 0..=5 (window 5, and the next step's reading)",
        ),
        (
            "prove forall i: h_TrackPos[j] < steer",
            "1:28: `j` is not bound by a `forall` or `sum`",
        ),
    ];
    for (text, message) in cases {
        let property = Property::parse(text).unwrap();
        match prove(&subject(&p, &s), &property, 10_000) {
            Err(VerifyError::Property(e)) => assert_eq!(e.to_string(), message, "{text}"),
            other => panic!("{text}: {other:?}"),
        }
    }
}

#[test]
fn hostile_property_files_are_refused_with_their_place_not_a_crash() {
    let deep =
        |open: &str, close: &str, n: usize| format!("prove {}steer{} < 1", open.repeat(n), close.repeat(n));
    let cases = [
        (
            "prove steer < 1e400".to_string(),
            "1:15: `1e400` is too large for a 64-bit float",
        ),
        (
            "assume h_TrackPos[0] < 1e400\nprove steer < 1".to_string(),
            "1:24: `1e400` is too large",
        ),
        (deep("(", ")", 10_000), "nests more than 256 deep"),
        (deep("|", "|", 10_000), "nests more than 256 deep"),
        (deep("-", "", 100_000), "nests more than 256 deep"),
        (
            format!("prove {}steer < 1", "not ".repeat(20_000)),
            "nests more than 256 deep",
        ),
        (
            format!("prove {}", vec!["steer < 1"; 20_000].join(" => ")),
            "nests more than 256 deep",
        ),
        (
            format!("prove {} < 1", vec!["steer"; 100_000].join(" + ")),
            "nests more than 256 deep",
        ),
        (
            format!("prove {}", vec!["steer < 1"; 100_000].join(" and ")),
            "nests more than 256 deep",
        ),
        (
            "prove sum i in 0..9223372036854775807: steer < 1".to_string(),
            "1:16: `0..9223372036854775807` expands the statement to more than 100000 instances",
        ),
        (
            "prove forall i in 0..1000: forall j in 0..1000: steer < 1".to_string(),
            "1:40: `0..1000` expands the statement to more than 100000 instances",
        ),
    ];
    for (text, message) in cases {
        let error = Property::parse(&text).unwrap_err().to_string();
        assert!(
            error.contains(message),
            "{}…: {error}",
            &text[..text.len().min(60)]
        );
    }
    // A flat sum of a hundred terms is well within bounds.
    let sum = format!("prove {} < 101", vec!["steer"; 100].join(" + "));
    assert!(Property::parse(&sum).is_ok());
}

#[test]
fn an_index_offset_past_the_integers_is_refused() {
    let (p, s) = (program(FIGURE_5), sensors(&["TrackPos"]));
    let text = "prove forall i in 9223372036854775806..9223372036854775807: h_TrackPos[i + 9223372036854775807] < steer";
    let property = Property::parse(text).unwrap();
    let error = prove(&subject(&p, &s), &property, 10_000)
        .unwrap_err()
        .to_string();
    assert!(error.contains("is beyond any reading's index"), "{error}");
}

#[test]
fn a_constant_beyond_the_floats_is_unbounded_not_a_crash() {
    let (p, s) = (program("torque = 1e308 * 1e308"), sensors(&["theta"]));
    let ranges = bounds(&subject(&p, &s), &[], 10_000).unwrap();
    assert_eq!(ranges[0].high, Extremum::Unbounded);
}

#[test]
fn properties_name_outputs_as_programs_bind_them_without_regard_to_case() {
    let (p, s) = (program(FIGURE_5), sensors(&["TrackPos"]));
    let text = format!("{TRACK_POS_BOUNDS}prove -101.08 <= STEER <= 101.08\n");
    let verdicts = prove(&subject(&p, &s), &Property::parse(&text).unwrap(), 10_000).unwrap();
    assert_eq!(verdicts[0].outcome, Outcome::Proved, "{verdicts:?}");
}

#[test]
fn contradictory_assumptions_are_told_apart_from_consistent_ones() {
    let (p, s) = (program(FIGURE_5), sensors(&["TrackPos"]));
    let vacuous =
        Property::parse("assume h_TrackPos[0] > 1 and h_TrackPos[0] < 0\nprove steer < -1000").unwrap();
    assert_eq!(
        pirl_smt::contradictory(&subject(&p, &s), &vacuous, 10_000),
        Ok(Some(true))
    );
    let consistent = Property::parse(TRACK_POS_BOUNDS).unwrap();
    assert_eq!(
        pirl_smt::contradictory(&subject(&p, &s), &consistent, 10_000),
        Ok(Some(false))
    );
}

#[test]
fn foralls_nested_over_a_long_window_are_refused_not_a_blow_up() {
    let (p, s) = (program(FIGURE_5), sensors(&["TrackPos"]));
    let text = "prove forall i: forall j: forall k: h_TrackPos[i] + h_TrackPos[j] + h_TrackPos[k] < steer";
    let property = Property::parse(text).unwrap();
    let long = Subject {
        window: 100,
        ..subject(&p, &s)
    };
    assert_eq!(prove(&long, &property, 10_000), Err(VerifyError::TooLarge));
    // Over the paper's window of 5 the same property is 216 instances.
    assert!(prove(&subject(&p, &s), &property, 10_000).is_ok());
}
