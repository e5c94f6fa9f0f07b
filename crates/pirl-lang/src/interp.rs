//! The reference interpreter: what programs mean, written once over any [`Arithmetic`] and any
//! [`ReadingSource`] (a history, or symbolic terms).
//!
//! Over float64 ([`Expr::eval`] on one [`History`]) it is the definition the batch evaluator in
//! [`crate::batch`] must agree with (a property test holds it to that): IEEE arithmetic, so
//! division by zero gives an infinity or NaN, and a comparison with NaN is false. Over solver
//! terms (in `pirl-smt`) the same walk is symbolic execution, so the two cannot disagree about
//! what `peek`, `tl` or `fold` mean.

use crate::ast::{BinOp, CmpOp, Cond, Expr, SensorRef, Seq};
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
pub fn resolve_sensor(sensor: &SensorRef, names: &[String], sensors: usize) -> Result<usize, EvalError> {
    let index = match sensor {
        SensorRef::Index(i) => Some(*i),
        SensorRef::Name(name) => names.iter().position(|n| n.eq_ignore_ascii_case(name)),
    };
    index
        .filter(|&i| i < sensors)
        .ok_or_else(|| EvalError::UnknownSensor(sensor.clone()))
}

/// The values a program computes with, and the operations on them: float64 to run programs,
/// solver terms to reason about them.
pub trait Arithmetic {
    /// A number.
    type Num: Clone;
    /// A truth value.
    type Bool;
    /// A constant (also actions and the lengths folds multiply by).
    fn constant(&self, value: f64) -> Self::Num;
    /// `a op b`.
    fn binary(&self, op: BinOp, a: &Self::Num, b: &Self::Num) -> Self::Num;
    /// `-a`.
    fn neg(&self, a: &Self::Num) -> Self::Num;
    /// `a op b`.
    fn compare(&self, op: CmpOp, a: &Self::Num, b: &Self::Num) -> Self::Bool;
    /// `a and b`.
    fn and(&self, a: Self::Bool, b: Self::Bool) -> Self::Bool;
    /// `a or b`.
    fn or(&self, a: Self::Bool, b: Self::Bool) -> Self::Bool;
    /// `not a`.
    fn not(&self, a: Self::Bool) -> Self::Bool;
    /// `if c then a else b`.
    fn select(&self, c: Self::Bool, a: Self::Num, b: Self::Num) -> Self::Num;
}

/// Where a program's readings and parameters come from, as numbers of type `N`.
///
/// Both branches of an `if` and both sides of `and`/`or` are always evaluated, so errors do not
/// hide behind a branch not taken.
pub trait ReadingSource<N> {
    /// The history's window: how many readings of each sensor a sequence holds.
    fn window(&self) -> usize;
    /// The channel a sensor reference reads.
    fn resolve(&self, sensor: &SensorRef) -> Result<usize, EvalError>;
    /// The reading of `channel` `lag` steps ago (0 the newest).
    fn reading(&self, channel: usize, lag: usize) -> N;
    /// Template parameter `?i`.
    fn param(&self, i: usize) -> Result<N, EvalError>;
}

/// IEEE float64 arithmetic: what programs mean when they run.
#[derive(Clone, Copy, Debug, Default)]
pub struct Float64;

impl Arithmetic for Float64 {
    type Num = f64;
    type Bool = bool;

    fn constant(&self, value: f64) -> f64 {
        value
    }

    fn binary(&self, op: BinOp, a: &f64, b: &f64) -> f64 {
        op.apply(*a, *b)
    }

    fn neg(&self, a: &f64) -> f64 {
        -a
    }

    fn compare(&self, op: CmpOp, a: &f64, b: &f64) -> bool {
        op.apply(*a, *b)
    }

    fn and(&self, a: bool, b: bool) -> bool {
        a & b
    }

    fn or(&self, a: bool, b: bool) -> bool {
        a | b
    }

    fn not(&self, a: bool) -> bool {
        !a
    }

    fn select(&self, c: bool, a: f64, b: f64) -> f64 {
        if c {
            a
        } else {
            b
        }
    }
}

impl ReadingSource<f64> for Scope<'_> {
    fn window(&self) -> usize {
        self.history.window()
    }

    fn resolve(&self, sensor: &SensorRef) -> Result<usize, EvalError> {
        Scope::resolve(self, sensor)
    }

    fn reading(&self, channel: usize, lag: usize) -> f64 {
        self.history.get(channel, lag)
    }

    fn param(&self, i: usize) -> Result<f64, EvalError> {
        self.params.get(i).copied().ok_or(EvalError::MissingParam(i))
    }
}

impl Expr {
    /// The value of the expression on `scope`'s history.
    pub fn eval(&self, scope: &Scope<'_>) -> Result<f64, EvalError> {
        self.eval_in(&Float64, scope)
    }

