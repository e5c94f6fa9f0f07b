//! Car racing on TORCS's tracks, observed through the SCR sensors: a fast stand-in for a
//! patched TORCS, built around its track and car files.
//!
//! - [`params`]: TORCS's parameter-file format.
//! - [`track`]: tracks, their geometry and the queries a car needs.
//! - [`car`]: the vehicle model and its parameters.
//! - [`suspension`]: the car's suspension and its body's heave, roll and pitch.
//! - [`sensors`]: the SCR sensor set and observation scaling.
//! - [`env`]: `Racing-v0`, the environment.
//! - [`driver`]: the reference driver.
//! - [`recording`]: recordings of races in real TORCS, and what races are compared by.
//!
//! The six tracks of the paper and the SCR car ship in the workspace's `data/` folder;
//! [`find_track`] also looks in an installed TORCS.

pub mod car;
pub mod driver;
pub mod env;
pub mod line;
pub mod params;
pub mod recording;
pub mod sensors;
pub mod suspension;
pub mod track;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use thiserror::Error;

/// The tracks of the paper, shipped in `data/`: the two it trains on, then the four transfer
/// tracks.
pub const SHIPPED_TRACKS: [&str; 6] = [
    "g-track-1",
    "aalborg",
    "g-track-2",
    "eroad",
    "alpine-2",
    "ruudskogen",
];

/// Why a race could not be set up.
#[derive(Debug, Error)]
pub enum SetupError {
    /// No track file by that name.
    #[error("no track `{0}`: give a track file, a shipped track (g-track-1, aalborg, g-track-2, eroad, alpine-2, ruudskogen) or one of an installed TORCS")]
    NoTrack(String),
    /// The track file is not a track.
    #[error(transparent)]
    Track(#[from] track::TrackError),
    /// The car file could not be read.
    #[error(transparent)]
    Car(#[from] params::ParamsError),
    /// The options are not valid.
    #[error(transparent)]
    Options(#[from] env::RacingError),
}

/// A race of the shipped SCR car on `track` (a name or a file; see [`find_track`]).
pub fn race_on(track: &str, options: env::RacingOptions) -> Result<env::Racing, SetupError> {
    let path = find_track(track).ok_or_else(|| SetupError::NoTrack(track.to_string()))?;
    let track = track::Track::load(&path)?;
    Ok(env::Racing::new(
        Arc::new(track),
        Arc::new(scr_car_spec()?),
        options,
    )?)
}

/// The folder of the data pirl ships (tracks, the SCR car).
pub fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data")
}

/// The file of track `name` (`g-track-1`, `aalborg`…): shipped with pirl, or in an installed
/// TORCS (`$TORCS_DATA`, then `/usr/share/games/torcs`), under any category; or `name` itself
/// if it is a path to a file.
pub fn find_track(name: &str) -> Option<PathBuf> {
    let as_path = Path::new(name);
    if as_path.is_file() {
        return Some(as_path.to_path_buf());
    }
    let mut roots = vec![data_dir()];
    if let Some(dir) = std::env::var_os("TORCS_DATA") {
        roots.push(PathBuf::from(dir));
    }
    roots.push(PathBuf::from("/usr/share/games/torcs"));
    for root in roots {
        for category in ["road", "oval", "dirt", "speedway"] {
            let file = root
                .join("tracks")
                .join(category)
                .join(name)
                .join(format!("{name}.xml"));
            if file.is_file() {
                return Some(file);
            }
        }
    }
    None
}

/// The shipped SCR car's file (TORCS's `car1-trb1`).
pub fn scr_car() -> PathBuf {
    data_dir().join("cars/car1-trb1/car1-trb1.xml")
}

/// The setup TORCS's SCR server robot races the SCR car with, which SCR clients drive.
pub fn scr_setup() -> PathBuf {
    data_dir().join("cars/car1-trb1/scr-server-setup.xml")
}

/// The SCR car as SCR clients drive it: its category's defaults, its own file, and the SCR
/// server robot's setup, each over the one before.
pub fn scr_car_spec() -> Result<car::CarSpec, params::ParamsError> {
    let category = data_dir().join("categories/trb1.xml");
    car::CarSpec::load_layers(&[&category, &scr_car(), &scr_setup()])
}
