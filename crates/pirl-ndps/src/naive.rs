//! The paper's Naive ablation: the sketch's templates with θ chosen to maximise the score
//! directly, by Bayesian optimisation over simulated episodes, with no oracle to imitate.
//!
//! Templates are taken smallest first (for several outputs, every combination of each output's
//! first few); each combination's parameters are optimised jointly, and the best program found
//! is returned. The budget: the optimiser's settings per combination, and the search's
//! `initial_simulated` combinations.

use crate::bayes::minimize;
use crate::histories::LabelledHistories;
use crate::round::{round_program, Rounding};
use crate::search::{
    answer_of, better, first_choices, score, templates_for, Candidate, Found, Iteration, Part, SearchConfig,
    SearchError, StopReason,
};
use crate::BayesConfig;
use pirl_core::{episode_seed, Env, EnvFactory, History, Policy};
use pirl_lang::ProgramPolicy;
use std::ops::ControlFlow;

/// Runs the Naive search on `spec`, each combination optimised with `optimiser`'s budget
/// (`Runner::run_naive` does); `report` sees each combination's result as it comes, and
/// stops the search by returning [`ControlFlow::Break`]. A stop (the report's, or the
/// process's) returns the best program of the combinations finished, if there is one.
pub(crate) fn naive_search(
    spec: &dyn EnvFactory,
    config: &SearchConfig,
    optimiser: &BayesConfig,
    rounding: &Rounding,
    report: &mut dyn FnMut(&Iteration) -> ControlFlow<()>,
) -> Result<Found, SearchError> {
    let (sensors, outputs, templates) = templates_for(spec, config)?;
    let combinations = config.initial_simulated.max(1);
    let mut combos = first_choices(outputs, combinations, templates.len());
    combos.sort_by_key(|c| c.iter().map(|&t| templates[t].expr.size()).sum::<usize>());

    let mut best: Option<(Candidate, f64)> = None;
    let mut log = Vec::new();
    let mut stop = StopReason::Budget;
    for (i, combo) in combos.iter().take(combinations).enumerate() {
        let unfitted = Candidate {
            parts: combo
                .iter()
                .map(|&t| Part {
                    template: templates[t].clone(),
                    theta: vec![0.0; templates[t].params],
                    distance: 0.0,
                })
                .collect(),
        };
        let total = unfitted.theta().len();
        let candidate_of = |theta: &[f64]| unfitted.with_theta(theta);
        let mut failure = None;
        let found = minimize(
            // Once a stop is asked for, the remaining evaluations cost nothing.
            |theta| {
                if pirl_core::stop::requested() {
                    return f64::INFINITY;
                }
                match score(spec, &candidate_of(theta), config) {
                    Ok(value) => -value,
                    Err(e) => {
                        failure.get_or_insert(e);
                        f64::INFINITY
                    }
                }
            },
            &vec![-config.bound; total],
            &vec![config.bound; total],
            &vec![0.0; total],
            &BayesConfig {
                seed: episode_seed(config.seed, i as u64),
                ..optimiser.clone()
            },
        );
        if pirl_core::stop::requested() {
            // This combination's optimisation was cut short: the best of those before stands.
            stop = StopReason::Interrupted;
            break;
        }
        if let Some(e) = failure {
            return Err(e);
        }
        let candidate = candidate_of(&found.x);
        let value = -found.value;
        let entry = Iteration {
            iteration: i,
            histories: 0,
            candidates: found.evaluations,
            tuned: false,
            distance: f64::NAN,
            program: candidate.log_text(),
            reward: value,
        };
        let interrupted = report(&entry).is_break();
        log.push(entry);
        let wins = match &best {
            None => true,
            Some((top, top_value)) => better(&*config.objective, (&candidate, value), (top, *top_value)),
        };
        if wins {
            best = Some((candidate, value));
        }
        if interrupted {
            stop = StopReason::Interrupted;
            break;
        }
    }
    let Some((candidate, reward)) = best else {
        return Err(SearchError::Stopped { iteration: 0 });
    };
    let (program, simplified) = answer_of(spec, &candidate, config);
    // No oracle, so no histories: the program is rounded against its own, from its races.
    let env = spec.make();
    let mut own = ProgramPolicy::new(&program, env.observation_space(), env.action_space())?;
    let mut histories = LabelledHistories::new(spec, config.window, config.capacity);
    histories.create(
        spec,
        &mut |h: &History| own.act(h),
        config.reward_episodes.max(1),
        config.seed,
    )?;
    let rounded = round_program(
        spec,
        (&program, reward),
        (&sensors, &histories.batch),
        config,
        rounding,
    )?;
    Ok(Found {
        program,
        simplified,
        rounded,
        reward,
        log,
        stop,
    })
}
