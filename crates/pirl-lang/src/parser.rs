//! The parser: text to [`Term`]s (expressions), and whole programs.

use crate::ast::{BinOp, CmpOp, Header, Output, Program, SensorRef};
use crate::cursor::Cursor;
use crate::error::{ParseError, Pos};
use crate::lex::{Language, Tok};
use crate::term::{Term, TermKind, MAX_DEPTH};
use crate::typer::Typer;

/// Words with a meaning of their own, never sensor, output or nonterminal names.
pub(crate) const KEYWORDS: &[&str] = &[
    "if", "then", "else", "and", "or", "not", "peek", "hd", "tl", "fold",
];

/// The largest history window a header may ask for.
pub const MAX_WINDOW: usize = 10_000;

/// Parses a whole program: an optional `#!` header, then either one expression or one
/// `name = expression` binding per output.
///
/// Both notations of the paper are accepted (`peek(h, -2)` and `hd(tl(h))` build the same tree).
/// A single output whose every result is a whole number (`if … then 2 else 0`) is a discrete
/// policy and those numbers are its actions.
pub fn parse_program(text: &str) -> Result<Program, ParseError> {
    let mut parser = Parser::new(text, Mode::Program)?;
    let header = match parser.cursor.peek().clone() {
        Tok::Header(line) => {
            let pos = parser.cursor.pos();
            parser.cursor.bump();
            parse_header(&line, pos)?
        }
        _ => Header::default(),
    };
    let mut outputs = Vec::new();
    // Output names bind to actions without regard to ASCII case, as every name does, so
    // `steer` and `STEER` are one output defined twice.
    let mut names = std::collections::HashSet::new();
    let named = matches!(parser.cursor.peek(), Tok::Ident(_)) && parser.cursor.peek_at(1) == &Tok::Assign;
    if named {
        while let Tok::Ident(name) = parser.cursor.peek().clone() {
            let pos = parser.cursor.pos();
            if KEYWORDS.contains(&name.as_str()) || SensorRef::from_text(&name).is_some() {
                return Err(ParseError::new(
                    pos,
                    format!("`{name}` cannot name an output: it is a keyword or a sensor"),
                ));
            }
            if !names.insert(name.to_ascii_lowercase()) {
                return Err(ParseError::new(pos, format!("output `{name}` is defined twice")));
            }
            parser.cursor.bump();
            parser
                .cursor
                .expect(&Tok::Assign, "`=` after the output's name")?;
            let term = parser.expr()?;
            let body = Typer::program().output(&term)?;
            outputs.push(Output {
                name: Some(name),
                body,
            });
        }
    } else {
        if parser.cursor.at_end() {
            return Err(ParseError::new(
                parser.cursor.pos(),
                "expected an expression: the text has none",
            ));
        }
        let term = parser.expr()?;
        outputs.push(Output {
            name: None,
            body: Typer::program().output(&term)?,
        });
    }
    if !parser.cursor.at_end() {
        let what = if named {
            "another `name = expression` output or the end of the text"
        } else {
            "an operator or the end of the text"
        };
        return Err(parser.cursor.unexpected(what));
    }
    Ok(Program { header, outputs })
}

fn parse_header(line: &str, pos: Pos) -> Result<Header, ParseError> {
    let mut header = Header::default();
    let at = |offset: usize| Pos {
        line: pos.line,
        col: pos.col + 2 + line[..offset].chars().count() as u32,
    };
    let mut offset = 0;
    for word in line.split_whitespace() {
        offset += line[offset..].find(word).unwrap_or(0);
        let word_pos = at(offset);
        offset += word.len();
        let Some((key, value)) = word.split_once('=') else {
            return Err(ParseError::new(
                word_pos,
                format!("expected `key=value` in the header, found `{word}`"),
            ));
        };
        match key {
            "env" if !value.is_empty() => header.env = Some(value.to_string()),
            "window" => {
                let window = value
                    .parse::<usize>()
                    .ok()
                    .filter(|w| (1..=MAX_WINDOW).contains(w));
                header.window = Some(window.ok_or_else(|| {
                    ParseError::new(
                        word_pos,
                        format!("window must be a whole number from 1 to {MAX_WINDOW}, not `{value}`"),
                    )
                })?);
            }
            "env" => {
                return Err(ParseError::new(
                    word_pos,
                    "env needs a value, as in `env=CartPole-v0`",
                ))
            }
            _ => {
                return Err(ParseError::new(
                    word_pos,
                    format!("unknown header key `{key}`: the header knows `env` and `window`"),
                ))
            }
        }
    }
    Ok(header)
}

