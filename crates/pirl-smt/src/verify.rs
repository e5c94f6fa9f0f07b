//! Verification: properties of a program proved, refuted with a concrete history, or left
//! unknown; and the tightest bounds of its outputs.
//!
//! A program is executed symbolically over unknown readings: one real variable per sensor and
//! reading, `W + 1` of them per sensor for window `W`, shared by two consecutive steps (the
//! current history is readings `0 … W-1`, the next `1 … W`), so a property can speak of
//! successive outputs. Arithmetic is exact real arithmetic; a counterexample is replayed
//! through the float64 interpreter to say whether it also violates the property as the program
//! actually runs.

use crate::closure::Closure;
use crate::optimum::{supremum, Extremum};
use crate::property::{Formula, Index, Property, Relation, Statement, Term};
use crate::symbolic::{Reals, SolverReadings};
use pirl_core::History;
use pirl_lang::{
    resolve_sensor, Arithmetic, BinOp, CmpOp, EvalError, Float64, ParseError, Pos, Program, Scope, SensorRef,
};
use std::time::Instant;
use thiserror::Error;
use z3::ast::{Bool, Real};
use z3::{SatResult, Solver};

/// What is verified: a program, the sensors its histories hold, and their window.
#[derive(Clone, Copy, Debug)]
pub struct Subject<'a> {
    /// The program.
    pub program: &'a Program,
    /// The sensors, in channel order.
    pub sensors: &'a [String],
    /// The window.
    pub window: usize,
}

impl Subject<'_> {
    /// The outputs' names: each output's own, `out` for an unnamed one.
    pub fn output_names(&self) -> Vec<String> {
        self.program
            .outputs
            .iter()
            .map(|o| o.name.clone().unwrap_or_else(|| "out".into()))
            .collect()
    }
}

/// Why verification could not run.
#[derive(Debug, Error, PartialEq)]
pub enum VerifyError {
    /// The property names something the program does not have, or an index outside the
    /// readings.
    #[error("{0}")]
    Property(ParseError),
    /// The program does not run on the subject's histories.
    #[error(transparent)]
    Program(#[from] EvalError),
    /// The process was asked to stop (Ctrl-C) before the answers were in.
    #[error("verification was interrupted")]
    Interrupted,
    /// The property's `forall`s and `sum`s, over this program's window, expand to more
    /// instances than the solver is given.
    #[error(
        "the property expands to more than {} instances over the window",
        crate::property::MAX_EXPANSION
    )]
    TooLarge,
}

/// The answer for one goal.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// It holds under the assumptions, for every reading allowed.
    Proved,
    /// It fails on this concrete history.
    Refuted(Counterexample),
    /// The solver gave up, for this reason.
    Unknown(String),
}

/// Readings under which a goal fails, and what the program outputs there.
#[derive(Clone, Debug, PartialEq)]
pub struct Counterexample {
    /// Per sensor, its `W + 1` readings, oldest first (the current history is the first `W`).
    pub readings: Vec<Vec<f64>>,
    /// The outputs on the current history, by the float64 interpreter.
    pub outputs: Vec<f64>,
    /// The outputs at the next step.
    pub next_outputs: Vec<f64>,
    /// Whether the goal also fails when the readings, rounded to floats, are replayed through
    /// the interpreter (false only when the violation is within rounding).
    pub replay_violates: bool,
}

/// One goal's verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// The goal as written.
    pub goal: String,
    /// Where it is.
    pub pos: Pos,
    /// The answer.
    pub outcome: Outcome,
    /// Seconds the solver took.
    pub seconds: f64,
}

/// The tightest range of a quantity under the assumptions.
#[derive(Clone, Debug, PartialEq)]
pub struct Range {
    /// What it is the range of: an output (`steer`) or a change (`steer' - steer`).
    pub quantity: String,
    /// Its infimum.
    pub low: Extremum,
    /// Its supremum.
    pub high: Extremum,
    /// Seconds the solver took for both.
    pub seconds: f64,
}

