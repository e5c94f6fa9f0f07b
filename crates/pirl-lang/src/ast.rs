//! The typed syntax tree of programs.
//!
//! Three sorts of expression keep each other honest: numbers ([`Expr`]), conditions ([`Cond`])
//! and sequences ([`Seq`], a sensor's history and what `tl` and element-wise arithmetic make of
//! it). A sequence is never a number: `h_RPM` must be read through `peek`/`hd` or `fold`.
//! Both notations of the paper build the same tree: `hd(tl(h))` is `peek(h, -2)`.

use serde::{Deserialize, Serialize};
use std::fmt;

/// A whole policy: an optional header and one output expression per action dimension.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Program {
    /// What the `#!` line says, if there was one.
    #[serde(default, skip_serializing_if = "Header::is_empty")]
    pub header: Header,
    /// The outputs, in the order written.
    pub outputs: Vec<Output>,
}

/// The optional first line `#! env=CartPole-v0 window=5`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Header {
    /// The environment the program was written for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub env: Option<String>,
    /// The history length (and so the fold window).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window: Option<usize>,
}

impl Header {
    /// Whether the header says nothing (and so is not printed).
    pub fn is_empty(&self) -> bool {
        self.env.is_none() && self.window.is_none()
    }
}

/// One output of a program: `steer = …`, or the single unnamed expression of a discrete policy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Output {
    /// The action dimension this output drives (`steer`, `accel`), if named.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Its expression.
    pub body: Expr,
}

/// A numeric expression.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Expr {
    /// A real constant (always finite).
    Const(f64),
    /// Parameter θ_i of a template, written `?i`.
    Param(usize),
    /// A discrete action, written as a bare integer where a discrete policy's result stands.
    Action(usize),
    /// Element `index` of a sequence: negative from the most recent (`-1`), non-negative from the
    /// oldest (`0`). `hd(s)` is `peek(s, -1)`.
    Peek {
        /// The sequence read.
        seq: Seq,
        /// Which element.
        index: i64,
    },
    /// `fold(+, s)`: the sum of a sequence's elements.
    Fold(Seq),
    /// Arithmetic on two numbers.
    Binary {
        /// The operator.
        op: BinOp,
        /// Left operand.
        lhs: Box<Expr>,
        /// Right operand.
        rhs: Box<Expr>,
    },
    /// Negation, `-e`.
    Neg(Box<Expr>),
    /// `if cond then e1 else e2`.
    If {
        /// The condition.
        cond: Box<Cond>,
        /// Value when the condition holds.
        then: Box<Expr>,
        /// Value otherwise.
        otherwise: Box<Expr>,
    },
}

/// A condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Cond {
    /// A comparison of two numbers (false if either is NaN).
    Cmp {
        /// The comparison.
        op: CmpOp,
        /// Left operand.
        lhs: Expr,
        /// Right operand.
        rhs: Expr,
    },
    /// Both hold.
    And(Box<Cond>, Box<Cond>),
    /// Either holds.
    Or(Box<Cond>, Box<Cond>),
    /// The condition does not hold.
    Not(Box<Cond>),
}

/// A sequence of readings, oldest first and most recent last.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Seq {
    /// A sensor's history over the window.
    Sensor(SensorRef),
    /// `tl(s)`: `s` without its most recent element.
    Tail(Box<Seq>),
    /// Element-wise arithmetic between a number and a sequence: `(c - h)` or `(h - c)`.
    Map {
        /// The operator.
        op: BinOp,
        /// The number.
        scalar: Box<Expr>,
        /// The sequence.
        seq: Box<Seq>,
        /// Whether the number is the left operand, as in `(c - h)`.
        scalar_left: bool,
    },
}

/// A sensor named in a program: `h4` by index or `h_TrackPos` by name.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum SensorRef {
    /// `h<i>`: the i-th channel of the observation.
    Index(usize),
    /// `h_<Name>`: the channel called Name (compared without regard to case).
    Name(String),
}

impl SensorRef {
    /// Reads `h4` or `h_TrackPos`; `None` if `text` is neither.
    pub fn from_text(text: &str) -> Option<Self> {
        let rest = text.strip_prefix('h')?;
        if let Some(name) = rest.strip_prefix('_') {
            let mut chars = name.chars();
            let first_is_letter = chars.next().is_some_and(|c| c.is_ascii_alphabetic());
            (first_is_letter && chars.all(|c| c.is_ascii_alphanumeric() || c == '_'))
                .then(|| Self::Name(name.to_string()))
        } else if !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()) {
            rest.parse().ok().map(Self::Index)
        } else {
            None
        }
    }
}

