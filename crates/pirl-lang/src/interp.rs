//! The reference interpreter: evaluates a tree directly over one [`History`].
//!
//! It is the definition of what programs mean; the batch evaluator in [`crate::batch`] must
//! agree with it (a property test holds it to that). Arithmetic is IEEE float64: division by
//! zero gives an infinity or NaN, and a comparison with NaN is false.

use crate::ast::{BinOp, Cond, Expr, SensorRef, Seq};
use pirl_core::History;
use thiserror::Error;

/// Why a program could not be evaluated on a history.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum EvalError {
    /// The program reads a sensor the history does not have.
    #[error("the program reads sensor `{0}`, which this environment does not have")]
    UnknownSensor(SensorRef),
    /// `peek` reaches outside its sequence.
    #[error("peek index {index} is outside a sequence of {len} elements")]
    IndexOutOfRange {
        /// The index asked for.
        index: i64,
        /// The sequence's length.
        len: usize,
    },
    /// `tl` was applied until nothing was left.
    #[error("`tl` leaves an empty sequence: the history window is too short")]
    EmptySequence,
    /// A template parameter has no value.
    #[error("parameter ?{0} has no value")]
    MissingParam(usize),
}

/// What an expression is evaluated against.
#[derive(Clone, Copy, Debug)]
pub struct Scope<'a> {
    /// The history read.
    pub history: &'a History,
    /// The names of the history's sensors, in channel order, for `h_Name` references.
    pub sensor_names: &'a [String],
    /// Values of the template parameters `?0`, `?1`, … (empty for a concrete program).
    pub params: &'a [f64],
}

impl<'a> Scope<'a> {
    /// The channel a sensor reference reads.
    pub fn resolve(&self, sensor: &SensorRef) -> Result<usize, EvalError> {
        resolve_sensor(sensor, self.sensor_names, self.history.sensors())
    }
}

/// The channel `sensor` names among `sensors` channels called `names` (compared without
/// regard to ASCII case).
pub(crate) fn resolve_sensor(
    sensor: &SensorRef,
    names: &[String],
    sensors: usize,
) -> Result<usize, EvalError> {
    let index = match sensor {
        SensorRef::Index(i) => Some(*i),
        SensorRef::Name(name) => names.iter().position(|n| n.eq_ignore_ascii_case(name)),
    };
    index
        .filter(|&i| i < sensors)
        .ok_or_else(|| EvalError::UnknownSensor(sensor.clone()))
}

impl Expr {
    /// The value of the expression on `scope`'s history.
    pub fn eval(&self, scope: &Scope<'_>) -> Result<f64, EvalError> {
        Ok(match self {
            Expr::Const(v) => *v,
            Expr::Param(i) => *scope.params.get(*i).ok_or(EvalError::MissingParam(*i))?,
            Expr::Action(k) => *k as f64,
            Expr::Peek { seq, index } => {
                let values = seq.eval(scope)?;
                let len = values.len();
                let at = if *index < 0 { len as i64 + index } else { *index };
                *usize::try_from(at)
                    .ok()
                    .and_then(|at| values.get(at))
                    .ok_or(EvalError::IndexOutOfRange { index: *index, len })?
            }
            Expr::Fold(seq) => fold(seq, 0, scope)?,
            Expr::Binary { op, lhs, rhs } => op.apply(lhs.eval(scope)?, rhs.eval(scope)?),
            Expr::Neg(inner) => -inner.eval(scope)?,
            Expr::If {
                cond,
                then,
                otherwise,
            } => {
                if cond.eval(scope)? {
                    then.eval(scope)?
                } else {
                    otherwise.eval(scope)?
                }
            }
        })
    }
}

/// `fold(+, tl^tails(seq))`.
///
/// A fold over an element-wise map is the distributive law's: `fold(+, (c - s))` is
/// `L*c - fold(+, s)`, `fold(+, (c * s))` is `c * fold(+, s)`, `fold(+, (s / c))` is
/// `fold(+, s) / c` (L the length). In real arithmetic that is the plain sum; in float64 it is
/// one rounding instead of L, and it is what the batch evaluator computes, to the bit. Only
/// `(c / s)` is summed element by element. Plain sums add the oldest element first.
fn fold(seq: &Seq, tails: usize, scope: &Scope<'_>) -> Result<f64, EvalError> {
    match seq {
        Seq::Tail(inner) => fold(inner, tails + 1, scope),
        Seq::Map {
            op,
            scalar,
            seq: inner,
            scalar_left,
        } if !(*op == BinOp::Div && *scalar_left) => {
            let len = inner.len(scope.history.window()).saturating_sub(tails);
            if len == 0 {
                return Err(EvalError::EmptySequence);
            }
            let c = scalar.eval(scope)?;
            let sum = fold(inner, tails, scope)?;
            let scaled = c * len as f64;
            Ok(match (op, scalar_left) {
                (BinOp::Add, _) => scaled + sum,
                (BinOp::Sub, true) => scaled - sum,
                (BinOp::Sub, false) => sum - scaled,
                (BinOp::Mul, true) => c * sum,
                (BinOp::Mul, false) => sum * c,
                _ => sum / c,
            })
        }
        _ => {
            let mut values = seq.eval(scope)?;
            values.truncate(values.len().saturating_sub(tails));
            if values.is_empty() {
                return Err(EvalError::EmptySequence);
            }
            Ok(values.iter().fold(0.0, |sum, v| sum + v))
        }
    }
}

impl Cond {
    /// Whether the condition holds on `scope`'s history.
    pub fn eval(&self, scope: &Scope<'_>) -> Result<bool, EvalError> {
        Ok(match self {
            Cond::Cmp { op, lhs, rhs } => op.apply(lhs.eval(scope)?, rhs.eval(scope)?),
            // Both sides are evaluated, so that errors do not hide behind short-circuiting.
            Cond::And(a, b) => a.eval(scope)? & b.eval(scope)?,
            Cond::Or(a, b) => a.eval(scope)? | b.eval(scope)?,
            Cond::Not(c) => !c.eval(scope)?,
        })
    }
}

impl Seq {
    /// The sequence's elements on `scope`'s history, oldest first.
    pub fn eval(&self, scope: &Scope<'_>) -> Result<Vec<f64>, EvalError> {
        let values = match self {
            Seq::Sensor(sensor) => {
                let channel = scope.resolve(sensor)?;
                let window = scope.history.window();
                (0..window)
                    .rev()
                    .map(|lag| scope.history.get(channel, lag))
                    .collect()
            }
            Seq::Tail(inner) => {
                let mut values = inner.eval(scope)?;
                values.pop();
                values
            }
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let c = scalar.eval(scope)?;
                let mut values = seq.eval(scope)?;
                for v in &mut values {
                    *v = if *scalar_left {
                        op.apply(c, *v)
                    } else {
                        op.apply(*v, c)
                    };
                }
                values
            }
        };
        if values.is_empty() {
            return Err(EvalError::EmptySequence);
        }
        Ok(values)
    }
}
