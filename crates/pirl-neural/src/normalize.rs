//! Observation normalisation, fitted once on early experience and then frozen.

use serde::{Deserialize, Serialize};

/// `(x - mean) / std` per channel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Normalizer {
    /// Per-channel means.
    pub mean: Vec<f32>,
    /// Per-channel standard deviations (at least a small floor).
    pub std: Vec<f32>,
}

impl Normalizer {
    /// The identity on `dim` channels.
    pub fn identity(dim: usize) -> Self {
        Self {
            mean: vec![0.0; dim],
            std: vec![1.0; dim],
        }
    }

    /// Fitted to rows of `dim` values.
    pub fn fit(rows: &[f32], dim: usize) -> Self {
        let n = (rows.len() / dim.max(1)).max(1) as f64;
        let mut mean = vec![0.0f64; dim];
        let mut square = vec![0.0f64; dim];
        for row in rows.chunks_exact(dim) {
            for (j, v) in row.iter().enumerate() {
                mean[j] += f64::from(*v) / n;
                square[j] += f64::from(*v) * f64::from(*v) / n;
            }
        }
        let std = mean
            .iter()
            .zip(&square)
            .map(|(m, s)| ((s - m * m).max(0.0).sqrt().max(1e-3)) as f32)
            .collect();
        Self {
            mean: mean.into_iter().map(|m| m as f32).collect(),
            std,
        }
    }

    /// Writes the normalised `raw` into `out`.
    pub fn apply(&self, raw: &[f64], out: &mut [f32]) {
        for (((o, r), m), s) in out.iter_mut().zip(raw).zip(&self.mean).zip(&self.std) {
            *o = (*r as f32 - m) / s;
        }
    }
}
