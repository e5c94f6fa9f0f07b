//! One car of `Racing-v0` served over SCR's UDP protocol, as a patched TORCS serves it.
//!
//! The server waits for a handshake, answers `***identified***` and the first sensors, then
//! steps the race once for each action it receives, and sends the sensors after each step. A
//! client that stays silent for longer than the timeout gets the step anyway, with its last
//! action, as SCR's server does. `(meta 1)` restarts the race (`***restart***`, then a new
//! handshake, which, as in SCR's server, may come from any address: a restart ends the
//! client's session); the end of the race, or of `max_steps`, sends `***shutdown***`.
//!
//! Packets that are malformed, oversized, or from any address but the identified client's are
//! ignored and counted: they never stop, stall or take over a session.

use crate::codec::{self, ClientMessage, CodecError, ScrAction, ServerMessage, MAX_MESSAGE};
use crate::socket::{transient, Socket};
use crate::{io, ScrError};
use pirl_core::Env;
use pirl_envs::racing::env::{RaceRecord, Racing, CONTROL_HZ};
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

/// How the server behaves.
#[derive(Clone, Debug, PartialEq)]
pub struct ServerOptions {
    /// The id a handshake must share its first three characters with.
    pub id: String,
    /// How long it waits for an action before stepping with the last one (SCR's is 10 ms).
    pub timeout: Duration,
    /// Ends the race after this many steps (messages answered, the countdown's included), if
    /// given.
    pub max_steps: Option<usize>,
    /// Whether to pace the race at real time (50 steps a second) rather than the client's speed.
    pub realtime: bool,
    /// The race's seed.
    pub seed: u64,
}

impl Default for ServerOptions {
    fn default() -> Self {
        Self {
            id: "SCR".into(),
            timeout: Duration::from_millis(10),
            max_steps: None,
            realtime: false,
            seed: 0,
        }
    }
}

/// Packets ignored, by reason.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ignored {
    /// Not the protocol's syntax, or values that are not numbers.
    pub malformed: usize,
    /// Longer than the protocol's 1000 bytes.
    pub oversized: usize,
    /// From an address other than the identified client's.
    pub foreign: usize,
    /// Well formed but out of turn: an action before any handshake.
    pub unexpected: usize,
}

impl Ignored {
    /// All of them.
    pub fn total(&self) -> usize {
        self.malformed + self.oversized + self.foreign + self.unexpected
    }
}

/// What a served race came to.
#[derive(Clone, Debug, PartialEq)]
pub struct Served {
    /// The client that drove it.
    pub client: SocketAddr,
    /// The race's laps, distance and crash, as the simulator recorded them.
    pub record: RaceRecord,
    /// Steps taken in the last race (since the last restart).
    pub steps: usize,
    /// Steps taken with the last action because the client was silent.
    pub timeouts: usize,
    /// Races restarted by the client.
    pub restarts: usize,
    /// Packets ignored.
    pub ignored: Ignored,
}

/// A warning for the log: at most `WARNINGS_SHOWN` of each kind are passed on, all are counted.
pub const WARNINGS_SHOWN: usize = 5;

/// An SCR server for one car.
pub struct Server {
    socket: Socket,
    race: Racing,
    options: ServerOptions,
    ignored: Ignored,
    buffer: Vec<u8>,
}

/// How often a wait looks at its stop flag.
const POLL: Duration = Duration::from_millis(100);

/// How a wait for the client's action ended.
enum Answer {
    Action,
    Silent,
    Handshake([f64; 19]),
}

impl Server {
    /// A server for `race` on `address` (`127.0.0.1:3001`; port 0 picks a free one).
    pub fn bind(address: &str, race: Racing, options: ServerOptions) -> Result<Self, ScrError> {
        let socket = Socket::new(UdpSocket::bind(address).map_err(io(format!("binding {address}")))?);
        Ok(Self {
            socket,
            race,
            options,
            ignored: Ignored::default(),
            buffer: vec![0; MAX_MESSAGE + 1],
        })
    }

    /// The address it listens on.
    pub fn local_addr(&self) -> Result<SocketAddr, ScrError> {
        self.socket
            .udp
            .local_addr()
            .map_err(io("reading the server's address"))
    }

