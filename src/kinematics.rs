//! Inverse and forward kinematics of the 6-UPS platform (eqs 1-3), with rates and accelerations.
//!
//! The pose is x = (p, c): the platform centre and its Rodrigues parameters. The joint coordinates are
//! the paper's q = (l_1..l_6, φ_1..φ_6, ψ_1..ψ_6), with leg i along u_i = R_y(φ_i) R_x(ψ_i) e_z.

use crate::linalg::procrustes;
use crate::numbers::{List, Num, Sig};
use crate::params::{pose_range, within, Mechanism, Param, ParamError};
use crate::rotation::{omega_map, omega_map_rate, rodrigues, rotation};
use crate::scalar::Real;
use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};

/// The paper's 18 coordinates (or their rates, or generalized forces on them).
pub type Vector18 = SVector<f64, 18>;

/// Index of l_i, φ_i, ψ_i in q.
pub const fn l_index(i: usize) -> usize {
    i
}
pub const fn phi_index(i: usize) -> usize {
    6 + i
}
pub const fn psi_index(i: usize) -> usize {
    12 + i
}

/// u = R_y(φ) R_x(ψ) e_z = (sin φ cos ψ, −sin ψ, cos φ cos ψ).
pub fn leg_direction(phi: f64, psi: f64) -> Vector3<f64> {
    let (sf, cf) = phi.sin_cos();
    let (ss, cs) = psi.sin_cos();
    Vector3::new(sf * cs, -ss, cf * cs)
}

/// (φ, ψ) of a unit leg vector with u_z > 0.
pub fn leg_angles<T: Real>(u: &Vector3<T>) -> (T, T) {
    (u.x.atan2(u.z), (-u.y).asin())
}

/// Second-order motion of the platform.
#[derive(Clone, Copy, Debug)]
pub struct PlatformMotion {
    pub p: Vector3<f64>,
    pub p_dot: Vector3<f64>,
    pub p_ddot: Vector3<f64>,
    pub rot: Matrix3<f64>,
    /// Angular velocity in the base frame.
    pub omega: Vector3<f64>,
    pub omega_dot: Vector3<f64>,
}

impl PlatformMotion {
    pub fn new(x: &Vector6<f64>, x_dot: &Vector6<f64>, x_ddot: &Vector6<f64>) -> Self {
        let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
        let c_dot: Vector3<f64> = x_dot.fixed_rows::<3>(3).into();
        let c_ddot: Vector3<f64> = x_ddot.fixed_rows::<3>(3).into();
        let h = omega_map(&c);
        Self {
            p: x.fixed_rows::<3>(0).into(),
            p_dot: x_dot.fixed_rows::<3>(0).into(),
            p_ddot: x_ddot.fixed_rows::<3>(0).into(),
            rot: rotation(&c),
            omega: h * c_dot,
            omega_dot: h * c_ddot + omega_map_rate(&c, &c_dot) * c_dot,
        }
    }
}

/// Second-order motion of one leg.
#[derive(Clone, Copy, Debug)]
pub struct LegMotion<T = f64> {
    /// R a_i: the top joint relative to p, in the base frame.
    pub r: Vector3<T>,
    /// Velocity and acceleration of the top joint.
    pub v: Vector3<T>,
    pub acc: Vector3<T>,
    pub l: T,
    pub l_dot: T,
    pub l_ddot: T,
    pub u: Vector3<T>,
    pub u_dot: Vector3<T>,
    pub u_ddot: Vector3<T>,
    pub phi_dot: T,
    pub psi_dot: T,
    pub phi_ddot: T,
    pub psi_ddot: T,
}

