//! What pirl offers, as data: its environments, each environment's sensors with their ranges
//! and meanings, and the tracks it ships. `pirl envs`, `pirl sensors` and `pirl tracks` print
//! these.

use crate::racing::sensors::{sensor, Units};
use crate::racing::{find_track, SetupError, SHIPPED_TRACKS};
use crate::registry::{EnvOptions, EnvSpec, SpecError, ENV_IDS};
use pirl_core::{ActionSpace, EnvFactory};
use serde::Serialize;

/// One registered environment.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EnvEntry {
    /// Its id, as [`crate::make`] takes it.
    pub id: &'static str,
    /// What it is.
    pub summary: &'static str,
    /// Steps after which an episode is truncated.
    pub max_steps: usize,
    /// The observation's channels.
    pub observations: usize,
    /// What a policy does.
    pub actions: ActionSpace,
}

/// One channel of an environment's observation, as a program names it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SensorEntry {
    /// The name a program reads it by (`h_trackPos`, `peek(h_x, -1)` read `trackPos` and `x`).
    pub name: String,
    /// The lowest reading, where there is one.
    pub low: Option<f64>,
    /// The highest reading, where there is one.
    pub high: Option<f64>,
    /// What it measures, in the units it is read in.
    pub meaning: String,
}

/// One track pirl ships.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrackEntry {
    /// Its name, as `--track` takes it.
    pub name: &'static str,
    /// Its title in its file.
    pub title: String,
    /// Its length along the centre line, in metres.
    pub length_m: f64,
    /// Its width, in metres.
    pub width_m: f64,
    /// `training` for the paper's two training tracks, `transfer` for the four others.
    pub role: &'static str,
}

/// Every registered environment.
pub fn envs() -> Vec<EnvEntry> {
    ENV_IDS
        .iter()
        .map(|&(id, _)| {
            let spec = EnvSpec::new(id, &EnvOptions::default()).expect("registered ids build");
            let env = spec.make();
            EnvEntry {
                id,
                summary: summary(id),
                max_steps: spec.max_steps(),
                observations: env.observation_space().dim(),
                actions: env.action_space().clone(),
            }
        })
        .collect()
}

/// The observation channels of environment `id`, with their default options.
pub fn sensors(id: &str) -> Result<Vec<SensorEntry>, SpecError> {
    let env = EnvSpec::new(id, &EnvOptions::default())?.make();
    let space = env.observation_space();
    let finite = |v: f64| v.is_finite().then_some(v);
    Ok(space
        .names()
        .iter()
        .zip(space.low().iter().zip(space.high()))
        .map(|(name, (&low, &high))| SensorEntry {
            name: name.clone(),
            low: finite(low),
            high: finite(high),
            meaning: meaning(id, name),
        })
        .collect())
}

/// The tracks pirl ships, the paper's two training tracks first.
pub fn tracks() -> Result<Vec<TrackEntry>, SetupError> {
    SHIPPED_TRACKS
        .iter()
        .enumerate()
        .map(|(i, &name)| {
            let track = find_track(name)
                .ok_or_else(|| SetupError::NoTrack(name.to_string()))?
                .load()?;
            Ok(TrackEntry {
                name,
                title: track.name.clone(),
                length_m: pirl_core::rounded(track.length, 2),
                width_m: pirl_core::rounded(track.width, 2),
                role: if i < 2 { "training" } else { "transfer" },
            })
        })
        .collect()
}

fn summary(id: &str) -> &'static str {
    match id.split('-').next() {
        Some("CartPole") => "keep a pole upright on a cart by pushing it left or right",
        Some("Acrobot") => "swing a two-link pendulum's tip above the bar",
        Some("MountainCar") => "drive an underpowered car up a hill by rocking it",
        Some("MountainCarContinuous") => {
            "drive an underpowered car up a hill with a continuous, costly throttle"
        }
        Some("Pendulum") => "swing a pendulum up and hold it with a bounded torque",
        _ => "race the SCR car on a TORCS track, through the SCR sensors",
    }
}