impl fmt::Display for SensorRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Index(i) => write!(f, "h{i}"),
            Self::Name(name) => write!(f, "h_{name}"),
        }
    }
}

impl From<SensorRef> for String {
    fn from(sensor: SensorRef) -> Self {
        sensor.to_string()
    }
}

impl TryFrom<String> for SensorRef {
    type Error = String;
    fn try_from(text: String) -> Result<Self, String> {
        Self::from_text(&text).ok_or_else(|| format!("`{text}` is not a sensor (h4 or h_Name)"))
    }
}

/// Arithmetic operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/` (IEEE: division by zero gives an infinity or NaN)
    Div,
}

impl BinOp {
    /// The operator's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Add => "+",
            Self::Sub => "-",
            Self::Mul => "*",
            Self::Div => "/",
        }
    }

    /// Applies the operator.
    #[inline(always)]
    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Self::Add => a + b,
            Self::Sub => a - b,
            Self::Mul => a * b,
            Self::Div => a / b,
        }
    }
}

/// Comparison operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CmpOp {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl CmpOp {
    /// The operator's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Lt => "<",
            Self::Le => "<=",
            Self::Gt => ">",
            Self::Ge => ">=",
        }
    }

    /// Applies the comparison; false if either side is NaN.
    #[inline(always)]
    pub fn apply(self, a: f64, b: f64) -> bool {
        match self {
            Self::Lt => a < b,
            Self::Le => a <= b,
            Self::Gt => a > b,
            Self::Ge => a >= b,
        }
    }
}

impl Program {
    /// A program of one unnamed output and no header.
    pub fn single(body: Expr) -> Self {
        Self {
            header: Header::default(),
            outputs: vec![Output { name: None, body }],
        }
    }

    /// Whether the program is a discrete policy: one output whose results are all actions.
    pub fn is_discrete(&self) -> bool {
        matches!(self.outputs.as_slice(), [output] if output.body.is_action_tree())
    }
}

impl Expr {
    /// Whether every value this expression can take is an [`Expr::Action`] leaf, reached through
    /// `if` branches only.
    pub fn is_action_tree(&self) -> bool {
        match self {
            Self::Action(_) => true,
            Self::If { then, otherwise, .. } => then.is_action_tree() && otherwise.is_action_tree(),
            _ => false,
        }
    }

    /// The number of nodes of the tree (numbers, conditions and sequences alike).
    pub fn size(&self) -> usize {
        match self {
            Self::Const(_) | Self::Param(_) | Self::Action(_) => 1,
            Self::Peek { seq, .. } | Self::Fold(seq) => 1 + seq.size(),
            Self::Binary { lhs, rhs, .. } => 1 + lhs.size() + rhs.size(),
            Self::Neg(e) => 1 + e.size(),
            Self::If {
                cond,
                then,
                otherwise,
            } => 1 + cond.size() + then.size() + otherwise.size(),
        }
    }

    /// How deeply `if`s nest: 0 for a program without conditionals.
    pub fn if_depth(&self) -> usize {
        match self {
            Self::Const(_) | Self::Param(_) | Self::Action(_) => 0,
            Self::Peek { seq, .. } | Self::Fold(seq) => seq.if_depth(),
            Self::Binary { lhs, rhs, .. } => lhs.if_depth().max(rhs.if_depth()),
            Self::Neg(e) => e.if_depth(),
            Self::If {
                cond,
                then,
                otherwise,
            } => 1 + cond.if_depth().max(then.if_depth()).max(otherwise.if_depth()),
        }
    }

    /// The expression with every `if c then e else e` replaced by `e`: the same function, with
    /// no condition that decides nothing.
    pub fn without_idle_ifs(&self) -> Expr {
        let inner = |e: &Expr| Box::new(e.without_idle_ifs());
        match self {
            Self::If {
                cond,
                then,
                otherwise,
            } => {
                let (then, otherwise) = (then.without_idle_ifs(), otherwise.without_idle_ifs());
                if then == otherwise {
                    then
                } else {
                    Self::If {
                        cond: cond.clone(),
                        then: Box::new(then),
                        otherwise: Box::new(otherwise),
                    }
                }
            }
            Self::Binary { op, lhs, rhs } => Self::Binary {
                op: *op,
                lhs: inner(lhs),
                rhs: inner(rhs),
            },
            Self::Neg(e) => Self::Neg(inner(e)),
            _ => self.clone(),
        }
    }

    /// How many `if`s the tree holds, nested or not.
    pub fn if_count(&self) -> usize {
        let mut count = 0;
        self.visit(&mut |node| count += usize::from(matches!(node, Node::Expr(Self::If { .. }))));
        count
    }

