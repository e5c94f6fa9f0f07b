//! Property files read through the language's one front end: statements keep their place and
//! text, the property language's own tokens mean what they did, and errors say where by line
//! and column, whatever the file's layout.

use pirl_lang::{BinOp, Pos, SensorRef};
use pirl_smt::{Formula, Index, Property, Relation, Term};

fn error(text: &str) -> String {
    Property::parse(text).unwrap_err().to_string()
}

#[test]
fn statements_keep_their_place_and_their_text_across_lines_and_comments() {
    let text = "# Bounds, with a ± in a comment\n\
                assume forall i in 0..5: # every reading\n    0 <= h_x[i] <= 1\n\
                prove |steer' - steer| < 0.5 and steer == 0 => h3[i+1] != -2\n";
    let property = Property::parse(text).unwrap();
    let assumption = &property.assumptions[0];
    assert_eq!(assumption.pos, Pos { line: 2, col: 1 });
    assert_eq!(
        assumption.text,
        "forall i in 0..5: # every reading 0 <= h_x[i] <= 1"
    );
    let Formula::Forall { var, range, body } = &assumption.formula else {
        panic!("{:?}", assumption.formula)
    };
    assert_eq!((var.as_str(), *range), ("i", Some((0, 5))));
    let Formula::Chain { terms, relations } = body.as_ref() else {
        panic!("{body:?}")
    };
    assert_eq!(relations, &[Relation::Le, Relation::Le]);
    assert_eq!(
        terms[1],
        Term::Reading {
            sensor: SensorRef::Name("x".into()),
            index: Index::Var {
                name: "i".into(),
                offset: 0,
                pos: Pos { line: 3, col: 14 },
            },
            pos: Pos { line: 3, col: 10 },
        }
    );

    let goal = &property.goals[0];
    assert_eq!(goal.pos, Pos { line: 4, col: 1 });
    assert_eq!(
        goal.text,
        "|steer' - steer| < 0.5 and steer == 0 => h3[i+1] != -2"
    );
    let Formula::Implies(premise, conclusion) = &goal.formula else {
        panic!("{:?}", goal.formula)
    };
    let Formula::And(change, equal) = premise.as_ref() else {
        panic!("{premise:?}")
    };
    let steer = |next, col| Term::Output {
        name: "steer".into(),
        next,
        pos: Pos { line: 4, col },
    };
    assert_eq!(
        **change,
        Formula::Chain {
            terms: vec![
                Term::Abs(Box::new(Term::Binary(
                    BinOp::Sub,
                    Box::new(steer(true, 8)),
                    Box::new(steer(false, 17)),
                ))),
                Term::Number(0.5),
            ],
            relations: vec![Relation::Lt],
        }
    );
    assert!(
        matches!(equal.as_ref(), Formula::Chain { relations, .. } if relations == &[Relation::Eq]),
        "`==` is `=`: {equal:?}"
    );
    let Formula::Chain { terms, relations } = conclusion.as_ref() else {
        panic!("{conclusion:?}")
    };
    assert_eq!(relations, &[Relation::Ne]);
    assert!(matches!(
        &terms[0],
        Term::Reading {
            sensor: SensorRef::Index(3),
            index: Index::Var { offset: 1, .. },
            ..
        }
    ));
    assert_eq!(terms[1], Term::Neg(Box::new(Term::Number(2.0))));
}

#[test]
fn a_shebang_like_first_line_is_a_comment_and_ranges_need_no_spaces() {
    let property = Property::parse("#! not a header\nprove sum i in 1..3: steer < 1").unwrap();
    assert!(matches!(
        &property.goals[0].formula,
        Formula::Chain { terms, .. } if matches!(terms[0], Term::Sum { from: 1, to: 3, .. })
    ));
}

#[test]
fn errors_say_where_by_line_and_column_whatever_the_layout() {
    let cases = [
        // The end of the file is the end of its last line, where the statement stops.
        (
            "assume forall i: 0 <= h_RPM[i] <= 1\nprove accel <\n",
            "2:14: expected a term, found the end of the file",
        ),
        (
            "prove steer <\r\n",
            "1:14: expected a term, found the end of the file",
        ),
        // Columns count characters, a tab and a `±` one each.
        (
            "# ± a comment\n\tprove |steer < 1",
            "2:15: expected `|`, found `<`",
        ),
        (
            "prove steer < 1 # ±\n  and accel ? 1",
            "2:13: unexpected character `?`",
        ),
        // What belongs to programs and sketches is refused where it stands.
        ("prove steer < 1,\n", "1:16: unexpected character `,`"),
        ("prove steer < $s", "1:15: unexpected character `$`"),
        (
            "prove steer < 1 ::= 2",
            "1:17: expected the end of the statement, found `:`",
        ),
        // A whole number is a 64-bit integer, wherever it is.
        (
            "assume forall i in 0..10: h_x[i] < 1\nprove steer < 99999999999999999999",
            "2:15: `99999999999999999999` is too large",
        ),
        (
            "prove h_x[9223372036854775808] < 1",
            "1:11: `9223372036854775808` is too large",
        ),
        (
            "prove steer < 1and",
            "1:15: a name cannot start with a digit: `1a`",
        ),
        (
            "prove forall i in 0..1.5: steer < 1",
            "1:22: expected a whole number, found `1.5`",
        ),
        (
            "prove forall i': steer < 1",
            "1:14: expected a variable after `forall`, found `i'`",
        ),
    ];
    for (text, message) in cases {
        assert_eq!(error(text), message, "{text:?}");
    }
}
