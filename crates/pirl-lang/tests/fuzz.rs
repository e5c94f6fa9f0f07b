//! Fuzzing the policy and sketch parsers, and everything that runs what they accept: random
//! text, soups of the language's own tokens, the shipped programs and sketches mangled by a few
//! edits, and nestings thousands deep. Nothing may panic, overflow the stack or hang; a program
//! that parses must compile, run on histories and print back to itself.
//!
//! The test command runs a fixed budget on a fixed seed (`pirl_fuzz::budget`). To fuzz
//! longer, on fresh inputs: `PROPTEST_CASES=200000 cargo test --release -p pirl-lang --test fuzz`.
//! A failing input is kept by proptest in `fuzz.proptest-regressions` and replayed first by
//! every later run.

mod common;

use pirl_core::History;
use pirl_lang::{parse_program, CompiledExpr, HistoryBatch, Program, Scope, Sketch, Style, Workspace};
use proptest::prelude::*;

const TOKENS: &[&str] = &[
    "if",
    "then",
    "else",
    "and",
    "or",
    "not",
    "peek",
    "hd",
    "tl",
    "fold",
    "(",
    ")",
    ",",
    "+",
    "-",
    "*",
    "/",
    "<",
    ">",
    "<=",
    ">=",
    "=",
    "::=",
    "|",
    "h0",
    "h1",
    "h_TrackPos",
    "h_RPM",
    "?0",
    "?18446744073709551615",
    "?x",
    "$s",
    "@a",
    "θ3",
    "0",
    "1",
    "-1",
    "0.5",
    "1e308",
    "1e-400",
    "1.5e999",
    "2abc",
    "steer",
    "accel",
    "STEER",
    "#! env=CartPole-v1 window=5\n",
    "#! window=0\n",
    "\n",
    "start E\n",
    "max_ifs 99999999\n",
    "max_size 100000\n",
    "sensors $s = h_RPM\n",
    "E ::= ",
    "B ::= ",
];

fn token_soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(TOKENS), 0..120).prop_map(|t| t.join(" "))
}

/// A shipped program or sketch with a few edits: insertions of tokens or characters, deletions,
/// and duplicated spans.
fn mangled() -> impl Strategy<Value = String> {
    let sources: Vec<String> = common::examples()
        .into_iter()
        .map(|(_, text)| text)
        .chain([
            pirl_lang::PID_SKETCH.to_string(),
            pirl_lang::UNRESTRICTED_SKETCH.to_string(),
        ])
        .collect();
    let edit = (
        0usize..3,
        any::<prop::sample::Index>(),
        any::<prop::sample::Index>(),
        prop::sample::select(TOKENS),
    );
    (prop::sample::select(sources), prop::collection::vec(edit, 1..6)).prop_map(|(source, edits)| {
        let mut chars: Vec<char> = source.chars().collect();
        for (kind, at, len, token) in edits {
            let at = at.index(chars.len() + 1);
            match kind {
                0 => {
                    chars.splice(at..at, token.chars());
                }
                1 => {
                    let end = (at + len.index(8)).min(chars.len());
                    chars.drain(at..end);
                }
                _ => {
                    let end = (at + len.index(40)).min(chars.len());
                    let span: Vec<char> = chars[at..end].to_vec();
                    chars.splice(at..at, span);
                }
            }
        }
        chars.into_iter().collect()
    })
}

/// A pattern repeated thousands of times, around a core: nestings and chains past every limit.
fn deep() -> impl Strategy<Value = String> {
    let patterns = prop::sample::select(vec![
        ("(", ")"),
        ("-", ""),
        ("not ", ""),
        ("hd(tl(", "))"),
        ("if h0 > 0 then ", " else 0"),
        ("fold(+, ", ")"),
        ("1 + ", ""),
        ("peek((1 - ", "), -1)"),
    ]);
    (
        patterns,
        1usize..20_000,
        prop::sample::select(vec!["1", "h0", "hd(h0)", "?0"]),
    )
        .prop_map(|((open, close), n, core)| format!("{}{core}{}", open.repeat(n), close.repeat(n)))
}

/// Whatever parses is checked, compiled, run and printed back.
fn exercise(text: &str) -> Result<(), TestCaseError> {
    let _ = Sketch::parse(text).map(|sketch| sketch.templates(&["a".into(), "b".into()], 2));
    let Ok(program) = parse_program(text) else {
        return Ok(());
    };
    let printed = program.to_text(Style::Paper);
    let reparsed = parse_program(&printed);
    prop_assert_eq!(reparsed.as_ref(), Ok(&program), "{}", printed);
    let names: Vec<String> = (0..4).map(|i| format!("s{i}")).collect();
    let window = program.header.window.unwrap_or(5);
    let mut history = History::new(names.len(), window);
    history.reset(&[0.5, -1.0, 0.0, 2.0]);
    history.push(&[1e300, -0.0, 3.0, -2.5]);
    let batch = HistoryBatch::from_histories(names.len(), window, std::slice::from_ref(&history));
    run_outputs(&program, &names, window, &history, &batch);
    Ok(())
}

fn run_outputs(program: &Program, names: &[String], window: usize, history: &History, batch: &HistoryBatch) {
    for output in &program.outputs {
        let params = vec![0.25; output.body.param_count()];
        let scope = Scope {
            history,
            sensor_names: names,
            params: &params,
        };
        let _ = output.body.eval(&scope);
        if let Ok(compiled) = CompiledExpr::new(&output.body, names, window) {
            let mut out = [0.0];
            compiled.eval(batch, &params, &mut Workspace::new(), &mut out);
        }
    }
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(10000, 1))]

    #[test]
    fn arbitrary_text(text in "\\PC{0,200}") {
        exercise(&text)?;
    }

    #[test]
    fn soups_of_the_language_s_tokens(text in token_soup()) {
        exercise(&text)?;
    }

    #[test]
    fn shipped_programs_and_sketches_mangled(text in mangled()) {
        exercise(&text)?;
    }
}

proptest! {
    // Each input is up to a few hundred kilobytes: fewer cases.
    #![proptest_config(pirl_fuzz::budget(500, 20))]

    #[test]
    fn nestings_past_every_limit(text in deep()) {
        exercise(&text)?;
    }
}
