//! The small dense solves of the paper plant's hot path that `crate::linalg` does not offer: a Cholesky
//! factor kept for several right-hand sides, and a Householder least-squares solve that never forms Q.

use nalgebra::{SMatrix, SVector};

/// The Cholesky factor L (A = L Lᵀ) of a symmetric positive definite A, kept to solve several times.
#[derive(Clone, Debug)]
pub(super) struct Cholesky<const N: usize> {
    /// L by rows below the diagonal; `inv[j]` = 1 / L_jj.
    l: [[f64; N]; N],
    inv: [f64; N],
}

impl<const N: usize> Cholesky<N> {
    /// The factor of A from its lower triangle; `None` if A is not positive definite (or holds a NaN).
    #[allow(clippy::needless_range_loop)]
    pub(super) fn new(a: &SMatrix<f64, N, N>) -> Option<Self> {
        let mut l = [[0.0; N]; N];
        let mut inv = [0.0; N];
        for j in 0..N {
            let mut d = a[(j, j)];
            for k in 0..N {
                if k < j {
                    d -= l[j][k] * l[j][k];
                }
            }
            // Not positive, or NaN.
            if d.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            let s = 1.0 / d.sqrt();
            inv[j] = s;
            for i in 0..N {
                if i > j {
                    let mut v = a[(i, j)];
                    for k in 0..N {
                        if k < j {
                            v -= l[i][k] * l[j][k];
                        }
                    }
                    l[i][j] = v * s;
                }
            }
        }
        Some(Self { l, inv })
    }

    /// A⁻¹ b.
    #[allow(clippy::needless_range_loop)]
    pub(super) fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let (l, inv) = (&self.l, &self.inv);
        let mut x = [0.0; N];
        for i in 0..N {
            let mut v = b[i];
            for k in 0..N {
                if k < i {
                    v -= l[i][k] * x[k];
                }
            }
            x[i] = v * inv[i];
        }
        for n in 0..N {
            let i = N - 1 - n;
            let mut v = x[i];
            for k in 0..N {
                if k > i {
                    v -= l[k][i] * x[k];
                }
            }
            x[i] = v * inv[i];
        }
        SVector::from(x)
    }
}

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
    use nalgebra::{Matrix3, Vector3};

    fn a() -> SMatrix<f64, 5, 3> {
        SMatrix::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { 4.0 } else { 0.0 })
    }

    #[test]
    fn cholesky_solves_and_refuses_an_indefinite_matrix() {
        let m = a().transpose() * a();
        let b = Vector3::new(1.0, -2.0, 0.5);
        let x = Cholesky::new(&m).unwrap().solve(&b);
        assert!((m * x - b).norm() < 1e-13 * b.norm());
        assert!(Cholesky::new(&(-m)).is_none());
        assert!(Cholesky::new(&Matrix3::from_element(f64::NAN)).is_none());
    }

    #[test]
    fn least_squares_has_a_residual_orthogonal_to_the_columns() {
        let m = a();
        let y = SVector::<f64, 5>::new(1.0, 2.0, -1.0, 0.5, 3.0);
        let x = least_squares(&m, &y).unwrap();
        // The normal equations, independently: Aᵀ (A x − y) = 0.
        assert!((m.transpose() * (m * x - y)).norm() < 1e-12 * y.norm());
        let mut dependent = m;
        dependent.set_column(2, &m.column(0).clone_owned());
        dependent.set_column(0, &SVector::<f64, 5>::zeros());
        assert!(least_squares(&dependent, &y).is_none());
    }
}
