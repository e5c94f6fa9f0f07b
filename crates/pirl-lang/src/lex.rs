//! The one lexer of pirl's two languages: the policy language (programs and sketches) and the
//! property language of the verifier (`pirl-smt`'s property files).
//!
//! Both are written with the same numbers, names and `#` comments, so [`tokenize`] splits either
//! into [`Token`]s of one kind, each with its line:column [`Pos`] for messages and its byte span
//! for quoting the text as written. Each [`Language`] has its own alphabet: the symbols, sigils
//! and primes it is written with. A character outside it is refused where it stands, as
//! `unexpected character`, before any parsing: `h0[1]` is not a program, `a, b` not a property.
//!
//! ```
//! use pirl_lang::lex::{tokenize, Language, Tok};
//!
//! let tokens = tokenize("sum i in 0..5: |accel'|", Language::Property).unwrap();
//! assert_eq!(tokens[3].tok, Tok::Number { value: 0.0, int: Some(0) });
//! assert_eq!(tokens[4].tok, Tok::DotDot);
//! assert_eq!(tokens[8].tok, Tok::Primed("accel".into()));
//! assert_eq!((tokens[8].pos.col, tokens[8].start, tokens[8].end), (17, 16, 22));
//! ```

use crate::error::{ParseError, Pos};

/// Which language a text is in. Numbers, names and comments are written alike in both; each
/// has its own alphabet, and places the end of its text its own way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    /// Programs and sketches. Symbols `( ) , + - * / | < <= > >= = ::=`; `==` is refused with
    /// a hint, as the language compares with `<=` and `>=`. A `#!` on the first line opens the
    /// program's header (anywhere else it is refused); `?3` and `θ3` are parameters, `?name`,
    /// `$name` and `@name` a sketch's holes and variables. The end of the text is just past its
    /// last character.
    Policy,
    /// Property files. Symbols `( ) [ ] : + - * / | < <= > >= = == != => ..`, with `==` the same
    /// as `=`; a name may be primed (`accel'`); `#!` starts an ordinary comment. A whole number
    /// must fit an i64, as any may bound a range or index a reading. Messages place the end of
    /// the file at the end of its last line, where a statement left unfinished stops (a final
    /// newline starts no line).
    Property,
}

impl Language {
    /// The language's symbols, each with its token, longest first so that `<=` is never read
    /// as `<` then `=`.
    fn symbols(self) -> &'static [(&'static str, Tok)] {
        match self {
            Language::Policy => &[
                ("::=", Tok::Defines),
                ("<=", Tok::Le),
                (">=", Tok::Ge),
                ("(", Tok::LParen),
                (")", Tok::RParen),
                (",", Tok::Comma),
                ("+", Tok::Plus),
                ("-", Tok::Minus),
                ("*", Tok::Star),
                ("/", Tok::Slash),
                ("|", Tok::Bar),
                ("<", Tok::Lt),
                (">", Tok::Gt),
                ("=", Tok::Assign),
            ],
            Language::Property => &[
                ("<=", Tok::Le),
                (">=", Tok::Ge),
                ("==", Tok::EqEq),
                ("!=", Tok::NotEq),
                ("=>", Tok::Implies),
                ("..", Tok::DotDot),
                ("(", Tok::LParen),
                (")", Tok::RParen),
                ("[", Tok::LBracket),
                ("]", Tok::RBracket),
                (":", Tok::Colon),
                ("+", Tok::Plus),
                ("-", Tok::Minus),
                ("*", Tok::Star),
                ("/", Tok::Slash),
                ("|", Tok::Bar),
                ("<", Tok::Lt),
                (">", Tok::Gt),
                ("=", Tok::Assign),
            ],
        }
    }
}

