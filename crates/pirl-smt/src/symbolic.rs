//! Symbolic execution: a template on a concrete history, as a Z3 term over its parameters.

use crate::number::real;
use pirl_core::History;
use pirl_lang::{BinOp, CmpOp, Cond, EvalError, Expr, Scope, Seq};
use thiserror::Error;
use z3::ast::{Bool, Real};

/// Why a template could not be executed symbolically.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum SymbolicError {
    /// It reads outside the history (an unknown sensor, an index past the window).
    #[error(transparent)]
    Reads(#[from] EvalError),
    /// A parameter has no symbol.
    #[error("parameter ?{0} has no symbol")]
    MissingParam(usize),
}

/// The value of `expr` on `history` (channels named `sensor_names`) as a term over `params`.
/// Real arithmetic is exact, so where float evaluation rounds, this does not.
pub fn symbolic(
    expr: &Expr,
    history: &History,
    sensor_names: &[String],
    params: &[Real],
) -> Result<Real, SymbolicError> {
    with_margin(expr, history, sensor_names, params, None)
}

/// [`symbolic`], with every comparison required to hold by at least `margin` (`a < b` becomes
/// `a + margin <= b`). A fit's model then lies inside the region it claims, not on its edge,
/// so that rounding its parameters to floats keeps every condition's outcome.
pub(crate) fn with_margin(
    expr: &Expr,
    history: &History,
    sensor_names: &[String],
    params: &[Real],
    margin: Option<f64>,
) -> Result<Real, SymbolicError> {
    let scope = Scope {
        history,
        sensor_names,
        params: &[],
    };
    let margin = margin.map(real);
    Executor {
        scope,
        params,
        margin,
    }
    .expr(expr)
}

struct Executor<'a> {
    scope: Scope<'a>,
    params: &'a [Real],
    margin: Option<Real>,
}

impl Executor<'_> {
    fn expr(&self, expr: &Expr) -> Result<Real, SymbolicError> {
        Ok(match expr {
            Expr::Const(v) => real(*v),
            Expr::Param(i) => self
                .params
                .get(*i)
                .cloned()
                .ok_or(SymbolicError::MissingParam(*i))?,
            Expr::Action(k) => real(*k as f64),
            Expr::Peek { seq, index } => {
                let mut values = self.seq(seq)?;
                let len = values.len();
                let at = if *index < 0 { len as i64 + index } else { *index };
                if at < 0 || at as usize >= len {
                    return Err(EvalError::IndexOutOfRange { index: *index, len }.into());
                }
                values.swap_remove(at as usize)
            }
            Expr::Fold(seq) => Real::add(&self.seq(seq)?),
            Expr::Binary { op, lhs, rhs } => binary(*op, &self.expr(lhs)?, &self.expr(rhs)?),
            Expr::Neg(inner) => self.expr(inner)?.unary_minus(),
            Expr::If {
                cond,
                then,
                otherwise,
            } => self.cond(cond)?.ite(&self.expr(then)?, &self.expr(otherwise)?),
        })
    }

    fn cond(&self, cond: &Cond) -> Result<Bool, SymbolicError> {
        Ok(match cond {
            Cond::Cmp { op, lhs, rhs } => {
                let (a, b) = (self.expr(lhs)?, self.expr(rhs)?);
                match (&self.margin, op) {
                    (None, CmpOp::Lt) => a.lt(&b),
                    (None, CmpOp::Le) => a.le(&b),
                    (None, CmpOp::Gt) => a.gt(&b),
                    (None, CmpOp::Ge) => a.ge(&b),
                    (Some(m), CmpOp::Lt | CmpOp::Le) => Real::add(&[&a, m]).le(&b),
                    (Some(m), CmpOp::Gt | CmpOp::Ge) => a.ge(Real::add(&[&b, m])),
                }
            }
            Cond::And(a, b) => Bool::and(&[self.cond(a)?, self.cond(b)?]),
            Cond::Or(a, b) => Bool::or(&[self.cond(a)?, self.cond(b)?]),
            Cond::Not(c) => self.cond(c)?.not(),
        })
    }

    /// The sequence's elements, oldest first.
    fn seq(&self, seq: &Seq) -> Result<Vec<Real>, SymbolicError> {
        let values = match seq {
            Seq::Sensor(sensor) => {
                let channel = self.scope.resolve(sensor)?;
                let history = self.scope.history;
                (0..history.window())
                    .rev()
                    .map(|lag| real(history.get(channel, lag)))
                    .collect()
            }
            Seq::Tail(inner) => {
                let mut values = self.seq(inner)?;
                values.pop();
                values
            }
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let c = self.expr(scalar)?;
                self.seq(seq)?
                    .iter()
                    .map(|v| {
                        if *scalar_left {
                            binary(*op, &c, v)
                        } else {
                            binary(*op, v, &c)
                        }
                    })
                    .collect()
            }
        };
        if values.is_empty() {
            return Err(EvalError::EmptySequence.into());
        }
        Ok(values)
    }
}

fn binary(op: BinOp, a: &Real, b: &Real) -> Real {
    match op {
        BinOp::Add => Real::add(&[a, b]),
        BinOp::Sub => Real::sub(&[a, b]),
        BinOp::Mul => Real::mul(&[a, b]),
        BinOp::Div => a.div(b),
    }
}
