//! The search itself: the paper's Algorithm 1.
//!
//! ```text
//! H <- create_histories(oracle)            e <- initialize(oracle, H, sketch)    R <- reward(e)
//! repeat
//!     (e_prev, R_prev) <- (e, R)
//!     H <- update_histories(e, oracle, H)  # run e, label what it saw with the oracle
//!     E <- neighbourhood_pool(e)           # templates one regenerated subtree away, θ fitted
//!     e <- argmin over E of distance(e', oracle) on H
//!     R <- reward(e)
//! until R_prev >= R
//! return e_prev
//! ```
//! Initialisation fits the sketch's smallest templates and keeps, of the closest few, the one
//! with the highest reward. Rewards are measured on the same seeded episodes every time, so
//! the acceptance test compares like with like. Two knobs generalise the paper's rule, which
//! both reduce to at their defaults: the `k` closest of a pool are simulated and the best reward
//! taken (`k = 1` is the argmin), and the loop may go on for `patience` iterations without
//! improving, each restarting from the best program with the histories its rollouts added
//! (`patience = 0` is `until R_prev >= R`). The search also ends once a program reaches the
//! environment's maximum return (CartPole's step limit), which nothing can better. Beyond the
//! paper, a search with `tuning` then climbs from the answer's θ on the objective itself, its
//! structure kept (`crate::tune`). Fits within
//! a pool run in parallel; each is seeded by its place in the pool, so results do not depend on
//! the thread count.
//!
//! A program for continuous actions has one expression per action (racing's steering and
//! throttle), each a template of the sketch fitted to its own column of the oracle's actions:
//! initialisation combines each output's closest templates, and a neighbour regenerates one
//! subtree of one output's template (or grows it into a branch of an `if`). "Best" is the
//! [`Objective`]'s: the mean return, or a race's average lap. A search may also measure every
//! reward in [`Perturbation`]s of its environment, the objective scoring all their episodes
//! together, so that the program it returns does not do well only on the one environment it
//! was searched in.

use crate::distance::Weighting;
use crate::fit::{distance_on_set, FitError, FitProblem, Fitter};
use crate::histories::{HistoryError, LabelledHistories};
use crate::progress::{Phase, Tally, Work};
use crate::round::{round_program, Rounded, Rounding};
use crate::scale::parameter_scales;
use crate::tune::{tune, Tuning};
use pirl_core::{episode_seed, rollout, ActionSpace, Env, EnvError, EnvFactory, Episode, Objective, Oracle};
use pirl_lang::{
    BindError, Expr, Header, Output, Program, ProgramPolicy, Shape, Sketch, Template, TemplateError,
};
use pirl_smt::{simplify_in_ranges, ReadingRanges};
use rayon::prelude::*;
use std::ops::ControlFlow;
use std::sync::Arc;
use thiserror::Error;

