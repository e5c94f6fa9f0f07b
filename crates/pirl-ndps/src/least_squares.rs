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

/// `theta` with its `linear` parameters replaced by their least-squares values for matching
/// `targets` on `batch` (the others held fixed), with a ridge of `ridge` times each
/// parameter's own curvature (0 for the exact solution). Nearly collinear terms (a P and an I term over a window in which
/// the reading hardly moves) would otherwise take huge gains of opposite signs that cancel on
/// the histories and blow up anywhere else; the relative ridge leaves well-determined gains as
/// they are, whatever their scale, and keeps parameters that do not affect the outputs at zero.
///
/// # Panics
/// If `targets.len() != batch.len()` or `theta` is shorter than the template's parameters.
pub fn least_squares(
    template: &CompiledExpr,
    batch: &HistoryBatch,
    targets: &[f64],
    theta: &[f64],
    linear: &[usize],
    ridge: f64,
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
    let k = linear.len();
    let mut normal = vec![0.0; k * k];
    let mut rhs = vec![0.0; k];
    for a in 0..k {
        for b in 0..=a {
            let dot: f64 = columns[a].iter().zip(&columns[b]).map(|(x, y)| x * y).sum();
            normal[a * k + b] = dot;
            normal[b * k + a] = dot;
        }
        rhs[a] = columns[a]
            .iter()
            .zip(targets.iter().zip(&offset))
            .map(|(c, (t, o))| c * (t - o))
            .sum();
    }
    let trace: f64 = (0..k).map(|a| normal[a * k + a]).sum();
    let floor = 1e-12 * trace.max(1e-300) / k.max(1) as f64;
    for a in 0..k {
        normal[a * k + a] += ridge * normal[a * k + a] + floor;
    }
    let mut fitted = base;
    // With the ridge the normal matrix is positive definite; should rounding still defeat the
    // factorisation, the linear parameters stay at zero.
    if let Some(factor) = cholesky(&normal, k) {
        for (&i, value) in linear.iter().zip(solve(&factor, k, &rhs)) {
            fitted[i] = value;
        }
    }
    fitted
}
