use crate::{episode_seed, Action, Env, EnvError, History, Policy, Step};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// What one episode came to.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Episode {
    /// The undiscounted sum of rewards.
    pub total_reward: f64,
    /// The number of steps taken.
    pub length: usize,
    /// Whether the episode ended in a terminal state (rather than by truncation).
    pub terminated: bool,
}

/// Plays one episode of `policy` in `env` from `reset(Some(seed))`, calling `visit` with the
/// history the policy saw, the action it took and the step that followed.
///
/// The episode runs until the environment terminates or truncates it: wrap environments
/// without a natural end in a [`crate::TimeLimit`].
pub fn run_episode<E, P>(
    env: &mut E,
    policy: &mut P,
    seed: u64,
    mut visit: impl FnMut(&History, &Action, Step),
) -> Result<Episode, EnvError>
where
    E: Env + ?Sized,
    P: Policy + ?Sized,
{
    let mut observation = vec![0.0; env.observation_space().dim()];
    env.reset(Some(seed), &mut observation);
    let mut history = History::new(observation.len(), policy.window());
    history.reset(&observation);
    policy.reset();
    let mut episode = Episode {
        total_reward: 0.0,
        length: 0,
        terminated: false,
    };
    loop {
        let action = policy.act(&history);
        let step = env.step(&action, &mut observation)?;
        visit(&history, &action, step);
        episode.total_reward += step.reward;
        episode.length += 1;
        if step.done() {
            episode.terminated = step.terminated;
            return Ok(episode);
        }
        history.push(&observation);
    }
}

/// Plays `episodes` episodes of `policy`, episode `i` seeded with `episode_seed(seed, i)`.
///
/// Episodes run in parallel, each in an environment from `make_env` and with its own clone of
/// the policy; since every episode is seeded on its own, the results are the same whatever the
/// number of threads. They come back in episode order.
pub fn rollout<E, P>(
    make_env: impl Fn() -> E + Sync,
    policy: &P,
    episodes: usize,
    seed: u64,
) -> Result<Vec<Episode>, EnvError>
where
    E: Env,
    P: Policy + Clone + Send + Sync,
{
    rollout_range(make_env, policy, 0..episodes, seed)
}

/// Plays episodes `range` of the [`rollout`] of `seed`: a long evaluation taken a part at a
/// time, with the episodes and results the whole would have.
pub fn rollout_range<E, P>(
    make_env: impl Fn() -> E + Sync,
    policy: &P,
    range: std::ops::Range<usize>,
    seed: u64,
) -> Result<Vec<Episode>, EnvError>
where
    E: Env,
    P: Policy + Clone + Send + Sync,
{
    range
        .into_par_iter()
        .map_init(
            || (make_env(), policy.clone()),
            |(env, policy), i| run_episode(env, policy, episode_seed(seed, i as u64), |_, _, _| {}),
        )
        .collect()
}

/// Mean, population standard deviation, minimum and maximum of episode returns.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReturnStats {
    /// The mean return.
    pub mean: f64,
    /// The population standard deviation of the returns.
    pub std: f64,
    /// The lowest return.
    pub min: f64,
    /// The highest return.
    pub max: f64,
}

impl ReturnStats {
    /// The statistics of `episodes`' returns, or `None` if there are none.
    pub fn of(episodes: &[Episode]) -> Option<Self> {
        if episodes.is_empty() {
            return None;
        }
        let n = episodes.len() as f64;
        let returns = episodes.iter().map(|e| e.total_reward);
        let mean = returns.clone().sum::<f64>() / n;
        let variance = returns.clone().map(|r| (r - mean).powi(2)).sum::<f64>() / n;
        Some(Self {
            mean,
            std: variance.sqrt(),
            min: returns.clone().fold(f64::INFINITY, f64::min),
            max: returns.fold(f64::NEG_INFINITY, f64::max),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ActionSpace, BoxSpace, SplitMix64, TimeLimit};

    /// A counter that ends when it reaches a random target: reward 1 per step, observation the
    /// count so far.
    #[derive(Clone)]
    struct Countdown {
        observation_space: BoxSpace,
        action_space: ActionSpace,
        rng: SplitMix64,
        count: f64,
        target: f64,
    }

    impl Countdown {
        fn new() -> Self {
            Self {
                observation_space: BoxSpace::new(["count"], vec![0.0], vec![f64::INFINITY]).unwrap(),
                action_space: ActionSpace::discrete(["wait"]).unwrap(),
                rng: SplitMix64::new(0),
                count: 0.0,
                target: 0.0,
            }
        }
    }

    impl Env for Countdown {
        fn id(&self) -> &str {
            "Countdown"
        }
        fn observation_space(&self) -> &BoxSpace {
            &self.observation_space
        }
        fn action_space(&self) -> &ActionSpace {
            &self.action_space
        }
        fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
            if let Some(seed) = seed {
                self.rng = SplitMix64::new(seed);
            }
            self.count = 0.0;
            self.target = (self.rng.next_u64() % 50 + 1) as f64;
            observation[0] = 0.0;
        }
        fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
            if !self.action_space.contains(action) {
                return Err(EnvError::InvalidAction {
                    env: self.id().into(),
                    action: action.clone(),
                });
            }
            self.count += 1.0;
            observation[0] = self.count;
            Ok(Step {
                reward: 1.0,
                terminated: self.count >= self.target,
                truncated: false,
            })
        }
    }

    #[derive(Clone)]
    struct Constant(Action);

    impl Policy for Constant {
        fn window(&self) -> usize {
            3
        }
        fn act(&mut self, _: &History) -> Action {
            self.0.clone()
        }
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| rollout(Countdown::new, &Constant(Action::Discrete(0)), 64, 9))
                .unwrap()
        };
        let one = run(1);
        assert_eq!(one, run(2));
        assert_eq!(one, run(7));
        assert!(one.iter().any(|e| e.length != one[0].length));
    }

    #[test]
    fn time_limit_truncates_and_invalid_actions_are_errors() {
        let limited = || TimeLimit::new(Countdown::new(), 3);
        for episode in rollout(limited, &Constant(Action::Discrete(0)), 20, 1).unwrap() {
            assert!(episode.length <= 3);
            assert_eq!(episode.total_reward, episode.length as f64);
        }
        let refused = rollout(Countdown::new, &Constant(Action::Discrete(5)), 2, 1);
        assert!(matches!(refused, Err(EnvError::InvalidAction { .. })));
    }

    #[test]
    fn the_visitor_sees_every_step_with_its_history() {
        let mut env = Countdown::new();
        let mut seen = Vec::new();
        let episode = run_episode(&mut env, &mut Constant(Action::Discrete(0)), 4, |h, _, _| {
            seen.push((h.get(0, 0), h.get(0, 2)));
        })
        .unwrap();
        assert_eq!(seen.len(), episode.length);
        assert_eq!(seen[0], (0.0, 0.0));
        if seen.len() > 3 {
            assert_eq!(seen[3], (3.0, 1.0));
        }
    }

    #[test]
    fn stats_are_population_statistics() {
        let episodes: Vec<Episode> = [1.0, 3.0]
            .iter()
            .map(|&r| Episode {
                total_reward: r,
                length: 1,
                terminated: true,
            })
            .collect();
        let stats = ReturnStats::of(&episodes).unwrap();
        assert_eq!(
            (stats.mean, stats.std, stats.min, stats.max),
            (2.0, 1.0, 1.0, 3.0)
        );
        assert_eq!(ReturnStats::of(&[]), None);
    }
}