/// The program over symbolic readings, now and at the next step.
struct Encoding {
    /// `[sensor][i]`, `i` in `0..=W`.
    readings: Vec<Vec<Real>>,
    now: Vec<Real>,
    next: Vec<Real>,
}

impl Encoding {
    fn new<A: Arithmetic<Num = Real>>(subject: &Subject, arithmetic: &A) -> Result<Self, EvalError> {
        let w = subject.window;
        let readings: Vec<Vec<Real>> = subject
            .sensors
            .iter()
            .map(|s| (0..=w).map(|i| Real::new_const(format!("h_{s}[{i}]"))).collect())
            .collect();
        let at_step = |shift: usize| -> Result<Vec<Real>, EvalError> {
            let reading = |channel: usize, lag: usize| readings[channel][w - 1 - lag + shift].clone();
            let terms = SolverReadings {
                sensor_names: subject.sensors,
                channels: subject.sensors.len(),
                window: w,
                reading: &reading,
                params: &[],
            };
            subject
                .program
                .outputs
                .iter()
                .map(|o| o.body.eval_in(arithmetic, &terms))
                .collect()
        };
        let (now, next) = (at_step(0)?, at_step(1)?);
        Ok(Self { readings, now, next })
    }
}

/// Checks each goal of `property` under all its assumptions, each solver call limited to
/// `timeout_ms`.
pub fn prove(subject: &Subject, property: &Property, timeout_ms: u32) -> Result<Vec<Verdict>, VerifyError> {
    in_fresh_context(|| {
        let encoding = Encoding::new(subject, &Reals::default())?;
        let exact = Reals::default();
        let assumed = assumptions(subject, &property.assumptions, &encoding, &exact)?;
        // A counterexample this far inside the assumptions and past the goal survives rounding
        // its readings to floats; one on the very edge may not, so it is sought first.
        let (inside, beyond) = (margin(ROBUST_MARGIN), margin(-ROBUST_MARGIN));
        let assumed_inside = assumptions(subject, &property.assumptions, &encoding, &inside)?;
        property
            .goals
            .iter()
            .map(|goal| {
                let started = Instant::now();
                let claim = symbolic_formula(subject, &goal.formula, &encoding, &exact)?;
                let outcome = match find(&assumed, &claim.not(), timeout_ms) {
                    Err(reason) => Outcome::Unknown(reason),
                    Ok(None) => Outcome::Proved,
                    Ok(Some(edge)) => {
                        let robust = symbolic_formula(subject, &goal.formula, &encoding, &beyond)?;
                        let model = find(&assumed_inside, &robust.not(), timeout_ms)
                            .ok()
                            .flatten()
                            .unwrap_or(edge);
                        let readings = encoding
                            .readings
                            .iter()
                            .map(|row| {
                                row.iter()
                                    .map(|r| model.eval(r, true).map_or(0.0, |v| v.approx_f64()))
                                    .collect()
                            })
                            .collect();
                        Outcome::Refuted(replay(subject, &goal.formula, readings)?)
                    }
                };
                Ok(Verdict {
                    goal: goal.text.clone(),
                    pos: goal.pos,
                    outcome,
                    seconds: started.elapsed().as_secs_f64(),
                })
            })
            .collect()
    })
}

/// Whether the assumptions contradict each other, so that every goal holds vacuously: `Some`
/// of the solver's answer, `None` if it gave up.
pub fn contradictory(
    subject: &Subject,
    property: &Property,
    timeout_ms: u32,
) -> Result<Option<bool>, VerifyError> {
    in_fresh_context(|| {
        let encoding = Encoding::new(subject, &Reals::default())?;
        let assumed = assumptions(subject, &property.assumptions, &encoding, &Reals::default())?;
        let truth = Bool::from_bool(true);
        Ok(find(&assumed, &truth, timeout_ms)
            .ok()
            .map(|model| model.is_none()))
    })
}

