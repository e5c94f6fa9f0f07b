//! The printer: typed trees back to text that parses to the same tree.

use crate::ast::{BinOp, Cond, Expr, Program, Seq};
use std::fmt::{self, Write};

/// Which of the paper's two notations to print.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Style {
    /// The main paper's: `peek(h, -1)`, `peek(h, -2)`.
    #[default]
    Paper,
    /// The appendix's: `hd(h)`, `hd(tl(h))`.
    Appendix,
}

impl Program {
    /// The program as text in `style`: header line, then one line per output.
    pub fn to_text(&self, style: Style) -> String {
        let mut out = String::new();
        let header = &self.header;
        if !header.is_empty() {
            out.push_str("#!");
            if let Some(env) = &header.env {
                write!(out, " env={env}").unwrap();
            }
            if let Some(window) = header.window {
                write!(out, " window={window}").unwrap();
            }
            out.push('\n');
        }
        for output in &self.outputs {
            if let Some(name) = &output.name {
                write!(out, "{name} = ").unwrap();
            }
            Printer { out: &mut out, style }.expr(&output.body, Level::Top);
            out.push('\n');
        }
        out
    }
}

impl Expr {
    /// The expression as text in `style`.
    pub fn to_text(&self, style: Style) -> String {
        let mut out = String::new();
        Printer { out: &mut out, style }.expr(self, Level::Top);
        out
    }
}

impl Cond {
    /// The condition as text in `style`.
    pub fn to_text(&self, style: Style) -> String {
        let mut out = String::new();
        Printer { out: &mut out, style }.cond(self, CondContext::Top);
        out
    }
}

impl fmt::Display for Program {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text(Style::Paper))
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text(Style::Paper))
    }
}

/// How tightly a numeric expression binds, loosest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Level {
    Top,
    Sum,
    Product,
    Unary,
    Atom,
}

fn level_of(op: BinOp) -> Level {
    match op {
        BinOp::Add | BinOp::Sub => Level::Sum,
        BinOp::Mul | BinOp::Div => Level::Product,
    }
}

fn expr_level(expr: &Expr) -> Level {
    match expr {
        Expr::If { .. } => Level::Top,
        Expr::Binary { op, .. } => level_of(*op),
        Expr::Neg(_) => Level::Unary,
        Expr::Const(v) if v.is_sign_negative() => Level::Unary,
        _ => Level::Atom,
    }
}

struct Printer<'a> {
    out: &'a mut String,
    style: Style,
}

impl Printer<'_> {
    /// Prints `expr` where the context needs at least `need`; parenthesises otherwise.
    fn expr(&mut self, expr: &Expr, need: Level) {
        let paren = expr_level(expr) < need;
        if paren {
            self.out.push('(');
        }
        match expr {
            Expr::Const(v) => write!(self.out, "{v:?}").unwrap(),
            Expr::Param(i) => write!(self.out, "?{i}").unwrap(),
            Expr::Action(k) => write!(self.out, "{k}").unwrap(),
            Expr::Peek { seq, index } => self.peek(seq, *index),
            Expr::Fold(seq) => {
                self.out.push_str("fold(+, ");
                self.seq(seq);
                self.out.push(')');
            }
            Expr::Binary { op, lhs, rhs } => {
                let level = level_of(*op);
                self.expr(lhs, level);
                write!(self.out, " {} ", op.symbol()).unwrap();
                self.expr(rhs, next_level(level));
            }
            Expr::Neg(inner) => {
                self.out.push('-');
                if let Expr::Const(v) = **inner {
                    // `-(0.5)` keeps a negated constant apart from the literal `-0.5`.
                    write!(self.out, "({v:?})").unwrap();
                } else {
                    self.expr(inner, Level::Unary);
                }
            }
            Expr::If {
                cond,
                then,
                otherwise,
            } => {
                self.out.push_str("if ");
                self.cond(cond, CondContext::Top);
                self.out.push_str(" then ");
                let then_need = if matches!(**then, Expr::If { .. }) {
                    Level::Sum
                } else {
                    Level::Top
                };
                self.expr(then, then_need);
                self.out.push_str(" else ");
                self.expr(otherwise, Level::Top);
            }
        }
        if paren {
            self.out.push(')');
        }
    }

    fn peek(&mut self, seq: &Seq, index: i64) {
        if self.style == Style::Appendix && index < 0 {
            let tails = (-index - 1) as usize;
            self.out.push_str("hd(");
            for _ in 0..tails {
                self.out.push_str("tl(");
            }
            self.seq(seq);
            for _ in 0..=tails {
                self.out.push(')');
            }
        } else {
            self.out.push_str("peek(");
            self.seq(seq);
            write!(self.out, ", {index})").unwrap();
        }
    }

    fn seq(&mut self, seq: &Seq) {
        match seq {
            Seq::Sensor(sensor) => write!(self.out, "{sensor}").unwrap(),
            Seq::Tail(inner) => {
                self.out.push_str("tl(");
                self.seq(inner);
                self.out.push(')');
            }
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let level = level_of(*op);
                self.out.push('(');
                if *scalar_left {
                    self.expr(scalar, level);
                    write!(self.out, " {} ", op.symbol()).unwrap();
                    self.seq(seq);
                } else {
                    self.seq(seq);
                    write!(self.out, " {} ", op.symbol()).unwrap();
                    self.expr(scalar, next_level(level));
                }
                self.out.push(')');
            }
        }
    }

    fn cond(&mut self, cond: &Cond, context: CondContext) {
        let paren = match (cond, context) {
            (Cond::Cmp { .. }, CondContext::Top) => false,
            (Cond::Cmp { .. }, _) => true,
            (Cond::Not(_), _) => false,
            (Cond::And(..), CondContext::AndLeft | CondContext::Top) => false,
            (Cond::Or(..), CondContext::OrLeft | CondContext::Top) => false,
            _ => true,
        };
        if paren {
            self.out.push('(');
        }
        match cond {
            Cond::Cmp { op, lhs, rhs } => {
                self.expr(lhs, Level::Sum);
                write!(self.out, " {} ", op.symbol()).unwrap();
                self.expr(rhs, Level::Sum);
            }
            Cond::And(a, b) => {
                self.cond(a, CondContext::AndLeft);
                self.out.push_str(" and ");
                self.cond(b, CondContext::Operand);
            }
            Cond::Or(a, b) => {
                self.cond(a, CondContext::OrLeft);
                self.out.push_str(" or ");
                self.cond(b, CondContext::Operand);
            }
            Cond::Not(inner) => {
                self.out.push_str("not ");
                self.cond(inner, CondContext::Operand);
            }
        }
        if paren {
            self.out.push(')');
        }
    }
}

/// Where a condition is printed: alone, or as an operand of `and`/`or`/`not`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum CondContext {
    Top,
    AndLeft,
    OrLeft,
    Operand,
}

/// What a right operand needs so that `a - (b - c)` keeps its parentheses.
fn next_level(level: Level) -> Level {
    match level {
        Level::Top => Level::Sum,
        Level::Sum => Level::Product,
        Level::Product => Level::Unary,
        Level::Unary | Level::Atom => Level::Atom,
    }
}
