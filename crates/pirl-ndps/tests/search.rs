//! NDPS end to end on a tiny budget: better than (or as good as) where it started, and
//! reproducible.

mod common;

use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::Sketch;
use pirl_ndps::{
    BayesConfig, BayesFitter, Fitter, Found, Iteration, MaxSmtFitter, MaxSmtOptions, MeanReturn,
    Perturbation, Phase, Runner, SearchConfig, StopReason, Tuning, Weighting, Work,
};
use pirl_neural::NeuralPolicy;
use std::ops::ControlFlow;
use std::sync::Arc;

fn config(fitter: Arc<dyn Fitter>) -> SearchConfig {
    SearchConfig {
        sketch: Sketch::classic().with_max_size(16).with_max_ifs(1),
        window: 5,
        capacity: 5_000,
        create_episodes: 3,
        update_episodes: 2,
        reward_episodes: 20,
        initial_templates: 40,
        initial_simulated: 5,
        pool_size: 20,
        simulated_per_iteration: 3,
        max_iterations: 3,
        patience: 1,
        fitter,
        weighting: Weighting::Uniform,
        bound: 2.0,
        objective: std::sync::Arc::new(MeanReturn),
        ridge: 0.0,
        perturbations: Vec::new(),
        tuning: None,
        seed: 7,
    }
}

/// A Bayesian fitter on a budget small enough for tests that watch the search, not its result.
fn quick_bayes() -> BayesFitter {
    BayesFitter(BayesConfig {
        initial: 4,
        iterations: 2,
        candidates: 50,
        seed: 0,
    })
}

fn run(oracle: &NeuralPolicy, config: &SearchConfig) -> (Found, Vec<Iteration>) {
    let spec = EnvSpec::new("CartPole-v0", &EnvOptions::default()).unwrap();
    let mut seen = Vec::new();
    let found = Runner::new(config.clone())
        .with_hook(|step| {
            seen.push(step.clone());
            ControlFlow::Continue(())
        })
        .run(&spec, &mut oracle.clone())
        .unwrap();
    (found, seen)
}

#[test]
fn the_search_ends_no_worse_than_it_starts_and_repeats_itself() {
    let oracle = common::cartpole_oracle(5_000, "search");
    let bayes: Arc<dyn Fitter> = Arc::new(BayesFitter(BayesConfig {
        initial: 6,
        iterations: 10,
        candidates: 300,
        seed: 0,
    }));
    let maxsmt: Arc<dyn Fitter> = Arc::new(MaxSmtFitter {
        options: MaxSmtOptions {
            rlimit: 200_000,
            ..MaxSmtOptions::default()
        },
        max_histories: 60,
        tolerance: 0.0,
    });
    for fitter in [bayes, maxsmt] {
        let config = config(fitter);
        let (found, seen) = run(&oracle, &config);
        assert_eq!(seen, found.log, "every step is reported as it happens");
        let initial = found.log[0].reward;
        assert!(found.reward >= initial, "{} < {initial}", found.reward);
        assert!(found.log.len() <= config.max_iterations + 1);
        match found.stop {
            StopReason::Ceiling => assert_eq!(found.reward, 200.0),
            StopReason::Budget => assert_eq!(found.log.len(), config.max_iterations + 1),
            StopReason::Patience => assert!(found.log.len() > config.patience + 1),
            StopReason::Interrupted => panic!("nothing interrupted the search"),
        }
        // Only a start at CartPole's maximum return, which nothing betters, ends at once.
        assert!(found.log.len() >= 2 || initial == 200.0, "{:?}", found.log);
        assert!(found.program.outputs[0].body.if_depth() <= 1);
        assert_eq!(found.program.header.env.as_deref(), Some("CartPole-v0"));
        let (again, _) = run(&oracle, &config);
        assert_eq!(again, found, "the same seed gives the same program");
        let best_logged = found.log.iter().map(|s| s.reward).fold(f64::MIN, f64::max);
        assert_eq!(found.reward, best_logged, "the best program seen is returned");
        eprintln!(
            "{}: {} -> {} with {}",
            config.fitter.name(),
            initial,
            found.reward,
            found.program
        );
    }
}

/// The same CartPole, cut off after 10 steps: its episodes return at most 10.
fn short_cartpole() -> EnvSpec {
    EnvSpec::new(
        "CartPole-v0",
        &EnvOptions {
            max_steps: Some(10),
            ..EnvOptions::default()
        },
    )
    .unwrap()
}

