//! MaxSMT fitting against brute force and planted templates, and symbolic execution against
//! the interpreter.

use pirl_core::{History, SplitMix64};
use pirl_lang::{parse_program, Expr, Scope};
use pirl_smt::{fit_maxsmt, symbolic, MaxSmtOptions, Target};
use z3::ast::{Ast, Real};

fn template(text: &str) -> Expr {
    parse_program(text).unwrap().outputs.remove(0).body
}

fn names() -> Vec<String> {
    vec!["x".into(), "v".into()]
}

fn constant_history(x: f64, v: f64) -> History {
    let mut h = History::new(2, 5);
    h.reset(&[x, v]);
    h
}

fn interpret(expr: &Expr, h: &History, theta: &[f64]) -> f64 {
    expr.eval(&Scope {
        history: h,
        sensor_names: &names(),
        params: theta,
    })
    .unwrap()
}

#[test]
fn maxsmt_finds_the_maximum_satisfying_threshold_found_by_brute_force() {
    // Labels no single threshold satisfies: action 1 exactly where x > 0.3, then four
    // histories flipped. The best threshold is checked against every candidate cut.
    let rule = template("if ?0 + hd(h0) > 0 then 1 else 0");
    let xs: Vec<f64> = (0..24).map(|i| f64::from(i) / 20.0 - 0.3).collect();
    let histories: Vec<History> = xs.iter().map(|&x| constant_history(x, 0.0)).collect();
    let mut actions: Vec<usize> = xs.iter().map(|&x| usize::from(x > 0.3)).collect();
    for flip in [2, 5, 17, 20] {
        actions[flip] = 1 - actions[flip];
    }
    let weights: Vec<u32> = (0..xs.len() as u32).map(|i| 1 + i % 3).collect();
    let fit = fit_maxsmt(
        &rule,
        &names(),
        &histories,
        Target::Discrete(&actions),
        Some(&weights),
        &MaxSmtOptions::default(),
    )
    .unwrap();
    assert!(fit.optimal);
    let score = |theta: f64| -> u64 {
        histories
            .iter()
            .zip(&actions)
            .zip(&weights)
            .filter(|((h, a), _)| interpret(&rule, h, &[theta]) as usize == **a)
            .map(|(_, w)| u64::from(*w))
            .sum()
    };
    // Every distinct behaviour of the rule comes from a cut between consecutive readings.
    let mut cuts: Vec<f64> = xs.windows(2).map(|w| -(w[0] + w[1]) / 2.0).collect();
    cuts.extend([-(xs[0] - 1.0), -(xs[xs.len() - 1] + 1.0)]);
    let best = cuts.iter().map(|&t| score(t)).max().unwrap();
    assert_eq!(fit.satisfied, best);
    assert_eq!(
        score(fit.theta[0]),
        best,
        "the model's θ really scores the optimum"
    );
    assert!(fit.satisfied < fit.total, "the instance is not fully satisfiable");
}

#[test]
fn maxsmt_recovers_a_planted_two_condition_rule() {
    // The appendix's MountainCar shape: if (a - x > 0) and (b - v < 0) then 0 else 2.
    let rule = template("if (?0 - hd(h0) > 0) and (?1 - hd(h1) < 0) then 0 else 2");
    let mut rng = SplitMix64::new(4);
    let histories: Vec<History> = (0..60)
        .map(|_| constant_history(rng.next_f64() * 1.8 - 1.2, rng.next_f64() * 0.14 - 0.07))
        .collect();
    let planted = [0.25, 0.0035];
    let actions: Vec<usize> = histories
        .iter()
        .map(|h| interpret(&rule, h, &planted) as usize)
        .collect();
    let fit = fit_maxsmt(
        &rule,
        &names(),
        &histories,
        Target::Discrete(&actions),
        None,
        &MaxSmtOptions::default(),
    )
    .unwrap();
    assert_eq!(fit.satisfied, fit.total);
    for (h, a) in histories.iter().zip(&actions) {
        assert_eq!(interpret(&rule, h, &fit.theta) as usize, *a);
    }
}

#[test]
fn continuous_targets_are_matched_within_the_tolerance() {
    let line = template("?0 * hd(h0) + ?1");
    let histories: Vec<History> = (0..10)
        .map(|i| constant_history(f64::from(i) / 10.0, 0.0))
        .collect();
    let values: Vec<f64> = histories
        .iter()
        .map(|h| interpret(&line, h, &[2.0, -0.5]))
        .collect();
    let target = Target::Continuous {
        values: &values,
        tolerance: 1e-6,
    };
    let fit = fit_maxsmt(
        &line,
        &names(),
        &histories,
        target,
        None,
        &MaxSmtOptions::default(),
    )
    .unwrap();
    assert_eq!(fit.satisfied, 10);
    assert!(
        (fit.theta[0] - 2.0).abs() < 1e-4 && (fit.theta[1] + 0.5).abs() < 1e-4,
        "{:?}",
        fit.theta
    );
}

#[test]
fn symbolic_execution_agrees_with_the_interpreter() {
    let expr = template(
        "if (fold(+, h0) - hd(h1) > ?0) or not (peek(h1, -2) < 0.5) then ?1 * peek((0.44 - h0), -1) + 0.01 * fold(+, tl(h1)) else -(?1) / 3.0",
    );
    let mut rng = SplitMix64::new(1);
    for _ in 0..30 {
        let mut h = History::new(2, 5);
        h.reset(&[rng.next_f64(), rng.next_f64()]);
        for _ in 0..4 {
            h.push(&[rng.next_f64(), rng.next_f64()]);
        }
        let theta = [rng.next_f64() - 0.5, rng.next_f64() * 4.0 - 2.0];
        let params: Vec<Real> = theta
            .iter()
            .map(|&t| Real::from_rational_str(&format!("{}", (t * 1e6).round() as i64), "1000000").unwrap())
            .collect();
        let rounded: Vec<f64> = theta.iter().map(|t| (t * 1e6).round() / 1e6).collect();
        let value = symbolic(&expr, &h, &names(), &params)
            .unwrap()
            .simplify()
            .approx_f64();
        let expected = interpret(&expr, &h, &rounded);
        assert!(
            (value - expected).abs() < 1e-9 * (1.0 + expected.abs()),
            "{value} vs {expected}"
        );
    }
}
