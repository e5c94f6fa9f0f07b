//! Multi-layer perceptrons with hand-written backpropagation.
//!
//! All parameters live in one flat vector, so that optimisers, target networks (copies and
//! Polyak averages) and checkpoints treat a network as one slice. Layer `l` stores its weights
//! as an `inputs × outputs` row-major block followed by its biases.

use crate::matrix::gemm;
use pirl_core::SplitMix64;
use serde::{Deserialize, Serialize};

/// The nonlinearity after the last layer (hidden layers use ReLU).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutputActivation {
    /// No nonlinearity: Q-values, critics.
    Linear,
    /// `tanh`, for actors with bounded actions.
    Tanh,
}

/// A fully connected network: ReLU between layers, [`OutputActivation`] after the last.
#[derive(Clone, Debug, PartialEq)]
pub struct Mlp {
    sizes: Vec<usize>,
    output: OutputActivation,
    /// Every layer's weights then biases, in layer order.
    pub params: Vec<f32>,
}

/// What a forward pass keeps for the backward pass: each layer's output for the batch.
#[derive(Clone, Debug, Default)]
pub struct Activations {
    batch: usize,
    /// `layers[0]` is the input; `layers[l]` the output of layer `l` after its nonlinearity.
    layers: Vec<Vec<f32>>,
    /// Scratch for the gradient flowing back through each layer.
    deltas: Vec<Vec<f32>>,
}

impl Activations {
    /// The network's output for the batch of the last forward pass.
    pub fn output(&self) -> &[f32] {
        self.layers.last().map_or(&[], Vec::as_slice)
    }
}

impl Mlp {
    /// A network with layer sizes `sizes` (input first, output last), initialised as PyTorch's
    /// `nn.Linear` is: weights and biases uniform in ±1/√inputs.
    pub fn new(sizes: &[usize], output: OutputActivation, rng: &mut SplitMix64) -> Self {
        assert!(
            sizes.len() >= 2 && sizes.iter().all(|&s| s > 0),
            "a network needs layer sizes"
        );
        let count = sizes.windows(2).map(|w| w[0] * w[1] + w[1]).sum();
        let mut params = Vec::with_capacity(count);
        for w in sizes.windows(2) {
            let bound = 1.0 / (w[0] as f64).sqrt();
            for _ in 0..w[0] * w[1] + w[1] {
                params.push(((rng.next_f64() * 2.0 - 1.0) * bound) as f32);
            }
        }
        Self {
            sizes: sizes.to_vec(),
            output,
            params,
        }
    }

    /// A network with these sizes and parameters (from a checkpoint), if they fit.
    pub fn from_params(sizes: &[usize], output: OutputActivation, params: Vec<f32>) -> Option<Self> {
        let count: usize = sizes.windows(2).map(|w| w[0] * w[1] + w[1]).sum();
        (sizes.len() >= 2 && params.len() == count).then(|| Self {
            sizes: sizes.to_vec(),
            output,
            params,
        })
    }

    /// Layer sizes, input first.
    pub fn sizes(&self) -> &[usize] {
        &self.sizes
    }

    /// The output nonlinearity.
    pub fn output_kind(&self) -> OutputActivation {
        self.output
    }

    /// The input width.
    pub fn inputs(&self) -> usize {
        self.sizes[0]
    }

    /// The output width.
    pub fn outputs(&self) -> usize {
        *self.sizes.last().expect("at least two sizes")
    }

    /// Runs a batch of `batch` rows of `inputs()` values; the result is `acts.output()`.
    pub fn forward(&self, input: &[f32], batch: usize, acts: &mut Activations) {
        assert_eq!(input.len(), batch * self.inputs(), "input shape");
        let layers = self.sizes.len() - 1;
        acts.batch = batch;
        acts.layers.resize_with(layers + 1, Vec::new);
        acts.layers[0].clear();
        acts.layers[0].extend_from_slice(input);
        let mut offset = 0;
        for l in 0..layers {
            let (fan_in, fan_out) = (self.sizes[l], self.sizes[l + 1]);
            let weights = &self.params[offset..offset + fan_in * fan_out];
            let biases = &self.params[offset + fan_in * fan_out..offset + fan_in * fan_out + fan_out];
            offset += fan_in * fan_out + fan_out;
            let (before, after) = acts.layers.split_at_mut(l + 1);
            let out = &mut after[0];
            out.clear();
            for _ in 0..batch {
                out.extend_from_slice(biases);
            }
            gemm(
                batch, fan_in, fan_out, &before[l], false, weights, false, 1.0, out,
            );
            let last = l + 1 == layers;
            match (last, self.output) {
                (false, _) => out.iter_mut().for_each(|v| *v = v.max(0.0)),
                (true, OutputActivation::Tanh) => out.iter_mut().for_each(|v| *v = v.tanh()),
                (true, OutputActivation::Linear) => {}
            }
        }
    }