/// How far inside every comparison a sought counterexample lies.
const ROBUST_MARGIN: f64 = 1e-9;

fn margin(m: f64) -> Reals {
    Reals {
        margin: Some(crate::number::real(m)),
    }
}

/// A model of `region` where `extra` holds, `None` if there is none, or why the solver gave up.
pub(crate) fn find(region: &[Bool], extra: &Bool, timeout_ms: u32) -> Result<Option<z3::Model>, String> {
    let solver = Solver::new();
    let mut params = crate::interrupt::no_ctrl_c();
    params.set_u32("timeout", timeout_ms);
    solver.set_params(&params);
    for a in region {
        solver.assert(a);
    }
    solver.assert(extra);
    match solver.check() {
        SatResult::Unsat => Ok(None),
        SatResult::Sat => Ok(solver.get_model()),
        SatResult::Unknown => Err(solver
            .get_reason_unknown()
            .unwrap_or_else(|| "no reason given".into())),
    }
}

/// The tightest range of each output under `assumptions`.
pub fn bounds(
    subject: &Subject,
    assumptions: &[Statement],
    timeout_ms: u32,
) -> Result<Vec<Range>, VerifyError> {
    ranges(subject, assumptions, timeout_ms, |encoding, i| {
        (subject.output_names()[i].clone(), encoding.now[i].clone())
    })
}

/// The tightest range of each output's change from one step to the next under `assumptions`.
pub fn smoothness(
    subject: &Subject,
    assumptions: &[Statement],
    timeout_ms: u32,
) -> Result<Vec<Range>, VerifyError> {
    ranges(subject, assumptions, timeout_ms, |encoding, i| {
        let name = &subject.output_names()[i];
        (
            format!("{name}' - {name}"),
            Real::sub(&[&encoding.next[i], &encoding.now[i]]),
        )
    })
}

fn ranges(
    subject: &Subject,
    statements: &[Statement],
    timeout_ms: u32,
    quantity: impl Fn(&Encoding, usize) -> (String, Real) + Sync,
) -> Result<Vec<Range>, VerifyError> {
    in_fresh_context(|| {
        // The optimum over the closure, then whether the program really reaches it.
        let closure = Closure::default();
        let relaxed = Encoding::new(subject, &closure)?;
        let mut region: Vec<Bool> = assumptions(subject, statements, &relaxed, &closure)?
            .into_iter()
            .map(|a| a.holds)
            .collect();
        region.extend(closure.sides());
        let exact = Encoding::new(subject, &Reals::default())?;
        let exact_region = assumptions(subject, statements, &exact, &Reals::default())?;
        Ok((0..subject.program.outputs.len())
            .map(|i| {
                let started = Instant::now();
                let (name, objective) = quantity(&relaxed, i);
                let (_, exact_objective) = quantity(&exact, i);
                let check = Check {
                    region: &exact_region,
                    timeout_ms,
                };
                let high = check.supremum(supremum(&region, &objective, timeout_ms), &exact_objective);
                let low = check
                    .supremum(
                        supremum(&region, &objective.unary_minus(), timeout_ms),
                        &exact_objective.unary_minus(),
                    )
                    .negated();
                Range {
                    quantity: name,
                    low,
                    high,
                    seconds: started.elapsed().as_secs_f64(),
                }
            })
            .collect())
    })
}

/// Beyond this, an objective counts as unbounded.
const UNBOUNDED: f64 = 1e12;

/// Confirms an optimiser's answer with the solver over the exact (not closed) region.
struct Check<'a> {
    region: &'a [Bool],
    timeout_ms: u32,
}

