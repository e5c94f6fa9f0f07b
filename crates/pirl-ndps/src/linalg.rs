//! Dense symmetric positive-definite solves: what the GP surrogate and least squares share.

/// The lower Cholesky factor of the symmetric `a` (n×n), or `None` if it is not positive definite.
pub(crate) fn cholesky(a: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut l = vec![0.0; n * n];
    for j in 0..n {
        let mut d = a[j * n + j];
        for p in 0..j {
            d -= l[j * n + p] * l[j * n + p];
        }
        if d <= 0.0 || !d.is_finite() {
            return None;
        }
        let d = d.sqrt();
        l[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for p in 0..j {
                s -= l[i * n + p] * l[j * n + p];
            }
            l[i * n + j] = s / d;
        }
    }
    Some(l)
}

/// Solves `L y = b`.
pub(crate) fn forward(l: &[f64], n: usize, b: &[f64]) -> Vec<f64> {
    let mut y = b.to_vec();
    forward_columns(l, n, &mut y, 1);
    y
}

/// Solves `L Y = B` for `m` right-hand sides at once: `b` holds `B` (n×m, by rows) and is
/// overwritten by `Y`. Each column undergoes exactly the operations, in the same order, that
/// it would alone, so the answers are the same to the bit whatever `m`; across columns the
/// subtractions are independent, so the innermost loop vectorises, where one column's chain
/// of dependent subtractions waits on each before the next.
pub(crate) fn forward_columns(l: &[f64], n: usize, b: &mut [f64], m: usize) {
    for i in 0..n {
        let (solved, rest) = b.split_at_mut(i * m);
        let row = &mut rest[..m];
        for p in 0..i {
            let factor = l[i * n + p];
            for (y, known) in row.iter_mut().zip(&solved[p * m..(p + 1) * m]) {
                *y -= factor * known;
            }
        }
        let diagonal = l[i * n + i];
        for y in row.iter_mut() {
            *y /= diagonal;
        }
    }
}

/// Solves `L Lᵀ x = b`.
pub(crate) fn solve(l: &[f64], n: usize, b: &[f64]) -> Vec<f64> {
    let mut x = forward(l, n, b);
    for i in (0..n).rev() {
        for p in i + 1..n {
            x[i] -= l[p * n + i] * x[p];
        }
        x[i] /= l[i * n + i];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::{cholesky, forward, forward_columns};
    use pirl_core::SplitMix64;

    #[test]
    fn a_batch_of_right_hand_sides_is_solved_to_the_bit_as_each_alone() {
        let (n, m) = (13, 37);
        let mut rng = SplitMix64::new(7);
        // A symmetric positive-definite matrix: G Gᵀ plus the identity.
        let g: Vec<f64> = (0..n * n).map(|_| rng.next_f64() - 0.5).collect();
        let a: Vec<f64> = (0..n * n)
            .map(|ij| {
                let (i, j) = (ij / n, ij % n);
                (0..n).map(|p| g[i * n + p] * g[j * n + p]).sum::<f64>() + f64::from(u8::from(i == j))
            })
            .collect();
        let l = cholesky(&a, n).expect("positive definite");
        let b: Vec<f64> = (0..n * m).map(|_| rng.next_f64() * 10.0 - 5.0).collect();
        let mut together = b.clone();
        forward_columns(&l, n, &mut together, m);
        for c in 0..m {
            let column: Vec<f64> = (0..n).map(|i| b[i * m + c]).collect();
            let alone = forward(&l, n, &column);
            for i in 0..n {
                assert_eq!(
                    together[i * m + c].to_bits(),
                    alone[i].to_bits(),
                    "row {i}, column {c}"
                );
                // And it solves L y = b.
                let lhs: f64 = (0..=i).map(|p| l[i * n + p] * alone[p]).sum();
                assert!(
                    (lhs - column[i]).abs() < 1e-9,
                    "row {i}, column {c}: {lhs} against {}",
                    column[i]
                );
            }
        }
    }
}
