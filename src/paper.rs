//! The paper's model: constrained-Lagrangian dynamics in the 18 joint coordinates q = (l, φ, ψ) (eqs 4-19).
//!
//! Frames. The leg angular velocity ω_li is body-fixed (eq 8), so the leg inertias are used as given, in the
//! leg frame R_li. The platform angular velocity ω is in the base frame, with I_p rotated by R.
//!
//! Platform orientation off the constraint manifold. p is the centroid of the top joints (eq 3); R(q) is the
//! orthogonal Procrustes fit of the a_i to p_i − p (as `kinematics::forward`), and J_ωq is the exact angular
//! velocity Jacobian of that R(q) everywhere, so that the Newton-Euler form of C q̇ below is the Lagrangian one.
//! On the manifold J_ωq equals the least-squares fit of the top-joint velocities.
//!
//! Loop closure. η(q) has 12 rows: the three distances among top joints 1, 2, 3, and, for k = 4, 5, 6,
//! p_k − p_1 − α_k d_2 − β_k d_3 − γ_k d_2 × d_3 (d_j = p_j − p_1), where (α, β, γ)_k are the coordinates of
//! a_k − a_1 in the basis (a_2 − a_1, a_3 − a_1, their cross product). η is zero exactly when the six
//! top joints are a rigid image of the a_i; J_η has rank 12 wherever the legs have l > 0 and cos ψ ≠ 0.
//!
//! M may be singular (massless legs), so eqs 15-17 are evaluated through N, a basis of null(J_η) (the twists
//! of the top joints): with M_N = Nᵀ M N, B = M N M_N⁻¹ Nᵀ, which is eq 17's B whenever M is invertible.
//!
//! Cost. `equations` computes, once per state, what eq 16 and the three control modes share: M by its
//! structure (`mass`), M N, M_N and a particular q̈_0 found from the top joints (`closure`), so
//! that no 18×18 matrix, no solve with J_η and no pseudo-inverse by SVD is in the hot path. `terms` adds M
//! and J_η as matrices for the literal eqs 16-17 that the tests compare against.

mod bodies;
mod closure;
mod mass;
mod solve;

use crate::kinematics::{self, l_index, phi_index, psi_index, Vector18};
use crate::linalg::spd_solve;
pub use crate::linalg::Matrix18x6;
use crate::params::Mechanism;
use crate::rotation::skew;
use crate::scalar::{lift, Real};
use bodies::{legs_of, Leg, Platform};
use closure::{
    closure, eta, min_norm_step, null_basis, null_part, particular, with_null_coordinates, Closure,
};
use mass::Mass;
use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, Vector3, Vector6};
use solve::least_squares;

pub type Matrix18 = SMatrix<f64, 18, 18>;
pub type Vector12 = SVector<f64, 12>;
pub type Matrix12x18 = SMatrix<f64, 12, 18>;
pub type Matrix3x18 = SMatrix<f64, 3, 18>;

/// Columns (l_i, φ_i, ψ_i) of leg i in q.
const fn cols(i: usize) -> [usize; 3] {
    [l_index(i), phi_index(i), psi_index(i)]
}

/// The platform orientation R(q) (Procrustes fit; exact on the constraint manifold).
pub fn platform_rotation(m: &Mechanism, q: &Vector18) -> Matrix3<f64> {
    Platform::new(m, &legs_of(m, q, &Vector18::zeros())).rot
}

/// ṗ and the platform's ω (base frame) at (q, q̇): J_pq q̇ and J_ωq q̇ (eqs 4, 10) without the Jacobians.
pub fn platform_velocity(
    m: &Mechanism,
    q: &Vector18,
    q_dot: &Vector18,
) -> (Vector3<f64>, Vector3<f64>) {
    let pl = Platform::new(m, &legs_of(m, q, q_dot));
    (pl.p_dot, pl.omega)
}

