//! The loop of lift and project (Verma, Le, Yue and Chaudhuri, NeurIPS 2019, Algorithm 1):
//!
//! ```text
//! π <- the start program                               R <- reward(π)
//! for round in 1..=N
//!     h <- lift(π)      # train a residual on π: the mixed policy π + f, near π
//!     π' <- project(h)  # NDPS from π, imitating h on DAgger histories of π' itself
//!     if reward(π') > R: (π, R) <- (π', reward(π'))
//! return π
//! ```
//!
//! The lift trains a fresh residual each round, for a budget of environment steps: for
//! continuous actions TD3 (or DDPG) on [`ResidualFactory`], its actor's output layer starting
//! at zero so that the lift starts from the program; for discrete actions a DQN, continuing
//! from the last round's Q-network (or the oracle's), that overrules the program only where
//! its values say so by more than a gap. The projection is NDPS itself started from the
//! program ([`Runner::with_start`]) with the mixed policy as its oracle: its first histories
//! are the program's own rollouts, labelled by the mixed policy, and its neighbourhoods are the
//! sketch's. Rewards are measured on the projection's reward episodes, the same every round.

use crate::mixed::{MixedPolicy, Residual};
use crate::residual_env::ResidualFactory;
use crate::PropelError;
use pirl_core::{episode_seed, rollout, ActionSpace, EnvFactory, ReturnStats};
use pirl_lang::{Program, Style};
use pirl_ndps::{Runner, SearchConfig, StopReason};
use pirl_neural::{
    train_actor, train_q, ActorCriticConfig, Algo, DqnConfig, Finish, OracleConfig, QNetwork, Trained,
};
use serde::{Deserialize, Serialize};
use std::ops::ControlFlow;
use std::sync::Arc;

/// The loop's budget and choices.
#[derive(Clone, Debug)]
pub struct PropelConfig {
    /// Rounds of lift and project.
    pub rounds: usize,
    /// Environment steps each lift trains its residual for (0: no residual, so the projection
    /// imitates the program itself).
    pub lift_steps: usize,
    /// How far a continuous residual may move each action output, as a fraction of half the
    /// output's range: the trust region around the program.
    pub residual_bound: f64,
    /// The penalty on a continuous residual's mean squared unit action, subtracted from each
    /// step's reward while it learns.
    pub penalty: f64,
    /// For discrete actions: how much more the Q-network must value its own greedy action than
    /// the program's to overrule it.
    pub q_gap: f32,
    /// The residual's learner: a TD3 or DDPG configuration for continuous actions, a DQN one
    /// for discrete actions (the shipped oracle configuration of the environment will do); its
    /// step budget is replaced by `lift_steps`, and its evaluation evaluates each lift.
    pub learner: OracleConfig,
    /// The projection: NDPS's budget, sketch, fitter and objective.
    pub projection: SearchConfig,
    /// The seed of the lifts (each round's is drawn from it).
    pub seed: u64,
}

impl PropelConfig {
    /// A loop of `rounds` rounds with `learner`'s algorithm and `projection`'s search: lifts of
    /// 10,000 steps, a residual bound of 30% of each output's half range with a penalty of 0.1,
    /// and a Q-gap of 1.
    pub fn new(learner: OracleConfig, projection: SearchConfig, rounds: usize, seed: u64) -> Self {
        Self {
            rounds,
            lift_steps: 10_000,
            residual_bound: 0.3,
            penalty: 0.1,
            q_gap: 1.0,
            learner,
            projection,
            seed,
        }
    }
}

/// What one round did: a line of the round log.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Round {
    /// 0 for the start program, then 1, 2, …
    pub round: usize,
    /// Environment steps its lift trained for.
    pub lift_steps: usize,
    /// The mixed policy's mean return after its lift, over the learner's evaluation episodes:
    /// for a residual actor, which learns inside the mixed policy, the evaluation of the one
    /// the lift kept (the best of its evaluations);
    /// an evaluation of the program overruled by the Q-network for discrete actions, whose
    /// DQN learns and evaluates on its own (none without a lift).
    pub lift_return: Option<f64>,
    /// The projection's program, in the paper's notation.
    pub program: String,
    /// Its score by the projection's objective.
    pub reward: f64,
    /// Whether it became the best program.
    pub improved: bool,
    /// The best score so far.
    pub best_reward: f64,
    /// NDPS iterations of the projection.
    pub iterations: usize,
    /// Why the projection ended.
    pub projection_stop: StopReason,
}