/// One token of either language; the variants marked with one language are lexed only in it.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    /// A numeric literal: `1`, `0.5`, `.5`, `2e-3`. Negative numbers are `-` and a literal.
    Number {
        /// Its value, the float nearest to what is written.
        value: f64,
        /// Its value when written as a whole number (no `.` or exponent) that fits a u64: how
        /// discrete actions, indices and ranges are written. (The property language refuses
        /// whole numbers past `i64::MAX`, so there it is never `None` for one.)
        int: Option<u64>,
    },
    /// A name or keyword: an ASCII letter or `_`, then letters, digits and `_`.
    Ident(String),
    /// A name written with a trailing `'` (held without it): a quantity at the next step, as
    /// in `accel'` (property language).
    Primed(String),
    /// `?3` or `θ3`: a numbered parameter of a template (policy language).
    ParamIndex(usize),
    /// `?name`: a hole of a sketch, a fresh parameter per use (policy language).
    HoleName(String),
    /// `$name`: a sketch's sensor variable (policy language).
    SensorVar(String),
    /// `@name`: a sketch's action variable (policy language).
    ActionVar(String),
    /// The text after `#!` on the first line: a program's header (policy language).
    Header(String),
    /// `(`
    LParen,
    /// `)`
    RParen,
    /// `[` (property language).
    LBracket,
    /// `]` (property language).
    RBracket,
    /// `,` (policy language).
    Comma,
    /// `:` (property language).
    Colon,
    /// `+`
    Plus,
    /// `-`
    Minus,
    /// `*`
    Star,
    /// `/`
    Slash,
    /// `|`: a sketch's alternatives, a property's absolute value.
    Bar,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `=`: a program's output binding, a property's equality.
    Assign,
    /// `==`: equality, as `=` is (property language).
    EqEq,
    /// `!=` (property language).
    NotEq,
    /// `=>`: implication (property language).
    Implies,
    /// `..`: a range, as in `0..5` (property language).
    DotDot,
    /// `::=`: a sketch rule's definition (policy language).
    Defines,
    /// The end of the text: the last token of every tokenized text.
    Eof,
}

/// A token and where it is written.
#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    /// What is written.
    pub tok: Tok,
    /// Where it starts, for messages; for [`Tok::Eof`], the end as the [`Language`] places it.
    pub pos: Pos,
    /// The byte offset of its first character.
    pub start: usize,
    /// The byte offset just past it: `&text[start..end]` is the token as written.
    pub end: usize,
}

/// Longest text a single number or name may have; longer ones are refused, not parsed.
pub const MAX_WORD: usize = 256;

/// Parameter indices run below this: a program or template holds one θ slot per index up to its
/// largest, so an index is also an allocation.
pub const MAX_PARAMS: usize = 100_000;

/// Splits `text`, written in `language`, into its tokens, ending with [`Tok::Eof`]. Whitespace
/// and `#` comments separate tokens and are dropped.
///
/// Refused, with the place: a character outside the language's alphabet, a name or number
/// longer than [`MAX_WORD`], a number past the largest float, digits run into letters (`2abc`),
/// in the policy language a misplaced `#!` header, `==`, a sigil without a name and a parameter
/// index from [`MAX_PARAMS`] up, and in the property language a whole number past `i64::MAX`.
pub fn tokenize(text: &str, language: Language) -> Result<Vec<Token>, ParseError> {
    let mut lexer = Lexer {
        text,
        language,
        at: 0,
        pos: Pos { line: 1, col: 1 },
        tokens: Vec::new(),
    };
    while let Some(c) = lexer.rest().chars().next() {
        lexer.step(c)?;
    }
    let end = match language {
        Language::Policy => lexer.pos,
        Language::Property => end_of_last_line(text),
    };
    lexer.tokens.push(Token {
        tok: Tok::Eof,
        pos: end,
        start: text.len(),
        end: text.len(),
    });
    Ok(lexer.tokens)
}

struct Lexer<'a> {
    text: &'a str,
    language: Language,
    /// The byte offset of what is lexed next.
    at: usize,
    /// Its line and column.
    pos: Pos,
    tokens: Vec<Token>,
}

