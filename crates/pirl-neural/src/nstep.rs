//! n-step returns: folds the last n rewards of an episode into one transition.

use crate::replay::Replay;
use pirl_core::Step;
use std::collections::VecDeque;

/// The transitions of the current episode not yet long enough to store.
#[derive(Clone, Debug, Default)]
pub struct NStep {
    n: usize,
    gamma: f32,
    pending: VecDeque<(Vec<f32>, Vec<f32>, f32)>,
    /// Observation and action buffers of stored steps, reused so stepping does not allocate.
    spare: Vec<(Vec<f32>, Vec<f32>)>,
}

impl NStep {
    /// Returns over `n` steps (1: plain one-step transitions) with discount `gamma`.
    pub fn new(n: usize, gamma: f32) -> Self {
        Self {
            n: n.max(1),
            gamma,
            pending: VecDeque::new(),
            spare: Vec::new(),
        }
    }

    /// Records one step from `obs` by `action` to `next_obs`; stores every transition that is
    /// complete. A terminated episode ends in a terminal state; a truncated one from outside,
    /// so its last state is bootstrapped.
    pub fn push(&mut self, replay: &mut Replay, obs: &[f32], action: &[f32], next_obs: &[f32], step: Step) {
        self.pending
            .push_back((obs.to_vec(), action.to_vec(), step.reward as f32));
        if self.pending.len() == self.n {
            self.store_oldest(replay, next_obs, step.terminated);
        }
        if step.done() {
            while !self.pending.is_empty() {
                self.store_oldest(replay, next_obs, step.terminated);
            }
        }
    }

    fn store_oldest(&mut self, replay: &mut Replay, next_obs: &[f32], terminated: bool) {
        let mut ret = 0.0;
        let mut factor = 1.0;
        for (_, _, r) in &self.pending {
            ret += factor * r;
            factor *= self.gamma;
        }
        let discount = if terminated { 0.0 } else { factor };
        let (obs, action, _) = self.pending.pop_front().expect("a pending step");
        replay.push(&obs, &action, ret, next_obs, discount);
        self.spare.push((obs, action));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::replay::Batch;
    use pirl_core::SplitMix64;

    #[test]
    fn three_step_returns_fold_rewards_and_discounts() {
        let mut replay = Replay::new(10, 1, 1);
        let mut nstep = NStep::new(3, 0.5);
        for t in 0..4 {
            let done = t == 3;
            let step = Step {
                reward: 1.0,
                terminated: done,
                truncated: false,
            };
            nstep.push(&mut replay, &[t as f32], &[0.0], &[t as f32 + 1.0], step);
        }
        assert_eq!(replay.len(), 4);
        let mut batch = Batch::default();
        let mut rng = SplitMix64::new(0);
        replay.sample(&mut rng, 200, &mut batch);
        for i in 0..200 {
            let (start, reward, discount, next) = (
                batch.obs[i],
                batch.rewards[i],
                batch.discount[i],
                batch.next_obs[i],
            );
            match start as i32 {
                // Full windows: 1 + 0.5 + 0.25, bootstrapped with 0.5³ from three steps on.
                0 => assert_eq!((reward, discount, next), (1.75, 0.125, 3.0)),
                // Windows cut by the terminal state at step 3: no bootstrap.
                1 => assert_eq!((reward, discount, next), (1.75, 0.0, 4.0)),
                2 => assert_eq!((reward, discount, next), (1.5, 0.0, 4.0)),
                _ => assert_eq!((reward, discount, next), (1.0, 0.0, 4.0)),
            }
        }
    }
}