    /// Serves one race to its end: waits for a client, drives the race with its actions, and
    /// says `***shutdown***` when it is over. `stop` is polled a few times a second (Ctrl-C);
    /// `warn` hears about the first ignored packets of each kind.
    pub fn serve(&mut self, stop: &dyn Fn() -> bool, warn: &mut dyn FnMut(&str)) -> Result<Served, ScrError> {
        let mut restarts = 0;
        let mut timeouts = 0;
        let mut observation = vec![0.0; self.race.observation_space().dim()];
        let (mut client, mut angles) = self.await_handshake(stop, warn)?;
        'race: loop {
            self.race.set_track_angles(angles);
            self.race.reset(Some(self.options.seed), &mut observation);
            self.send(client, &ServerMessage::Identified)?;
            self.send_sensors(client)?;
            let mut action = ScrAction::default();
            let mut steps = 0;
            loop {
                let started = Instant::now();
                match self.await_action(client, &mut action, stop, warn)? {
                    Answer::Action => {}
                    Answer::Silent => timeouts += 1,
                    // The client missed `***identified***` and asks again: it is still its race.
                    Answer::Handshake(angles) => {
                        self.race.set_track_angles(angles);
                        self.send(client, &ServerMessage::Identified)?;
                        self.send_sensors(client)?;
                        continue;
                    }
                }
                if action.meta {
                    self.send(client, &ServerMessage::Restart)?;
                    restarts += 1;
                    (client, angles) = self.await_handshake(stop, warn)?;
                    continue 'race;
                }
                let done = match self.race.step_controls(&action.controls(), &mut observation) {
                    Ok(step) => step.done(),
                    Err(_) => true,
                };
                steps += 1;
                self.send_sensors(client)?;
                if done || self.options.max_steps.is_some_and(|max| steps >= max) {
                    self.send(client, &ServerMessage::Shutdown)?;
                    return Ok(Served {
                        client,
                        record: self.race.record().clone(),
                        steps,
                        timeouts,
                        restarts,
                        ignored: self.ignored,
                    });
                }
                if self.options.realtime {
                    let period = Duration::from_secs_f64(1.0 / CONTROL_HZ);
                    std::thread::sleep(period.saturating_sub(started.elapsed()));
                }
            }
        }
    }

    /// Waits, as long as it takes, for a handshake from anyone.
    fn await_handshake(
        &mut self,
        stop: &dyn Fn() -> bool,
        warn: &mut dyn FnMut(&str),
    ) -> Result<(SocketAddr, [f64; 19]), ScrError> {
        loop {
            let Some((len, from)) = self.receive(None, stop)? else {
                continue;
            };
            match codec::parse_client(&self.buffer[..len], &self.options.id) {
                Ok(ClientMessage::Init { angles, .. }) => return Ok((from, angles)),
                Ok(ClientMessage::Action(_)) => {
                    self.ignored.unexpected += 1;
                    if self.ignored.unexpected <= WARNINGS_SHOWN {
                        warn(&format!("ignored an action from {from} before any handshake"));
                    }
                }
                Err(e) => self.count(&e, from, warn),
            }
        }
    }

    /// Waits up to the timeout for the client's next action and takes it into `action`.
    fn await_action(
        &mut self,
        client: SocketAddr,
        action: &mut ScrAction,
        stop: &dyn Fn() -> bool,
        warn: &mut dyn FnMut(&str),
    ) -> Result<Answer, ScrError> {
        let deadline = Instant::now() + self.options.timeout;
        loop {
            let Some((len, from)) = self.receive(Some(deadline), stop)? else {
                return Ok(Answer::Silent);
            };
            if from != client {
                self.ignored.foreign += 1;
                if self.ignored.foreign <= WARNINGS_SHOWN {
                    warn(&format!("ignored a packet from {from}: the race is {client}'s"));
                }
                continue;
            }
            match codec::parse_client(&self.buffer[..len], &self.options.id) {
                Ok(ClientMessage::Action(fields)) => {
                    action.update(&fields);
                    return Ok(Answer::Action);
                }
                Ok(ClientMessage::Init { angles, .. }) => return Ok(Answer::Handshake(angles)),
                Err(e) => self.count(&e, from, warn),
            }
        }
    }

    fn count(&mut self, error: &CodecError, from: SocketAddr, warn: &mut dyn FnMut(&str)) {
        let counter = match error {
            CodecError::Oversized(_) => &mut self.ignored.oversized,
            _ => &mut self.ignored.malformed,
        };
        *counter += 1;
        if *counter <= WARNINGS_SHOWN {
            warn(&format!("ignored a packet from {from}: {error}"));
        }
    }

    /// The next datagram into the buffer, or `None` once `deadline` passes (or within one
    /// timeout after it).
    fn receive(
        &mut self,
        deadline: Option<Instant>,
        stop: &dyn Fn() -> bool,
    ) -> Result<Option<(usize, SocketAddr)>, ScrError> {
        let wait = match deadline {
            None => POLL,
            Some(_) => self.options.timeout.clamp(Duration::from_micros(100), POLL),
        };
        loop {
            if stop() {
                return Err(ScrError::Interrupted);
            }
            if deadline.is_some_and(|deadline| Instant::now() >= deadline) {
                return Ok(None);
            }
            match self.socket.receive(&mut self.buffer, wait) {
                Ok(got) => return Ok(Some(got)),
                Err(e) if transient(&e) => continue,
                Err(e) => return Err(io("receiving")(e)),
            }
        }
    }

    fn send_sensors(&self, client: SocketAddr) -> Result<(), ScrError> {
        self.send_text(client, &codec::encode_sensors(self.race.readings()))
    }

    fn send(&self, client: SocketAddr, message: &ServerMessage) -> Result<(), ScrError> {
        self.send_text(client, &codec::encode_server(message))
    }

    fn send_text(&self, client: SocketAddr, text: &str) -> Result<(), ScrError> {
        match self.socket.udp.send_to(text.as_bytes(), client) {
            Ok(_) => Ok(()),
            // A client that went away is a silent one, not a reason to stop the race.
            Err(e) if transient(&e) => Ok(()),
            Err(e) => Err(io(format!("sending to {client}"))(e)),
        }
    }
}
