//! How large a template's parameters should be, judged from the readings they multiply.
//!
//! In `?b + ?w1 * peek(h_position, -1) + ?w2 * peek(h_velocity, -1) > 0`, positions span about
//! 1 and velocities about 0.05, so one box for every weight wastes most of a sampling search on
//! conditions that the larger reading alone decides. Scaling each weight's box by the spread of
//! its reading gives every term the same reach.

use crate::histories::LabelledHistories;
use pirl_lang::ast::Node;
use pirl_lang::{BinOp, CompiledExpr, EvalError, Expr, Workspace};

/// For each parameter of `template`: the reciprocal of the root mean square, over the set's
/// histories, of the parameter-free factor it multiplies (`?i * e` or `e * ?i`); 1 for a
/// parameter that multiplies nothing (a bias, a target) or only a signal that is always 0.
pub fn parameter_scales(
    template: &Expr,
    sensor_names: &[String],
    set: &LabelledHistories,
) -> Result<Vec<f64>, EvalError> {
    let mut factors: Vec<Option<&Expr>> = vec![None; template.param_count()];
    template.visit(&mut |node| {
        if let Node::Expr(Expr::Binary {
            op: BinOp::Mul,
            lhs,
            rhs,
        }) = node
        {
            for (param, factor) in [(&**lhs, &**rhs), (&**rhs, &**lhs)] {
                if let (Expr::Param(i), 0) = (param, factor.param_count()) {
                    factors[*i].get_or_insert(factor);
                }
            }
        }
    });
    let mut workspace = Workspace::new();
    let mut values = vec![0.0; set.len()];
    factors
        .into_iter()
        .map(|factor| {
            let Some(factor) = factor else { return Ok(1.0) };
            let compiled = CompiledExpr::new(factor, sensor_names, set.batch.window())?;
            compiled.eval(&set.batch, &[], &mut workspace, &mut values);
            let rms = (values.iter().map(|v| v * v).sum::<f64>() / values.len().max(1) as f64).sqrt();
            Ok(if rms > 0.0 && rms.is_finite() {
                1.0 / rms
            } else {
                1.0
            })
        })
        .collect()
}
