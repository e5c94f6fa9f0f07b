//! Property files: what a policy may assume of its readings, and what is to be proved of its
//! outputs.
//!
//! ```text
//! # Bounds (the paper's section 5.5)
//! assume forall i: 0 <= h_RPM[i] <= 1 and -1 <= h_TrackPos[i] <= 1
//! prove -54.53 < accel < 53.03
//!
//! # Smoothness: small changes of RPM over six readings, small changes of acceleration
//! assume sum i in 0..5: |h_RPM[i+1] - h_RPM[i]| < 0.006
//! prove |accel' - accel| < 0.49
//! ```
//!
//! A property speaks of two consecutive steps. `h_S[i]` is the `i`-th reading of sensor `S`,
//! oldest first, across both: with window `W`, the current history is `h_S[0]` … `h_S[W-1]`
//! (`peek(h_S, -1)` reads `h_S[W-1]`) and `h_S[W]` is the reading the next step adds. An output
//! name (`accel`, or `out` for a program's unnamed output) is its value now, and `accel'` its
//! value at the next step. `forall i:` ranges over every reading, `0 ..= W`; `forall i in a..b:`
//! and `sum i in a..b:` over `a` to `b - 1`. Formulas combine with `and`, `or`, `not` and `=>`;
//! comparisons chain (`a < b <= c`); terms have `+ - * /`, unary minus and `|…|`. `#` starts a
//! comment. Each statement starts with `assume` or `prove` and may run over several lines.

use pirl_lang::cursor::Cursor;
use pirl_lang::lex::{Language, Tok};
use pirl_lang::{BinOp, ParseError, Pos};

/// A parsed property file.
#[derive(Clone, Debug, PartialEq)]
pub struct Property {
    /// What may be assumed, all at once.
    pub assumptions: Vec<Statement>,
    /// What is to be proved, each on its own.
    pub goals: Vec<Statement>,
}

/// One `assume` or `prove` line.
#[derive(Clone, Debug, PartialEq)]
pub struct Statement {
    /// Where it starts.
    pub pos: Pos,
    /// Its text, after the keyword, as written (whitespace collapsed).
    pub text: String,
    /// The formula.
    pub formula: Formula,
}

/// A relation between two terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `=`
    Eq,
    /// `!=`
    Ne,
}

/// A statement about readings and outputs.
#[derive(Clone, Debug, PartialEq)]
pub enum Formula {
    /// `t0 r0 t1 r1 t2 …`: every adjacent pair related.
    Chain {
        /// The terms.
        terms: Vec<Term>,
        /// The relations between neighbours, one fewer than the terms.
        relations: Vec<Relation>,
    },
    /// Both.
    And(Box<Formula>, Box<Formula>),
    /// Either.
    Or(Box<Formula>, Box<Formula>),
    /// The first implies the second.
    Implies(Box<Formula>, Box<Formula>),
    /// Not.
    Not(Box<Formula>),
    /// The body for every value of `var` in the range (every reading index if none is given).
    Forall {
        /// The bound variable.
        var: String,
        /// `from..to`, `to` excluded.
        range: Option<(i64, i64)>,
        /// The body.
        body: Box<Formula>,
    },
}

/// A number-valued expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Term {
    /// A constant.
    Number(f64),
    /// `h_S[index]`.
    Reading {
        /// The sensor's name (without `h_`), or its channel for `h3[…]`.
        sensor: pirl_lang::SensorRef,
        /// Which reading.
        index: Index,
        /// Where it is written.
        pos: Pos,
    },
    /// An output now, or at the next step (`accel'`).
    Output {
        /// Its name.
        name: String,
        /// Whether primed.
        next: bool,
        /// Where it is written.
        pos: Pos,
    },
    /// `a op b`.
    Binary(BinOp, Box<Term>, Box<Term>),
    /// `-a`.
    Neg(Box<Term>),
    /// `|a|`.
    Abs(Box<Term>),
    /// `sum var in from..to: body`.
    Sum {
        /// The bound variable.
        var: String,
        /// First value.
        from: i64,
        /// One past the last value.
        to: i64,
        /// The summand.
        body: Box<Term>,
    },
}

/// A reading's index: a whole number, or a bound variable plus an offset.
#[derive(Clone, Debug, PartialEq)]
pub enum Index {
    /// A fixed index.
    Fixed(i64),
    /// `var + offset`.
    Var {
        /// The variable.
        name: String,
        /// The offset.
        offset: i64,
        /// Where it is written.
        pos: Pos,
    },
}