/// Why the loop ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PropelStop {
    /// Every round ran.
    Rounds,
    /// A hook or a stop request of the process (Ctrl-C) ended it; the rounds done stand.
    Interrupted,
}

/// Where a loop stands between rounds: what it needs to go on, and what it resumes from.
#[derive(Clone, Debug)]
pub struct PropelState {
    /// The rounds so far, the start's first.
    pub rounds: Vec<Round>,
    /// The best program so far.
    pub best: Program,
    /// The best program with its constants rounded for a reader, as its projection rounded
    /// them (within the projection's tolerance of its score).
    pub rounded: Program,
    /// The last round's Q-network, for discrete actions (the oracle's before the first lift).
    pub q: Option<QNetwork>,
}

impl PropelState {
    /// The best program's score.
    pub fn best_reward(&self) -> f64 {
        self.rounds.last().map_or(f64::NEG_INFINITY, |r| r.best_reward)
    }
}

/// The loop's answer.
#[derive(Clone, Debug)]
pub struct Propelled {
    /// The best program, its rounds and its last Q-network.
    pub state: PropelState,
    /// Why the loop ended.
    pub stop: PropelStop,
}

/// A hook: sees the state after every round (and after the start is scored), and ends the
/// loop by returning [`ControlFlow::Break`]. This is where a caller saves the state.
pub type RoundHook<'h> = Box<dyn FnMut(&PropelState) -> Result<ControlFlow<()>, PropelError> + 'h>;

/// Lift and project, configured and ready to run.
pub struct Propel<'h> {
    config: PropelConfig,
    hooks: Vec<RoundHook<'h>>,
}

impl<'h> Propel<'h> {
    /// A loop with `config`'s budget and no hooks.
    pub fn new(config: PropelConfig) -> Self {
        Self {
            config,
            hooks: Vec::new(),
        }
    }

    /// Adds a hook, called after the start is scored and after every round.
    pub fn with_hook(
        mut self,
        hook: impl FnMut(&PropelState) -> Result<ControlFlow<()>, PropelError> + 'h,
    ) -> Self {
        self.hooks.push(Box::new(hook));
        self
    }

    /// Runs the loop on `env` from `start` (and, for discrete actions, the oracle's `q`, if
    /// any, which the first lift goes on training).
    pub fn run(
        self,
        env: Arc<dyn EnvFactory + Send>,
        start: Program,
        q: Option<QNetwork>,
    ) -> Result<Propelled, PropelError> {
        let (reward, found) = project(&self.config, &*env, &start, Residual::Zero, Projection::ScoreOnly)?;
        let Some(found) = found else {
            return Err(PropelError::Stopped);
        };
        let mut state = PropelState {
            rounds: Vec::new(),
            rounded: found.rounded.program.clone(),
            best: start,
            q,
        };
        state.rounds.push(Round {
            round: 0,
            lift_steps: 0,
            lift_return: None,
            program: one_line(&state.best),
            reward,
            improved: true,
            best_reward: reward,
            iterations: 0,
            projection_stop: found.stop,
        });
        self.resume(env, state)
    }

