//! The bodies of the paper's model at (q, q̇): each leg (eqs 1-2, 5-9) and the platform (eqs 3-4, 10),
//! in any scalar (`crate::scalar`).

use super::cols;
use crate::linalg::procrustes;
use crate::params::Mechanism;
use crate::rotation::skew;
use crate::scalar::{lift, Real};
use nalgebra::{Matrix3, SVector, Vector3};

/// One leg at (q, q̇): u and its partials, the top joint p_i (eq 2) and its 3×3 Jacobian block.
pub(super) struct Leg<T = f64> {
    pub(super) l: T,
    pub(super) c_psi: T,
    pub(super) s_psi: T,
    /// (l̇, φ̇, ψ̇).
    pub(super) qd: Vector3<T>,
    pub(super) u: Vector3<T>,
    pub(super) u_phi: Vector3<T>,
    pub(super) u_psi: Vector3<T>,
    pub(super) u_dot: Vector3<T>,
    pub(super) u_phi_dot: Vector3<T>,
    pub(super) u_psi_dot: Vector3<T>,
    pub(super) top: Vector3<T>,
    /// ṗ_i.
    pub(super) v: Vector3<T>,
    /// ∂p_i/∂(l_i, φ_i, ψ_i) = [u, l u_φ, l u_ψ] and its time derivative.
    pub(super) jt: Matrix3<T>,
    pub(super) jt_dot: Matrix3<T>,
}

impl<T: Real> Leg<T> {
    pub(super) fn new(
        b: &Vector3<f64>,
        q: &SVector<T, 18>,
        q_dot: &SVector<T, 18>,
        i: usize,
    ) -> Self {
        let [il, ip, is] = cols(i);
        let l = q[il];
        let qd = Vector3::new(q_dot[il], q_dot[ip], q_dot[is]);
        let (sf, cf) = q[ip].sin_cos();
        let (ss, cs) = q[is].sin_cos();
        let z = T::zero();
        let u = Vector3::new(sf * cs, -ss, cf * cs);
        let u_phi = Vector3::new(cf * cs, z, -sf * cs);
        let u_psi = Vector3::new(-sf * ss, -cs, -cf * ss);
        let u_pp = Vector3::new(-sf * cs, z, -cf * cs);
        let u_ps = Vector3::new(-cf * ss, z, sf * ss);
        let (ld, fd, sd) = (qd.x, qd.y, qd.z);
        let u_dot = u_phi * fd + u_psi * sd;
        let u_phi_dot = u_pp * fd + u_ps * sd;
        let u_psi_dot = u_ps * fd - u * sd;
        Self {
            l,
            c_psi: cs,
            s_psi: ss,
            qd,
            u,
            u_phi,
            u_psi,
            u_dot,
            u_phi_dot,
            u_psi_dot,
            top: lift::<T, 3, 1>(b) + u * l,
            v: u * ld + u_dot * l,
            jt: Matrix3::from_columns(&[u, u_phi * l, u_psi * l]),
            jt_dot: Matrix3::from_columns(&[
                u_dot,
                u_phi * ld + u_phi_dot * l,
                u_psi * ld + u_psi_dot * l,
            ]),
        }
    }

    /// J̇ q̇ of the top joint.
    pub(super) fn acc(&self) -> Vector3<T> {
        self.jt_dot * self.qd
    }

    /// Lower part's centre of mass at `d` from b_i (eq 5): Jacobian block and its derivative.
    pub(super) fn lower(&self, d: f64) -> (Matrix3<T>, Matrix3<T>) {
        let (z, d) = (Vector3::zeros(), T::from(d));
        (
            Matrix3::from_columns(&[z, self.u_phi * d, self.u_psi * d]),
            Matrix3::from_columns(&[z, self.u_phi_dot * d, self.u_psi_dot * d]),
        )
    }

    /// Upper part's centre of mass at l − `d` from b_i (eq 6).
    pub(super) fn upper(&self, d: f64) -> (Matrix3<T>, Matrix3<T>) {
        let e = self.l - d;
        let ld = self.qd.x;
        (
            Matrix3::from_columns(&[self.u, self.u_phi * e, self.u_psi * e]),
            Matrix3::from_columns(&[
                self.u_dot,
                self.u_phi * ld + self.u_phi_dot * e,
                self.u_psi * ld + self.u_psi_dot * e,
            ]),
        )
    }

    /// Body-fixed ω_li of R_y(φ)R_x(ψ) (eqs 8-9): (ψ̇, cos ψ φ̇, −sin ψ φ̇).
    pub(super) fn omega(&self) -> (Matrix3<T>, Matrix3<T>) {
        let (c, s, sd) = (self.c_psi, self.s_psi, self.qd.z);
        let (z, o) = (Vector3::zeros(), T::zero());
        (
            Matrix3::from_columns(&[z, Vector3::new(o, c, -s), Vector3::x()]),
            Matrix3::from_columns(&[z, Vector3::new(o, -s * sd, -c * sd), z]),
        )
    }

    /// J_top⁻¹ w; the columns of J_top are orthogonal with norms 1, l cos ψ, l.
    pub(super) fn jt_inv(&self, w: &Vector3<T>) -> Vector3<T> {
        Vector3::new(
            self.u.dot(w),
            self.u_phi.dot(w) / (self.l * self.c_psi * self.c_psi),
            self.u_psi.dot(w) / self.l,
        )
    }
}