/// Why a search failed.
#[derive(Debug, Error)]
pub enum SearchError {
    /// The sketch has no templates for this environment, or cannot be enumerated for it.
    #[error(transparent)]
    Template(#[from] TemplateError),
    /// Histories could not be collected.
    #[error(transparent)]
    History(#[from] HistoryError),
    /// A fit failed.
    #[error(transparent)]
    Fit(#[from] FitError),
    /// A program could not drive the environment.
    #[error(transparent)]
    Bind(#[from] BindError),
    /// The environment refused a step.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The sketch derives no template within its bounds.
    #[error("the sketch derives no template within its bounds")]
    NoTemplates,
    /// The program a search was asked to start from does not fit the environment.
    #[error("the start program does not fit {env}: {reason}")]
    Start {
        /// The environment.
        env: String,
        /// What does not fit.
        reason: String,
    },
    /// The caller's report, or a stop request of the process (`pirl_core::stop`, Ctrl-C),
    /// ended the search before it had a program to return (a later stop returns the best so
    /// far, [`StopReason::Interrupted`]).
    #[error("the search was stopped at iteration {iteration}, before it had a program")]
    Stopped {
        /// The iteration under way.
        iteration: usize,
    },
}

/// A search's budget and choices.
#[derive(Clone, Debug)]
pub struct SearchConfig {
    /// The space of programs.
    pub sketch: Sketch,
    /// The history window programs read (and folds sum over).
    pub window: usize,
    /// Labelled histories kept at most.
    pub capacity: usize,
    /// Oracle episodes that create the first histories.
    pub create_episodes: usize,
    /// Program episodes that add histories at each iteration.
    pub update_episodes: usize,
    /// Episodes a program's reward is averaged over (the same seeded ones each time).
    pub reward_episodes: usize,
    /// How many of the smallest templates initialisation fits.
    pub initial_templates: usize,
    /// How many of the closest of those it simulates to pick the start.
    pub initial_simulated: usize,
    /// Neighbours fitted per iteration (shortest regenerated subtrees first).
    pub pool_size: usize,
    /// Of each pool, how many of the closest candidates are simulated, the best reward being
    /// chosen: 1 is the paper's argmin of distance; more guards against a close imitation that
    /// drives worse.
    pub simulated_per_iteration: usize,
    /// Iterations at most.
    pub max_iterations: usize,
    /// Iterations in a row that may fail to improve the best reward before the search stops: 0
    /// is the paper's `until R_prev >= R`. Each iteration starts from the best program so far,
    /// with the histories grown by its rollouts, so a retry sees a different pool.
    pub patience: usize,
    /// How θ is fitted: `BayesFitter`, `MaxSmtFitter`, or a fitter of one's own.
    pub fitter: Arc<dyn Fitter>,
    /// How discrete mismatches are weighed.
    pub weighting: Weighting,
    /// Every parameter is searched within ±this, by either fitter.
    pub bound: f64,
    /// What "better" means: the mean return (`pirl_core::MeanReturn`), a race's average lap
    /// (`pirl_envs::racing::race::RaceScore`), or any objective of one's own.
    pub objective: Arc<dyn Objective>,
    /// Environments besides the search's own that every reward is also measured in,
    /// `reward_episodes` in each, the objective scoring all the episodes together (none: the
    /// paper's search).
    pub perturbations: Vec<Perturbation>,
    /// Least squares' relative ridge on linear gains (0: exact).
    pub ridge: f64,
    /// Whether the program found has its θ tuned on the objective at the end, and how
    /// ([`Tuning`]; `None`: the paper's search, θ as imitation fitted them).
    pub tuning: Option<Tuning>,
    /// The seed of histories, rewards and fits.
    pub seed: u64,
}

impl SearchConfig {
    /// `program`'s score as this search scores its candidates: by the objective, over the
    /// reward episodes in `env` and in each perturbation of it.
    pub fn score(&self, env: &dyn EnvFactory, program: &Program) -> Result<f64, SearchError> {
        score_program(env, program, self)
    }
}

/// An environment a little different from the search's own that every program's reward is
/// also measured in: the racing tables race each program with a little more and a little less
/// grip too, so that the search prefers programs that keep a margin.
#[derive(Clone)]
pub struct Perturbation {
    /// What differs, for logs and stage keys (`grip 0.97`).
    pub name: String,
    /// Its environments.
    pub env: Arc<dyn EnvFactory + Send>,
}

impl std::fmt::Debug for Perturbation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name)
    }
}

/// A template with fitted parameters, for one action output.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// The template.
    pub template: Template,
    /// Its parameters.
    pub theta: Vec<f64>,
    /// Its imitation distance on the histories it was fitted on.
    pub distance: f64,
}

impl Part {
    /// The expression: the template with θ filled in.
    pub fn expr(&self) -> Expr {
        self.template.expr.instantiate(&self.theta)
    }
}

/// A candidate program: one fitted template per action output (one for discrete actions).
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// The outputs' parts, in the action space's order.
    pub parts: Vec<Part>,
}

impl Candidate {
    /// The summed imitation distance of its parts.
    pub fn distance(&self) -> f64 {
        self.parts.iter().map(|p| p.distance).sum()
    }

    /// How many `if`s it has.
    pub fn ifs(&self) -> usize {
        self.parts.iter().map(|p| p.expr().if_count()).sum()
    }

    /// The candidate as a search log names it: each output's fitted template in the paper's
    /// notation, `; ` between outputs, on one line.
    pub(crate) fn log_text(&self) -> String {
        self.parts
            .iter()
            .map(|p| p.expr().to_text(pirl_lang::Style::Paper))
            .collect::<Vec<_>>()
            .join("; ")
    }

    /// Every part's θ, one after another in the parts' order.
    pub fn theta(&self) -> Vec<f64> {
        self.parts.iter().flat_map(|p| p.theta.iter().copied()).collect()
    }

    /// The candidate with every part's θ taken in turn from `theta` (as [`Candidate::theta`]
    /// lists them, as many values), its distances unknown (0).
    pub fn with_theta(&self, theta: &[f64]) -> Self {
        let mut at = 0;
        let parts = self
            .parts
            .iter()
            .map(|part| {
                let n = part.theta.len();
                at += n;
                Part {
                    template: part.template.clone(),
                    theta: theta[at - n..at].to_vec(),
                    distance: 0.0,
                }
            })
            .collect();
        Self { parts }
    }

    /// The candidate with part `j` replaced.
    fn with(&self, j: usize, part: Part) -> Self {
        let mut parts = self.parts.clone();
        parts[j] = part;
        Self { parts }
    }
}