impl Check<'_> {
    /// Whether some point of the region satisfies `extra`; `None` if the solver gave up.
    fn exists(&self, extra: &Bool) -> Option<bool> {
        find(self.region, extra, self.timeout_ms)
            .ok()
            .map(|model| model.is_some())
    }

    /// The supremum of `objective`, from the optimiser's answer `found` (over the closure)
    /// once the solver confirms that no point exceeds it; where it does not, the bound that
    /// doubling and bisection find.
    fn supremum(&self, found: Option<Extremum>, objective: &Real) -> Extremum {
        let exceeds = |v: f64| self.exists(&objective.gt(crate::number::real(v)));
        let start = match found {
            // No reading satisfies the assumptions.
            None | Some(Extremum::Unknown) => return Extremum::Unknown,
            Some(Extremum::Unbounded) => match exceeds(UNBOUNDED) {
                Some(true) => return Extremum::Unbounded,
                Some(false) => 0.0,
                None => return Extremum::Unknown,
            },
            // Beyond the floats (a constant such as `1e308 * 1e308`): as good as unbounded.
            Some(Extremum::Attained(v) | Extremum::Approached(v) | Extremum::Bound(v)) if !v.is_finite() => {
                return if v > 0.0 {
                    Extremum::Unbounded
                } else {
                    Extremum::Unknown
                };
            }
            Some(Extremum::Attained(v) | Extremum::Approached(v) | Extremum::Bound(v)) => v,
        };
        match exceeds(start) {
            Some(false) => match self.exists(&objective.ge(crate::number::real(start))) {
                Some(true) => Extremum::Attained(start),
                Some(false) => Extremum::Approached(start),
                None => Extremum::Unknown,
            },
            Some(true) => self.search_above(start, exceeds),
            None => Extremum::Unknown,
        }
    }

    /// The least bound above `low`, which is exceeded: doubling, then bisection to a billionth.
    fn search_above(&self, mut low: f64, exceeds: impl Fn(f64) -> Option<bool>) -> Extremum {
        let mut step = low.abs().max(1.0);
        let mut high = low + step;
        loop {
            match exceeds(high) {
                Some(true) if high > UNBOUNDED => return Extremum::Unbounded,
                Some(true) => {
                    (low, step) = (high, step * 2.0);
                    high = low + step;
                }
                Some(false) => break,
                None => return Extremum::Unknown,
            }
        }
        while high - low > 1e-9 * high.abs().max(1.0) {
            let mid = 0.5 * (low + high);
            match exceeds(mid) {
                Some(true) => low = mid,
                Some(false) => high = mid,
                None => return Extremum::Unknown,
            }
        }
        Extremum::Bound(high)
    }
}

/// A fresh Z3 context for one verification, so that runs do not share solver state.
/// `f` in a fresh Z3 context; interrupted if the process was asked to stop before or during it
/// (a check cut short answers "unknown", which is not the solver's verdict).
fn in_fresh_context<T: Send + Sync>(
    f: impl FnOnce() -> Result<T, VerifyError> + Send + Sync,
) -> Result<T, VerifyError> {
    match crate::interrupt::in_fresh_context(f) {
        Some(answer) if !crate::interrupt::stopped() => answer,
        _ => Err(VerifyError::Interrupted),
    }
}

fn assumptions<A: Arithmetic<Num = Real>>(
    subject: &Subject,
    statements: &[Statement],
    encoding: &Encoding,
    arithmetic: &A,
) -> Result<Vec<A::Bool>, VerifyError> {
    statements
        .iter()
        .map(|s| symbolic_formula(subject, &s.formula, encoding, arithmetic))
        .collect()
}

fn symbolic_formula<A: Arithmetic<Num = Real>>(
    subject: &Subject,
    formula: &Formula,
    encoding: &Encoding,
    arithmetic: &A,
) -> Result<A::Bool, VerifyError> {
    let values = Values {
        arithmetic,
        subject,
        reading: &|sensor, i| encoding.readings[sensor][i].clone(),
        now: &encoding.now,
        next: &encoding.next,
        expanded: std::cell::Cell::new(0),
    };
    values.formula(formula, &mut Vec::new())
}

