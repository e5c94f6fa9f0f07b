//! The Simulated Car Racing (SCR) championship's UDP protocol, both ways.
//!
//! SCR is how TORCS agents are driven today: a patched TORCS serves each car on a UDP port, a
//! client shakes hands with `SCR(init …)` and then answers every sensor message with an action.
//! This crate speaks it so that pirl's simulator can stand in for a patched TORCS
//! ([`server::Server`]: headless and as fast as the client answers), and so that pirl's
//! programs and oracles can drive any SCR server ([`client::Client`]).
//!
//! - [`codec`]: the text messages, encoded and parsed, exactly round-tripping.
//! - [`server`]: one car of `Racing-v0` served on a UDP port.
//! - [`client`]: a connection to an SCR server, with retries and timeouts.

pub mod client;
pub mod codec;
pub mod server;
mod socket;

use thiserror::Error;

/// What can go wrong on the wire.
#[derive(Debug, Error)]
pub enum ScrError {
    /// A socket could not be opened or used.
    #[error("{what}: {source}")]
    Io {
        /// What was being done.
        what: String,
        /// The system's reason.
        source: std::io::Error,
    },
    /// No server answered the handshake in time.
    #[error("no SCR server answered at {0} within {1:.1} s")]
    NoServer(String, f64),
    /// The server stopped answering in the middle of a race.
    #[error("the SCR server at {0} has been silent for {1:.1} s")]
    Silent(String, f64),
    /// The run was interrupted.
    #[error("interrupted")]
    Interrupted,
}

fn io(what: impl Into<String>) -> impl FnOnce(std::io::Error) -> ScrError {
    let what = what.into();
    move |source| ScrError::Io { what, source }
}