/// What one step of the search did, for logs and progress.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Iteration {
    /// 0 for the initialisation.
    pub iteration: usize,
    /// Labelled histories at this point.
    pub histories: usize,
    /// Candidates fitted (for the tuning step, the programs it tried).
    pub candidates: usize,
    /// Whether the step tuned the program found (`SearchConfig::tuning`: a search's last
    /// step) rather than searched.
    #[serde(default)]
    pub tuned: bool,
    /// The chosen candidate's distance.
    pub distance: f64,
    /// The chosen program, in the paper's notation.
    pub program: String,
    /// Its score by the objective (the mean reward, or a race's average lap).
    pub reward: f64,
}

/// Why a search ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// It ran its `max_iterations` (for the Naive search, all its template combinations).
    Budget,
    /// `patience + 1` iterations in a row did not better the best program.
    Patience,
    /// The best program reached the environment's maximum return, which nothing betters.
    Ceiling,
    /// The caller's report or a stop request of the process (Ctrl-C) ended it early; the
    /// program is the best one found before.
    Interrupted,
}

impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            StopReason::Budget => "its iterations were spent",
            StopReason::Patience => "it ran out of patience",
            StopReason::Ceiling => "a program reached the maximum return",
            StopReason::Interrupted => "it was interrupted",
        })
    }
}

/// The search's answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Found {
    /// The best program seen, with its header, simplified (`pirl_lang::simplify`, conditions
    /// decided over the environment's sensor ranges): the same actions at every reading the
    /// environment can give, without the terms and branches that do nothing.
    pub program: Program,
    /// What simplification removed from it, one line each.
    pub simplified: Vec<String>,
    /// The program with its constants rounded for a reader (`Rounding`), and its score.
    pub rounded: Rounded,
    /// Its score by the objective on the reward episodes (the perturbations' with them).
    pub reward: f64,
    /// Every step.
    pub log: Vec<Iteration>,
    /// Why the search ended.
    pub stop: StopReason,
}

/// Who watches the search's work, and in which step it is.
pub(crate) type Watching<'w> = (&'w (dyn Fn(&Work) + Sync), usize);

/// Seeds of reward episodes are drawn apart from those of history collection.
const REWARD_SALT: u64 = 0x5eed_0000_4e3d_0001;

