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

mod bodies;

use crate::kinematics::{self, l_index, phi_index, psi_index, Vector18};
pub use crate::linalg::Matrix18x6;
use crate::linalg::{least_squares, min_norm_solve, spd_solve};
use crate::params::Mechanism;
use crate::rotation::skew;
use crate::scalar::{lift, Real};
use bodies::{legs_of, Leg, Platform};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};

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
        j_omega_q_dot: sum(&|i| scatter(i, &pl.jw_dot[i])),
        j_paq_dot: std::array::from_fn(|i| scatter(i, &legs[i].lower(da).1)),
        j_pbq_dot: std::array::from_fn(|i| scatter(i, &legs[i].upper(db).1)),
        j_omega_lq_dot: std::array::from_fn(|i| scatter(i, &legs[i].omega().1)),
    }
}

/// Constant data of η: the side lengths |a_j − a_i| of triangle 1-2-3 and (α, β, γ)_k of points 4-6.
struct Closure {
    len: [f64; 3],
    coef: [Vector3<f64>; 3],
}

const PAIRS: [(usize, usize); 3] = [(0, 1), (0, 2), (1, 2)];

impl Closure {
    fn new(m: &Mechanism) -> Self {
        let a = &m.a();
        let (e2, e3) = (a[1] - a[0], a[2] - a[0]);
        let basis = Matrix3::from_columns(&[e2, e3, e2.cross(&e3)]);
        let inv = basis
            .try_inverse()
            .unwrap_or_else(|| Matrix3::from_element(f64::NAN));
        Self {
            len: PAIRS.map(|(i, j)| (a[j] - a[i]).norm()),
            coef: std::array::from_fn(|k| inv * (a[k + 3] - a[0])),
        }
    }
}

/// η, J_η and J̇_η q̇ from the top joints.
fn closure(m: &Mechanism, legs: &[Leg; 6]) -> (Vector12, Matrix12x18, Vector12) {
    let cl = Closure::new(m);
    let mut eta = Vector12::zeros();
    let mut j = Matrix12x18::zeros();
    let mut jdq = Vector12::zeros();
    // Row blocks ∂η/∂p_i (1×3 or 3×3) times J_top of leg i.
    let mut put = |row: usize, i: usize, e: &SMatrix<f64, 1, 3>| {
        let jr = e * legs[i].jt;
        for (k, c) in cols(i).into_iter().enumerate() {
            j[(row, c)] += jr[k];
        }
    };
    for (r, ((i, jj), len)) in PAIRS.iter().zip(cl.len).enumerate() {
        let d = legs[*jj].top - legs[*i].top;
        let dd = legs[*jj].v - legs[*i].v;
        eta[r] = (d.norm_squared() - len * len) / (2.0 * len);
        let g = d.transpose() / len;
        put(r, *jj, &g);
        put(r, *i, &-g);
        jdq[r] = (dd.norm_squared() + d.dot(&(legs[*jj].acc() - legs[*i].acc()))) / len;
    }
    let (p1, v1, a1) = (legs[0].top, legs[0].v, legs[0].acc());
    let (d2, d3) = (legs[1].top - p1, legs[2].top - p1);
    let (dd2, dd3) = (legs[1].v - v1, legs[2].v - v1);
    let (ad2, ad3) = (legs[1].acc() - a1, legs[2].acc() - a1);
    let n = d2.cross(&d3);
    for (k, c) in cl.coef.iter().enumerate() {
        let (al, be, ga) = (c.x, c.y, c.z);
        let row = 3 + 3 * k;
        let leg = &legs[k + 3];
        eta.fixed_rows_mut::<3>(row)
            .copy_from(&(leg.top - p1 - al * d2 - be * d3 - ga * n));
        let e2 = -al * Matrix3::identity() + ga * skew(&d3);
        let e3 = -be * Matrix3::identity() - ga * skew(&d2);
        let e1 = -Matrix3::identity() - e2 - e3;
        for (i, e) in [(k + 3, Matrix3::identity()), (0, e1), (1, e2), (2, e3)] {
            let jb = e * legs[i].jt;
            for (kk, cc) in cols(i).into_iter().enumerate() {
                j.fixed_view_mut::<3, 1>(row, cc).copy_from(&jb.column(kk));
            }
        }
        let acc = leg.acc()
            - a1
            - al * ad2
            - be * ad3
            - ga * (ad2.cross(&d3) + 2.0 * dd2.cross(&dd3) + d2.cross(&ad3));
        jdq.fixed_rows_mut::<3>(row).copy_from(&acc);
    }
    (eta, j, jdq)
}