#[test]
fn every_reward_is_also_measured_in_the_perturbations() {
    let oracle = common::cartpole_oracle(5_000, "perturbed");
    let plain = config(Arc::new(quick_bayes()));
    let short = short_cartpole();
    let perturbed = SearchConfig {
        perturbations: vec![Perturbation {
            name: "10 steps".into(),
            env: Arc::new(short),
        }],
        ..plain.clone()
    };
    let (found, _) = run(&oracle, &perturbed);
    let (unperturbed, _) = run(&oracle, &plain);
    // Half the episodes are the short ones: no mean return can pass (200 + 10) / 2.
    for step in &found.log {
        assert!(step.reward <= 105.0, "{step:?}");
    }
    assert!(found.reward > 0.0);
    assert!(
        unperturbed.log.iter().any(|step| step.reward > 105.0),
        "the same search in CartPole alone does better than that: {:?}",
        unperturbed.log
    );
    let (again, _) = run(&oracle, &perturbed);
    assert_eq!(again, found, "the same seed gives the same program");
}

/// A program's text with its numbers left out: its structure.
fn structure(program: &str) -> String {
    program
        .chars()
        .filter(|c| !c.is_ascii_digit() && !matches!(c, '.' | '-'))
        .collect()
}

/// A search of `max_iterations` without tuning, a tuning of 12 tries from `starts` programs,
/// and the same search with that tuning.
fn tuning_configs(max_iterations: usize, starts: usize) -> (SearchConfig, Tuning, SearchConfig) {
    let untuned = SearchConfig {
        max_iterations,
        ..config(Arc::new(quick_bayes()))
    };
    let tuning = Tuning {
        evaluations: 12,
        reach: 1.0,
        perturbations: Vec::new(),
        starts,
        min_step: 0.0,
        if_free_starts: false,
    };
    let tuned = SearchConfig {
        tuning: Some(tuning.clone()),
        ..untuned.clone()
    };
    (untuned, tuning, tuned)
}

#[test]
fn tuning_keeps_the_programs_structure_and_never_makes_it_worse() {
    let oracle = common::cartpole_oracle(2_000, "tuned");
    let (untuned, tuning, tuned) = tuning_configs(1, 1);
    let (before, _) = run(&oracle, &untuned);
    assert!(
        before.reward < 200.0,
        "the tiny budget leaves room: {}",
        before.reward
    );
    let (after, seen) = run(&oracle, &tuned);
    assert_eq!(seen, after.log, "the tuning is reported as a step");
    assert_eq!(after.log.len(), before.log.len() + 1, "{:?}", after.log);
    assert_eq!(
        after.log[..before.log.len()],
        before.log[..],
        "the search before it is the same"
    );
    let step = after.log.last().unwrap();
    assert_eq!(step.iteration, before.log.last().unwrap().iteration + 1);
    assert_eq!(step.candidates, tuning.evaluations);
    assert!(step.tuned && before.log.iter().all(|s| !s.tuned));
    assert!(
        after.reward >= before.reward,
        "{} < {}",
        after.reward,
        before.reward
    );
    assert_eq!(after.reward, step.reward);
    let tuned_structure = structure(&step.program);
    assert!(
        before
            .log
            .iter()
            .any(|s| s.reward == before.reward && structure(&s.program) == tuned_structure),
        "{} is none of {:?}",
        step.program,
        before.log
    );
    assert_eq!(after.stop, before.stop);
    let (again, _) = run(&oracle, &tuned);
    assert_eq!(again, after, "the same seed tunes the same");
    eprintln!("tuned {} -> {}: {}", before.reward, after.reward, step.program);
}

#[test]
fn a_tunings_perturbations_rank_its_tries_and_the_step_reports_the_searchs_own_score() {
    let oracle = common::cartpole_oracle(2_000, "tuned-margin");
    let (untuned, tuning, alone) = tuning_configs(1, 1);
    let with = |env: EnvSpec| SearchConfig {
        tuning: Some(Tuning {
            perturbations: vec![Perturbation {
                name: "another CartPole".into(),
                env: Arc::new(env),
            }],
            ..tuning.clone()
        }),
        ..untuned.clone()
    };
    let (before, _) = run(&oracle, &untuned);
    let (tuned_alone, _) = run(&oracle, &alone);
    assert!(
        tuned_alone.reward > before.reward,
        "the budget leaves room to climb"
    );
    // In the same CartPole again the mean ranks every try as CartPole alone does; cut off at
    // 10 steps it adds 10 to every try that stands 10 steps: the same climb either way, and
    // the step reports its program's score in CartPole, not the mean.
    for env in [
        EnvSpec::new("CartPole-v0", &EnvOptions::default()).unwrap(),
        short_cartpole(),
    ] {
        let (found, _) = run(&oracle, &with(env));
        assert_eq!(found.program, tuned_alone.program);
        assert_eq!(found.reward, tuned_alone.reward);
        assert_eq!(found.log.last().unwrap().reward, tuned_alone.reward);
    }
}

