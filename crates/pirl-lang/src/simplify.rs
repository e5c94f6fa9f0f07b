//! Simplification that keeps a program's actions: what a search prints with every term it
//! tried, read as a person would write it.
//!
//! Each rewrite gives the same float64 value as the tree it replaces, for finite readings (an
//! environment's readings are always finite):
//! - a constant subtree is folded to its value, as running it computes it;
//! - a term with a factor 0 is dropped (unless it divides, where a zero divisor could make an
//!   infinity that 0 times is not 0), `e + 0`, `e - 0`, `1 * e` and `e / 1` are `e`;
//! - an `if` whose condition is decided is its live branch: a comparison of constants, or, by
//!   the caller's `decide` (`pirl_smt::decide` over the sensors' ranges), a condition that holds
//!   at every reading the environment can give, or at none;
//! - an `if` whose branches agree is that branch;
//! - `peek((c - h), -1)` reads `c - peek(h, -1)`: the element of an element-wise difference is
//!   the difference of the element.
//!
//! What was removed is reported, so that a reader knows what the search's program held.

use crate::ast::{BinOp, Cond, Expr, Output, Program, Seq};
use crate::print::Style;

/// A condition's fate over the readings allowed, as the caller's decider says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fate {
    /// It holds at every allowed reading: the `else` branch is dead.
    Always,
    /// It fails at every allowed reading: the `then` branch is dead.
    Never,
    /// It depends on the readings.
    Depends,
}

/// A simplified program and what was taken out of it, in words.
#[derive(Clone, Debug, PartialEq)]
pub struct Simplified {
    /// The program, acting as the original on every reading allowed.
    pub program: Program,
    /// What was removed, one line each, in the order found.
    pub removed: Vec<String>,
}

/// Simplifies every output of `program`; `decide` says what a condition does over the readings
/// the environment can give (`|_| Fate::Depends` decides nothing but comparisons of constants).
pub fn simplify(program: &Program, decide: &mut dyn FnMut(&Cond) -> Fate) -> Simplified {
    let mut simplifier = Simplifier {
        decide,
        removed: Vec::new(),
    };
    let outputs = program
        .outputs
        .iter()
        .map(|output| Output {
            name: output.name.clone(),
            body: simplifier.expr(&output.body),
        })
        .collect();
    Simplified {
        program: Program {
            header: program.header.clone(),
            outputs,
        },
        removed: simplifier.removed,
    }
}

/// A condition simplified: decided, or still open.
enum Simple {
    Known(bool),
    Open(Cond),
}
use Simple::{Known, Open};

struct Simplifier<'d> {
    decide: &'d mut dyn FnMut(&Cond) -> Fate,
    removed: Vec<String>,
}

