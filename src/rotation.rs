//! Rodrigues (Gibbs) parameters c = tan(θ/2)·axis, and the maps between ċ and the angular velocity.

use crate::scalar::Real;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// \[v\]×, so that skew(v) w = v × w.
pub fn skew<T: Real>(v: &Vector3<T>) -> Matrix3<T> {
    let z = T::zero();
    Matrix3::new(z, -v.z, v.y, v.z, z, -v.x, -v.y, v.x, z)
}

/// R(c) = ((1 − cᵀc) I + 2ccᵀ + 2\[c\]×) / (1 + cᵀc).
pub fn rotation<T: Real>(c: &Vector3<T>) -> Matrix3<T> {
    let cc = c.norm_squared();
    let two = T::from(2.0);
    (Matrix3::identity() * (T::one() - cc) + (c * two) * c.transpose() + skew(c) * two) / (cc + 1.0)
}

/// c from R; `None` at a half-turn, where the Gibbs vector is infinite.
pub fn rodrigues(r: &Matrix3<f64>) -> Option<Vector3<f64>> {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let w = q.w;
    (w.abs() > 1e-12).then(|| q.imag() / w)
}

/// H(c) with ω = H ċ, ω in the base frame.
pub fn omega_map(c: &Vector3<f64>) -> Matrix3<f64> {
    2.0 / (1.0 + c.norm_squared()) * (Matrix3::identity() + skew(c))
}

/// H⁻¹ = ½ (I − \[c\]× + c cᵀ), so that ċ = H⁻¹ ω.
pub fn omega_map_inverse(c: &Vector3<f64>) -> Matrix3<f64> {
    0.5 * (Matrix3::identity() - skew(c) + c * c.transpose())
}

/// Ḣ, so that ω̇ = H c̈ + Ḣ ċ.
pub fn omega_map_rate(c: &Vector3<f64>, c_dot: &Vector3<f64>) -> Matrix3<f64> {
    let s = 1.0 + c.norm_squared();
    -4.0 * c.dot(c_dot) / (s * s) * (Matrix3::identity() + skew(c)) + 2.0 / s * skew(c_dot)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c0() -> Vector3<f64> {
        Vector3::new(0.2056, 0.3408, 0.5760)
    }

    #[test]
    fn rotation_is_orthonormal_and_matches_axis_angle() {
        let c = c0();
        let r = rotation(&c);
        assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-15);
        assert!((r.determinant() - 1.0).abs() < 1e-15);
        let theta = 2.0 * c.norm().atan();
        let axis = nalgebra::Unit::new_normalize(c);
        let expected = Rotation3::from_axis_angle(&axis, theta);
        assert!((r - expected.matrix()).norm() < 1e-14);
    }

    #[test]
    fn rodrigues_inverts_rotation() {
        let c = Vector3::new(0.4, 0.6, 0.9);
        assert!((rodrigues(&rotation(&c)).unwrap() - c).norm() < 1e-14);
        let c = Vector3::new(-3.0, 0.1, 2.0);
        assert!((rodrigues(&rotation(&c)).unwrap() - c).norm() < 1e-12);
    }

    #[test]
    fn omega_map_matches_finite_difference_of_rotation() {
        // [ω]× = Ṙ Rᵀ, with Ṙ by central differences along c(t) = c + t ċ.
        let c = c0();
        let c_dot = Vector3::new(0.3, -0.7, 0.2);
        let h = 1e-6;
        let r_dot = (rotation(&(c + h * c_dot)) - rotation(&(c - h * c_dot))) / (2.0 * h);
        let w = r_dot * rotation(&c).transpose();
        let omega = omega_map(&c) * c_dot;
        assert!((w - skew(&omega)).norm() < 1e-9);
    }

    #[test]
    fn omega_map_rate_matches_finite_difference() {
        let c = c0();
        let c_dot = Vector3::new(0.3, -0.7, 0.2);
        let h = 1e-6;
        let fd = (omega_map(&(c + h * c_dot)) - omega_map(&(c - h * c_dot))) / (2.0 * h);
        assert!((fd - omega_map_rate(&c, &c_dot)).norm() < 1e-9);
    }

    #[test]
    fn omega_map_inverse_inverts_it() {
        let e = omega_map_inverse(&c0()) * omega_map(&c0()) - Matrix3::identity();
        assert!(e.amax() < 1e-15, "{}", e.amax());
    }
}
