//! The programs printed in the paper: they parse, print back in both notations, and compute
//! the values worked out by hand.

mod common;

use common::examples;
use pirl_core::History;
use pirl_core::{Action, ActionSpace, BoxSpace, Policy};
use pirl_lang::{parse_program, Program, ProgramPolicy, Scope, Style};

#[test]
fn every_example_round_trips_in_both_styles_and_as_json() {
    let examples = examples();
    assert!(
        examples.len() >= 5,
        "examples/policies holds the paper's programs"
    );
    for (name, text) in examples {
        let program = parse_program(&text).unwrap_or_else(|e| panic!("{name}:{e}"));
        for style in [Style::Paper, Style::Appendix] {
            let printed = program.to_text(style);
            let reparsed =
                parse_program(&printed).unwrap_or_else(|e| panic!("{name} ({style:?}):{e}\n{printed}"));
            assert_eq!(reparsed, program, "{name} in {style:?} style");
            assert_eq!(reparsed.to_text(style), printed, "printing is stable");
        }
        let json = serde_json::to_string(&program).unwrap();
        let back: Program = serde_json::from_str(&json).unwrap();
        assert_eq!(back, program, "{name} as JSON");
    }
}

#[test]
fn the_two_notations_build_the_same_tree() {
    let appendix = "0.97 * (0.0 - hd(h_TrackPos)) + 0.05 * fold(+, h_TrackPos) + 49.98 * (hd(tl(h_TrackPos)) - hd(h_TrackPos))";
    let paper = "0.97 * (0.0 - peek(h_TrackPos, -1)) + 0.05 * fold(+, h_TrackPos) + 49.98 * (peek(h_TrackPos, -2) - peek(h_TrackPos, -1))";
    assert_eq!(parse_program(appendix).unwrap(), parse_program(paper).unwrap());
    assert_eq!(
        parse_program("hd(tl(tl((0.44 - h_RPM))))").unwrap(),
        parse_program("peek((0.44 - h_RPM), -3)").unwrap()
    );
}

fn value(program: &Program, output: usize, sensors: &[&str], h: &pirl_core::History) -> f64 {
    let names: Vec<String> = sensors.iter().map(|s| s.to_string()).collect();
    program.outputs[output]
        .body
        .eval(&Scope {
            history: h,
            sensor_names: &names,
            params: &[],
        })
        .unwrap()
}

fn example(name: &str) -> Program {
    let (_, text) = examples().into_iter().find(|(n, _)| n == name).unwrap();
    parse_program(&text).unwrap()
}

const RACING: [&str; 2] = ["TrackPos", "RPM"];

#[test]
fn racing_programs_compute_their_hand_worked_values() {
    let aalborg = example("aalborg.pirl");
    let rpm = [0.2, 0.3, 0.4, 0.5, 0.6];
    let off_centre = history(&[&[0.1, 0.1, 0.2, 0.3, 0.5], &rpm]);
    // steer = 0.97*(0 - 0.5) + 0.05*1.2 + 49.98*(0.3 - 0.5)
    assert!((value(&aalborg, 0, &RACING, &off_centre) - -10.421).abs() < 1e-12);
    // Off the centre line: else branch, 3.97*(0.40-0.6) + 0.01*(2.0-2.0) + 48.79*(0.5-0.6)
    assert!((value(&aalborg, 1, &RACING, &off_centre) - -5.673).abs() < 1e-12);
    let centred = history(&[&[0.0; 5], &rpm]);
    // On it: then branch, 3.97*(0.44-0.6) + 0.01*(2.2-2.0) + 48.79*(0.5-0.6)
    assert!((value(&aalborg, 1, &RACING, &centred) - -5.5122).abs() < 1e-12);

    let speedway = example("cg-speedway-1.pirl");
    // steer = 2.76*(0 - 0.5) + 0.69*1.2 + 46.51*(0.3 - 0.5)
    assert!((value(&speedway, 0, &RACING, &off_centre) - (-1.38 + 0.828 - 9.302)).abs() < 1e-12);
    // 2.02 + 0.95*(0.64-0.6) + 0.63*2.0 + 3.89*(0.5-0.6)
    assert!((value(&speedway, 1, &RACING, &centred) - 2.929).abs() < 1e-12);
}

