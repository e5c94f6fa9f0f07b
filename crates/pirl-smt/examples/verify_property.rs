//! Proves the paper's bounds property of its Aalborg program, from Rust: with every RPM
//! reading in [0, 1] and every TrackPos reading in [-1, 1], the steering and the throttle stay
//! within the bounds the paper states; then asks Z3 for the tightest bounds.
//!
//! ```sh
//! cargo run --release -p pirl-smt --example verify_property
//! ```

use pirl_lang::parse_program;
use pirl_smt::{bounds, prove, Outcome, Property, Subject};

const AALBORG: &str = include_str!("../../../examples/policies/aalborg.pirl");
const BOUNDS: &str = include_str!("../../../examples/properties/bounds.prop");

/// Each goal of the property with whether it was proved, then each output's tightest range.
fn check() -> (Vec<(String, bool)>, Vec<String>) {
    let program = parse_program(AALBORG).expect("the paper's program parses");
    let property = Property::parse(BOUNDS).expect("the paper's property parses");
    let sensors = vec!["TrackPos".to_string(), "RPM".to_string()];
    let subject = Subject {
        program: &program,
        sensors: &sensors,
        window: 5,
    };
    let verdicts = prove(&subject, &property, 10_000).expect("Z3 answers");
    let goals = verdicts
        .into_iter()
        .map(|v| (v.goal, matches!(v.outcome, Outcome::Proved)))
        .collect();
    let ranges = bounds(&subject, &property.assumptions, 10_000).expect("Z3 answers");
    let ranges = ranges
        .into_iter()
        .map(|range| format!("{}: from {:?} to {:?}", range.quantity, range.low, range.high))
        .collect();
    (goals, ranges)
}

fn main() {
    let (goals, ranges) = check();
    for (goal, proved) in goals {
        println!("{}: {goal}", if proved { "proved" } else { "not proved" });
    }
    for range in ranges {
        println!("{range}");
    }
}

#[test]
fn the_papers_bounds_hold() {
    let (goals, _) = check();
    assert_eq!(goals.len(), 2);
    assert!(goals.iter().all(|(_, proved)| *proved), "{goals:?}");
}
