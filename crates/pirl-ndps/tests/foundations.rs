//! Labelled histories from a trained oracle, and the fitters recovering planted templates.

mod common;

use pirl_core::{Action, EnvFactory, History, SplitMix64};
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{parse_program, CompiledExpr, HistoryBatch, ProgramPolicy, Workspace};
use pirl_ndps::{
    discrete_distance, least_squares, linear_params, BayesConfig, BayesFitter, FitProblem, Fitter,
    HistoryError, LabelledHistories, Labels, MaxSmtFitter, MaxSmtOptions, Weighting,
};

fn template(text: &str) -> pirl_lang::Expr {
    parse_program(text).unwrap().outputs.remove(0).body
}

#[test]
fn the_pid_gains_are_linear_and_the_target_is_not() {
    let pid = template(
        "?0 * peek((?1 - h_TrackPos), -1) + ?2 * fold(+, (?1 - h_TrackPos)) + ?3 * (peek(h_TrackPos, -2) - peek(h_TrackPos, -1))",
    );
    assert_eq!(linear_params(&pid), vec![0, 2, 3]);
    let conditional =
        template("if ?0 + ?1 * hd(h_RPM) > 0 then ?2 * hd(h_RPM) + ?3 else -?4 * fold(+, h_RPM)");
    assert_eq!(linear_params(&conditional), vec![2, 3, 4]);
    assert_eq!(
        linear_params(&template("?0 * ?1 * hd(h_RPM)")),
        Vec::<usize>::new()
    );
}

#[test]
fn least_squares_recovers_planted_gains_exactly() {
    let names = vec!["TrackPos".to_string(), "RPM".to_string()];
    let pid = template(
        "?0 * peek((?1 - h_TrackPos), -1) + ?2 * fold(+, (?1 - h_TrackPos)) + ?3 * (peek(h_TrackPos, -2) - peek(h_TrackPos, -1))",
    );
    let compiled = CompiledExpr::new(&pid, &names, 5).unwrap();
    let mut rng = SplitMix64::new(2);
    let histories: Vec<History> = (0..300)
        .map(|_| {
            let mut h = History::new(2, 5);
            h.reset(&[rng.next_f64() * 2.0 - 1.0, rng.next_f64()]);
            for _ in 0..4 {
                h.push(&[rng.next_f64() * 2.0 - 1.0, rng.next_f64()]);
            }
            h
        })
        .collect();
    let batch = HistoryBatch::from_histories(2, 5, &histories);
    let planted = [0.97, 0.1, 0.05, 49.98];
    let mut workspace = Workspace::new();
    let mut targets = vec![0.0; batch.len()];
    compiled.eval(&batch, &planted, &mut workspace, &mut targets);
    // The target (?1) is held at its planted value; the gains start far off.
    let start = [5.0, 0.1, -3.0, 0.0];
    let fitted = least_squares(
        &compiled,
        &batch,
        &targets,
        &start,
        &linear_params(&pid),
        0.0,
        None,
        &mut workspace,
    );
    for (got, want) in fitted.iter().zip(planted) {
        assert!((got - want).abs() < 1e-8, "{fitted:?}");
    }
}

#[test]
fn least_squares_recovers_gains_that_saturate_a_clipped_output() {
    // A proportional controller of gain 4 on a reading in -1..1, clipped to -1..1 as an
    // environment clips it: half the labels sit at an end of the range.
    let names = vec!["TrackPos".to_string()];
    let p = template("?0 * peek(h_TrackPos, -1) + ?1");
    let compiled = CompiledExpr::new(&p, &names, 5).unwrap();
    let mut rng = SplitMix64::new(3);
    let histories: Vec<History> = (0..400)
        .map(|_| {
            let mut h = History::new(1, 5);
            h.reset(&[rng.next_f64() * 2.0 - 1.0]);
            h
        })
        .collect();
    let batch = HistoryBatch::from_histories(1, 5, &histories);
    let planted = [4.0, 0.2];
    let mut workspace = Workspace::new();
    let mut outputs = vec![0.0; batch.len()];
    compiled.eval(&batch, &planted, &mut workspace, &mut outputs);
    let saturated = outputs.iter().filter(|t| t.abs() >= 1.0).count();
    assert!(saturated > 150, "{saturated} of 400 labels saturate");
    let fit = |targets: &[f64], range| {
        least_squares(
            &compiled,
            &batch,
            targets,
            &[0.0, 0.0],
            &[0, 1],
            0.0,
            range,
            &mut Workspace::new(),
        )
    };
    let clipped: Vec<f64> = outputs.iter().map(|t| t.clamp(-1.0, 1.0)).collect();
    // Unclipped, the saturated labels pull the gain down to what fits a straight line through
    // the clipped ones.
    let unclipped = fit(&clipped, None);
    assert!(unclipped[0] < 2.0, "{unclipped:?}");
    let fitted = fit(&clipped, Some((-1.0, 1.0)));
    for (got, want) in fitted.iter().zip(planted) {
        assert!((got - want).abs() < 1e-8, "{fitted:?}");
    }
    // A range open above clips only below, and no label comes near its top.
    let floored: Vec<f64> = outputs.iter().map(|t| t.max(0.0)).collect();
    let fitted = fit(&floored, Some((0.0, f64::INFINITY)));
    for (got, want) in fitted.iter().zip(planted) {
        assert!((got - want).abs() < 1e-8, "{fitted:?}");
    }
}

