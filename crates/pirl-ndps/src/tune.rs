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
//!
//! Which program a tuning climbs from matters as much: the search's answer is the best of its
//! steps by score, or among close scores the one with fewer `if`s, and a margin may suit
//! another structure better. On the racing tables' CG Speedway 1 oracles of seeds 0 and 1
//! the answer had one `if` fewer than a step that lapped 0.08 and 0.46 s faster (scores the
//! race objective calls close); tuned with a margin from the answer alone, they lapped in
//! 71.77 and 68.74 s by the step count; from both, the climb from that step won, in 52.04 and
//! 58.25 s. A tuning with more than one of `starts` shares half its budget among climbs from
//! the answer and the best other steps, and gives the other half to the climb that ranks best
//! by then: one round of successive halving (Jamieson and Talwalkar, 2016), for the price of
//! one scoring of each start.
//!
//! The structure can matter more than any θ of it. On Pendulum-v1 a single PID term on the
//! angle's sine swings the pendulum up and holds it there once its derivative gain is several
//! times what imitation of the TD3 oracle fits (19 for Table 6's seed-1 oracle, where the
//! programs that hold it have 60 to 120); untuned it scores below the `if`s imitation prefers,
//! so neither the search nor a projection from an `if` program ever keeps it, and no tuning of
//! those `if`s comes near it. Nor does the PID term on the angular velocity, which untuned
//! scores better than the sine's. A tuning with `if_free_starts` also climbs from the
//! sketch's programs without an `if`, one of each structure, fitted to the same histories, as
//! more starts.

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
    /// starts' own scores are not counted: the answer's is known already, and with
    /// perturbations each start is scored in them once more).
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
    /// Programs the tuning climbs from: the search's answer and, for more than 1, the best
    /// others of its steps (by score, distinct). Half the budget is shared among them, and
    /// the other half continues the climb that ranks best by then. 0 or 1: the answer alone.
    pub starts: usize,
    /// The least step, as a fraction of each parameter's box half-width (0 to 1), below which
    /// failures no longer narrow it. An `if`'s condition makes the objective a landscape of
    /// ledges, on which the one-fifth rule, failing at every ledge's edge, narrows the step to
    /// nothing and the climb stops near where it started. 0: the step narrows without end.
    pub min_step: f64,
    /// Whether the tuning also climbs from the sketch's programs without an `if`, one of each
    /// structure (its templates of no `if` and at least one parameter, fitted to the search's
    /// histories) but those it climbs from already: more starts, sharing the budget as
    /// `starts` do. Imitation may prefer a structure whose θ no tuning makes good to a simpler
    /// one that tunes far (Pendulum-v1's).
    pub if_free_starts: bool,
}

impl Tuning {
    /// This tuning with `evaluations` programs tried; none for 0, the paper's search.
    pub fn with_evaluations(self, evaluations: usize) -> Option<Self> {
        (evaluations > 0).then_some(Self { evaluations, ..self })
    }

    /// [`Tuning::min_step`] within 0 to 1 (0 if it is not a number).
    fn least_step(&self) -> f64 {
        if self.min_step.is_nan() {
            0.0
        } else {
            self.min_step.clamp(0.0, 1.0)
        }
    }
}

/// The first step, as a fraction of each parameter's box half-width.
const FIRST_STEP: f64 = 0.3;
/// The step's growth after a success; a failure shrinks it by this to the power −1/4, so
/// that it stays put when one try in five succeeds.
const GROWTH: f64 = 1.5;

/// Seeds of the tuning's draws are drawn apart from those of fits.
const TUNING_SALT: u64 = 0x7a4e_0000_5eed_0002;

/// The best of the search's answer `best` (whose score is `reward`) and the `others` it
/// climbs from too (each with its score by the search's objective), its θ tuned by `tuning`,
/// and its score by the search's objective; `best` itself if nothing scored better on the
/// tuning's. With others, half the budget is shared among the climbs and the other half
/// continues the one that ranks best by then (one round of successive halving). A stop
/// request ends the tuning early with the best θ scored by then.
pub(crate) fn tune(
    spec: &dyn pirl_core::EnvFactory,
    (best, reward): (&Candidate, f64),
    others: &[(Candidate, f64)],
    (sensors, set): (&[String], &LabelledHistories),
    config: &SearchConfig,
    tuning: &Tuning,
    (watch, iteration): Watching,
) -> Result<(Candidate, f64), SearchError> {
    let starts = std::iter::once((best, reward)).chain(others.iter().map(|(c, r)| (c, *r)));
    // A negative or non-finite reach leaves nothing to move.
    let reach = if tuning.reach.is_finite() {
        tuning.reach.max(0.0)
    } else {
        0.0
    };
    let mut climbs = Vec::with_capacity(1 + others.len());
    for (index, (start, start_reward)) in starts.enumerate() {
        let score = if tuning.perturbations.is_empty() {
            start_reward
        } else {
            tuning_score(spec, start, config, tuning)?
        };
        let salt = TUNING_SALT.wrapping_add(index as u64);
        climbs.push(Climb::new(
            start,
            score,
            (sensors, set),
            reach,
            episode_seed(config.seed, salt),
        )?);
    }
    let found = climbs[0].top;
    let tally = Tally::start(watch, iteration, Phase::Tuning, tuning.evaluations);
    let tries = |climb: &mut Climb, count: usize| -> Result<(), SearchError> {
        for _ in 0..count {
            if pirl_core::stop::requested() {
                break;
            }
            climb.try_once(spec, config, tuning)?;
            tally.tick();
        }
        Ok(())
    };
    // With one start, its climb simply takes both halves.
    let shared = tuning.evaluations / 2 / climbs.len();
    for climb in &mut climbs {
        tries(climb, shared)?;
    }
    // The first climb that ranks best: a tie goes to the search's answer.
    let leader = (1..climbs.len()).fold(0, |leader, i| {
        if climbs[i].top > climbs[leader].top {
            i
        } else {
            leader
        }
    });
    let winner = &mut climbs[leader];
    tries(winner, tuning.evaluations - shared * (1 + others.len()))?;
    if leader == 0 && winner.top <= found {
        return Ok((best.clone(), reward));
    }
    let tuned = winner.start.with_theta(&winner.theta);
    let tuned_reward = if tuning.perturbations.is_empty() {
        winner.top
    } else {
        score(spec, &tuned, config)?
    };
    Ok((tuned, tuned_reward))
}