/// The analytic Jacobians of eqs 4-10 at q (3×18 each) and their time derivatives at (q, q̇).
/// `j_paq` is the lower leg part (eq 5), `j_pbq` the upper (eq 6); `j_omega_lq` is body-fixed (eq 9),
/// `j_omega_q` in the base frame (eq 10).
#[derive(Clone, Debug)]
pub struct Jacobians {
    pub j_pq: Matrix3x18,
    pub j_omega_q: Matrix3x18,
    pub j_paq: [Matrix3x18; 6],
    pub j_pbq: [Matrix3x18; 6],
    pub j_omega_lq: [Matrix3x18; 6],
    pub j_pq_dot: Matrix3x18,
    pub j_omega_q_dot: Matrix3x18,
    pub j_paq_dot: [Matrix3x18; 6],
    pub j_pbq_dot: [Matrix3x18; 6],
    pub j_omega_lq_dot: [Matrix3x18; 6],
}

fn scatter(i: usize, block: &Matrix3<f64>) -> Matrix3x18 {
    let mut out = Matrix3x18::zeros();
    for (k, c) in cols(i).into_iter().enumerate() {
        out.set_column(c, &block.column(k));
    }
    out
}

pub fn jacobians(m: &Mechanism, q: &Vector18, q_dot: &Vector18) -> Jacobians {
    let legs = legs_of(m, q, q_dot);
    let pl = Platform::new(m, &legs);
    let (da, db) = (m.mass.lower.com, m.mass.upper.com);
    let sum = |f: &dyn Fn(usize) -> Matrix3x18| (0..6).map(f).sum::<Matrix3x18>();
    Jacobians {
        j_pq: sum(&|i| scatter(i, &(legs[i].jt / 6.0))),
        j_omega_q: sum(&|i| scatter(i, &pl.jw[i])),
        j_paq: std::array::from_fn(|i| scatter(i, &legs[i].lower(da).0)),
        j_pbq: std::array::from_fn(|i| scatter(i, &legs[i].upper(db).0)),
        j_omega_lq: std::array::from_fn(|i| scatter(i, &legs[i].omega().0)),
        j_pq_dot: sum(&|i| scatter(i, &(legs[i].jt_dot / 6.0))),
        j_omega_q_dot: sum(&|i| scatter(i, &pl.jw_dot(i, &legs[i]))),
        j_paq_dot: std::array::from_fn(|i| scatter(i, &legs[i].lower(da).1)),
        j_pbq_dot: std::array::from_fn(|i| scatter(i, &legs[i].upper(db).1)),
        j_omega_lq_dot: std::array::from_fn(|i| scatter(i, &legs[i].omega().1)),
    }
}

/// η(q): 12 independent loop-closure constraints, zero on the manifold.
pub fn constraints(m: &Mechanism, q: &Vector18) -> Vector12 {
    closure(&Closure::new(m), &legs_of(m, q, &Vector18::zeros())).0
}

/// J_η(q).
pub fn constraint_jacobian(m: &Mechanism, q: &Vector18) -> Matrix12x18 {
    closure(&Closure::new(m), &legs_of(m, q, &Vector18::zeros())).1
}

/// What eqs 15-19 need at one state, computed once and shared by the forward dynamics (eq 16) and all three
/// control modes: C q̇, G, N, M by its structure, M N, M_N and a particular q̈_0.
#[derive(Clone, Debug)]
pub struct Equations {
    /// C q̇.
    pub coriolis: Vector18,
    /// G = ∂V/∂q.
    pub gravity: Vector18,
    /// N, a basis of null(J_η) (not in the paper: it replaces M⁻¹ in eqs 15-17).
    pub null: Matrix18x6,
    /// M, eqs 11-12.
    mass: Mass,
    /// M N.
    m_null: Matrix18x6,
    /// M_N = Nᵀ M N.
    m_n: Matrix6<f64>,
    /// q̈_0: J_η q̈_0 = −J̇_η q̇.
    q0: Vector18,
    /// Nᵀ M q̈_0 and Nᵀ (C q̇ + G).
    n_m_q0: Vector6<f64>,
    n_bias: Vector6<f64>,
}

