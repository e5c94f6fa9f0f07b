//! Adam (Kingma and Ba, 2015) over a flat parameter vector, with global-norm gradient clipping.

/// Adam's state for one parameter vector.
#[derive(Clone, Debug, PartialEq)]
pub struct Adam {
    /// The learning rate.
    pub lr: f32,
    beta1: f32,
    beta2: f32,
    eps: f32,
    m: Vec<f32>,
    v: Vec<f32>,
    t: i32,
}

impl Adam {
    /// Adam for `params` parameters with PyTorch's defaults (β = 0.9, 0.999; ε = 1e-8).
    pub fn new(params: usize, lr: f32) -> Self {
        Self {
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            m: vec![0.0; params],
            v: vec![0.0; params],
            t: 0,
        }
    }

    /// One update of `params` along `grads`.
    pub fn step(&mut self, params: &mut [f32], grads: &[f32]) {
        self.t += 1;
        let correction1 = 1.0 - self.beta1.powi(self.t);
        let correction2 = 1.0 - self.beta2.powi(self.t);
        let step = self.lr / correction1;
        for (((p, g), m), v) in params.iter_mut().zip(grads).zip(&mut self.m).zip(&mut self.v) {
            *m = self.beta1 * *m + (1.0 - self.beta1) * g;
            *v = self.beta2 * *v + (1.0 - self.beta2) * g * g;
            *p -= step * *m / ((*v / correction2).sqrt() + self.eps);
        }
    }

    /// Puts the moment estimates under `name.m` and `name.v`; returns the step count.
    pub fn save(&self, store: &mut crate::checkpoint::Store, name: &str) -> i32 {
        store.put(&format!("{name}.m"), &self.m);
        store.put(&format!("{name}.v"), &self.v);
        self.t
    }

    /// Restores what [`Adam::save`] put, checking the sizes against this optimiser's.
    pub fn restore(
        &mut self,
        store: &mut crate::checkpoint::Store,
        name: &str,
        t: i32,
    ) -> Result<(), crate::checkpoint::CheckpointError> {
        self.m = store.take(&format!("{name}.m"), Some(self.m.len()))?;
        self.v = store.take(&format!("{name}.v"), Some(self.v.len()))?;
        self.t = t;
        Ok(())
    }
}

/// Scales `grads` down so that their Euclidean norm is at most `max_norm`.
pub fn clip_grad_norm(grads: &mut [f32], max_norm: f32) {
    let norm = grads.iter().map(|g| f64::from(*g).powi(2)).sum::<f64>().sqrt() as f32;
    if norm > max_norm {
        let scale = max_norm / (norm + 1e-6);
        grads.iter_mut().for_each(|g| *g *= scale);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn adam_minimises_a_quadratic() {
        let mut x = vec![3.0f32, -2.0];
        let mut adam = Adam::new(2, 0.1);
        for _ in 0..500 {
            let grads: Vec<f32> = x.iter().map(|v| 2.0 * v).collect();
            adam.step(&mut x, &grads);
        }
        assert!(x.iter().all(|v| v.abs() < 1e-2), "{x:?}");
    }

    #[test]
    fn clipping_bounds_the_norm() {
        let mut g = vec![3.0, 4.0];
        clip_grad_norm(&mut g, 1.0);
        assert!((g[0] - 0.6).abs() < 1e-5 && (g[1] - 0.8).abs() < 1e-5);
        let mut small = vec![0.3, 0.4];
        clip_grad_norm(&mut small, 1.0);
        assert_eq!(small, vec![0.3, 0.4]);
    }
}
