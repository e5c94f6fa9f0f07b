//! Bayesian optimisation in a box: a Gaussian-process surrogate and expected improvement
//! (Jones et al., 1998), the paper's fitter for template parameters.
//!
//! Inputs are scaled to the unit cube and outputs standardised. The kernel is Matérn 5/2 with
//! one length scale, chosen by marginal likelihood from a small grid at every iteration.
//! Expected improvement is maximised over uniform candidates and perturbations of the best
//! points so far. Everything is seeded; the same call gives the same answer.

use crate::linalg::{cholesky, forward_columns, solve};
use pirl_core::SplitMix64;

/// How long a minimisation runs.
#[derive(Clone, Debug, PartialEq)]
pub struct BayesConfig {
    /// Points evaluated before the surrogate is used (a random design, plus the start).
    pub initial: usize,
    /// Points chosen by expected improvement after those.
    pub iterations: usize,
    /// Candidates scored per iteration.
    pub candidates: usize,
    /// The seed of the design and the candidates.
    pub seed: u64,
}

impl Default for BayesConfig {
    fn default() -> Self {
        Self {
            initial: 8,
            iterations: 40,
            candidates: 2_000,
            seed: 0,
        }
    }
}

/// The best point found and its value, with how many evaluations it took.
#[derive(Clone, Debug, PartialEq)]
pub struct Minimum {
    /// The best point.
    pub x: Vec<f64>,
    /// Its value.
    pub value: f64,
    /// Evaluations of the objective.
    pub evaluations: usize,
}

