//! Bad programs get an error that says where (line:col) and what was expected.

use pirl_lang::parse_program;

#[test]
fn errors_say_where_and_what() {
    let cases = [
        ("if h0 > 0 then 1", "1:17", "expected `else`"),
        ("hd(h_RPM", "1:9", "expected `)`"),
        ("h_RPM + 1", "1:1", "this is a sequence, not a number"),
        ("hd(3.0)", "1:4", "expected a sequence"),
        ("peek(h0, x)", "1:10", "whole-number index"),
        ("fold(*, h0)", "1:6", "only `fold(+, …)`"),
        ("foo + 1", "1:1", "unknown name `foo`"),
        ("if 1 < 2 < 3 then 0 else 1", "1:10", "comparisons do not chain"),
        (
            "steer = hd(h0)\naccel = hd(h1) +\n",
            "3:1",
            "expected an expression",
        ),
        ("#! window=0\nhd(h0)", "1:4", "window must be a whole number"),
        ("#! speed=3\nhd(h0)", "1:4", "unknown header key `speed`"),
        ("hd(h0)\n#! env=x", "2:1", "must be the first line"),
        (
            "steer = 1.0\nsteer = 2.0",
            "2:1",
            "output `steer` is defined twice",
        ),
        (
            "steer = 0.1\naccel = 1\nSTEER = -0.5",
            "3:1",
            "output `STEER` is defined twice",
        ),
        (
            "if hd(h0) > ?18446744073709551615 then 1 else 0",
            "1:13",
            "parameter index `18446744073709551615` is too large",
        ),
        ("?100000 + 1", "1:1", "indices run below 100000"),
        ("", "1:1", "the text has none"),
        ("1 == 2", "1:3", "`==` is not part of the language"),
        ("hd(h0) hd(h1)", "1:8", "expected an operator or the end"),
        ("if hd(h0) then 1 else 0", "1:4", "expected a condition"),
        ("if 1 > 0 and 2.0 then 1 else 0", "1:14", "expected a condition"),
        ("?x + 1", "1:1", "belongs in a sketch"),
        ("1.5e999", "1:1", "too large"),
        ("2abc", "1:1", "cannot start with a digit"),
        (
            "steer = hd(h0) < 1",
            "1:9",
            "a condition cannot stand where a number is expected",
        ),
    ];
    for (text, at, message) in cases {
        let error = parse_program(text).expect_err(text);
        assert_eq!(error.pos.to_string(), at, "{text:?}: {error}");
        assert!(error.message.contains(message), "{text:?}: {error}");
    }
}

#[test]
fn deep_nesting_is_refused_not_a_crash() {
    let deep = format!("{}1.0{}", "(".repeat(10_000), ")".repeat(10_000));
    assert!(parse_program(&deep).unwrap_err().message.contains("nested"));
    let negations = format!("{}hd(h0)", "-".repeat(10_000));
    assert!(parse_program(&negations).is_err());
    let long_sum = vec!["hd(h0)"; 5_000].join(" + ");
    assert!(parse_program(&long_sum).unwrap_err().message.contains("nested"));
    let fine = vec!["hd(h0)"; 40].join(" + ");
    assert!(parse_program(&fine).is_ok());
}
