//! The loop closure of the paper's model (docs/model.md, "Coordinates and constraints"): η, J_η and
//! J̇_η q̇ from the top joints, N, a basis of null(J_η), and a particular q̈ with J_η q̈ = −J̇_η q̇.

use super::bodies::Leg;
use super::{cols, Matrix12x18, Matrix18x6, Vector12};
use crate::kinematics::Vector18;
use crate::linalg::spd_solve;
use crate::params::Mechanism;
use crate::rotation::skew;
use nalgebra::{Matrix3, SMatrix, Vector3, Vector6};

/// Constant data of η: the side lengths |a_j − a_i| of triangle 1-2-3 and (α, β, γ)_k of points 4-6.
pub(super) struct Closure {
    len: [f64; 3],
    coef: [Vector3<f64>; 3],
}

const PAIRS: [(usize, usize); 3] = [(0, 1), (0, 2), (1, 2)];

impl Closure {
    pub(super) fn new(m: &Mechanism) -> Self {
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

/// η(q) from the top joints.
pub(super) fn eta(cl: &Closure, legs: &[Leg; 6]) -> Vector12 {
    let mut eta = Vector12::zeros();
    for (r, ((i, j), len)) in PAIRS.iter().zip(cl.len).enumerate() {
        eta[r] = ((legs[*j].top - legs[*i].top).norm_squared() - len * len) / (2.0 * len);
    }
    let p1 = legs[0].top;
    let (d2, d3) = (legs[1].top - p1, legs[2].top - p1);
    let n = d2.cross(&d3);
    for (k, c) in cl.coef.iter().enumerate() {
        eta.fixed_rows_mut::<3>(3 + 3 * k)
            .copy_from(&(legs[k + 3].top - p1 - c.x * d2 - c.y * d3 - c.z * n));
    }
    eta
}

/// η, J_η and J̇_η q̇ from the top joints.
pub(super) fn closure(cl: &Closure, legs: &[Leg; 6]) -> (Vector12, Matrix12x18, Vector12) {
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
        let g = d.transpose() / len;
        put(r, *jj, &g);
        put(r, *i, &-g);
        jdq[r] = (dd.norm_squared() + d.dot(&(legs[*jj].acc() - legs[*i].acc()))) / len;
    }
    let (p1, v1, a1) = (legs[0].top, legs[0].v, legs[0].acc());
    let (d2, d3) = (legs[1].top - p1, legs[2].top - p1);
    let (dd2, dd3) = (legs[1].v - v1, legs[2].v - v1);
    let (ad2, ad3) = (legs[1].acc() - a1, legs[2].acc() - a1);
    for (k, c) in cl.coef.iter().enumerate() {
        let (al, be, ga) = (c.x, c.y, c.z);
        let row = 3 + 3 * k;
        let leg = &legs[k + 3];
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
    (eta(cl, legs), j, jdq)
}

/// N: 18×6 basis of null(J_η), columns the translations and rotations of the top joints, exact off the manifold
/// too (η is equivariant under rigid motions).
pub(super) fn null_basis(cl: &Closure, legs: &[Leg; 6]) -> Matrix18x6 {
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

/// Top-joint displacements (or accelerations) δp with δp_1 = 0 that give η's linearization the values
/// `pairs` (d·(δp_j − δp_i), rows 1-3, pairs 1-2, 1-3, 2-3) and `points` (δp_k − α δp_2 − β δp_3
/// − γ (δp_2 × d_3 + d_2 × δp_3), rows 4-12): δp_2 along d_2, δp_3 in the plane of p_3 − p_1 and p_3 − p_2.
fn top_solve(
    cl: &Closure,
    legs: &[Leg; 6],
    pairs: [f64; 3],
    points: [Vector3<f64>; 3],
) -> [Vector3<f64>; 6] {
    let p1 = legs[0].top;
    let (d2, d3, d23) = (
        legs[1].top - p1,
        legs[2].top - p1,
        legs[2].top - legs[1].top,
    );
    let a2 = d2 * (pairs[0] / d2.norm_squared());
    let (r2, r3) = (pairs[1], pairs[2] + d23.dot(&a2));
    let (g11, g12, g22) = (d3.norm_squared(), d3.dot(&d23), d23.norm_squared());
    let det = g11 * g22 - g12 * g12;
    let a3 = d3 * ((r2 * g22 - r3 * g12) / det) + d23 * ((g11 * r3 - g12 * r2) / det);
    let mut dp = [Vector3::zeros(), a2, a3, a2, a2, a2];
    for ((c, b), a) in cl.coef.iter().zip(points).zip(&mut dp[3..]) {
        *a = b + a2 * c.x + a3 * c.y + (a2.cross(&d3) + d2.cross(&a3)) * c.z;
    }
    dp
}

/// q-space vector of per-leg J_top⁻¹ (v_i − w_i).
fn joints(legs: &[Leg; 6], v: &[Vector3<f64>; 6], w: impl Fn(&Leg) -> Vector3<f64>) -> Vector18 {
    let mut out = Vector18::zeros();
    for (i, (leg, vi)) in legs.iter().zip(v).enumerate() {
        let qi = leg.jt_inv(&(vi - w(leg)));
        for (k, c) in cols(i).into_iter().enumerate() {
            out[c] = qi[k];
        }
    }
    out
}

/// A particular q̈_0 with J_η q̈_0 = −J̇_η q̇ (η̈ = 0, eq 14 differentiated), without a solve with J_η:
/// J_η q̈ + J̇_η q̇ is η̈ at the top-joint accelerations p̈_i = J_top q̈_i + J̇_top q̇_i, so take p̈ from
/// `top_solve` with η̈ = 0 (the terms in ḋ moved to the right) and q̈_i = J_top⁻¹ (p̈_i − J̇_top q̇_i).
/// Eqs 16 and 18 hold for any particular: they differ by N a.
pub(super) fn particular(cl: &Closure, legs: &[Leg; 6]) -> Vector18 {
    let v1 = legs[0].v;
    let (dd2, dd3, dd23) = (legs[1].v - v1, legs[2].v - v1, legs[2].v - legs[1].v);
    let pairs = [
        -dd2.norm_squared(),
        -dd3.norm_squared(),
        -dd23.norm_squared(),
    ];
    let twist = 2.0 * dd2.cross(&dd3);
    let points = cl.coef.map(|c| twist * c.z);
    joints(legs, &top_solve(cl, legs, pairs, points), Leg::acc)
}

/// N (NᵀN)⁻¹ z: the x in range(N) = null(J_η) with Nᵀ x = z; `None` if NᵀN is not positive definite
/// (N not of full rank, or not finite).
pub(super) fn with_null_coordinates(null: &Matrix18x6, z: &Vector6<f64>) -> Option<Vector18> {
    spd_solve(&null.tr_mul(null), z).map(|c| null * c)
}

/// x's part in null(J_η): N (NᵀN)⁻¹ Nᵀ x, the orthogonal projector onto range(N).
pub(super) fn null_part(null: &Matrix18x6, x: &Vector18) -> Option<Vector18> {
    with_null_coordinates(null, &null.tr_mul(x))
}

/// J_η⁺ η, the Gauss-Newton minimum-norm step: a particular Δq with J_η Δq = η (η's linearization from
/// `top_solve`) less its part in null(J_η); `None` where N is not of full rank.
pub(super) fn min_norm_step(cl: &Closure, legs: &[Leg; 6], eta: &Vector12) -> Option<Vector18> {
    let pairs = std::array::from_fn(|r| cl.len[r] * eta[r]);
    let points = std::array::from_fn(|k| eta.fixed_rows::<3>(3 + 3 * k).into());
    let dq = joints(legs, &top_solve(cl, legs, pairs, points), |_| {
        Vector3::zeros()
    });
    let null = null_basis(cl, legs);
    Some(dq - null_part(&null, &dq)?)
}
