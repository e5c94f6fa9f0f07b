//! Sketches: grammars, written as data, that bound the space of programs NDPS searches.
//!
//! A sketch file is a list of directives and productions. Productions are written in the
//! language itself, with four additions: nonterminals (capitalised names with their own
//! productions), holes `?name` (a fresh parameter θ per use of the production; the same name
//! twice in one production is the same θ), sensor variables `$name` and action variables
//! `@name` (one template per choice; the same variable twice in one production is the same
//! choice).
//!
//! ```text
//! # The paper's PID sketch
//! start E
//! max_ifs 5
//! max_size 64
//! sensors $h = TrackPos, RPM
//! E ::= C | if B then E else E
//! C ::= ?kp * peek((?target - $h), -1) + ?ki * fold(+, (?target - $h))
//!       + ?kd * (peek($h, -2) - peek($h, -1))
//! B ::= ?bias + L > 0 | B and B | B or B
//! L ::= ?w * peek($c, -1) | L + ?w * peek($c, -1)
//! ```
//!
//! Directives: `start N` (default: the first rule), `max_size N` (nodes of a template,
//! default 40), `max_ifs N` (nesting of `if`s, default 5), `sensors $v = A, B` and
//! `actions @v = 0, 2` (the choices of a variable; default: all the environment has), and
//! `distinct_terms`: no sum scales one term twice (`?0 * x + ?1 * x`). Such a sum says what
//! `?0 * x` says, except that its coefficient reaches twice as far within a search's bounds on
//! θ. A sketch keeps them by default, as the paper's PID sketch does (218 templates for
//! racing's sensors, against 138 with `distinct_terms`).

use crate::ast::SensorRef;
use crate::error::{ParseError, Pos};
use crate::lex::Tok;
use crate::parser::{Mode, Parser, KEYWORDS};
use crate::term::{Term, TermKind};
use crate::typer::{Sort, SortTable, Typer};
use std::collections::BTreeMap;

mod enumerate;

pub use enumerate::{Template, TemplateError};

/// The PID sketch of the paper (SPEC section 3), for racing: PID controllers on TrackPos and RPM.
pub const PID_SKETCH: &str = include_str!("../sketches/pid.sketch");

/// The classic-control sketch: decision trees over the discrete actions.
pub const CLASSIC_SKETCH: &str = include_str!("../sketches/classic.sketch");

/// The continuous-control sketch: constants and PID terms on any reading, chosen between by
/// linear conditions, for classic tasks with continuous actions.
pub const CONTROL_SKETCH: &str = include_str!("../sketches/control.sketch");

/// The unrestricted grammar, size-bounded, for searches without a sketch's guidance.
pub const UNRESTRICTED_SKETCH: &str = include_str!("../sketches/unrestricted.sketch");

/// A parsed and checked sketch.
#[derive(Clone, Debug, PartialEq)]
pub struct Sketch {
    pub(crate) start: String,
    pub(crate) max_size: usize,
    pub(crate) max_ifs: usize,
    pub(crate) distinct_terms: bool,
    pub(crate) rules: BTreeMap<String, Vec<Term>>,
    /// Rule names in the order written, for a stable enumeration order.
    pub(crate) order: Vec<String>,
    pub(crate) sensor_choices: BTreeMap<String, Vec<SensorRef>>,
    pub(crate) action_choices: BTreeMap<String, Vec<usize>>,
    pub(crate) sorts: SortTable,
}

impl Sketch {
    /// The built-in PID sketch.
    pub fn pid() -> Self {
        Self::parse(PID_SKETCH).expect("the built-in PID sketch parses")
    }

    /// The built-in classic-control sketch.
    pub fn classic() -> Self {
        Self::parse(CLASSIC_SKETCH).expect("the built-in classic-control sketch parses")
    }

    /// The built-in continuous-control sketch.
    pub fn control() -> Self {
        Self::parse(CONTROL_SKETCH).expect("the built-in continuous-control sketch parses")
    }

    /// The built-in sketch for a classic task's actions: the classic sketch's decision trees
    /// for discrete actions, the continuous-control sketch for continuous ones.
    pub fn for_actions(actions: &pirl_core::ActionSpace) -> Self {
        match actions {
            pirl_core::ActionSpace::Discrete { .. } => Self::classic(),
            pirl_core::ActionSpace::Continuous(_) => Self::control(),
        }
    }