/// A (1+1) evolution strategy's climb from one program's θ.
struct Climb<'c> {
    /// The program climbed from.
    start: &'c Candidate,
    /// Its θ, the centre of the box.
    origin: Vec<f64>,
    /// How far each parameter may move from its origin.
    half_widths: Vec<f64>,
    /// The best θ so far, and its score by the tuning.
    theta: Vec<f64>,
    top: f64,
    /// The next try's step, as a fraction of each half-width.
    step: f64,
    rng: SplitMix64,
}

impl<'c> Climb<'c> {
    /// A climb from `start`, whose score by the tuning is `score`, within ±`reach` of its θ
    /// (times a tenth of each parameter's scale in `set` where that is larger).
    fn new(
        start: &'c Candidate,
        score: f64,
        (sensors, set): (&[String], &LabelledHistories),
        reach: f64,
        seed: u64,
    ) -> Result<Self, SearchError> {
        let origin = start.theta();
        let mut scales = Vec::with_capacity(origin.len());
        for part in &start.parts {
            scales.extend(
                parameter_scales(&part.template.expr, sensors, set).map_err(crate::fit::FitError::from)?,
            );
        }
        let half_widths = origin
            .iter()
            .zip(&scales)
            .map(|(t, s)| reach * t.abs().max(0.1 * s))
            .collect();
        Ok(Self {
            start,
            theta: origin.clone(),
            origin,
            half_widths,
            top: score,
            step: FIRST_STEP,
            rng: SplitMix64::new(seed),
        })
    }

    /// Scores one try around the best θ so far, keeps it if it scores at least as well, and
    /// widens or narrows the step by the one-fifth rule.
    fn try_once(
        &mut self,
        spec: &dyn pirl_core::EnvFactory,
        config: &SearchConfig,
        tuning: &Tuning,
    ) -> Result<(), SearchError> {
        let tried: Vec<f64> = self
            .theta
            .iter()
            .zip(&self.origin)
            .zip(&self.half_widths)
            .map(|((t, o), w)| (t + self.step * w * gaussian(&mut self.rng)).clamp(o - w, o + w))
            .collect();
        let tried_score = tuning_score(spec, &self.start.with_theta(&tried), config, tuning)?;
        let success = tried_score >= self.top;
        if success {
            (self.theta, self.top) = (tried, tried_score);
        }
        self.step = next_step(self.step, success, tuning.least_step());
        Ok(())
    }
}

/// The one-fifth rule: the step after a try, wider after a success (at most the whole box),
/// narrower after a failure (never below `least`).
fn next_step(step: f64, success: bool, least: f64) -> f64 {
    if success {
        (step * GROWTH).min(1.0)
    } else {
        (step * GROWTH.powf(-0.25)).max(least)
    }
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

#[cfg(test)]
mod tests {
    use super::{next_step, Tuning, FIRST_STEP};

    #[test]
    fn the_step_narrows_on_failures_down_to_the_least_step_and_widens_on_successes_up_to_the_box() {
        let failures = |least: f64| (0..100).fold(FIRST_STEP, |step, _| next_step(step, false, least));
        assert!(
            failures(0.0) < 1e-3,
            "without a floor the step narrows without end"
        );
        assert_eq!(failures(0.1), 0.1);
        // Four failures undo one success: one try in five succeeding keeps the step.
        let kept = (0..4).fold(next_step(FIRST_STEP, true, 0.0), |s, _| next_step(s, false, 0.0));
        assert!((kept - FIRST_STEP).abs() < 1e-12);
        assert_eq!((0..10).fold(FIRST_STEP, |s, _| next_step(s, true, 0.0)), 1.0);
        let tuning = |min_step| Tuning {
            evaluations: 1,
            reach: 1.0,
            perturbations: Vec::new(),
            starts: 1,
            min_step,
            if_free_starts: false,
        };
        for (given, least) in [(0.1, 0.1), (-1.0, 0.0), (2.0, 1.0), (f64::NAN, 0.0)] {
            assert_eq!(tuning(given).least_step(), least, "min_step {given}");
        }
    }
}
