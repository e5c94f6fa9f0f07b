//! Fuzzing the SCR codec both ways: random bytes, soups of the protocol's own words, and real
//! messages (a race's sensors, actions, handshakes) mangled by a few byte edits. Nothing may
//! panic; whatever parses as an action must leave controls within their ranges.
//!
//! The test command runs a fixed budget on a fixed seed (`pirl_fuzz::budget`). To fuzz
//! longer, on fresh inputs: `PROPTEST_CASES=200000 cargo test --release -p pirl-scr --test fuzz`.
//! A failing input is kept by proptest in `fuzz.proptest-regressions` and replayed first by
//! every later run.

use pirl_envs::racing::sensors::{Readings, DEFAULT_TRACK_ANGLES};
use pirl_scr::codec::{
    encode_action, encode_init, encode_server, parse_client, parse_server, ClientMessage, ScrAction,
    ServerMessage,
};
use proptest::prelude::*;

const WORDS: &[&str] = &[
    "(",
    ")",
    " ",
    "SCR",
    "SCRX",
    "init",
    "accel",
    "brake",
    "gear",
    "steer",
    "clutch",
    "focus",
    "meta",
    "angle",
    "track",
    "rpm",
    "speedX",
    "0",
    "1",
    "-1",
    "0.5",
    "1e308",
    "1e400",
    "nan",
    "inf",
    "-0",
    "***identified***",
    "***shutdown***",
    "***restart***",
    "\0",
    "\u{e9}",
    "((",
    "))",
];

fn soup() -> impl Strategy<Value = Vec<u8>> {
    prop::collection::vec(prop::sample::select(WORDS), 0..200).prop_map(|w| w.concat().into_bytes())
}

/// The messages a race exchanges: sensors, actions, a handshake, the control words.
fn real_messages() -> Vec<Vec<u8>> {
    let mut readings = Readings {
        rpm: 5234.5,
        cur_lap_time: 12.34,
        track_pos: -0.25,
        ..Readings::default()
    };
    readings.track = DEFAULT_TRACK_ANGLES.map(|a| a.abs() + 1.0);
    let action = ScrAction {
        accel: 0.75,
        steer: -0.1,
        gear: 3,
        focus: Some(10.0),
        ..ScrAction::default()
    };
    vec![
        encode_server(&ServerMessage::Sensors(Box::new(readings))).into_bytes(),
        encode_action(&action).into_bytes(),
        encode_init("SCR", &DEFAULT_TRACK_ANGLES).into_bytes(),
        encode_server(&ServerMessage::Restart).into_bytes(),
    ]
}

fn mangled() -> impl Strategy<Value = Vec<u8>> {
    let edit = (any::<prop::sample::Index>(), any::<u8>(), 0..3u8);
    (
        prop::sample::select(real_messages()),
        prop::collection::vec(edit, 1..8),
    )
        .prop_map(|(mut bytes, edits)| {
            for (at, byte, kind) in edits {
                let i = at.index(bytes.len() + 1);
                match kind {
                    0 if i < bytes.len() => bytes[i] = byte,
                    1 if i < bytes.len() => {
                        bytes.remove(i);
                    }
                    _ => bytes.insert(i, byte),
                }
            }
            bytes
        })
}

fn exercise(bytes: &[u8]) -> Result<(), TestCaseError> {
    let _ = parse_server(bytes);
    if let Ok(ClientMessage::Action(fields)) = parse_client(bytes, "SCR") {
        let mut action = ScrAction::default();
        action.update(&fields);
        let controls = action.controls();
        prop_assert!((0.0..=1.0).contains(&controls.accel) && (0.0..=1.0).contains(&controls.brake));
        prop_assert!((-1.0..=1.0).contains(&controls.steer), "{:?}", controls);
    }
    Ok(())
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(20000, 1))]

    #[test]
    fn random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..1200)) {
        exercise(&bytes)?;
    }

    #[test]
    fn soups_of_the_protocol_s_words(bytes in soup()) {
        exercise(&bytes)?;
    }

    #[test]
    fn a_race_s_messages_mangled(bytes in mangled()) {
        exercise(&bytes)?;
    }
}
