//! The mixed policy, the residual's environment, and the loop end to end on tiny budgets.

use pirl_core::{episode_seed, rollout, run_episode, Action, EnvFactory, Policy, ReturnStats, SplitMix64};
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{parse_program, Program, ProgramPolicy, Sketch};
use pirl_ndps::paper::{classic_smoke, ClassicFitter};
use pirl_neural::{train_actor, Mlp, NeuralPolicy, Normalizer, OracleConfig, OutputActivation, QNetwork};
use pirl_propel::store::{self, LoopIdentity};
use pirl_propel::{MixedPolicy, Propel, PropelConfig, PropelState, PropelStop, Residual, ResidualFactory};
use std::ops::ControlFlow;
use std::sync::Arc;

fn spec(id: &str) -> Arc<dyn EnvFactory + Send> {
    Arc::new(EnvSpec::new(id, &EnvOptions::default()).unwrap())
}

const CARTPOLE: &str = "if hd(h2) + hd(h3) > 0 then 1 else 0";
const BANG_BANG: &str = "if hd(h_velocity) > 0 then 1.0 else -1.0";

/// Every action `a` takes on `b`'s trajectory, episode by episode, and `b`'s own.
fn actions_along(
    env: &dyn EnvFactory,
    a: &mut dyn Policy,
    b: &mut dyn Policy,
    episodes: u64,
) -> (Vec<Action>, Vec<Action>) {
    let (mut theirs, mut ours) = (Vec::new(), Vec::new());
    let mut e = env.make();
    for seed in 0..episodes {
        a.reset();
        run_episode(&mut e, b, seed, |history, action, _| {
            theirs.push(a.act(history));
            ours.push(action.clone());
        })
        .unwrap();
    }
    (theirs, ours)
}

#[test]
fn a_mixed_policy_with_no_residual_acts_exactly_as_its_program() {
    for (id, text) in [("CartPole-v0", CARTPOLE), ("MountainCarContinuous-v0", BANG_BANG)] {
        let env = spec(id);
        let probe = env.make();
        let program = parse_program(text).unwrap();
        let (observation, actions) = (probe.observation_space(), probe.action_space());
        let mut mixed = MixedPolicy::new(&program, Residual::Zero, observation, actions).unwrap();
        let mut own = ProgramPolicy::new(&program, observation, actions).unwrap();
        let (mixed_actions, own_actions) = actions_along(&*env, &mut mixed, &mut own, 3);
        assert!(own_actions.len() > 100, "{id}");
        assert_eq!(mixed_actions, own_actions, "{id}");
        let returns = |p: &MixedPolicy| rollout(|| env.make(), p, 5, 7).unwrap();
        let own_returns = rollout(|| env.make(), &own, 5, 7).unwrap();
        assert_eq!(returns(&mixed), own_returns, "{id}");
    }
}

#[test]
fn a_q_residual_overrules_the_program_exactly_where_its_greedy_action_is_worth_more_than_the_gap() {
    let env = spec("CartPole-v0");
    let probe = env.make();
    let program = parse_program(CARTPOLE).unwrap();
    let (observation, actions) = (probe.observation_space(), probe.action_space());
    // An untrained dueling network over CartPole's 4 readings: V and 2 advantages.
    let q = QNetwork {
        net: Mlp::new(&[4, 16, 3], OutputActivation::Linear, &mut SplitMix64::new(3)),
        normalizer: Normalizer {
            mean: vec![0.0; 4],
            std: vec![0.05; 4],
        },
    };
    let mut values = NeuralPolicy::from(q.clone());
    let mut own = ProgramPolicy::new(&program, observation, actions).unwrap();
    let (mut overruled_somewhere, mut kept_somewhere) = (false, false);
    for gap in [0.0_f32, 0.05, 0.2, f32::INFINITY] {
        let residual = Residual::Q { q: q.clone(), gap };
        let mut mixed = MixedPolicy::new(&program, residual, observation, actions).unwrap();
        let mut e = env.make();
        for seed in 0..3 {
            mixed.reset();
            run_episode(&mut e, &mut own, seed, |history, action, _| {
                let Action::Discrete(program_action) = *action else {
                    panic!("CartPole's actions are discrete")
                };
                let q = values.q_values(history).unwrap().to_vec();
                let greedy = if q[1] > q[0] { 1 } else { 0 };
                let expected = if q[greedy] - q[program_action] > gap {
                    greedy
                } else {
                    program_action
                };
                assert_eq!(
                    Policy::act(&mut mixed, history),
                    Action::Discrete(expected),
                    "gap {gap}"
                );
                overruled_somewhere |= expected != program_action;
                kept_somewhere |= gap == 0.05 && expected == program_action && greedy != program_action;
            })
            .unwrap();
        }
    }
    assert!(
        overruled_somewhere && kept_somewhere,
        "the network disagrees with the program by gaps on both sides of 0.05"
    );
}