#[test]
fn classic_control_programs_choose_the_hand_worked_actions() {
    let six: Vec<String> = (0..6).map(|i| format!("s{i}")).collect();
    let names: Vec<&str> = six.iter().map(String::as_str).collect();
    let constant = |values: [f64; 6]| {
        let rows: Vec<[f64; 5]> = values.iter().map(|&v| [v; 5]).collect();
        let refs: Vec<&[f64]> = rows.iter().map(|r| r.as_slice()).collect();
        history(&refs)
    };
    let acrobot = example("acrobot.pirl");
    assert_eq!(
        value(&acrobot, 0, &names, &constant([0.0, 0.0, 0.0, 0.0, -0.2, 0.0])),
        2.0
    );
    assert_eq!(value(&acrobot, 0, &names, &constant([0.0; 6])), 0.0);

    let cartpole = example("cartpole.pirl");
    let pos = [0.1, 0.2, 0.3, 0.4, 0.5];
    let leaning = |latest: f64| history(&[&pos, &[0.0; 5], &[0.0; 5], &[0.0, 0.0, 0.0, 0.0, latest]]);
    // fold(+, h0) = 1.5; 1.5 - 1.0 > 0 gives action 0, 1.5 - 2.0 does not.
    assert_eq!(value(&cartpole, 0, &names[..4], &leaning(1.0)), 0.0);
    assert_eq!(value(&cartpole, 0, &names[..4], &leaning(2.0)), 1.0);

    let mountain = example("mountaincar.pirl");
    let car = |velocity: f64| history(&[&[-0.5; 5], &[velocity; 5]]);
    assert_eq!(value(&mountain, 0, &names[..2], &car(0.01)), 0.0);
    assert_eq!(value(&mountain, 0, &names[..2], &car(-0.01)), 2.0);
}

#[test]
fn programs_drive_environments_through_their_policies() {
    let observation = BoxSpace::new(
        ["x", "v", "a", "w"],
        vec![f64::NEG_INFINITY; 4],
        vec![f64::INFINITY; 4],
    )
    .unwrap();
    let actions = ActionSpace::discrete(["left", "right"]).unwrap();
    let mut policy = ProgramPolicy::new(&example("cartpole.pirl"), &observation, &actions).unwrap();
    let pos = [0.1, 0.2, 0.3, 0.4, 0.5];
    assert_eq!(
        policy.act(&history(&[
            &pos,
            &[0.0; 5],
            &[0.0; 5],
            &[0.0, 0.0, 0.0, 0.0, 1.0]
        ])),
        Action::Discrete(0)
    );
    assert_eq!(
        policy.act(&history(&[
            &pos,
            &[0.0; 5],
            &[0.0; 5],
            &[0.0, 0.0, 0.0, 0.0, 2.0]
        ])),
        Action::Discrete(1)
    );

    let sensors = BoxSpace::new(["trackPos", "rpm"], vec![-1.0, 0.0], vec![1.0, 1.0]).unwrap();
    let controls = ActionSpace::Continuous(
        BoxSpace::new(["steer", "accel", "brake"], vec![-1.0, 0.0, 0.0], vec![1.0; 3]).unwrap(),
    );
    let mut racer = ProgramPolicy::new(&example("aalborg.pirl"), &sensors, &controls).unwrap();
    let Action::Continuous(action) = racer.act(&history(&[&[0.0; 5], &[0.2, 0.3, 0.4, 0.5, 0.6]])) else {
        panic!("a racing program acts continuously")
    };
    assert_eq!(action.len(), 3);
    assert!((action[1] - -5.5122).abs() < 1e-12);
    assert_eq!(action[2], 0.0, "outputs a program does not name stay at 0");
}

/// A history whose sensor `i` read `readings[i]`, oldest first.
pub fn history(readings: &[&[f64]]) -> History {
    let window = readings[0].len();
    let mut history = History::new(readings.len(), window);
    let at = |t: usize| readings.iter().map(|r| r[t]).collect::<Vec<f64>>();
    history.reset(&at(0));
    for t in 1..window {
        history.push(&at(t));
    }
    history
}