/// What the text is: a program, or a sketch with holes, variables and nonterminals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Mode {
    Program,
    Sketch,
}

pub(crate) struct Parser<'a> {
    pub(crate) cursor: Cursor<'a>,
    mode: Mode,
}

// Binding powers, loosest first. Comparisons do not chain.
const BP_OR: u8 = 1;
const BP_AND: u8 = 3;
const BP_NOT: u8 = 5;
const BP_CMP: u8 = 7;
const BP_SUM: u8 = 9;
const BP_PRODUCT: u8 = 11;
const BP_NEG: u8 = 13;

enum Infix {
    Or,
    And,
    Cmp(CmpOp),
    Arith(BinOp),
}

fn too_deep() -> String {
    format!("expression nested more than {MAX_DEPTH} deep")
}

impl<'a> Parser<'a> {
    pub(crate) fn new(text: &'a str, mode: Mode) -> Result<Self, ParseError> {
        // The cursor's depth counts the expressions being parsed inside each other: it bounds
        // the recursion on inputs like `((((…` or `----…`.
        Ok(Self {
            cursor: Cursor::new(text, Language::Policy, MAX_DEPTH, too_deep())?,
            mode,
        })
    }

    /// One expression, as long as the text allows.
    pub(crate) fn expr(&mut self) -> Result<Term, ParseError> {
        self.expr_bp(0)
    }

    fn node(&self, kind: TermKind, pos: Pos) -> Result<Term, ParseError> {
        let term = Term::new(kind, pos);
        if term.depth > MAX_DEPTH {
            return Err(ParseError::new(pos, too_deep()));
        }
        Ok(term)
    }

    fn expr_bp(&mut self, min_bp: u8) -> Result<Term, ParseError> {
        let depth = self.cursor.depth();
        self.cursor.descend()?;
        let result = self.expr_bp_inner(min_bp);
        self.cursor.ascend_to(depth);
        result
    }

    fn expr_bp_inner(&mut self, min_bp: u8) -> Result<Term, ParseError> {
        let mut lhs = self.prefix()?;
        loop {
            let infix = match self.cursor.peek() {
                Tok::Ident(w) if w == "or" => Infix::Or,
                Tok::Ident(w) if w == "and" => Infix::And,
                Tok::Lt => Infix::Cmp(CmpOp::Lt),
                Tok::Le => Infix::Cmp(CmpOp::Le),
                Tok::Gt => Infix::Cmp(CmpOp::Gt),
                Tok::Ge => Infix::Cmp(CmpOp::Ge),
                Tok::Plus => Infix::Arith(BinOp::Add),
                Tok::Minus => Infix::Arith(BinOp::Sub),
                Tok::Star => Infix::Arith(BinOp::Mul),
                Tok::Slash => Infix::Arith(BinOp::Div),
                _ => return Ok(lhs),
            };
            let bp = match infix {
                Infix::Or => BP_OR,
                Infix::And => BP_AND,
                Infix::Cmp(_) => BP_CMP,
                Infix::Arith(BinOp::Add | BinOp::Sub) => BP_SUM,
                Infix::Arith(_) => BP_PRODUCT,
            };
            if bp <= min_bp {
                return Ok(lhs);
            }
            self.cursor.bump();
            let rhs = Box::new(self.expr_bp(bp)?);
            let start = lhs.pos;
            let lhs_box = Box::new(lhs);
            let kind = match infix {
                Infix::Or => TermKind::Or(lhs_box, rhs),
                Infix::And => TermKind::And(lhs_box, rhs),
                Infix::Cmp(op) => TermKind::Cmp(op, lhs_box, rhs),
                Infix::Arith(op) => TermKind::Binary(op, lhs_box, rhs),
            };
            lhs = self.node(kind, start)?;
            if matches!(lhs.kind, TermKind::Cmp(..))
                && matches!(self.cursor.peek(), Tok::Lt | Tok::Le | Tok::Gt | Tok::Ge)
            {
                return Err(ParseError::new(
                    self.cursor.pos(),
                    "comparisons do not chain: write `a < b and b < c`",
                ));
            }
        }
    }