/// The equations at (q, q̇).
pub fn equations(m: &Mechanism, q: &Vector18, q_dot: &Vector18) -> Equations {
    let legs = legs_of(m, q, q_dot);
    let pl = Platform::new(m, &legs);
    let (coriolis, gravity) = inertial(m, &legs, &pl);
    let mass = Mass::new(m, &legs, &pl);
    let cl = Closure::new(m);
    let null = null_basis(&cl, &legs);
    let q0 = particular(&cl, &legs);
    let m_null = mass.times(&null);
    let m_n = null.tr_mul(&m_null); // M_N = Nᵀ M N
    Equations {
        coriolis,
        gravity,
        n_m_q0: m_null.tr_mul(&q0),
        n_bias: null.tr_mul(&(coriolis + gravity)),
        null,
        mass,
        m_null,
        m_n,
        q0,
    }
}

/// `Equations` with M and J_η as matrices, and J̇_η q̇: for the literal eqs 16-17, which need M⁻¹ and A⁻¹.
#[derive(Clone, Debug)]
pub struct Terms {
    /// M, eqs 11-12.
    pub mass: Matrix18,
    pub j_eta: Matrix12x18,
    pub j_eta_dot_q_dot: Vector12,
    pub equations: Equations,
}

impl std::ops::Deref for Terms {
    type Target = Equations;
    fn deref(&self) -> &Equations {
        &self.equations
    }
}

/// The equations at (q, q̇) with M, J_η and J̇_η q̇.
pub fn terms(m: &Mechanism, q: &Vector18, q_dot: &Vector18) -> Terms {
    let equations = equations(m, q, q_dot);
    let (_, j_eta, j_eta_dot_q_dot) = closure(&Closure::new(m), &legs_of(m, q, q_dot));
    Terms {
        mass: equations.mass.dense(),
        j_eta,
        j_eta_dot_q_dot,
        equations,
    }
}

fn add_vec<T: Real>(v: &mut SVector<T, 18>, i: usize, block: &Vector3<T>) {
    for (r, ri) in cols(i).into_iter().enumerate() {
        v[ri] += block[r];
    }
}

/// C q̇ + G on the constraint manifold, where R(q) is the pose's R(c) = `rot`: what eq 17 adds to the
/// reduced plant's forces, in any scalar (so with exact derivatives in a dual one).
pub fn bias<T: Real>(
    m: &Mechanism,
    q: &SVector<T, 18>,
    q_dot: &SVector<T, 18>,
    rot: Matrix3<T>,
) -> SVector<T, 18> {
    let legs = legs_of(m, q, q_dot);
    let pl = Platform::with_rotation(m, &legs, rot);
    let (coriolis, gravity) = inertial(m, &legs, &pl);
    coriolis + gravity
}

