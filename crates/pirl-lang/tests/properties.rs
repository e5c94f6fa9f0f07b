//! Properties over random programs and histories: printing round-trips, the batch evaluator
//! agrees with the interpreter, simplification keeps every value, and no input makes the
//! parsers panic.

mod common;

use pirl_core::History;
use pirl_lang::{
    parse_program, simplify, BinOp, CmpOp, CompiledExpr, Cond, Expr, Fate, HistoryBatch, Program, Scope,
    SensorRef, Seq, Sketch, Style, Workspace,
};
use proptest::prelude::*;

const WINDOW: usize = 5;
const SENSORS: [&str; 3] = ["TrackPos", "RPM", "speedX"];

/// Small dyadic values, with many ties and zeros, probe the corner cases of comparisons.
fn dyadic() -> impl Strategy<Value = f64> {
    (-64i32..=64).prop_map(|n| f64::from(n) / 8.0)
}

fn sensor() -> impl Strategy<Value = SensorRef> {
    prop_oneof![
        (0usize..3).prop_map(SensorRef::Index),
        prop::sample::select(SENSORS.to_vec()).prop_map(|s| SensorRef::Name(s.to_string())),
    ]
}

fn bin_op() -> impl Strategy<Value = BinOp> {
    prop::sample::select(vec![BinOp::Add, BinOp::Sub, BinOp::Mul, BinOp::Div])
}

fn cmp_op() -> impl Strategy<Value = CmpOp> {
    prop::sample::select(vec![CmpOp::Lt, CmpOp::Le, CmpOp::Gt, CmpOp::Ge])
}

fn leaf() -> impl Strategy<Value = Expr> {
    prop_oneof![
        dyadic().prop_map(Expr::Const),
        (0usize..3).prop_map(Expr::Param),
        (sensor(), -3i64..3).prop_map(|(s, i)| Expr::peek(Seq::Sensor(s), i)),
        sensor().prop_map(|s| Expr::Fold(Seq::Sensor(s))),
    ]
}

fn seq(scalar: BoxedStrategy<Expr>) -> impl Strategy<Value = Seq> {
    sensor()
        .prop_map(Seq::Sensor)
        .prop_recursive(3, 8, 2, move |inner| {
            prop_oneof![
                inner.clone().prop_map(|s| Seq::Tail(Box::new(s))),
                (bin_op(), scalar.clone(), inner, any::<bool>()).prop_map(|(op, c, s, left)| Seq::Map {
                    op,
                    scalar: Box::new(c),
                    seq: Box::new(s),
                    scalar_left: left,
                }),
            ]
        })
}

fn cond(expr: BoxedStrategy<Expr>) -> impl Strategy<Value = Cond> {
    (cmp_op(), expr.clone(), expr)
        .prop_map(|(op, lhs, rhs)| Cond::Cmp { op, lhs, rhs })
        .prop_recursive(2, 6, 2, |inner| {
            prop_oneof![
                (inner.clone(), inner.clone()).prop_map(|(a, b)| Cond::And(Box::new(a), Box::new(b))),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| Cond::Or(Box::new(a), Box::new(b))),
                inner.prop_map(|c| Cond::Not(Box::new(c))),
            ]
        })
}

/// Numeric expressions without action leaves.
fn expr() -> BoxedStrategy<Expr> {
    leaf()
        .prop_recursive(4, 24, 3, |inner| {
            let inner = inner.boxed();
            prop_oneof![
                (bin_op(), inner.clone(), inner.clone()).prop_map(|(op, a, b)| Expr::binary(op, a, b)),
                inner.clone().prop_map(|e| Expr::Neg(Box::new(e))),
                (seq(leaf().boxed()), -3i64..3).prop_map(|(s, i)| Expr::peek(s, i)),
                seq(inner.clone()).prop_map(Expr::Fold),
                (cond(leaf().boxed()), inner.clone(), inner).prop_map(|(c, a, b)| Expr::If {
                    cond: Box::new(c),
                    then: Box::new(a),
                    otherwise: Box::new(b),
                }),
            ]
        })
        .boxed()
}

/// Discrete policies: `if` trees over actions.
fn action_tree() -> impl Strategy<Value = Expr> {
    (0usize..4)
        .prop_map(Expr::Action)
        .prop_recursive(3, 8, 2, |inner| {
            (cond(expr()), inner.clone(), inner).prop_map(|(c, a, b)| Expr::If {
                cond: Box::new(c),
                then: Box::new(a),
                otherwise: Box::new(b),
            })
        })
}

fn histories() -> impl Strategy<Value = Vec<History>> {
    prop::collection::vec(prop::collection::vec(dyadic(), SENSORS.len() * WINDOW), 1..40).prop_map(|rows| {
        rows.into_iter()
            .map(|values| {
                let mut history = History::new(SENSORS.len(), WINDOW);
                let mut steps = values.chunks(SENSORS.len());
                history.reset(steps.next().unwrap());
                steps.for_each(|s| history.push(s));
                history
            })
            .collect()
    })
}

fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