    fn prefix(&mut self) -> Result<Term, ParseError> {
        let pos = self.cursor.pos();
        // Errors are reported at the token, as it is written: consumed, it is put back first.
        let before = self.cursor.mark();
        let kind = match self.cursor.bump() {
            Tok::Number { value, int } => TermKind::Number { value, int },
            Tok::Minus => {
                if let Tok::Number { value, .. } = *self.cursor.peek() {
                    self.cursor.bump();
                    TermKind::Number {
                        value: -value,
                        int: None,
                    }
                } else {
                    TermKind::Neg(Box::new(self.expr_bp(BP_NEG)?))
                }
            }
            Tok::LParen => {
                let inner = self.expr()?;
                self.cursor.expect(&Tok::RParen, "`)`")?;
                return Ok(inner);
            }
            Tok::ParamIndex(i) => TermKind::Param(i),
            Tok::HoleName(name) if self.mode == Mode::Sketch => TermKind::Hole(name),
            Tok::SensorVar(name) if self.mode == Mode::Sketch => TermKind::SensorVar(name),
            Tok::ActionVar(name) if self.mode == Mode::Sketch => TermKind::ActionVar(name),
            Tok::HoleName(_) | Tok::SensorVar(_) | Tok::ActionVar(_) => {
                self.cursor.reset(before);
                return Err(ParseError::new(
                    pos,
                    format!(
                        "{} belongs in a sketch, not a program; parameters are written ?0, ?1, …",
                        self.cursor.found()
                    ),
                ));
            }
            Tok::Ident(word) if !matches!(word.as_str(), "then" | "else" | "and" | "or") => {
                return self.word(word, pos)
            }
            _ => {
                self.cursor.reset(before);
                return Err(self.cursor.unexpected("an expression"));
            }
        };
        self.node(kind, pos)
    }

    fn word(&mut self, word: String, pos: Pos) -> Result<Term, ParseError> {
        let kind = match word.as_str() {
            "if" => {
                let cond = self.expr()?;
                self.cursor.expect(&Tok::Ident("then".into()), "`then`")?;
                let then = self.expr()?;
                self.cursor.expect(&Tok::Ident("else".into()), "`else`")?;
                let otherwise = self.expr()?;
                TermKind::If(Box::new(cond), Box::new(then), Box::new(otherwise))
            }
            "not" => TermKind::Not(Box::new(self.expr_bp(BP_NOT)?)),
            "hd" | "tl" => {
                self.cursor.expect(&Tok::LParen, &format!("`(` after `{word}`"))?;
                let seq = Box::new(self.expr()?);
                self.cursor.expect(&Tok::RParen, "`)`")?;
                if word == "hd" {
                    TermKind::Peek(seq, -1)
                } else {
                    TermKind::Tail(seq)
                }
            }
            "peek" => {
                self.cursor.expect(&Tok::LParen, "`(` after `peek`")?;
                let seq = Box::new(self.expr()?);
                self.cursor
                    .expect(&Tok::Comma, "`,` and an index, as in `peek(h_TrackPos, -1)`")?;
                let index = self.index()?;
                self.cursor.expect(&Tok::RParen, "`)`")?;
                TermKind::Peek(seq, index)
            }
            "fold" => {
                self.cursor.expect(&Tok::LParen, "`(` after `fold`")?;
                match self.cursor.peek() {
                    Tok::Plus => {
                        self.cursor.bump();
                    }
                    Tok::Star | Tok::Minus | Tok::Slash => {
                        return Err(ParseError::new(
                            self.cursor.pos(),
                            "only `fold(+, …)` is supported",
                        ))
                    }
                    _ => return Err(self.cursor.unexpected("`+`, as in `fold(+, h_TrackPos)`")),
                }
                self.cursor.expect(&Tok::Comma, "`,` after `fold(+`")?;
                let seq = Box::new(self.expr()?);
                self.cursor.expect(&Tok::RParen, "`)`")?;
                TermKind::Fold(seq)
            }
            _ => {
                if let Some(sensor) = SensorRef::from_text(&word) {
                    TermKind::Sensor(sensor)
                } else if self.mode == Mode::Sketch {
                    TermKind::NonTerminal(word)
                } else {
                    return Err(ParseError::new(
                        pos,
                        format!("unknown name `{word}`: sensors are written h0, h1, … or h_Name"),
                    ));
                }
            }
        };
        self.node(kind, pos)
    }

    fn index(&mut self) -> Result<i64, ParseError> {
        let pos = self.cursor.pos();
        let negative = self.cursor.eat(&Tok::Minus);
        match self.cursor.bump() {
            Tok::Number { int: Some(i), .. } if i <= i64::MAX as u64 => {
                Ok(if negative { -(i as i64) } else { i as i64 })
            }
            _ => Err(ParseError::new(
                pos,
                "expected a whole-number index, as in `-1` or `-2`",
            )),
        }
    }
}