/// Replays `readings` through the float64 interpreter: the outputs, and whether `goal` fails.
fn replay(subject: &Subject, goal: &Formula, readings: Vec<Vec<f64>>) -> Result<Counterexample, VerifyError> {
    let w = subject.window;
    let history_from = |shift: usize| {
        let mut history = History::new(subject.sensors.len(), w);
        let at = |i: usize| readings.iter().map(|row| row[i + shift]).collect::<Vec<f64>>();
        history.reset(&at(0));
        for i in 1..w {
            history.push(&at(i));
        }
        history
    };
    let run = |history: &History| -> Result<Vec<f64>, EvalError> {
        let scope = Scope {
            history,
            sensor_names: subject.sensors,
            params: &[],
        };
        subject
            .program
            .outputs
            .iter()
            .map(|o| o.body.eval(&scope))
            .collect()
    };
    let outputs = run(&history_from(0))?;
    let next_outputs = run(&history_from(1))?;
    let values = Values {
        arithmetic: &Float64,
        subject,
        reading: &|sensor, i| readings[sensor][i],
        now: &outputs,
        next: &next_outputs,
        expanded: std::cell::Cell::new(0),
    };
    let holds = values.formula(goal, &mut Vec::new())?;
    Ok(Counterexample {
        readings,
        outputs,
        next_outputs,
        replay_violates: !holds,
    })
}

/// A property's terms valued in some arithmetic: readings by sensor and index, outputs now and
/// next.
struct Values<'a, A: Arithmetic> {
    arithmetic: &'a A,
    subject: &'a Subject<'a>,
    reading: &'a dyn Fn(usize, usize) -> A::Num,
    now: &'a [A::Num],
    next: &'a [A::Num],
    /// Instances of `forall` and `sum` bodies built so far: bounded, since a window makes
    /// unranged `forall`s as long as it is.
    expanded: std::cell::Cell<u128>,
}

