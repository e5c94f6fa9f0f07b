//! Checks sorts and builds the typed AST from [`Term`]s.
//!
//! The typer is where the paper's two notations meet: `hd(tl^k(s))` and `peek(s, -(k+1))`
//! become one [`Expr::Peek`]. Run over a sketch's productions it also infers each nonterminal's
//! sort, standing placeholders in for what is not yet known.

use crate::ast::{Cond, Expr, SensorRef, Seq};
use crate::error::{ParseError, Pos};
use crate::term::{Term, TermKind};
use std::collections::BTreeMap;

/// The three sorts of the language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Sort {
    Num,
    Cond,
    Seq,
}

impl Sort {
    fn noun(self) -> &'static str {
        match self {
            Sort::Num => "a number",
            Sort::Cond => "a condition",
            Sort::Seq => "a sequence",
        }
    }
}

/// The sorts of a sketch's nonterminals, as far as they are known.
pub(crate) type SortTable = BTreeMap<String, Sort>;

pub(crate) struct Typer<'a> {
    /// While checking a sketch: nonterminal sorts found so far. `None` for concrete terms.
    sketch: Option<&'a mut SortTable>,
}

impl Typer<'static> {
    /// A typer for programs and fully instantiated templates.
    pub(crate) fn program() -> Self {
        Self { sketch: None }
    }
}

impl<'a> Typer<'a> {
    /// A typer that checks sketch productions, recording nonterminal sorts in `table`.
    pub(crate) fn sketch(table: &'a mut SortTable) -> Self {
        Self { sketch: Some(table) }
    }

    /// Types a program output: a discrete policy when every result is written as an action.
    pub(crate) fn output(&mut self, term: &Term) -> Result<Expr, ParseError> {
        let actions = term.results_are_actions();
        self.expr(term, true, actions)
    }

    /// Types `term` as sort `sort`, discarding the result: how sketch productions are checked.
    pub(crate) fn check(&mut self, term: &Term, sort: Sort) -> Result<(), ParseError> {
        match sort {
            Sort::Num => self.output(term).map(drop),
            Sort::Cond => self.cond(term).map(drop),
            Sort::Seq => self.seq(term).map(drop),
        }
    }

    /// The sort a term has, judged from its shape; `None` when it hangs on an unknown
    /// nonterminal.
    pub(crate) fn sort_of(&self, term: &Term) -> Option<Sort> {
        use TermKind::*;
        match &term.kind {
            Number { .. }
            | Param(_)
            | Hole(_)
            | Action(_)
            | ActionVar(_)
            | Peek(..)
            | Fold(_)
            | Neg(_)
            | If(..) => Some(Sort::Num),
            Sensor(_) | SensorVar(_) | Tail(_) => Some(Sort::Seq),
            Cmp(..) | And(..) | Or(..) | Not(_) => Some(Sort::Cond),
            NonTerminal(name) => self.sketch.as_ref().and_then(|t| t.get(name).copied()),
            Binary(_, a, b) => match (self.sort_of(a), self.sort_of(b)) {
                (Some(Sort::Seq), _) | (_, Some(Sort::Seq)) => Some(Sort::Seq),
                (Some(Sort::Num), Some(Sort::Num)) => Some(Sort::Num),
                _ => None,
            },
        }
    }

    fn nonterminal(&mut self, name: &str, sort: Sort, pos: Pos) -> Result<(), ParseError> {
        let Some(table) = self.sketch.as_mut() else {
            return Err(ParseError::new(pos, format!("unknown name `{name}`")));
        };
        match table.get(name) {
            Some(&known) if known != sort => Err(ParseError::new(
                pos,
                format!(
                    "`{name}` stands for {} elsewhere but {} here",
                    known.noun(),
                    sort.noun()
                ),
            )),
            _ => {
                table.insert(name.to_string(), sort);
                Ok(())
            }
        }
    }

    fn mismatch(&self, term: &Term, expected: Sort) -> ParseError {
        let found = self.sort_of(term);
        let message = match (expected, found) {
            (Sort::Num, Some(Sort::Seq)) => {
                "this is a sequence, not a number: read it with hd(…), peek(…, -k) or fold(+, …)".to_string()
            }
            (Sort::Num, Some(Sort::Cond)) => {
                "a condition cannot stand where a number is expected: use `if … then … else …`".to_string()
            }
            (Sort::Seq, Some(Sort::Num)) => {
                "expected a sequence (a sensor such as h_TrackPos, tl(…), or `(c - h)`), found a number"
                    .to_string()
            }
            (expected, Some(found)) => format!("expected {}, found {}", expected.noun(), found.noun()),
            (expected, None) => format!("expected {}", expected.noun()),
        };
        ParseError::new(term.pos, message)
    }

