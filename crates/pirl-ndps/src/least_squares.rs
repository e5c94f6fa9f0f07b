//! Exact least squares for the parameters a template is linear in.
//!
//! The PID sketch's gains enter its templates linearly: `?kp * peek(…) + ?ki * fold(…) + …`.
//! For those, the best fit to the oracle's outputs in the squared-error sense is a linear
//! solve, not a search. The rest (targets, thresholds) are left to a search fitter.

use crate::linalg::{cholesky, solve};
use pirl_lang::ast::Node;
use pirl_lang::{BinOp, CompiledExpr, Expr, HistoryBatch, Workspace};

/// The parameters `template` is linear in, jointly: every occurrence of each is an additive
/// term `?i` or `?i * e` (or `e * ?i`), reached from the root through `+`, `-`, negation and
/// the branches of `if`s, never inside a condition or inside such an `e`. Parameters in `e`
/// (like the shared target of `?kp * peek((?target - h), -1)`) are not linear, so with them
/// fixed the template is affine in the linear ones.
pub fn linear_params(template: &Expr) -> Vec<usize> {
    let mut linear = vec![true; template.param_count()];
    classify(template, true, &mut linear);
    (0..linear.len()).filter(|&i| linear[i]).collect()
}

/// Marks as non-linear every parameter of `expr` outside an additive linear position.
/// `additive` says `expr` itself is reached through additive positions only.
fn classify(expr: &Expr, additive: bool, linear: &mut [bool]) {
    match expr {
        Expr::Param(i) if additive => {}
        Expr::Binary {
            op: BinOp::Add | BinOp::Sub,
            lhs,
            rhs,
        } if additive => {
            classify(lhs, true, linear);
            classify(rhs, true, linear);
        }
        Expr::Binary {
            op: BinOp::Mul,
            lhs,
            rhs,
        } if additive => {
            if lone_param(lhs) {
                rhs.visit(&mut nonlinear(linear));
            } else if lone_param(rhs) {
                lhs.visit(&mut nonlinear(linear));
            } else {
                expr.visit(&mut nonlinear(linear));
            }
        }
        Expr::Neg(inner) if additive => classify(inner, true, linear),
        Expr::If {
            cond,
            then,
            otherwise,
        } if additive => {
            cond.visit(&mut nonlinear(linear));
            classify(then, true, linear);
            classify(otherwise, true, linear);
        }
        _ => expr.visit(&mut nonlinear(linear)),
    }
}

/// `?i` or `-?i`: a factor the product is linear in.
fn lone_param(expr: &Expr) -> bool {
    match expr {
        Expr::Param(_) => true,
        Expr::Neg(inner) => matches!(**inner, Expr::Param(_)),
        _ => false,
    }
}

