//! A uniform experience-replay buffer: a ring of transitions stored column-wise.

use crate::checkpoint::{CheckpointError, Store};
use pirl_core::SplitMix64;
use serde::{Deserialize, Serialize};

/// Transitions `(observation, action, reward, next observation, discount)`, where the discount
/// is the factor on the next observation's value: 0 at a terminal state, γ^k after k steps.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    capacity: usize,
    obs_dim: usize,
    act_dim: usize,
    obs: Vec<f32>,
    actions: Vec<f32>,
    rewards: Vec<f32>,
    next_obs: Vec<f32>,
    discount: Vec<f32>,
    len: usize,
    next: usize,
}

/// A sampled minibatch, row per transition.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    /// Observations, `size × obs_dim`.
    pub obs: Vec<f32>,
    /// Actions, `size × act_dim` (a discrete action is stored as its index).
    pub actions: Vec<f32>,
    /// Rewards (for n-step transitions, the discounted sum).
    pub rewards: Vec<f32>,
    /// Next observations.
    pub next_obs: Vec<f32>,
    /// The factor on the next observation's value (0 at terminal states).
    pub discount: Vec<f32>,
}

impl Replay {
    /// An empty buffer holding at most `capacity` transitions.
    pub fn new(capacity: usize, obs_dim: usize, act_dim: usize) -> Self {
        let capacity = capacity.max(1);
        Self {
            capacity,
            obs_dim,
            act_dim,
            obs: vec![0.0; capacity * obs_dim],
            actions: vec![0.0; capacity * act_dim],
            rewards: vec![0.0; capacity],
            next_obs: vec![0.0; capacity * obs_dim],
            discount: vec![0.0; capacity],
            len: 0,
            next: 0,
        }
    }

    /// How many transitions are stored.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the buffer is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Stores a transition, overwriting the oldest when full.
    pub fn push(&mut self, obs: &[f32], action: &[f32], reward: f32, next_obs: &[f32], discount: f32) {
        let i = self.next;
        self.obs[i * self.obs_dim..(i + 1) * self.obs_dim].copy_from_slice(obs);
        self.actions[i * self.act_dim..(i + 1) * self.act_dim].copy_from_slice(action);
        self.rewards[i] = reward;
        self.next_obs[i * self.obs_dim..(i + 1) * self.obs_dim].copy_from_slice(next_obs);
        self.discount[i] = discount;
        self.next = (self.next + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// Fills `batch` with `size` transitions drawn uniformly with replacement.
    pub fn sample(&self, rng: &mut SplitMix64, size: usize, batch: &mut Batch) {
        assert!(!self.is_empty(), "sampling an empty buffer");
        for v in [
            &mut batch.obs,
            &mut batch.actions,
            &mut batch.rewards,
            &mut batch.next_obs,
            &mut batch.discount,
        ] {
            v.clear();
        }
        for _ in 0..size {
            let i = (rng.next_u64() % self.len as u64) as usize;
            batch
                .obs
                .extend_from_slice(&self.obs[i * self.obs_dim..(i + 1) * self.obs_dim]);
            batch
                .actions
                .extend_from_slice(&self.actions[i * self.act_dim..(i + 1) * self.act_dim]);
            batch.rewards.push(self.rewards[i]);
            batch
                .next_obs
                .extend_from_slice(&self.next_obs[i * self.obs_dim..(i + 1) * self.obs_dim]);
            batch.discount.push(self.discount[i]);
        }
    }

    /// The stored observations, row per transition (for fitting a normaliser).
    pub fn observations(&self) -> &[f32] {
        &self.obs[..self.len * self.obs_dim]
    }
}

/// A replay buffer's shape and position, for checkpoints; its contents go in the tensor file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReplayMeta {
    capacity: usize,
    obs_dim: usize,
    act_dim: usize,
    len: usize,
    next: usize,
}

impl Replay {
    /// Puts the stored transitions under `replay.*` and returns the shape.
    pub fn save(&self, store: &mut Store) -> ReplayMeta {
        store.put("replay.obs", &self.obs[..self.len * self.obs_dim]);
        store.put("replay.actions", &self.actions[..self.len * self.act_dim]);
        store.put("replay.rewards", &self.rewards[..self.len]);
        store.put("replay.next_obs", &self.next_obs[..self.len * self.obs_dim]);
        store.put("replay.discount", &self.discount[..self.len]);
        ReplayMeta {
            capacity: self.capacity,
            obs_dim: self.obs_dim,
            act_dim: self.act_dim,
            len: self.len,
            next: self.next,
        }
    }

    /// The buffer [`Replay::save`] described.
    pub fn restore(meta: &ReplayMeta, store: &mut Store) -> Result<Self, CheckpointError> {
        let mut replay = Self::new(meta.capacity, meta.obs_dim, meta.act_dim);
        let len = meta.len.min(replay.capacity);
        let mut fill = |name: &str, width: usize, into: &mut Vec<f32>| -> Result<(), CheckpointError> {
            let values = store.take(name, Some(len * width))?;
            into[..values.len()].copy_from_slice(&values);
            Ok(())
        };
        fill("replay.obs", meta.obs_dim, &mut replay.obs)?;
        fill("replay.actions", meta.act_dim, &mut replay.actions)?;
        fill("replay.rewards", 1, &mut replay.rewards)?;
        fill("replay.next_obs", meta.obs_dim, &mut replay.next_obs)?;
        fill("replay.discount", 1, &mut replay.discount)?;
        replay.len = len;
        replay.next = meta.next % replay.capacity;
        Ok(replay)
    }
}
