//! The search as a value to configure and run, shaped as egg's `Runner` is: built from its
//! configuration, adjusted with `with_*` calls, watched by hooks, and run on an environment
//! and an oracle. The answer always carries the best program found and why the search ended.
//!
//! ```no_run
//! # use pirl_ndps::{paper, Runner, StopReason};
//! # use std::ops::ControlFlow;
//! # fn demo(env: &dyn pirl_core::EnvFactory, oracle: &mut dyn pirl_core::Oracle) {
//! let config = paper::classic(paper::ClassicFitter::Bayes, pirl_lang::Sketch::classic(), 0);
//! let found = Runner::new(config)
//!     .with_iteration_limit(5)
//!     .with_hook(|step| {
//!         eprintln!("iteration {}: reward {:.2}", step.iteration, step.reward);
//!         ControlFlow::Continue(())
//!     })
//!     .run(env, oracle)
//!     .unwrap();
//! assert!(found.stop != StopReason::Interrupted);
//! # }
//! ```

use crate::bayes::BayesConfig;
use crate::fit::Fitter;
use crate::naive::naive_search;
use crate::progress::{Watcher, Work};
use crate::round::Rounding;
use crate::search::{search, Found, Iteration, SearchConfig, SearchError};
use pirl_core::{EnvFactory, Objective, Oracle};
use pirl_lang::Program;
use std::ops::ControlFlow;
use std::sync::Arc;

/// A hook: sees each step as it happens, and ends the search by returning
/// [`ControlFlow::Break`] (the answer is then the best program so far, stopped as
/// `StopReason::Interrupted`).
pub type Hook<'h> = Box<dyn FnMut(&Iteration) -> ControlFlow<()> + 'h>;

/// NDPS, configured and ready to run. See the module's documentation.
pub struct Runner<'h> {
    config: SearchConfig,
    rounding: Rounding,
    start: Option<Program>,
    hooks: Vec<Hook<'h>>,
    watchers: Vec<Watcher<'h>>,
}

impl<'h> Runner<'h> {
    /// A runner with `config`'s budget and choices, and no hooks.
    pub fn new(config: SearchConfig) -> Self {
        Self {
            config,
            rounding: Rounding::default(),
            start: None,
            hooks: Vec::new(),
            watchers: Vec::new(),
        }
    }

    /// The configuration it will run with.
    pub fn config(&self) -> &SearchConfig {
        &self.config
    }

    /// At most `iterations` iterations after initialisation.
    pub fn with_iteration_limit(mut self, iterations: usize) -> Self {
        self.config.max_iterations = iterations;
        self
    }

    /// Stops after `patience + 1` iterations in a row without a better program (0 is the
    /// paper's `until R_prev >= R`).
    pub fn with_patience(mut self, patience: usize) -> Self {
        self.config.patience = patience;
        self
    }

    /// Fits θ with `fitter` instead of the configuration's.
    pub fn with_fitter(mut self, fitter: impl Fitter + 'static) -> Self {
        self.config.fitter = Arc::new(fitter);
        self
    }

    /// Chooses between programs by `objective` instead of the configuration's.
    pub fn with_objective(mut self, objective: impl Objective + 'static) -> Self {
        self.config.objective = Arc::new(objective);
        self
    }

    /// Rounds the answer's constants within `rounding` instead of the default (outputs within
    /// 0.01, the score within 1%).
    pub fn with_rounding(mut self, rounding: Rounding) -> Self {
        self.rounding = rounding;
        self
    }

    /// Starts from `program` instead of the sketch's smallest templates: its own rollouts,
    /// labelled by the oracle, are the first histories, and it is the program iteration 0
    /// reports, its neighbours those of the sketch's templates one subtree away from it. This
    /// is a search that improves a program it is given (lift-and-project's projection).
    pub fn with_start(mut self, program: Program) -> Self {
        self.start = Some(program);
        self
    }

    /// Adds a hook, called after initialisation and after every iteration, after the hooks
    /// added before it. Any hook that breaks ends the search (the others still see the step).
    pub fn with_hook(mut self, hook: impl FnMut(&Iteration) -> ControlFlow<()> + 'h) -> Self {
        self.hooks.push(Box::new(hook));
        self
    }

    /// Adds a watcher, told of the work within each step as it is done (histories collected,
    /// templates fitted, candidates simulated: [`Work`]), from the worker thread that did it:
    /// for progress bars and estimates of the time left. Watchers cannot stop the search. They
    /// watch NDPS (`run`); the Naive search's steps are each one fit, which its hooks see.
    pub fn with_watcher(mut self, watcher: impl Fn(&Work) + Sync + 'h) -> Self {
        self.watchers.push(Box::new(watcher));
        self
    }

    /// Runs NDPS (the paper's Algorithm 1) on `env`, imitating `oracle`. A stop once
    /// initialisation has a program (a hook's, or the process's: `pirl_core::stop`) returns
    /// the best program so far; before that it is [`SearchError::Stopped`].
    pub fn run(mut self, env: &dyn EnvFactory, oracle: &mut dyn Oracle) -> Result<Found, SearchError> {
        let config = self.config.clone();
        let rounding = self.rounding;
        let start = self.start.take();
        let watchers = std::mem::take(&mut self.watchers);
        let watch = |work: &Work| watchers.iter().for_each(|w| w(work));
        search(
            env,
            oracle,
            &config,
            start.as_ref(),
            &rounding,
            &mut |step| self.call_hooks(step),
            &watch,
        )
    }

    /// Runs the paper's Naive ablation instead: no oracle, each combination of the sketch's
    /// smallest templates (`initial_simulated` of them) with θ chosen for the objective
    /// directly by Bayesian optimisation with `optimiser`'s budget. Each combination is a step
    /// the hooks see.
    pub fn run_naive(mut self, env: &dyn EnvFactory, optimiser: &BayesConfig) -> Result<Found, SearchError> {
        let config = self.config.clone();
        let rounding = self.rounding;
        naive_search(env, &config, optimiser, &rounding, &mut |step| {
            self.call_hooks(step)
        })
    }

    fn call_hooks(&mut self, step: &Iteration) -> ControlFlow<()> {
        let mut flow = ControlFlow::Continue(());
        for hook in &mut self.hooks {
            if hook(step).is_break() {
                flow = ControlFlow::Break(());
            }
        }
        flow
    }
}
