//! The reduced formulation's per-leg terms, kept leg by leg: one array per quantity over the six legs
//! (structure of arrays), so that the loops over the legs vectorize; and the mass of each leg's top
//! joint carried to the platform's twist, Tᵀ A T.

use crate::scalar::Real;
use nalgebra::{Matrix6, Vector3};
use std::array::from_fn;

/// One number per leg.
pub(super) type Six<T> = [T; 6];

/// A 3-vector per leg, axis by axis: `v[k][n]` is component k of leg n's.
pub(super) type Legs3<T> = [Six<T>; 3];

/// Leg n's vector of `v`.
pub(super) fn leg_of<T: Real>(v: &Legs3<T>, n: usize) -> Vector3<T> {
    Vector3::new(v[0][n], v[1][n], v[2][n])
}

/// Leg n's vector of `v` := a.
pub(super) fn set_leg<T: Real>(v: &mut Legs3<T>, n: usize, a: &Vector3<T>) {
    (v[0][n], v[1][n], v[2][n]) = (a.x, a.y, a.z);
}

/// Σ over the legs, in pairs of legs (so that it vectorizes).
pub(super) fn total<T: Real>(a: &Six<T>) -> T {
    (a[0] + a[2] + a[4]) + (a[1] + a[3] + a[5])
}

/// Index of element (i, j), j ≤ i, of a symmetric 6×6 matrix's lower triangle, row by row.
pub(super) const fn tri(i: usize, j: usize) -> usize {
    i * (i + 1) / 2 + j
}

/// Tᵀ A T, T = [I, S], S = −[r]×, of the 3×3 mass A = k I + a u uᵀ + b w wᵀ, w = e_y × u =
/// (u_z, 0, −u_x), at the point r (from p): [A, ·; Sᵀ A, Sᵀ A S], its lower triangle (`tri`).
/// Sᵀ A = [r]× A column by column, and Sᵀ A S = (Sᵀ A) [r]×ᵀ row by row.
#[inline(always)]
pub(super) fn frame_mass<T: Real>(k: T, a: T, u: &Vector3<T>, b: T, r: &Vector3<T>) -> [T; 21] {
    let au = u * a;
    // b w = (b_z, 0, −b_x)
    let (b_x, b_z) = (u.x * b, u.z * b);
    let (xx, yx, yy, zx, zy, zz) = (
        au.x * u.x + b_z * u.z + k,
        au.y * u.x,
        au.y * u.y + k,
        au.z * u.x - b_x * u.z,
        au.z * u.y,
        au.z * u.z + b_x * u.x + k,
    );
    let sa = [
        r.cross(&Vector3::new(xx, yx, zx)),
        r.cross(&Vector3::new(yx, yy, zy)),
        r.cross(&Vector3::new(zx, zy, zz)),
    ];
    let sas: [Vector3<T>; 3] = from_fn(|i| r.cross(&Vector3::new(sa[0][i], sa[1][i], sa[2][i])));
    let mut t = [T::zero(); 21];
    (t[0], t[1], t[2], t[3], t[4], t[5]) = (xx, yx, yy, zx, zy, zz);
    for i in 0..3 {
        for j in 0..3 {
            t[tri(3 + i, j)] = sa[j][i];
            if j <= i {
                t[tri(3 + i, 3 + j)] = sas[i][j];
            }
        }
    }
    t
}

/// The symmetric matrix of a lower triangle (`tri`).
pub(super) fn symmetric<T: Real>(t: &[T; 21]) -> Matrix6<T> {
    Matrix6::from_fn(|i, j| t[if j <= i { tri(i, j) } else { tri(j, i) }])
}

/// Σ_n Tᵀ A_n T over the legs (`frame_mass` with the legs' k, a, u, b, r).
pub(super) fn legs_mass<T: Real>(
    k: &Six<T>,
    a: &Six<T>,
    u: &Legs3<T>,
    b: &Six<T>,
    r: &Legs3<T>,
) -> Matrix6<T> {
    let mut each = [[T::zero(); 6]; 21];
    for n in 0..6 {
        let t = frame_mass(k[n], a[n], &leg_of(u, n), b[n], &leg_of(r, n));
        for (e, v) in each.iter_mut().zip(t) {
            e[n] = v;
        }
    }
    symmetric(&sum_legs(&each))
}

/// Σ over the legs of lower triangles kept leg by leg (`each[e][n]`: element e of leg n's).
#[inline(never)]
pub(super) fn sum_legs<T: Real>(each: &[[T; 6]; 21]) -> [T; 21] {
    from_fn(|e| total(&each[e]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::skew;
    use nalgebra::{Matrix3, SMatrix};

    /// Against Tᵀ A T multiplied out, T = [I, −[r]×], summed over the legs.
    #[test]
    fn legs_mass_is_the_sum_of_the_frames_tt_a_t() {
        let v = |n: usize, s: f64| Vector3::new(s * n as f64 - 0.3, 0.7 - s, 0.2 * n as f64 + s);
        let (u, r): (Legs3<f64>, Legs3<f64>) = (
            from_fn(|k| from_fn(|n| v(n, 0.4)[k])),
            from_fn(|k| from_fn(|n| v(n, 0.9)[k])),
        );
        let (k, a, b) = (
            from_fn(|n| 1.0 + n as f64),
            from_fn(|n| 0.5 - n as f64),
            [2.5; 6],
        );
        let mut expected = Matrix6::zeros();
        for n in 0..6 {
            let (un, rn) = (leg_of(&u, n), leg_of(&r, n));
            let wn = Vector3::y().cross(&un);
            let mass = Matrix3::identity() * k[n]
                + un * un.transpose() * a[n]
                + wn * wn.transpose() * b[n];
            let mut t = SMatrix::<f64, 3, 6>::zeros();
            t.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&Matrix3::identity());
            t.fixed_view_mut::<3, 3>(0, 3).copy_from(&-skew(&rn));
            expected += t.transpose() * mass * t;
        }
        let got = legs_mass(&k, &a, &u, &b, &r);
        assert!(
            (got - expected).amax() < 1e-13 * expected.amax(),
            "{got} {expected}"
        );
    }
}
