//! The TORCS files pirl ships, built into the library: the six tracks of the paper, their
//! shared surfaces, and the SCR car with its category and the SCR server robot's setup.
//!
//! They are compiled in (from the workspace's `data/` folder) so that a `pirl` installed
//! anywhere races without a checkout beside it. Each file keeps its path under `data/`, so a
//! track's external entities (`../../../data/tracks/surfaces.xml`) resolve among the shipped
//! files as they would on disk.

use super::params::{self, ParamsError, Section};

/// Each shipped file: its path under `data/`, and its text.
const FILES: [(&str, &str); 10] = [
    (
        "tracks/road/g-track-1/g-track-1.xml",
        include_str!("../../../../data/tracks/road/g-track-1/g-track-1.xml"),
    ),
    (
        "tracks/road/aalborg/aalborg.xml",
        include_str!("../../../../data/tracks/road/aalborg/aalborg.xml"),
    ),
    (
        "tracks/road/g-track-2/g-track-2.xml",
        include_str!("../../../../data/tracks/road/g-track-2/g-track-2.xml"),
    ),
    (
        "tracks/road/eroad/eroad.xml",
        include_str!("../../../../data/tracks/road/eroad/eroad.xml"),
    ),
    (
        "tracks/road/alpine-2/alpine-2.xml",
        include_str!("../../../../data/tracks/road/alpine-2/alpine-2.xml"),
    ),
    (
        "tracks/road/ruudskogen/ruudskogen.xml",
        include_str!("../../../../data/tracks/road/ruudskogen/ruudskogen.xml"),
    ),
    (
        "data/tracks/surfaces.xml",
        include_str!("../../../../data/data/tracks/surfaces.xml"),
    ),
    (
        "categories/trb1.xml",
        include_str!("../../../../data/categories/trb1.xml"),
    ),
    (
        "cars/car1-trb1/car1-trb1.xml",
        include_str!("../../../../data/cars/car1-trb1/car1-trb1.xml"),
    ),
    (
        "cars/car1-trb1/scr-server-setup.xml",
        include_str!("../../../../data/cars/car1-trb1/scr-server-setup.xml"),
    ),
];

/// The shipped SCR car's layers, each read over the one before: its category, its own file,
/// and the SCR server robot's setup.
pub const SCR_CAR: [&str; 3] = [
    "categories/trb1.xml",
    "cars/car1-trb1/car1-trb1.xml",
    "cars/car1-trb1/scr-server-setup.xml",
];

/// The text of the shipped file at `path` (under `data/`, with `/` separators).
pub fn text(path: &str) -> Option<&'static str> {
    FILES.iter().find(|(p, _)| *p == path).map(|(_, text)| *text)
}

/// The path of shipped track `name` (`g-track-1`, `aalborg`, …), if it is one.
pub fn track_path(name: &str) -> Option<&'static str> {
    FILES
        .iter()
        .map(|(p, _)| *p)
        .find(|p| p.starts_with("tracks/") && p.rsplit('/').next() == Some(&format!("{name}.xml")))
}

/// Reads the shipped parameter file at `path`, its external entities taken from the shipped
/// files beside it. Its messages name it `shipped:PATH`.
pub fn read(path: &str) -> Result<Section, ParamsError> {
    let shown = format!("shipped:{path}");
    let contents = text(path).ok_or_else(|| ParamsError::Value {
        path: shown.clone(),
        message: "pirl ships no such file".into(),
    })?;
    let dir = path.rsplit_once('/').map_or("", |(dir, _)| dir);
    params::read_text(contents, &shown, |file| {
        text(&joined(dir, file)).map(str::to_string)
    })
}

/// `file` (relative, with `..`) read from directory `dir`, as one path without `.` or `..`.
fn joined(dir: &str, file: &str) -> String {
    let mut parts: Vec<&str> = dir.split('/').filter(|p| !p.is_empty()).collect();
    for part in file.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop();
            }
            name => parts.push(name),
        }
    }
    parts.join("/")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tracks_surfaces_resolve_among_the_shipped_files() {
        assert_eq!(
            joined("tracks/road/aalborg", "../../../data/tracks/surfaces.xml"),
            "data/tracks/surfaces.xml"
        );
        let track = read("tracks/road/aalborg/aalborg.xml").unwrap();
        assert!(
            track.at("Surfaces/asphalt-lines").is_some(),
            "the shared surfaces are included"
        );
        assert!(
            track.at("Surfaces/asphalt-aa-bw1").is_some(),
            "and the track's own"
        );
    }

    #[test]
    fn every_shipped_track_is_found_by_its_name() {
        for name in super::super::SHIPPED_TRACKS {
            let path = track_path(name).unwrap();
            assert!(text(path).is_some(), "{name}");
        }
        assert_eq!(track_path("surfaces"), None);
        assert_eq!(track_path("nonexistent"), None);
    }
}
