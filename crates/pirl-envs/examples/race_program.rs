//! Races the paper's Aalborg program for a lap of Aalborg, from Rust: parse the program, bind
//! it to the race's sensors and actions, and let it drive.
//!
//! ```sh
//! cargo run --release -p pirl-envs --example race_program
//! ```

use pirl_core::Env;
use pirl_envs::racing::env::RacingOptions;
use pirl_envs::racing::race::{self, PolicyDriver, RaceReport};
use pirl_envs::racing::race_on;
use pirl_lang::{parse_program, ProgramPolicy};

const AALBORG: &str = include_str!("../../../examples/policies/aalborg.pirl");

/// One lap of Aalborg, the paper's program driving.
fn lap_of_aalborg() -> RaceReport {
    let options = RacingOptions {
        laps: 1,
        ..RacingOptions::default()
    };
    let mut racing = race_on("aalborg", options).expect("Aalborg ships with pirl");
    let program = parse_program(AALBORG).expect("the paper's program parses");
    let policy = ProgramPolicy::new(&program, racing.observation_space(), racing.action_space())
        .expect("it reads TrackPos and RPM and drives steering and throttle");
    race::run(&mut racing, &mut PolicyDriver(policy), 0, 600.0, &mut |_| {})
}

fn main() {
    let report = lap_of_aalborg();
    match report.avg_lap {
        Some(lap) => println!("{}: a lap in {lap:.2} s", report.track),
        None => println!("{}: no lap, {:.0} m raced", report.track, report.distance),
    }
    println!(
        "reward per step {:.2}, steering's standard deviation {:.4}",
        report.reward_per_step, report.steer_std
    );
}

#[test]
fn the_papers_program_laps_aalborg_as_in_torcs() {
    // Real TORCS: a first lap of 159.68 s (three of 157.28 s; the paper prints 158.87 s).
    let report = lap_of_aalborg();
    let lap = report.avg_lap.unwrap_or_else(|| panic!("no lap: {report:?}"));
    assert!((lap / 159.68 - 1.0).abs() < 0.05, "{lap} s");
    assert!(report.steer_std > 0.0 && report.steer_std < 0.5, "{report:?}");
}