impl<T: Real> LegMotion<T> {
    /// The leg from b to the top joint p + r moving with velocity v and acceleration acc. Inlined,
    /// so that a loop over the legs keeps only the fields it reads (`reduced`); a hint, not forced:
    /// forced into every caller it cost 4.7 kB of the FMUs' 1 MiB budget and no instructions.
    #[inline]
    pub fn new(
        b: &Vector3<T>,
        top: &Vector3<T>,
        r: Vector3<T>,
        v: Vector3<T>,
        acc: Vector3<T>,
    ) -> Self {
        // u = d / l as `lengths_and_rates` and `singularity::pose_jacobian` divide (the same u to
        // the bit); the other divisions by reciprocals (a division costs several multiplications).
        let d = top - b;
        let l = d.norm();
        let u = d / l;
        let inv_l = T::one() / l;
        let l_dot = u.dot(&v);
        let u_dot = (v - u * l_dot) * inv_l;
        let l_ddot = u.dot(&acc) + u_dot.dot(&v);
        let u_ddot = (acc - u * l_ddot - u_dot * (l_dot * 2.0)) * inv_l;
        let rho2 = u.x * u.x + u.z * u.z; // cos²ψ
        let (sin_psi, cos_psi) = (-u.y, rho2.sqrt());
        let inv_cos = T::one() / cos_psi;
        let inv_rho2 = inv_cos * inv_cos;
        let psi_dot = -u_dot.y * inv_cos;
        let phi_dot = (u.z * u_dot.x - u.x * u_dot.z) * inv_rho2;
        let psi_ddot = (-u_ddot.y + sin_psi * psi_dot * psi_dot) * inv_cos;
        // d/dt(cos²ψ φ̇) = u_z ü_x − u_x ü_z
        let rho2_dot = cos_psi * sin_psi * psi_dot * -2.0;
        let phi_ddot = (u.z * u_ddot.x - u.x * u_ddot.z - rho2_dot * phi_dot) * inv_rho2;
        Self {
            r,
            v,
            acc,
            l,
            l_dot,
            l_ddot,
            u,
            u_dot,
            u_ddot,
            phi_dot,
            psi_dot,
            phi_ddot,
            psi_ddot,
        }
    }

    /// (φ, ψ).
    pub fn angles(&self) -> (T, T) {
        leg_angles(&self.u)
    }
}

/// Inverse kinematics to second order: the six legs of the pose x moving with ẋ, ẍ.
pub fn legs(
    m: &Mechanism,
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
    x_ddot: &Vector6<f64>,
) -> [LegMotion; 6] {
    let pm = PlatformMotion::new(x, x_dot, x_ddot);
    let points = m.points();
    std::array::from_fn(|i| {
        let r = pm.rot * points.a[i];
        let v = pm.p_dot + pm.omega.cross(&r);
        let acc = pm.p_ddot + pm.omega_dot.cross(&r) + pm.omega.cross(&pm.omega.cross(&r));
        LegMotion::new(&points.b[i], &(pm.p + r), r, v, acc)
    })
}

/// The legs' lengths l_i and rates l̇_i = u_i · (ṗ + ω × R a_i) alone, as `legs` gives them (same
/// operations, so the same values), without the angles and accelerations: the planned path's stroke check.
pub fn lengths_and_rates(
    m: &Mechanism,
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
) -> (Vector6<f64>, Vector6<f64>) {
    let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
    let c_dot: Vector3<f64> = x_dot.fixed_rows::<3>(3).into();
    let (p, p_dot): (Vector3<f64>, Vector3<f64>) =
        (x.fixed_rows::<3>(0).into(), x_dot.fixed_rows::<3>(0).into());
    let (rot, omega) = (rotation(&c), omega_map(&c) * c_dot);
    let points = m.points();
    let (mut l, mut l_dot) = (Vector6::zeros(), Vector6::zeros());
    for i in 0..6 {
        let r = rot * points.a[i];
        let d = (p + r) - points.b[i];
        l[i] = d.norm();
        l_dot[i] = (d / l[i]).dot(&(p_dot + omega.cross(&r)));
    }
    (l, l_dot)
}

/// (q, q̇, q̈) from the six legs.
#[allow(clippy::type_complexity)]
pub fn joint_coordinates<T: Real>(
    legs: &[LegMotion<T>; 6],
) -> (SVector<T, 18>, SVector<T, 18>, SVector<T, 18>) {
    let mut q = SVector::zeros();
    let mut q_dot = SVector::zeros();
    let mut q_ddot = SVector::zeros();
    for (i, leg) in legs.iter().enumerate() {
        for (k, (v, d, dd)) in [
            (leg.l, leg.l_dot, leg.l_ddot),
            (leg.angles().0, leg.phi_dot, leg.phi_ddot),
            (leg.angles().1, leg.psi_dot, leg.psi_ddot),
        ]
        .into_iter()
        .enumerate()
        {
            q[6 * k + i] = v;
            q_dot[6 * k + i] = d;
            q_ddot[6 * k + i] = dd;
        }
    }
    (q, q_dot, q_ddot)
}

/// Why a pose has no valid inverse kinematics.
#[derive(Clone, Debug, PartialEq)]
pub enum Unreachable {
    /// The Rodrigues parameters are not finite.
    Orientation,
    /// Leg `leg` (1-based) would have zero length or point below the base plane.
    Leg { leg: usize, length: f64, u_z: f64 },
    /// Leg `leg` (1-based) would be `length` long, outside its stroke [min, max].
    Stroke {
        leg: usize,
        length: f64,
        min: f64,
        max: f64,
    },
}

