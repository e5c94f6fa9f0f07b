//! Fitting a template's parameters θ to imitate the oracle on a labelled history set.
//!
//! Two fitters, as the paper has:
//! - Bayesian optimisation. For continuous outputs it searches the parameters the template is
//!   not linear in, each evaluation solving the linear ones (the PID gains) exactly by least
//!   squares and scoring the summed Euclidean distance to the oracle (of the program's outputs
//!   as the environment clips them); for discrete outputs it
//!   minimises the (Q-weighted) mismatch count over every parameter.
//! - MaxSMT (Z3): the θ satisfying the most weight of "the template gives the oracle's action"
//!   over an evenly spaced subsample of the histories.
//!
//! Either way the distance reported is over the whole set, so fits compare like with like.
//! Both are [`Fitter`]s; the search takes any.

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

/// One fit the search asks for: a template, the histories and labels it imitates, where to
/// start and where to look.
#[derive(Clone, Copy, Debug)]
pub struct FitProblem<'a> {
    /// The template, its parameters `?0`, `?1`, … to fit.
    pub template: &'a Expr,
    /// The names of the sensors the template reads, in the histories' order.
    pub sensors: &'a [String],
    /// The histories, labelled with the oracle's actions.
    pub set: &'a LabelledHistories,
    /// Where the fit starts (a neighbour's inherited θ, or zeros): one value per parameter.
    pub start: &'a [f64],
    /// The search box per parameter, low then high.
    pub low: &'a [f64],
    /// See `low`.
    pub high: &'a [f64],
    /// The search's bound on every parameter, before scaling to its sensor's range (MaxSMT
    /// bounds its variables with it).
    pub bound: f64,
    /// For continuous labels: which action output the template drives.
    pub output: usize,
    /// How discrete mismatches are weighed.
    pub weighting: Weighting,
    /// Least squares' ridge on the linear gains, relative to each gain's curvature: 0 solves
    /// exactly; a little keeps nearly collinear gains from cancelling at huge values.
    pub ridge: f64,
    /// This fit's own seed: the search derives one per fit from its place in the pool, so
    /// fits in parallel give what they give in sequence.
    pub seed: u64,
}

/// A method that fits θ: the paper's two are [`BayesFitter`] and [`MaxSmtFitter`]. A fitter
/// of one's own goes into `SearchConfig::fitter` as they do.
pub trait Fitter: Send + Sync + std::fmt::Debug {
    /// Fits the problem's template to its labels. The answer should never be farther than
    /// the start itself, which a neighbour may already have close.
    fn fit(&self, problem: &FitProblem<'_>) -> Result<Fit, FitError>;

    /// A short name for logs and summaries.
    fn name(&self) -> &str;
}

/// Bayesian optimisation, with least squares for the parameters a continuous template is
/// linear in (the PID gains). Each fit is seeded by the problem, not by `config.seed`.
#[derive(Clone, Debug, PartialEq)]
pub struct BayesFitter(pub BayesConfig);

/// MaxSMT (Z3) over an evenly spaced subsample of at most `max_histories` histories;
/// continuous outputs count as matching within `tolerance`. Z3's variables are bounded by the
/// problem's bound, not `options.bound`.
#[derive(Clone, Debug, PartialEq)]
pub struct MaxSmtFitter {
    /// Z3's limits.
    pub options: MaxSmtOptions,
    /// The subsample's size.
    pub max_histories: usize,
    /// How close a continuous output must come to count as matching.
    pub tolerance: f64,
}

impl Fitter for MaxSmtFitter {
    /// MaxSMT fits a subsample, so its θ is kept only if it beats the start over the whole set.
    fn fit(&self, problem: &FitProblem<'_>) -> Result<Fit, FitError> {
        let found = self.fit_subsample(problem)?;
        let from_start = distance_on_set(problem, problem.start)?;
        Ok(if from_start <= found.distance {
            Fit {
                theta: problem.start.to_vec(),
                distance: from_start,
            }
        } else {
            found
        })
    }