    /// Types a number. `result` says the term is where the output's value comes from (reached
    /// through `if` branches only); `actions` that whole numbers there are actions.
    fn expr(&mut self, term: &Term, result: bool, actions: bool) -> Result<Expr, ParseError> {
        use TermKind::*;
        Ok(match &term.kind {
            Number { value, int } => match int {
                Some(k) if result && actions => Expr::Action(usize::try_from(*k).unwrap_or(usize::MAX)),
                _ => Expr::Const(*value),
            },
            Param(i) => Expr::Param(*i),
            Hole(_) => Expr::Param(0),
            Action(k) if result => Expr::Action(*k),
            ActionVar(_) if result => Expr::Action(0),
            Action(_) | ActionVar(_) => {
                return Err(ParseError::new(
                    term.pos,
                    "an action can only stand where the program's result is, not inside arithmetic or a condition",
                ))
            }
            Peek(seq, index) => Expr::peek(self.seq(seq)?, *index),
            Fold(seq) => Expr::Fold(self.seq(seq)?),
            Binary(op, a, b) => {
                if self.sort_of(term) == Some(Sort::Seq) {
                    return Err(self.mismatch(term, Sort::Num));
                }
                Expr::binary(*op, self.expr(a, false, false)?, self.expr(b, false, false)?)
            }
            Neg(a) => Expr::Neg(Box::new(self.expr(a, false, false)?)),
            If(cond, then, otherwise) => Expr::If {
                cond: Box::new(self.cond(cond)?),
                then: Box::new(self.expr(then, result, actions)?),
                otherwise: Box::new(self.expr(otherwise, result, actions)?),
            },
            NonTerminal(name) => {
                self.nonterminal(name, Sort::Num, term.pos)?;
                Expr::Const(0.0)
            }
            Sensor(_) | SensorVar(_) | Tail(_) | Cmp(..) | And(..) | Or(..) | Not(_) => {
                return Err(self.mismatch(term, Sort::Num))
            }
        })
    }

    fn cond(&mut self, term: &Term) -> Result<Cond, ParseError> {
        use TermKind::*;
        Ok(match &term.kind {
            Cmp(op, a, b) => Cond::Cmp {
                op: *op,
                lhs: self.expr(a, false, false)?,
                rhs: self.expr(b, false, false)?,
            },
            And(a, b) => Cond::And(Box::new(self.cond(a)?), Box::new(self.cond(b)?)),
            Or(a, b) => Cond::Or(Box::new(self.cond(a)?), Box::new(self.cond(b)?)),
            Not(a) => Cond::Not(Box::new(self.cond(a)?)),
            NonTerminal(name) => {
                self.nonterminal(name, Sort::Cond, term.pos)?;
                Cond::Cmp {
                    op: crate::ast::CmpOp::Lt,
                    lhs: Expr::Const(0.0),
                    rhs: Expr::Const(0.0),
                }
            }
            _ => {
                return Err(ParseError::new(
                    term.pos,
                    match self.sort_of(term) {
                        Some(found) => format!(
                            "expected a condition (a comparison such as `x > 0`), found {}",
                            found.noun()
                        ),
                        None => "expected a condition (a comparison such as `x > 0`)".to_string(),
                    },
                ))
            }
        })
    }

    fn seq(&mut self, term: &Term) -> Result<Seq, ParseError> {
        use TermKind::*;
        Ok(match &term.kind {
            Sensor(sensor) => Seq::Sensor(sensor.clone()),
            SensorVar(_) => Seq::Sensor(SensorRef::Index(0)),
            Tail(inner) => Seq::Tail(Box::new(self.seq(inner)?)),
            Binary(op, a, b) => {
                let scalar_left = match (self.sort_of(a), self.sort_of(b)) {
                    (Some(Sort::Seq), Some(Sort::Seq)) => {
                        return Err(ParseError::new(
                            term.pos,
                            "element-wise arithmetic takes a number and a sequence, not two sequences",
                        ))
                    }
                    (Some(Sort::Seq), _) | (None, Some(Sort::Num)) => false,
                    (_, Some(Sort::Seq)) | (Some(Sort::Num), None) => true,
                    (Some(Sort::Num), Some(Sort::Num)) => return Err(self.mismatch(term, Sort::Seq)),
                    _ => {
                        return Err(ParseError::new(
                            term.pos,
                            "cannot tell which side of this operator is the sequence",
                        ))
                    }
                };
                let (scalar, seq) = if scalar_left { (a, b) } else { (b, a) };
                Seq::Map {
                    op: *op,
                    scalar: Box::new(self.expr(scalar, false, false)?),
                    seq: Box::new(self.seq(seq)?),
                    scalar_left,
                }
            }
            NonTerminal(name) => {
                self.nonterminal(name, Sort::Seq, term.pos)?;
                Seq::Sensor(SensorRef::Index(0))
            }
            _ => return Err(self.mismatch(term, Sort::Seq)),
        })
    }
}
