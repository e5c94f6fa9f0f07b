//! How far the search is within a step, for progress bars and estimates of the time left: a
//! step's fits and races can take minutes, and the step's [`crate::Iteration`] comes only at
//! its end.

use std::sync::atomic::{AtomicUsize, Ordering};

/// What the search is doing within a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Collecting and labelling histories: the oracle's episodes, or the program's races.
    Histories,
    /// Fitting templates' parameters to the oracle's labels.
    Fitting,
    /// Simulating fitted candidates for their reward.
    Simulating,
    /// Tuning the program found on the objective (`Tuning`).
    Tuning,
}

impl Phase {
    /// The phase as a progress line names it.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Histories => "collecting histories",
            Phase::Fitting => "fitting templates",
            Phase::Simulating => "simulating candidates",
            Phase::Tuning => "tuning the program",
        }
    }
}

/// `done` of the `total` units of `phase` in step `iteration` (0 for the initialisation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Work {
    /// The step: 0 for the initialisation.
    pub iteration: usize,
    /// What it is doing.
    pub phase: Phase,
    /// Units finished.
    pub done: usize,
    /// Units in the phase.
    pub total: usize,
}

/// A watcher: sees [`Work`] as it is done, from whichever worker thread did it.
pub type Watcher<'h> = Box<dyn Fn(&Work) + Sync + 'h>;

/// Counts the units of one phase as workers finish them, telling `watch` of each.
pub(crate) struct Tally<'w> {
    watch: &'w (dyn Fn(&Work) + Sync),
    iteration: usize,
    phase: Phase,
    total: usize,
    done: AtomicUsize,
}

impl<'w> Tally<'w> {
    /// A phase of `total` units starts (and `watch` hears of it, with none done).
    pub(crate) fn start(
        watch: &'w (dyn Fn(&Work) + Sync),
        iteration: usize,
        phase: Phase,
        total: usize,
    ) -> Self {
        let tally = Self {
            watch,
            iteration,
            phase,
            total,
            done: AtomicUsize::new(0),
        };
        tally.tell(0);
        tally
    }

    /// One more unit is done.
    pub(crate) fn tick(&self) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        self.tell(done.min(self.total));
    }

    fn tell(&self, done: usize) {
        (self.watch)(&Work {
            iteration: self.iteration,
            phase: self.phase,
            done,
            total: self.total,
        });
    }
}
