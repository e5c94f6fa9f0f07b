//! Rounding a found program's constants for a reader: each to the fewest significant digits
//! that keep the program's actions on a set of histories (identical for discrete actions,
//! within a tolerance for continuous ones), and the whole program's score within a margin of
//! the unrounded one's. The unrounded program stays the search's answer; the rounded one is
//! printed beside it.

use crate::search::{score_program, SearchConfig, SearchError};
use pirl_core::{ActionSpace, Env, EnvFactory};
use pirl_lang::{CompiledExpr, HistoryBatch, Output, Program, Workspace};

/// How close a rounded program must stay to the unrounded one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rounding {
    /// For continuous actions: how far any output may move on any history (discrete actions
    /// must stay identical).
    pub action_tolerance: f64,
    /// How far the score may move, as the objective judges it (`Objective::agrees`): for the
    /// mean return, relative to the unrounded score's size (at least 1); for races, relative
    /// to the lap (or, for a race not finished, the reward driven), the race ending as before.
    pub score_margin: f64,
}

impl Default for Rounding {
    /// Outputs within 0.01 (a hundredth of the steering's half range), the score within 1%.
    fn default() -> Self {
        Self {
            action_tolerance: 0.01,
            score_margin: 0.01,
        }
    }
}

/// A rounded program and its score.
#[derive(Clone, Debug, PartialEq)]
pub struct Rounded {
    /// The program with its constants rounded (the unrounded one if no rounding kept the score).
    pub program: Program,
    /// Its score on the search's reward episodes.
    pub score: f64,
}

/// Rounds `program` (whose score is `score`) against its own outputs on `histories`, whose
/// sensors are `sensors`: outputs within `rounding`'s tolerance (for discrete actions,
/// identical), then tighter, down to exact, until the score stays within the margin; the
/// unrounded program if none does.
pub(crate) fn round_program(
    spec: &dyn EnvFactory,
    (program, score): (&Program, f64),
    (sensors, histories): (&[String], &HistoryBatch),
    config: &SearchConfig,
    rounding: &Rounding,
) -> Result<Rounded, SearchError> {
    let discrete = matches!(spec.make().action_space(), ActionSpace::Discrete { .. });
    let outputs: Vec<(pirl_lang::Expr, Vec<f64>)> = program
        .outputs
        .iter()
        .map(|o| {
            let mut values = Vec::new();
            let template = o.body.abstract_constants(&mut values);
            (template, values)
        })
        .collect();
    let compiled = outputs
        .iter()
        .map(|(template, _)| CompiledExpr::new(template, sensors, histories.window()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(crate::FitError::from)?;
    // Continuous outputs: the tolerance, then ten times tighter at each try (a race that
    // crashes can turn on the seventh digit of a gain), then exact.
    let tolerances: Vec<f64> = if discrete {
        vec![0.0]
    } else {
        (0..=6)
            .map(|k| rounding.action_tolerance / 10f64.powi(k))
            .chain([0.0])
            .collect()
    };
    for tolerance in tolerances {
        let rounded = Program {
            header: program.header.clone(),
            outputs: program
                .outputs
                .iter()
                .zip(&outputs)
                .zip(&compiled)
                .map(|((output, (template, values)), compiled)| Output {
                    name: output.name.clone(),
                    body: template.instantiate(&round_values(compiled, histories, values, tolerance)),
                })
                .collect(),
        };
        if rounded == *program {
            break;
        }
        let rounded_score = score_program(spec, &rounded, config)?;
        if config
            .objective
            .agrees(rounded_score, score, rounding.score_margin)
        {
            return Ok(Rounded {
                program: rounded,
                score: rounded_score,
            });
        }
    }
    Ok(Rounded {
        program: program.clone(),
        score,
    })
}

/// `values` (one output's constants, as `compiled`'s parameters), each in turn rounded to the
/// fewest significant digits that keep every output on `histories` within `tolerance` of the
/// unrounded ones, the ones before it already rounded.
fn round_values(
    compiled: &CompiledExpr,
    histories: &HistoryBatch,
    values: &[f64],
    tolerance: f64,
) -> Vec<f64> {
    let mut workspace = Workspace::new();
    let mut reference = vec![0.0; histories.len()];
    compiled.eval(histories, values, &mut workspace, &mut reference);
    let mut out = vec![0.0; histories.len()];
    let mut rounded = values.to_vec();
    for k in 0..rounded.len() {
        let original = rounded[k];
        for digits in 1..=17 {
            let candidate = round_to_digits(original, digits);
            if candidate == original {
                break;
            }
            rounded[k] = candidate;
            compiled.eval(histories, &rounded, &mut workspace, &mut out);
            let close = out
                .iter()
                .zip(&reference)
                .all(|(a, b)| a == b || (a - b).abs() <= tolerance);
            if close {
                break;
            }
            rounded[k] = original;
        }
    }
    rounded
}

/// `value` to `digits` significant digits, as the nearest float to that decimal.
fn round_to_digits(value: f64, digits: usize) -> f64 {
    format!("{value:.*e}", digits - 1).parse().unwrap_or(value)
}

#[cfg(test)]
mod tests {
    use super::round_to_digits;

    #[test]
    fn rounding_keeps_the_given_significant_digits() {
        assert_eq!(round_to_digits(4.068676435745234, 3), 4.07);
        assert_eq!(round_to_digits(-0.006201252395120038, 2), -0.0062);
        assert_eq!(round_to_digits(36.40543045082471, 1), 40.0);
        assert_eq!(round_to_digits(0.0, 3), 0.0);
    }
}