/// N: 18×6 basis of null(J_η), columns the translations and rotations of the top joints, exact off the manifold
/// too (η is equivariant under rigid motions).
fn null_basis(m: &Mechanism, legs: &[Leg; 6]) -> Matrix18x6 {
    let cl = Closure::new(m);
    let p1 = legs[0].top;
    let (d2, d3) = (legs[1].top - p1, legs[2].top - p1);
    let n = d2.cross(&d3);
    let s: [Vector3<f64>; 6] = std::array::from_fn(|i| match i {
        0 => Vector3::zeros(),
        1 => d2,
        2 => d3,
        k => cl.coef[k - 3].x * d2 + cl.coef[k - 3].y * d3 + cl.coef[k - 3].z * n,
    });
    let mut out = Matrix18x6::zeros();
    for (i, (leg, si)) in legs.iter().zip(&s).enumerate() {
        for k in 0..3 {
            let e = Vector3::ith(k, 1.0);
            let qt = leg.jt_inv(&e);
            let qr = leg.jt_inv(&e.cross(si));
            for (r, c) in cols(i).into_iter().enumerate() {
                out[(c, k)] = qt[r];
                out[(c, 3 + k)] = qr[r];
            }
        }
    }
    out
}

/// η(q): 12 independent loop-closure constraints, zero on the manifold.
pub fn constraints(m: &Mechanism, q: &Vector18) -> Vector12 {
    closure(m, &legs_of(m, q, &Vector18::zeros())).0
}

/// J_η(q).
pub fn constraint_jacobian(m: &Mechanism, q: &Vector18) -> Matrix12x18 {
    closure(m, &legs_of(m, q, &Vector18::zeros())).1
}

/// Everything eqs 14-19 need at one state.
#[derive(Clone, Debug)]
pub struct Terms {
    /// M, eqs 11-12.
    pub mass: Matrix18,
    /// C q̇.
    pub coriolis: Vector18,
    /// G = ∂V/∂q.
    pub gravity: Vector18,
    pub j_eta: Matrix12x18,
    pub j_eta_dot_q_dot: Vector12,
    /// N, a basis of null(J_η) (not in the paper: it replaces M⁻¹ in eqs 15-17).
    pub null: Matrix18x6,
}

fn add_block<T: Real>(mass: &mut SMatrix<T, 18, 18>, i: usize, block: &Matrix3<T>) {
    for (r, ri) in cols(i).into_iter().enumerate() {
        for (c, ci) in cols(i).into_iter().enumerate() {
            mass[(ri, ci)] += block[(r, c)];
        }
    }
}

fn add_vec<T: Real>(v: &mut SVector<T, 18>, i: usize, block: &Vector3<T>) {
    for (r, ri) in cols(i).into_iter().enumerate() {
        v[ri] += block[r];
    }
}

