//! Lift and project from code: the one-line bang-bang program on MountainCarContinuous-v0's
//! velocity, improved by a TD3 residual on it and projected back onto the continuous-control
//! sketch.
//!
//! `cargo run --release -p pirl-propel --example mountain_car -- 3 10000` runs 3 rounds with
//! lifts of 10,000 steps and the projection `pirl propel` runs there (from a mean return of
//! about 92 to about 94.5); with no arguments it runs one short round on a smoke budget, as
//! the tests do.

use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{parse_program, Sketch, Style};
use pirl_ndps::paper::{self, ClassicFitter};
use pirl_neural::OracleConfig;
use pirl_propel::{Propel, PropelConfig};
use std::ops::ControlFlow;
use std::sync::Arc;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<usize>());
    let rounds = args.next().transpose()?.unwrap_or(1);
    let lift_steps = args.next().transpose()?.unwrap_or(1_500);
    let short = lift_steps < 10_000;

    let env = EnvSpec::new("MountainCarContinuous-v0", &EnvOptions::default())?;
    let start = parse_program("if hd(h_velocity) > 0 then 1.0 else -1.0")?;
    // The residual learns with the shipped TD3 configuration; the projection is NDPS over
    // the continuous-control sketch, fitted by Bayesian optimisation and least squares.
    let mut learner = OracleConfig::default_for(env.id())?;
    let projection = if short {
        learner.eval.every = 500;
        if let Some(td3) = learner.td3.as_mut() {
            td3.learning_starts = 500;
        }
        pirl_ndps::SearchConfig {
            sketch: Sketch::control().with_max_size(16).with_max_ifs(1),
            ..paper::classic_smoke(ClassicFitter::Bayes, 0)
        }
    } else {
        paper::classic(ClassicFitter::Bayes, Sketch::control(), 0)
    };
    let config = PropelConfig {
        lift_steps,
        ..PropelConfig::new(learner, projection, rounds, 0)
    };
    let done = Propel::new(config)
        .with_hook(|state| {
            let round = state.rounds.last().expect("the start is a round");
            println!(
                "round {}: {:.2} (best {:.2})",
                round.round, round.reward, round.best_reward
            );
            Ok(ControlFlow::Continue(()))
        })
        .run(Arc::new(env), start, None)?;
    println!("{}", done.state.best.to_text(Style::Paper).trim_end());
    Ok(())
}