/// Runs NDPS on `spec` imitating `oracle` (what `Runner::run` does); `report` sees every step
/// as it happens, and stops the search by returning [`ControlFlow::Break`]. Once
/// initialisation has chosen a program, a stop (the report's, or the process's:
/// `pirl_core::stop`) returns the best program so far with [`StopReason::Interrupted`]; before
/// that, it is [`SearchError::Stopped`].
pub(crate) fn search(
    spec: &dyn EnvFactory,
    oracle: &mut dyn Oracle,
    config: &SearchConfig,
    start: Option<&Program>,
    rounding: &Rounding,
    report: &mut dyn FnMut(&Iteration) -> ControlFlow<()>,
    watch: &(dyn Fn(&Work) + Sync),
) -> Result<Found, SearchError> {
    let (sensors, outputs, templates) = templates_for(spec, config)?;
    let shapes: Vec<Shape> = templates.iter().map(|t| t.expr.shape()).collect();
    let mut set = LabelledHistories::new(spec, config.window, config.capacity);
    let stopped_in = |iteration| {
        move |e: SearchError| {
            if pirl_core::stop::requested() {
                SearchError::Stopped { iteration }
            } else {
                e
            }
        }
    };
    let collecting = Tally::start(watch, 0, Phase::Histories, 1);
    let (mut best, mut best_reward, fitted) = match start {
        None => {
            set.create(spec, oracle, config.create_episodes, config.seed)?;
            collecting.tick();
            let initial = initial_candidates(&templates, outputs, &sensors, &set, config, (watch, 0))
                .map_err(stopped_in(0))?;
            let (best, reward) = best_by_score(spec, initial, config.initial_simulated, config, (watch, 0))
                .map_err(stopped_in(0))?;
            (
                best,
                reward,
                config.initial_templates.min(templates.len()) * outputs,
            )
        }
        Some(program) => {
            let placed = place_start(spec, program, &templates, outputs)?;
            let mut policy = policy_of(spec, &placed, config)?;
            set.update(spec, &mut policy, oracle, config.create_episodes, config.seed)?;
            collecting.tick();
            let placed = with_distances(placed, &sensors, &set, config)?;
            stop_point().map_err(stopped_in(0))?;
            let reward = score(spec, &placed, config).map_err(stopped_in(0))?;
            (placed, reward, 0)
        }
    };
    let mut log = vec![step_log(0, &set, fitted, &best, best_reward)];
    // Every step's program, for a tuning from more than the answer.
    let mut chosen_programs = vec![(best.clone(), best_reward)];
    // From here on a stop returns the best program so far.
    let mut stop = report(&log[0]).is_break().then_some(StopReason::Interrupted);
    // A program at the environment's maximum return cannot be bettered.
    let unbeatable = |reward: f64| spec.max_return().is_some_and(|top| reward >= top);
    let (mut iteration, mut stale) = (0, 0);
    while stop.is_none() {
        iteration += 1;
        if unbeatable(best_reward) {
            stop = Some(StopReason::Ceiling);
            break;
        }
        if iteration > config.max_iterations {
            stop = Some(StopReason::Budget);
            break;
        }
        let step = next_choice(
            spec, oracle, &best, iteration, &templates, &shapes, &sensors, &mut set, config, watch,
        );
        let (chosen, chosen_reward, entry) = match step {
            Ok(step) => step,
            Err(_) if pirl_core::stop::requested() => {
                stop = Some(StopReason::Interrupted);
                break;
            }
            Err(e) => return Err(e),
        };
        if report(&entry).is_break() {
            stop = Some(StopReason::Interrupted);
        }
        log.push(entry);
        chosen_programs.push((chosen.clone(), chosen_reward));
        if better(&*config.objective, (&chosen, chosen_reward), (&best, best_reward)) {
            (best, best_reward, stale) = (chosen, chosen_reward, 0);
        } else {
            stale += 1;
            if stale > config.patience {
                stop = stop.or(Some(StopReason::Patience));
            }
        }
    }
    // Tuning, the one step after the loop, is the search's last: a stop skips it, and so does
    // a program that nothing betters.
    let tuning = config
        .tuning
        .as_ref()
        .filter(|_| stop != Some(StopReason::Interrupted) && !unbeatable(best_reward));
    if let Some(tuning) = tuning {
        let step = log.last().map_or(0, |last| last.iteration + 1);
        let mut others = other_starts(&best, chosen_programs, tuning.starts);
        let if_free = if tuning.if_free_starts {
            let except: Vec<&Candidate> = std::iter::once(&best)
                .chain(others.iter().map(|(c, _)| c))
                .collect();
            if_free_starts(
                spec,
                &templates,
                outputs,
                (&sensors, &set),
                config,
                (&except, (watch, step)),
            )
        } else {
            Ok(Vec::new())
        };
        let tuned = if_free.and_then(|if_free| {
            others.extend(if_free);
            tune(
                spec,
                (&best, best_reward),
                &others,
                (&sensors, &set),
                config,
                tuning,
                (watch, step),
            )
        });
        match tuned {
            Ok((tuned, reward)) => {
                best = with_distances(tuned, &sensors, &set, config)?;
                best_reward = reward;
                let entry = Iteration {
                    tuned: true,
                    ..step_log(step, &set, tuning.evaluations, &best, best_reward)
                };
                if report(&entry).is_break() {
                    stop = Some(StopReason::Interrupted);
                }
                log.push(entry);
            }
            Err(_) if pirl_core::stop::requested() => {}
            Err(e) => return Err(e),
        }
        if pirl_core::stop::requested() {
            stop = Some(StopReason::Interrupted);
        }
    }
    let stop = stop.expect("the loop ends with a reason");
    let (program, simplified) = answer_of(spec, &best, config);
    let rounded = round_program(
        spec,
        (&program, best_reward),
        (&sensors, &set.batch),
        config,
        rounding,
    )?;
    Ok(Found {
        program,
        simplified,
        rounded,
        reward: best_reward,
        log,
        stop,
    })
}

/// One iteration of the loop from `best`: the histories updated from its races, its
/// neighbourhood fitted, and the best-scoring of the closest candidates, with its score and
/// the iteration's log entry.
#[allow(clippy::too_many_arguments)]
fn next_choice(
    spec: &dyn EnvFactory,
    oracle: &mut dyn Oracle,
    best: &Candidate,
    iteration: usize,
    templates: &[Template],
    shapes: &[Shape],
    sensors: &[String],
    set: &mut LabelledHistories,
    config: &SearchConfig,
    watch: &(dyn Fn(&Work) + Sync),
) -> Result<(Candidate, f64, Iteration), SearchError> {
    let mut policy = policy_of(spec, best, config)?;
    let collecting = Tally::start(watch, iteration, Phase::Histories, 1);
    set.update(
        spec,
        &mut policy,
        oracle,
        config.update_episodes,
        episode_seed(config.seed, iteration as u64),
    )?;
    collecting.tick();
    let (pool, fitted) =
        neighbourhood_pool(best, templates, shapes, sensors, set, config, (watch, iteration))?;
    let (chosen, reward) = best_by_score(
        spec,
        fitted,
        config.simulated_per_iteration,
        config,
        (watch, iteration),
    )?;
    let entry = step_log(iteration, set, pool, &chosen, reward);
    Ok((chosen, reward, entry))
}