#[test]
fn histories_come_from_the_oracle_and_then_from_the_program() {
    let mut oracle = common::cartpole_oracle(3_000, "foundations");
    let spec = EnvSpec::new("CartPole-v0", &EnvOptions::default()).unwrap();

    let mut set = LabelledHistories::new(&spec, 5, 10_000);
    set.create(&spec, &mut oracle, 3, 1).unwrap();
    let from_oracle = set.len();
    assert!(from_oracle >= 3 && set.batch.len() == from_oracle);
    // The oracle agrees with itself everywhere.
    let Labels::Discrete { actions, q, .. } = &set.labels else {
        panic!("CartPole is discrete")
    };
    let labels: Vec<f64> = actions.iter().map(|&a| a as f64).collect();
    assert_eq!(discrete_distance(&labels, &set.labels, Weighting::Uniform), 0.0);
    assert_eq!(
        q.as_ref().map(Vec::len),
        Some(2 * from_oracle),
        "Q-values kept for weighting"
    );

    // A program's own visits are added, labelled by the oracle.
    let program = parse_program("if fold(+, h0) - hd(h3) > 0 then 0 else 1").unwrap();
    let env = spec.make();
    let mut policy = ProgramPolicy::new(&program, env.observation_space(), env.action_space()).unwrap();
    set.update(&spec, &mut policy, &mut oracle, 2, 9).unwrap();
    assert!(set.len() > from_oracle);

    // The set stays within its capacity, keeping the newest.
    let mut small = LabelledHistories::new(&spec, 5, 50);
    small.create(&spec, &mut oracle, 3, 1).unwrap();
    assert_eq!(small.len(), 50.min(from_oracle));
    assert_eq!(small.batch.len(), small.len());
}

fn random_histories(n: usize, seed: u64) -> Vec<History> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            let mut h = History::new(2, 5);
            h.reset(&[rng.next_f64() * 2.0 - 1.0, rng.next_f64()]);
            for _ in 0..4 {
                h.push(&[rng.next_f64() * 2.0 - 1.0, rng.next_f64()]);
            }
            h
        })
        .collect()
}

fn outputs_of(expr: &pirl_lang::Expr, histories: &[History], theta: &[f64]) -> Vec<f64> {
    let names = vec!["TrackPos".to_string(), "RPM".to_string()];
    let compiled = CompiledExpr::new(expr, &names, 5).unwrap();
    let batch = HistoryBatch::from_histories(2, 5, histories);
    let mut out = vec![0.0; batch.len()];
    compiled.eval(&batch, theta, &mut Workspace::new(), &mut out);
    out
}

/// Bayesian optimisation of a PID template over TrackPos and RPM whose parameter 1 is its
/// target (searched in -1..1) and whose others are gains (in -100..100), from zeros.
fn fit_gains_and_target(pid: &pirl_lang::Expr, set: &LabelledHistories) -> pirl_ndps::Fit {
    let names = ["TrackPos".to_string(), "RPM".to_string()];
    let params = pid.param_count();
    let mut low = vec![-100.0; params];
    let mut high = vec![100.0; params];
    (low[1], high[1]) = (-1.0, 1.0);
    let problem = FitProblem {
        template: pid,
        sensors: &names,
        set,
        start: &vec![0.0; params],
        low: &low,
        high: &high,
        bound: 100.0,
        output: 0,
        weighting: Weighting::Uniform,
        ridge: 0.0,
        seed: 0,
    };
    BayesFitter(BayesConfig::default()).fit(&problem).unwrap()
}

