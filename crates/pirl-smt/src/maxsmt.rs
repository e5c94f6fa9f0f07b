//! MaxSMT fitting: the θ satisfying the most weight of "the template imitates the oracle here".

use crate::interrupt::{in_fresh_context, no_ctrl_c, stopped};
use crate::number::real;
use crate::symbolic::on_history;
use pirl_core::History;
use pirl_lang::{EvalError, Expr};
use thiserror::Error;
use z3::ast::{Bool, Real};
use z3::{Optimize, SatResult};

/// What the template must reproduce on each history.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target<'a> {
    /// The oracle's discrete action per history.
    Discrete(&'a [usize]),
    /// The oracle's value of one continuous output per history, matched within `tolerance`.
    Continuous {
        /// The values.
        values: &'a [f64],
        /// How close counts as matching.
        tolerance: f64,
    },
}

/// How a MaxSMT fit runs.
#[derive(Clone, Debug, PartialEq)]
pub struct MaxSmtOptions {
    /// Z3's resource budget for the fit (its `rlimit`: a count of internal steps, so the same
    /// fit stops at the same point on any machine, unlike a time limit); when it runs out, the
    /// best model found so far is used.
    pub rlimit: u32,
    /// A wall-clock guard in milliseconds against a fit that would run away; the budget above
    /// is what normally ends a fit, and results are reproducible only while this never fires.
    pub timeout_ms: u32,
    /// Every parameter is kept within ±this (a hard constraint), so models stay meaningful.
    pub bound: f64,
    /// How far inside each comparison a model must lie, so that float rounding of θ keeps
    /// every condition's outcome (see the symbolic executor).
    pub margin: f64,
}

impl Default for MaxSmtOptions {
    fn default() -> Self {
        Self {
            rlimit: 2_000_000,
            timeout_ms: 60_000,
            bound: 1e3,
            margin: 1e-6,
        }
    }
}

/// A fitted θ and how much of the constraint weight it satisfies.
#[derive(Clone, Debug, PartialEq)]
pub struct MaxSmtFit {
    /// The parameters.
    pub theta: Vec<f64>,
    /// The weight of the soft constraints θ satisfies.
    pub satisfied: u64,
    /// The weight of all of them.
    pub total: u64,
    /// Whether Z3 proved the fit optimal (false when its budget cut it short).
    pub optimal: bool,
}

/// Why a MaxSMT fit failed.
#[derive(Debug, Error, PartialEq)]
pub enum MaxSmtError {
    /// The template does not run on the histories.
    #[error(transparent)]
    Eval(#[from] EvalError),
    /// Histories, targets and weights are not one each.
    #[error("{histories} histories, {targets} targets and {weights} weights: one each is needed")]
    Lengths {
        /// Histories given.
        histories: usize,
        /// Targets given.
        targets: usize,
        /// Weights given.
        weights: usize,
    },
    /// Z3 found no model within its budget.
    #[error("Z3 found no model within its budget (rlimit {0})")]
    NoModel(u32),
    /// The process was asked to stop (Ctrl-C) before the fit finished.
    #[error("the fit was interrupted")]
    Interrupted,
}

/// Fits the parameters of `template` so that it reproduces `target` on as much weight of
/// `histories` as possible (`weights`: one positive weight per history, or all 1).
pub fn fit_maxsmt(
    template: &Expr,
    sensor_names: &[String],
    histories: &[History],
    target: Target,
    weights: Option<&[u32]>,
    options: &MaxSmtOptions,
) -> Result<MaxSmtFit, MaxSmtError> {
    let targets = match target {
        Target::Discrete(actions) => actions.len(),
        Target::Continuous { values, .. } => values.len(),
    };
    let weight_count = weights.map_or(histories.len(), <[u32]>::len);
    if targets != histories.len() || weight_count != histories.len() {
        return Err(MaxSmtError::Lengths {
            histories: histories.len(),
            targets,
            weights: weight_count,
        });
    }
    // A fresh Z3 context per fit: results then depend on this fit's constraints alone, not
    // on what earlier fits left in the thread's context.
    match in_fresh_context(|| solve(template, sensor_names, histories, target, weights, options)) {
        Some(solved) if !stopped() => solved,
        // Not started, or a check cut short, which answers with whatever it had: not a fit.
        _ => Err(MaxSmtError::Interrupted),
    }
}

fn solve(
    template: &Expr,
    sensor_names: &[String],
    histories: &[History],
    target: Target,
    weights: Option<&[u32]>,
    options: &MaxSmtOptions,
) -> Result<MaxSmtFit, MaxSmtError> {
    let params: Vec<Real> = (0..template.param_count())
        .map(|i| Real::new_const(format!("theta{i}")))
        .collect();
    let optimize = Optimize::new();
    let mut z3_params = no_ctrl_c();
    z3_params.set_u32("rlimit", options.rlimit);
    z3_params.set_u32("timeout", options.timeout_ms);
    optimize.set_params(&z3_params);
    let bound = real(options.bound);
    let minus_bound = bound.unary_minus();
    for p in &params {
        optimize.assert(&Bool::and(&[p.le(&bound), p.ge(&minus_bound)]));
    }
    let mut constraints = Vec::with_capacity(histories.len());
    let mut total = 0u64;
    for (i, history) in histories.iter().enumerate() {
        let output = on_history(template, history, sensor_names, &params, Some(options.margin))?;
        let matches = match target {
            Target::Discrete(actions) => output.eq(real(actions[i] as f64)),
            Target::Continuous { values, tolerance } => {
                let (low, high) = (real(values[i] - tolerance), real(values[i] + tolerance));
                Bool::and(&[output.ge(&low), output.le(&high)])
            }
        };
        let weight = weights.map_or(1, |w| w[i].max(1));
        total += u64::from(weight);
        optimize.assert_soft(&matches, weight, None);
        constraints.push((matches, weight));
    }
    let optimal = optimize.check(&[]) == SatResult::Sat;
    let model = optimize
        .get_model()
        .ok_or(MaxSmtError::NoModel(options.timeout_ms))?;
    let theta = params
        .iter()
        .map(|p| model.eval(p, true).map_or(0.0, |v| v.approx_f64()))
        .collect();
    let satisfied = constraints
        .iter()
        .filter(|(c, _)| model.eval(c, true).and_then(|b| b.as_bool()) == Some(true))
        .map(|(_, w)| u64::from(*w))
        .sum();
    Ok(MaxSmtFit {
        theta,
        satisfied,
        total,
        optimal,
    })
}