/// What channel `name` of `id` measures.
fn meaning(id: &str, name: &str) -> String {
    let classic = match (id.split('-').next().unwrap_or(id), name) {
        (_, "x") => "cart position (m)",
        (_, "x_dot") => "cart velocity (m/s)",
        (_, "theta") => "pole angle from upright (rad)",
        ("CartPole", "theta_dot") => "pole's angular velocity (rad/s)",
        (_, "cos1" | "sin1") => "cosine or sine of the first link's angle",
        (_, "cos2" | "sin2") => "cosine or sine of the second link's angle, relative to the first",
        (_, "dtheta1" | "dtheta2") => "the link's angular velocity (rad/s)",
        ("MountainCar" | "MountainCarContinuous", "position") => "car position along the valley",
        ("MountainCar" | "MountainCarContinuous", "velocity") => "car velocity",
        (_, "cos_theta" | "sin_theta") => "cosine or sine of the pendulum's angle from upright",
        ("Pendulum", "theta_dot") => "pendulum's angular velocity (rad/s)",
        _ => "",
    };
    if !classic.is_empty() || id != "Racing-v0" {
        return classic.to_string();
    }
    // A racing channel is its SCR sensor's, or one of a vector's (`track_9`).
    let sensor_name = match sensor(name) {
        Some(_) => name,
        None => name.rsplit_once('_').map_or(name, |(base, _)| base),
    };
    racing_meaning(sensor_name, Units::GymTorcs).to_string()
}

/// What SCR sensor `name` measures, in `units`.
pub fn racing_meaning(name: &str, units: Units) -> &'static str {
    let gym = units == Units::GymTorcs;
    match (sensor(name).map(|(n, _)| n).unwrap_or(name), gym) {
        ("angle", true) => "track direction minus car heading, / π: in (-1, 1]",
        ("angle", false) => "track direction minus car heading (rad), in (-π, π]",
        ("curLapTime" | "lastLapTime", _) => "seconds",
        ("damage", _) => "damage points",
        ("distFromStart" | "distRaced", _) => "metres along the track",
        ("focus", true) => {
            "5 range finders 1° apart around the focus direction, / 200; -0.005 unless asked for"
        }
        ("focus", false) => "5 range finders 1° apart around the focus direction (m); -1 unless asked for",
        ("fuel", _) => "litres",
        ("gear", _) => "the engaged gear, -1 (reverse) to 6",
        ("opponents", true) => "36 distances to opponents, / 200 (1 with no opponents)",
        ("opponents", false) => "36 distances to opponents (m), 200 with no opponents",
        ("racePos", _) => "position in the race",
        ("rpm", true) => "engine revolutions per minute / 10,000",
        ("rpm", false) => "engine revolutions per minute",
        ("speedX", true) => "forward speed (km/h) / 300",
        ("speedY", true) => "leftward speed (km/h) / 300",
        ("speedZ", true) => "upward speed (km/h) / 300",
        ("speedX", false) => "forward speed (km/h)",
        ("speedY", false) => "leftward speed (km/h)",
        ("speedZ", false) => "upward speed (km/h)",
        ("track", true) => "range finder to the track's edge / 200 (at most 1; -0.005 off the track)",
        ("track", false) => "range finder to the track's edge (m, at most 200; -1 off the track)",
        ("trackPos", _) => "0 on the axis, +1 on the left edge, -1 on the right",
        ("wheelSpinVel", true) => {
            "a wheel's spin (rad/s) / 100: front right, front left, rear right, rear left"
        }
        ("wheelSpinVel", false) => "a wheel's spin (rad/s): front right, front left, rear right, rear left",
        ("z", _) => "height of the car's centre of gravity (m)",
        _ => "",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_env_and_channel_is_described() {
        let envs = envs();
        assert_eq!(envs.len(), ENV_IDS.len());
        for env in &envs {
            let channels = sensors(env.id).unwrap();
            assert_eq!(channels.len(), env.observations);
            for channel in channels {
                assert!(
                    !channel.meaning.is_empty(),
                    "{}: {} has no meaning",
                    env.id,
                    channel.name
                );
            }
        }
        let racing = sensors("Racing-v0").unwrap();
        let track_9 = racing.iter().find(|c| c.name == "track_9").unwrap();
        assert_eq!((track_9.low, track_9.high), (Some(-1.0 / 200.0), Some(1.0)));
        let speed = racing.iter().find(|c| c.name == "speedX").unwrap();
        assert_eq!((speed.low, speed.high), (None, None));
        assert!(matches!(sensors("Nope-v0"), Err(SpecError::Unknown(_))));
    }

    #[test]
    fn every_scr_sensor_has_a_meaning_in_both_units() {
        for (name, _) in crate::racing::sensors::SCR_SENSORS {
            for units in [Units::GymTorcs, Units::Scr] {
                assert!(!racing_meaning(name, units).is_empty(), "{name}");
            }
        }
    }

    #[test]
    fn the_six_tracks_are_listed() {
        let tracks = tracks().unwrap();
        assert_eq!(tracks.len(), 6);
        assert_eq!(tracks[0].title, "CG Speedway number 1");
        assert!(tracks.iter().all(|t| t.length_m > 1_000.0 && t.width_m > 5.0));
        assert_eq!(tracks.iter().filter(|t| t.role == "training").count(), 2);
    }
}
