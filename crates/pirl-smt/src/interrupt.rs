//! Stopping Z3's checks from outside them, and keeping SIGINT the caller's.
//!
//! Z3 4.8 installs a SIGINT handler of its own around each check unless the check's `ctrl_c`
//! parameter is off, and chains those handlers through one global that concurrent checks
//! overwrite: after fits on several threads, a Ctrl-C could reach a handler whose check had
//! returned (a crash), or none of ours. Every check here turns `ctrl_c` off ([`no_ctrl_c`]), so
//! the signal stays the binary's; its handler asks the process to stop (`pirl_core::stop`) and
//! calls [`interrupt`], which cancels the checks under way. A context opened after the request
//! does no work ([`in_fresh_context`] says so), and callers report a check cut short as
//! interrupted rather than as the solver's answer.

use std::sync::Mutex;
use std::time::Duration;
use z3::{with_z3_config, Config, Context, Params};

/// The Z3 contexts in use, as the raw pointers `Z3_interrupt` takes.
static LIVE: Mutex<Vec<usize>> = Mutex::new(Vec::new());

/// How long [`interrupt`] keeps cancelling: a check that was about to start when it was called
/// is cancelled once it has.
const REPEAT_FOR: Duration = Duration::from_secs(2);
const REPEAT_EVERY: Duration = Duration::from_millis(20);

/// Cancels every Z3 check under way in the process, and those about to start, from any thread.
/// Call it after `pirl_core::stop::request`, which keeps new checks from starting.
pub fn interrupt() {
    interrupt_live();
    std::thread::spawn(|| {
        let rounds = REPEAT_FOR.as_millis() / REPEAT_EVERY.as_millis();
        for _ in 0..rounds {
            std::thread::sleep(REPEAT_EVERY);
            if !interrupt_live() {
                return;
            }
        }
    });
}

/// Interrupts the live contexts; whether there were any.
fn interrupt_live() -> bool {
    let live = LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    for &context in live.iter() {
        // SAFETY: a context is in `LIVE` only while `in_fresh_context` holds it open, and
        // removed (under this lock) before it is released; `Z3_interrupt` may be called from
        // any thread.
        if let Some(context) = std::ptr::NonNull::new(context as *mut z3_sys::_Z3_context) {
            unsafe { z3_sys::Z3_interrupt(context) };
        }
    }
    !live.is_empty()
}

/// Whether the process was asked to stop, so a check that ended may have been cut short.
pub(crate) fn stopped() -> bool {
    pirl_core::stop::requested()
}

/// Runs `f` in a fresh Z3 context that [`interrupt`] can reach; `None`, without running it,
/// once the process was asked to stop.
pub(crate) fn in_fresh_context<T: Send + Sync>(f: impl FnOnce() -> T + Send + Sync) -> Option<T> {
    if stopped() {
        return None;
    }
    with_z3_config(&Config::new(), || {
        let context = Context::thread_local().get_z3_context().as_ptr() as usize;
        let _registered = Registered::new(context);
        // Asked after registering: a request made before this line is seen here, one made after
        // it finds the context in `LIVE`.
        (!stopped()).then(f)
    })
}

/// Z3 parameters with Z3's own Ctrl-C handling off.
pub(crate) fn no_ctrl_c() -> Params {
    let mut params = Params::new();
    params.set_bool("ctrl_c", false);
    params
}

/// A context's place in `LIVE`, for as long as it is open.
struct Registered(usize);

impl Registered {
    fn new(context: usize) -> Self {
        LIVE.lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .push(context);
        Self(context)
    }
}

impl Drop for Registered {
    fn drop(&mut self) {
        let mut live = LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        if let Some(i) = live.iter().position(|&c| c == self.0) {
            live.swap_remove(i);
        }
    }
}
