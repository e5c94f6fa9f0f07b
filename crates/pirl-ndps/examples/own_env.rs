//! A program search on an environment and an oracle of one's own, both written here.
//!
//! The environment is a room with a heater: each step the room loses heat to the 5 °C outside
//! and gains 1 °C while the heater is on; the reward is minus the distance from 20 °C. The
//! oracle is a plain closure, a thermostat written by hand. NDPS imitates it with the classic
//! sketch's `if`s over the discrete actions and returns a program anyone can read.
//!
//! ```sh
//! cargo run --release -p pirl-ndps --example own_env
//! ```

use pirl_core::{
    env_factory, rollout, Action, ActionSpace, BoxSpace, Env, EnvError, EnvFactory, History, Policy,
    ReturnStats, SplitMix64, Step,
};
use pirl_lang::{ProgramPolicy, Sketch, Style};
use pirl_ndps::{MaxSmtFitter, MaxSmtOptions, MeanReturn, Runner, SearchConfig, StopReason, Weighting};
use std::ops::ControlFlow;

/// The room: its temperature, and the generator of its starting temperatures.
struct Room {
    temperature: f64,
    rng: SplitMix64,
    observations: BoxSpace,
    actions: ActionSpace,
}

impl Room {
    const OUTSIDE: f64 = 5.0;
    const LOSS: f64 = 0.05;
    const HEATER: f64 = 1.0;
    const TARGET: f64 = 20.0;

    fn new() -> Self {
        Self {
            temperature: Self::TARGET,
            rng: SplitMix64::new(0),
            observations: BoxSpace::new(["temperature"], vec![-50.0], vec![50.0]).expect("one channel"),
            actions: ActionSpace::discrete(["off", "heat"]).expect("two actions"),
        }
    }
}

impl Env for Room {
    fn id(&self) -> &str {
        "Room"
    }

    fn observation_space(&self) -> &BoxSpace {
        &self.observations
    }

    fn action_space(&self) -> &ActionSpace {
        &self.actions
    }

    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
        if let Some(seed) = seed {
            self.rng = SplitMix64::new(seed);
        }
        self.temperature = 10.0 + 15.0 * self.rng.next_f64();
        observation[0] = self.temperature;
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let heat = match action {
            Action::Discrete(a @ 0..=1) => *a as f64,
            _ => {
                return Err(EnvError::InvalidAction {
                    env: self.id().into(),
                    action: action.clone(),
                })
            }
        };
        self.temperature += Self::LOSS * (Self::OUTSIDE - self.temperature) + Self::HEATER * heat;
        observation[0] = self.temperature;
        Ok(Step {
            reward: -(self.temperature - Self::TARGET).abs(),
            terminated: false,
            truncated: false,
        })
    }
}

/// The hand-written thermostat: heat while the room is below 20 °C.
fn thermostat(history: &History) -> Action {
    Action::Discrete(usize::from(history.latest()[0] < Room::TARGET))
}

/// The thermostat as a policy, to measure its return beside the program's.
#[derive(Clone)]
struct Thermostat;

impl Policy for Thermostat {
    fn window(&self) -> usize {
        1
    }

    fn act(&mut self, history: &History) -> Action {
        thermostat(history)
    }
}

/// Searches a program for the room, and returns it with its mean return and the
/// thermostat's over the same 100 unseen episodes.
fn run() -> (String, StopReason, f64, f64) {
    let rooms = env_factory("Room-v0", 200, Room::new);
    let config = SearchConfig {
        sketch: Sketch::classic().with_max_ifs(1),
        window: 5,
        capacity: 5_000,
        create_episodes: 5,
        update_episodes: 2,
        reward_episodes: 20,
        initial_templates: 20,
        initial_simulated: 10,
        pool_size: 20,
        simulated_per_iteration: 5,
        max_iterations: 3,
        patience: 1,
        fitter: std::sync::Arc::new(MaxSmtFitter {
            options: MaxSmtOptions::default(),
            max_histories: 100,
            tolerance: 0.0,
        }),
        weighting: Weighting::Uniform,
        bound: 2.0,
        objective: std::sync::Arc::new(MeanReturn),
        ridge: 0.0,
        perturbations: Vec::new(),
        tuning: None,
        seed: 0,
    };
    let mut oracle = thermostat;
    let found = Runner::new(config)
        .with_hook(|step| {
            eprintln!(
                "iteration {}: reward {:.1}: {}",
                step.iteration, step.reward, step.program
            );
            ControlFlow::Continue(())
        })
        .run(&rooms, &mut oracle)
        .expect("the search runs");

    let env = rooms.make();
    let program = ProgramPolicy::new(&found.program, env.observation_space(), env.action_space())
        .expect("the program reads the room's sensor");
    let unseen = 1_000;
    let mean = |episodes: Vec<pirl_core::Episode>| ReturnStats::of(&episodes).expect("episodes").mean;
    let program_return = mean(rollout(|| rooms.make(), &program, 100, unseen).expect("runs"));
    let oracle_return = mean(rollout(|| rooms.make(), &Thermostat, 100, unseen).expect("runs"));
    (
        found.program.to_text(Style::Paper),
        found.stop,
        program_return,
        oracle_return,
    )
}

fn main() {
    let (program, stop, program_return, oracle_return) = run();
    println!("{program}");
    println!("the search ended: {stop}");
    println!(
        "mean return over 100 unseen episodes: program {program_return:.1}, thermostat {oracle_return:.1}"
    );
}

#[test]
fn the_search_finds_a_program_as_good_as_the_thermostat() {
    let (program, _, program_return, oracle_return) = run();
    assert!(
        program_return >= oracle_return - 0.05 * oracle_return.abs(),
        "{program}: {program_return} against the thermostat's {oracle_return}"
    );
    assert!(program.contains("h_temperature"), "{program}");
}
