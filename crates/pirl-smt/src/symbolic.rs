//! Symbolic execution: the interpreter of `pirl-lang` run over Z3 real terms.
//!
//! [`Reals`] is the interpreter's [`Arithmetic`] in Z3 reals and [`SolverReadings`] its [`ReadingSource`], so a
//! program or template means here exactly what it means when it runs, `peek`, `tl` and the
//! folds included. Readings and
//! parameters are whatever terms the caller supplies: constants of a concrete history with θ
//! unknown (MaxSMT fitting), or unknown readings with θ filled in (verification). Real
//! arithmetic is exact, so where float evaluation rounds, this does not.

use crate::number::real;
use pirl_core::History;
use pirl_lang::{resolve_sensor, Arithmetic, BinOp, CmpOp, EvalError, Expr, ReadingSource, SensorRef};
use z3::ast::{Bool, Real};

/// Z3's real arithmetic, exact, optionally with a margin on comparisons.
#[derive(Clone, Debug, Default)]
pub struct Reals {
    /// If set, every comparison must hold by at least this much (`a < b` becomes
    /// `a + margin <= b`): a MaxSMT model then lies inside the region it claims, not on its
    /// edge, so rounding its parameters to floats keeps every condition's outcome.
    pub margin: Option<Real>,
}

impl Arithmetic for Reals {
    type Num = Real;
    type Bool = Bool;

    fn constant(&self, value: f64) -> Real {
        real(value)
    }

    fn binary(&self, op: BinOp, a: &Real, b: &Real) -> Real {
        match op {
            BinOp::Add => Real::add(&[a, b]),
            BinOp::Sub => Real::sub(&[a, b]),
            BinOp::Mul => Real::mul(&[a, b]),
            BinOp::Div => a.div(b),
        }
    }

    fn neg(&self, a: &Real) -> Real {
        a.unary_minus()
    }

    fn compare(&self, op: CmpOp, a: &Real, b: &Real) -> Bool {
        match (&self.margin, op) {
            (None, CmpOp::Lt) => a.lt(b),
            (None, CmpOp::Le) => a.le(b),
            (None, CmpOp::Gt) => a.gt(b),
            (None, CmpOp::Ge) => a.ge(b),
            (Some(m), CmpOp::Lt | CmpOp::Le) => Real::add(&[a, m]).le(b),
            (Some(m), CmpOp::Gt | CmpOp::Ge) => a.ge(Real::add(&[b, m])),
        }
    }

    fn and(&self, a: Bool, b: Bool) -> Bool {
        Bool::and(&[a, b])
    }

    fn or(&self, a: Bool, b: Bool) -> Bool {
        Bool::or(&[a, b])
    }

    fn not(&self, a: Bool) -> Bool {
        a.not()
    }

    fn select(&self, c: Bool, a: Real, b: Real) -> Real {
        c.ite(&a, &b)
    }
}

/// Z3 terms for a program's readings and parameters.
pub struct SolverReadings<'a> {
    /// The names of the sensors, in channel order, for `h_Name` references.
    pub sensor_names: &'a [String],
    /// How many channels there are (`h3` reads channel 3).
    pub channels: usize,
    /// The window: how many readings of each sensor there are.
    pub window: usize,
    /// The term for the reading of a channel `lag` steps ago (0 the newest).
    pub reading: &'a dyn Fn(usize, usize) -> Real,
    /// The terms for `?0`, `?1`, … (empty for a concrete program).
    pub params: &'a [Real],
}

impl ReadingSource<Real> for SolverReadings<'_> {
    fn window(&self) -> usize {
        self.window
    }

    fn resolve(&self, sensor: &SensorRef) -> Result<usize, EvalError> {
        resolve_sensor(sensor, self.sensor_names, self.channels)
    }

    fn reading(&self, channel: usize, lag: usize) -> Real {
        (self.reading)(channel, lag)
    }

    fn param(&self, i: usize) -> Result<Real, EvalError> {
        self.params.get(i).cloned().ok_or(EvalError::MissingParam(i))
    }
}

/// The value of `expr` on `history` (channels named `sensor_names`) as a term over `params`.
pub fn symbolic(
    expr: &Expr,
    history: &History,
    sensor_names: &[String],
    params: &[Real],
) -> Result<Real, EvalError> {
    on_history(expr, history, sensor_names, params, None)
}

/// [`symbolic`], with the comparison margin of [`Reals::margin`].
pub(crate) fn on_history(
    expr: &Expr,
    history: &History,
    sensor_names: &[String],
    params: &[Real],
    margin: Option<f64>,
) -> Result<Real, EvalError> {
    let reading = |channel: usize, lag: usize| real(history.get(channel, lag));
    let terms = SolverReadings {
        sensor_names,
        channels: history.sensors(),
        window: history.window(),
        reading: &reading,
        params,
    };
    expr.eval_in(
        &Reals {
            margin: margin.map(real),
        },
        &terms,
    )
}
