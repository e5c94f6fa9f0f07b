//! The one front end of the policy and property languages: the lexer reads what the two share
//! the same way in both, keeps each language's alphabet to itself, places every token by line,
//! column and byte span, and never panics; the cursor says what it found where.

use pirl_lang::cursor::Cursor;
use pirl_lang::lex::{tokenize, Language, Tok, Token, MAX_WORD};
use pirl_lang::{parse_program, Pos};
use proptest::prelude::*;

fn toks(text: &str, language: Language) -> Vec<Tok> {
    let tokens = tokenize(text, language).unwrap_or_else(|e| panic!("{text:?}: {e}"));
    tokens.into_iter().map(|t| t.tok).collect()
}

fn error(text: &str, language: Language) -> String {
    tokenize(text, language).unwrap_err().to_string()
}

fn number(value: f64, int: Option<u64>) -> Tok {
    Tok::Number { value, int }
}

fn ident(name: &str) -> Tok {
    Tok::Ident(name.into())
}

#[test]
fn what_the_languages_share_lexes_the_same_in_both() {
    let snippet = "(h_RPM - 0.5) * 2 <= 3 + x / 1e-3 # a comment, with ±\n  | y >= .25 | = 7 > z";
    let program = tokenize(snippet, Language::Policy).unwrap();
    let property = tokenize(snippet, Language::Property).unwrap();
    assert_eq!(program, property);
    let expected = [
        Tok::LParen,
        ident("h_RPM"),
        Tok::Minus,
        number(0.5, None),
        Tok::RParen,
        Tok::Star,
        number(2.0, Some(2)),
        Tok::Le,
        number(3.0, Some(3)),
        Tok::Plus,
        ident("x"),
        Tok::Slash,
        number(1e-3, None),
        Tok::Bar,
        ident("y"),
        Tok::Ge,
        number(0.25, None),
        Tok::Bar,
        Tok::Assign,
        number(7.0, Some(7)),
        Tok::Gt,
        ident("z"),
        Tok::Eof,
    ];
    assert_eq!(program.into_iter().map(|t| t.tok).collect::<Vec<_>>(), expected);
}

#[test]
fn each_language_keeps_its_alphabet_and_refuses_the_other_s_where_it_stands() {
    use Language::{Policy, Property};
    assert_eq!(
        toks("h_x[i] : a != b => c' == 0..5", Property),
        [
            ident("h_x"),
            Tok::LBracket,
            ident("i"),
            Tok::RBracket,
            Tok::Colon,
            ident("a"),
            Tok::NotEq,
            ident("b"),
            Tok::Implies,
            Tok::Primed("c".into()),
            Tok::EqEq,
            number(0.0, Some(0)),
            Tok::DotDot,
            number(5.0, Some(5)),
            Tok::Eof,
        ]
    );
    assert_eq!(
        toks("E ::= ?gain, ?3 θ4 $s @a", Policy),
        [
            ident("E"),
            Tok::Defines,
            Tok::HoleName("gain".into()),
            Tok::Comma,
            Tok::ParamIndex(3),
            Tok::ParamIndex(4),
            Tok::SensorVar("s".into()),
            Tok::ActionVar("a".into()),
            Tok::Eof,
        ]
    );
    for (text, message) in [
        ("h0[1]", "1:3: unexpected character `[`"),
        ("steer' = 1", "1:6: unexpected character `'`"),
        ("a != b", "1:3: unexpected character `!`"),
        ("E : 1", "1:3: unexpected character `:`"),
        ("1..5", "1:2: unexpected character `.`"),
        (
            "1 == 2",
            "1:3: `==` is not part of the language: compare with `<=` and `>=`",
        ),
    ] {
        assert_eq!(error(text, Policy), message, "{text}");
    }
    for (text, message) in [
        ("a, b", "1:2: unexpected character `,`"),
        ("x < ?gain", "1:5: unexpected character `?`"),
        ("$s", "1:1: unexpected character `$`"),
        ("θ3 < 1", "1:1: unexpected character `θ`"),
    ] {
        assert_eq!(error(text, Property), message, "{text}");
    }
    // `=>` is an arrow only where the language has one; a sketch's `::=` is not a property's `:`.
    assert_eq!(toks("=>", Policy), [Tok::Assign, Tok::Gt, Tok::Eof]);
    assert_eq!(
        toks("::=", Property),
        [Tok::Colon, Tok::Colon, Tok::Assign, Tok::Eof]
    );
}