/// C q̇ and G (eqs 11-13) of the legs and the platform, and the payload's and the wrench's (M: `Mass`).
fn inertial<T: Real>(
    m: &Mechanism,
    legs: &[Leg<T>; 6],
    pl: &Platform<T>,
) -> (SVector<T, 18>, SVector<T, 18>) {
    let md = &m.mass;
    let g = T::from(md.gravity);
    let (ma, mb) = (T::from(md.lower.body.mass), T::from(md.upper.body.mass));
    let i_leg = Matrix3::from_diagonal(&lift(&(md.lower.body.inertia + md.upper.body.inertia)));
    let mut coriolis = SVector::<T, 18>::zeros();
    let mut gravity = SVector::<T, 18>::zeros();
    // C q̇ in Newton-Euler form, Σ J_vᵀ m J̇_v q̇ + J_ωᵀ (I J̇_ω q̇ + ω × I ω): the same as Ṁ q̇ − ½ ∂(q̇ᵀMq̇)/∂q,
    // since every J_ω is the exact angular-velocity Jacobian of its body's rotation.
    for (i, leg) in legs.iter().enumerate() {
        let (ja, ja_d) = leg.lower(md.lower.com);
        let (jb, jb_d) = leg.upper(md.upper.com);
        let (jw, jw_d) = leg.omega();
        let w = jw * leg.qd;
        let iw = i_leg * w;
        let c = ja.transpose() * ma * (ja_d * leg.qd)
            + jb.transpose() * mb * (jb_d * leg.qd)
            + jw.transpose() * (i_leg * (jw_d * leg.qd) + w.cross(&iw));
        add_vec(&mut coriolis, i, &c);
        let gz = (ja.row(2) * ma + jb.row(2) * mb).transpose() * g;
        add_vec(&mut gravity, i, &gz);
    }
    let mut jp = SMatrix::<T, 3, 18>::zeros();
    let mut jw = SMatrix::<T, 3, 18>::zeros();
    let mut acc_p = Vector3::zeros();
    let acc_w = pl.jw_dot_qd;
    let six = T::from(6.0);
    for (i, leg) in legs.iter().enumerate() {
        for (k, c) in cols(i).into_iter().enumerate() {
            jp.set_column(c, &(leg.jt.column(k) / six));
            jw.set_column(c, &pl.jw[i].column(k));
        }
        acc_p += leg.acc() / six;
    }
    let mp = T::from(md.platform.mass);
    let i_p = pl.rot * Matrix3::from_diagonal(&lift(&md.platform.inertia)) * pl.rot.transpose();
    let iw = i_p * pl.omega;
    coriolis += jp.transpose() * mp * acc_p + jw.transpose() * (i_p * acc_w + pl.omega.cross(&iw));
    gravity += jp.row(2).transpose() * (g * mp);
    add_loads(
        m,
        pl,
        (&jp, &jw),
        (&acc_p, &acc_w),
        &mut coriolis,
        &mut gravity,
    );
    (coriolis, gravity)
}

/// The payload and the external wrench (docs/model.md, "Payload and wrench"): the payload as one more
/// body on the platform, its centre of mass at r = R c with J_c = J_pq − [r]× J_ωq; the wrench as
/// the generalized force J_pqᵀ F + J_ωqᵀ M, taken off G (the legs need not supply it).
fn add_loads<T: Real>(
    m: &Mechanism,
    pl: &Platform<T>,
    (jp, jw): (&SMatrix<T, 3, 18>, &SMatrix<T, 3, 18>),
    (acc_p, acc_w): (&Vector3<T>, &Vector3<T>),
    coriolis: &mut SVector<T, 18>,
    gravity: &mut SVector<T, 18>,
) {
    let payload = &m.mass.payload;
    if payload.is_some() {
        let mc = T::from(payload.mass);
        let (r, i_c) = payload.at(&pl.rot);
        let jc = jp - skew(&r) * jw;
        let w = pl.omega;
        // J̇_c q̇ = J̇_p q̇ − r × J̇_ω q̇ + ω × (ω × r).
        let acc_c = acc_p - r.cross(acc_w) + w.cross(&w.cross(&r));
        *coriolis +=
            jc.transpose() * mc * acc_c + jw.transpose() * (i_c * acc_w + w.cross(&(i_c * w)));
        *gravity += jc.row(2).transpose() * (mc * m.mass.gravity);
    }
    if m.wrench != Vector6::zeros() {
        let f: Vector3<T> = lift(&m.wrench.fixed_rows::<3>(0).into());
        let moment: Vector3<T> = lift(&m.wrench.fixed_rows::<3>(3).into());
        *gravity -= jp.transpose() * f + jw.transpose() * moment;
    }
}