    /// The built-in unrestricted grammar (SPEC section 2), bounded in size.
    pub fn unrestricted() -> Self {
        Self::parse(UNRESTRICTED_SKETCH).expect("the built-in unrestricted sketch parses")
    }

    /// The largest template size enumerated.
    pub fn max_size(&self) -> usize {
        self.max_size
    }

    /// The deepest nesting of `if`s allowed.
    pub fn max_ifs(&self) -> usize {
        self.max_ifs
    }

    /// Returns a copy bounded to templates of at most `max_size` nodes.
    pub fn with_max_size(mut self, max_size: usize) -> Self {
        self.max_size = max_size;
        self
    }

    /// Returns a copy allowing at most `max_ifs` nested `if`s (0: no conditionals).
    pub fn with_max_ifs(mut self, max_ifs: usize) -> Self {
        self.max_ifs = max_ifs;
        self
    }

    /// Parses and checks a sketch: every nonterminal has rules and one sort, every rule is
    /// reachable from the start, and every production is well-sorted.
    pub fn parse(text: &str) -> Result<Self, ParseError> {
        let mut parser = Parser::new(text, Mode::Sketch)?;
        let mut start = None;
        let mut max_size = 40;
        let mut max_ifs = 5;
        let mut distinct_terms = false;
        let mut rules: BTreeMap<String, Vec<Term>> = BTreeMap::new();
        let mut order = Vec::new();
        let mut rule_pos = BTreeMap::new();
        let mut sensor_choices = BTreeMap::new();
        let mut action_choices = BTreeMap::new();
        loop {
            let pos = parser.cursor.pos();
            let word = match parser.cursor.peek().clone() {
                Tok::Eof => break,
                Tok::Ident(word) => word,
                _ => return Err(parser.cursor.unexpected("a directive or a rule `Name ::= …`")),
            };
            if parser.cursor.peek_at(1) == &Tok::Defines {
                if KEYWORDS.contains(&word.as_str()) || SensorRef::from_text(&word).is_some() {
                    return Err(ParseError::new(
                        pos,
                        format!("`{word}` cannot name a rule: it is a keyword or a sensor"),
                    ));
                }
                parser.cursor.bump();
                parser.cursor.bump();
                let alternatives = rules.entry(word.clone()).or_insert_with(|| {
                    order.push(word.clone());
                    rule_pos.insert(word.clone(), pos);
                    Vec::new()
                });
                loop {
                    let term = parser.expr()?;
                    check_production(&term)?;
                    alternatives.push(term);
                    if !parser.cursor.eat(&Tok::Bar) {
                        break;
                    }
                }
                continue;
            }
            parser.cursor.bump();
            match word.as_str() {
                "start" => match parser.cursor.bump() {
                    Tok::Ident(name) => start = Some((name, pos)),
                    _ => return Err(ParseError::new(pos, "expected a rule name after `start`")),
                },
                "max_size" => max_size = whole_number(&mut parser, "max_size")?,
                "max_ifs" => max_ifs = whole_number(&mut parser, "max_ifs")?,
                "distinct_terms" => distinct_terms = true,
                "sensors" => {
                    let (var, names) = choices(&mut parser, "sensors")?;
                    let mut refs = Vec::new();
                    for (name, at) in names {
                        let sensor = match name {
                            Tok::Ident(n) => SensorRef::from_text(&n).unwrap_or(SensorRef::Name(n)),
                            _ => return Err(ParseError::new(at, "expected a sensor name")),
                        };
                        refs.push(sensor);
                    }
                    sensor_choices.insert(var, refs);
                }
                "actions" => {
                    let (var, values) = choices(&mut parser, "actions")?;
                    let mut actions = Vec::new();
                    for (value, at) in values {
                        match value {
                            Tok::Number { int: Some(k), .. } => actions.push(k as usize),
                            _ => return Err(ParseError::new(at, "expected an action number")),
                        }
                    }
                    action_choices.insert(var, actions);
                }
                other => {
                    return Err(ParseError::new(
                        pos,
                        format!("unknown directive `{other}`: expected start, max_size, max_ifs, distinct_terms, sensors, actions, or a rule `{other} ::= …`"),
                    ))
                }
            }
        }
        let (start, start_pos) = match start {
            Some(s) => s,
            None => match order.first() {
                Some(first) => (first.clone(), Pos { line: 1, col: 1 }),
                None => return Err(ParseError::new(parser.cursor.pos(), "the sketch has no rules")),
            },
        };
        if !rules.contains_key(&start) {
            return Err(ParseError::new(
                start_pos,
                format!("the start symbol `{start}` has no rules"),
            ));
        }
        let sorts = infer_sorts(&rules, &order, &start)?;
        for name in &order {
            if !sorts.contains_key(name) {
                return Err(ParseError::new(
                    rule_pos[name],
                    format!("rule `{name}` is never used from `{start}`"),
                ));
            }
        }
        Ok(Self {
            start,
            max_size,
            max_ifs,
            distinct_terms,
            rules,
            order,
            sensor_choices,
            action_choices,
            sorts,
        })
    }
}

