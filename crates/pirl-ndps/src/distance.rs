//! The imitation distance: how far a program's actions are from the oracle's on a set of
//! histories. NDPS picks, among candidates, the one at the smallest distance.

use crate::histories::Labels;

/// How discrete mismatches are weighed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Weighting {
    /// Every mismatch counts 1: the number of histories where the program disagrees.
    #[default]
    Uniform,
    /// A mismatch counts what it costs by the oracle's Q-values, Q(h, oracle's action) −
    /// Q(h, program's action), as VIPER weighs its samples; equally good actions cost nothing.
    /// Falls back to uniform weights when the oracle has no Q-values.
    QGap,
}

/// The distance of discrete actions `chosen` (one per history, as the program's output values)
/// from the oracle's.
pub fn discrete_distance(chosen: &[f64], labels: &Labels, weighting: Weighting) -> f64 {
    let Labels::Discrete { actions, q, n } = labels else {
        panic!("discrete distance over continuous labels");
    };
    assert_eq!(chosen.len(), actions.len(), "one output per history");
    let mut total = 0.0;
    for (i, (&value, &oracle)) in chosen.iter().zip(actions).enumerate() {
        let program = value as usize;
        if program == oracle && value.fract() == 0.0 {
            continue;
        }
        total += match (weighting, q) {
            (Weighting::QGap, Some(q)) if value >= 0.0 && program < *n => {
                let row = &q[i * n..(i + 1) * n];
                f64::from((row[oracle] - row[program]).max(0.0))
            }
            _ => 1.0,
        };
    }
    total
}

/// The summed Euclidean distance of continuous actions from the oracle's: `program[j]` and
/// `oracle[j]` hold output j on every history, and `scales[j]` divides that output's
/// differences (so that outputs of different ranges weigh alike).
pub fn continuous_distance(program: &[&[f64]], oracle: &[&[f64]], scales: &[f64]) -> f64 {
    assert_eq!(program.len(), oracle.len(), "one column per action output");
    let histories = oracle.first().map_or(0, |column| column.len());
    (0..histories)
        .map(|i| {
            program
                .iter()
                .zip(oracle)
                .zip(scales)
                .map(|((program, oracle), scale)| ((program[i] - oracle[i]) / scale).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mismatches_are_counted_or_weighed_by_q_gap() {
        let labels = Labels::Discrete {
            actions: vec![0, 1, 1],
            q: Some(vec![1.0, 0.5, 0.0, 2.0, 3.0, 3.0]),
            n: 2,
        };
        assert_eq!(
            discrete_distance(&[0.0, 1.0, 1.0], &labels, Weighting::Uniform),
            0.0
        );
        assert_eq!(
            discrete_distance(&[1.0, 0.0, 0.0], &labels, Weighting::Uniform),
            3.0
        );
        // Gaps: 1.0 - 0.5, 2.0 - 0.0, and 3.0 - 3.0 (equally good actions cost nothing).
        assert_eq!(discrete_distance(&[1.0, 0.0, 0.0], &labels, Weighting::QGap), 2.5);
    }

    #[test]
    fn continuous_distance_sums_scaled_euclidean_norms() {
        let (oracle_steer, oracle_accel) = ([0.0, 1.0], [0.0, 0.0]);
        let (steer, accel) = ([3.0, 1.0], [8.0, 0.0]);
        // History 0: sqrt(3² + (8/2)²) = 5; history 1: 0.
        let distance = continuous_distance(&[&steer, &accel], &[&oracle_steer, &oracle_accel], &[1.0, 2.0]);
        assert_eq!(distance, 5.0);
    }
}