    /// The number of parameters: one more than the largest `?i`, or 0.
    pub fn param_count(&self) -> usize {
        let mut count = 0;
        self.visit(&mut |node| {
            if let Node::Expr(Self::Param(i)) = node {
                count = count.max(i + 1);
            }
        });
        count
    }

    /// Calls `f` on every node, parents before children, left to right.
    pub fn visit<'a>(&'a self, f: &mut impl FnMut(Node<'a>)) {
        f(Node::Expr(self));
        match self {
            Self::Const(_) | Self::Param(_) | Self::Action(_) => {}
            Self::Peek { seq, .. } | Self::Fold(seq) => seq.visit(f),
            Self::Binary { lhs, rhs, .. } => {
                lhs.visit(f);
                rhs.visit(f);
            }
            Self::Neg(e) => e.visit(f),
            Self::If {
                cond,
                then,
                otherwise,
            } => {
                cond.visit(f);
                then.visit(f);
                otherwise.visit(f);
            }
        }
    }

    /// `peek(seq, index)` in normal form: `peek(tl^k(s), -j)` is `peek(s, -(j+k))`, the one tree
    /// both notations parse to.
    pub fn peek(seq: Seq, index: i64) -> Self {
        let (mut seq, mut index) = (seq, index);
        while index < 0 {
            match seq {
                Seq::Tail(inner) => {
                    seq = *inner;
                    index -= 1;
                }
                other => {
                    seq = other;
                    break;
                }
            }
        }
        Self::Peek { seq, index }
    }

    /// `a op b`, boxed.
    pub fn binary(op: BinOp, lhs: Expr, rhs: Expr) -> Self {
        Self::Binary {
            op,
            lhs: Box::new(lhs),
            rhs: Box::new(rhs),
        }
    }
}

impl Cond {
    /// The number of nodes.
    pub fn size(&self) -> usize {
        match self {
            Self::Cmp { lhs, rhs, .. } => 1 + lhs.size() + rhs.size(),
            Self::And(a, b) | Self::Or(a, b) => 1 + a.size() + b.size(),
            Self::Not(c) => 1 + c.size(),
        }
    }

    fn if_depth(&self) -> usize {
        match self {
            Self::Cmp { lhs, rhs, .. } => lhs.if_depth().max(rhs.if_depth()),
            Self::And(a, b) | Self::Or(a, b) => a.if_depth().max(b.if_depth()),
            Self::Not(c) => c.if_depth(),
        }
    }

    /// Calls `f` on every node, parents before children, left to right.
    pub fn visit<'a>(&'a self, f: &mut impl FnMut(Node<'a>)) {
        f(Node::Cond(self));
        match self {
            Self::Cmp { lhs, rhs, .. } => {
                lhs.visit(f);
                rhs.visit(f);
            }
            Self::And(a, b) | Self::Or(a, b) => {
                a.visit(f);
                b.visit(f);
            }
            Self::Not(c) => c.visit(f),
        }
    }
}

impl Seq {
    /// The number of nodes.
    pub fn size(&self) -> usize {
        match self {
            Self::Sensor(_) => 1,
            Self::Tail(s) => 1 + s.size(),
            Self::Map { scalar, seq, .. } => 1 + scalar.size() + seq.size(),
        }
    }

    fn if_depth(&self) -> usize {
        match self {
            Self::Sensor(_) => 0,
            Self::Tail(s) => s.if_depth(),
            Self::Map { scalar, seq, .. } => scalar.if_depth().max(seq.if_depth()),
        }
    }

    /// How many elements the sequence has over histories of `window` steps (`tl` drops one).
    pub fn len(&self, window: usize) -> usize {
        match self {
            Self::Sensor(_) => window,
            Self::Tail(s) => s.len(window).saturating_sub(1),
            Self::Map { seq, .. } => seq.len(window),
        }
    }

    /// Calls `f` on every node, parents before children, left to right.
    pub fn visit<'a>(&'a self, f: &mut impl FnMut(Node<'a>)) {
        f(Node::Seq(self));
        match self {
            Self::Sensor(_) => {}
            Self::Tail(s) => s.visit(f),
            Self::Map { scalar, seq, .. } => {
                scalar.visit(f);
                seq.visit(f);
            }
        }
    }
}

/// A node of any sort, as [`Expr::visit`] hands them out.
#[derive(Clone, Copy, Debug)]
pub enum Node<'a> {
    /// A number.
    Expr(&'a Expr),
    /// A condition.
    Cond(&'a Cond),
    /// A sequence.
    Seq(&'a Seq),
}