#[test]
fn a_header_opens_a_program_and_is_a_comment_in_a_property() {
    let header = Tok::Header(" env=CartPole-v1 window=5".into());
    assert_eq!(
        toks("#! env=CartPole-v1 window=5\nhd(h0)", Language::Policy)[0],
        header
    );
    assert_eq!(
        error("hd(h0)\n#! env=x", Language::Policy),
        "2:1: a `#!` header must be the first line"
    );
    assert_eq!(
        toks("#! a shebang-like comment\nx #! and another", Language::Property),
        [ident("x"), Tok::Eof]
    );
}

#[test]
fn numbers_are_read_alike_with_the_limits_of_both() {
    use Language::{Policy, Property};
    for language in [Policy, Property] {
        assert_eq!(
            toks("12 1.5 .5 1. 2e3 1E-2", language),
            [
                number(12.0, Some(12)),
                number(1.5, None),
                number(0.5, None),
                number(1.0, None),
                number(2000.0, None),
                number(0.01, None),
                Tok::Eof,
            ]
        );
        // Below the least float, 0 is nearest: kept. Past the largest, refused.
        assert_eq!(toks("1e-400", language), [number(0.0, None), Tok::Eof]);
        assert_eq!(
            error("x + 1e400", language),
            "1:5: `1e400` is too large for a 64-bit float"
        );
        assert_eq!(
            error("2abc", language),
            "1:1: a name cannot start with a digit: `2a`"
        );
        let long = "1".repeat(MAX_WORD + 1);
        assert!(error(&long, language).ends_with("longer than 256 characters"));
        assert!(error(&"x".repeat(MAX_WORD + 1), language).ends_with("longer than 256 characters"));
        assert_eq!(toks(&"x".repeat(MAX_WORD), language).len(), 2);
    }
    // A whole number past u64 is a float in a program; in a property, where any whole number
    // may bound a range, one past i64 is refused.
    assert_eq!(
        toks("99999999999999999999", Policy),
        [number(1e20, None), Tok::Eof]
    );
    assert_eq!(
        toks("9223372036854775807", Property),
        [number(i64::MAX as f64, Some(i64::MAX as u64)), Tok::Eof]
    );
    assert_eq!(
        error("x < 9223372036854775808", Property),
        "1:5: `9223372036854775808` is too large"
    );
    assert_eq!(
        error("?100000", Policy),
        "1:1: parameter index `100000` is too large: indices run below 100000"
    );
}

#[test]
fn tokens_know_their_line_column_and_span_and_the_end_is_each_language_s() {
    let text = "# ±\n  steer =\thd(h_RPM)\r\n\nθ3";
    let tokens = tokenize(text, Language::Policy).unwrap();
    let placed: Vec<(&str, String)> = tokens
        .iter()
        .map(|t| (&text[t.start..t.end], t.pos.to_string()))
        .collect();
    assert_eq!(
        placed,
        [
            ("steer", "2:3".to_string()),
            ("=", "2:9".into()),
            ("hd", "2:11".into()),
            ("(", "2:13".into()),
            ("h_RPM", "2:14".into()),
            (")", "2:19".into()),
            ("θ3", "4:1".into()),
            ("", "4:3".into()),
        ]
    );
    // A program's text ends just past its last character; a property file's at the end of its
    // last line, where a statement left unfinished stops.
    let eof = |text: &str, language| tokenize(text, language).unwrap().last().unwrap().pos;
    assert_eq!(eof("prove x <\n", Language::Policy), Pos { line: 2, col: 1 });
    assert_eq!(eof("prove x <\n", Language::Property), Pos { line: 1, col: 10 });
    assert_eq!(eof("", Language::Property), Pos { line: 1, col: 1 });
}

