//! The small dense solves the two formulations share: the Procrustes fit, a symmetric positive definite
//! solve, a general 6×6 solve and the minimum-norm solution of an underdetermined system.
//!
//! Every routine that iterates (the SVD behind the Procrustes fit) has an iteration limit and refuses
//! non-finite input, so that no input can make it spin.

use crate::scalar::Real;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};

/// 18×6: ∂q/∂t of the reduced formulation, and N, the null-space basis of J_η in the paper's.
pub type Matrix18x6 = SMatrix<f64, 18, 6>;

/// Sweeps allowed to an SVD: it converges in a few dozen on any finite matrix of these sizes.
pub const SVD_ITERATIONS: usize = 1000;

/// nalgebra's own convergence threshold for `svd`, so that a converging SVD gives the same result.
pub const SVD_EPS: f64 = 5.0 * f64::EPSILON;

/// True if every entry is finite: v·0 is 0 for a finite v and NaN otherwise, so one sum tells,
/// without a branch per entry.
pub fn finite<T: Real, const R: usize, const C: usize>(a: &SMatrix<T, R, C>) -> bool {
    a.iter().fold(0.0, |s, v| s + v.value() * 0.0) == 0.0
}

/// The proper rotation nearest to H, its polar factor: the orthogonal Procrustes fit R maximising
/// tr(Rᵀ H) for H = Σ (p_i − p) a_iᵀ. `None` if H is not finite or the SVD does not converge.
pub fn procrustes(h: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    if !finite(h) {
        return None;
    }
    let svd = h.try_svd(true, true, SVD_EPS, SVD_ITERATIONS)?;
    let (u, v_t) = (svd.u?, svd.v_t?);
    let flip = (u * v_t).determinant().signum();
    Some(u * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, flip)) * v_t)
}

/// X with A X = B for a symmetric positive definite A (its lower triangle is read), by Cholesky;
/// `None` if A is not positive definite (or holds a NaN). In `f64` the loops run over all of 0..N
/// with the triangle as a condition, so that they unroll completely at N = 6; in dual numbers (exact
/// derivatives, off the hot path) over the triangle only, at a fraction of the code.
#[allow(clippy::needless_range_loop)]
pub fn spd_solve<T: Real, const N: usize, const K: usize>(
    a: &SMatrix<T, N, N>,
    b: &SMatrix<T, N, K>,
) -> Option<SMatrix<T, N, K>> {
    let unroll = size_of::<T>() == size_of::<f64>();
    // The loop bounds: k < `below(j)` and i ≥ `from(j)` hold the triangle's.
    let below = |j: usize| if unroll { N } else { j };
    let from = |j: usize| if unroll { 0 } else { j };
    let mut l = [[T::zero(); N]; N];
    let mut inv = [T::zero(); N];
    for j in 0..N {
        let mut d = a[(j, j)];
        for k in 0..below(j) {
            if k < j {
                d -= l[j][k] * l[j][k];
            }
        }
        // Not positive, or NaN.
        if d.value().partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        let s = T::one() / d.sqrt();
        inv[j] = s;
        for i in from(j + 1)..N {
            if i > j {
                let mut v = a[(i, j)];
                for k in 0..below(j) {
                    if k < j {
                        v -= l[i][k] * l[j][k];
                    }
                }
                l[i][j] = v * s;
            }
        }
    }
    let mut x = *b;
    for c in 0..K {
        for i in 0..N {
            let mut v = x[(i, c)];
            for k in 0..below(i) {
                if k < i {
                    v -= l[i][k] * x[(k, c)];
                }
            }
            x[(i, c)] = v * inv[i];
        }
        for n in 0..N {
            let i = N - 1 - n;
            let mut v = x[(i, c)];
            for k in from(i + 1)..N {
                if k > i {
                    v -= l[k][i] * x[(k, c)];
                }
            }
            x[(i, c)] = v * inv[i];
        }
    }
    Some(x)
}

/// x with A x = b for a general 6×6 A given by its rows, by LU with partial pivoting; `None` at an
/// exactly zero pivot. Column 0 is eliminated from A into the working copy (A is not copied first),
/// then the others by `eliminate`; the back substitution's loops run over all of 0..6 as in
/// `spd_solve`.
#[allow(clippy::needless_range_loop)]
#[inline]
pub fn solve_rows<T: Real>(a: &[[T; 6]; 6], b: &Vector6<T>) -> Option<Vector6<T>> {
    let mut x: [T; 6] = (*b).into();
    let p = pivot(a, 0)?;
    x.swap(p, 0);
    let inv = T::one() / a[p][0];
    // Rows 0 and p swapped, then column 0 cleared below row 0 (and no longer read).
    let mut a: [[T; 6]; 6] = std::array::from_fn(|i| {
        let row = match i {
            0 => return a[p],
            _ if i == p => &a[0],
            _ => &a[i],
        };
        let f = row[0] * inv;
        x[i] -= f * x[0];
        std::array::from_fn(|j| if j == 0 { f } else { row[j] - f * a[p][j] })
    });
    if size_of::<T>() == size_of::<f64>() {
        // One call per column, each at a constant column: the whole elimination unrolls.
        eliminate(&mut a, &mut x, 1)?;
        eliminate(&mut a, &mut x, 2)?;
        eliminate(&mut a, &mut x, 3)?;
        eliminate(&mut a, &mut x, 4)?;
        eliminate(&mut a, &mut x, 5)?;
    } else {
        // Dual numbers (exact derivatives, off the hot path): a loop, at a fraction of the code.
        for k in 1..6 {
            eliminate(&mut a, &mut x, k)?;
        }
    }
    for n in 0..6 {
        let i = 5 - n;
        let mut v = x[i];
        for j in 0..6 {
            if j > i {
                v -= a[i][j] * x[j];
            }
        }
        x[i] = v / a[i][i];
    }
    Some(Vector6::from(x))
}

