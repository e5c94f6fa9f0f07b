//! Fitting a template's parameters θ to imitate the oracle on a labelled history set.
//!
//! Continuous outputs: Bayesian optimisation over the parameters the template is not linear in,
//! each evaluation solving the linear ones (the PID gains) exactly by least squares, and scoring
//! the summed Euclidean distance to the oracle. Discrete outputs: Bayesian optimisation of the
//! (Q-weighted) mismatch count over every parameter.

use crate::bayes::{minimize, BayesConfig};
use crate::distance::{continuous_distance, discrete_distance, Weighting};
use crate::histories::{LabelledHistories, Labels};
use crate::least_squares::{least_squares, linear_params};
use pirl_lang::{CompiledExpr, EvalError, Expr, Workspace};

/// Fitted parameters and the distance they reach.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The parameters.
    pub theta: Vec<f64>,
    /// The imitation distance with them.
    pub distance: f64,
}

/// Where and how hard to search.
#[derive(Clone, Debug, PartialEq)]
pub struct FitOptions {
    /// The search box per parameter, low then high.
    pub low: Vec<f64>,
    /// See `low`.
    pub high: Vec<f64>,
    /// The Bayesian optimiser's budget and seed.
    pub bayes: BayesConfig,
    /// How discrete mismatches are weighed.
    pub weighting: Weighting,
    /// For continuous labels: which action output the template drives, and its scale.
    pub output: usize,
    /// See `output`.
    pub scale: f64,
}

/// Fits `template` (reading sensors `sensor_names`) to the oracle's labels in `set`, from
/// `start`.
pub fn fit(
    template: &Expr,
    sensor_names: &[String],
    set: &LabelledHistories,
    start: &[f64],
    options: &FitOptions,
) -> Result<Fit, EvalError> {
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
                let theta = least_squares(&compiled, &set.batch, targets, theta, &linear, &mut workspace);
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
        &options.bayes,
    );
    for (&i, v) in free.iter().zip(&found.x) {
        theta[i] = *v;
    }
    Fit {
        theta,
        distance: found.value,
    }
}