pub(super) fn legs_of<T: Real>(
    m: &Mechanism,
    q: &SVector<T, 18>,
    q_dot: &SVector<T, 18>,
) -> [Leg<T>; 6] {
    let points = m.points();
    std::array::from_fn(|i| Leg::new(&points.b[i], q, q_dot, i))
}

/// The platform at (q, q̇): eq 3 and the Procrustes orientation, with the leg blocks of J_pq, J_ωq (eqs 4, 10).
pub(super) struct Platform<T = f64> {
    pub(super) p: Vector3<T>,
    pub(super) rot: Matrix3<T>,
    pub(super) p_dot: Vector3<T>,
    pub(super) omega: Vector3<T>,
    /// J_ωq block of leg i (J_pq's is J_top/6).
    pub(super) jw: [Matrix3<T>; 6],
    /// J̇_ωq q̇, what C q̇ needs of J̇_ωq (its blocks: `jw_dot`).
    pub(super) jw_dot_qd: Vector3<T>,
    /// (tr S I − S)⁻¹, its rate, and σ_i = R (a_i − ā), for `jw_dot`.
    a_inv: Matrix3<T>,
    a_dot: Matrix3<T>,
    sigma: [Vector3<T>; 6],
}

impl Platform {
    pub(super) fn new(m: &Mechanism, legs: &[Leg; 6]) -> Self {
        let p = legs.iter().map(|l| l.top).sum::<Vector3<f64>>() / 6.0;
        let mut h = Matrix3::zeros();
        for (leg, a) in legs.iter().zip(&m.a()) {
            h += (leg.top - p) * a.transpose();
        }
        let rot = procrustes(&h).unwrap_or_else(|| Matrix3::from_element(f64::NAN));
        Self::with_rotation(m, legs, rot)
    }
}

impl<T: Real> Platform<T> {
    /// The platform of orientation `rot`: R(q), or on the manifold R(c) of the pose.
    pub(super) fn with_rotation(m: &Mechanism, legs: &[Leg<T>; 6], rot: Matrix3<T>) -> Self {
        let six = T::from(6.0);
        let p = legs.iter().map(|l| l.top).sum::<Vector3<T>>() / six;
        let p_dot = legs.iter().map(|l| l.v).sum::<Vector3<T>>() / six;
        let a = m.a();
        let rho: [Vector3<T>; 6] = std::array::from_fn(|i| rot * lift::<T, 3, 1>(&a[i]));
        let rho_bar = rho.iter().sum::<Vector3<T>>() / six;
        // R(q) maximises Σ r_iᵀ R a_i, so S = Σ r_i (R a_i)ᵀ is symmetric; differentiating that condition,
        // (tr S I − S) ω = Σ (R a_i − R ā) × ṗ_i.
        let mut s = Matrix3::zeros();
        for (leg, r) in legs.iter().zip(&rho) {
            s += (leg.top - p) * r.transpose();
        }
        let half = T::from(0.5);
        let s = (s + s.transpose()) * half;
        let a_mat = Matrix3::identity() * s.trace() - s;
        let a_inv = a_mat
            .try_inverse()
            .unwrap_or_else(|| Matrix3::from_element(T::from(f64::NAN)));
        let sigma: [Vector3<T>; 6] = std::array::from_fn(|i| rho[i] - rho_bar);
        let jw: [Matrix3<T>; 6] = std::array::from_fn(|i| a_inv * skew(&sigma[i]) * legs[i].jt);
        let omega = jw
            .iter()
            .zip(legs)
            .map(|(j, leg)| j * leg.qd)
            .sum::<Vector3<T>>();
        let mut s_dot = Matrix3::zeros();
        for (leg, r) in legs.iter().zip(&rho) {
            s_dot += (leg.v - p_dot) * r.transpose() + (leg.top - p) * omega.cross(r).transpose();
        }
        let s_dot = (s_dot + s_dot.transpose()) * half;
        let a_dot = Matrix3::identity() * s_dot.trace() - s_dot;
        // J̇_ωq q̇ = Σ_i (J̇_ωq block i) q̇_i with the blocks of `jw_dot`, and Σ_i J_ωq,i q̇_i = ω.
        let mut sum = Vector3::zeros();
        for (leg, si) in legs.iter().zip(&sigma) {
            sum += omega.cross(si).cross(&leg.v) + si.cross(&leg.acc());
        }
        Self {
            p,
            rot,
            p_dot,
            omega,
            jw,
            jw_dot_qd: a_inv * (sum - a_dot * omega),
            a_inv,
            a_dot,
            sigma,
        }
    }

    /// The time derivative of leg i's J_ωq block: differentiating (tr S I − S) J_ωq,i = [σ_i]× J_top,i,
    /// with σ̇_i = ω × σ_i.
    pub(super) fn jw_dot(&self, i: usize, leg: &Leg<T>) -> Matrix3<T> {
        let sigma = &self.sigma[i];
        self.a_inv
            * (skew(&self.omega.cross(sigma)) * leg.jt + skew(sigma) * leg.jt_dot
                - self.a_dot * self.jw[i])
    }
}
