//! Python's code inside pirl's long runs: its first exception kept and raised again, and
//! Ctrl-C, which reaches Python only on its main thread, watched for there while the run
//! goes on without the interpreter's lock.

use crate::errors::pirl_error;
use pirl_core::stop;
use pyo3::prelude::*;
use std::sync::{mpsc, Arc, Mutex};
use std::time::Duration;

/// The first Python exception raised inside a long run (by a Python environment, oracle or
/// hook), kept to be raised again once the run has stopped.
#[derive(Clone, Default)]
pub struct FirstError(Arc<Mutex<Option<PyErr>>>);

impl FirstError {
    /// Keeps `error` if it is the first, and asks the run to stop.
    pub fn keep(&self, error: PyErr) -> String {
        let message = Python::attach(|py| error.value(py).to_string());
        if let Ok(mut first) = self.0.lock() {
            first.get_or_insert(error);
        }
        stop::request();
        message
    }

    /// The exception kept, if any.
    pub fn take(&self) -> Option<PyErr> {
        self.0.lock().ok().and_then(|mut first| first.take())
    }
}

/// Runs `work` on a thread of its own without the interpreter's lock, while this thread
/// checks for signals every 100 ms: a `KeyboardInterrupt` asks the work to stop (through
/// `pirl_core::stop`, which pirl's long runs poll, and by cancelling Z3's checks under way)
/// and waits for it; the signal's exception comes back beside the work's result. The stop
/// request is withdrawn once the work has returned, so the session can run again.
pub fn run_watching_signals<T: Send>(
    py: Python<'_>,
    work: impl FnOnce() -> T + Send,
) -> PyResult<(T, Option<PyErr>)> {
    let (done, finished) = mpsc::channel();
    let (result, signal) = std::thread::scope(|scope| {
        scope.spawn(move || {
            let _ = done.send(work());
        });
        py.detach(move || {
            let mut signal = None;
            loop {
                match finished.recv_timeout(Duration::from_millis(100)) {
                    Ok(result) => return (Some(result), signal),
                    Err(mpsc::RecvTimeoutError::Disconnected) => return (None, signal),
                    Err(mpsc::RecvTimeoutError::Timeout) if signal.is_none() => {
                        if let Err(raised) = Python::attach(|py| py.check_signals()) {
                            signal = Some(raised);
                            stop::request();
                            pirl_smt::interrupt();
                        }
                    }
                    Err(mpsc::RecvTimeoutError::Timeout) => {}
                }
            }
        })
    });
    stop::clear();
    let result = result.ok_or_else(|| pirl_error("pirl failed inside (a panic): please report it"))?;
    Ok((result, signal))
}
