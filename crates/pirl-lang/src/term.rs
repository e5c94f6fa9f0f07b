//! The untyped tree the parser builds, before sorts are checked.
//!
//! Programs and sketches share one surface syntax; sketches add holes (`?name`), sensor and
//! action variables (`$h`, `@a`) and nonterminals. The typer turns a [`Term`] into the typed
//! AST once every sort is known.

use crate::ast::{BinOp, CmpOp, SensorRef};
use crate::error::Pos;

/// The children of a node kind, left to right, borrowed with `$borrow` (`&` or `&mut`): one
/// list of the kinds' shapes for both kinds of access.
macro_rules! children_of {
    ($kind:expr, $($borrow:tt)+) => {{
        use TermKind::*;
        match $kind {
            Number { .. }
            | Param(_)
            | Hole(_)
            | Sensor(_)
            | SensorVar(_)
            | ActionVar(_)
            | Action(_)
            | NonTerminal(_) => vec![],
            Peek(s, _) | Tail(s) | Fold(s) | Neg(s) | Not(s) => vec![$($borrow)+ **s],
            Binary(_, a, b) | Cmp(_, a, b) | And(a, b) | Or(a, b) => vec![$($borrow)+ **a, $($borrow)+ **b],
            If(c, a, b) => vec![$($borrow)+ **c, $($borrow)+ **a, $($borrow)+ **b],
        }
    }};
}

/// Deepest nesting the parser accepts; keeps every recursive pass far from the stack's end and
/// JSON forms within serde_json's nesting limit.
pub(crate) const MAX_DEPTH: u32 = 48;

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Term {
    pub kind: TermKind,
    pub pos: Pos,
    pub depth: u32,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum TermKind {
    Number { value: f64, int: Option<u64> },
    Param(usize),
    Hole(String),
    Sensor(SensorRef),
    SensorVar(String),
    ActionVar(String),
    Action(usize),
    NonTerminal(String),
    Peek(Box<Term>, i64),
    Tail(Box<Term>),
    Fold(Box<Term>),
    Binary(BinOp, Box<Term>, Box<Term>),
    Neg(Box<Term>),
    Cmp(CmpOp, Box<Term>, Box<Term>),
    And(Box<Term>, Box<Term>),
    Or(Box<Term>, Box<Term>),
    Not(Box<Term>),
    If(Box<Term>, Box<Term>, Box<Term>),
}

impl Term {
    /// A node over `children`, one deeper than the deepest of them.
    pub fn new(kind: TermKind, pos: Pos) -> Self {
        let depth = 1 + children_of!(&kind, &).iter().map(|c| c.depth).max().unwrap_or(0);
        Self { kind, pos, depth }
    }

    /// The children, left to right.
    pub fn children(&self) -> Vec<&Term> {
        children_of!(&self.kind, &)
    }

    /// Whether every result of the term (its leaves reached through `if` branches) is written
    /// as an action: a whole number or an `@` variable.
    pub fn results_are_actions(&self) -> bool {
        match &self.kind {
            TermKind::Number { int, .. } => int.is_some(),
            TermKind::ActionVar(_) | TermKind::Action(_) => true,
            TermKind::If(_, then, otherwise) => then.results_are_actions() && otherwise.results_are_actions(),
            _ => false,
        }
    }
}

impl Term {
    /// Mutable access to the children, left to right.
    pub fn children_mut(&mut self) -> Vec<&mut Term> {
        children_of!(&mut self.kind, &mut)
    }

    /// Calls `f` on every node, parents before children, left to right.
    pub fn walk_mut(&mut self, f: &mut impl FnMut(&mut Term)) {
        f(self);
        for child in self.children_mut() {
            child.walk_mut(f);
        }
    }

    /// Recomputes `depth` bottom-up, after children were replaced.
    pub fn refresh_depth(&mut self) {
        for child in self.children_mut() {
            child.refresh_depth();
        }
        self.depth = 1 + self.children().iter().map(|c| c.depth).max().unwrap_or(0);
    }
}