#[test]
fn a_tuning_from_two_starts_spends_its_budget_and_keeps_a_steps_structure() {
    let oracle = common::cartpole_oracle(2_000, "tuned-starts");
    let (untuned, tuning, tuned) = tuning_configs(3, 2);
    let (before, _) = run(&oracle, &untuned);
    let (after, _) = run(&oracle, &tuned);
    assert_eq!(after.log[..before.log.len()], before.log[..]);
    let step = after.log.last().unwrap();
    assert!(step.tuned);
    assert_eq!(step.candidates, tuning.evaluations, "the starts share the budget");
    assert!(
        after.reward >= before.reward,
        "{} < {}",
        after.reward,
        before.reward
    );
    assert!(
        before
            .log
            .iter()
            .any(|s| structure(&s.program) == structure(&step.program)),
        "{} is no step's structure: {:?}",
        step.program,
        before.log
    );
    let (again, _) = run(&oracle, &tuned);
    assert_eq!(again, after, "the same seed tunes the same");
}

#[test]
fn a_watcher_sees_every_unit_of_work_and_changes_nothing() {
    let oracle = common::cartpole_oracle(5_000, "watch");
    let spec = EnvSpec::new("CartPole-v0", &EnvOptions::default()).unwrap();
    let config = config(Arc::new(quick_bayes()));
    let seen = std::sync::Mutex::new(Vec::<Work>::new());
    let watched = Runner::new(config.clone())
        .with_watcher(|work| seen.lock().unwrap().push(*work))
        .run(&spec, &mut oracle.clone())
        .unwrap();
    let (unwatched, _) = run(&oracle, &config);
    assert_eq!(watched, unwatched, "watching changes nothing");
    let seen = seen.into_inner().unwrap();
    for step in &watched.log {
        for phase in [Phase::Histories, Phase::Fitting, Phase::Simulating] {
            let of_phase: Vec<&Work> = seen
                .iter()
                .filter(|w| w.iteration == step.iteration && w.phase == phase)
                .collect();
            assert!(!of_phase.is_empty(), "iteration {}: no {phase:?}", step.iteration);
            let total = of_phase[0].total;
            assert_eq!(of_phase[0].done, 0, "a phase is told of as it starts");
            // Fits finish in any order across threads; every one of them is counted.
            assert_eq!(of_phase.iter().map(|w| w.done).max(), Some(total));
            assert_eq!(
                of_phase.len(),
                total + 1,
                "{phase:?} of iteration {}",
                step.iteration
            );
        }
        let fitted = seen
            .iter()
            .find(|w| w.iteration == step.iteration && w.phase == Phase::Fitting)
            .unwrap();
        assert_eq!(
            fitted.total, step.candidates,
            "the step's candidates are its fits"
        );
    }
}

#[test]
fn a_report_that_breaks_stops_the_search() {
    let oracle = common::cartpole_oracle(5_000, "stop");
    let spec = EnvSpec::new("CartPole-v0", &EnvOptions::default()).unwrap();
    let config = config(Arc::new(quick_bayes()));
    // Stopped at once: the initial program is the answer.
    let stopped = Runner::new(config.clone())
        .with_hook(|_| ControlFlow::Break(()))
        .run(&spec, &mut oracle.clone())
        .unwrap();
    assert_eq!(stopped.stop, StopReason::Interrupted);
    assert_eq!(stopped.log.len(), 1, "only initialisation ran");
    assert_eq!(stopped.reward, stopped.log[0].reward);
    // Stopped after the first iteration by one hook: the better of the two programs seen, and
    // the other hook saw every step.
    let stop_after_first = |step: &Iteration| {
        if step.iteration == 1 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    };
    let mut seen = Vec::new();
    let stopped = Runner::new(config)
        .with_iteration_limit(10)
        .with_patience(10)
        .with_hook(stop_after_first)
        .with_hook(|step| {
            seen.push(step.iteration);
            ControlFlow::Continue(())
        })
        .run(&spec, &mut oracle.clone())
        .unwrap();
    assert_eq!(seen, stopped.log.iter().map(|s| s.iteration).collect::<Vec<_>>());
    if stopped.log[0].reward < 200.0 {
        assert_eq!(stopped.stop, StopReason::Interrupted);
        assert_eq!(stopped.log.len(), 2);
        assert_eq!(stopped.reward, stopped.log[0].reward.max(stopped.log[1].reward));
    } else {
        assert_eq!(
            stopped.stop,
            StopReason::Ceiling,
            "CartPole's maximum needs no iteration"
        );
    }
}

