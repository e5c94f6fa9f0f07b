//! Fitting a template's parameters θ to imitate the oracle on a labelled history set.
//!
//! Two fitters, as the paper has:
//! - Bayesian optimisation. For continuous outputs it searches the parameters the template is
//!   not linear in, each evaluation solving the linear ones (the PID gains) exactly by least
//!   squares and scoring the summed Euclidean distance to the oracle; for discrete outputs it
//!   minimises the (Q-weighted) mismatch count over every parameter.
//! - MaxSMT (Z3): the θ satisfying the most weight of "the template gives the oracle's action"
//!   over an evenly spaced subsample of the histories.
//!
//! Either way the distance reported is over the whole set, so fits compare like with like.

use crate::bayes::{minimize, BayesConfig};
use crate::distance::{continuous_distance, discrete_distance, Weighting};
use crate::histories::{LabelledHistories, Labels};
use crate::least_squares::{least_squares, linear_params};
use pirl_core::History;
use pirl_lang::{CompiledExpr, EvalError, Expr, Workspace};
use pirl_smt::{fit_maxsmt, MaxSmtError, MaxSmtOptions, Target};
use thiserror::Error;

/// Fitted parameters and the distance they reach.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The parameters.
    pub theta: Vec<f64>,
    /// The imitation distance with them.
    pub distance: f64,
}

/// The method that fits θ.
#[derive(Clone, Debug, PartialEq)]
pub enum Fitter {
    /// Bayesian optimisation (with least squares for linear parameters).
    Bayes(BayesConfig),
    /// MaxSMT over at most `max_histories` histories; continuous outputs match within
    /// `tolerance`.
    MaxSmt {
        /// Z3's limits.
        options: MaxSmtOptions,
        /// The subsample's size.
        max_histories: usize,
        /// How close a continuous output must come to count as matching.
        tolerance: f64,
    },
}

