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