/// The environment's sensor names, how many action outputs a program has (one for discrete
/// actions), and the sketch's templates for it, smallest first.
pub(crate) fn templates_for(
    spec: &dyn EnvFactory,
    config: &SearchConfig,
) -> Result<(Vec<String>, usize, Vec<Template>), SearchError> {
    let env = spec.make();
    let sensors = env.observation_space().names().to_vec();
    let (actions, outputs) = match env.action_space() {
        ActionSpace::Discrete { names } => (names.len(), 1),
        ActionSpace::Continuous(space) => (0, space.dim()),
    };
    let templates = config.sketch.templates(&sensors, actions)?;
    if templates.is_empty() {
        return Err(SearchError::NoTemplates);
    }
    Ok((sensors, outputs, templates))
}

/// `program` as a candidate among `templates`: each output's body as the first template it
/// instantiates (its θ the program's constants), or, if none does, as a template of its own
/// with every constant a parameter, whose neighbours are the sketch's templates one subtree
/// away. Distances are left at 0 for [`with_distances`].
fn place_start(
    spec: &dyn EnvFactory,
    program: &Program,
    templates: &[Template],
    outputs: usize,
) -> Result<Candidate, SearchError> {
    if program.outputs.len() != outputs {
        return Err(SearchError::Start {
            env: spec.id().to_string(),
            reason: format!(
                "it has {} outputs, and programs for this environment have {outputs}",
                program.outputs.len()
            ),
        });
    }
    let parts = program
        .outputs
        .iter()
        .map(|output| {
            let sketched = templates
                .iter()
                .find_map(|t| output.body.theta_in(&t.expr).map(|theta| (t.clone(), theta)));
            let (template, theta) = sketched.unwrap_or_else(|| {
                let mut theta = Vec::new();
                let expr = output.body.abstract_constants(&mut theta);
                let params = theta.len();
                (Template { expr, params }, theta)
            });
            Part {
                template,
                theta,
                distance: 0.0,
            }
        })
        .collect();
    Ok(Candidate { parts })
}

/// The candidate with each part's imitation distance on `set` at its own θ.
fn with_distances(
    mut candidate: Candidate,
    sensors: &[String],
    set: &LabelledHistories,
    config: &SearchConfig,
) -> Result<Candidate, SearchError> {
    for (output, part) in candidate.parts.iter_mut().enumerate() {
        part.distance = distance_on_set(
            &FitProblem {
                template: &part.template.expr,
                sensors,
                set,
                start: &part.theta,
                low: &part.theta,
                high: &part.theta,
                bound: config.bound,
                output,
                weighting: config.weighting,
                ridge: config.ridge,
                seed: config.seed,
            },
            &part.theta,
        )
        .map_err(FitError::from)?;
    }
    Ok(candidate)
}

/// The smallest templates fitted for each output, combined closest first: every output's `k`
/// closest with each other's, `k` the smallest for which that makes `initial_simulated`
/// programs (for one output, simply its fitted templates, closest first).
fn initial_candidates(
    templates: &[Template],
    outputs: usize,
    sensors: &[String],
    set: &LabelledHistories,
    config: &SearchConfig,
    (watch, iteration): Watching,
) -> Result<Vec<Candidate>, SearchError> {
    let initial: Vec<(Template, Vec<f64>)> = templates
        .iter()
        .take(config.initial_templates.max(1))
        .map(|t| (t.clone(), vec![0.0; t.params]))
        .collect();
    let fitting = Tally::start(watch, iteration, Phase::Fitting, initial.len() * outputs);
    let mut per_output = Vec::with_capacity(outputs);
    for j in 0..outputs {
        let entries: Vec<(usize, Template, Vec<f64>)> = initial
            .iter()
            .map(|(t, start)| (j, t.clone(), start.clone()))
            .collect();
        let mut parts = fit_parts(&entries, sensors, set, config, &fitting)?;
        parts.sort_by(|a, b| a.distance.total_cmp(&b.distance));
        per_output.push(parts);
    }
    if outputs == 1 {
        let parts = per_output.pop().expect("one output");
        return Ok(parts.into_iter().map(|p| Candidate { parts: vec![p] }).collect());
    }
    let mut combos: Vec<Candidate> = first_choices(outputs, config.initial_simulated.max(1), initial.len())
        .into_iter()
        .map(|choice| Candidate {
            parts: choice
                .iter()
                .zip(&per_output)
                .map(|(&i, parts)| parts[i].clone())
                .collect(),
        })
        .collect();
    combos.sort_by(|a, b| a.distance().total_cmp(&b.distance()));
    Ok(combos)
}