proptest! {
    // A fixed seed under the test command, as the fuzz targets have: the suite passes or fails
    // the same way every run (`PROPTEST_CASES` draws fresh cases).
    #![proptest_config(pirl_fuzz::budget(512, 1))]

    #[test]
    fn printing_round_trips(body in prop_oneof![expr(), action_tree()], appendix in any::<bool>()) {
        let program = Program::single(body);
        let style = if appendix { Style::Appendix } else { Style::Paper };
        let text = program.to_text(style);
        let parsed = parse_program(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert_eq!(&parsed, &program, "{}", text);
        let json = serde_json::to_string(&program).unwrap();
        prop_assert_eq!(serde_json::from_str::<Program>(&json).unwrap(), program);
    }

    #[test]
    fn batch_evaluation_equals_the_interpreter(
        body in prop_oneof![expr(), action_tree()],
        histories in histories(),
        params in prop::collection::vec(dyadic(), 3),
    ) {
        let names: Vec<String> = SENSORS.iter().map(|s| s.to_string()).collect();
        let interpreted: Vec<_> = histories
            .iter()
            .map(|h| body.eval(&Scope { history: h, sensor_names: &names, params: &params }))
            .collect();
        // A program that compiles is well-formed on every history: the interpreter must then
        // succeed too and agree to the bit. (Compiling is stricter than interpreting, which
        // only looks at the branch it takes, so a program that does not compile is skipped.)
        let compiled = CompiledExpr::new(&body, &names, WINDOW);
        prop_assume!(compiled.is_ok());
        let compiled = compiled.unwrap();
        let batch = HistoryBatch::from_histories(SENSORS.len(), WINDOW, &histories);
        let mut out = vec![0.0; batch.len()];
        compiled.eval(&batch, &params, &mut Workspace::new(), &mut out);
        for (got, want) in out.iter().zip(&interpreted) {
            let want = want.clone().map_err(|e| TestCaseError::fail(format!("{e} in {body}")))?;
            prop_assert!(same(*got, want), "batch {} vs interpreter {} for {}", got, want, body);
        }
    }

    #[test]
    fn simplification_keeps_every_value_and_never_grows(
        body in prop_oneof![expr(), action_tree()],
        histories in histories(),
        params in prop::collection::vec(dyadic(), 3),
    ) {
        let names: Vec<String> = SENSORS.iter().map(|s| s.to_string()).collect();
        let program = Program::single(body.clone());
        let simplified = simplify(&program, &mut |_| Fate::Depends).program;
        let short = &simplified.outputs[0].body;
        prop_assert!(short.size() <= body.size(), "{} grew into {}", body, short);
        for history in &histories {
            let scope = Scope { history, sensor_names: &names, params: &params };
            // Simplification may drop a term that cannot run (an index outside the window
            // under a zero factor); wherever the original runs, the simplified gives its value.
            if let Ok(want) = body.eval(&scope) {
                let got = short.eval(&scope).map_err(|e| TestCaseError::fail(format!("{e} in {short}")))?;
                prop_assert!(same(got, want), "{} gives {} where {} gives {}", short, got, body, want);
            }
        }
    }

    #[test]
    fn parsers_never_panic_on_arbitrary_text(text in "\\PC{0,120}") {
        let _ = parse_program(&text);
        let _ = Sketch::parse(&text);
    }

    #[test]
    fn parsers_never_panic_on_mangled_programs(
        which in 0usize..5,
        cut in 0usize..400,
        insert in "[-+*/<>=()?$@#!,.a-z0-9 \n|:]{0,6}",
    ) {
        let examples = common::examples();
        let (_, text) = &examples[which % examples.len()];
        let chars: Vec<char> = text.chars().collect();
        let at = cut % (chars.len() + 1);
        let mangled: String = chars[..at].iter().chain(insert.chars().collect::<Vec<_>>().iter()).chain(chars[at..].iter().skip(1)).collect();
        let _ = parse_program(&mangled);
        let _ = Sketch::parse(&mangled);
    }
}

#[test]
fn one_template_under_many_thetas_equals_separate_calls() {
    let names: Vec<String> = SENSORS.iter().map(|s| s.to_string()).collect();
    let template =
        parse_program("?0 * peek((?1 - h_TrackPos), -1) + ?2 * fold(+, (?1 - h_TrackPos))").unwrap();
    let compiled = CompiledExpr::new(&template.outputs[0].body, &names, WINDOW).unwrap();
    let mut histories = Vec::new();
    for i in 0..600 {
        let mut h = History::new(3, WINDOW);
        h.reset(&[f64::from(i) / 600.0, 0.5, 1.0]);
        h.push(&[0.25, 0.5, 1.0]);
        histories.push(h);
    }
    let batch = HistoryBatch::from_histories(3, WINDOW, &histories);
    let thetas: Vec<Vec<f64>> = vec![vec![1.0, 0.0, 0.0], vec![0.5, 0.25, -1.0], vec![2.0, -0.5, 0.125]];
    let mut together = vec![0.0; thetas.len() * batch.len()];
    let mut workspace = Workspace::new();
    compiled.eval_many(
        &batch,
        thetas.iter().map(Vec::as_slice),
        &mut workspace,
        &mut together,
    );
    for (theta, chunk) in thetas.iter().zip(together.chunks(batch.len())) {
        let mut alone = vec![0.0; batch.len()];
        compiled.eval(&batch, theta, &mut workspace, &mut alone);
        assert_eq!(chunk, alone.as_slice());
    }
}
