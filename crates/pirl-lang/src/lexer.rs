//! Splits program and sketch text into tokens with their positions.

use crate::error::{ParseError, Pos};

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Tok {
    /// A numeric literal; `int` is its value when written as a whole number that fits a u64
    /// (no `.` or exponent), which is how discrete actions are written.
    Number {
        value: f64,
        int: Option<u64>,
    },
    Ident(String),
    /// `?3`
    ParamIndex(usize),
    /// `?name` (sketches)
    HoleName(String),
    /// `$name` (sketches)
    SensorVar(String),
    /// `@name` (sketches)
    ActionVar(String),
    /// The text after `#!` on the first line.
    Header(String),
    LParen,
    RParen,
    Comma,
    Plus,
    Minus,
    Star,
    Slash,
    Lt,
    Le,
    Gt,
    Ge,
    Assign,
    Defines,
    Bar,
    Eof,
}

impl Tok {
    /// How the token reads in an error message.
    pub(crate) fn describe(&self) -> String {
        match self {
            Tok::Number { .. } => "a number".into(),
            Tok::Ident(name) => format!("`{name}`"),
            Tok::ParamIndex(i) => format!("`?{i}`"),
            Tok::HoleName(n) => format!("`?{n}`"),
            Tok::SensorVar(n) => format!("`${n}`"),
            Tok::ActionVar(n) => format!("`@{n}`"),
            Tok::Header(_) => "a `#!` header".into(),
            Tok::Eof => "the end of the text".into(),
            other => format!("`{}`", other.symbol()),
        }
    }

    fn symbol(&self) -> &'static str {
        match self {
            Tok::LParen => "(",
            Tok::RParen => ")",
            Tok::Comma => ",",
            Tok::Plus => "+",
            Tok::Minus => "-",
            Tok::Star => "*",
            Tok::Slash => "/",
            Tok::Lt => "<",
            Tok::Le => "<=",
            Tok::Gt => ">",
            Tok::Ge => ">=",
            Tok::Assign => "=",
            Tok::Defines => "::=",
            Tok::Bar => "|",
            _ => "",
        }
    }
}

#[derive(Clone, Debug)]
pub(crate) struct Token {
    pub tok: Tok,
    pub pos: Pos,
}

/// Longest text a single number or name may have; longer ones are refused, not parsed.
const MAX_WORD: usize = 256;

/// Parameter indices run below this: a program or template holds one θ slot per index up to its
/// largest, so an index is also an allocation.
pub const MAX_PARAMS: usize = 100_000;