/// Kinetic and potential energy (T, V) from the body velocities (independent of `terms`).
pub fn energy(m: &Mechanism, q: &Vector18, q_dot: &Vector18) -> (f64, f64) {
    let legs = legs_of(m, q, q_dot);
    let pl = Platform::new(m, &legs);
    let md = &m.mass;
    let (lo, up) = (&md.lower, &md.upper);
    let i_leg = md.lower.body.inertia + md.upper.body.inertia;
    let mut t = 0.0;
    let mut v = 0.0;
    for (b, leg) in m.b().iter().zip(&legs) {
        let (ld, u, ud) = (leg.qd.x, leg.u, leg.u_dot);
        let w = leg.omega().0 * leg.qd;
        let va = lo.com * ud;
        let vb = ld * u + (leg.l - up.com) * ud;
        t += 0.5 * (lo.body.mass * va.norm_squared() + up.body.mass * vb.norm_squared());
        t += 0.5 * w.dot(&i_leg.component_mul(&w));
        let za = b.z + lo.com * u.z;
        let zb = b.z + (leg.l - up.com) * u.z;
        v += md.gravity * (lo.body.mass * za + up.body.mass * zb);
    }
    let wb = pl.rot.transpose() * pl.omega;
    t += 0.5 * md.platform.mass * pl.p_dot.norm_squared();
    t += 0.5 * wb.dot(&md.platform.inertia.component_mul(&wb));
    v += md.gravity * md.platform.mass * pl.p.z;
    if md.payload.is_some() {
        t += md.payload.kinetic(&pl.rot, &pl.p_dot, &pl.omega);
        v += md.payload.potential(&pl.p, &pl.rot, md.gravity);
    }
    (t, v)
}

fn nan6() -> Vector6<f64> {
    Vector6::from_element(f64::NAN)
}

impl Equations {
    /// M_N⁻¹ b: M_N is positive definite unless the mass data make it singular (then LU, or NaN).
    fn solve_m_n(&self, b: &Vector6<f64>) -> Vector6<f64> {
        spd_solve(&self.m_n, b)
            .or_else(|| self.m_n.lu().solve(b))
            .unwrap_or_else(nan6)
    }

    /// M_N (M N)⁺ y, with (M N)⁺ y the least-squares fit of y by the columns of M N (full column rank).
    fn fit(&self, y: &Vector18) -> Vector6<f64> {
        self.m_n * least_squares(&self.m_null, y).unwrap_or_else(nan6)
    }

    /// N (NᵀN)⁻¹ z: the F in range(N) = null(J_η) with Nᵀ F = z.
    fn in_null_space(&self, z: &Vector6<f64>) -> Vector18 {
        with_null_coordinates(&self.null, z).unwrap_or_else(|| Vector18::from_element(f64::NAN))
    }
}

/// Forward dynamics, eqs 15-16: q̈ for a generalized force F. Solved as q̈ = q̈_0 + N a with
/// M_N a = Nᵀ (f − M q̈_0), f = F − C q̇ − G: the same q̈ as eq 16 when M is invertible.
pub fn forward_dynamics(t: &Equations, f: &Vector18) -> Vector18 {
    let rhs = t.null.transpose() * f - t.n_bias - t.n_m_q0;
    t.q0 + t.null * t.solve_m_n(&rhs)
}

/// B of eq 17: M N M_N⁻¹ Nᵀ. Eq 17's B = I − J_ηᵀ A⁻¹ J_η M⁻¹ is Pᵀ, P = N M_N⁻¹ Nᵀ M being the
/// M-orthogonal projector onto null(J_η).
pub fn b_matrix(t: &Equations) -> Matrix18 {
    let inv = t
        .m_n
        .try_inverse()
        .unwrap_or_else(|| SMatrix::from_element(f64::NAN));
    t.m_null * inv * t.null.transpose()
}

/// B^# y = N (B N)⁺ y: the row space of B is null(J_η) = range(N); B N = M N K with K = M_N⁻¹ NᵀN
/// invertible and M N of full column rank, so (B N)⁺ = K⁻¹ (M N)⁺ = (NᵀN)⁻¹ M_N (M N)⁺.
pub fn b_pinv(t: &Equations, y: &Vector18) -> Vector18 {
    t.in_null_space(&t.fit(y))
}

/// M_N (M N)⁺ of the right-hand side of eq 18, M q̈_cmd + J_ηᵀ A⁻¹ J̇_η q̇ + B (C q̇ + G): with
/// J_ηᵀ A⁻¹ J̇_η q̇ = −(I − B) M q̈_0 (any q̈_0 with J_η q̈_0 = −J̇_η q̇) and (M N)⁺ B = M_N⁻¹ Nᵀ, it is
/// M_N (M N)⁺ M (q̈_cmd − q̈_0) + Nᵀ (M q̈_0 + C q̇ + G).
fn eq18_fit(t: &Equations, q_ddot_cmd: &Vector18) -> Vector6<f64> {
    t.fit(&t.mass.times(&(q_ddot_cmd - t.q0))) + t.n_m_q0 + t.n_bias
}

