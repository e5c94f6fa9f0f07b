//! The SCR text protocol: every message both ways, encoded and parsed.
//!
//! A message is a run of groups `(name v1 v2 …)`, except the client's handshake, which puts its
//! id before one group (`SCR(init a1 … a19)`), and the server's control strings
//! (`***identified***`, `***shutdown***`, `***restart***`). Numbers are written in the shortest
//! form that reads back to the same `f64`, so a message round-trips exactly (a sensor message
//! that would then exceed the protocol's 1000 bytes is written to fewer digits); any
//! decimal a C or Python client writes parses. Unknown groups are ignored, as SCR's servers and clients do; a
//! group that is not well formed, or a value that is not a finite number, makes the whole message
//! malformed, so that nothing half-read is ever acted on.

use pirl_envs::racing::car::Controls;
use pirl_envs::racing::sensors::Readings;
use std::fmt::Write;
use thiserror::Error;

/// The largest message either side sends or accepts (bytes): SCR's `UDP_MSGLEN`.
pub const MAX_MESSAGE: usize = 1000;
/// The angles SCR's servers use when a client's handshake names none (degrees).
pub const SCR_DEFAULT_ANGLES: [f64; 19] = [
    -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0,
];
/// How many opponents SCR reports, each as a distance (200 m when there is none).
pub const OPPONENTS: usize = 36;

/// Why a message could not be read.
#[derive(Debug, Error, PartialEq)]
pub enum CodecError {
    /// Not the protocol's syntax, or a value that is not a finite number.
    #[error("malformed at byte {at}: {reason}")]
    Malformed {
        /// Byte offset in the message.
        at: usize,
        /// What was wrong there.
        reason: String,
    },
    /// Well formed, but a group the message needs is missing or has the wrong number of values.
    #[error("{0}")]
    Incomplete(String),
    /// Longer than `MAX_MESSAGE` bytes.
    #[error("{0} bytes, more than the protocol's {MAX_MESSAGE}")]
    Oversized(usize),
    /// Not UTF-8 text.
    #[error("not text")]
    NotText,
}

/// What a client sends.
#[derive(Clone, Debug, PartialEq)]
pub enum ClientMessage {
    /// The handshake: the client's id and its 19 range-finder angles (degrees).
    Init {
        /// The id before the group (`SCR`, `championship2011`, …).
        id: String,
        /// The angles asked for; SCR's default when the handshake gives none.
        angles: [f64; 19],
    },
    /// The driver's commands; a group the client left out is `None`.
    Action(ActionFields),
}

/// The groups of an action message, each present or not.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ActionFields {
    /// `(accel v)`.
    pub accel: Option<f64>,
    /// `(brake v)`.
    pub brake: Option<f64>,
    /// `(gear v)`.
    pub gear: Option<f64>,
    /// `(steer v)`.
    pub steer: Option<f64>,
    /// `(clutch v)`.
    pub clutch: Option<f64>,
    /// `(focus v …)`: the first value is the direction; clients that send five send it first.
    pub focus: Option<f64>,
    /// `(meta v)`: 1 asks for the race to restart.
    pub meta: Option<f64>,
}

/// A driver's commands as the server holds them between messages, clipped to SCR's ranges.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScrAction {
    /// Throttle, 0 to 1.
    pub accel: f64,
    /// Brake, 0 to 1.
    pub brake: f64,
    /// Gear, -1 (reverse) to 6; 0 is neutral.
    pub gear: i32,
    /// Steering, -1 (full right) to 1 (full left).
    pub steer: f64,
    /// Clutch, 0 (engaged) to 1 (released).
    pub clutch: f64,
    /// The focus direction (degrees from the car's axis), if the client asked for one.
    pub focus: Option<f64>,
    /// Whether the client asks for a restart.
    pub meta: bool,
}

impl Default for ScrAction {
    /// What the server assumes before a client's first command: nothing pressed, first gear.
    fn default() -> Self {
        Self {
            accel: 0.0,
            brake: 0.0,
            gear: 1,
            steer: 0.0,
            clutch: 0.0,
            focus: None,
            meta: false,
        }
    }
}

impl ScrAction {
    /// The action that sends `controls`, in `gear` (SCR has no automatic gearbox: a client
    /// shifts).
    pub fn driving(controls: &Controls, gear: i32) -> Self {
        Self {
            accel: controls.accel,
            brake: controls.brake,
            gear,
            steer: controls.steer,
            clutch: controls.clutch,
            focus: controls.focus,
            meta: false,
        }
    }