/// A visitor marking every parameter it meets as non-linear.
fn nonlinear(linear: &mut [bool]) -> impl FnMut(Node<'_>) + '_ {
    |node| {
        if let Node::Expr(Expr::Param(i)) = node {
            linear[*i] = false;
        }
    }
}

/// How many times [`least_squares`] refits an output the environment clips, each time leaving
/// out the histories where the last fit and the oracle are both at the same end of the range.
const CENSORING_ROUNDS: usize = 16;

/// A label within this fraction of the range of an end is at that end: an oracle's squashed
/// output (TD3's tanh) comes near its bound without reaching it.
const AT_THE_END: f64 = 0.01;

/// `theta` with its `linear` parameters replaced by their least-squares values for matching
/// `targets` on `batch` (the others held fixed), with a ridge of `ridge` times each
/// parameter's own curvature (0 for the exact solution). Nearly collinear terms (a P and an I
/// term over a window in which the reading hardly moves) would otherwise take huge gains of
/// opposite signs that cancel on the histories and blow up anywhere else; the relative ridge
/// leaves well-determined gains as they are, whatever their scale, and keeps parameters that
/// do not affect the outputs at zero.
///
/// When the environment clips the output to `range`, a program asking for more than the end
/// of the range gets the end, and so matches an oracle at that end however far beyond it
/// asks: a PID controller whose gains saturate it at large errors, as a swing-up's must. Such
/// histories are left out and the gains solved again (up to 16 times, as the fit moves which
/// histories saturate), and the fit with the least clipped distance to the targets is
/// returned; the first, over every history, is among those compared, so leaving histories
/// out never makes the fit worse.
///
/// # Panics
/// If `targets.len() != batch.len()` or `theta` is shorter than the template's parameters.
#[allow(clippy::too_many_arguments)]
pub fn least_squares(
    template: &CompiledExpr,
    batch: &HistoryBatch,
    targets: &[f64],
    theta: &[f64],
    linear: &[usize],
    ridge: f64,
    range: Option<(f64, f64)>,
    workspace: &mut Workspace,
) -> Vec<f64> {
    let n = batch.len();
    assert_eq!(targets.len(), n, "one target per history");
    let mut base = theta.to_vec();
    for &i in linear {
        base[i] = 0.0;
    }
    let mut offset = vec![0.0; n];
    template.eval(batch, &base, workspace, &mut offset);
    // Column k of the design matrix: the output's change per unit of linear parameter k.
    let mut columns = vec![vec![0.0; n]; linear.len()];
    for (column, &i) in columns.iter_mut().zip(linear) {
        let mut unit = base.clone();
        unit[i] = 1.0;
        template.eval(batch, &unit, workspace, column);
        column.iter_mut().zip(&offset).for_each(|(c, o)| *c -= o);
    }
    let design = Design {
        columns: &columns,
        offset: &offset,
        targets,
    };
    let mut active = vec![true; n];
    // Should rounding defeat the factorisation, the linear parameters stay at zero.
    let mut gains = design
        .solve(&active, ridge)
        .unwrap_or_else(|| vec![0.0; linear.len()]);
    if let Some((low, high)) = range {
        // An unbounded range has no end to come near: only outputs beyond a finite end clip.
        let width = high - low;
        let near = if width.is_finite() {
            AT_THE_END * width
        } else {
            0.0
        };
        let mut best = design.clipped_distance(&gains, low, high);
        let mut current = gains.clone();
        for _ in 0..CENSORING_ROUNDS {
            let outputs = design.outputs(&current);
            let mut changed = false;
            for ((keep, &output), &target) in active.iter_mut().zip(&outputs).zip(targets) {
                let saturated =
                    (output >= high && target >= high - near) || (output <= low && target <= low + near);
                changed |= *keep == saturated;
                *keep = !saturated;
            }
            let Some(refitted) = changed.then(|| design.solve(&active, ridge)).flatten() else {
                break;
            };
            let distance = design.clipped_distance(&refitted, low, high);
            if distance < best {
                (best, gains) = (distance, refitted.clone());
            }
            current = refitted;
        }
    }
    let mut fitted = base;
    for (&i, value) in linear.iter().zip(gains) {
        fitted[i] = value;
    }
    fitted
}

/// A template's outputs as an affine function of its linear parameters: `offset` plus the
/// `columns` weighted by the gains, to be matched to `targets`.
struct Design<'a> {
    columns: &'a [Vec<f64>],
    offset: &'a [f64],
    targets: &'a [f64],
}

impl Design<'_> {
    /// The gains of least squared error over the `active` histories, with the relative ridge;
    /// `None` if the normal matrix cannot be factorised.
    fn solve(&self, active: &[bool], ridge: f64) -> Option<Vec<f64>> {
        let k = self.columns.len();
        let rows = || active.iter().enumerate().filter(|(_, &on)| on).map(|(i, _)| i);
        let mut normal = vec![0.0; k * k];
        let mut rhs = vec![0.0; k];
        for a in 0..k {
            let column = &self.columns[a];
            for b in 0..=a {
                let other = &self.columns[b];
                let dot: f64 = rows().map(|i| column[i] * other[i]).sum();
                normal[a * k + b] = dot;
                normal[b * k + a] = dot;
            }
            rhs[a] = rows()
                .map(|i| column[i] * (self.targets[i] - self.offset[i]))
                .sum();
        }
        let trace: f64 = (0..k).map(|a| normal[a * k + a]).sum();
        let floor = 1e-12 * trace.max(1e-300) / k.max(1) as f64;
        for a in 0..k {
            normal[a * k + a] += ridge * normal[a * k + a] + floor;
        }
        // With the ridge the normal matrix is positive definite, unless rounding defeats it.
        cholesky(&normal, k).map(|factor| solve(&factor, k, &rhs))
    }

    /// The template's outputs with `gains`.
    fn outputs(&self, gains: &[f64]) -> Vec<f64> {
        let mut outputs = self.offset.to_vec();
        for (column, gain) in self.columns.iter().zip(gains) {
            outputs.iter_mut().zip(column).for_each(|(o, c)| *o += gain * c);
        }
        outputs
    }

    /// The summed distance of the outputs with `gains`, clipped to `low..=high`, from the
    /// targets.
    fn clipped_distance(&self, gains: &[f64], low: f64, high: f64) -> f64 {
        self.outputs(gains)
            .iter()
            .zip(self.targets)
            .map(|(o, t)| (o.clamp(low, high) - t).abs())
            .sum()
    }
}
