//! The untyped tree the parser builds, before sorts are checked.
//!
//! Programs and sketches share one surface syntax; sketches add holes (`?name`), sensor and
//! action variables (`$h`, `@a`) and nonterminals. The typer turns a [`Term`] into the typed
//! AST once every sort is known.

use crate::ast::{BinOp, CmpOp, SensorRef};
use crate::error::Pos;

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
        let depth = 1 + kind.children().iter().map(|c| c.depth).max().unwrap_or(0);
        Self { kind, pos, depth }
    }

    /// The children, left to right.
    pub fn children(&self) -> Vec<&Term> {
        self.kind.children()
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

impl TermKind {
    fn children(&self) -> Vec<&Term> {
        use TermKind::*;
        match self {
            Number { .. }
            | Param(_)
            | Hole(_)
            | Sensor(_)
            | SensorVar(_)
            | ActionVar(_)
            | Action(_)
            | NonTerminal(_) => vec![],
            Peek(s, _) | Tail(s) | Fold(s) | Neg(s) | Not(s) => vec![s],
            Binary(_, a, b) | Cmp(_, a, b) | And(a, b) | Or(a, b) => vec![a, b],
            If(c, a, b) => vec![c, a, b],
        }
    }
}

impl Term {
    /// Mutable access to the children, left to right.
    pub fn children_mut(&mut self) -> Vec<&mut Term> {
        use TermKind::*;
        match &mut self.kind {
            Number { .. }
            | Param(_)
            | Hole(_)
            | Sensor(_)
            | SensorVar(_)
            | ActionVar(_)
            | Action(_)
            | NonTerminal(_) => vec![],
            Peek(s, _) | Tail(s) | Fold(s) | Neg(s) | Not(s) => vec![s],
            Binary(_, a, b) | Cmp(_, a, b) | And(a, b) | Or(a, b) => vec![a, b],
            If(c, a, b) => vec![c, a, b],
        }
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
