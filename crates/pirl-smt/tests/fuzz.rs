//! Fuzzing the property parser and the verifier: random text, soups of the property
//! language's words, the shipped property files mangled, and nestings and ranges past every
//! limit must give a located error or a verdict, never a panic, a stack overflow or a blow-up.
//! And verification is sound against execution: over random programs, every output the
//! float64 interpreter computes on readings within the assumptions lies within the bounds the
//! verifier proves.
//!
//! The test command runs a fixed budget on a fixed seed (`pirl_fuzz::budget`). To fuzz
//! longer, on fresh inputs: `PROPTEST_CASES=100000 cargo test --release -p pirl-smt --test fuzz`.
//! A failing input is kept by proptest in `fuzz.proptest-regressions` and replayed first by
//! every later run.

use pirl_core::History;
use pirl_lang::{parse_program, Program, Scope};
use pirl_smt::{bounds, prove, Extremum, Property, Subject};
use proptest::prelude::*;
use std::path::PathBuf;

/// The paper's Aalborg program (`examples/policies/aalborg.pirl`), over TrackPos and RPM.
fn aalborg() -> Program {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/policies/aalborg.pirl");
    parse_program(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn shipped_properties() -> Vec<String> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/properties");
    let mut texts: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
        .collect();
    texts.sort();
    texts
}

const WORDS: &[&str] = &[
    "assume",
    "prove",
    "forall",
    "sum",
    "in",
    "and",
    "or",
    "not",
    "=>",
    "i",
    "j",
    ":",
    "..",
    "(",
    ")",
    "|",
    "[",
    "]",
    "+",
    "-",
    "*",
    "/",
    "<",
    "<=",
    ">",
    ">=",
    "=",
    "!=",
    "steer",
    "accel",
    "steer'",
    "STEER",
    "h_TrackPos",
    "h_RPM",
    "h0",
    "h_Nope",
    "i+1",
    "0",
    "1",
    "5",
    "6",
    "-1",
    "0.5",
    "1e308",
    "1e400",
    "1e-400",
    "9223372036854775807",
    "\n",
    "#",
    "0..5",
    "0..9223372036854775807",
];

fn soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(WORDS), 0..60).prop_map(|w| w.join(" "))
}

fn mangled() -> impl Strategy<Value = String> {
    let edit = (
        0usize..2,
        any::<prop::sample::Index>(),
        prop::sample::select(WORDS),
    );
    (
        prop::sample::select(shipped_properties()),
        prop::collection::vec(edit, 1..5),
    )
        .prop_map(|(text, edits)| {
            let mut words: Vec<String> = text.split(' ').map(str::to_string).collect();
            for (kind, at, word) in edits {
                let i = at.index(words.len() + 1);
                if kind == 0 || i == words.len() {
                    words.insert(i, word.to_string());
                } else {
                    words[i] = word.to_string();
                }
            }
            words.join(" ")
        })
}

fn deep() -> impl Strategy<Value = String> {
    let patterns = prop::sample::select(vec![
        ("(", ")", ""),
        ("|", "|", ""),
        ("-", "", ""),
        ("not ", "", ""),
        ("", "", " + steer"),
        ("", "", " and steer < 1"),
        ("", "", " => steer < 1"),
        ("sum i in 0..3: ", "", ""),
        ("forall i in 0..10: ", "", ""),
    ]);
    (patterns, 1usize..30_000).prop_map(|((open, close, chain), n)| {
        format!(
            "prove {}steer{}{} < 1",
            open.repeat(n),
            close.repeat(n),
            chain.repeat(n)
        )
    })
}

/// A property that parses is verified against the Aalborg program, briefly.
fn exercise(text: &str) {
    let Ok(property) = Property::parse(text) else {
        return;
    };
    let program = aalborg();
    let sensors = ["TrackPos".to_string(), "RPM".to_string()];
    let subject = Subject {
        program: &program,
        sensors: &sensors,
        window: 5,
    };
    let _ = prove(&subject, &property, 200);
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(2_000, 1))]

    #[test]
    fn arbitrary_text(text in "\\PC{0,160}") {
        exercise(&text);
    }

    #[test]
    fn soups_of_the_property_language_s_words(text in soup()) {
        exercise(&text);
    }
}

proptest! {
    // Most of these parse, and each is then verified.
    #![proptest_config(pirl_fuzz::budget(500, 4))]

    #[test]
    fn shipped_properties_mangled(text in mangled()) {
        exercise(&text);
    }
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(100, 20))]

    #[test]
    fn nestings_and_ranges_past_every_limit(text in deep()) {
        exercise(&text);
    }
}

/// Linear programs over two sensors, with `if`s: what the verifier optimises exactly.
fn linear_expr() -> impl Strategy<Value = String> {
    let constant = (-40i32..=40).prop_map(|n| format!("{}", f64::from(n) / 8.0));
    let leaf = prop_oneof![
        constant.clone(),
        (prop::sample::select(vec!["a", "b"]), 1i64..=5).prop_map(|(s, k)| format!("peek(h_{s}, -{k})")),
        prop::sample::select(vec!["a", "b"]).prop_map(|s| format!("fold(+, h_{s})")),
        Just("(peek(h_a, -2) - peek(h_a, -1))".to_string()),
    ];
    leaf.prop_recursive(4, 24, 3, move |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} + {y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} - {y})")),
            ((-16i32..=16).prop_map(|n| f64::from(n) / 4.0), inner.clone())
                .prop_map(|(c, x)| format!("{c} * {x}")),
            inner.clone().prop_map(|x| format!("-({x})")),
            (inner.clone(), -2.0..2.0f64, inner.clone(), inner)
                .prop_map(|(c, t, x, y)| format!("(if {c} > {t} then {x} else {y})")),
        ]
    })
}

/// Readings within the assumptions' box, corners included.
fn reading() -> impl Strategy<Value = f64> {
    prop_oneof![Just(-1.0), Just(1.0), Just(0.0), -1.0..=1.0f64]
}

fn within(value: f64, low: &Extremum, high: &Extremum) -> bool {
    let slack = 1e-9 * value.abs().max(1.0);
    let above = match low {
        Extremum::Attained(v) | Extremum::Approached(v) | Extremum::Bound(v) => value >= v - slack,
        Extremum::Unbounded | Extremum::Unknown => true,
    };
    let below = match high {
        Extremum::Attained(v) | Extremum::Approached(v) | Extremum::Bound(v) => value <= v + slack,
        Extremum::Unbounded | Extremum::Unknown => true,
    };
    above && below
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(100, 50))]

    #[test]
    fn verified_bounds_hold_for_what_execution_computes(
        body in linear_expr(),
        rows in prop::collection::vec(prop::collection::vec(reading(), 2), 5..12),
    ) {
        let program = parse_program(&format!("out = {body}")).unwrap();
        let sensors = ["a".to_string(), "b".to_string()];
        let subject = Subject { program: &program, sensors: &sensors, window: 5 };
        let property = Property::parse("assume forall i: -1 <= h_a[i] <= 1 and -1 <= h_b[i] <= 1").unwrap();
        let range = bounds(&subject, &property.assumptions, 5_000).unwrap().remove(0);
        let mut history = History::new(2, 5);
        history.reset(&rows[0]);
        for row in &rows[1..] {
            history.push(row);
            let scope = Scope { history: &history, sensor_names: &sensors, params: &[] };
            let out = program.outputs[0].body.eval(&scope).unwrap();
            prop_assert!(within(out, &range.low, &range.high), "{} on {:?} gives {}, outside {:?}", body, rows, out, range);
        }
    }
}