impl Simplifier<'_> {
    fn expr(&mut self, expr: &Expr) -> Expr {
        match expr {
            Expr::Binary { op, lhs, rhs } => {
                let (lhs, rhs) = (self.expr(lhs), self.expr(rhs));
                self.binary(*op, lhs, rhs)
            }
            Expr::Neg(inner) => match self.expr(inner) {
                Expr::Const(c) => Expr::Const(-c),
                other => Expr::Neg(Box::new(other)),
            },
            Expr::If {
                cond,
                then,
                otherwise,
            } => {
                let (cond, fate) = match self.cond(cond) {
                    Known(true) => (cond.as_ref().clone(), Fate::Always),
                    Known(false) => (cond.as_ref().clone(), Fate::Never),
                    Open(cond) => {
                        let fate = match cond {
                            // A comparison was decided already, as it was simplified.
                            Cond::Cmp { .. } => Fate::Depends,
                            _ => (self.decide)(&cond),
                        };
                        (cond, fate)
                    }
                };
                let text = cond.to_text(Style::Paper);
                match fate {
                    Fate::Always => {
                        self.removed.push(format!(
                            "`{text}` always holds: its `else` branch `{}` is dead",
                            otherwise.to_text(Style::Paper)
                        ));
                        self.expr(then)
                    }
                    Fate::Never => {
                        self.removed.push(format!(
                            "`{text}` never holds: its `then` branch `{}` is dead",
                            then.to_text(Style::Paper)
                        ));
                        self.expr(otherwise)
                    }
                    Fate::Depends => {
                        let (then, otherwise) = (self.expr(then), self.expr(otherwise));
                        if then == otherwise {
                            self.removed
                                .push(format!("`{text}` chooses between equal branches"));
                            then
                        } else {
                            Expr::If {
                                cond: Box::new(cond),
                                then: Box::new(then),
                                otherwise: Box::new(otherwise),
                            }
                        }
                    }
                }
            }
            Expr::Peek { seq, index } => match self.seq(seq) {
                // The element of an element-wise `(c - h)` is `c - h`'s element.
                Seq::Map {
                    op,
                    scalar,
                    seq,
                    scalar_left,
                } => {
                    let element = Expr::Peek {
                        seq: *seq,
                        index: *index,
                    };
                    let (lhs, rhs) = if scalar_left {
                        (*scalar, element)
                    } else {
                        (element, *scalar)
                    };
                    Expr::binary(op, lhs, rhs)
                }
                seq => Expr::Peek { seq, index: *index },
            },
            Expr::Fold(seq) => Expr::Fold(self.seq(seq)),
            Expr::Const(_) | Expr::Param(_) | Expr::Action(_) => expr.clone(),
        }
    }

    fn binary(&mut self, op: BinOp, lhs: Expr, rhs: Expr) -> Expr {
        let zero = |e: &Expr| matches!(e, Expr::Const(c) if *c == 0.0);
        let one = |e: &Expr| matches!(e, Expr::Const(c) if *c == 1.0);
        match (op, &lhs, &rhs) {
            (_, Expr::Const(a), Expr::Const(b)) if op.apply(*a, *b).is_finite() => {
                Expr::Const(op.apply(*a, *b))
            }
            (BinOp::Mul, _, _) if (zero(&lhs) && !divides(&rhs)) || (zero(&rhs) && !divides(&lhs)) => {
                let term = Expr::binary(op, lhs, rhs);
                self.removed
                    .push(format!("`{}` has a factor 0", term.to_text(Style::Paper)));
                Expr::Const(0.0)
            }
            (BinOp::Add, _, _) if zero(&lhs) => rhs,
            (BinOp::Add | BinOp::Sub, _, _) if zero(&rhs) => lhs,
            (BinOp::Mul, _, _) if one(&lhs) => rhs,
            (BinOp::Mul | BinOp::Div, _, _) if one(&rhs) => lhs,
            _ => Expr::binary(op, lhs, rhs),
        }
    }

    /// The condition simplified: its comparisons decided where they can be (by their constants,
    /// or the decider), and what is decided folded into the `and`s, `or`s and `not`s around.
    fn cond(&mut self, cond: &Cond) -> Simple {
        match cond {
            Cond::Cmp { op, lhs, rhs } => {
                let cmp = Cond::Cmp {
                    op: *op,
                    lhs: self.expr(lhs),
                    rhs: self.expr(rhs),
                };
                if let Some(known) = constant_comparison(&cmp) {
                    return Known(known);
                }
                match (self.decide)(&cmp) {
                    Fate::Always => Known(true),
                    Fate::Never => Known(false),
                    Fate::Depends => Open(cmp),
                }
            }
            Cond::Not(inner) => match self.cond(inner) {
                Known(known) => Known(!known),
                Open(inner) => Open(Cond::Not(Box::new(inner))),
            },
            Cond::And(a, b) => self.junction(cond, a, b, true),
            Cond::Or(a, b) => self.junction(cond, a, b, false),
        }
    }

    /// `a and b` (`conjunction`) or `a or b`: a side that decides the whole decides it, and a
    /// side that cannot change it is dropped (and reported).
    fn junction(&mut self, whole: &Cond, a: &Cond, b: &Cond, conjunction: bool) -> Simple {
        let (sa, sb) = (self.cond(a), self.cond(b));
        let mut drop = |side: &Cond| {
            let (holds, word) = if conjunction {
                ("always", "and")
            } else {
                ("never", "or")
            };
            self.removed.push(format!(
                "`{}` {holds} holds: dropped from `{}` ({word})",
                side.to_text(Style::Paper),
                whole.to_text(Style::Paper)
            ));
        };
        match (sa, sb) {
            // false and _, _ or true: the whole is decided.
            (Known(k), _) | (_, Known(k)) if k != conjunction => Known(k),
            (Known(_), Known(_)) => Known(conjunction),
            (Known(_), Open(kept)) => {
                drop(a);
                Open(kept)
            }
            (Open(kept), Known(_)) => {
                drop(b);
                Open(kept)
            }
            (Open(a), Open(b)) => Open(if conjunction {
                Cond::And(Box::new(a), Box::new(b))
            } else {
                Cond::Or(Box::new(a), Box::new(b))
            }),
        }
    }

    fn seq(&mut self, seq: &Seq) -> Seq {
        match seq {
            Seq::Sensor(_) => seq.clone(),
            Seq::Tail(inner) => Seq::Tail(Box::new(self.seq(inner))),
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => Seq::Map {
                op: *op,
                scalar: Box::new(self.expr(scalar)),
                seq: Box::new(self.seq(seq)),
                scalar_left: *scalar_left,
            },
        }
    }
}

