//! The parsers' shared cursor over a text's tokens: what comes next, consuming what is
//! expected, saying what was found instead, and bounding how deep the text may nest.
//!
//! The parser of programs and sketches ([`parse_program`](crate::parse_program),
//! [`Sketch::parse`](crate::Sketch::parse)) and `pirl-smt`'s parser of property files each walk
//! their grammar over a [`Cursor`]; only the grammars are their own.
//!
//! ```
//! use pirl_lang::cursor::Cursor;
//! use pirl_lang::lex::{Language, Tok};
//!
//! let mut cursor = Cursor::new("(1 2", Language::Policy, 8, "too deep").unwrap();
//! assert!(cursor.eat(&Tok::LParen));
//! cursor.bump();
//! let error = cursor.expect(&Tok::RParen, "`)`").unwrap_err();
//! assert_eq!(error.to_string(), "1:4: expected `)`, found `2`");
//! ```

use crate::error::{ParseError, Pos};
use crate::lex::{tokenize, Language, Tok, Token};

/// A text's tokens and the place of the next one to parse.
#[derive(Clone, Debug)]
pub struct Cursor<'a> {
    text: &'a str,
    language: Language,
    /// Never empty: the last is [`Tok::Eof`], where the cursor stays once there.
    tokens: Vec<Token>,
    next: usize,
    /// Levels of nesting entered with [`Cursor::descend`] and not yet left.
    depth: u32,
    max_depth: u32,
    too_deep: String,
}

/// A place in a text's tokens, to come back to when a try fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mark {
    next: usize,
    depth: u32,
}

impl<'a> Cursor<'a> {
    /// Tokenizes `text`, written in `language`, and starts at its first token.
    ///
    /// Parsers recurse at least once per level of nesting, so [`descend`](Self::descend) refuses
    /// to go deeper than `max_depth`, with the message `too_deep`: no text, however deep, can
    /// exhaust the stack.
    pub fn new(
        text: &'a str,
        language: Language,
        max_depth: u32,
        too_deep: impl Into<String>,
    ) -> Result<Self, ParseError> {
        Ok(Self {
            text,
            language,
            tokens: tokenize(text, language)?,
            next: 0,
            depth: 0,
            max_depth,
            too_deep: too_deep.into(),
        })
    }

    fn token_at(&self, ahead: usize) -> &Token {
        &self.tokens[(self.next + ahead).min(self.tokens.len() - 1)]
    }

    /// The next token, not consumed; [`Tok::Eof`] at the end.
    pub fn peek(&self) -> &Tok {
        self.peek_at(0)
    }

    /// The token `ahead` places after the next, not consumed; [`Tok::Eof`] past the end.
    pub fn peek_at(&self, ahead: usize) -> &Tok {
        &self.token_at(ahead).tok
    }

    /// The next token as written in the text (empty at the end).
    pub fn peek_text(&self) -> &'a str {
        let token = self.token_at(0);
        &self.text[token.start..token.end]
    }

    /// Where the next token starts; at the end, the end of the text as its [`Language`] places it.
    pub fn pos(&self) -> Pos {
        self.token_at(0).pos
    }

    /// Whether every token has been consumed.
    pub fn at_end(&self) -> bool {
        self.peek() == &Tok::Eof
    }

    /// Consumes the next token and returns it; at the end, stays there and returns [`Tok::Eof`].
    pub fn bump(&mut self) -> Tok {
        let tok = self.peek().clone();
        if self.next < self.tokens.len() - 1 {
            self.next += 1;
        }
        tok
    }

    /// Consumes the next token if it is `tok`, and says whether it did.
    pub fn eat(&mut self, tok: &Tok) -> bool {
        let found = self.peek() == tok;
        if found {
            self.bump();
        }
        found
    }

    /// Whether the next token is the name or keyword `word`.
    pub fn is_word(&self, word: &str) -> bool {
        matches!(self.peek(), Tok::Ident(w) if w == word)
    }

    /// Consumes the next token if it is the name or keyword `word`, and says whether it did.
    pub fn eat_word(&mut self, word: &str) -> bool {
        let found = self.is_word(word);
        if found {
            self.bump();
        }
        found
    }

    /// Consumes the next token if it is `tok`, and otherwise fails with
    /// [`unexpected(expected)`](Self::unexpected).
    pub fn expect(&mut self, tok: &Tok, expected: &str) -> Result<(), ParseError> {
        if self.eat(tok) {
            Ok(())
        } else {
            Err(self.unexpected(expected))
        }
    }

    /// The error for a next token that is not what the grammar allows: "expected `expected`,
    /// found …", at the token.
    pub fn unexpected(&self, expected: &str) -> ParseError {
        ParseError::new(self.pos(), format!("expected {expected}, found {}", self.found()))
    }

    /// How the next token reads in a message: as written, in backquotes, but for a header and the
    /// end, which are named ("the end of the text" for a program or sketch, "the end of the
    /// file" for a property file).
    pub fn found(&self) -> String {
        match (self.peek(), self.language) {
            (Tok::Eof, Language::Policy) => "the end of the text".into(),
            (Tok::Eof, Language::Property) => "the end of the file".into(),
            (Tok::Header(_), _) => "a `#!` header".into(),
            _ => format!("`{}`", self.peek_text()),
        }
    }

    /// The current place, to come back to with [`reset`](Self::reset).
    pub fn mark(&self) -> Mark {
        Mark {
            next: self.next,
            depth: self.depth,
        }
    }

    /// Back to a place marked before, at the depth of nesting it had.
    pub fn reset(&mut self, mark: Mark) {
        (self.next, self.depth) = (mark.next, mark.depth);
    }

    /// The text from the token at `mark` to the end of the last token consumed since, as written,
    /// comments and all; empty if none was.
    pub fn text_since(&self, mark: Mark) -> &'a str {
        let start = self.tokens[mark.next].start;
        let end = match self.next.checked_sub(1) {
            Some(last) if last >= mark.next => self.tokens[last].end,
            _ => start,
        };
        &self.text[start..end]
    }

    /// How many levels of nesting have been entered and not left.
    pub fn depth(&self) -> u32 {
        self.depth
    }

    /// Enters one more level of nesting; refused at the next token, with the cursor's message,
    /// past its maximum depth.
    pub fn descend(&mut self) -> Result<(), ParseError> {
        if self.depth >= self.max_depth {
            return Err(ParseError::new(self.pos(), self.too_deep.clone()));
        }
        self.depth += 1;
        Ok(())
    }

    /// Leaves the levels entered since [`depth`](Self::depth) was `depth`: after the nested
    /// part, or after a chain of operators that went one level deeper each.
    pub fn ascend_to(&mut self, depth: u32) {
        debug_assert!(depth <= self.depth, "ascending to {depth} from {}", self.depth);
        self.depth = depth;
    }
}
