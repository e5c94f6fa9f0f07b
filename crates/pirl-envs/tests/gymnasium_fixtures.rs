//! Replays trajectories recorded from Gymnasium 1.4.0 (scripts/gymnasium_fixtures.py): every
//! state, observation and reward within 1e-9 (below float32's precision, so a float32 state
//! must agree to the bit), every flag equal.

use pirl_core::{Action, Env};
use pirl_envs::classic::{Acrobot, CartPole, Classic, MountainCar, MountainCarContinuous, Pendulum, Physics};
use pirl_envs::{make, EnvOptions};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    id: String,
    episodes: Vec<Episode>,
}

#[derive(Deserialize)]
struct Episode {
    initial_state: Vec<f64>,
    initial_observation: Vec<f64>,
    steps: Vec<Step>,
}

#[derive(Deserialize)]
struct Step {
    action: serde_json::Value,
    state: Vec<f64>,
    observation: Vec<f64>,
    reward: f64,
    terminated: bool,
    truncated: bool,
}

fn fixture(id: &str) -> Fixture {
    let path = format!("{}/tests/fixtures/{id}.json", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn assert_close(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= 1e-9, "{what}: {got:?} vs {want:?}");
    }
}

/// An environment that can be put in a recorded state and whose state can be read.
trait Replayable: Env {
    fn put(&mut self, state: &[f64], observation: &mut [f64]);
    fn read(&self) -> Vec<f64>;
}

impl<P: Physics> Replayable for Classic<P>
where
    P::State: for<'a> TryFrom<&'a [f64]> + AsRef<[f64]>,
{
    fn put(&mut self, state: &[f64], observation: &mut [f64]) {
        let Ok(state) = P::State::try_from(state) else {
            panic!("a {} state has the fixture's length", P::NAME)
        };
        self.set_state(state, observation);
    }
    fn read(&self) -> Vec<f64> {
        self.state().as_ref().to_vec()
    }
}

fn replay(id: &str, mut inner: impl Replayable) {
    let fixture = fixture(id);
    assert_eq!(fixture.id, id);
    let limit = pirl_envs::ENV_IDS.iter().find(|(i, _)| *i == id).unwrap().1;
    let (mut terminations, mut truncations) = (0, 0);
    for (e, episode) in fixture.episodes.iter().enumerate() {
        let mut observation = vec![0.0; inner.observation_space().dim()];
        inner.put(&episode.initial_state, &mut observation);
        assert_close(&observation, &episode.initial_observation, "initial observation");
        for (t, step) in episode.steps.iter().enumerate() {
            let action = match &step.action {
                serde_json::Value::Array(values) => {
                    Action::Continuous(values.iter().map(|v| v.as_f64().unwrap()).collect())
                }
                value => Action::Discrete(value.as_u64().unwrap() as usize),
            };
            let result = inner.step(&action, &mut observation).unwrap();
            let at = format!("{id} episode {e} step {t}");
            assert_close(&inner.read(), &step.state, &format!("{at}: state"));
            assert_close(&observation, &step.observation, &format!("{at}: observation"));
            assert_close(&[result.reward], &[step.reward], &format!("{at}: reward"));
            assert_eq!(result.terminated, step.terminated, "{at}: terminated");
            // Truncation is the time limit's: it falls on the limit's step.
            assert_eq!(
                t + 1 == limit && !step.terminated,
                step.truncated,
                "{at}: truncated"
            );
        }
        let last = episode.steps.last().unwrap();
        terminations += usize::from(last.terminated);
        truncations += usize::from(last.truncated);
    }
    assert!(
        truncations > 0,
        "{id}: the fixture has an episode that ends by truncation"
    );
    if id != "Pendulum-v1" {
        assert!(
            terminations > 0,
            "{id}: the fixture has an episode that ends by termination"
        );
    }
}

#[test]
fn cartpole_v0_matches_gymnasium() {
    replay("CartPole-v0", CartPole::new());
}

#[test]
fn cartpole_v1_matches_gymnasium() {
    replay("CartPole-v1", CartPole::new());
}

#[test]
fn acrobot_v1_matches_gymnasium() {
    replay("Acrobot-v1", Acrobot::new());
}

#[test]
fn mountain_car_v0_matches_gymnasium() {
    replay("MountainCar-v0", MountainCar::new());
}

#[test]
fn mountain_car_continuous_v0_matches_gymnasium() {
    replay("MountainCarContinuous-v0", MountainCarContinuous::new());
}

#[test]
fn pendulum_v1_matches_gymnasium() {
    replay("Pendulum-v1", Pendulum::new());
}

#[test]
fn registered_time_limits_truncate_where_gymnasium_does() {
    // Gymnasium's ids; `Racing-v0` is tested with the racing simulator.
    for (id, limit) in pirl_envs::ENV_IDS.iter().filter(|(id, _)| *id != "Racing-v0") {
        let mut env = make(id, &EnvOptions::default()).unwrap();
        assert_eq!(env.id(), *id);
        let mut observation = vec![0.0; env.observation_space().dim()];
        env.reset(Some(3), &mut observation);
        let action = match env.action_space() {
            pirl_core::ActionSpace::Discrete { .. } => Action::Discrete(1),
            pirl_core::ActionSpace::Continuous(_) => Action::Continuous(vec![0.0]),
        };
        let mut steps = 0;
        loop {
            let step = env.step(&action, &mut observation).unwrap();
            steps += 1;
            if step.done() {
                assert!(step.terminated || steps == *limit, "{id}");
                break;
            }
        }
    }
    let capped = make(
        "Acrobot-v1",
        &EnvOptions {
            max_steps: Some(200),
            ..EnvOptions::default()
        },
    )
    .unwrap();
    assert_eq!(capped.id(), "Acrobot-v1");
    let Err(unknown) = make("CartPole-v9", &EnvOptions::default()) else {
        panic!("CartPole-v9 is not registered")
    };
    assert!(
        unknown.to_string().contains("known: CartPole-v0, CartPole-v1"),
        "{unknown}"
    );
}
