//! The paper's searches as named configurations: the budgets `pirl search`, `pirl reproduce
//! table6` and `pirl reproduce racing` run, for code that wants the same searches. Each is a
//! plain [`SearchConfig`], to adjust field by field (the racing ablations do: NoAug sets
//! `update_episodes` to 0, NoIF takes the sketch without `if`s).

use crate::{BayesConfig, BayesFitter, Fitter, MaxSmtFitter, MaxSmtOptions, SearchConfig, Tuning, Weighting};
use pirl_core::{MeanReturn, Objective};
use pirl_lang::Sketch;
use std::sync::Arc;

/// The fitter of the paper's two classic-control searches (Table 6's rows).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClassicFitter {
    /// MaxSMT with Z3: NDPS-SMT.
    MaxSmt,
    /// Bayesian optimisation: NDPS-BOPT.
    Bayes,
}

/// Table 6's search over `sketch` (the classic sketch, `Sketch::classic()`, in the table):
/// histories from 10 oracle episodes and 5 of each program, 200 templates at the start, pools
/// of 60 with the 10 closest simulated, at most 10 iterations with a patience of 3, each
/// reward over 500 episodes, mismatches weighed by the oracle's Q-gap; MaxSMT fits 100
/// histories within a Z3 budget ([`CLASSIC_RLIMIT`]).
pub fn classic(fitter: ClassicFitter, sketch: Sketch, seed: u64) -> SearchConfig {
    let fitter = classic_fitter(fitter, 100);
    SearchConfig {
        sketch,
        window: pirl_core::DEFAULT_WINDOW,
        capacity: 20_000,
        create_episodes: 10,
        update_episodes: 5,
        reward_episodes: 500,
        initial_templates: 200,
        initial_simulated: 200,
        pool_size: 60,
        simulated_per_iteration: 10,
        max_iterations: 10,
        patience: 3,
        fitter,
        weighting: Weighting::QGap,
        bound: 2.0,
        objective: Arc::new(MeanReturn),
        ridge: 0.0,
        perturbations: Vec::new(),
        tuning: None,
        seed,
    }
}

/// [`classic`] on a budget that only checks a pipeline end to end (its numbers mean nothing):
/// a smaller sketch, 2 iterations, rewards over 5 episodes, MaxSMT on 40 histories.
pub fn classic_smoke(fitter: ClassicFitter, seed: u64) -> SearchConfig {
    let sketch = Sketch::classic().with_max_size(16).with_max_ifs(1);
    SearchConfig {
        max_iterations: 2,
        reward_episodes: 5,
        initial_templates: 20,
        initial_simulated: 3,
        pool_size: 10,
        fitter: classic_fitter(fitter, 40),
        ..classic(fitter, sketch, seed)
    }
}

/// Z3's budget for one of Table 6's MaxSMT fits. A fit either proves its optimum within
/// milliseconds or runs to the budget: on CartPole-v0, 101 of the first 200 fits proved theirs
/// in 0.3 s together, and the other 99 took 245 s at 300 000. So the budget sets the time of
/// the MaxSMT searches nearly alone. At 150 000 Table 6 takes about a fifth less time than at
/// 300 000. Its NDPS-SMT rows move by the search's own chance, either way: over seeds 0–2,
/// Acrobot-v1 −80.46 / −79.72 / −79.22 against −85.04 / −77.00 / −79.22, MountainCar-v0
/// −107.44 / −111.61 / −110.51 against −109.52 / −109.48 / −108.52, CartPole-v0 200.
pub const CLASSIC_RLIMIT: u32 = 150_000;

/// Table 6's fitters: MaxSMT on `max_histories` histories, or Bayesian optimisation.
fn classic_fitter(fitter: ClassicFitter, max_histories: usize) -> Arc<dyn Fitter> {
    match fitter {
        ClassicFitter::MaxSmt => Arc::new(MaxSmtFitter {
            options: MaxSmtOptions {
                rlimit: CLASSIC_RLIMIT,
                ..MaxSmtOptions::default()
            },
            max_histories,
            tolerance: 0.05,
        }),
        ClassicFitter::Bayes => Arc::new(BayesFitter(BayesConfig {
            initial: 12,
            iterations: 60,
            candidates: 1_000,
            seed: 0,
        })),
    }
}

/// The racing searches' Bayesian optimisation budget per fit (and per combination of the
/// Naive ablation).
pub const RACING_BAYES: BayesConfig = BayesConfig {
    initial: 10,
    iterations: 30,
    candidates: 500,
    seed: 0,
};

/// The Naive ablation's combinations of templates in a race, each optimised on
/// [`RACING_BAYES`]'s budget: its `initial_simulated` in the tables, fewer than NDPS starts
/// from, since each combination takes 40 races one after the other (the optimiser's steps)
/// where NDPS races one.
pub const RACING_NAIVE_COMBINATIONS: usize = 64;