    /// Backpropagates `grad_output` (d loss / d output, one row per batch row) through the
    /// last forward pass: adds d loss / d params into `grads`, and writes d loss / d input into
    /// `grad_input` if given.
    pub fn backward(
        &self,
        acts: &mut Activations,
        grad_output: &[f32],
        grads: &mut [f32],
        grad_input: Option<&mut Vec<f32>>,
    ) {
        let batch = acts.batch;
        let layers = self.sizes.len() - 1;
        assert_eq!(grad_output.len(), batch * self.outputs(), "gradient shape");
        assert_eq!(grads.len(), self.params.len(), "gradient buffer");
        acts.deltas.resize_with(layers + 1, Vec::new);
        let mut delta = std::mem::take(&mut acts.deltas[layers]);
        delta.clear();
        delta.extend_from_slice(grad_output);
        let mut offset = self.params.len();
        for l in (0..layers).rev() {
            let (fan_in, fan_out) = (self.sizes[l], self.sizes[l + 1]);
            offset -= fan_in * fan_out + fan_out;
            let out = &acts.layers[l + 1];
            // Through the nonlinearity: from d/d(output) to d/d(pre-activation).
            match (l + 1 == layers, self.output) {
                (false, _) => delta.iter_mut().zip(out).for_each(|(d, a)| {
                    if *a <= 0.0 {
                        *d = 0.0
                    }
                }),
                (true, OutputActivation::Tanh) => {
                    delta.iter_mut().zip(out).for_each(|(d, a)| *d *= 1.0 - a * a)
                }
                (true, OutputActivation::Linear) => {}
            }
            let (weight_grads, bias_grads) =
                grads[offset..offset + fan_in * fan_out + fan_out].split_at_mut(fan_in * fan_out);
            gemm(
                fan_in,
                batch,
                fan_out,
                &acts.layers[l],
                true,
                &delta,
                false,
                1.0,
                weight_grads,
            );
            for row in delta.chunks_exact(fan_out) {
                bias_grads.iter_mut().zip(row).for_each(|(g, d)| *g += d);
            }
            if l > 0 || grad_input.is_some() {
                let weights = &self.params[offset..offset + fan_in * fan_out];
                let mut previous = std::mem::take(&mut acts.deltas[l]);
                previous.clear();
                previous.resize(batch * fan_in, 0.0);
                gemm(
                    batch,
                    fan_out,
                    fan_in,
                    &delta,
                    false,
                    weights,
                    true,
                    0.0,
                    &mut previous,
                );
                acts.deltas[l + 1] = delta;
                delta = previous;
            }
        }
        if let Some(grad_input) = grad_input {
            grad_input.clear();
            grad_input.extend_from_slice(&delta);
        }
        acts.deltas[0] = delta;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The loss ½‖output‖², whose gradient with respect to the output is the output itself.
    fn loss(net: &Mlp, input: &[f32], batch: usize) -> f64 {
        let mut acts = Activations::default();
        net.forward(input, batch, &mut acts);
        acts.output()
            .iter()
            .map(|&v| 0.5 * f64::from(v) * f64::from(v))
            .sum()
    }

    #[test]
    fn gradients_match_finite_differences() {
        for output in [OutputActivation::Linear, OutputActivation::Tanh] {
            let mut rng = SplitMix64::new(3);
            let net = Mlp::new(&[3, 5, 4, 2], output, &mut rng);
            let batch = 4;
            let input: Vec<f32> = (0..batch * 3)
                .map(|_| rng.next_f64() as f32 * 2.0 - 1.0)
                .collect();
            let mut acts = Activations::default();
            net.forward(&input, batch, &mut acts);
            let grad_output = acts.output().to_vec();
            let mut grads = vec![0.0; net.params.len()];
            let mut grad_input = Vec::new();
            net.backward(&mut acts, &grad_output, &mut grads, Some(&mut grad_input));
            let h = 1e-3;
            for i in (0..net.params.len()).step_by(3) {
                let mut plus = net.clone();
                plus.params[i] += h;
                let mut minus = net.clone();
                minus.params[i] -= h;
                let numeric =
                    (loss(&plus, &input, batch) - loss(&minus, &input, batch)) / (2.0 * f64::from(h));
                assert!(
                    (numeric - f64::from(grads[i])).abs() < 2e-3,
                    "param {i}: {numeric} vs {}",
                    grads[i]
                );
            }
            for i in 0..input.len() {
                let mut plus = input.clone();
                plus[i] += h;
                let mut minus = input.clone();
                minus[i] -= h;
                let numeric = (loss(&net, &plus, batch) - loss(&net, &minus, batch)) / (2.0 * f64::from(h));
                assert!((numeric - f64::from(grad_input[i])).abs() < 2e-3, "input {i}");
            }
        }
    }
}