pub fn terms(m: &Mechanism, q: &Vector18, q_dot: &Vector18) -> Terms {
    let legs = legs_of(m, q, q_dot);
    let pl = Platform::new(m, &legs);
    let (mass, coriolis, gravity) = inertial::<f64, true>(m, &legs, &pl);
    let (_, j_eta, j_eta_dot_q_dot) = closure(m, &legs);
    Terms {
        mass,
        coriolis,
        gravity,
        j_eta,
        j_eta_dot_q_dot,
        null: null_basis(m, &legs),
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
    let (_, coriolis, gravity) = inertial::<T, false>(m, &legs, &pl);
    coriolis + gravity
}

/// M (if `MASS`; else zero), C q̇ and G (eqs 11-13) of the legs and the platform, and the payload's
/// and the wrench's.
#[allow(clippy::type_complexity)]
fn inertial<T: Real, const MASS: bool>(
    m: &Mechanism,
    legs: &[Leg<T>; 6],
    pl: &Platform<T>,
) -> (SMatrix<T, 18, 18>, SVector<T, 18>, SVector<T, 18>) {
    let md = &m.mass;
    let g = T::from(md.gravity);
    let (ma, mb) = (T::from(md.lower.body.mass), T::from(md.upper.body.mass));
    let i_leg = Matrix3::from_diagonal(&lift(&(md.lower.body.inertia + md.upper.body.inertia)));
    let mut mass = SMatrix::<T, 18, 18>::zeros();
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
        if MASS {
            let block =
                ja.transpose() * ma * ja + jb.transpose() * mb * jb + jw.transpose() * i_leg * jw; // eq 12
            add_block(&mut mass, i, &block);
        }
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
    let mut acc_w = Vector3::zeros();
    let six = T::from(6.0);
    for (i, leg) in legs.iter().enumerate() {
        for (k, c) in cols(i).into_iter().enumerate() {
            jp.set_column(c, &(leg.jt.column(k) / six));
            jw.set_column(c, &pl.jw[i].column(k));
        }
        acc_p += leg.acc() / six;
        acc_w += pl.jw_dot[i] * leg.qd;
    }
    let mp = T::from(md.platform.mass);
    let i_p = pl.rot * Matrix3::from_diagonal(&lift(&md.platform.inertia)) * pl.rot.transpose();
    if MASS {
        mass += jp.transpose() * mp * jp + jw.transpose() * i_p * jw; // eq 11
    }
    let iw = i_p * pl.omega;
    coriolis += jp.transpose() * mp * acc_p + jw.transpose() * (i_p * acc_w + pl.omega.cross(&iw));
    gravity += jp.row(2).transpose() * (g * mp);
    add_loads::<T, MASS>(
        m,
        pl,
        (&jp, &jw),
        (&acc_p, &acc_w),
        &mut mass,
        &mut coriolis,
        &mut gravity,
    );
    (mass, coriolis, gravity)
}

/// The payload and the external wrench (docs/model.md, "Payload and wrench"): the payload as one more
/// body on the platform, its centre of mass at r = R c with J_c = J_pq − [r]× J_ωq; the wrench as
/// the generalized force J_pqᵀ F + J_ωqᵀ M, taken off G (the legs need not supply it).
fn add_loads<T: Real, const MASS: bool>(
    m: &Mechanism,
    pl: &Platform<T>,
    (jp, jw): (&SMatrix<T, 3, 18>, &SMatrix<T, 3, 18>),
    (acc_p, acc_w): (&Vector3<T>, &Vector3<T>),
    mass: &mut SMatrix<T, 18, 18>,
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
        if MASS {
            *mass += jc.transpose() * mc * jc + jw.transpose() * i_c * jw;
        }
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

/// M_N = Nᵀ M N and M N.
fn reduced(t: &Terms) -> (SMatrix<f64, 6, 6>, Matrix18x6) {
    let mn = t.mass * t.null;
    (t.null.transpose() * mn, mn)
}

/// M_N⁻¹ b: M_N is positive definite unless the mass data make it singular (then LU, or NaN).
fn solve6(a: &SMatrix<f64, 6, 6>, b: &Vector6<f64>) -> Vector6<f64> {
    spd_solve(a, b)
        .or_else(|| a.lu().solve(b))
        .unwrap_or_else(|| Vector6::from_element(f64::NAN))
}

/// A particular q̈ with J_η q̈ = −J̇_η q̇ (minimum norm).
fn particular(t: &Terms) -> Vector18 {
    -min_norm_solve(&t.j_eta, &t.j_eta_dot_q_dot)
        .unwrap_or_else(|| Vector18::from_element(f64::NAN))
}

/// Forward dynamics, eqs 15-16: q̈ for a generalized force F. Solved as q̈ = q̈_0 + N a with
/// M_N a = Nᵀ (f − M q̈_0), f = F − C q̇ − G: the same q̈ as eq 16 when M is invertible.
pub fn forward_dynamics(t: &Terms, f: &Vector18) -> Vector18 {
    let q0 = particular(t);
    let (m_n, _) = reduced(t);
    let rhs = t.null.transpose() * (f - t.coriolis - t.gravity - t.mass * q0);
    q0 + t.null * solve6(&m_n, &rhs)
}

/// B y = M N M_N⁻¹ Nᵀ y. Eq 17's B = I − J_ηᵀ A⁻¹ J_η M⁻¹ is Pᵀ, P = N M_N⁻¹ Nᵀ M being the M-orthogonal
/// projector onto null(J_η).
fn b_apply(t: &Terms, y: &Vector18) -> Vector18 {
    let (m_n, mn) = reduced(t);
    mn * solve6(&m_n, &(t.null.transpose() * y))
}

/// B of eq 17.
pub fn b_matrix(t: &Terms) -> Matrix18 {
    let (m_n, mn) = reduced(t);
    let inv = m_n
        .try_inverse()
        .unwrap_or_else(|| SMatrix::from_element(f64::NAN));
    mn * inv * t.null.transpose()
}

/// Least-squares solution of the full-column-rank system A x = y (NaN if it is not).
fn lstsq(a: &Matrix18x6, y: &Vector18) -> Vector6<f64> {
    least_squares(a, y).unwrap_or_else(|| Vector6::from_element(f64::NAN))
}

/// B^# y = N (B N)^+ y: the row space of B is null(J_η) = range(N).
pub fn b_pinv(t: &Terms, y: &Vector18) -> Vector18 {
    let (m_n, mn) = reduced(t);
    let ntn = t.null.transpose() * t.null;
    let Some(k) = spd_solve(&m_n, &ntn) else {
        return Vector18::from_element(f64::NAN);
    };
    t.null * lstsq(&(mn * k), y)
}

/// The right-hand side of eq 18: M q̈_cmd + J_ηᵀ A⁻¹ J̇_η q̇ + B (C q̇ + G),
/// with J_ηᵀ A⁻¹ J̇_η q̇ = −(I − B) M q̈_0 for any q̈_0 with J_η q̈_0 = −J̇_η q̇.
fn eq18_rhs(t: &Terms, q_ddot_cmd: &Vector18) -> Vector18 {
    let m_q0 = t.mass * particular(t);
    t.mass * q_ddot_cmd - m_q0 + b_apply(t, &(m_q0 + t.coriolis + t.gravity))
}

/// Minimum-norm mode, eqs 18-19: F = B^# (M q̈_cmd + J_ηᵀ A⁻¹ J̇_η q̇ + B (C q̇ + G)), argmin |F| over
/// all 18 generalized forces subject to eq 18.
pub fn control_min_norm(t: &Terms, q_ddot_cmd: &Vector18) -> Vector18 {
    b_pinv(t, &eq18_rhs(t, q_ddot_cmd))
}

/// Eq 17 as printed: F = B^# (M q̈_cmd + J_ηᵀ A⁻¹ J̇_η q̇) + C q̇ + G. It satisfies eq 18 as the
/// minimum-norm F does, since B B^# projects onto range(B), which holds B (C q̇ + G); of all such F it
/// is the one with the least |F − C q̇ − G|.
pub fn control_eq17(t: &Terms, q_ddot_cmd: &Vector18) -> Vector18 {
    let m_q0 = t.mass * particular(t);
    let y = t.mass * q_ddot_cmd - m_q0 + b_apply(t, &m_q0);
    b_pinv(t, &y) + t.coriolis + t.gravity
}

/// Actuated mode: leg forces τ solving B S τ = rhs (eq 18) in least squares, S selecting the leg lengths.
pub fn control_actuated(t: &Terms, q_ddot_cmd: &Vector18) -> Vector6<f64> {
    let (m_n, mn) = reduced(t);
    let ns = SMatrix::<f64, 6, 6>::from_fn(|r, c| t.null[(l_index(c), r)]);
    let Some(k) = spd_solve(&m_n, &ns) else {
        return Vector6::from_element(f64::NAN);
    };
    lstsq(&(mn * k), &eq18_rhs(t, q_ddot_cmd))
}

/// S τ: the leg forces as a generalized force.
pub fn leg_forces<T: crate::scalar::Real>(tau: &Vector6<T>) -> SVector<T, 18> {
    let mut f = SVector::zeros();
    for (i, v) in tau.iter().enumerate() {
        f[l_index(i)] = *v;
    }
    f
}

/// Drift control: project (q, q̇) back onto η = 0, J_η q̇ = 0 (Gauss-Newton minimum-norm steps).
pub fn project(m: &Mechanism, q: &mut Vector18, q_dot: &mut Vector18) {
    let min_norm =
        |j: &Matrix12x18, r: &Vector12| min_norm_solve(j, r).unwrap_or_else(Vector18::zeros);
    for _ in 0..8 {
        let (eta, j, _) = closure(m, &legs_of(m, q, &Vector18::zeros()));
        *q -= min_norm(&j, &eta);
        if eta.amax() < 1e-15 {
            break;
        }
    }
    let j = constraint_jacobian(m, q);
    for _ in 0..2 {
        let r = j * *q_dot;
        *q_dot -= min_norm(&j, &r);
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