impl Property {
    /// Parses a property file.
    pub fn parse(text: &str) -> Result<Self, ParseError> {
        let too_deep = format!(
            "the formula nests more than {MAX_NESTING} deep (each `+`, `and` or bracket is a level; write long sums as `sum i in a..b: …`)"
        );
        let mut parser = Parser {
            cursor: Cursor::new(text, Language::Property, MAX_NESTING, too_deep)?,
            expansion: 1,
        };
        let mut property = Property {
            assumptions: Vec::new(),
            goals: Vec::new(),
        };
        while !parser.cursor.at_end() {
            let pos = parser.cursor.pos();
            let goal = if parser.cursor.eat_word("prove") {
                true
            } else if parser.cursor.eat_word("assume") {
                false
            } else {
                return Err(parser.cursor.unexpected("`assume` or `prove`"));
            };
            let start = parser.cursor.mark();
            let formula = parser.formula()?;
            let cursor = &parser.cursor;
            if !(cursor.at_end() || cursor.is_word("assume") || cursor.is_word("prove")) {
                return Err(cursor.unexpected("the end of the statement"));
            }
            let statement = Statement {
                pos,
                text: cursor
                    .text_since(start)
                    .split_whitespace()
                    .collect::<Vec<_>>()
                    .join(" "),
                formula,
            };
            if goal {
                property.goals.push(statement);
            } else {
                property.assumptions.push(statement);
            }
        }
        Ok(property)
    }
}

impl Formula {
    /// Calls `f` on every term of the formula, outer terms before the terms inside them.
    pub fn visit_terms(&self, f: &mut impl FnMut(&Term)) {
        match self {
            Formula::Chain { terms, .. } => terms.iter().for_each(|t| t.visit(f)),
            Formula::And(p, q) | Formula::Or(p, q) | Formula::Implies(p, q) => {
                p.visit_terms(f);
                q.visit_terms(f);
            }
            Formula::Not(p) | Formula::Forall { body: p, .. } => p.visit_terms(f),
        }
    }
}

impl Term {
    /// Calls `f` on this term, then on the terms inside it.
    pub fn visit(&self, f: &mut impl FnMut(&Term)) {
        f(self);
        match self {
            Term::Binary(_, a, b) => {
                a.visit(f);
                b.visit(f);
            }
            Term::Neg(a) | Term::Abs(a) | Term::Sum { body: a, .. } => a.visit(f),
            Term::Number(_) | Term::Reading { .. } | Term::Output { .. } => {}
        }
    }
}

/// Deepest nesting a property may have: the passes that walk a formula recurse, so a bound on
/// depth keeps any input from exhausting the stack. A chain of `+` or `and` nests a level per
/// operator; long sums are written `sum i in a..b: …`.
pub const MAX_NESTING: u32 = 256;

/// Most instances a statement's `forall`s and `sum`s may expand to along any nesting (their
/// ranges' lengths multiplied): each is a term the solver holds.
pub const MAX_EXPANSION: u128 = 100_000;

struct Parser<'a> {
    /// Its depth is the levels of the tree above what is being parsed (an upper bound).
    cursor: Cursor<'a>,
    /// Instances the enclosing `forall`s and `sum`s expand what is being parsed to.
    expansion: u128,
}

