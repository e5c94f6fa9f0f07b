//! Labelled history sets: the histories a search imitates the oracle on, with the oracle's
//! action for each, stored column-wise for the batch evaluator.
//!
//! `create` fills a set from the oracle's own rollouts; `update` runs the current program and
//! labels what it visits with the oracle (DAgger-like), so the set grows where the program goes.
//! The set is bounded: past `capacity`, the oldest histories are dropped, since the newest are
//! those the latest program visits.

use pirl_core::{run_episode, Action, ActionSpace, EnvError, EnvFactory, History, Oracle, Policy};
use pirl_lang::HistoryBatch;
use std::cell::RefCell;
use thiserror::Error;

/// Why histories could not be collected.
#[derive(Debug, Error, PartialEq)]
pub enum HistoryError {
    /// The environment refused a step.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The oracle answered with an action of another kind or size than the environment's, or
    /// with a value that is not finite.
    #[error("the oracle's action {action:?} is not one of the environment's ({expected})")]
    OracleAction {
        /// What the oracle answered.
        action: Action,
        /// What the environment takes.
        expected: String,
    },
    /// The oracle's action values are not one finite number per action, at every history or
    /// at none.
    #[error("the oracle's action values must be {actions} finite numbers, at every history or at none")]
    ActionValues {
        /// How many actions the environment has.
        actions: usize,
    },
    /// The program reads another window than the set stores.
    #[error("the program reads histories of {program} steps, but the set keeps {set}")]
    WindowMismatch {
        /// The program's window.
        program: usize,
        /// The set's window.
        set: usize,
    },
}

/// What the oracle chose for each history.
#[derive(Clone, Debug, PartialEq)]
pub enum Labels {
    /// Discrete actions, with the oracle's Q-values (one row of `actions` values per history)
    /// when it has them, for weighting mismatches by how much they cost.
    Discrete {
        /// The oracle's action per history.
        actions: Vec<usize>,
        /// Q-values, `len × n` row-major, if the oracle is a Q-network.
        q: Option<Vec<f32>>,
        /// How many actions there are.
        n: usize,
    },
    /// Continuous actions: one column per action output.
    Continuous {
        /// `outputs[j][i]`: output j of the oracle's action on history i.
        outputs: Vec<Vec<f64>>,
    },
}

/// Histories with the oracle's labels.
#[derive(Clone, Debug)]
pub struct LabelledHistories {
    /// The histories, column-wise.
    pub batch: HistoryBatch,
    /// The labels, in the same order.
    pub labels: Labels,
    kept: Vec<History>,
    capacity: usize,
    /// Per continuous output, the range the environment clips it to (empty: none known).
    ranges: Vec<(f64, f64)>,
}

impl LabelledHistories {
    /// An empty set for an environment, histories of `window` steps, at most `capacity` kept.
    pub fn new(spec: &dyn EnvFactory, window: usize, capacity: usize) -> Self {
        let env = spec.make();
        let sensors = env.observation_space().dim();
        let (labels, ranges) = match env.action_space() {
            ActionSpace::Discrete { names } => (
                Labels::Discrete {
                    actions: Vec::new(),
                    q: None,
                    n: names.len(),
                },
                Vec::new(),
            ),
            ActionSpace::Continuous(space) => (
                Labels::Continuous {
                    outputs: vec![Vec::new(); space.dim()],
                },
                space
                    .low()
                    .iter()
                    .copied()
                    .zip(space.high().iter().copied())
                    .collect(),
            ),
        };
        Self {
            batch: HistoryBatch::new(sensors, window),
            labels,
            kept: Vec::new(),
            capacity: capacity.max(1),
            ranges,
        }
    }

    /// The same set, its continuous outputs clipped by the environment to `ranges` (low,
    /// high; one per output), as a set made by [`LabelledHistories::new`] knows from the
    /// environment's action space. A program's output beyond its range acts as the range's
    /// end, so fits compare the actions the environment takes. `None` if the count is not
    /// the labels' outputs' or a range is empty.
    pub fn with_output_ranges(mut self, ranges: Vec<(f64, f64)>) -> Option<Self> {
        let outputs = match &self.labels {
            Labels::Continuous { outputs } => outputs.len(),
            Labels::Discrete { .. } => 0,
        };
        if ranges.len() != outputs || !ranges.iter().all(|(low, high)| low < high) {
            return None;
        }
        self.ranges = ranges;
        Some(self)
    }

    /// The range the environment clips continuous output `output` to, if the set knows it.
    pub fn output_range(&self, output: usize) -> Option<(f64, f64)> {
        self.ranges.get(output).copied()
    }

    /// A set of given histories and labels (one label per history), for labels that come from
    /// elsewhere than an oracle, its outputs unclipped ([`LabelledHistories::with_output_ranges`]
    /// clips them); `None` if the counts or shapes disagree.
    pub fn from_labelled(histories: Vec<History>, labels: Labels, capacity: usize) -> Option<Self> {
        let first = histories.first()?;
        let (sensors, window) = (first.sensors(), first.window());
        let counts_agree = match &labels {
            Labels::Discrete { actions, q, n } => {
                actions.len() == histories.len() && q.as_ref().is_none_or(|q| q.len() == n * histories.len())
            }
            Labels::Continuous { outputs } => outputs.iter().all(|o| o.len() == histories.len()),
        };
        let shapes_agree = histories
            .iter()
            .all(|h| (h.sensors(), h.window()) == (sensors, window));
        if !counts_agree || !shapes_agree {
            return None;
        }
        let mut set = Self {
            batch: HistoryBatch::new(sensors, window),
            labels,
            kept: histories,
            capacity: capacity.max(1),
            ranges: Vec::new(),
        };
        set.trim();
        set.rebuild();
        Some(set)
    }