/// The value of a comparison of two constants; `None` for anything else.
fn constant_comparison(cond: &Cond) -> Option<bool> {
    match cond {
        Cond::Cmp {
            op,
            lhs: Expr::Const(a),
            rhs: Expr::Const(b),
        } => Some(op.apply(*a, *b)),
        _ => None,
    }
}

/// Whether `expr` divides anywhere (and so could be infinite or NaN on finite readings).
fn divides(expr: &Expr) -> bool {
    let mut found = false;
    expr.visit(&mut |node| {
        if let crate::ast::Node::Expr(Expr::Binary { op: BinOp::Div, .. }) = node {
            found = true;
        }
    });
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_program;

    fn simplified(text: &str, fate: Fate) -> (String, Vec<String>) {
        let program = parse_program(text).unwrap();
        let done = simplify(&program, &mut |_| fate);
        (
            done.program.to_text(Style::Paper).trim_end().to_string(),
            done.removed,
        )
    }

    #[test]
    fn zero_terms_go_and_constants_fold() {
        let (text, removed) = simplified(
            "0.0 * peek((0.5 - h_RPM), -1) + (2.0 * 3.0) * peek(h_TrackPos, -1) + 0.0",
            Fate::Depends,
        );
        assert_eq!(text, "6.0 * peek(h_TrackPos, -1)");
        assert_eq!(removed, ["`0.0 * (0.5 - peek(h_RPM, -1))` has a factor 0"]);
    }

    #[test]
    fn a_decided_condition_leaves_its_live_branch() {
        let text = "if 2.0 + 4.0 * peek(h_RPM, -1) > 0.0 then 0.5 * peek((0.3 - h_TrackPos), -1) \
                    else 0.0 * fold(+, h_RPM)";
        let (always, removed) = simplified(text, Fate::Always);
        assert_eq!(always, "0.5 * (0.3 - peek(h_TrackPos, -1))");
        assert!(removed[0].contains("always holds"), "{removed:?}");
        let (never, _) = simplified(text, Fate::Never);
        assert_eq!(never, "0.0");
        let (depends, _) = simplified(text, Fate::Depends);
        assert!(depends.starts_with("if "), "{depends}");
    }

    #[test]
    fn a_comparison_of_constants_needs_no_decider_and_equal_branches_merge() {
        let (text, _) = simplified("if 1.0 < 2.0 then 1 else 0", Fate::Depends);
        assert_eq!(text, "1");
        let (text, removed) = simplified("if peek(h_x, -1) > 0.0 then 2 else 2", Fate::Depends);
        assert_eq!(text, "2");
        assert_eq!(removed, ["`peek(h_x, -1) > 0.0` chooses between equal branches"]);
    }

    #[test]
    fn a_factor_0_of_a_division_stays() {
        let (text, removed) = simplified("0.0 * (1.0 / peek(h_x, -1))", Fate::Depends);
        assert_eq!(text, "0.0 * (1.0 / peek(h_x, -1))");
        assert!(removed.is_empty());
    }
}