#[test]
fn bayesian_optimisation_with_least_squares_recovers_a_planted_pid_controller() {
    let pid = template(
        "?0 * peek((?1 - h_RPM), -1) + ?2 * fold(+, (?1 - h_RPM)) + ?3 * (peek(h_RPM, -2) - peek(h_RPM, -1))",
    );
    let histories = random_histories(400, 5);
    let planted = [3.97, 0.44, 0.01, 48.79];
    let labels = Labels::Continuous {
        outputs: vec![outputs_of(&pid, &histories, &planted)],
    };
    let set = LabelledHistories::from_labelled(histories, labels, 10_000).unwrap();
    let found = fit_gains_and_target(&pid, &set);
    // Only the target is searched; the gains follow exactly from it.
    assert!((found.theta[1] - 0.44).abs() < 1e-3, "{found:?}");
    for (got, want) in found.theta.iter().zip(planted) {
        assert!((got - want).abs() < 0.05 * want.abs().max(1.0), "{found:?}");
    }
    assert!(found.distance / 400.0 < 1e-2, "{found:?}");
}

#[test]
fn a_pid_controller_that_saturates_its_clipped_output_is_recovered() {
    let pid = template("?0 * peek((?1 - h_RPM), -1) + ?2 * (peek(h_RPM, -2) - peek(h_RPM, -1))");
    let histories = random_histories(400, 6);
    let planted = [6.0, 0.5, 20.0];
    let clipped: Vec<f64> = outputs_of(&pid, &histories, &planted)
        .iter()
        .map(|o| o.clamp(-1.0, 1.0))
        .collect();
    assert!(clipped.iter().filter(|o| o.abs() == 1.0).count() > 100);
    let labels = Labels::Continuous {
        outputs: vec![clipped],
    };
    let set = LabelledHistories::from_labelled(histories, labels, 10_000)
        .unwrap()
        .with_output_ranges(vec![(-1.0, 1.0)])
        .unwrap();
    assert_eq!(set.output_range(0), Some((-1.0, 1.0)));
    let found = fit_gains_and_target(&pid, &set);
    for (got, want) in found.theta.iter().zip(planted) {
        assert!((got - want).abs() < 0.05 * want.abs(), "{found:?}");
    }
    assert!(found.distance / 400.0 < 1e-2, "{found:?}");
    // A range must be one per output, and not empty.
    assert!(set.clone().with_output_ranges(vec![(1.0, -1.0)]).is_none());
    assert!(set.with_output_ranges(Vec::new()).is_none());
}

#[test]
fn a_set_for_an_environment_knows_its_continuous_action_ranges() {
    let spec = EnvSpec::new("Pendulum-v1", &EnvOptions::default()).unwrap();
    let set = LabelledHistories::new(&spec, 5, 100);
    assert_eq!(set.output_range(0), Some((-2.0, 2.0)));
    let cartpole = EnvSpec::new("CartPole-v1", &EnvOptions::default()).unwrap();
    assert_eq!(LabelledHistories::new(&cartpole, 5, 100).output_range(0), None);
}

/// A rule `if 0.3 - hd(h_TrackPos) > 0 then 1 else 0` as a template, and a set labelled by it.
fn planted_rule() -> (pirl_lang::Expr, LabelledHistories) {
    let rule = template("if ?0 + ?1 * hd(h_TrackPos) > 0 then 1 else 0");
    let histories = random_histories(300, 8);
    let actions: Vec<usize> = outputs_of(&rule, &histories, &[0.3, -1.0])
        .iter()
        .map(|&a| a as usize)
        .collect();
    let labels = Labels::Discrete {
        actions,
        q: None,
        n: 2,
    };
    (
        rule,
        LabelledHistories::from_labelled(histories, labels, 10_000).unwrap(),
    )
}

const RULE_SENSORS: [&str; 2] = ["TrackPos", "RPM"];

