//! What a program search maximises.

use crate::{Episode, ReturnStats};

/// What makes one program better than another, judged from the episodes it played (the same
/// seeded episodes for every program): a higher score is better. A search takes any; pirl
/// has the mean return ([`MeanReturn`]) and, for races, the average lap
/// (`pirl_envs::racing::race::RaceScore`).
pub trait Objective: Send + Sync + std::fmt::Debug {
    /// The score of a program that played `episodes`.
    fn score(&self, episodes: &[Episode]) -> f64;

    /// Whether two scores are close enough for the simpler program (fewer `if`s) to be
    /// preferred, as the paper prefers it between lap times within a second. Never, by default.
    fn close(&self, _a: f64, _b: f64) -> bool {
        false
    }

    /// Whether score `a` reports what `b` does within `margin`, a fraction: what rounding a
    /// program's constants may change of its result. By default, `a` within `margin` of
    /// `b`'s size (at least 1).
    fn agrees(&self, a: f64, b: f64, margin: f64) -> bool {
        (a - b).abs() <= margin * b.abs().max(1.0)
    }

    /// A score in words, for logs and reports.
    fn describe(&self, score: f64) -> String {
        format!("score {score:.2}")
    }

    /// How a program ranks by its scores in several environments, one by [`Objective::score`]
    /// in each, for a climb that keeps a margin over environments a little different from
    /// its own (`pirl_ndps::Tuning::perturbations`): higher is better. By default their mean.
    fn rank_across(&self, scores: &[f64]) -> f64 {
        scores.iter().sum::<f64>() / scores.len().max(1) as f64
    }
}

/// The mean return over the episodes: Gymnasium's measure, and Table 6's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MeanReturn;

impl Objective for MeanReturn {
    fn score(&self, episodes: &[Episode]) -> f64 {
        ReturnStats::of(episodes).map_or(f64::NEG_INFINITY, |stats| stats.mean)
    }

    fn describe(&self, score: f64) -> String {
        format!("mean return {score:.2}")
    }
}