#[test]
fn a_residual_actor_starts_at_the_program_and_stays_within_its_bound() {
    let env = spec("MountainCarContinuous-v0");
    let program = parse_program(BANG_BANG).unwrap();
    let residuals = ResidualFactory::new(env.clone(), program.clone(), vec![0.3], 0.1).unwrap();
    let mut learner = OracleConfig::default_for("MountainCarContinuous-v0").unwrap();
    learner.set_total_steps(0);
    // The actor as a lift of no steps leaves it: as initialised, its output layer at zero or not.
    let untrained = |zero_output: bool| {
        let config = pirl_neural::ActorCriticConfig {
            zero_output,
            ..learner.actor_critic().unwrap().clone()
        };
        let actor = train_actor(
            &residuals,
            residuals.unpenalised(),
            config,
            learner.eval.clone(),
            0,
            &mut |_| true,
        )
        .unwrap()
        .model;
        let probe = env.make();
        let residual = Residual::Actor {
            actor,
            bound: vec![0.3],
        };
        MixedPolicy::new(
            &program,
            residual,
            probe.observation_space(),
            probe.action_space(),
        )
        .unwrap()
    };
    let probe = env.make();
    let mut own = ProgramPolicy::new(&program, probe.observation_space(), probe.action_space()).unwrap();
    // A residual whose output layer starts at zero changes nothing before it learns.
    let (mixed_actions, own_actions) = actions_along(&*env, &mut untrained(true), &mut own, 2);
    assert_eq!(mixed_actions, own_actions);
    // Any other actor moves the program's action, by at most its bound.
    let (mixed_actions, own_actions) = actions_along(&*env, &mut untrained(false), &mut own, 2);
    assert_ne!(mixed_actions, own_actions);
    for (m, o) in mixed_actions.iter().zip(&own_actions) {
        let (Action::Continuous(m), Action::Continuous(o)) = (m, o) else {
            panic!()
        };
        assert!(
            (m[0] - o[0]).abs() <= 0.3 + 1e-12 && m[0].abs() <= 1.0,
            "{m:?} {o:?}"
        );
    }
}

fn tiny(id: &str, rounds: usize, lift_steps: usize) -> PropelConfig {
    let mut learner = OracleConfig::default_for(id).unwrap();
    learner.eval.every = 250;
    learner.eval.episodes = 3;
    if let Some(dqn) = learner.dqn.as_mut() {
        dqn.learning_starts = 200;
    }
    if let Some(td3) = learner.td3.as_mut() {
        td3.learning_starts = 200;
    }
    let env = spec(id);
    let projection = pirl_ndps::SearchConfig {
        sketch: Sketch::for_actions(env.make().action_space())
            .with_max_size(16)
            .with_max_ifs(1),
        ..classic_smoke(ClassicFitter::Bayes, 0)
    };
    PropelConfig {
        lift_steps,
        ..PropelConfig::new(learner, projection, rounds, 0)
    }
}

