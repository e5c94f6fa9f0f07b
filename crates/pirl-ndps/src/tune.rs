//! Tuning: the θ of the program imitation chose, improved on the objective itself.
//!
//! Imitation chooses a program's structure and fits its θ to the oracle; the reward only
//! decides between the fitted candidates. Where the oracle does what no program of the sketch
//! can, the θ closest to the oracle are not those that drive best: the racing oracle's
//! throttle is bang-bang (on Aalborg, at 0 or 1 in two thirds of its steps), timed by what it
//! sees of the bend ahead, and programs holding an engine speed that lap Aalborg are farther
//! from it than those imitation prefers, which all leave the track or crawl. Tuning keeps the
//! structure imitation found and climbs from its θ, within a box around them, by the
//! objective: a step after the paper's Algorithm 1, which a search may leave out
//! (`SearchConfig::tuning`, `None`).
//!
//! The climber is the (1+1) evolution strategy with the one-fifth success rule (Rechenberg,
//! 1973; Kern et al., 2004): each try moves every parameter by a normal draw times the step
//! (a fraction of its box), and is kept if it scores at least as well as the best so far;
//! the step widens after a success and narrows after a failure, so that about one try in
//! five succeeds. Only the order of scores matters to it, which suits a race's: any finish
//! far above any race cut off, far above any crash, with small differences within each,
//! where a model of the values (Bayesian optimisation's) sees little but the tiers. Tuning the
//! racing tables' Aalborg programs with 120 races each, it lapped in every trial, where
//! Bayesian optimisation of the same box left some crawling.
//!
//! Climbing on the car exactly as simulated leaves a program at that car's limit, past a car
//! a little different's (real TORCS's, or the same car on another track): tuned on CG
//! Speedway 1 alone, the racing tables' programs of seeds 0–2 crashed there with 0.95 of the
//! grip, and on both tracks they had never seen. A tuning given `perturbations` scores every
//! try in them too, and so climbs to programs that keep a margin, ranked by the objective's
//! `rank_across` of its scores (for a race: the races finished first, then the worst).

use crate::bayes::gaussian;
use crate::histories::LabelledHistories;
use crate::progress::{Phase, Tally};
use crate::scale::parameter_scales;
use crate::search::{
    program_of, score, score_in, score_program, Candidate, Perturbation, SearchConfig, SearchError, Watching,
};
use pirl_core::{episode_seed, SplitMix64};
use rayon::prelude::*;

/// How a search tunes the program it found.
#[derive(Clone, Debug)]
pub struct Tuning {
    /// Programs tried, each scored by the objective over the search's reward episodes (the
    /// found program's score is known already).
    pub evaluations: usize,
    /// How far each parameter may move: within ±`reach` times its own size, or times a tenth
    /// of its scale (`parameter_scales`: a term worth a tenth of an action) where that is
    /// larger, so that a parameter fitted at 0 may move too. 1 lets a gain fall to nothing
    /// or double; 0 (or a negative or non-finite reach) moves nothing.
    pub reach: f64,
    /// Environments each try is also scored in, beside the search's own (with its
    /// perturbations), each by the search's objective; a try ranks by the objective's
    /// `rank_across` of these scores (none: by the search's objective alone). A program tuned
    /// with them may score less than the one found by the search's objective: the price of
    /// its margin.
    pub perturbations: Vec<Perturbation>,
}

/// The first step, as a fraction of each parameter's box half-width.
const FIRST_STEP: f64 = 0.3;
/// The step's growth after a success; a failure shrinks it by this to the power −1/4, so
/// that it stays put when one try in five succeeds.
const GROWTH: f64 = 1.5;

/// Seeds of the tuning's draws are drawn apart from those of fits.
const TUNING_SALT: u64 = 0x7a4e_0000_5eed_0002;

/// `best` (whose score is `reward`) with its θ tuned by `tuning`, and its score by the
/// search's objective, or `best` itself if no tuned θ scored better on the tuning's. A stop
/// request ends the tuning early with the best θ scored by then.
pub(crate) fn tune(
    spec: &dyn pirl_core::EnvFactory,
    (best, reward): (&Candidate, f64),
    (sensors, set): (&[String], &LabelledHistories),
    config: &SearchConfig,
    tuning: &Tuning,
    (watch, iteration): Watching,
) -> Result<(Candidate, f64), SearchError> {
    let start = best.theta();
    let mut scales = Vec::with_capacity(start.len());
    for part in &best.parts {
        scales
            .extend(parameter_scales(&part.template.expr, sensors, set).map_err(crate::fit::FitError::from)?);
    }
    // A negative or non-finite reach leaves nothing to move.
    let reach = if tuning.reach.is_finite() {
        tuning.reach.max(0.0)
    } else {
        0.0
    };
    let half_widths: Vec<f64> = start
        .iter()
        .zip(&scales)
        .map(|(t, s)| reach * t.abs().max(0.1 * s))
        .collect();
    let tally = Tally::start(watch, iteration, Phase::Tuning, tuning.evaluations);
    let mut rng = SplitMix64::new(episode_seed(config.seed, TUNING_SALT));
    let found = if tuning.perturbations.is_empty() {
        reward
    } else {
        tuning_score(spec, best, config, tuning)?
    };
    let (mut theta, mut top) = (start.clone(), found);
    let mut step = FIRST_STEP;
    // The found program's score is known (in the perturbations, scored above): every
    // evaluation is a try.
    for _ in 0..tuning.evaluations {
        if pirl_core::stop::requested() {
            break;
        }
        let tried: Vec<f64> = theta
            .iter()
            .zip(&start)
            .zip(&half_widths)
            .map(|((t, s), w)| (t + step * w * gaussian(&mut rng)).clamp(s - w, s + w))
            .collect();
        let tried_score = tuning_score(spec, &best.with_theta(&tried), config, tuning)?;
        tally.tick();
        if tried_score >= top {
            (theta, top) = (tried, tried_score);
            step = (step * GROWTH).min(1.0);
        } else {
            step *= GROWTH.powf(-0.25);
        }
    }
    if top <= found {
        return Ok((best.clone(), reward));
    }
    let tuned = best.with_theta(&theta);
    let tuned_reward = if tuning.perturbations.is_empty() {
        top
    } else {
        score(spec, &tuned, config)?
    };
    Ok((tuned, tuned_reward))
}

/// `candidate`'s score by the tuning: by the search's objective, or with perturbations the
/// objective's rank of that and its score in each of them.
fn tuning_score(
    spec: &dyn pirl_core::EnvFactory,
    candidate: &Candidate,
    config: &SearchConfig,
    tuning: &Tuning,
) -> Result<f64, SearchError> {
    if tuning.perturbations.is_empty() {
        return score(spec, candidate, config);
    }
    let program = program_of(spec, candidate, config);
    let (own, perturbed) = rayon::join(
        || score_program(spec, &program, config),
        || {
            tuning
                .perturbations
                .par_iter()
                .map(|p| score_in(&[&*p.env], &program, config))
                .collect::<Result<Vec<f64>, _>>()
        },
    );
    let mut scores = perturbed?;
    scores.insert(0, own?);
    Ok(config.objective.rank_across(&scores))
}