    /// The histories, in the order of the labels.
    pub fn histories(&self) -> &[History] {
        &self.kept
    }

    /// How many labelled histories the set holds.
    pub fn len(&self) -> usize {
        self.kept.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.kept.is_empty()
    }

    /// Plays `episodes` episodes of the oracle itself (episode i seeded from `seed` and i) and
    /// adds every history it saw, labelled with its own action.
    pub fn create(
        &mut self,
        spec: &dyn EnvFactory,
        oracle: &mut dyn Oracle,
        episodes: usize,
        seed: u64,
    ) -> Result<(), HistoryError> {
        let window = self.batch.window();
        let oracle = RefCell::new(oracle);
        let mut driver = Driving {
            oracle: &oracle,
            window,
        };
        self.collect(spec, &mut driver, &oracle, episodes, seed)
    }

    /// Plays `episodes` episodes of `program` (which must read histories of the set's window)
    /// and adds every history it visited, labelled with what the oracle would have done there.
    pub fn update(
        &mut self,
        spec: &dyn EnvFactory,
        program: &mut dyn Policy,
        oracle: &mut dyn Oracle,
        episodes: usize,
        seed: u64,
    ) -> Result<(), HistoryError> {
        if program.window() != self.batch.window() {
            return Err(HistoryError::WindowMismatch {
                program: program.window(),
                set: self.batch.window(),
            });
        }
        self.collect(spec, program, &RefCell::new(oracle), episodes, seed)
    }

    /// Drives `episodes` episodes with `driver`, labelling each history with `oracle`'s action
    /// (the driver's own, when the oracle drives) and action values.
    fn collect(
        &mut self,
        spec: &dyn EnvFactory,
        driver: &mut dyn Policy,
        oracle: &RefCell<&mut dyn Oracle>,
        episodes: usize,
        seed: u64,
    ) -> Result<(), HistoryError> {
        let mut env = spec.make();
        let mut refused = None;
        for episode in 0..episodes {
            let episode_seed = pirl_core::episode_seed(seed, episode as u64);
            run_episode(&mut env, driver, episode_seed, |history, _, _| {
                if refused.is_some() {
                    return;
                }
                let mut oracle = oracle.borrow_mut();
                let label = oracle.act(history);
                let values = oracle.action_values(history);
                match push_label(&mut self.labels, label, values) {
                    Ok(()) => self.kept.push(history.clone()),
                    Err(e) => refused = Some(e),
                }
            })?;
            if refused.is_some() {
                break;
            }
        }
        self.trim();
        self.rebuild();
        refused.map_or(Ok(()), Err)
    }

    /// Drops the oldest histories beyond the capacity.
    fn trim(&mut self) {
        let excess = self.kept.len().saturating_sub(self.capacity);
        if excess == 0 {
            return;
        }
        self.kept.drain(..excess);
        match &mut self.labels {
            Labels::Discrete { actions, q, n } => {
                actions.drain(..excess);
                if let Some(q) = q {
                    q.drain(..excess * *n);
                }
            }
            Labels::Continuous { outputs } => outputs.iter_mut().for_each(|o| {
                o.drain(..excess);
            }),
        }
    }

    fn rebuild(&mut self) {
        self.batch.clear();
        for history in &self.kept {
            self.batch.push(history);
        }
    }
}

/// Adds the oracle's label (and action values) for one more history, after checking them
/// against the labels' kind; the first label decides whether the set keeps action values.
fn push_label(labels: &mut Labels, action: Action, values: Option<Vec<f32>>) -> Result<(), HistoryError> {
    match (labels, action) {
        (Labels::Discrete { actions, q, n }, Action::Discrete(a)) if a < *n => {
            let refused = HistoryError::ActionValues { actions: *n };
            match (values, q.as_mut()) {
                (Some(values), _) if values.len() != *n || !values.iter().all(|v| v.is_finite()) => {
                    return Err(refused)
                }
                (Some(values), Some(q)) => q.extend(values),
                (Some(values), None) if actions.is_empty() => *q = Some(values),
                (None, None) => {}
                _ => return Err(refused),
            }
            actions.push(a);
            Ok(())
        }
        (Labels::Continuous { outputs }, Action::Continuous(values))
            if values.len() == outputs.len() && values.iter().all(|v| v.is_finite()) =>
        {
            for (column, v) in outputs.iter_mut().zip(values) {
                column.push(v);
            }
            Ok(())
        }
        (labels, action) => Err(HistoryError::OracleAction {
            action,
            expected: match labels {
                Labels::Discrete { n, .. } => format!("one of {n} discrete actions"),
                Labels::Continuous { outputs } => format!("{} finite numbers", outputs.len()),
            },
        }),
    }
}

/// The oracle driving, with the set's window (it reads only the latest observation), so that
/// the histories it visits are those programs of that window read. Shared with the labeller,
/// which asks it between steps.
struct Driving<'a, 'o> {
    oracle: &'a RefCell<&'o mut dyn Oracle>,
    window: usize,
}

impl Policy for Driving<'_, '_> {
    fn window(&self) -> usize {
        self.window
    }

    fn act(&mut self, history: &History) -> Action {
        self.oracle.borrow_mut().act(history)
    }
}
