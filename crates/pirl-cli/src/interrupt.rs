//! Ctrl-C, for every command: the first asks every long computation to stop at its next safe
//! point (`pirl_core::stop`) and cancels the solver checks under way (`pirl_smt::interrupt`);
//! a run that has not stopped within [`GRACE`] ends with exit code 130 all the same (once any
//! checkpoint it is writing is whole), as does a second Ctrl-C at once. What runs keep is written atomically at their safe points
//! (checkpoints, finished stages), so an ending at any moment leaves results that resume.

use anyhow::Context;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// How long a run may take to reach its next safe point after Ctrl-C.
pub const GRACE: Duration = Duration::from_millis(1500);

/// How long, past the grace, a run that is writing a checkpoint may take to finish writing it.
pub const HOLD_LIMIT: Duration = Duration::from_secs(30);

/// Exit code of a run ended by Ctrl-C, as a shell reports SIGINT.
pub const EXIT_CODE: i32 = 130;

/// Installs the Ctrl-C handler; called once, before any command runs.
pub fn install() -> anyhow::Result<()> {
    let seen = AtomicBool::new(false);
    ctrlc::set_handler(move || {
        if seen.swap(true, Ordering::SeqCst) {
            end_now();
        }
        eprintln!("\nstopping at the next safe point (Ctrl-C again to quit now)");
        pirl_core::stop::request();
        pirl_smt::interrupt();
        std::thread::spawn(|| {
            std::thread::sleep(GRACE);
            // A checkpoint being written is let finish (`pirl_core::stop::hold`), for a while.
            let waited = std::time::Instant::now();
            while pirl_core::stop::held() && waited.elapsed() < HOLD_LIMIT {
                std::thread::sleep(Duration::from_millis(10));
            }
            end_now();
        });
    })
    .context("installing the Ctrl-C handler")
}

/// Ends the process with [`EXIT_CODE`] without unwinding or destructors: other threads may be
/// inside Z3, whose static destructors must not run under them.
fn end_now() -> ! {
    use std::io::Write as _;
    let _ = std::io::stderr().flush();
    // SAFETY: `_exit` ends the process at once; nothing is read or written after it.
    unsafe { libc::_exit(EXIT_CODE) }
}

/// Whether a stop was asked for.
pub fn requested() -> bool {
    pirl_core::stop::requested()
}