    /// The simulator's controls for this action.
    pub fn controls(&self) -> Controls {
        Controls {
            steer: self.steer,
            accel: self.accel,
            brake: self.brake,
            gear: Some(self.gear),
            clutch: self.clutch,
            focus: self.focus,
        }
    }

    /// Takes the groups `fields` has, clipped to their ranges as SCR's server clips them; the
    /// others keep their values.
    pub fn update(&mut self, fields: &ActionFields) {
        if let Some(v) = fields.accel {
            self.accel = v.clamp(0.0, 1.0);
        }
        if let Some(v) = fields.brake {
            self.brake = v.clamp(0.0, 1.0);
        }
        if let Some(v) = fields.gear {
            self.gear = v.round().clamp(-1.0, 6.0) as i32;
        }
        if let Some(v) = fields.steer {
            self.steer = v.clamp(-1.0, 1.0);
        }
        if let Some(v) = fields.clutch {
            self.clutch = v.clamp(0.0, 1.0);
        }
        if fields.focus.is_some() {
            self.focus = fields.focus;
        }
        // SCR's server reads `meta` into an integer, so `0.5` is 0 and `1.7` is 1.
        if let Some(v) = fields.meta {
            self.meta = v.trunc() == 1.0;
        }
    }
}

/// What a server sends.
#[derive(Clone, Debug, PartialEq)]
pub enum ServerMessage {
    /// `***identified***`: the handshake was accepted.
    Identified,
    /// `***shutdown***`: the race is over.
    Shutdown,
    /// `***restart***`: the race restarts; the client must shake hands again.
    Restart,
    /// Every sensor, in SCR units.
    Sensors(Box<Readings>),
}

const IDENTIFIED: &str = "***identified***";
const SHUTDOWN: &str = "***shutdown***";
const RESTART: &str = "***restart***";

/// The handshake `ID(init a1 … a19)`.
pub fn encode_init(id: &str, angles: &[f64; 19]) -> String {
    let mut out = format!("{id}(init");
    for &a in angles {
        out.push(' ');
        out.push_str(&number(a));
    }
    out.push(')');
    out
}

/// An action message with every group.
pub fn encode_action(action: &ScrAction) -> String {
    let mut out = format!(
        "(accel {})(brake {})(gear {})(steer {})(clutch {})",
        number(action.accel),
        number(action.brake),
        action.gear,
        number(action.steer),
        number(action.clutch)
    );
    if let Some(focus) = action.focus {
        let _ = write!(out, "(focus {})", number(focus));
    }
    let _ = write!(out, "(meta {})", u8::from(action.meta));
    out
}

/// A server message.
pub fn encode_server(message: &ServerMessage) -> String {
    match message {
        ServerMessage::Identified => IDENTIFIED.into(),
        ServerMessage::Shutdown => SHUTDOWN.into(),
        ServerMessage::Restart => RESTART.into(),
        ServerMessage::Sensors(readings) => encode_sensors(readings),
    }
}

/// Every SCR sensor, in the order SCR's server writes them, each value exact; if that would
/// not fit in `MAX_MESSAGE` bytes (SCR's C clients read no more), each value to 9 significant
/// digits, or to 6 (SCR's own server's precision) if even that is too long.
pub fn encode_sensors(r: &Readings) -> String {
    let mut text = sensors_text(r, None);
    for digits in [9, 6] {
        if text.len() <= MAX_MESSAGE {
            break;
        }
        text = sensors_text(r, Some(digits));
    }
    text
}

fn sensors_text(r: &Readings, digits: Option<usize>) -> String {
    let mut out = String::with_capacity(MAX_MESSAGE + 200);
    let mut group = |name: &str, values: &[f64]| {
        out.push('(');
        out.push_str(name);
        for &v in values {
            let v = match digits {
                // Rounded through its decimal form, then written in the shortest form.
                Some(digits) => format!("{v:.*e}", digits - 1).parse().unwrap_or(v),
                None => v,
            };
            out.push(' ');
            write_number(&mut out, v);
        }
        out.push(')');
    };
    group("angle", &[r.angle]);
    group("curLapTime", &[r.cur_lap_time]);
    group("damage", &[r.damage]);
    group("distFromStart", &[r.dist_from_start]);
    group("distRaced", &[r.dist_raced]);
    group("fuel", &[r.fuel]);
    group("gear", &[r.gear]);
    group("lastLapTime", &[r.last_lap_time]);
    group("opponents", &[200.0; OPPONENTS]);
    group("racePos", &[r.race_pos]);
    group("rpm", &[r.rpm]);
    group("speedX", &[r.speed[0]]);
    group("speedY", &[r.speed[1]]);
    group("speedZ", &[r.speed[2]]);
    group("track", &r.track);
    group("trackPos", &[r.track_pos]);
    group("wheelSpinVel", &r.wheel_spin);
    group("z", &[r.z]);
    group("focus", &r.focus);
    out
}

