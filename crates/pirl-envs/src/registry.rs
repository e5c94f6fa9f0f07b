use crate::classic::{Acrobot, CartPole, MountainCar, MountainCarContinuous, Pendulum};
use crate::racing::env::{Racing, RacingOptions};
use crate::racing::race_on;
use pirl_core::{Env, EnvFactory, TimeLimit};
use std::sync::Arc;
use thiserror::Error;

/// The ids [`make`] knows, with Gymnasium's step limits.
pub const ENV_IDS: &[(&str, usize)] = &[
    ("CartPole-v0", 200),
    ("CartPole-v1", 500),
    ("Acrobot-v1", 500),
    ("MountainCar-v0", 200),
    ("MountainCarContinuous-v0", 999),
    ("Pendulum-v1", 200),
    // Ten simulated minutes: three laps of any of the paper's tracks, and more.
    ("Racing-v0", 30_000),
];

/// The track `Racing-v0` races on unless told otherwise: CG Speedway number 1.
pub const DEFAULT_TRACK: &str = "g-track-1";

/// Options every environment takes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EnvOptions {
    /// Truncate episodes after this many steps instead of the id's own limit (the paper runs
    /// Acrobot-v1 for 200 steps).
    pub max_steps: Option<usize>,
    /// For `Racing-v0`: the track, by name or file (default [`DEFAULT_TRACK`]).
    pub track: Option<String>,
    /// For `Racing-v0`: whether the brake is an action besides steering and throttle (default
    /// yes).
    pub brake: Option<bool>,
    /// For `Racing-v0`: whether episodes start at random places along the track (default
    /// no: on the grid).
    pub random_start: Option<bool>,
    /// For `Racing-v0`: the laps of a race (default 3).
    pub laps: Option<usize>,
    /// For `Racing-v0`: the tyres' grip as a factor on the car's (default 1; see
    /// [`RacingOptions::grip`]).
    pub grip: Option<f64>,
}

/// Why an environment could not be specified.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
pub enum SpecError {
    /// The id is not registered.
    #[error(transparent)]
    Unknown(#[from] UnknownEnv),
    /// `Racing-v0`'s track or car could not be loaded.
    #[error("{0}")]
    Racing(String),
}

/// An id that is not registered.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("unknown environment `{id}`; known: {known}")]
pub struct UnknownEnv {
    /// The id asked for.
    pub id: String,
    /// The registered ids, comma-separated.
    pub known: String,
}

/// A registered environment with its options, checked: building it cannot fail, so it can be
/// built once per worker thread.
#[derive(Clone, Debug)]
pub struct EnvSpec {
    id: &'static str,
    max_steps: usize,
    /// For `Racing-v0`, a race to copy (the track and car are shared).
    race: Option<Arc<Racing>>,
}

impl EnvSpec {
    /// The spec of the environment registered as `id`, with its time limit (or
    /// `options.max_steps`).
    pub fn new(id: &str, options: &EnvOptions) -> Result<Self, SpecError> {
        let Some(&(id, limit)) = ENV_IDS.iter().find(|(known, _)| *known == id) else {
            return Err(UnknownEnv {
                id: id.to_string(),
                known: ENV_IDS.iter().map(|(id, _)| *id).collect::<Vec<_>>().join(", "),
            }
            .into());
        };
        let race = match id {
            "Racing-v0" => {
                let track = options.track.as_deref().unwrap_or(DEFAULT_TRACK);
                let racing = RacingOptions {
                    brake: options.brake.unwrap_or(true),
                    random_start: options.random_start.unwrap_or(false),
                    laps: options.laps.unwrap_or(3),
                    grip: options.grip.unwrap_or(1.0),
                    ..RacingOptions::default()
                };
                let race = race_on(track, racing).map_err(|e| SpecError::Racing(e.to_string()))?;
                Some(Arc::new(race))
            }
            _ => None,
        };
        // A race's limit counts the steps after the green light, as TORCS's time caps do.
        let countdown = race.as_ref().map_or(0, |r| r.countdown_steps());
        Ok(Self {
            id,
            max_steps: options.max_steps.unwrap_or(limit) + countdown,
            race,
        })
    }

    /// The registry id.
    pub fn id(&self) -> &'static str {
        self.id
    }

    /// For `Racing-v0`, a fresh race in its time limit, as [`EnvFactory::make`] makes it but
    /// with the race itself reachable (its readings, its record); `None` for other ids.
    pub fn make_race(&self) -> Option<TimeLimit<Racing>> {
        let race = self.race.as_deref()?;
        Some(TimeLimit::new(race.clone(), self.max_steps).named(self.id))
    }
}

/// A registry entry is a source of its environments: each made in a `TimeLimit` at its step
/// limit, named by its id.
impl EnvFactory for EnvSpec {
    fn id(&self) -> &str {
        self.id
    }

    /// The step limit episodes are truncated at.
    fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// The highest return any policy can reach, where one is reached in practice: CartPole's
    /// +1 for each step survived, up to the step limit. `None` where the bound (0 for
    /// Acrobot's and MountainCar's -1 per step) is out of reach.
    fn max_return(&self) -> Option<f64> {
        self.id.starts_with("CartPole").then_some(self.max_steps as f64)
    }

    /// A fresh environment, before its first reset.
    fn make(&self) -> Box<dyn Env> {
        if let Some(race) = self.make_race() {
            return Box::new(race);
        }
        let limited = |env: Box<dyn Env>| -> Box<dyn Env> {
            Box::new(TimeLimit::new(env, self.max_steps).named(self.id))
        };
        match self.id.split('-').next() {
            Some("CartPole") => limited(Box::<CartPole>::default()),
            Some("Acrobot") => limited(Box::<Acrobot>::default()),
            Some("MountainCar") => limited(Box::<MountainCar>::default()),
            Some("MountainCarContinuous") => limited(Box::<MountainCarContinuous>::default()),
            _ => limited(Box::<Pendulum>::default()),
        }
    }
}

/// The environment registered as `id`, with its time limit (or `options.max_steps`).
pub fn make(id: &str, options: &EnvOptions) -> Result<Box<dyn Env>, SpecError> {
    EnvSpec::new(id, options).map(|spec| spec.make())
}
