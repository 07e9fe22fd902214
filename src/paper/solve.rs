//! The least-squares solve of the paper plant's hot path: Householder QR applied to the right-hand side on
//! the way, Q never formed (`crate::linalg::least_squares` forms it).

use nalgebra::{SMatrix, SVector};

/// The least-squares x of A x = y for an A of full column rank, by Householder QR applied to y on the
/// way (Q is never formed); `None` if a column is exactly dependent on the previous ones, or not finite.
pub(super) fn least_squares<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    y: &SVector<f64, R>,
) -> Option<SVector<f64, C>> {
    let (mut a, mut y) = (*a, *y);
    let mut diag = [0.0; C];
    for k in 0..C {
        let norm = (k..R).map(|i| a[(i, k)] * a[(i, k)]).sum::<f64>().sqrt();
        if norm.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) || !norm.is_finite() {
            return None;
        }
        // H = I − v vᵀ / (norm (norm + |x_k|)), v = x − α e_k, α = −sign(x_k) norm: H x = α e_k.
        let x_k = a[(k, k)];
        let alpha = if x_k > 0.0 { -norm } else { norm };
        a[(k, k)] = x_k - alpha;
        let beta = 1.0 / (norm * (norm + x_k.abs()));
        for j in k + 1..C {
            let s = beta * (k..R).map(|i| a[(i, k)] * a[(i, j)]).sum::<f64>();
            for i in k..R {
                a[(i, j)] -= s * a[(i, k)];
            }
        }
        let s = beta * (k..R).map(|i| a[(i, k)] * y[i]).sum::<f64>();
        for i in k..R {
            y[i] -= s * a[(i, k)];
        }
        diag[k] = alpha;
    }
    let mut x = SVector::<f64, C>::zeros();
    for k in (0..C).rev() {
        let v = y[k] - (k + 1..C).map(|j| a[(k, j)] * x[j]).sum::<f64>();
        x[k] = v / diag[k];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn least_squares_has_a_residual_orthogonal_to_the_columns() {
        let m = SMatrix::<f64, 5, 3>::from_fn(|i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { 4.0 } else { 0.0 }
        });
        let y = SVector::<f64, 5>::new(1.0, 2.0, -1.0, 0.5, 3.0);
        let x = least_squares(&m, &y).unwrap();
        // The normal equations, independently: Aᵀ (A x − y) = 0.
        assert!((m.transpose() * (m * x - y)).norm() < 1e-12 * y.norm());
        let mut dependent = m;
        dependent.set_column(2, &SVector::<f64, 5>::zeros());
        assert!(least_squares(&dependent, &y).is_none());
    }
}
