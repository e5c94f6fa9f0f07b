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

use crate::bayes::gaussian;
use crate::histories::LabelledHistories;
use crate::progress::{Phase, Tally};
use crate::scale::parameter_scales;
use crate::search::{score, Candidate, SearchConfig, SearchError, Watching};
use pirl_core::{episode_seed, SplitMix64};

/// How a search tunes the program it found.
#[derive(Clone, Debug, PartialEq)]
pub struct Tuning {
    /// Programs tried, each scored by the objective over the search's reward episodes (the
    /// found program's score is known already).
    pub evaluations: usize,
    /// How far each parameter may move: within ±`reach` times its own size, or times a tenth
    /// of its scale (`parameter_scales`: a term worth a tenth of an action) where that is
    /// larger, so that a parameter fitted at 0 may move too. 1 lets a gain fall to nothing
    /// or double; 0 (or a negative or non-finite reach) moves nothing.
    pub reach: f64,
}

/// The first step, as a fraction of each parameter's box half-width.
const FIRST_STEP: f64 = 0.3;
/// The step's growth after a success; a failure shrinks it by this to the power −1/4, so
/// that it stays put when one try in five succeeds.
const GROWTH: f64 = 1.5;

/// Seeds of the tuning's draws are drawn apart from those of fits.
const TUNING_SALT: u64 = 0x7a4e_0000_5eed_0002;

/// `best` (whose score is `reward`) with its θ tuned by `tuning`, and its score, or `best`
/// itself if no tuned θ scored better. A stop request ends the tuning early with the best θ
/// scored by then.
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
    let (mut theta, mut top) = (start.clone(), reward);
    let mut step = FIRST_STEP;
    // The found program's score is known: every evaluation is a try.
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
        let tried_score = score(spec, &best.with_theta(&tried), config)?;
        tally.tick();
        if tried_score >= top {
            (theta, top) = (tried, tried_score);
            step = (step * GROWTH).min(1.0);
        } else {
            step *= GROWTH.powf(-0.25);
        }
    }
    Ok(if top > reward {
        (best.with_theta(&theta), top)
    } else {
        (best.clone(), reward)
    })
}