    /// Goes on from `state` (a saved loop's, or [`Propel::run`]'s start) until every round has
    /// run, or a hook or a stop request ends it.
    pub fn resume(
        mut self,
        env: Arc<dyn EnvFactory + Send>,
        mut state: PropelState,
    ) -> Result<Propelled, PropelError> {
        if self.call_hooks(&state)?.is_break() {
            return Ok(Propelled {
                state,
                stop: PropelStop::Interrupted,
            });
        }
        let first = state.rounds.len();
        for round in first..=self.config.rounds {
            let Some((residual, lift_return, q)) = lift(&self.config, &env, &state, round)? else {
                return Ok(interrupted(state));
            };
            let (reward, found) = project(&self.config, &*env, &state.best, residual, Projection::Search)?;
            let Some(found) = found else {
                return Ok(interrupted(state));
            };
            let improved = reward > state.best_reward();
            if improved {
                state.best = found.program.clone();
                state.rounded = found.rounded.program.clone();
            }
            state.q = q.or(state.q);
            state.rounds.push(Round {
                round,
                lift_steps: self.config.lift_steps,
                lift_return,
                program: one_line(&found.program),
                reward,
                improved,
                best_reward: reward.max(state.best_reward()),
                iterations: found.log.len().saturating_sub(1),
                projection_stop: found.stop,
            });
            if self.call_hooks(&state)?.is_break() {
                return Ok(interrupted(state));
            }
        }
        Ok(Propelled {
            state,
            stop: PropelStop::Rounds,
        })
    }

    fn call_hooks(&mut self, state: &PropelState) -> Result<ControlFlow<()>, PropelError> {
        let mut flow = ControlFlow::Continue(());
        for hook in &mut self.hooks {
            if hook(state)?.is_break() {
                flow = ControlFlow::Break(());
            }
        }
        Ok(if pirl_core::stop::requested() {
            ControlFlow::Break(())
        } else {
            flow
        })
    }
}

fn interrupted(state: PropelState) -> Propelled {
    Propelled {
        state,
        stop: PropelStop::Interrupted,
    }
}

fn one_line(program: &Program) -> String {
    program
        .outputs
        .iter()
        .map(|o| o.body.to_text(Style::Paper))
        .collect::<Vec<_>>()
        .join("; ")
}

/// A round's lift: the residual trained on the best program, the mixed policy's return, and
/// (for discrete actions) the Q-network to keep; `None` if a stop request ended it.
#[allow(clippy::type_complexity)]
fn lift(
    config: &PropelConfig,
    env: &Arc<dyn EnvFactory + Send>,
    state: &PropelState,
    round: usize,
) -> Result<Option<(Residual, Option<f64>, Option<QNetwork>)>, PropelError> {
    let seed = episode_seed(config.seed, round as u64);
    let mut progress = |_: &pirl_neural::Progress| !pirl_core::stop::requested();
    let probe = env.make();
    match probe.action_space().clone() {
        ActionSpace::Continuous(space) => {
            if config.lift_steps == 0 {
                return Ok(Some((Residual::Zero, None, None)));
            }
            let bound: Vec<f64> = space
                .low()
                .iter()
                .zip(space.high())
                .map(|(lo, hi)| config.residual_bound * 0.5 * (hi - lo))
                .collect();
            let residual_env =
                ResidualFactory::new(env.clone(), state.best.clone(), bound.clone(), config.penalty)?;
            let Some(learner) = config.learner.actor_critic() else {
                return Err(unsuitable(config, env));
            };
            let learner = ActorCriticConfig {
                total_steps: config.lift_steps,
                zero_output: true,
                ..learner.clone()
            };
            let trained = train_actor(
                &residual_env,
                residual_env.unpenalised(),
                learner,
                config.learner.eval.clone(),
                seed,
                &mut progress,
            )?;
            let Some((actor, lift_return)) = finished(trained) else {
                return Ok(None);
            };
            Ok(Some((Residual::Actor { actor, bound }, lift_return, None)))
        }
        ActionSpace::Discrete { .. } => {
            let q = if config.lift_steps == 0 {
                state.q.clone()
            } else {
                let Some(learner) = config
                    .learner
                    .dqn
                    .as_ref()
                    .filter(|_| config.learner.algo == Algo::Dqn)
                else {
                    return Err(unsuitable(config, env));
                };
                let learner = DqnConfig {
                    total_steps: config.lift_steps,
                    ..learner.clone()
                };
                let trained = train_q(
                    &**env,
                    Arc::clone(env),
                    learner,
                    state.q.as_ref(),
                    config.learner.eval.clone(),
                    seed,
                    &mut progress,
                )?;
                let Some((q, _)) = finished(trained) else {
                    return Ok(None);
                };
                Some(q)
            };
            let Some(q) = q else {
                return Ok(Some((Residual::Zero, None, None)));
            };
            let residual = Residual::Q {
                q: q.clone(),
                gap: config.q_gap,
            };
            // The DQN's own evaluation scores its greedy policy; the round log reports the
            // mixed policy, which is what the projection imitates.
            let lift_return = if config.lift_steps > 0 {
                let mixed = MixedPolicy::new(
                    &state.best,
                    residual.clone(),
                    probe.observation_space(),
                    probe.action_space(),
                )?;
                let episodes = rollout(|| env.make(), &mixed, config.learner.eval.episodes.max(1), seed)?;
                ReturnStats::of(&episodes).map(|stats| stats.mean)
            } else {
                None
            };
            Ok(Some((residual, lift_return, Some(q))))
        }
    }
}

