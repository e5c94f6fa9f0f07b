//! A process-wide request to stop, as Ctrl-C makes it.
//!
//! A signal is addressed to the process, not to one run, so the request is process-wide too:
//! the binary's signal handler calls [`request`], and long computations in any crate (a search's
//! fits and simulations, a training loop) poll [`requested`] at their safe points and return
//! what they have. Libraries never call [`request`] themselves. A binary that ends a run which
//! did not stop in time waits first while any [`Hold`] is alive: writes that must land whole
//! (a checkpoint's two files) hold one.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);
static HOLDS: AtomicUsize = AtomicUsize::new(0);

/// A span of work that must not be cut short, such as writing a checkpoint's files: see
/// [`hold`] and [`held`].
#[derive(Debug)]
pub struct Hold(());

impl Drop for Hold {
    fn drop(&mut self) {
        HOLDS.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Marks work that must not be cut short until the returned guard is dropped.
pub fn hold() -> Hold {
    HOLDS.fetch_add(1, Ordering::SeqCst);
    Hold(())
}

/// Whether any [`Hold`] is alive.
pub fn held() -> bool {
    HOLDS.load(Ordering::SeqCst) > 0
}

/// Asks every long computation of the process to stop at its next safe point.
pub fn request() {
    REQUESTED.store(true, Ordering::SeqCst);
}

/// Withdraws a stop request once the computations it stopped have returned: for a front end
/// that runs again in the same process after a stop (a Python session after Ctrl-C).
pub fn clear() {
    REQUESTED.store(false, Ordering::SeqCst);
}

/// Whether a stop was asked for.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::SeqCst)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holds_are_counted_until_dropped() {
        assert!(!held());
        let outer = hold();
        let inner = hold();
        drop(outer);
        assert!(held());
        drop(inner);
        assert!(!held());
    }
}