/// Reads a client's message; `id` is the server's id, of which a handshake must share the first
/// three characters (as SCR's servers match it).
pub fn parse_client(bytes: &[u8], id: &str) -> Result<ClientMessage, CodecError> {
    let text = text(bytes)?;
    let body = text.trim_start();
    let offset = text.len() - body.len();
    if !body.starts_with('(') {
        let Some(open) = body.find('(') else {
            return Err(malformed(offset, "neither a handshake nor an action"));
        };
        let client_id = &body[..open];
        if prefix(client_id) != prefix(id) || client_id.chars().any(char::is_whitespace) {
            return Err(malformed(
                offset,
                format!("a handshake from id {client_id:?}, not {id:?}"),
            ));
        }
        let groups = groups(&body[open..], offset + open)?;
        let angles = match groups.iter().find(|(name, _)| *name == "init") {
            None => SCR_DEFAULT_ANGLES,
            Some((_, values)) => values
                .as_slice()
                .try_into()
                .map_err(|_| CodecError::Incomplete(format!("init names {} angles, not 19", values.len())))?,
        };
        return Ok(ClientMessage::Init {
            id: client_id.to_string(),
            angles,
        });
    }
    let mut fields = ActionFields::default();
    for (name, values) in groups(body, offset)? {
        let slot = match name {
            "accel" => &mut fields.accel,
            "brake" => &mut fields.brake,
            "gear" => &mut fields.gear,
            "steer" => &mut fields.steer,
            "clutch" => &mut fields.clutch,
            "focus" => &mut fields.focus,
            "meta" => &mut fields.meta,
            _ => continue,
        };
        let Some(&first) = values.first() else {
            return Err(CodecError::Incomplete(format!("({name}) has no value")));
        };
        *slot = Some(first);
    }
    Ok(ClientMessage::Action(fields))
}

/// Reads a server's message.
pub fn parse_server(bytes: &[u8]) -> Result<ServerMessage, CodecError> {
    let text = text(bytes)?;
    match text.trim() {
        IDENTIFIED => return Ok(ServerMessage::Identified),
        SHUTDOWN => return Ok(ServerMessage::Shutdown),
        RESTART => return Ok(ServerMessage::Restart),
        _ => {}
    }
    let groups = groups(text, 0)?;
    let find = |name: &str, count: usize| -> Result<&[f64], CodecError> {
        let (_, values) = groups
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| CodecError::Incomplete(format!("the sensors lack {name}")))?;
        if values.len() != count {
            return Err(CodecError::Incomplete(format!(
                "{name} has {} values, not {count}",
                values.len()
            )));
        }
        Ok(values)
    };
    let one = |name: &str| find(name, 1).map(|v| v[0]);
    let mut r = Readings {
        angle: one("angle")?,
        cur_lap_time: one("curLapTime")?,
        damage: one("damage")?,
        dist_from_start: one("distFromStart")?,
        dist_raced: one("distRaced")?,
        fuel: one("fuel")?,
        gear: one("gear")?,
        last_lap_time: one("lastLapTime")?,
        race_pos: one("racePos")?,
        rpm: one("rpm")?,
        speed: [one("speedX")?, one("speedY")?, one("speedZ")?],
        track_pos: one("trackPos")?,
        z: one("z")?,
        ..Readings::default()
    };
    r.track.copy_from_slice(find("track", 19)?);
    r.wheel_spin.copy_from_slice(find("wheelSpinVel", 4)?);
    // Servers that were not asked for a focus reading may leave it out.
    r.focus = match groups.iter().find(|(n, _)| *n == "focus") {
        None => [-1.0; 5],
        Some(_) => find("focus", 5)?.try_into().expect("five values"),
    };
    Ok(ServerMessage::Sensors(Box::new(r)))
}

/// `v` in few characters that read back exactly: plain, or with an exponent for the very large
/// and very small, which plain notation writes out in full.
fn number(v: f64) -> String {
    let mut out = String::new();
    write_number(&mut out, v);
    out
}

fn write_number(out: &mut String, v: f64) {
    let plain = v == 0.0 || (1e-5..1e16).contains(&v.abs());
    let _ = if plain {
        write!(out, "{v}")
    } else {
        write!(out, "{v:e}")
    };
}