/// The racing searches' tuning of the program found: 120 programs tried, each parameter
/// between nothing and twice its fitted value (`reach` 1; farther for one fitted near 0). On
/// the tables' Aalborg oracles of seeds 0–2, the programs imitation found all left the track or
/// crawled; tuned so, they lapped. The racing tables race each try with a little less and a
/// little more grip too (`pirl_experiments::racing::tuning_with_grip_margin`), which this
/// crate, knowing no race, leaves to them. It climbs from two starts, the answer and the best
/// other step of the search: with the margin, the tables' CG Speedway 1 answers of seeds 0 and
/// 1 tuned alone to 71.77 and 68.74 s a lap, from both starts to 52.04 and 58.25 s.
pub const RACING_TUNING: Tuning = Tuning {
    evaluations: 120,
    reach: 1.0,
    perturbations: Vec::new(),
    starts: 2,
    min_step: 0.0,
    if_free_starts: false,
};

/// The tuning of the classic tasks' programs (PROPEL's projections in Table 6, and `pirl
/// search --tune` there): 400 programs tried, each scored over the search's 500 reward
/// episodes, each parameter within ±2 times its fitted size (`reach` 2), from the answer and
/// the sketch's programs without an `if` (`if_free_starts`), the step never below a tenth of
/// the box. A classic episode takes milliseconds where a race takes seconds, and an `if`
/// between a constant and a PID term (Pendulum-v1's programs) makes a landscape of ledges:
/// Table 6's NDPS-BOPT program on Pendulum-v1 (seed 0, −621 over the search's episodes) tuned
/// to −555 in 400 tries with the racing tuning's box, two starts and a step that narrows
/// without end, and to −194 with this one from the answer alone (−173.9 over 100 unseen
/// episodes). The programs without an `if` are starts for the tasks whose sketch gives them
/// parameters (continuous actions; a discrete one's are single actions): with them, Table 6's
/// PROPEL programs on Pendulum-v1 score −181.40 / −662.23 / −180.94 over its unseen episodes
/// on seeds 0 / 1 / 2, from the answer alone −175.28 / −813.05 / −271.37.
pub const CLASSIC_TUNING: Tuning = Tuning {
    evaluations: 400,
    reach: 2.0,
    perturbations: Vec::new(),
    starts: 1,
    min_step: 0.1,
    if_free_starts: true,
};

/// [`RACING_BAYES`] on the smoke budget.
pub const RACING_SMOKE_BAYES: BayesConfig = BayesConfig {
    initial: 4,
    iterations: 4,
    candidates: 500,
    seed: 0,
};

/// The racing experiment's search over `sketch` (the PID sketch, `Sketch::pid()`, in the
/// tables), scoring each program by `objective` (a race's average lap, `RaceScore::lap_time` of
/// `pirl_envs::racing::race`): histories from one
/// race of the oracle and one of each program, 80 templates at the start with 256 combinations
/// simulated, pools of 80 all simulated, at most 20 iterations with a patience of 6, θ by
/// Bayesian optimisation (least squares for the PID gains, with a small ridge), and the
/// program found tuned on the objective ([`RACING_TUNING`], a step beyond the paper's).
pub fn racing(sketch: Sketch, objective: Arc<dyn Objective>, seed: u64) -> SearchConfig {
    SearchConfig {
        sketch,
        window: pirl_core::DEFAULT_WINDOW,
        capacity: 30_000,
        create_episodes: 1,
        update_episodes: 1,
        reward_episodes: 1,
        initial_templates: 80,
        initial_simulated: 256,
        pool_size: 80,
        simulated_per_iteration: 80,
        max_iterations: 20,
        patience: 6,
        fitter: Arc::new(BayesFitter(RACING_BAYES)),
        weighting: Weighting::Uniform,
        bound: 2.0,
        objective,
        ridge: 1e-2,
        perturbations: Vec::new(),
        tuning: Some(RACING_TUNING),
        seed,
    }
}

/// [`racing`] on a budget that only checks a pipeline end to end (its numbers mean nothing).
pub fn racing_smoke(sketch: Sketch, objective: Arc<dyn Objective>, seed: u64) -> SearchConfig {
    SearchConfig {
        initial_templates: 4,
        initial_simulated: 2,
        pool_size: 4,
        simulated_per_iteration: 2,
        max_iterations: 1,
        patience: 0,
        fitter: Arc::new(BayesFitter(RACING_SMOKE_BAYES)),
        tuning: RACING_TUNING.with_evaluations(4),
        ..racing(sketch, objective, seed)
    }
}