/// Every choice, for each of `outputs` outputs, of one of the first `k` of `available` items,
/// with `k` the smallest that makes at least `wanted` choices (at most `available`), the first
/// output's choice varying slowest.
pub(crate) fn first_choices(outputs: usize, wanted: usize, available: usize) -> Vec<Vec<usize>> {
    let mut k: usize = 1;
    while k.pow(outputs as u32) < wanted && k < available {
        k += 1;
    }
    let mut choices: Vec<Vec<usize>> = vec![Vec::new()];
    for _ in 0..outputs {
        choices = choices
            .iter()
            .flat_map(|c| {
                (0..k).map(move |i| {
                    let mut next = c.clone();
                    next.push(i);
                    next
                })
            })
            .collect();
    }
    choices
}

/// The programs a tuning climbs from besides `best` (the search's answer): the best others of
/// `chosen` (every step's, with their scores) by score, each program once, `starts − 1` of
/// them (none for 0 or 1).
fn other_starts(best: &Candidate, mut chosen: Vec<(Candidate, f64)>, starts: usize) -> Vec<(Candidate, f64)> {
    // Stable: of equal scores the earlier step's comes first.
    chosen.sort_by(|a, b| b.1.total_cmp(&a.1));
    let mut texts = vec![best.log_text()];
    let mut others = Vec::new();
    for (candidate, reward) in chosen {
        if texts.len() >= starts.max(1) {
            break;
        }
        let text = candidate.log_text();
        if !texts.contains(&text) {
            texts.push(text);
            others.push((candidate, reward));
        }
    }
    others
}

/// The sketch's programs without an `if` that have a parameter to tune: one of each such
/// structure among `templates` but `except`'s, fitted to `set` as initialisation fits the
/// sketch's templates, each with its score (for several outputs, the combinations
/// initialisation would simulate, closest first, as many as there are such templates).
fn if_free_starts(
    spec: &dyn EnvFactory,
    templates: &[Template],
    outputs: usize,
    (sensors, set): (&[String], &LabelledHistories),
    config: &SearchConfig,
    (except, watching): (&[&Candidate], Watching),
) -> Result<Vec<(Candidate, f64)>, SearchError> {
    let if_free: Vec<Template> = templates
        .iter()
        .filter(|t| t.params > 0 && t.expr.if_count() == 0)
        .cloned()
        .collect();
    if if_free.is_empty() {
        return Ok(Vec::new());
    }
    let config = SearchConfig {
        initial_templates: if_free.len(),
        initial_simulated: if_free.len(),
        ..config.clone()
    };
    let structure = |c: &Candidate| {
        c.parts
            .iter()
            .map(|p| p.template.expr.clone())
            .collect::<Vec<_>>()
    };
    let taken: Vec<_> = except.iter().map(|c| structure(c)).collect();
    let fitted = initial_candidates(&if_free, outputs, sensors, set, &config, watching)?;
    let fresh: Vec<Candidate> = fitted
        .into_iter()
        .filter(|c| !taken.contains(&structure(c)))
        .take(if_free.len())
        .collect();
    scored(spec, fresh, &config, watching)
}

/// Whether `a` (a candidate and its score) is better than `b` under `objective`: the higher
/// score, or between scores the objective calls close, the one with fewer `if`s.
pub(crate) fn better(objective: &dyn Objective, a: (&Candidate, f64), b: (&Candidate, f64)) -> bool {
    if objective.close(a.1, b.1) && a.0.ifs() != b.0.ifs() {
        a.0.ifs() < b.0.ifs()
    } else {
        a.1 > b.1
    }
}

/// Of `fitted` (closest first), the first `count` simulated and the best taken; ties go to the
/// closer.
fn best_by_score(
    spec: &dyn EnvFactory,
    fitted: Vec<Candidate>,
    count: usize,
    config: &SearchConfig,
    watching: Watching,
) -> Result<(Candidate, f64), SearchError> {
    let pool = fitted.into_iter().take(count.max(1)).collect();
    let best = scored(spec, pool, config, watching)?
        .into_iter()
        .reduce(|top, next| {
            if better(&*config.objective, (&next.0, next.1), (&top.0, top.1)) {
                next
            } else {
                top
            }
        });
    Ok(best.expect("a pool holds at least one candidate"))
}

/// Each of `candidates` with its score, simulated one after the other in order, a stop
/// request honoured between them.
fn scored(
    spec: &dyn EnvFactory,
    candidates: Vec<Candidate>,
    config: &SearchConfig,
    (watch, iteration): Watching,
) -> Result<Vec<(Candidate, f64)>, SearchError> {
    let tally = Tally::start(watch, iteration, Phase::Simulating, candidates.len());
    let mut scored = Vec::with_capacity(candidates.len());
    for candidate in candidates {
        stop_point()?;
        let reward = score(spec, &candidate, config)?;
        tally.tick();
        scored.push((candidate, reward));
    }
    Ok(scored)
}