/// Why a fit failed.
#[derive(Debug, Error, PartialEq)]
pub enum FitError {
    /// The template does not run on the set's histories.
    #[error(transparent)]
    Eval(#[from] EvalError),
    /// Z3 could not fit it.
    #[error(transparent)]
    MaxSmt(#[from] MaxSmtError),
}

/// Where and how hard to search.
#[derive(Clone, Debug, PartialEq)]
pub struct FitOptions {
    /// The search box per parameter, low then high.
    pub low: Vec<f64>,
    /// See `low`.
    pub high: Vec<f64>,
    /// Which fitter, and its budget.
    pub fitter: Fitter,
    /// How discrete mismatches are weighed.
    pub weighting: Weighting,
    /// For continuous labels: which action output the template drives, and its scale.
    pub output: usize,
    /// See `output`.
    pub scale: f64,
    /// Least squares' ridge on the linear gains, relative to each gain's curvature: 0 solves
    /// exactly; a little keeps nearly collinear gains from cancelling at huge values.
    pub ridge: f64,
}

/// Fits `template` (reading sensors `sensor_names`) to the oracle's labels in `set`, from
/// `start`. The answer is never farther than `start` itself: MaxSMT fits a subsample, and
/// a neighbour's inherited θ may already imitate better than what it finds.
pub fn fit(
    template: &Expr,
    sensor_names: &[String],
    set: &LabelledHistories,
    start: &[f64],
    options: &FitOptions,
) -> Result<Fit, FitError> {
    if let Fitter::MaxSmt {
        options: z3,
        max_histories,
        tolerance,
    } = &options.fitter
    {
        let found = fit_maxsmt_on(
            template,
            sensor_names,
            set,
            options,
            z3,
            *max_histories,
            *tolerance,
        )?;
        let from_start = distance_on_set(template, sensor_names, set, start, options)?;
        return Ok(if from_start <= found.distance {
            Fit {
                theta: start.to_vec(),
                distance: from_start,
            }
        } else {
            found
        });
    }
    let compiled = CompiledExpr::new(template, sensor_names, set.batch.window())?;
    let params = compiled.params();
    assert!(
        start.len() >= params && options.low.len() >= params && options.high.len() >= params,
        "one start value and bound per parameter"
    );
    let mut workspace = Workspace::new();
    let mut outputs = vec![0.0; set.len()];
    match &set.labels {
        Labels::Discrete { .. } => {
            let mut distance = |theta: &[f64]| {
                compiled.eval(&set.batch, theta, &mut workspace, &mut outputs);
                discrete_distance(&outputs, &set.labels, options.weighting)
            };
            Ok(search(
                &mut distance,
                &(0..params).collect::<Vec<_>>(),
                start,
                options,
            ))
        }
        Labels::Continuous { outputs: oracle } => {
            let targets = &oracle[options.output];
            let linear = linear_params(template);
            let free: Vec<usize> = (0..params).filter(|i| !linear.contains(i)).collect();
            let mut best_theta = start[..params].to_vec();
            let mut best = f64::INFINITY;
            let mut distance = |theta: &[f64]| {
                let theta = least_squares(
                    &compiled,
                    &set.batch,
                    targets,
                    theta,
                    &linear,
                    options.ridge,
                    &mut workspace,
                );
                compiled.eval(&set.batch, &theta, &mut workspace, &mut outputs);
                let d = continuous_distance(&[&outputs], &[targets], &[options.scale]);
                if d < best {
                    best = d;
                    best_theta = theta;
                }
                d
            };
            let found = search(&mut distance, &free, start, options);
            // The best evaluation's θ includes its least-squares gains.
            Ok(Fit {
                theta: best_theta,
                distance: found.distance.min(best),
            })
        }
    }
}

/// Minimises `distance` over the parameters `free` (the others stay at `start`).
fn search(
    distance: &mut dyn FnMut(&[f64]) -> f64,
    free: &[usize],
    start: &[f64],
    options: &FitOptions,
) -> Fit {
    let mut theta = start.to_vec();
    if free.is_empty() {
        let d = distance(&theta);
        return Fit { theta, distance: d };
    }
    let low: Vec<f64> = free.iter().map(|&i| options.low[i]).collect();
    let high: Vec<f64> = free.iter().map(|&i| options.high[i]).collect();
    let from: Vec<f64> = free.iter().map(|&i| start[i]).collect();
    let found = minimize(
        |x| {
            let mut full = start.to_vec();
            for (&i, v) in free.iter().zip(x) {
                full[i] = *v;
            }
            distance(&full)
        },
        &low,
        &high,
        &from,
        match &options.fitter {
            Fitter::Bayes(config) => config,
            Fitter::MaxSmt { .. } => unreachable!("MaxSMT fits do not search"),
        },
    );
    for (&i, v) in free.iter().zip(&found.x) {
        theta[i] = *v;
    }
    Fit {
        theta,
        distance: found.value,
    }
}

/// MaxSMT on an evenly spaced subsample, then the distance of its θ over the whole set.
fn fit_maxsmt_on(
    template: &Expr,
    sensor_names: &[String],
    set: &LabelledHistories,
    options: &FitOptions,
    z3: &MaxSmtOptions,
    max_histories: usize,
    tolerance: f64,
) -> Result<Fit, FitError> {
    let n = set.len();
    let step = n.div_ceil(max_histories.max(1)).max(1);
    let chosen: Vec<usize> = (0..n).step_by(step).collect();
    let histories: Vec<History> = chosen.iter().map(|&i| set.histories()[i].clone()).collect();
    let theta = match &set.labels {
        Labels::Discrete { actions, q, n: count } => {
            let chosen_actions: Vec<usize> = chosen.iter().map(|&i| actions[i]).collect();
            // Weighted by how much the oracle prefers its action over the worst one.
            let weights: Option<Vec<u32>> = match (options.weighting, q) {
                (Weighting::QGap, Some(q)) => Some(
                    chosen
                        .iter()
                        .map(|&i| {
                            let row = &q[i * count..(i + 1) * count];
                            let worst = row.iter().copied().fold(f32::INFINITY, f32::min);
                            ((row[actions[i]] - worst) * 1000.0).round().max(1.0) as u32
                        })
                        .collect(),
                ),
                _ => None,
            };
            fit_maxsmt(
                template,
                sensor_names,
                &histories,
                Target::Discrete(&chosen_actions),
                weights.as_deref(),
                z3,
            )?
            .theta
        }
        Labels::Continuous { outputs } => {
            let values: Vec<f64> = chosen.iter().map(|&i| outputs[options.output][i]).collect();
            let target = Target::Continuous {
                values: &values,
                tolerance,
            };
            fit_maxsmt(template, sensor_names, &histories, target, None, z3)?.theta
        }
    };
    let distance = distance_on_set(template, sensor_names, set, &theta, options)?;
    Ok(Fit { theta, distance })
}

/// The imitation distance of `template` under `theta` over the whole set.
fn distance_on_set(
    template: &Expr,
    sensor_names: &[String],
    set: &LabelledHistories,
    theta: &[f64],
    options: &FitOptions,
) -> Result<f64, EvalError> {
    let compiled = CompiledExpr::new(template, sensor_names, set.batch.window())?;
    let mut outputs = vec![0.0; set.len()];
    compiled.eval(&set.batch, theta, &mut Workspace::new(), &mut outputs);
    Ok(match &set.labels {
        Labels::Discrete { .. } => discrete_distance(&outputs, &set.labels, options.weighting),
        Labels::Continuous { outputs: oracle } => {
            continuous_distance(&[&outputs], &[&oracle[options.output]], &[options.scale])
        }
    })
}
