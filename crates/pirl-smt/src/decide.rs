//! Conditions decided over the readings an environment can give: a condition that holds (or
//! fails) for every history whose readings lie in the sensors' ranges is a constant, and the
//! `if` it guards has a dead branch, which simplification (`pirl_lang::simplify`) removes.
//!
//! Decided robustly: "always" means every comparison holds by a margin of [`DECISION_MARGIN`],
//! so the float64 interpreter, which rounds where Z3's reals do not, agrees at every reading. A
//! condition that divides or holds an `if` is never decided: at a zero divisor floats give an
//! infinity or NaN that exact reals do not, and a margin cannot be put on a choice inside.

use crate::number::real;
use crate::symbolic::{Reals, SolverReadings};
use pirl_lang::ast::Node;
use pirl_lang::{simplify, CmpOp, Cond, EvalError, Expr, Fate, Program, Simplified};
use z3::ast::{Bool, Real};

/// How far inside its threshold every comparison of a decided condition stays.
pub const DECISION_MARGIN: f64 = 1e-6;

/// What a condition does over the readings allowed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Decision {
    /// It holds at every allowed history.
    Always,
    /// It fails at every allowed history.
    Never,
    /// It depends on the readings (or could not be decided).
    Depends,
}

/// The sensors a condition reads and the range of each, with the history window.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadingRanges<'a> {
    /// The sensors' names, in the observation's channel order.
    pub sensors: &'a [String],
    /// Each sensor's lowest reading (`-inf` where unbounded), in the same order.
    pub low: &'a [f64],
    /// Each sensor's highest reading (`inf` where unbounded).
    pub high: &'a [f64],
    /// How many readings of each sensor a history holds.
    pub window: usize,
}

/// Whether `cond` holds at every history with readings in `readings`' ranges, at none, or
/// depends, each solver check limited to `timeout_ms` (a timeout is [`Decision::Depends`]).
pub fn decide(cond: &Cond, readings: &ReadingRanges<'_>, timeout_ms: u32) -> Result<Decision, EvalError> {
    if !decidable(cond) {
        return Ok(Decision::Depends);
    }
    let answer = crate::interrupt::in_fresh_context(|| -> Result<Decision, EvalError> {
        let variables: Vec<Vec<Real>> = readings
            .sensors
            .iter()
            .map(|s| {
                (0..readings.window)
                    .map(|lag| Real::new_const(format!("{s}@{lag}")))
                    .collect()
            })
            .collect();
        let mut region = Vec::new();
        for (row, (&low, &high)) in variables.iter().zip(readings.low.iter().zip(readings.high)) {
            for v in row {
                if low.is_finite() {
                    region.push(v.ge(real(low)));
                }
                if high.is_finite() {
                    region.push(v.le(real(high)));
                }
            }
        }
        let reading = |channel: usize, lag: usize| variables[channel][lag].clone();
        let source = SolverReadings {
            sensor_names: readings.sensors,
            channels: readings.sensors.len(),
            window: readings.window,
            reading: &reading,
            params: &[],
        };
        let strict = Reals {
            margin: Some(real(DECISION_MARGIN)),
        };
        let holds = negation_normal(cond, false).eval_in(&strict, &source)?;
        if !satisfiable(&region, &holds.not(), timeout_ms) {
            return Ok(Decision::Always);
        }
        let fails = negation_normal(cond, true).eval_in(&strict, &source)?;
        if !satisfiable(&region, &fails.not(), timeout_ms) {
            return Ok(Decision::Never);
        }
        Ok(Decision::Depends)
    });
    match answer {
        Some(decision) if !crate::interrupt::stopped() => decision,
        // Interrupted: nothing was decided.
        _ => Ok(Decision::Depends),
    }
}

/// `program` simplified (`pirl_lang::simplify`), with every condition decided over `readings`'
/// ranges, each solver check limited to `timeout_ms`: the same actions at every history the
/// ranges allow. A condition the solver cannot decide (or that does not run on the sensors)
/// is kept.
pub fn simplify_in_ranges(program: &Program, readings: &ReadingRanges<'_>, timeout_ms: u32) -> Simplified {
    simplify(program, &mut |cond| match decide(cond, readings, timeout_ms) {
        Ok(Decision::Always) => Fate::Always,
        Ok(Decision::Never) => Fate::Never,
        Ok(Decision::Depends) | Err(_) => Fate::Depends,
    })
}

/// Whether `extra` can hold in `region`; a solver that gives up counts as yes (undecided).
fn satisfiable(region: &[Bool], extra: &Bool, timeout_ms: u32) -> bool {
    !matches!(crate::verify::find(region, extra, timeout_ms), Ok(None))
}

/// Whether a margin can be put on every comparison of `cond`: no division, no `if`, anywhere.
fn decidable(cond: &Cond) -> bool {
    let mut plain = true;
    cond.visit(&mut |node| {
        if let Node::Expr(
            Expr::If { .. }
            | Expr::Binary {
                op: pirl_lang::BinOp::Div,
                ..
            },
        ) = node
        {
            plain = false;
        }
    });
    plain
}

/// `cond` (or its negation, if `negate`) with every `not` pushed into the comparisons, so that
/// a margin on each comparison makes the whole stricter.
fn negation_normal(cond: &Cond, negate: bool) -> Cond {
    match cond {
        Cond::Cmp { op, lhs, rhs } => Cond::Cmp {
            op: if negate { opposite(*op) } else { *op },
            lhs: lhs.clone(),
            rhs: rhs.clone(),
        },
        Cond::Not(inner) => negation_normal(inner, !negate),
        Cond::And(a, b) if negate => Cond::Or(
            Box::new(negation_normal(a, true)),
            Box::new(negation_normal(b, true)),
        ),
        Cond::Or(a, b) if negate => Cond::And(
            Box::new(negation_normal(a, true)),
            Box::new(negation_normal(b, true)),
        ),
        Cond::And(a, b) => Cond::And(
            Box::new(negation_normal(a, false)),
            Box::new(negation_normal(b, false)),
        ),
        Cond::Or(a, b) => Cond::Or(
            Box::new(negation_normal(a, false)),
            Box::new(negation_normal(b, false)),
        ),
    }
}

/// The comparison that holds exactly where `op` fails (on numbers; readings are never NaN).
fn opposite(op: CmpOp) -> CmpOp {
    match op {
        CmpOp::Lt => CmpOp::Ge,
        CmpOp::Le => CmpOp::Gt,
        CmpOp::Gt => CmpOp::Le,
        CmpOp::Ge => CmpOp::Lt,
    }
}