/// The current candidate refitted from its θ, then, for each output in turn, the candidates
/// whose template for that output is one regenerated subtree away from the current one,
/// shortest regenerated subtree first, each starting from the θ it inherits: fitted, closest
/// first, with how many templates were fitted. A root regenerated as an `if` that keeps the
/// current template as a branch counts as only what it adds, and inherits θ in that branch:
/// so a controller that does well grows a condition and an alternative around it, as the
/// paper's programs do, and does not wait behind every other regeneration of its root.
fn neighbourhood_pool(
    current: &Candidate,
    templates: &[Template],
    shapes: &[Shape],
    sensors: &[String],
    set: &LabelledHistories,
    config: &SearchConfig,
    watching: Watching,
) -> Result<(usize, Vec<Candidate>), SearchError> {
    let outputs = current.parts.len();
    let per_output = (config.pool_size / outputs).max(1);
    // Entries: each output's current template first, then the neighbours output by output.
    let mut entries: Vec<(usize, Template, Vec<f64>)> = current
        .parts
        .iter()
        .enumerate()
        .map(|(j, p)| (j, p.template.clone(), p.theta.clone()))
        .collect();
    for (j, part) in current.parts.iter().enumerate() {
        let shape = part.template.expr.shape();
        let mut neighbours: Vec<(usize, &Template)> = templates
            .iter()
            .zip(shapes)
            .filter_map(|(t, other)| {
                let grown = shape.wrapped_in(other).map(|(_, added)| added);
                match grown.or_else(|| shape.one_subtree_apart(other)) {
                    Some(0) | None => None,
                    Some(regenerated) => Some((regenerated, t)),
                }
            })
            .collect();
        neighbours.sort_by_key(|(regenerated, _)| *regenerated);
        entries.extend(neighbours.into_iter().take(per_output).map(|(_, t)| {
            let theta = t.expr.inherit_theta(&part.template.expr, &part.theta);
            (j, t.clone(), theta)
        }));
    }
    let fitting = Tally::start(watching.0, watching.1, Phase::Fitting, entries.len());
    let fitted = fit_parts(&entries, sensors, set, config, &fitting)?;
    let refit = Candidate {
        parts: fitted[..outputs].to_vec(),
    };
    let mut pool = vec![refit.clone()];
    pool.extend(
        entries[outputs..]
            .iter()
            .zip(&fitted[outputs..])
            .map(|((j, _, _), part)| refit.with(*j, part.clone())),
    );
    pool.sort_by(|a, b| a.distance().total_cmp(&b.distance()));
    Ok((entries.len(), pool))
}

/// Fits every `(output, template, start)` entry (in parallel), in the entries' order.
fn fit_parts(
    entries: &[(usize, Template, Vec<f64>)],
    sensors: &[String],
    set: &LabelledHistories,
    config: &SearchConfig,
    fitting: &Tally,
) -> Result<Vec<Part>, SearchError> {
    entries
        .par_iter()
        .enumerate()
        .map(|(i, (output, template, start))| {
            stop_point()?;
            let scales = parameter_scales(&template.expr, sensors, set).map_err(FitError::from)?;
            let low: Vec<f64> = scales.iter().map(|s| -config.bound * s).collect();
            let high: Vec<f64> = scales.iter().map(|s| config.bound * s).collect();
            let found = config.fitter.fit(&FitProblem {
                template: &template.expr,
                sensors,
                set,
                start,
                low: &low,
                high: &high,
                bound: config.bound,
                output: *output,
                weighting: config.weighting,
                ridge: config.ridge,
                seed: episode_seed(config.seed, i as u64),
            })?;
            fitting.tick();
            Ok(Part {
                template: template.clone(),
                theta: found.theta,
                distance: found.distance,
            })
        })
        .collect::<Result<Vec<_>, SearchError>>()
}

/// Ends the work under way once the process is asked to stop; the search's caller names the
/// iteration (`search` rewrites what this returns).
fn stop_point() -> Result<(), SearchError> {
    if pirl_core::stop::requested() {
        Err(SearchError::Stopped { iteration: 0 })
    } else {
        Ok(())
    }
}

/// The candidate as a program for `spec`, without `if`s whose branches agree; with several
/// outputs, each is named after its action.
pub(crate) fn program_of(spec: &dyn EnvFactory, candidate: &Candidate, config: &SearchConfig) -> Program {
    let env = spec.make();
    let names = match env.action_space() {
        ActionSpace::Continuous(space) if candidate.parts.len() > 1 => space.names().to_vec(),
        _ => Vec::new(),
    };
    Program {
        header: Header {
            env: Some(spec.id().to_string()),
            window: Some(config.window),
        },
        outputs: candidate
            .parts
            .iter()
            .enumerate()
            .map(|(j, part)| Output {
                name: names.get(j).cloned(),
                body: part.expr().without_idle_ifs(),
            })
            .collect(),
    }
}

