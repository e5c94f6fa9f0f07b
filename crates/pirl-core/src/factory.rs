//! Where environments come from: a source that makes fresh ones, as parallel rollouts and
//! searches need one per worker.

use crate::{Env, TimeLimit};
use std::sync::Arc;

/// A source of fresh environments of one kind, each already truncating its episodes at the
/// step limit (Gymnasium's registered `max_episode_steps`). A registry entry is one; so is
/// [`env_factory`] over a closure.
pub trait EnvFactory: Sync {
    /// The environments' name, for program headers and logs (`CartPole-v0`).
    fn id(&self) -> &str;

    /// A fresh environment, before its first reset, truncated at [`EnvFactory::max_steps`].
    fn make(&self) -> Box<dyn Env>;

    /// The step limit of an episode.
    fn max_steps(&self) -> usize;

    /// The highest return an episode can have, where it is reached in practice (a search that
    /// reaches it stops there); `None` by default.
    fn max_return(&self) -> Option<f64> {
        None
    }
}

/// Environments made by a closure, named `id` and truncated at `max_steps`: the way to bring
/// an environment of one's own to a search.
///
/// ```
/// use pirl_core::{env_factory, EnvFactory, Env};
/// # use pirl_core::{Action, ActionSpace, BoxSpace, EnvError, Step};
/// # struct Coin(BoxSpace, ActionSpace);
/// # impl Env for Coin {
/// #     fn id(&self) -> &str { "Coin" }
/// #     fn observation_space(&self) -> &BoxSpace { &self.0 }
/// #     fn action_space(&self) -> &ActionSpace { &self.1 }
/// #     fn reset(&mut self, _: Option<u64>, obs: &mut [f64]) { obs[0] = 0.0 }
/// #     fn step(&mut self, _: &Action, obs: &mut [f64]) -> Result<Step, EnvError> {
/// #         obs[0] = 0.0;
/// #         Ok(Step { reward: 1.0, terminated: false, truncated: false })
/// #     }
/// # }
/// # fn coin() -> Coin {
/// #     Coin(
/// #         BoxSpace::new(["x"], vec![-1.0], vec![1.0]).unwrap(),
/// #         ActionSpace::discrete(["heads", "tails"]).unwrap(),
/// #     )
/// # }
/// let coins = env_factory("Coin-v0", 50, coin).with_max_return(50.0);
/// assert_eq!(coins.id(), "Coin-v0");
/// assert_eq!(coins.max_return(), Some(50.0));
/// assert_eq!(coins.make().id(), "Coin-v0");
/// ```
pub fn env_factory<E, F>(id: impl Into<String>, max_steps: usize, make: F) -> FnFactory<F>
where
    E: Env + 'static,
    F: Fn() -> E + Sync,
{
    FnFactory {
        id: id.into(),
        max_steps,
        max_return: None,
        make,
    }
}

/// The [`EnvFactory`] [`env_factory`] returns.
#[derive(Clone, Debug)]
pub struct FnFactory<F> {
    id: String,
    max_steps: usize,
    max_return: Option<f64>,
    make: F,
}

impl<F> FnFactory<F> {
    /// States the highest return an episode can have, which a search stops at.
    pub fn with_max_return(mut self, max_return: f64) -> Self {
        self.max_return = Some(max_return);
        self
    }
}

impl<E, F> EnvFactory for FnFactory<F>
where
    E: Env + 'static,
    F: Fn() -> E + Sync,
{
    fn id(&self) -> &str {
        &self.id
    }

    fn make(&self) -> Box<dyn Env> {
        Box::new(TimeLimit::new((self.make)(), self.max_steps).named(self.id.clone()))
    }

    fn max_steps(&self) -> usize {
        self.max_steps
    }

    fn max_return(&self) -> Option<f64> {
        self.max_return
    }
}

/// Shared environments are environments: a search, a trainer and an evaluator can hold one
/// source between them.
impl<F: EnvFactory + Send + ?Sized> EnvFactory for Arc<F> {
    fn id(&self) -> &str {
        (**self).id()
    }

    fn make(&self) -> Box<dyn Env> {
        (**self).make()
    }

    fn max_steps(&self) -> usize {
        (**self).max_steps()
    }

    fn max_return(&self) -> Option<f64> {
        (**self).max_return()
    }
}