    fn name(&self) -> &str {
        "maxsmt"
    }
}

impl Fitter for BayesFitter {
    fn fit(&self, problem: &FitProblem<'_>) -> Result<Fit, FitError> {
        let (template, set, start) = (problem.template, problem.set, problem.start);
        let compiled = CompiledExpr::new(template, problem.sensors, set.batch.window())?;
        let params = compiled.params();
        assert!(
            start.len() >= params && problem.low.len() >= params && problem.high.len() >= params,
            "one start value and bound per parameter"
        );
        let config = BayesConfig {
            seed: problem.seed,
            ..self.0.clone()
        };
        let mut workspace = Workspace::new();
        let mut outputs = vec![0.0; set.len()];
        match &set.labels {
            Labels::Discrete { .. } => {
                let mut distance = |theta: &[f64]| {
                    compiled.eval(&set.batch, theta, &mut workspace, &mut outputs);
                    discrete_distance(&outputs, &set.labels, problem.weighting)
                };
                let all: Vec<usize> = (0..params).collect();
                Ok(minimize_over(&mut distance, &all, problem, &config))
            }
            Labels::Continuous { outputs: oracle } => {
                let targets = &oracle[problem.output];
                let range = set.output_range(problem.output);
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
                        problem.ridge,
                        range,
                        &mut workspace,
                    );
                    compiled.eval(&set.batch, &theta, &mut workspace, &mut outputs);
                    clip_outputs(&mut outputs, range);
                    let d = continuous_distance(&[&outputs], &[targets], &[1.0]);
                    if d < best {
                        best = d;
                        best_theta = theta;
                    }
                    d
                };
                let found = minimize_over(&mut distance, &free, problem, &config);
                // The best evaluation's θ includes its least-squares gains.
                Ok(Fit {
                    theta: best_theta,
                    distance: found.distance.min(best),
                })
            }
        }
    }

    fn name(&self) -> &str {
        "bayes"
    }
}

/// Minimises `distance` over the parameters `free` (the others stay at the start).
fn minimize_over(
    distance: &mut dyn FnMut(&[f64]) -> f64,
    free: &[usize],
    problem: &FitProblem<'_>,
    config: &BayesConfig,
) -> Fit {
    let start = problem.start;
    let mut theta = start.to_vec();
    if free.is_empty() {
        let d = distance(&theta);
        return Fit { theta, distance: d };
    }
    let low: Vec<f64> = free.iter().map(|&i| problem.low[i]).collect();
    let high: Vec<f64> = free.iter().map(|&i| problem.high[i]).collect();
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
        config,
    );
    for (&i, v) in free.iter().zip(&found.x) {
        theta[i] = *v;
    }
    Fit {
        theta,
        distance: found.value,
    }
}

impl MaxSmtFitter {
    /// MaxSMT on an evenly spaced subsample, then the distance of its θ over the whole set.
    fn fit_subsample(&self, problem: &FitProblem<'_>) -> Result<Fit, FitError> {
        let set = problem.set;
        let z3 = MaxSmtOptions {
            bound: problem.bound,
            ..self.options.clone()
        };
        let n = set.len();
        let step = n.div_ceil(self.max_histories.max(1)).max(1);
        let chosen: Vec<usize> = (0..n).step_by(step).collect();
        let histories: Vec<History> = chosen.iter().map(|&i| set.histories()[i].clone()).collect();
        let (template, sensors) = (problem.template, problem.sensors);
        let theta = match &set.labels {
            Labels::Discrete { actions, q, n: count } => {
                let chosen_actions: Vec<usize> = chosen.iter().map(|&i| actions[i]).collect();
                // Weighted by how much the oracle prefers its action over the worst one.
                let weights: Option<Vec<u32>> = match (problem.weighting, q) {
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
                let target = Target::Discrete(&chosen_actions);
                fit_maxsmt(template, sensors, &histories, target, weights.as_deref(), &z3)?.theta
            }
            Labels::Continuous { outputs } => {
                let values: Vec<f64> = chosen.iter().map(|&i| outputs[problem.output][i]).collect();
                let target = Target::Continuous {
                    values: &values,
                    tolerance: self.tolerance,
                };
                fit_maxsmt(template, sensors, &histories, target, None, &z3)?.theta
            }
        };
        let distance = distance_on_set(problem, &theta)?;
        Ok(Fit { theta, distance })
    }
}

/// The imitation distance of the problem's template under `theta` over its whole set.
pub(crate) fn distance_on_set(problem: &FitProblem<'_>, theta: &[f64]) -> Result<f64, EvalError> {
    let set = problem.set;
    let compiled = CompiledExpr::new(problem.template, problem.sensors, set.batch.window())?;
    let mut outputs = vec![0.0; set.len()];
    compiled.eval(&set.batch, theta, &mut Workspace::new(), &mut outputs);
    Ok(match &set.labels {
        Labels::Discrete { .. } => discrete_distance(&outputs, &set.labels, problem.weighting),
        Labels::Continuous { outputs: oracle } => {
            clip_outputs(&mut outputs, set.output_range(problem.output));
            continuous_distance(&[&outputs], &[&oracle[problem.output]], &[1.0])
        }
    })
}

/// A continuous output's values as the environment takes them: clipped to its range, if the
/// set knows one.
fn clip_outputs(outputs: &mut [f64], range: Option<(f64, f64)>) {
    if let Some((low, high)) = range {
        outputs.iter_mut().for_each(|o| *o = o.clamp(low, high));
    }
}
