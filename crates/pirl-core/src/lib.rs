//! The shared vocabulary of pirl.
//!
//! Every other crate speaks in these terms: [`BoxSpace`] and [`ActionSpace`] describe what an
//! environment observes and accepts (each observed channel carries a sensor name, so programs can
//! say `h_TrackPos`), an [`Action`] is what a policy returns, a [`History`] is the fixed window of
//! recent observations a policy reads, and the [`Env`] and [`Policy`] traits follow Gymnasium's
//! conventions (`reset` with a seed; `step` returns reward, `terminated` and `truncated`).
//! [`rollout`] runs a policy for many seeded episodes, in parallel, with results that do not
//! depend on the thread count. An [`EnvFactory`] makes fresh environments of one kind (a
//! registry entry, or [`env_factory`] over a closure), and an [`Oracle`] is what a program
//! search imitates (a network, or any closure from a history to an action).

#![warn(missing_docs)]

mod action;
mod decimal;
mod env;
mod factory;
mod files;
mod history;
mod objective;
mod oracle;
mod policy;
mod rollout;
mod seed;
mod space;
pub mod stop;

pub use action::Action;
pub use decimal::{round_to, rounded, trimmed_decimal};
pub use env::{Env, EnvError, Step, TimeLimit};
pub use factory::{env_factory, EnvFactory, FnFactory};
pub use files::{lock_dir, write_atomically, DirLock, LOCK_FILE};
pub use history::{History, DEFAULT_WINDOW};
pub use objective::{MeanReturn, Objective};
pub use oracle::Oracle;
pub use policy::Policy;
pub use rollout::{rollout, rollout_range, run_episode, Episode, ReturnStats};
pub use seed::{episode_seed, SplitMix64};
pub use space::{ActionSpace, BoxSpace, SpaceError};