impl<A: Arithmetic> Values<'_, A> {
    fn formula(&self, formula: &Formula, bound: &mut Vec<(String, i64)>) -> Result<A::Bool, VerifyError> {
        let a = self.arithmetic;
        Ok(match formula {
            Formula::Chain { terms, relations } => {
                let values: Vec<A::Num> = terms
                    .iter()
                    .map(|t| self.term(t, bound))
                    .collect::<Result<_, _>>()?;
                let mut links = relations
                    .iter()
                    .zip(values.windows(2))
                    .map(|(relation, pair)| self.relate(*relation, &pair[0], &pair[1]));
                let first = links.next().expect("a chain has a relation");
                links.fold(first, |all, link| a.and(all, link))
            }
            Formula::And(p, q) => {
                let p = self.formula(p, bound)?;
                a.and(p, self.formula(q, bound)?)
            }
            Formula::Or(p, q) => {
                let p = self.formula(p, bound)?;
                a.or(p, self.formula(q, bound)?)
            }
            Formula::Implies(p, q) => {
                let p = self.formula(p, bound)?;
                a.or(a.not(p), self.formula(q, bound)?)
            }
            Formula::Not(p) => a.not(self.formula(p, bound)?),
            Formula::Forall { var, range, body } => {
                let (from, to) = range.unwrap_or((0, self.subject.window as i64 + 1));
                let mut all = self.truth();
                for value in from..to {
                    self.expand()?;
                    bound.push((var.clone(), value));
                    let holds = self.formula(body, bound);
                    bound.pop();
                    all = a.and(all, holds?);
                }
                all
            }
        })
    }

    /// Counts one more instance, refused past `MAX_EXPANSION`.
    fn expand(&self) -> Result<(), VerifyError> {
        self.expanded.set(self.expanded.get() + 1);
        if self.expanded.get() > crate::property::MAX_EXPANSION {
            Err(VerifyError::TooLarge)
        } else {
            Ok(())
        }
    }

    fn truth(&self) -> A::Bool {
        let zero = self.arithmetic.constant(0.0);
        self.arithmetic.compare(CmpOp::Le, &zero, &zero)
    }

    fn relate(&self, relation: Relation, x: &A::Num, y: &A::Num) -> A::Bool {
        let a = self.arithmetic;
        match relation {
            Relation::Lt => a.compare(CmpOp::Lt, x, y),
            Relation::Le => a.compare(CmpOp::Le, x, y),
            Relation::Gt => a.compare(CmpOp::Gt, x, y),
            Relation::Ge => a.compare(CmpOp::Ge, x, y),
            Relation::Eq => a.and(a.compare(CmpOp::Le, x, y), a.compare(CmpOp::Ge, x, y)),
            Relation::Ne => a.not(a.and(a.compare(CmpOp::Le, x, y), a.compare(CmpOp::Ge, x, y))),
        }
    }

    fn term(&self, term: &Term, bound: &mut Vec<(String, i64)>) -> Result<A::Num, VerifyError> {
        let a = self.arithmetic;
        Ok(match term {
            Term::Number(v) => a.constant(*v),
            Term::Reading { sensor, index, pos } => {
                let channel = resolve_sensor(sensor, self.subject.sensors, self.subject.sensors.len())
                    .map_err(|_| self.unknown_sensor(sensor, *pos))?;
                let i = match index {
                    Index::Fixed(i) => *i,
                    Index::Var { name, offset, pos } => {
                        let value = bound.iter().rev().find(|(v, _)| v == name).map(|(_, v)| *v);
                        let value = value.ok_or_else(|| {
                            located(*pos, format!("`{name}` is not bound by a `forall` or `sum`"))
                        })?;
                        value.checked_add(*offset).ok_or_else(|| {
                            located(*pos, format!("`{name}` {offset:+} is beyond any reading's index"))
                        })?
                    }
                };
                let last = self.subject.window as i64;
                if !(0..=last).contains(&i) {
                    return Err(located(
                        *pos,
                        format!("reading index {i} is outside 0..={last} (window {last}, and the next step's reading)"),
                    ));
                }
                (self.reading)(channel, i as usize)
            }
            Term::Output { name, next, pos } => {
                let names = self.subject.output_names();
                let Some(i) = names.iter().position(|n| n.eq_ignore_ascii_case(name)) else {
                    return Err(located(
                        *pos,
                        format!(
                            "the program has no output `{name}`; its outputs are {}",
                            names.join(", ")
                        ),
                    ));
                };
                if *next {
                    self.next[i].clone()
                } else {
                    self.now[i].clone()
                }
            }
            Term::Binary(op, x, y) => a.binary(*op, &self.term(x, bound)?, &self.term(y, bound)?),
            Term::Neg(x) => a.neg(&self.term(x, bound)?),
            Term::Abs(x) => {
                let x = self.term(x, bound)?;
                let negative = a.compare(CmpOp::Lt, &x, &a.constant(0.0));
                a.select(negative, a.neg(&x), x)
            }
            Term::Sum { var, from, to, body } => {
                let mut sum = a.constant(0.0);
                for value in *from..*to {
                    self.expand()?;
                    bound.push((var.clone(), value));
                    let summand = self.term(body, bound);
                    bound.pop();
                    sum = a.binary(BinOp::Add, &sum, &summand?);
                }
                sum
            }
        })
    }

    fn unknown_sensor(&self, sensor: &SensorRef, pos: Pos) -> VerifyError {
        located(
            pos,
            format!(
                "the program's histories have no sensor `{sensor}`; they hold {}",
                self.subject
                    .sensors
                    .iter()
                    .map(|s| format!("h_{s}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )
    }
}

fn located(pos: Pos, message: String) -> VerifyError {
    VerifyError::Property(ParseError { pos, message })
}