/// Fits the planted rule with `fitter` from `start`, θ within ±1 and ±2.
fn fit_rule(
    fitter: &dyn Fitter,
    rule: &pirl_lang::Expr,
    set: &LabelledHistories,
    start: &[f64],
) -> pirl_ndps::Fit {
    let sensors = RULE_SENSORS.map(String::from);
    fitter
        .fit(&FitProblem {
            template: rule,
            sensors: &sensors,
            set,
            start,
            low: &[-1.0, -2.0],
            high: &[1.0, 2.0],
            bound: 2.0,
            output: 0,
            weighting: Weighting::Uniform,
            ridge: 0.0,
            seed: 0,
        })
        .unwrap()
}

#[test]
fn bayesian_optimisation_reproduces_a_planted_decision_rule() {
    let (rule, set) = planted_rule();
    let found = fit_rule(&BayesFitter(BayesConfig::default()), &rule, &set, &[0.0, 1.0]);
    // Any θ with the same threshold -θ0/θ1 (and sign) reproduces the rule; a handful of the
    // 300 histories may sit between a near-equivalent threshold and the planted one.
    assert!(found.distance <= 3.0, "{found:?}");
    assert!(found.theta[1] < 0.0, "{found:?}");
}

#[test]
fn maxsmt_reproduces_the_planted_decision_rule_exactly() {
    let (rule, set) = planted_rule();
    let maxsmt = MaxSmtFitter {
        options: MaxSmtOptions::default(),
        max_histories: 300,
        tolerance: 0.0,
    };
    let found = fit_rule(&maxsmt, &rule, &set, &[0.0, 1.0]);
    assert_eq!(found.distance, 0.0, "{found:?}");
}

#[test]
fn a_maxsmt_fit_on_a_coarse_subsample_keeps_a_better_start() {
    let (rule, set) = planted_rule();
    // Three histories cannot pin the threshold down; the planted θ, given as the start, can.
    let maxsmt = MaxSmtFitter {
        options: MaxSmtOptions::default(),
        max_histories: 3,
        tolerance: 0.0,
    };
    let found = fit_rule(&maxsmt, &rule, &set, &[0.3, -1.0]);
    assert_eq!(found.distance, 0.0, "{found:?}");
}

#[test]
fn each_weight_is_scaled_by_the_spread_of_the_reading_it_multiplies() {
    let histories: Vec<History> = (0..4)
        .map(|i| {
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            let mut h = History::new(2, 5);
            h.reset(&[2.0 * sign, 0.05 * sign]);
            h
        })
        .collect();
    let labels = Labels::Discrete {
        actions: vec![0, 1, 0, 1],
        q: None,
        n: 2,
    };
    let set = LabelledHistories::from_labelled(histories, labels, 10).unwrap();
    let rule = template("if ?0 + ?1 * hd(h_TrackPos) + hd(h_RPM) * ?2 > 0 then 1 else 0");
    let names = ["TrackPos".to_string(), "RPM".to_string()];
    let scales = pirl_ndps::parameter_scales(&rule, &names, &set).unwrap();
    assert_eq!(scales.len(), 3);
    assert_eq!(scales[0], 1.0, "a bias multiplies nothing");
    assert!(
        (scales[1] - 0.5).abs() < 1e-12 && (scales[2] - 20.0).abs() < 1e-9,
        "{scales:?}"
    );
}

#[test]
fn an_oracle_outside_the_action_space_is_refused_not_a_panic() {
    let spec = EnvSpec::new("CartPole-v0", &EnvOptions::default()).unwrap();
    let mut set = LabelledHistories::new(&spec, 5, 1_000);
    let mut program = ProgramPolicy::new(
        &parse_program("0").unwrap(),
        spec.make().observation_space(),
        spec.make().action_space(),
    )
    .unwrap();
    let mut third_action = |_: &History| Action::Discrete(2);
    let refused = set.update(&spec, &mut program, &mut third_action, 1, 0);
    assert!(
        matches!(refused, Err(HistoryError::OracleAction { .. })),
        "{refused:?}"
    );
    let mut continuous = |_: &History| Action::Continuous(vec![0.5]);
    let refused = set.update(&spec, &mut program, &mut continuous, 1, 0);
    assert!(matches!(refused, Err(HistoryError::OracleAction { .. })));
    assert!(set.is_empty(), "nothing half-labelled is kept");
    // Driving, an oracle with an action the environment refuses stops at the environment.
    assert!(set.create(&spec, &mut third_action, 1, 0).is_err());
}
