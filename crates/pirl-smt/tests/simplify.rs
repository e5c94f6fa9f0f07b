//! Simplification with conditions decided over the sensors' ranges keeps a program's actions at
//! every history within those ranges, and decides what the ranges settle.

use pirl_core::History;
use pirl_lang::{parse_program, BinOp, CmpOp, Cond, Expr, Program, Scope, SensorRef, Seq};
use pirl_smt::{decide, simplify_in_ranges, Decision, ReadingRanges};
use proptest::prelude::*;

const WINDOW: usize = 3;
/// `x` reads within [0, 2] (an engine speed, say); `y` anything.
const SENSORS: [&str; 2] = ["x", "y"];
const LOW: [f64; 2] = [0.0, f64::NEG_INFINITY];
const HIGH: [f64; 2] = [2.0, f64::INFINITY];

fn ranges(names: &[String]) -> ReadingRanges<'_> {
    ReadingRanges {
        sensors: names,
        low: &LOW,
        high: &HIGH,
        window: WINDOW,
    }
}

fn names() -> Vec<String> {
    SENSORS.iter().map(|s| s.to_string()).collect()
}

fn dyadic() -> impl Strategy<Value = f64> {
    (-24i32..=24).prop_map(|n| f64::from(n) / 8.0)
}

fn reading() -> impl Strategy<Value = Expr> {
    (0usize..2, -3i64..0).prop_map(|(s, i)| Expr::peek(Seq::Sensor(SensorRef::Name(SENSORS[s].into())), i))
}

/// `a + b * reading` against a constant: the conditions a search's sketches make.
fn comparison() -> impl Strategy<Value = Cond> {
    (
        dyadic(),
        dyadic(),
        reading(),
        prop::sample::select(vec![CmpOp::Lt, CmpOp::Le, CmpOp::Gt, CmpOp::Ge]),
        dyadic(),
    )
        .prop_map(|(a, b, r, op, c)| Cond::Cmp {
            op,
            lhs: Expr::binary(
                BinOp::Add,
                Expr::Const(a),
                Expr::binary(BinOp::Mul, Expr::Const(b), r),
            ),
            rhs: Expr::Const(c),
        })
}

fn condition() -> impl Strategy<Value = Cond> {
    comparison().prop_recursive(2, 6, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Cond::And(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Cond::Or(Box::new(a), Box::new(b))),
            inner.prop_map(|c| Cond::Not(Box::new(c))),
        ]
    })
}

fn program() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![dyadic().prop_map(Expr::Const), reading()];
    leaf.prop_recursive(2, 8, 2, |inner| {
        (condition(), inner.clone(), inner).prop_map(|(c, a, b)| Expr::If {
            cond: Box::new(c),
            then: Box::new(a),
            otherwise: Box::new(b),
        })
    })
}

/// Histories with `x` in its range (its ends included) and `y` anywhere nearby.
fn histories() -> impl Strategy<Value = Vec<History>> {
    let step = (0i32..=16, -64i32..=64).prop_map(|(x, y)| [f64::from(x) / 8.0, f64::from(y) / 8.0]);
    prop::collection::vec(prop::collection::vec(step, WINDOW), 1..30).prop_map(|rows| {
        rows.into_iter()
            .map(|steps| {
                let mut history = History::new(SENSORS.len(), WINDOW);
                history.reset(&steps[0]);
                steps[1..].iter().for_each(|s| history.push(s));
                history
            })
            .collect()
    })
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(96, 20))]

    #[test]
    fn decided_simplification_keeps_every_action_within_the_ranges(
        body in program(),
        histories in histories(),
    ) {
        let names = names();
        let simplified = simplify_in_ranges(&Program::single(body.clone()), &ranges(&names), 5_000).program;
        let short = &simplified.outputs[0].body;
        for history in &histories {
            let scope = Scope { history, sensor_names: &names, params: &[] };
            let (want, got) = (body.eval(&scope).unwrap(), short.eval(&scope).unwrap());
            prop_assert_eq!(got, want, "{} became {}", body, short);
        }
    }
}

fn cond(text: &str) -> Cond {
    match parse_program(&format!("if {text} then 1 else 0"))
        .unwrap()
        .outputs
        .remove(0)
        .body
    {
        Expr::If { cond, .. } => *cond,
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_ranges_decide_what_they_settle_and_nothing_else() {
    let names = names();
    let ranges = ranges(&names);
    let decided = |text: &str| decide(&cond(text), &ranges, 5_000).unwrap();
    assert_eq!(decided("1.25 + 1.9 * peek(h_x, -1) > 0.0"), Decision::Always);
    assert_eq!(decided("peek(h_x, -2) < -0.5"), Decision::Never);
    assert_eq!(decided("peek(h_x, -1) > 1.0"), Decision::Depends);
    assert_eq!(decided("peek(h_y, -1) > -100.0"), Decision::Depends);
    // On the range's very edge float rounding could go either way: not decided.
    assert_eq!(decided("peek(h_x, -1) >= 0.0"), Decision::Depends);
    assert_eq!(
        decided("peek(h_y, -1) > 0.0 or peek(h_y, -1) <= 0.0 + 1.0"),
        Decision::Always
    );
    // A division may be infinite where reals are not: never decided.
    assert_eq!(decided("1.0 / peek(h_x, -1) > -1.0"), Decision::Depends);
}