pub(crate) fn tokenize(text: &str) -> Result<Vec<Token>, ParseError> {
    let chars: Vec<char> = text.chars().collect();
    let mut tokens = Vec::new();
    let (mut i, mut line, mut col) = (0usize, 1u32, 1u32);
    while i < chars.len() {
        let c = chars[i];
        let pos = Pos { line, col };
        let start = i;
        let single = |tok| Some((tok, 1));
        let lexed: Option<(Tok, usize)> = match c {
            '\n' => {
                i += 1;
                line += 1;
                col = 1;
                continue;
            }
            c if c.is_whitespace() => None,
            '#' => {
                let end = chars[i..]
                    .iter()
                    .position(|&c| c == '\n')
                    .map_or(chars.len(), |n| i + n);
                if chars.get(i + 1) == Some(&'!') {
                    if line != 1 || col != 1 {
                        return Err(ParseError::new(pos, "a `#!` header must be the first line"));
                    }
                    let rest: String = chars[i + 2..end].iter().collect();
                    tokens.push(Token {
                        tok: Tok::Header(rest),
                        pos,
                    });
                }
                col += (end - i) as u32;
                i = end;
                continue;
            }
            '(' => single(Tok::LParen),
            ')' => single(Tok::RParen),
            ',' => single(Tok::Comma),
            '+' => single(Tok::Plus),
            '-' => single(Tok::Minus),
            '*' => single(Tok::Star),
            '/' => single(Tok::Slash),
            '|' => single(Tok::Bar),
            '<' if chars.get(i + 1) == Some(&'=') => Some((Tok::Le, 2)),
            '>' if chars.get(i + 1) == Some(&'=') => Some((Tok::Ge, 2)),
            '<' => single(Tok::Lt),
            '>' => single(Tok::Gt),
            '=' if chars.get(i + 1) == Some(&'=') => {
                return Err(ParseError::new(
                    pos,
                    "`==` is not part of the language: compare with `<=` and `>=`",
                ))
            }
            '=' => single(Tok::Assign),
            ':' if chars.get(i + 1) == Some(&':') && chars.get(i + 2) == Some(&'=') => {
                Some((Tok::Defines, 3))
            }
            '?' | '$' | '@' | 'θ' => {
                let word = take_word(&chars, i + 1);
                if word.is_empty() {
                    return Err(ParseError::new(pos, format!("expected a name after `{c}`")));
                }
                check_length(&word, pos)?;
                let tok = match c {
                    '?' | 'θ' if word.bytes().all(|b| b.is_ascii_digit()) => {
                        Tok::ParamIndex(word.parse().ok().filter(|&i| i < MAX_PARAMS).ok_or_else(|| {
                            ParseError::new(
                                pos,
                                format!(
                                    "parameter index `{word}` is too large: indices run below {MAX_PARAMS}"
                                ),
                            )
                        })?)
                    }
                    'θ' => {
                        return Err(ParseError::new(
                            pos,
                            "`θ` must be followed by a parameter index, as in `θ3`",
                        ))
                    }
                    '?' => Tok::HoleName(word.clone()),
                    '$' => Tok::SensorVar(word.clone()),
                    _ => Tok::ActionVar(word.clone()),
                };
                Some((tok, 1 + word.chars().count()))
            }
            c if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit)) => {
                let (tok, len) = lex_number(&chars, i, pos)?;
                Some((tok, len))
            }
            c if c.is_ascii_alphabetic() || c == '_' => {
                let word = take_word(&chars, i);
                check_length(&word, pos)?;
                let len = word.chars().count();
                Some((Tok::Ident(word), len))
            }
            other => {
                return Err(ParseError::new(pos, format!("unexpected character `{other}`")));
            }
        };
        match lexed {
            Some((tok, len)) => {
                tokens.push(Token { tok, pos });
                i = start + len;
                col += len as u32;
            }
            None => {
                i += 1;
                col += 1;
            }
        }
    }
    tokens.push(Token {
        tok: Tok::Eof,
        pos: Pos { line, col },
    });
    Ok(tokens)
}

fn take_word(chars: &[char], from: usize) -> String {
    chars[from..]
        .iter()
        .take_while(|c| c.is_ascii_alphanumeric() || **c == '_')
        .collect()
}

fn check_length(word: &str, pos: Pos) -> Result<(), ParseError> {
    if word.len() > MAX_WORD {
        return Err(ParseError::new(
            pos,
            format!("a name or number longer than {MAX_WORD} characters"),
        ));
    }
    Ok(())
}

fn lex_number(chars: &[char], start: usize, pos: Pos) -> Result<(Tok, usize), ParseError> {
    let mut i = start;
    let digits = |i: &mut usize| {
        while chars.get(*i).is_some_and(char::is_ascii_digit) {
            *i += 1;
        }
    };
    digits(&mut i);
    let mut integer = true;
    if chars.get(i) == Some(&'.') {
        integer = false;
        i += 1;
        digits(&mut i);
    }
    if matches!(chars.get(i), Some('e' | 'E')) {
        let mut j = i + 1;
        if matches!(chars.get(j), Some('+' | '-')) {
            j += 1;
        }
        if chars.get(j).is_some_and(char::is_ascii_digit) {
            integer = false;
            i = j;
            digits(&mut i);
        }
    }
    let text: String = chars[start..i].iter().collect();
    check_length(&text, pos)?;
    let value: f64 = text
        .parse()
        .map_err(|_| ParseError::new(pos, format!("`{text}` is not a number")))?;
    if !value.is_finite() {
        return Err(ParseError::new(
            pos,
            format!("`{text}` is too large for a 64-bit float"),
        ));
    }
    if chars.get(i).is_some_and(|c| c.is_ascii_alphabetic() || *c == '_') {
        return Err(ParseError::new(
            pos,
            format!("a name cannot start with a digit: `{text}{}`", chars[i]),
        ));
    }
    let int = if integer { text.parse().ok() } else { None };
    Ok((Tok::Number { value, int }, i - start))
}