/// Refuses numbered parameters in productions: a sketch's holes are named, one θ per use.
fn check_production(term: &Term) -> Result<(), ParseError> {
    if let TermKind::Param(_) = term.kind {
        return Err(ParseError::new(
            term.pos,
            "in a sketch, write holes by name, as in `?gain`",
        ));
    }
    term.children().into_iter().try_for_each(check_production)
}

fn whole_number(parser: &mut Parser<'_>, directive: &str) -> Result<usize, ParseError> {
    let pos = parser.cursor.pos();
    match parser.cursor.bump() {
        Tok::Number { int: Some(n), .. } if n <= 10_000 => Ok(n as usize),
        _ => Err(ParseError::new(
            pos,
            format!("`{directive}` takes a whole number up to 10000"),
        )),
    }
}

/// `$v = a, b, c` (or `@v = …`): the variable's name and the listed tokens.
fn choices(parser: &mut Parser<'_>, directive: &str) -> Result<(String, Vec<(Tok, Pos)>), ParseError> {
    let pos = parser.cursor.pos();
    let var = match (directive, parser.cursor.bump()) {
        ("sensors", Tok::SensorVar(v)) | ("actions", Tok::ActionVar(v)) => v,
        _ => {
            let example = if directive == "sensors" {
                "$h = TrackPos, RPM"
            } else {
                "@a = 0, 2"
            };
            return Err(ParseError::new(
                pos,
                format!("expected a variable after `{directive}`, as in `{directive} {example}`"),
            ));
        }
    };
    parser.cursor.expect(&Tok::Assign, "`=`")?;
    let mut items = Vec::new();
    loop {
        let at = parser.cursor.pos();
        items.push((parser.cursor.bump(), at));
        if !parser.cursor.eat(&Tok::Comma) {
            return Ok((var, items));
        }
    }
}

/// Finds every reachable nonterminal's sort, starting from the start symbol being a number.
fn infer_sorts(
    rules: &BTreeMap<String, Vec<Term>>,
    order: &[String],
    start: &str,
) -> Result<SortTable, ParseError> {
    let mut sorts = SortTable::new();
    sorts.insert(start.to_string(), Sort::Num);
    loop {
        let known = sorts.len();
        let mut first_error = None;
        for name in order {
            let Some(&sort) = sorts.get(name) else { continue };
            for term in &rules[name] {
                if let Err(e) = Typer::sketch(&mut sorts).check(term, sort) {
                    first_error.get_or_insert(e);
                }
            }
        }
        if sorts.len() == known {
            if let Some(e) = first_error {
                return Err(e);
            }
            for term in rules.values().flatten() {
                undefined_nonterminals(term, rules)?;
            }
            return Ok(sorts);
        }
    }
}

fn undefined_nonterminals(term: &Term, rules: &BTreeMap<String, Vec<Term>>) -> Result<(), ParseError> {
    if let TermKind::NonTerminal(name) = &term.kind {
        if !rules.contains_key(name) {
            return Err(ParseError::new(
                term.pos,
                format!("`{name}` has no rules (nonterminals need `{name} ::= …`)"),
            ));
        }
    }
    term.children()
        .into_iter()
        .try_for_each(|c| undefined_nonterminals(c, rules))
}