impl std::fmt::Display for Unreachable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Orientation => write!(f, "the Rodrigues parameters are not finite"),
            Self::Leg { leg, length, u_z } => write!(
                f,
                "leg {leg} cannot reach it (length {} m, u_z {}): it must have positive length and point upwards",
                Num(*length),
                Num(*u_z)
            ),
            Self::Stroke {
                leg,
                length,
                min,
                max,
            } => write!(
                f,
                "leg {leg} would be {} m long, outside its stroke [{}, {}] m",
                Sig(*length),
                Num(*min),
                Num(*max)
            ),
        }
    }
}

/// q at the pose x, checked: every leg has positive length and points upwards (u_z > 0).
pub fn inverse_position(m: &Mechanism, x: &Vector6<f64>) -> Result<Vector18, Unreachable> {
    if !x.iter().all(|v| v.is_finite()) {
        return Err(Unreachable::Orientation);
    }
    let zero = Vector6::zeros();
    let legs = legs(m, x, &zero, &zero);
    check_legs(&legs)?;
    Ok(joint_coordinates(&legs).0)
}

/// The pose x as a parameter: each element in its [`pose_range`], and every leg reachable. The error names `param`.
pub fn check_pose(m: &Mechanism, param: Param, x: &Vector6<f64>) -> Result<(), ParamError> {
    for (i, v) in x.iter().enumerate() {
        let r = pose_range(i);
        within(param.element(i).unwrap_or(param), *v, r.min, r.max, "")?;
    }
    inverse_position(m, x).map(|_| ()).map_err(|e| {
        ParamError::new(
            param,
            format!("the pose {} cannot be reached: {e}", List(x.as_slice())),
        )
    })
}

/// Every leg has positive length and points upwards (u_z > 0).
pub fn check_legs(legs: &[LegMotion; 6]) -> Result<(), Unreachable> {
    for (i, leg) in legs.iter().enumerate() {
        if !(leg.l > 1e-9 && leg.u.z > 1e-9) {
            return Err(Unreachable::Leg {
                leg: i + 1,
                length: leg.l,
                u_z: leg.u.z,
            });
        }
    }
    Ok(())
}

/// Top joint i, b_i + l_i u_i, from the joint coordinates (eq 2).
pub fn top_point(m: &Mechanism, q: &Vector18, i: usize) -> Vector3<f64> {
    top_from(&m.points().b[i], q, i)
}

fn top_from(b: &Vector3<f64>, q: &Vector18, i: usize) -> Vector3<f64> {
    b + q[l_index(i)] * leg_direction(q[phi_index(i)], q[psi_index(i)])
}

/// Forward kinematics: the pose whose six top joints best fit those of q (exact on the constraint manifold).
/// p is their centroid (eq 3); R is the orthogonal Procrustes fit of a_i to p_i − p. `None` if q is not
/// finite or R is a half-turn.
pub fn forward(m: &Mechanism, q: &Vector18) -> Option<Vector6<f64>> {
    let points = m.points();
    let tops: [Vector3<f64>; 6] = std::array::from_fn(|i| top_from(&points.b[i], q, i));
    let p = tops.iter().sum::<Vector3<f64>>() / 6.0;
    let mut cov = Matrix3::zeros();
    for (top, a) in tops.iter().zip(&points.a) {
        cov += (top - p) * a.transpose();
    }
    let rot = procrustes(&cov)?;
    let c = rodrigues(&rot)?;
    Some(Vector6::new(p.x, p.y, p.z, c.x, c.y, c.z))
}

/// The leg Jacobian: l̇ = J (ṗ, ω), rows [u_iᵀ, (R a_i × u_i)ᵀ].
pub fn leg_jacobian(m: &Mechanism, x: &Vector6<f64>) -> Matrix6<f64> {
    let zero = Vector6::zeros();
    jacobian_of(&legs(m, x, &zero, &zero))
}

/// The leg Jacobian from already computed legs.
pub fn jacobian_of(legs: &[LegMotion; 6]) -> Matrix6<f64> {
    let mut j = Matrix6::zeros();
    for (i, leg) in legs.iter().enumerate() {
        let w = leg.r.cross(&leg.u);
        j.fixed_view_mut::<1, 3>(i, 0).copy_from(&leg.u.transpose());
        j.fixed_view_mut::<1, 3>(i, 3).copy_from(&w.transpose());
    }
    j
}

