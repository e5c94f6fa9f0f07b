//! A process-wide request to stop, as Ctrl-C makes it.
//!
//! A signal is addressed to the process, not to one run, so the request is process-wide too:
//! the binary's signal handler calls [`request`], and long computations in any crate (a search's
//! fits and simulations, a training loop) poll [`requested`] at their safe points and return
//! what they have. Libraries never call [`request`] themselves.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Asks every long computation of the process to stop at its next safe point.
pub fn request() {
    REQUESTED.store(true, Ordering::SeqCst);
}

/// Whether a stop was asked for.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::SeqCst)
}