/// Minimum-norm mode, eqs 18-19: F = B^# (M q̈_cmd + J_ηᵀ A⁻¹ J̇_η q̇ + B (C q̇ + G)), argmin |F| over
/// all 18 generalized forces subject to eq 18.
pub fn control_min_norm(t: &Equations, q_ddot_cmd: &Vector18) -> Vector18 {
    t.in_null_space(&eq18_fit(t, q_ddot_cmd))
}

/// Eq 17 as printed: F = B^# (M q̈_cmd + J_ηᵀ A⁻¹ J̇_η q̇) + C q̇ + G. It satisfies eq 18 as the
/// minimum-norm F does, since B B^# projects onto range(B), which holds B (C q̇ + G); of all such F it
/// is the one with the least |F − C q̇ − G|. (M N)⁺ B (C q̇ + G) = M_N⁻¹ Nᵀ (C q̇ + G) leaves the fit.
pub fn control_eq17(t: &Equations, q_ddot_cmd: &Vector18) -> Vector18 {
    t.in_null_space(&(eq18_fit(t, q_ddot_cmd) - t.n_bias)) + t.coriolis + t.gravity
}

/// Actuated mode: leg forces τ solving B S τ = rhs (eq 18) in least squares, S selecting the leg lengths:
/// B S = M N M_N⁻¹ Nᵀ S, so τ = (Nᵀ S)⁻¹ M_N (M N)⁺ rhs (NaN where Nᵀ S, the platform's Jᵀ, is singular).
pub fn control_actuated(t: &Equations, q_ddot_cmd: &Vector18) -> Vector6<f64> {
    let ns = SMatrix::<f64, 6, 6>::from_fn(|r, c| t.null[(l_index(c), r)]);
    // nalgebra's LU: a second caller of linalg::solve6 makes LTO outline it from the reduced controller.
    ns.lu().solve(&eq18_fit(t, q_ddot_cmd)).unwrap_or_else(nan6)
}

/// S τ: the leg forces as a generalized force.
pub fn leg_forces<T: crate::scalar::Real>(tau: &Vector6<T>) -> SVector<T, 18> {
    let mut f = SVector::zeros();
    for (i, v) in tau.iter().enumerate() {
        f[l_index(i)] = *v;
    }
    f
}

/// Drift control: project (q, q̇) back onto η = 0, J_η q̇ = 0: Gauss-Newton minimum-norm steps J_η⁺ η
/// (none where N is not of full rank), then q̇'s part in null(J_η), q̇ − J_η⁺ J_η q̇ = N (NᵀN)⁻¹ Nᵀ q̇.
pub fn project(m: &Mechanism, q: &mut Vector18, q_dot: &mut Vector18) {
    let cl = Closure::new(m);
    let zero = Vector18::zeros();
    for _ in 0..8 {
        let legs = legs_of(m, q, &zero);
        let eta = eta(&cl, &legs);
        // Converged: the step would be of the order of η, below round-off in q.
        if eta.amax() < 1e-15 {
            break;
        }
        if let Some(dq) = min_norm_step(&cl, &legs, &eta) {
            *q -= dq;
        }
    }
    let null = null_basis(&cl, &legs_of(m, q, &zero));
    for _ in 0..2 {
        if let Some(v) = null_part(&null, q_dot) {
            *q_dot = v;
        }
    }
}

/// (q, q̇) of the pose x = (p, c) with rate ẋ.
pub fn state_of_pose(
    m: &Mechanism,
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
) -> (Vector18, Vector18) {
    let (q, q_dot, _) =
        kinematics::joint_coordinates(&kinematics::legs(m, x, x_dot, &Vector6::zeros()));
    (q, q_dot)
}