/// The paper's start pose.
pub fn paper_start() -> Vector6<f64> {
    Vector6::new(0.3520, 0.7040, 1.7040, 0.2056, 0.3408, 0.5760)
}

/// The paper's end pose.
pub fn paper_end() -> Vector6<f64> {
    Vector6::new(0.3520, 0.7040, 1.7040, 0.4, 0.6, 0.9)
}

/// The verified non-singular end pose: the paper's path stopped half-way (docs/model.md, "Cases").
pub fn halfway_end() -> Vector6<f64> {
    Vector6::new(0.3520, 0.7040, 1.7040, 0.3028, 0.4704, 0.7380)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state() -> (Vector6<f64>, Vector6<f64>, Vector6<f64>) {
        (
            paper_start(),
            Vector6::new(0.1, -0.2, 0.15, 0.3, -0.1, 0.25),
            Vector6::new(-0.4, 0.3, 0.2, 0.5, 0.7, -0.6),
        )
    }

    /// Central difference of f along the curve x(t) = x + t ẋ + t²/2 ẍ, to first and second order.
    fn along<F: Fn(&Vector6<f64>) -> Vector18>(
        f: F,
        x: &Vector6<f64>,
        xd: &Vector6<f64>,
        xdd: &Vector6<f64>,
    ) -> (Vector18, Vector18) {
        let h = 1e-4;
        let at = |t: f64| f(&(x + t * xd + 0.5 * t * t * xdd));
        let d1 = (at(h) - at(-h)) / (2.0 * h);
        let d2 = (at(h) - 2.0 * at(0.0) + at(-h)) / (h * h);
        (d1, d2)
    }

    #[test]
    fn lengths_and_rates_are_the_legs_own() {
        let m = Mechanism::default();
        let (x, x_dot, x_ddot) = state();
        let legs = legs(&m, &x, &x_dot, &x_ddot);
        let (l, l_dot) = lengths_and_rates(&m, &x, &x_dot);
        for (i, leg) in legs.iter().enumerate() {
            assert_eq!((l[i], l_dot[i]), (leg.l, leg.l_dot), "leg {i}");
        }
    }

    #[test]
    fn joint_rates_and_accelerations_match_finite_differences() {
        let m = Mechanism::default();
        let (x, xd, xdd) = state();
        let (_, q_dot, q_ddot) = joint_coordinates(&legs(&m, &x, &xd, &xdd));
        let (fd1, fd2) = along(|x| inverse_position(&m, x).unwrap(), &x, &xd, &xdd);
        assert!((q_dot - fd1).amax() < 1e-8, "q̇ {}", (q_dot - fd1).amax());
        assert!((q_ddot - fd2).amax() < 1e-5, "q̈ {}", (q_ddot - fd2).amax());
    }

    #[test]
    fn inverse_then_forward_round_trips() {
        let m = Mechanism::default();
        for x in [
            paper_start(),
            paper_end(),
            halfway_end(),
            Vector6::new(-0.1, 0.05, 1.2, -0.2, 0.1, 0.3),
        ] {
            let q = inverse_position(&m, &x).unwrap();
            let back = forward(&m, &q).unwrap();
            assert!((back - x).amax() < 1e-13, "{}", (back - x).amax());
        }
    }

    #[test]
    fn leg_jacobian_maps_twist_to_leg_rates() {
        let m = Mechanism::default();
        let (x, xd, _) = state();
        let legs = legs(&m, &x, &xd, &Vector6::zeros());
        let pm = PlatformMotion::new(&x, &xd, &Vector6::zeros());
        let twist = Vector6::new(
            pm.p_dot.x, pm.p_dot.y, pm.p_dot.z, pm.omega.x, pm.omega.y, pm.omega.z,
        );
        let l_dot = jacobian_of(&legs) * twist;
        for (i, leg) in legs.iter().enumerate() {
            assert!((l_dot[i] - leg.l_dot).abs() < 1e-15);
        }
    }

    #[test]
    fn unreachable_pose_names_the_leg() {
        let m = Mechanism::default();
        let below = Vector6::new(0.0, 0.0, -1.0, 0.0, 0.0, 0.0);
        assert!(matches!(
            inverse_position(&m, &below),
            Err(Unreachable::Leg { leg: 1, .. })
        ));
        let nan = Vector6::new(0.0, 0.0, 1.0, f64::NAN, 0.0, 0.0);
        assert_eq!(inverse_position(&m, &nan), Err(Unreachable::Orientation));
    }
}