/// Minimises `f` over the box `low..high` (per dimension), starting from `start` (clamped into
/// the box). Non-finite values of `f` are treated as the worst value seen.
pub fn minimize(
    mut f: impl FnMut(&[f64]) -> f64,
    low: &[f64],
    high: &[f64],
    start: &[f64],
    config: &BayesConfig,
) -> Minimum {
    let d = low.len();
    assert!(
        high.len() == d && start.len() == d,
        "one bound and one start value per dimension"
    );
    let to_box = |u: &[f64]| -> Vec<f64> {
        u.iter()
            .zip(low.iter().zip(high))
            .map(|(u, (l, h))| l + u * (h - l))
            .collect()
    };
    let to_unit = |x: &[f64]| -> Vec<f64> {
        x.iter()
            .zip(low.iter().zip(high))
            .map(|(x, (l, h))| {
                if h > l {
                    ((x - l) / (h - l)).clamp(0.0, 1.0)
                } else {
                    0.5
                }
            })
            .collect()
    };
    let mut rng = SplitMix64::new(config.seed);
    let mut xs: Vec<Vec<f64>> = vec![to_unit(start)];
    for _ in 1..config.initial.max(1) {
        xs.push((0..d).map(|_| rng.next_f64()).collect());
    }
    let mut ys: Vec<f64> = xs.iter().map(|u| f(&to_box(u))).collect();
    for _ in 0..config.iterations {
        let finite_worst = ys
            .iter()
            .copied()
            .filter(|y| y.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        let clean: Vec<f64> = ys
            .iter()
            .map(|&y| if y.is_finite() { y } else { finite_worst.max(0.0) })
            .collect();
        let next = match Surrogate::fit(&xs, &clean) {
            Some(gp) => gp.argmax_ei(&xs, &clean, config.candidates, &mut rng),
            None => (0..d).map(|_| rng.next_f64()).collect(),
        };
        ys.push(f(&to_box(&next)));
        xs.push(next);
    }
    let (best, value) = ys
        .iter()
        .enumerate()
        .filter(|(_, y)| y.is_finite())
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map_or((0, ys[0]), |(i, y)| (i, *y));
    Minimum {
        x: to_box(&xs[best]),
        value,
        evaluations: ys.len(),
    }
}

/// A Gaussian process on the unit cube: the Cholesky factor of the kernel matrix and the
/// weights that give the posterior mean.
struct Surrogate {
    length: f64,
    points: Vec<Vec<f64>>,
    chol: Vec<f64>,
    alpha: Vec<f64>,
    mean: f64,
    scale: f64,
}

const NOISE: f64 = 1e-6;
/// Candidates scored together: enough columns for the triangular solve to vectorise, few
/// enough that the kernel block (48 points × 64 candidates) stays in the first-level cache.
const PREDICTION_BATCH: usize = 64;
const LENGTHS: [f64; 6] = [0.03, 0.07, 0.15, 0.3, 0.6, 1.2];

fn matern52(a: &[f64], b: &[f64], length: f64) -> f64 {
    let r = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt() / length;
    let s = 5f64.sqrt() * r;
    (1.0 + s + s * s / 3.0) * (-s).exp()
}

impl Surrogate {
    /// The GP with the length scale of highest marginal likelihood; `None` if every kernel
    /// matrix is singular.
    fn fit(xs: &[Vec<f64>], ys: &[f64]) -> Option<Self> {
        let n = ys.len();
        let mean = ys.iter().sum::<f64>() / n as f64;
        let spread = (ys.iter().map(|y| (y - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
        let scale = if spread > 1e-12 { spread } else { 1.0 };
        let z: Vec<f64> = ys.iter().map(|y| (y - mean) / scale).collect();
        LENGTHS
            .iter()
            .filter_map(|&length| {
                let mut k = vec![0.0; n * n];
                for i in 0..n {
                    for j in 0..=i {
                        let v = matern52(&xs[i], &xs[j], length) + if i == j { NOISE } else { 0.0 };
                        k[i * n + j] = v;
                        k[j * n + i] = v;
                    }
                }
                let chol = cholesky(&k, n)?;
                let alpha = solve(&chol, n, &z);
                let fit = z.iter().zip(&alpha).map(|(a, b)| a * b).sum::<f64>();
                let log_det: f64 = (0..n).map(|i| chol[i * n + i].ln()).sum::<f64>() * 2.0;
                let likelihood = -0.5 * fit - 0.5 * log_det;
                Some((
                    likelihood,
                    Self {
                        length,
                        points: xs.to_vec(),
                        chol,
                        alpha,
                        mean,
                        scale,
                    },
                ))
            })
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, gp)| gp)
    }

    /// Posterior means and standard deviations at each of `xs`, in standardised units. The
    /// variances' triangular solves run for all of `xs` at once (`forward_columns`), with each
    /// one's arithmetic what it would be alone.
    fn predict(&self, xs: &[Vec<f64>]) -> Vec<(f64, f64)> {
        let (n, m) = (self.points.len(), xs.len());
        // k[i][c]: the kernel between point i and candidate c, by rows of points.
        let mut k = Vec::with_capacity(n * m);
        for p in &self.points {
            k.extend(xs.iter().map(|x| matern52(p, x, self.length)));
        }
        let means: Vec<f64> = (0..m)
            .map(|c| (0..n).map(|i| k[i * m + c] * self.alpha[i]).sum::<f64>())
            .collect();
        forward_columns(&self.chol, n, &mut k, m);
        means
            .into_iter()
            .enumerate()
            .map(|(c, mu)| {
                let explained = (0..n).map(|i| k[i * m + c] * k[i * m + c]).sum::<f64>();
                (mu, (1.0 + NOISE - explained).max(1e-12).sqrt())
            })
            .collect()
    }

    /// The candidate of highest expected improvement over the best value so far.
    fn argmax_ei(&self, xs: &[Vec<f64>], ys: &[f64], candidates: usize, rng: &mut SplitMix64) -> Vec<f64> {
        let best = ys.iter().copied().fold(f64::INFINITY, f64::min);
        let best_z = (best - self.mean) / self.scale;
        let d = xs[0].len();
        let mut order: Vec<usize> = (0..ys.len()).collect();
        order.sort_by(|&a, &b| ys[a].total_cmp(&ys[b]));
        // Drawn first, in the order the draws have always been made, then scored in batches.
        let drawn: Vec<Vec<f64>> = (0..candidates.max(1))
            .map(|c| {
                if c % 2 == 0 {
                    (0..d).map(|_| rng.next_f64()).collect()
                } else {
                    // Around one of the three best points, at one of a few radii.
                    let centre = &xs[order[(c / 2) % order.len().min(3)]];
                    let radius = [0.01, 0.05, 0.2][(c / 2) % 3];
                    centre
                        .iter()
                        .map(|x| (x + radius * gaussian(rng)).clamp(0.0, 1.0))
                        .collect()
                }
            })
            .collect();
        let mut top: Option<(f64, &Vec<f64>)> = None;
        for batch in drawn.chunks(PREDICTION_BATCH) {
            for (candidate, (mu, sigma)) in batch.iter().zip(self.predict(batch)) {
                let improvement = best_z - mu - 0.01;
                let u = improvement / sigma;
                let ei = improvement * normal_cdf(u) + sigma * normal_pdf(u);
                if top.as_ref().is_none_or(|(best_ei, _)| ei > *best_ei) {
                    top = Some((ei, candidate));
                }
            }
        }
        top.expect("at least one candidate").1.clone()
    }
}

/// A standard normal draw (Box–Muller).
pub(crate) fn gaussian(rng: &mut SplitMix64) -> f64 {
    let u1 = rng.next_f64().max(1e-300);
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * rng.next_f64()).cos()
}

fn normal_pdf(u: f64) -> f64 {
    (-0.5 * u * u).exp() / (2.0 * std::f64::consts::PI).sqrt()
}

/// Φ(u), through the complementary error function.
fn normal_cdf(u: f64) -> f64 {
    0.5 * erfc(-u / std::f64::consts::SQRT_2)
}

/// erfc with relative error below 1.2e-7 (Numerical Recipes' Chebyshev fit).
fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t
        * (-z * z - 1.265_512_23
            + t * (1.000_023_68
                + t * (0.374_091_96
                    + t * (0.096_784_18
                        + t * (-0.186_288_06
                            + t * (0.278_868_07
                                + t * (-1.135_203_98
                                    + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77)))))))))
            .exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_normal_cdf_is_accurate() {
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-7);
        assert!((normal_cdf(1.96) - 0.975_002_1).abs() < 1e-6);
        assert!((normal_cdf(-1.0) - 0.158_655_25).abs() < 1e-6);
    }

    #[test]
    fn finds_the_minimum_of_a_shifted_bowl() {
        let f = |x: &[f64]| (x[0] - 0.7).powi(2) + (x[1] + 1.3).powi(2);
        let found = minimize(
            f,
            &[-2.0, -2.0],
            &[2.0, 2.0],
            &[0.0, 0.0],
            &BayesConfig::default(),
        );
        assert!(found.value < 1e-3, "{found:?}");
        assert_eq!(found.evaluations, 48);
        // Seeded: the same call, the same answer.
        assert_eq!(
            found,
            minimize(
                f,
                &[-2.0, -2.0],
                &[2.0, 2.0],
                &[0.0, 0.0],
                &BayesConfig::default()
            )
        );
    }
}