/// The pivot row of column k: the largest |a_ik|, i ≥ k; `None` if it is zero (or NaN).
#[inline(always)]
fn pivot<T: Real>(a: &[[T; 6]; 6], k: usize) -> Option<usize> {
    let mut p = k;
    let mut best = a[k][k].value().abs();
    for (i, row) in a.iter().enumerate().skip(k + 1) {
        if row[k].value().abs() > best {
            best = row[k].value().abs();
            p = i;
        }
    }
    (best != 0.0 && !best.is_nan()).then_some(p)
}

/// Column k of `solve_rows`' elimination: the pivot to row k, then column k cleared below it
/// (columns before k are done and no longer read); `None` at a zero (or NaN) pivot.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn eliminate<T: Real>(a: &mut [[T; 6]; 6], x: &mut [T; 6], k: usize) -> Option<()> {
    let p = pivot(a, k)?;
    for j in k..6 {
        (a[k][j], a[p][j]) = (a[p][j], a[k][j]);
    }
    x.swap(p, k);
    let inv = T::one() / a[k][k];
    for i in k + 1..6 {
        let f = a[i][k] * inv;
        for j in k + 1..6 {
            a[i][j] -= f * a[k][j];
        }
        x[i] -= f * x[k];
    }
    Some(())
}

/// The minimum-norm x with J x = r for a J of full row rank: x = Jᵀ (J Jᵀ)⁻¹ r; `None` if J Jᵀ is
/// not positive definite.
pub fn min_norm_solve<const R: usize, const C: usize>(
    j: &SMatrix<f64, R, C>,
    r: &SVector<f64, R>,
) -> Option<SVector<f64, C>> {
    spd_solve(&(j * j.transpose()), r).map(|y| j.transpose() * y)
}

/// The least-squares x of the full-column-rank system A x = y (QR); `None` if R is singular.
pub fn least_squares<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    y: &SVector<f64, R>,
) -> Option<SVector<f64, C>>
where
    nalgebra::Const<R>: nalgebra::DimMin<nalgebra::Const<C>, Output = nalgebra::Const<C>>,
{
    let qr = a.qr();
    qr.r().solve_upper_triangular(&(qr.q().transpose() * y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix6;

    fn spd() -> Matrix6<f64> {
        let a = Matrix6::from_fn(|i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { 9.0 } else { 0.0 }
        });
        a * a.transpose()
    }

    #[test]
    fn spd_solve_agrees_with_nalgebras_cholesky() {
        let a = spd();
        let b = Vector6::new(1.0, -2.0, 0.5, 3.0, -1.0, 2.0);
        let x = spd_solve(&a, &b).unwrap();
        let y = a.cholesky().unwrap().solve(&b);
        assert!((x - y).norm() < 1e-14 * y.norm());
        assert!(spd_solve(&(-a), &b).is_none());
        assert!(spd_solve(&Matrix6::from_element(f64::NAN), &b).is_none());
    }

    #[test]
    fn solve_rows_inverts_a_general_matrix() {
        // Rows reversed, so that every step pivots.
        let a = spd() + Matrix6::from_fn(|i, j| (i as f64) - (j as f64));
        let a = Matrix6::from_fn(|i, j| a[(5 - i, j)]);
        let b = Vector6::new(1.0, -2.0, 0.5, 3.0, -1.0, 2.0);
        let x = solve_rows(&a.transpose().data.0, &b).unwrap();
        assert!((a * x - b).norm() < 1e-12);
        assert!((x - a.lu().solve(&b).unwrap()).norm() < 1e-12 * x.norm());
        assert!(solve_rows(&[[0.0; 6]; 6], &b).is_none());
    }

    #[test]
    fn min_norm_solve_is_orthogonal_to_the_null_space() {
        let j = SMatrix::<f64, 2, 3>::new(1.0, 2.0, 0.0, 0.0, 1.0, 1.0);
        let r = nalgebra::Vector2::new(1.0, 2.0);
        let x = min_norm_solve(&j, &r).unwrap();
        assert!((j * x - r).norm() < 1e-14);
        // null(J) is spanned by (2, −1, 1); the minimum-norm solution has no part along it.
        assert!(x.dot(&Vector3::new(2.0, -1.0, 1.0)).abs() < 1e-14);
    }

    #[test]
    fn procrustes_recovers_a_rotation_and_refuses_non_finite_input() {
        let r = *nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 0.9).matrix();
        let h = r * Matrix3::from_diagonal(&Vector3::new(3.0, 2.0, 1.0));
        assert!((procrustes(&h).unwrap() - r).norm() < 1e-14);
        let mut bad = h;
        bad[(1, 2)] = f64::INFINITY;
        assert!(procrustes(&bad).is_none());
    }
}