#[test]
fn a_round_whose_lift_has_no_steps_leaves_the_program_unchanged() {
    for (id, text) in [("CartPole-v0", CARTPOLE), ("MountainCarContinuous-v0", BANG_BANG)] {
        let start = parse_program(text).unwrap();
        let done = Propel::new(tiny(id, 1, 0))
            .run(spec(id), start.clone(), None)
            .unwrap();
        assert_eq!(done.stop, PropelStop::Rounds);
        let rounds = &done.state.rounds;
        assert_eq!(rounds.len(), 2, "{id}: the start and one round");
        assert!(!rounds[1].improved, "{id}: {rounds:?}");
        assert_eq!(done.state.best.outputs, start.outputs, "{id}");
        assert_eq!(rounds[1].best_reward, rounds[0].reward, "{id}");
    }
}

fn run_tiny(rounds: usize, saving: Option<&std::path::Path>) -> PropelState {
    let identity = LoopIdentity::new("CartPole-v0", 0);
    let mut propel = Propel::new(tiny("CartPole-v0", rounds, 600));
    if let Some(dir) = saving {
        propel = propel.with_hook(move |state| {
            store::save(dir, &identity, state)?;
            Ok(ControlFlow::Continue(()))
        });
    }
    propel
        .run(spec("CartPole-v0"), parse_program(CARTPOLE).unwrap(), None)
        .unwrap()
        .state
}

#[test]
fn the_loop_runs_on_cartpole_end_to_end_and_resumes_where_it_stopped() {
    let dir = std::env::temp_dir().join(format!("pirl-propel-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let whole = run_tiny(2, None);
    assert_eq!(whole.rounds.len(), 3);
    assert!(whole.q.is_some(), "the lifts trained a Q-network");
    assert!(whole.rounds[1].lift_return.is_some());
    for pair in whole.rounds.windows(2) {
        assert!(pair[1].best_reward >= pair[0].best_reward, "{:?}", whole.rounds);
    }
    let best: Program = whole.best.clone();
    assert_eq!(
        whole.rounds.last().unwrap().best_reward,
        whole
            .rounds
            .iter()
            .map(|r| r.reward)
            .fold(f64::NEG_INFINITY, f64::max)
    );

    // One round saved, then resumed for the second: the same rounds as the whole run.
    run_tiny(1, Some(&dir));
    let identity = LoopIdentity::new("CartPole-v0", 0);
    let saved = store::load(&dir, &identity).unwrap().unwrap();
    assert_eq!(saved.rounds.len(), 2);
    let resumed = Propel::new(tiny("CartPole-v0", 2, 600))
        .resume(spec("CartPole-v0"), saved)
        .unwrap()
        .state;
    assert_eq!(resumed.rounds, whole.rounds);
    assert_eq!(resumed.best.outputs, best.outputs);
    // Another loop's directory is refused.
    let other = LoopIdentity::new("CartPole-v0", 1);
    assert!(store::load(&dir, &other)
        .unwrap_err()
        .to_string()
        .contains("not of this one"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_loop_gives_the_same_rounds_on_one_thread_as_on_all() {
    let all = run_tiny(1, None);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run_tiny(1, None));
    assert_eq!(one.rounds, all.rounds);
    assert_eq!(one.best.outputs, all.best.outputs);
}

#[test]
fn a_discrete_rounds_lift_return_is_the_mixed_policys_not_its_q_networks() {
    let state = run_tiny(1, None);
    let (config, env) = (tiny("CartPole-v0", 1, 600), spec("CartPole-v0"));
    let probe = env.make();
    let residual = Residual::Q {
        q: state.q.clone().expect("the lift trained a Q-network"),
        gap: config.q_gap,
    };
    let start = parse_program(CARTPOLE).unwrap();
    let mixed = MixedPolicy::new(&start, residual, probe.observation_space(), probe.action_space()).unwrap();
    let episodes = rollout(
        || env.make(),
        &mixed,
        config.learner.eval.episodes,
        episode_seed(config.seed, 1),
    )
    .unwrap();
    let mean = ReturnStats::of(&episodes).unwrap().mean;
    assert_eq!(state.rounds[1].lift_return, Some(mean));
}
