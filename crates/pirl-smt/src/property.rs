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
        let tokens = lex(text)?;
        let mut parser = Parser {
            tokens,
            at: 0,
            text,
            depth: 0,
            expansion: 1,
        };
        let mut property = Property {
            assumptions: Vec::new(),
            goals: Vec::new(),
        };
        while let Some(token) = parser.peek().cloned() {
            let goal = match &token.kind {
                Tok::Word(w) if w == "assume" => false,
                Tok::Word(w) if w == "prove" => true,
                _ => return Err(parser.error_here("expected `assume` or `prove`")),
            };
            parser.at += 1;
            let start = parser.peek().map_or(text.len(), |t| t.start);
            let formula = parser.formula()?;
            let end = parser.tokens[parser.at - 1].end;
            if let Some(next) = parser.peek() {
                if !matches!(&next.kind, Tok::Word(w) if w == "assume" || w == "prove") {
                    return Err(parser.error_here("expected the end of the statement"));
                }
            }
            let statement = Statement {
                pos: token.pos,
                text: text[start..end].split_whitespace().collect::<Vec<_>>().join(" "),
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

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Number(f64),
    Int(i64),
    Word(String),
    Sym(&'static str),
}

#[derive(Clone, Debug)]
struct Token {
    kind: Tok,
    pos: Pos,
    start: usize,
    end: usize,
}

const SYMBOLS: [&str; 18] = [
    "<=", ">=", "!=", "==", "=>", "..", "<", ">", "=", "+", "-", "*", "/", "|", "(", ")", "[", "]",
];

fn lex(text: &str) -> Result<Vec<Token>, ParseError> {
    let mut tokens = Vec::new();
    let (mut line, mut col) = (1u32, 1u32);
    let mut chars = text.char_indices().peekable();
    while let Some(&(start, c)) = chars.peek() {
        let pos = Pos { line, col };
        let advance = |chars: &mut std::iter::Peekable<std::str::CharIndices>, col: &mut u32| {
            chars.next();
            *col += 1;
        };
        if c == '\n' {
            chars.next();
            line += 1;
            col = 1;
            continue;
        }
        if c.is_whitespace() {
            advance(&mut chars, &mut col);
            continue;
        }
        if c == '#' {
            while chars.peek().is_some_and(|&(_, c)| c != '\n') {
                advance(&mut chars, &mut col);
            }
            continue;
        }
        let rest = &text[start..];
        let kind;
        if c.is_ascii_digit() {
            let len = number_len(rest);
            let literal = &rest[..len];
            kind = if literal.bytes().all(|b| b.is_ascii_digit()) {
                literal.parse().map(Tok::Int).map_err(|_| ParseError {
                    pos,
                    message: format!("`{literal}` is too large"),
                })?
            } else {
                let value: f64 = literal.parse().map_err(|_| ParseError {
                    pos,
                    message: format!("`{literal}` is not a number"),
                })?;
                // Past the largest float no float is near; below the least, 0 is nearest.
                if !value.is_finite() {
                    return Err(ParseError {
                        pos,
                        message: format!("`{literal}` is too large for a 64-bit float"),
                    });
                }
                Tok::Number(value)
            };
            for _ in 0..literal.chars().count() {
                advance(&mut chars, &mut col);
            }
        } else if c.is_alphabetic() || c == '_' {
            let len = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            let mut word = rest[..len].to_string();
            for _ in 0..word.chars().count() {
                advance(&mut chars, &mut col);
            }
            if rest[len..].starts_with('\'') {
                word.push('\'');
                advance(&mut chars, &mut col);
            }
            kind = Tok::Word(word);
        } else if c == ':' {
            advance(&mut chars, &mut col);
            kind = Tok::Sym(":");
        } else if let Some(symbol) = SYMBOLS.iter().find(|s| rest.starts_with(**s)) {
            for _ in 0..symbol.len() {
                advance(&mut chars, &mut col);
            }
            kind = Tok::Sym(symbol);
        } else {
            return Err(ParseError {
                pos,
                message: format!("unexpected character `{c}`"),
            });
        }
        let end = chars.peek().map_or(text.len(), |&(i, _)| i);
        tokens.push(Token {
            kind,
            pos,
            start,
            end,
        });
    }
    Ok(tokens)
}

/// The length of the number at the start of `text`: digits, a fraction unless `..` follows,
/// an exponent.
fn number_len(text: &str) -> usize {
    let bytes = text.as_bytes();
    let digits = |from: usize| from + bytes[from..].iter().take_while(|b| b.is_ascii_digit()).count();
    let mut end = digits(0);
    if bytes.get(end) == Some(&b'.') && bytes.get(end + 1) != Some(&b'.') {
        end = digits(end + 1);
    }
    if matches!(bytes.get(end), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(bytes.get(end + 1), Some(b'+' | b'-')));
        if bytes.get(end + 1 + sign).is_some_and(u8::is_ascii_digit) {
            end = digits(end + 1 + sign);
        }
    }
    end
}

/// Deepest nesting a property may have: the passes that walk a formula recurse, so a bound on
/// depth keeps any input from exhausting the stack. A chain of `+` or `and` nests a level per
/// operator; long sums are written `sum i in a..b: …`.
pub const MAX_NESTING: u32 = 256;

/// Most instances a statement's `forall`s and `sum`s may expand to along any nesting (their
/// ranges' lengths multiplied): each is a term the solver holds.
pub const MAX_EXPANSION: u128 = 100_000;

struct Parser<'a> {
    tokens: Vec<Token>,
    at: usize,
    text: &'a str,
    /// Levels of the tree above what is being parsed (an upper bound).
    depth: u32,
    /// Instances the enclosing `forall`s and `sum`s expand what is being parsed to.
    expansion: u128,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.at)
    }

    /// One level deeper, refused past [`MAX_NESTING`].
    fn descend(&mut self) -> Result<(), ParseError> {
        if self.depth >= MAX_NESTING {
            let pos = self.peek().map_or_else(|| self.end_pos(), |t| t.pos);
            return Err(ParseError {
                pos,
                message: format!(
                    "the formula nests more than {MAX_NESTING} deep (each `+`, `and` or bracket is a level; write long sums as `sum i in a..b: …`)"
                ),
            });
        }
        self.depth += 1;
        Ok(())
    }

    /// Parses `inner` one level deeper.
    fn nested<T>(&mut self, inner: impl FnOnce(&mut Self) -> Result<T, ParseError>) -> Result<T, ParseError> {
        self.descend()?;
        let parsed = inner(self)?;
        self.depth -= 1;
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
            return Err(ParseError {
                pos,
                message: format!(
                    "`{from}..{to}` expands the statement to more than {MAX_EXPANSION} instances"
                ),
            });
        }
        let parsed = self.nested(body)?;
        self.expansion = outer;
        Ok(parsed)
    }

    fn error_here(&self, message: &str) -> ParseError {
        match self.peek() {
            Some(token) => ParseError {
                pos: token.pos,
                message: format!("{message}, found `{}`", &self.text[token.start..token.end]),
            },
            None => ParseError {
                pos: self.end_pos(),
                message: format!("{message}, found the end of the file"),
            },
        }
    }

    fn end_pos(&self) -> Pos {
        let line = self.text.lines().count().max(1);
        let col = self.text.lines().last().map_or(0, |l| l.chars().count()) + 1;
        Pos {
            line: line as u32,
            col: col as u32,
        }
    }

    fn eat_sym(&mut self, symbol: &str) -> bool {
        let found = matches!(self.peek(), Some(Token { kind: Tok::Sym(s), .. }) if *s == symbol);
        self.at += usize::from(found);
        found
    }

    fn eat_word(&mut self, word: &str) -> bool {
        let found = matches!(self.peek(), Some(Token { kind: Tok::Word(w), .. }) if w == word);
        self.at += usize::from(found);
        found
    }

    fn expect_sym(&mut self, symbol: &str) -> Result<(), ParseError> {
        if self.eat_sym(symbol) {
            Ok(())
        } else {
            Err(self.error_here(&format!("expected `{symbol}`")))
        }
    }

    fn name(&mut self, what: &str) -> Result<String, ParseError> {
        match self.peek() {
            Some(Token {
                kind: Tok::Word(w), ..
            }) if !is_keyword(w) && !w.ends_with('\'') => {
                let w = w.clone();
                self.at += 1;
                Ok(w)
            }
            _ => Err(self.error_here(&format!("expected {what}"))),
        }
    }

    fn integer(&mut self) -> Result<i64, ParseError> {
        let negative = self.eat_sym("-");
        match self.peek() {
            Some(Token {
                kind: Tok::Int(v), ..
            }) => {
                let v = *v;
                self.at += 1;
                Ok(if negative { -v } else { v })
            }
            _ => Err(self.error_here("expected a whole number")),
        }
    }

    fn range(&mut self) -> Result<(i64, i64), ParseError> {
        let from = self.integer()?;
        self.expect_sym("..")?;
        Ok((from, self.integer()?))
    }

    fn formula(&mut self) -> Result<Formula, ParseError> {
        let lhs = self.disjunction()?;
        if self.eat_sym("=>") {
            let rhs = self.nested(Self::formula)?;
            Ok(Formula::Implies(Box::new(lhs), Box::new(rhs)))
        } else {
            Ok(lhs)
        }
    }

    fn disjunction(&mut self) -> Result<Formula, ParseError> {
        let depth = self.depth;
        let mut lhs = self.conjunction()?;
        while self.eat_word("or") {
            self.descend()?;
            lhs = Formula::Or(Box::new(lhs), Box::new(self.conjunction()?));
        }
        self.depth = depth;
        Ok(lhs)
    }

    fn conjunction(&mut self) -> Result<Formula, ParseError> {
        let depth = self.depth;
        let mut lhs = self.negation()?;
        while self.eat_word("and") {
            self.descend()?;
            lhs = Formula::And(Box::new(lhs), Box::new(self.negation()?));
        }
        self.depth = depth;
        Ok(lhs)
    }

    fn negation(&mut self) -> Result<Formula, ParseError> {
        if self.eat_word("not") {
            let inner = self.nested(Self::negation)?;
            return Ok(Formula::Not(Box::new(inner)));
        }
        if self.eat_word("forall") {
            let var = self.name("a variable after `forall`")?;
            let range = if self.eat_word("in") {
                let pos = self.peek().map_or_else(|| self.end_pos(), |t| t.pos);
                Some((self.range()?, pos))
            } else {
                None
            };
            self.expect_sym(":")?;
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
        let (start, depth) = (self.at, self.depth);
        match self.chain() {
            Ok(chain) => Ok(chain),
            Err(error) => {
                (self.at, self.depth) = (start, depth);
                if !self.eat_sym("(") {
                    return Err(error);
                }
                let inner = self.nested(Self::formula)?;
                self.expect_sym(")")?;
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
            return Err(self.error_here("expected a comparison (`<`, `<=`, `>`, `>=`, `=`, `!=`)"));
        }
        Ok(Formula::Chain { terms, relations })
    }

    fn relation(&mut self) -> Option<Relation> {
        let relation = match self.peek()?.kind {
            Tok::Sym("<") => Relation::Lt,
            Tok::Sym("<=") => Relation::Le,
            Tok::Sym(">") => Relation::Gt,
            Tok::Sym(">=") => Relation::Ge,
            Tok::Sym("=" | "==") => Relation::Eq,
            Tok::Sym("!=") => Relation::Ne,
            _ => return None,
        };
        self.at += 1;
        Some(relation)
    }

    fn term(&mut self) -> Result<Term, ParseError> {
        let depth = self.depth;
        let mut lhs = self.product()?;
        loop {
            let op = if self.eat_sym("+") {
                BinOp::Add
            } else if self.eat_sym("-") {
                BinOp::Sub
            } else {
                self.depth = depth;
                return Ok(lhs);
            };
            self.descend()?;
            lhs = Term::Binary(op, Box::new(lhs), Box::new(self.product()?));
        }
    }

    fn product(&mut self) -> Result<Term, ParseError> {
        let depth = self.depth;
        let mut lhs = self.unary()?;
        loop {
            let op = if self.eat_sym("*") {
                BinOp::Mul
            } else if self.eat_sym("/") {
                BinOp::Div
            } else {
                self.depth = depth;
                return Ok(lhs);
            };
            self.descend()?;
            lhs = Term::Binary(op, Box::new(lhs), Box::new(self.unary()?));
        }
    }

    fn unary(&mut self) -> Result<Term, ParseError> {
        if self.eat_sym("-") {
            let inner = self.nested(Self::unary)?;
            return Ok(Term::Neg(Box::new(inner)));
        }
        self.atom()
    }

    fn atom(&mut self) -> Result<Term, ParseError> {
        let Some(token) = self.peek().cloned() else {
            return Err(self.error_here("expected a term"));
        };
        self.at += 1;
        match token.kind {
            Tok::Number(v) => Ok(Term::Number(v)),
            Tok::Int(v) => Ok(Term::Number(v as f64)),
            Tok::Sym("|") => {
                let inner = self.nested(Self::term)?;
                self.expect_sym("|")?;
                Ok(Term::Abs(Box::new(inner)))
            }
            Tok::Sym("(") => {
                let inner = self.nested(Self::term)?;
                self.expect_sym(")")?;
                Ok(inner)
            }
            Tok::Word(w) if w == "sum" => {
                let var = self.name("a variable after `sum`")?;
                if !self.eat_word("in") {
                    return Err(self.error_here("expected `in` and a range `a..b`"));
                }
                let pos = self.peek().map_or_else(|| self.end_pos(), |t| t.pos);
                let (from, to) = self.range()?;
                self.expect_sym(":")?;
                let body = self.ranged((from, to), pos, Self::term)?;
                Ok(Term::Sum {
                    var,
                    from,
                    to,
                    body: Box::new(body),
                })
            }
            Tok::Word(w) if !is_keyword(&w) => {
                if self.eat_sym("[") {
                    let sensor = sensor_of(&w).ok_or(ParseError {
                        pos: token.pos,
                        message: format!("`{w}[…]`: readings are written `h_Name[i]` or `h3[i]`"),
                    })?;
                    let index = self.index()?;
                    self.expect_sym("]")?;
                    return Ok(Term::Reading {
                        sensor,
                        index,
                        pos: token.pos,
                    });
                }
                let (name, next) = match w.strip_suffix('\'') {
                    Some(name) => (name.to_string(), true),
                    None => (w, false),
                };
                Ok(Term::Output {
                    name,
                    next,
                    pos: token.pos,
                })
            }
            _ => {
                self.at -= 1;
                Err(self.error_here("expected a term"))
            }
        }
    }

    fn index(&mut self) -> Result<Index, ParseError> {
        match self.peek().cloned() {
            Some(Token {
                kind: Tok::Word(name),
                pos,
                ..
            }) if !is_keyword(&name) => {
                self.at += 1;
                let offset = if self.eat_sym("+") {
                    self.integer()?
                } else if self.eat_sym("-") {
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
