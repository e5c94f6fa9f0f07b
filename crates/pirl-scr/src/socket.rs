//! A UDP socket that waits for the next datagram by spinning briefly before it sleeps.
//!
//! Across the loopback an answer usually comes within tens of microseconds, sooner than the
//! kernel can put a sleeping process to sleep and wake it again; looking for it without
//! sleeping first doubles the steps per second a client and the server reach together. After
//! `SPIN` the socket blocks as usual, so an idle side costs no CPU.

use std::io;
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

/// How long a wait looks for a datagram without sleeping.
const SPIN: Duration = Duration::from_micros(200);

/// A UDP socket and the blocking mode it was last put in.
pub(crate) struct Socket {
    pub(crate) udp: UdpSocket,
    nonblocking: bool,
    timeout: Option<Duration>,
}

impl Socket {
    pub(crate) fn new(udp: UdpSocket) -> Self {
        Self {
            udp,
            nonblocking: false,
            timeout: None,
        }
    }

    /// The next datagram, waiting at most about `wait` (`WouldBlock` or `TimedOut` after it).
    pub(crate) fn receive(&mut self, buffer: &mut [u8], wait: Duration) -> io::Result<(usize, SocketAddr)> {
        let spin_until = Instant::now() + SPIN.min(wait);
        self.set_nonblocking(true)?;
        loop {
            match self.udp.recv_from(buffer) {
                Err(e) if e.kind() == io::ErrorKind::WouldBlock && Instant::now() < spin_until => {
                    std::hint::spin_loop();
                }
                Err(e) if e.kind() == io::ErrorKind::WouldBlock => break,
                other => return other,
            }
        }
        self.set_nonblocking(false)?;
        let wait = wait.saturating_sub(SPIN).max(Duration::from_micros(1));
        if self.timeout != Some(wait) {
            self.udp.set_read_timeout(Some(wait))?;
            self.timeout = Some(wait);
        }
        self.udp.recv_from(buffer)
    }

    fn set_nonblocking(&mut self, on: bool) -> io::Result<()> {
        if self.nonblocking != on {
            self.udp.set_nonblocking(on)?;
            self.nonblocking = on;
        }
        Ok(())
    }
}

/// Errors that mean "nothing came", or that an earlier datagram bounced: try again.
pub(crate) fn transient(e: &io::Error) -> bool {
    use io::ErrorKind::*;
    matches!(
        e.kind(),
        WouldBlock | TimedOut | Interrupted | ConnectionRefused | ConnectionReset
    )
}