fn text(bytes: &[u8]) -> Result<&str, CodecError> {
    if bytes.len() > MAX_MESSAGE {
        return Err(CodecError::Oversized(bytes.len()));
    }
    let text = std::str::from_utf8(bytes).map_err(|_| CodecError::NotText)?;
    // C clients send their buffer's terminating NUL.
    Ok(text.trim_end_matches('\0'))
}

fn prefix(id: &str) -> &str {
    let end = id.char_indices().nth(3).map_or(id.len(), |(i, _)| i);
    &id[..end]
}

fn malformed(at: usize, reason: impl Into<String>) -> CodecError {
    CodecError::Malformed {
        at,
        reason: reason.into(),
    }
}

/// The groups `(name v …)` of `text` (which starts at byte `base` of the message).
fn groups(text: &str, base: usize) -> Result<Vec<(&str, Vec<f64>)>, CodecError> {
    let mut found = Vec::new();
    let mut rest = text;
    loop {
        let trimmed = rest.trim_start();
        let at = base + text.len() - trimmed.len();
        if trimmed.is_empty() {
            return Ok(found);
        }
        let Some(inner) = trimmed.strip_prefix('(') else {
            return Err(malformed(at, "expected '('"));
        };
        let Some(close) = inner.find(')') else {
            return Err(malformed(at, "a group without its ')'"));
        };
        let body = &inner[..close];
        if body.contains('(') {
            return Err(malformed(at, "a '(' inside a group"));
        }
        let mut words = body.split_whitespace();
        let name = words.next().unwrap_or_default();
        let is_name = name.starts_with(|c: char| c.is_ascii_alphabetic())
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !is_name {
            return Err(malformed(at + 1, format!("not a group name: {name:?}")));
        }
        let mut values = Vec::new();
        for word in words {
            match word.parse::<f64>() {
                Ok(v) if v.is_finite() => values.push(v),
                _ => {
                    return Err(malformed(
                        at,
                        format!("({name} …): {word:?} is not a finite number"),
                    ))
                }
            }
        }
        found.push((name, values));
        rest = &inner[close + 1..];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_handshake_matches_on_the_first_three_characters() {
        let message = encode_init("SCR", &SCR_DEFAULT_ANGLES);
        assert!(matches!(
            parse_client(message.as_bytes(), "SCRbot"),
            Ok(ClientMessage::Init { ref id, .. }) if id == "SCR"
        ));
        assert!(parse_client(message.as_bytes(), "championship2011").is_err());
        // An init names all 19 angles; a handshake without one gets SCR's.
        assert_eq!(
            parse_client(b"SCR(init)", "SCR").map_err(|e| e.to_string()),
            Err("init names 0 angles, not 19".to_string())
        );
        assert_eq!(
            parse_client(b"SCR(version 2)", "SCR"),
            Ok(ClientMessage::Init {
                id: "SCR".into(),
                angles: SCR_DEFAULT_ANGLES
            })
        );
        assert!(matches!(
            parse_client(b"SCR", "SCR"),
            Err(CodecError::Malformed { .. })
        ));
    }

    #[test]
    fn actions_keep_what_a_message_leaves_out_and_clip_what_it_gives() {
        let mut action = ScrAction::default();
        let Ok(ClientMessage::Action(fields)) = parse_client(
            b"(accel 3)(steer -0.5)(gear 9)(unknown 1 2 3)(focus -90 -45 0 45 90)\0",
            "SCR",
        ) else {
            panic!("an action")
        };
        action.update(&fields);
        assert_eq!(action.accel, 1.0);
        assert_eq!(action.steer, -0.5);
        assert_eq!(action.gear, 6);
        assert_eq!(action.focus, Some(-90.0));
        assert_eq!(action.brake, 0.0);
    }

    #[test]
    fn malformed_messages_say_where() {
        for (text, at) in [
            ("(accel 1)(brake", 9),
            ("(accel nan)", 0),
            ("(accel 1) junk", 10),
            ("(ac(cel 1)", 0),
            ("( 1)", 1),
        ] {
            match parse_client(text.as_bytes(), "SCR") {
                Err(CodecError::Malformed { at: got, .. }) => assert_eq!(got, at, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
        assert_eq!(
            parse_client(&[b'('; 1001], "SCR"),
            Err(CodecError::Oversized(1001))
        );
        assert_eq!(parse_server(&[0xff, 0xfe]), Err(CodecError::NotText));
    }
}