    /// The value of the expression in `arithmetic` over `readings`.
    pub fn eval_in<A: Arithmetic, R: ReadingSource<A::Num>>(
        &self,
        arithmetic: &A,
        readings: &R,
    ) -> Result<A::Num, EvalError> {
        Ok(match self {
            Expr::Const(v) => arithmetic.constant(*v),
            Expr::Param(i) => readings.param(*i)?,
            Expr::Action(k) => arithmetic.constant(*k as f64),
            Expr::Peek { seq, index } => {
                let mut values = seq.eval_in(arithmetic, readings)?;
                let len = values.len();
                let at = if *index < 0 { len as i64 + index } else { *index };
                match usize::try_from(at) {
                    Ok(at) if at < len => values.swap_remove(at),
                    _ => return Err(EvalError::IndexOutOfRange { index: *index, len }),
                }
            }
            Expr::Fold(seq) => fold(seq, 0, arithmetic, readings)?,
            Expr::Binary { op, lhs, rhs } => arithmetic.binary(
                *op,
                &lhs.eval_in(arithmetic, readings)?,
                &rhs.eval_in(arithmetic, readings)?,
            ),
            Expr::Neg(inner) => arithmetic.neg(&inner.eval_in(arithmetic, readings)?),
            Expr::If {
                cond,
                then,
                otherwise,
            } => {
                let c = cond.eval_in(arithmetic, readings)?;
                arithmetic.select(
                    c,
                    then.eval_in(arithmetic, readings)?,
                    otherwise.eval_in(arithmetic, readings)?,
                )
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
fn fold<A: Arithmetic, R: ReadingSource<A::Num>>(
    seq: &Seq,
    tails: usize,
    arithmetic: &A,
    readings: &R,
) -> Result<A::Num, EvalError> {
    match seq {
        Seq::Tail(inner) => fold(inner, tails + 1, arithmetic, readings),
        Seq::Map {
            op,
            scalar,
            seq: inner,
            scalar_left,
        } if !(*op == BinOp::Div && *scalar_left) => {
            let len = inner.len(readings.window()).saturating_sub(tails);
            if len == 0 {
                return Err(EvalError::EmptySequence);
            }
            let c = scalar.eval_in(arithmetic, readings)?;
            let sum = fold(inner, tails, arithmetic, readings)?;
            let scaled = arithmetic.binary(BinOp::Mul, &c, &arithmetic.constant(len as f64));
            Ok(match (op, scalar_left) {
                (BinOp::Add, _) => arithmetic.binary(BinOp::Add, &scaled, &sum),
                (BinOp::Sub, true) => arithmetic.binary(BinOp::Sub, &scaled, &sum),
                (BinOp::Sub, false) => arithmetic.binary(BinOp::Sub, &sum, &scaled),
                (BinOp::Mul, true) => arithmetic.binary(BinOp::Mul, &c, &sum),
                (BinOp::Mul, false) => arithmetic.binary(BinOp::Mul, &sum, &c),
                _ => arithmetic.binary(BinOp::Div, &sum, &c),
            })
        }
        _ => {
            let mut values = seq.eval_in(arithmetic, readings)?;
            values.truncate(values.len().saturating_sub(tails));
            if values.is_empty() {
                return Err(EvalError::EmptySequence);
            }
            Ok(values.iter().fold(arithmetic.constant(0.0), |sum, v| {
                arithmetic.binary(BinOp::Add, &sum, v)
            }))
        }
    }
}

impl Cond {
    /// Whether the condition holds on `scope`'s history.
    pub fn eval(&self, scope: &Scope<'_>) -> Result<bool, EvalError> {
        self.eval_in(&Float64, scope)
    }

    /// The condition's truth value in `arithmetic` over `readings`.
    pub fn eval_in<A: Arithmetic, R: ReadingSource<A::Num>>(
        &self,
        arithmetic: &A,
        readings: &R,
    ) -> Result<A::Bool, EvalError> {
        Ok(match self {
            Cond::Cmp { op, lhs, rhs } => arithmetic.compare(
                *op,
                &lhs.eval_in(arithmetic, readings)?,
                &rhs.eval_in(arithmetic, readings)?,
            ),
            Cond::And(a, b) => {
                let a = a.eval_in(arithmetic, readings)?;
                arithmetic.and(a, b.eval_in(arithmetic, readings)?)
            }
            Cond::Or(a, b) => {
                let a = a.eval_in(arithmetic, readings)?;
                arithmetic.or(a, b.eval_in(arithmetic, readings)?)
            }
            Cond::Not(c) => arithmetic.not(c.eval_in(arithmetic, readings)?),
        })
    }
}

impl Seq {
    /// The sequence's elements on `scope`'s history, oldest first.
    pub fn eval(&self, scope: &Scope<'_>) -> Result<Vec<f64>, EvalError> {
        self.eval_in(&Float64, scope)
    }

    /// The sequence's elements in `arithmetic` over `readings`, oldest first.
    pub fn eval_in<A: Arithmetic, R: ReadingSource<A::Num>>(
        &self,
        arithmetic: &A,
        readings: &R,
    ) -> Result<Vec<A::Num>, EvalError> {
        let values = match self {
            Seq::Sensor(sensor) => {
                let channel = readings.resolve(sensor)?;
                (0..readings.window())
                    .rev()
                    .map(|lag| readings.reading(channel, lag))
                    .collect()
            }
            Seq::Tail(inner) => {
                let mut values = inner.eval_in(arithmetic, readings)?;
                values.pop();
                values
            }
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let c = scalar.eval_in(arithmetic, readings)?;
                let values = seq.eval_in(arithmetic, readings)?;
                values
                    .iter()
                    .map(|v| {
                        if *scalar_left {
                            arithmetic.binary(*op, &c, v)
                        } else {
                            arithmetic.binary(*op, v, &c)
                        }
                    })
                    .collect()
            }
        };
        if values.is_empty() {
            return Err(EvalError::EmptySequence);
        }
        Ok(values)
    }
}