/// A fitter of one's own: the paper's Bayesian optimisation, counting its fits.
#[derive(Debug)]
struct Counting {
    inner: BayesFitter,
    fits: Arc<std::sync::atomic::AtomicUsize>,
}

impl Fitter for Counting {
    fn fit(&self, problem: &pirl_ndps::FitProblem<'_>) -> Result<pirl_ndps::Fit, pirl_ndps::FitError> {
        self.fits.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        self.inner.fit(problem)
    }

    fn name(&self) -> &str {
        "counting"
    }
}

#[test]
fn the_runner_fits_with_the_fitter_it_is_given() {
    let oracle = common::cartpole_oracle(5_000, "fitter");
    let spec = EnvSpec::new("CartPole-v0", &EnvOptions::default()).unwrap();
    let bayes = quick_bayes();
    let fits = Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let counting = Counting {
        inner: bayes.clone(),
        fits: fits.clone(),
    };
    let found = Runner::new(config(Arc::new(bayes.clone())))
        .with_iteration_limit(1)
        .with_fitter(counting)
        .run(&spec, &mut oracle.clone())
        .unwrap();
    assert!(fits.load(std::sync::atomic::Ordering::Relaxed) > 0);
    // Counting changes nothing else: the same search with the plain fitter finds the same.
    let plain = Runner::new(config(Arc::new(bayes)))
        .with_iteration_limit(1)
        .run(&spec, &mut oracle.clone())
        .unwrap();
    assert_eq!(found, plain);
}

/// Pendulum-v1's swing-up and hold in one PID term on the angle's sine, which imitation of it
/// recovers.
const PENDULUM_PID: &str = "#! env=Pendulum-v1 window=5\n-1.77 * (-0.002 - peek(h_sin_theta, -1)) + 2.157 * fold(+, (-0.002 - h_sin_theta)) + 110.44 * (peek(h_sin_theta, -2) - peek(h_sin_theta, -1))";
/// A bang-bang program on the angular velocity, which no tuning of its four constants makes
/// hold the pendulum up.
const PENDULUM_BANG_BANG: &str =
    "#! env=Pendulum-v1 window=5\nif 0.0 + 1.0 * peek(h_theta_dot, -1) > 0.0 then 2.0 else -2.0";

#[test]
fn a_tuning_from_the_if_free_programs_too_leaves_a_structure_that_no_tuning_makes_good() {
    use pirl_core::{History, Policy};
    let spec = EnvSpec::new("Pendulum-v1", &EnvOptions::default()).unwrap();
    let probe = pirl_core::EnvFactory::make(&spec);
    let teacher = pirl_lang::parse_program(PENDULUM_PID).unwrap();
    let mut teacher =
        pirl_lang::ProgramPolicy::new(&teacher, probe.observation_space(), probe.action_space()).unwrap();
    let start = pirl_lang::parse_program(PENDULUM_BANG_BANG).unwrap();
    let mut search = |if_free_starts: bool| {
        let config = SearchConfig {
            sketch: Sketch::control(),
            reward_episodes: 4,
            max_iterations: 0,
            tuning: Some(Tuning {
                evaluations: 8,
                reach: 1.0,
                perturbations: Vec::new(),
                starts: 1,
                min_step: 0.1,
                if_free_starts,
            }),
            ..config(Arc::new(quick_bayes()))
        };
        let mut oracle = |h: &History| teacher.act(h);
        Runner::new(config)
            .with_start(start.clone())
            .run(&spec, &mut oracle)
            .unwrap()
    };
    let (alone, with) = (search(false), search(true));
    // The tuned step's program as the tuning left it (the answer is that, simplified).
    let tuned = |found: &Found| found.log.last().unwrap().program.clone();
    eprintln!(
        "alone {}: {}\nwith {}: {}",
        alone.reward,
        tuned(&alone),
        with.reward,
        tuned(&with)
    );
    assert!(tuned(&alone).starts_with("if "), "{}", tuned(&alone));
    assert!(!tuned(&with).contains("if "), "{}", tuned(&with));
    assert!(
        with.reward > alone.reward + 100.0,
        "{} against {}",
        with.reward,
        alone.reward
    );
    assert_eq!(with.log.len(), 2, "the start, then the tuning: {:?}", with.log);
    assert!(with.log[1].tuned && with.log[1].reward == with.reward);
    assert_eq!(search(true).program, with.program, "the same seed tunes the same");
}