/// A lift's model and that model's evaluation, unless a stop request ended it: the model is
/// the best of the lift's evaluations, so its return is their highest, not necessarily the
/// last.
fn finished<M>(trained: Trained<M>) -> Option<(M, Option<f64>)> {
    if matches!(trained.finish, Finish::Interrupted { .. }) {
        return None;
    }
    let lift_return = trained.curve.iter().map(|p| p.eval_return).reduce(f64::max);
    Some((trained.model, lift_return))
}

fn unsuitable(config: &PropelConfig, env: &Arc<dyn EnvFactory + Send>) -> PropelError {
    PropelError::Unsuitable(format!(
        "a lift on {} cannot learn with {}: DQN needs discrete actions, DDPG and TD3 continuous ones",
        env.id(),
        config.learner.algo.name()
    ))
}

/// What a projection does with its start.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Projection {
    /// Scores it and nothing more, as the projection's search scores its programs: no
    /// iteration, and no tuning (`SearchConfig::tuning`), so that round 0 is the start itself.
    ScoreOnly,
    /// Searches from it, tuning the answer if the projection's search tunes.
    Search,
}

/// A projection of `program` plus `residual` back onto programs: NDPS from `program` imitating
/// the mixed policy, or only `program`'s score. The answer's score, and the answer, `None` if a
/// stop request ended it before its end.
fn project(
    config: &PropelConfig,
    env: &dyn EnvFactory,
    program: &Program,
    residual: Residual,
    projection: Projection,
) -> Result<(f64, Option<pirl_ndps::Found>), PropelError> {
    let probe = env.make();
    let mut mixed = MixedPolicy::new(program, residual, probe.observation_space(), probe.action_space())?;
    let search = match projection {
        Projection::ScoreOnly => pirl_ndps::SearchConfig {
            max_iterations: 0,
            tuning: None,
            ..config.projection.clone()
        },
        Projection::Search => config.projection.clone(),
    };
    let runner = Runner::new(search).with_start(program.clone());
    let found = match runner.run(env, &mut mixed) {
        Ok(found) => found,
        Err(pirl_ndps::SearchError::Stopped { .. }) => return Ok((f64::NEG_INFINITY, None)),
        Err(e) => return Err(e.into()),
    };
    if found.stop == StopReason::Interrupted && pirl_core::stop::requested() {
        return Ok((found.reward, None));
    }
    Ok((found.reward, Some(found)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use pirl_neural::CurvePoint;

    fn point(step: usize, eval_return: f64) -> CurvePoint {
        CurvePoint {
            step,
            episodes: step / 10,
            train_return: f64::NAN,
            eval_return,
        }
    }

    #[test]
    fn a_lift_reports_the_return_of_the_model_it_keeps_not_its_last_evaluation() {
        let trained = |finish| Trained {
            model: "the best evaluated",
            curve: vec![point(100, -300.0), point(200, -180.0), point(300, -250.0)],
            finish,
        };
        assert_eq!(
            finished(trained(Finish::Done)),
            Some(("the best evaluated", Some(-180.0)))
        );
        assert_eq!(finished(trained(Finish::Interrupted { step: 300 })), None);
        let unevaluated = Trained {
            model: "the start",
            curve: Vec::new(),
            finish: Finish::Done,
        };
        assert_eq!(finished(unevaluated), Some(("the start", None)));
    }
}