impl Parser<'_> {
    /// Parses `inner` one level deeper, refused past [`MAX_NESTING`].
    fn nested<T>(&mut self, inner: impl FnOnce(&mut Self) -> Result<T, ParseError>) -> Result<T, ParseError> {
        let depth = self.cursor.depth();
        self.cursor.descend()?;
        let parsed = inner(self)?;
        self.cursor.ascend_to(depth);
        Ok(parsed)
    }

    /// Parses `body` under a range of `from..to`, refused where the instances it expands to
    /// would pass [`MAX_EXPANSION`]; `pos` is the range's.
    fn ranged<T>(
        &mut self,
        (from, to): (i64, i64),
        pos: Pos,
        body: impl FnOnce(&mut Self) -> Result<T, ParseError>,
    ) -> Result<T, ParseError> {
        let length = (i128::from(to) - i128::from(from)).max(0) as u128;
        let outer = self.expansion;
        self.expansion = outer.saturating_mul(length.max(1));
        if self.expansion > MAX_EXPANSION {
            return Err(ParseError::new(
                pos,
                format!("`{from}..{to}` expands the statement to more than {MAX_EXPANSION} instances"),
            ));
        }
        let parsed = self.nested(body)?;
        self.expansion = outer;
        Ok(parsed)
    }

    /// A bound variable's name: a name that is no keyword, unprimed.
    fn name(&mut self, what: &str) -> Result<String, ParseError> {
        match self.cursor.peek() {
            Tok::Ident(w) if !is_keyword(w) => {
                let w = w.clone();
                self.cursor.bump();
                Ok(w)
            }
            _ => Err(self.cursor.unexpected(what)),
        }
    }

    fn integer(&mut self) -> Result<i64, ParseError> {
        let negative = self.cursor.eat(&Tok::Minus);
        let whole = match self.cursor.peek() {
            Tok::Number { int: Some(v), .. } => i64::try_from(*v).ok(),
            _ => None,
        };
        match whole {
            Some(v) => {
                self.cursor.bump();
                Ok(if negative { -v } else { v })
            }
            None => Err(self.cursor.unexpected("a whole number")),
        }
    }

    fn range(&mut self) -> Result<(i64, i64), ParseError> {
        let from = self.integer()?;
        self.cursor.expect(&Tok::DotDot, "`..`")?;
        Ok((from, self.integer()?))
    }

    fn formula(&mut self) -> Result<Formula, ParseError> {
        let lhs = self.disjunction()?;
        if self.cursor.eat(&Tok::Implies) {
            let rhs = self.nested(Self::formula)?;
            Ok(Formula::Implies(Box::new(lhs), Box::new(rhs)))
        } else {
            Ok(lhs)
        }
    }

    fn disjunction(&mut self) -> Result<Formula, ParseError> {
        let depth = self.cursor.depth();
        let mut lhs = self.conjunction()?;
        while self.cursor.eat_word("or") {
            self.cursor.descend()?;
            lhs = Formula::Or(Box::new(lhs), Box::new(self.conjunction()?));
        }
        self.cursor.ascend_to(depth);
        Ok(lhs)
    }

    fn conjunction(&mut self) -> Result<Formula, ParseError> {
        let depth = self.cursor.depth();
        let mut lhs = self.negation()?;
        while self.cursor.eat_word("and") {
            self.cursor.descend()?;
            lhs = Formula::And(Box::new(lhs), Box::new(self.negation()?));
        }
        self.cursor.ascend_to(depth);
        Ok(lhs)
    }

    fn negation(&mut self) -> Result<Formula, ParseError> {
        if self.cursor.eat_word("not") {
            let inner = self.nested(Self::negation)?;
            return Ok(Formula::Not(Box::new(inner)));
        }
        if self.cursor.eat_word("forall") {
            let var = self.name("a variable after `forall`")?;
            let range = if self.cursor.eat_word("in") {
                let pos = self.cursor.pos();
                Some((self.range()?, pos))
            } else {
                None
            };
            self.cursor.expect(&Tok::Colon, "`:`")?;
            // Without a range, `forall` runs over the readings, which the window bounds.
            let body = match range {
                Some((range, pos)) => self.ranged(range, pos, Self::formula)?,
                None => self.nested(Self::formula)?,
            };
            return Ok(Formula::Forall {
                var,
                range: range.map(|(range, _)| range),
                body: Box::new(body),
            });
        }
        // `(` opens either a formula or a term; a term is tried first, as chains are commoner.
        let start = self.cursor.mark();
        match self.chain() {
            Ok(chain) => Ok(chain),
            Err(error) => {
                self.cursor.reset(start);
                if !self.cursor.eat(&Tok::LParen) {
                    return Err(error);
                }
                let inner = self.nested(Self::formula)?;
                self.cursor.expect(&Tok::RParen, "`)`")?;
                Ok(inner)
            }
        }
    }

    fn chain(&mut self) -> Result<Formula, ParseError> {
        let mut terms = vec![self.term()?];
        let mut relations = Vec::new();
        while let Some(relation) = self.relation() {
            relations.push(relation);
            terms.push(self.term()?);
        }
        if relations.is_empty() {
            return Err(self
                .cursor
                .unexpected("a comparison (`<`, `<=`, `>`, `>=`, `=`, `!=`)"));
        }
        Ok(Formula::Chain { terms, relations })
    }

    fn relation(&mut self) -> Option<Relation> {
        let relation = match self.cursor.peek() {
            Tok::Lt => Relation::Lt,
            Tok::Le => Relation::Le,
            Tok::Gt => Relation::Gt,
            Tok::Ge => Relation::Ge,
            Tok::Assign | Tok::EqEq => Relation::Eq,
            Tok::NotEq => Relation::Ne,
            _ => return None,
        };
        self.cursor.bump();
        Some(relation)
    }

    fn term(&mut self) -> Result<Term, ParseError> {
        let depth = self.cursor.depth();
        let mut lhs = self.product()?;
        loop {
            let op = if self.cursor.eat(&Tok::Plus) {
                BinOp::Add
            } else if self.cursor.eat(&Tok::Minus) {
                BinOp::Sub
            } else {
                self.cursor.ascend_to(depth);
                return Ok(lhs);
            };
            self.cursor.descend()?;
            lhs = Term::Binary(op, Box::new(lhs), Box::new(self.product()?));
        }
    }

    fn product(&mut self) -> Result<Term, ParseError> {
        let depth = self.cursor.depth();
        let mut lhs = self.unary()?;
        loop {
            let op = if self.cursor.eat(&Tok::Star) {
                BinOp::Mul
            } else if self.cursor.eat(&Tok::Slash) {
                BinOp::Div
            } else {
                self.cursor.ascend_to(depth);
                return Ok(lhs);
            };
            self.cursor.descend()?;
            lhs = Term::Binary(op, Box::new(lhs), Box::new(self.unary()?));
        }
    }

    fn unary(&mut self) -> Result<Term, ParseError> {
        if self.cursor.eat(&Tok::Minus) {
            let inner = self.nested(Self::unary)?;
            return Ok(Term::Neg(Box::new(inner)));
        }
        self.atom()
    }

    fn atom(&mut self) -> Result<Term, ParseError> {
        let pos = self.cursor.pos();
        match self.cursor.peek().clone() {
            Tok::Number { value, .. } => {
                self.cursor.bump();
                Ok(Term::Number(value))
            }
            Tok::Bar => {
                self.cursor.bump();
                let inner = self.nested(Self::term)?;
                self.cursor.expect(&Tok::Bar, "`|`")?;
                Ok(Term::Abs(Box::new(inner)))
            }
            Tok::LParen => {
                self.cursor.bump();
                let inner = self.nested(Self::term)?;
                self.cursor.expect(&Tok::RParen, "`)`")?;
                Ok(inner)
            }
            Tok::Ident(w) if w == "sum" => {
                self.cursor.bump();
                let var = self.name("a variable after `sum`")?;
                if !self.cursor.eat_word("in") {
                    return Err(self.cursor.unexpected("`in` and a range `a..b`"));
                }
                let pos = self.cursor.pos();
                let (from, to) = self.range()?;
                self.cursor.expect(&Tok::Colon, "`:`")?;
                let body = self.ranged((from, to), pos, Self::term)?;
                Ok(Term::Sum {
                    var,
                    from,
                    to,
                    body: Box::new(body),
                })
            }
            Tok::Ident(w) if !is_keyword(&w) => {
                self.cursor.bump();
                if self.cursor.eat(&Tok::LBracket) {
                    let sensor = sensor_of(&w).ok_or_else(|| {
                        ParseError::new(
                            pos,
                            format!("`{w}[…]`: readings are written `h_Name[i]` or `h3[i]`"),
                        )
                    })?;
                    let index = self.index()?;
                    self.cursor.expect(&Tok::RBracket, "`]`")?;
                    return Ok(Term::Reading { sensor, index, pos });
                }
                Ok(Term::Output {
                    name: w,
                    next: false,
                    pos,
                })
            }
            Tok::Primed(name) => {
                self.cursor.bump();
                Ok(Term::Output {
                    name,
                    next: true,
                    pos,
                })
            }
            _ => Err(self.cursor.unexpected("a term")),
        }
    }

    fn index(&mut self) -> Result<Index, ParseError> {
        match self.cursor.peek().clone() {
            Tok::Ident(name) if !is_keyword(&name) => {
                let pos = self.cursor.pos();
                self.cursor.bump();
                let offset = if self.cursor.eat(&Tok::Plus) {
                    self.integer()?
                } else if self.cursor.eat(&Tok::Minus) {
                    -self.integer()?
                } else {
                    0
                };
                Ok(Index::Var { name, offset, pos })
            }
            _ => Ok(Index::Fixed(self.integer()?)),
        }
    }
}

fn is_keyword(word: &str) -> bool {
    matches!(
        word,
        "assume" | "prove" | "forall" | "sum" | "in" | "and" | "or" | "not"
    )
}

/// `h_Name` or `h3` as the sensor it names.
fn sensor_of(word: &str) -> Option<pirl_lang::SensorRef> {
    if let Some(name) = word.strip_prefix("h_") {
        return (!name.is_empty()).then(|| pirl_lang::SensorRef::Name(name.to_string()));
    }
    let digits = word.strip_prefix('h')?;
    digits.parse().ok().map(pirl_lang::SensorRef::Index)
}