/// The candidate as the search answers it: its program simplified over the environment's
/// sensor ranges, and what that removed.
pub(crate) fn answer_of(
    spec: &dyn EnvFactory,
    candidate: &Candidate,
    config: &SearchConfig,
) -> (Program, Vec<String>) {
    let env = spec.make();
    let space = env.observation_space();
    let ranges = ReadingRanges {
        sensors: space.names(),
        low: space.low(),
        high: space.high(),
        window: config.window,
    };
    let done = simplify_in_ranges(&program_of(spec, candidate, config), &ranges, DECIDE_TIMEOUT_MS);
    (done.program, done.removed)
}

/// How long the solver may take to decide one condition of an answer (ms); one it cannot
/// decide in time is kept.
const DECIDE_TIMEOUT_MS: u32 = 10_000;

fn policy_of(
    spec: &dyn EnvFactory,
    candidate: &Candidate,
    config: &SearchConfig,
) -> Result<ProgramPolicy, BindError> {
    let env = spec.make();
    ProgramPolicy::new(
        &program_of(spec, candidate, config),
        env.observation_space(),
        env.action_space(),
    )
}

/// The candidate's score over the search's reward episodes, by the search's objective.
pub(crate) fn score(
    spec: &dyn EnvFactory,
    candidate: &Candidate,
    config: &SearchConfig,
) -> Result<f64, SearchError> {
    score_program(spec, &program_of(spec, candidate, config), config)
}

/// A program's score over the search's reward episodes, in its environment and each
/// perturbation of it, by the search's objective.
pub(crate) fn score_program(
    spec: &dyn EnvFactory,
    program: &Program,
    config: &SearchConfig,
) -> Result<f64, SearchError> {
    let envs: Vec<&dyn EnvFactory> = std::iter::once(spec)
        .chain(config.perturbations.iter().map(|p| &*p.env as &dyn EnvFactory))
        .collect();
    score_in(&envs, program, config)
}

/// A program's score by the search's objective over the search's reward episodes in each of
/// `envs` together (the first's spaces bind it).
pub(crate) fn score_in(
    envs: &[&dyn EnvFactory],
    program: &Program,
    config: &SearchConfig,
) -> Result<f64, SearchError> {
    let env = envs[0].make();
    let policy = ProgramPolicy::new(program, env.observation_space(), env.action_space())?;
    // The same seeded episodes in each environment, in this order whatever the thread count.
    let episodes: Vec<Vec<Episode>> = envs
        .par_iter()
        .map(|env| {
            rollout(
                || env.make(),
                &policy,
                config.reward_episodes.max(1),
                config.seed ^ REWARD_SALT,
            )
        })
        .collect::<Result<_, _>>()?;
    Ok(config.objective.score(&episodes.concat()))
}

fn step_log(
    iteration: usize,
    set: &LabelledHistories,
    candidates: usize,
    chosen: &Candidate,
    reward: f64,
) -> Iteration {
    Iteration {
        iteration,
        histories: set.len(),
        candidates,
        tuned: false,
        distance: chosen.distance(),
        program: chosen.log_text(),
        reward,
    }
}

#[cfg(test)]
mod tests {
    use super::{other_starts, Candidate, Part};
    use pirl_lang::{Expr, Template};

    /// A one-part candidate, the constant `value` (the template `?0`).
    fn constant(value: f64) -> Candidate {
        Candidate {
            parts: vec![Part {
                template: Template {
                    expr: Expr::Param(0),
                    params: 1,
                },
                theta: vec![value],
                distance: 0.0,
            }],
        }
    }

    #[test]
    fn a_tuning_starts_from_the_answer_then_the_best_other_steps_each_once() {
        // The answer is not the best by score (a simpler program among close ones, say), and
        // a step may choose the same program again.
        let steps = vec![
            (constant(1.0), -3.0),
            (constant(2.0), -1.0),
            (constant(3.0), -2.0),
            (constant(2.0), -1.0),
            (constant(4.0), -2.0),
        ];
        let named = |starts: Vec<(Candidate, f64)>| -> Vec<(String, f64)> {
            starts.into_iter().map(|(c, r)| (c.log_text(), r)).collect()
        };
        let answer = constant(3.0);
        assert_eq!(
            named(other_starts(&answer, steps.clone(), 3)),
            named(vec![(constant(2.0), -1.0), (constant(4.0), -2.0)]),
            "best by score first, each program once and never the answer, ties to the earlier step"
        );
        for starts in [0, 1] {
            assert!(other_starts(&answer, steps.clone(), starts).is_empty());
        }
        assert_eq!(
            other_starts(&answer, steps, 10).len(),
            3,
            "as many as there are programs"
        );
    }
}