impl Lexer<'_> {
    fn rest(&self) -> &str {
        &self.text[self.at..]
    }

    /// Moves past the next `len` bytes, counting lines and (character) columns.
    fn advance(&mut self, len: usize) {
        for c in self.text[self.at..self.at + len].chars() {
            if c == '\n' {
                self.pos.line += 1;
                self.pos.col = 1;
            } else {
                self.pos.col += 1;
            }
        }
        self.at += len;
    }

    fn error(&self, message: impl Into<String>) -> ParseError {
        ParseError::new(self.pos, message)
    }

    fn push(&mut self, tok: Tok, len: usize) {
        let (pos, start) = (self.pos, self.at);
        self.advance(len);
        self.tokens.push(Token {
            tok,
            pos,
            start,
            end: self.at,
        });
    }

    /// Lexes what starts with `c`: skips whitespace or a comment, or takes one token.
    fn step(&mut self, c: char) -> Result<(), ParseError> {
        if c.is_whitespace() {
            self.advance(c.len_utf8());
            return Ok(());
        }
        if c == '#' {
            return self.comment();
        }
        let after = self.rest()[c.len_utf8()..].chars().next();
        let (tok, len) = if c.is_ascii_digit() || (c == '.' && after.is_some_and(|a| a.is_ascii_digit())) {
            self.number()?
        } else if c.is_ascii_alphabetic() || c == '_' {
            self.name()?
        } else if self.language == Language::Policy && matches!(c, '?' | '$' | '@' | 'θ') {
            self.sigil(c)?
        } else if self.language == Language::Policy && self.rest().starts_with("==") {
            return Err(self.error("`==` is not part of the language: compare with `<=` and `>=`"));
        } else {
            let rest = self.rest();
            let (symbol, tok) = self
                .language
                .symbols()
                .iter()
                .find(|(symbol, _)| rest.starts_with(symbol))
                .ok_or_else(|| self.error(format!("unexpected character `{c}`")))?;
            (tok.clone(), symbol.len())
        };
        self.push(tok, len);
        Ok(())
    }

    /// A comment runs to the end of the line; in the policy language, one that starts the text
    /// with `#!` is the header.
    fn comment(&mut self) -> Result<(), ParseError> {
        let line = self.rest().split('\n').next().unwrap_or_default();
        let len = line.len();
        if self.language == Language::Policy {
            if let Some(header) = line.strip_prefix("#!") {
                if self.pos != (Pos { line: 1, col: 1 }) {
                    return Err(self.error("a `#!` header must be the first line"));
                }
                self.push(Tok::Header(header.to_string()), len);
                return Ok(());
            }
        }
        self.advance(len);
        Ok(())
    }

    fn name(&self) -> Result<(Tok, usize), ParseError> {
        let word = word_at(self.rest());
        self.check_length(word)?;
        let primed = self.language == Language::Property && self.rest()[word.len()..].starts_with('\'');
        Ok(if primed {
            (Tok::Primed(word.to_string()), word.len() + 1)
        } else {
            (Tok::Ident(word.to_string()), word.len())
        })
    }

    /// `?3`, `θ3`, `?name`, `$name` or `@name`.
    fn sigil(&self, sigil: char) -> Result<(Tok, usize), ParseError> {
        let word = word_at(&self.rest()[sigil.len_utf8()..]);
        if word.is_empty() {
            return Err(self.error(format!("expected a name after `{sigil}`")));
        }
        self.check_length(word)?;
        let tok = match sigil {
            '?' | 'θ' if word.bytes().all(|b| b.is_ascii_digit()) => {
                let index = word.parse().ok().filter(|&i| i < MAX_PARAMS);
                Tok::ParamIndex(index.ok_or_else(|| {
                    self.error(format!(
                        "parameter index `{word}` is too large: indices run below {MAX_PARAMS}"
                    ))
                })?)
            }
            'θ' => return Err(self.error("`θ` must be followed by a parameter index, as in `θ3`")),
            '?' => Tok::HoleName(word.to_string()),
            '$' => Tok::SensorVar(word.to_string()),
            _ => Tok::ActionVar(word.to_string()),
        };
        Ok((tok, sigil.len_utf8() + word.len()))
    }

    fn number(&self) -> Result<(Tok, usize), ParseError> {
        let rest = self.rest();
        let text = &rest[..number_len(rest)];
        self.check_length(text)?;
        let value: f64 = text
            .parse()
            .map_err(|_| self.error(format!("`{text}` is not a number")))?;
        // Past the largest float no float is near, so the number is refused; below the least,
        // 0 is nearest, and kept.
        if !value.is_finite() {
            return Err(self.error(format!("`{text}` is too large for a 64-bit float")));
        }
        if let Some(c) = rest[text.len()..]
            .chars()
            .next()
            .filter(|c| c.is_ascii_alphabetic() || *c == '_')
        {
            return Err(self.error(format!("a name cannot start with a digit: `{text}{c}`")));
        }
        let whole = text.bytes().all(|b| b.is_ascii_digit());
        let int = if whole { text.parse().ok() } else { None };
        if whole && self.language == Language::Property && int.is_none_or(|v| i64::try_from(v).is_err()) {
            return Err(self.error(format!("`{text}` is too large")));
        }
        Ok((Tok::Number { value, int }, text.len()))
    }

    fn check_length(&self, word: &str) -> Result<(), ParseError> {
        if word.len() > MAX_WORD {
            return Err(self.error(format!("a name or number longer than {MAX_WORD} characters")));
        }
        Ok(())
    }
}

/// The name (ASCII letters, digits and `_`) at the start of `text`, possibly empty.
fn word_at(text: &str) -> &str {
    let len = text
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(text.len());
    &text[..len]
}

/// The length of the number at the start of `text`: digits, a fraction unless `..` follows (so
/// that `1..5` is the range from 1 to 5), an exponent.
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

/// Just past the last character of the last line, a final newline starting no line of its own.
fn end_of_last_line(text: &str) -> Pos {
    let line = text.lines().count().max(1);
    let col = text.lines().last().map_or(0, |l| l.chars().count()) + 1;
    Pos {
        line: line as u32,
        col: col as u32,
    }
}
