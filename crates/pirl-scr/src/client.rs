//! A connection to an SCR server: the handshake with retries, then sensors in and actions out.
//!
//! The socket is connected to the server's address, so datagrams from anywhere else never
//! reach the client. Messages that do not parse are skipped and counted.

use crate::codec::{self, ScrAction, ServerMessage, MAX_MESSAGE};
use crate::socket::{transient, Socket};
use crate::{io, ScrError};
use std::net::{ToSocketAddrs, UdpSocket};
use std::time::{Duration, Instant};

/// How often the handshake is repeated until the server answers (SCR's clients wait a second).
const HANDSHAKE_EVERY: Duration = Duration::from_secs(1);

/// A client of one SCR server.
pub struct Client {
    socket: Socket,
    server: String,
    id: String,
    angles: [f64; 19],
    /// How long the server may stay silent in a race before the client gives up.
    pub patience: Duration,
    /// Messages from the server that did not parse.
    pub ignored: usize,
    /// A message that arrived during the handshake, to hand out first.
    pending: Option<ServerMessage>,
    buffer: Vec<u8>,
}

impl Client {
    /// Opens a socket towards `server` (`host:port`) for a client called `id` whose range
    /// finders look at `angles` (degrees). Nothing is sent until `handshake`.
    pub fn new(server: &str, id: &str, angles: [f64; 19]) -> Result<Self, ScrError> {
        let address = server
            .to_socket_addrs()
            .map_err(io(format!("resolving {server}")))?
            .next()
            .ok_or_else(|| {
                io(format!("resolving {server}"))(std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    "no address",
                ))
            })?;
        let local = if address.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" };
        let udp = UdpSocket::bind(local).map_err(io("opening a UDP socket"))?;
        udp.connect(address).map_err(io(format!("addressing {server}")))?;
        Ok(Self {
            socket: Socket::new(udp),
            server: server.into(),
            id: id.into(),
            angles,
            patience: Duration::from_secs(10),
            ignored: 0,
            pending: None,
            buffer: vec![0; 64 * 1024],
        })
    }

    /// Shakes hands, repeating `ID(init …)` every second until the server says
    /// `***identified***` (or already sends sensors), for at most `wait`.
    pub fn handshake(&mut self, wait: Duration, stop: &dyn Fn() -> bool) -> Result<(), ScrError> {
        let give_up = Instant::now() + wait;
        let init = codec::encode_init(&self.id, &self.angles);
        loop {
            let now = Instant::now();
            if now >= give_up {
                return Err(ScrError::NoServer(self.server.clone(), wait.as_secs_f64()));
            }
            self.send_text(&init)?;
            let retry = (now + HANDSHAKE_EVERY).min(give_up);
            while let Some(message) = self.receive_until(retry, stop)? {
                match message {
                    ServerMessage::Identified => return Ok(()),
                    sensors @ ServerMessage::Sensors(_) => {
                        self.pending = Some(sensors);
                        return Ok(());
                    }
                    // Left over from an earlier race on this port: not an answer.
                    ServerMessage::Shutdown | ServerMessage::Restart => {}
                }
            }
        }
    }

    /// The server's next message; `ScrError::Silent` after `patience` without one.
    pub fn next(&mut self, stop: &dyn Fn() -> bool) -> Result<ServerMessage, ScrError> {
        if let Some(message) = self.pending.take() {
            return Ok(message);
        }
        let deadline = Instant::now() + self.patience;
        self.receive_until(deadline, stop)?
            .ok_or_else(|| ScrError::Silent(self.server.clone(), self.patience.as_secs_f64()))
    }

    /// Sends the driver's commands.
    pub fn send(&self, action: &ScrAction) -> Result<(), ScrError> {
        self.send_text(&codec::encode_action(action))
    }

    fn send_text(&self, text: &str) -> Result<(), ScrError> {
        debug_assert!(text.len() <= MAX_MESSAGE);
        match self.socket.udp.send(text.as_bytes()) {
            Ok(_) => Ok(()),
            // Nobody listening yet: the handshake's retries are for that.
            Err(e) if transient(&e) => Ok(()),
            Err(e) => Err(io(format!("sending to {}", self.server))(e)),
        }
    }

    /// The next message that parses, or `None` at `deadline`.
    fn receive_until(
        &mut self,
        deadline: Instant,
        stop: &dyn Fn() -> bool,
    ) -> Result<Option<ServerMessage>, ScrError> {
        loop {
            if stop() {
                return Err(ScrError::Interrupted);
            }
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Ok(None);
            }
            match self
                .socket
                .receive(&mut self.buffer, left.min(Duration::from_millis(100)))
            {
                Ok((len, _)) => match codec::parse_server(&self.buffer[..len]) {
                    Ok(message) => return Ok(Some(message)),
                    Err(_) => self.ignored += 1,
                },
                Err(e) if transient(&e) => continue,
                Err(e) => return Err(io(format!("receiving from {}", self.server))(e)),
            }
        }
    }
}