#[test]
fn the_end_of_a_program_is_where_its_text_stops() {
    // As the command line reports it for a file ending in a newline.
    let error = parse_program("# a comment\nif hd(h0) > 0 then 1\n").unwrap_err();
    assert_eq!(
        error.to_string(),
        "3:1: expected `else`, found the end of the text"
    );
}

#[test]
fn the_cursor_says_what_it_found_where_and_bounds_the_nesting() {
    let mut cursor = Cursor::new("a <= 2.50 # note\n  and", Language::Property, 2, "too deep").unwrap();
    let start = cursor.mark();
    assert!(cursor.eat_word("a") && !cursor.eat_word("a"));
    assert!(cursor.eat(&Tok::Le));
    assert_eq!(
        cursor.unexpected("a name").to_string(),
        "1:6: expected a name, found `2.50`"
    );
    cursor.bump();
    assert!(cursor.is_word("and"));
    cursor.bump();
    assert_eq!(cursor.text_since(start), "a <= 2.50 # note\n  and");
    assert!(cursor.at_end());
    assert_eq!(cursor.bump(), Tok::Eof, "the end is where the cursor stays");
    assert_eq!(
        cursor.expect(&Tok::RParen, "`)`").unwrap_err().to_string(),
        "2:6: expected `)`, found the end of the file"
    );
    cursor.descend().unwrap();
    let depth = cursor.depth();
    cursor.descend().unwrap();
    assert_eq!(cursor.descend().unwrap_err().to_string(), "2:6: too deep");
    cursor.ascend_to(depth);
    assert_eq!(cursor.depth(), 1);
    cursor.reset(start);
    assert_eq!((cursor.depth(), cursor.peek()), (0, &ident("a")));
    assert_eq!(cursor.text_since(start), "", "nothing consumed since");

    let cursor = Cursor::new("", Language::Policy, 2, "too deep").unwrap();
    assert_eq!(cursor.found(), "the end of the text");
    let cursor = Cursor::new("#! window=5", Language::Policy, 2, "too deep").unwrap();
    assert_eq!(cursor.found(), "a `#!` header");
}

/// What a successful tokenization promises: tokens in order without overlap, each span on
/// character boundaries and placed at the line and column its start offset has, and one end.
fn check_placement(text: &str, tokens: &[Token]) -> Result<(), TestCaseError> {
    let (last, body) = tokens.split_last().unwrap();
    prop_assert_eq!(&last.tok, &Tok::Eof);
    prop_assert_eq!((last.start, last.end), (text.len(), text.len()));
    let mut previous_end = 0;
    for token in body {
        prop_assert!(previous_end <= token.start && token.start < token.end);
        prop_assert!(text.is_char_boundary(token.start) && text.is_char_boundary(token.end));
        let before = &text[..token.start];
        let line = before.matches('\n').count() + 1;
        let col = before.rsplit('\n').next().unwrap().chars().count() + 1;
        prop_assert_eq!(
            token.pos,
            Pos {
                line: line as u32,
                col: col as u32
            }
        );
        previous_end = token.end;
    }
    Ok(())
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(10_000, 1))]

    #[test]
    fn any_text_is_tokenized_or_refused_never_a_panic(text in "\\PC{0,200}") {
        for language in [Language::Policy, Language::Property] {
            if let Ok(tokens) = tokenize(&text, language) {
                check_placement(&text, &tokens)?;
            }
        }
    }

    #[test]
    fn texts_of_the_alphabets_are_placed_right(
        text in "([a-z_0-9.e' ]|[-+*/|<>=!:,()\\[\\]?$@#θ±\t\r\n]){0,80}",
    ) {
        for language in [Language::Policy, Language::Property] {
            if let Ok(tokens) = tokenize(&text, language) {
                check_placement(&text, &tokens)?;
            }
        }
    }
}
