//! The loop closure of the paper's model (docs/model.md, "Coordinates and constraints"): η, J_η and
//! J̇_η q̇ from the top joints, N, a basis of null(J_η), and a particular q̈ with J_η q̈ = −J̇_η q̇.

use super::bodies::Leg;
use super::{cols, Matrix12x18, Matrix18x6, Vector12};
use crate::kinematics::Vector18;
use crate::params::Mechanism;
use crate::rotation::skew;
use nalgebra::{Matrix3, SMatrix, Vector3};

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

/// η, J_η and J̇_η q̇ from the top joints.
pub(super) fn closure(cl: &Closure, legs: &[Leg; 6]) -> (Vector12, Matrix12x18, Vector12) {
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

/// A particular q̈_0 with J_η q̈_0 = −J̇_η q̇ (eq 14's second derivative of η = 0), without a solve with J_η:
/// J_η q̈ + J̇_η q̇ is η̈ at the top-joint accelerations p̈_i = J_top q̈_i + J̇_top q̇_i, so choose p̈ with η̈ = 0
/// (p̈_1 = 0, p̈_2 along d_2, p̈_3 in the plane of p_3 − p_1 and p_3 − p_2, p̈_4..6 from η's rows) and take
/// q̈_i = J_top⁻¹ (p̈_i − J̇_top q̇_i). Eqs 16 and 18 hold for any particular: they differ by N a.
pub(super) fn particular(cl: &Closure, legs: &[Leg; 6]) -> Vector18 {
    let (p1, v1) = (legs[0].top, legs[0].v);
    let (d2, d3, d23) = (
        legs[1].top - p1,
        legs[2].top - p1,
        legs[2].top - legs[1].top,
    );
    let (dd2, dd3, dd23) = (legs[1].v - v1, legs[2].v - v1, legs[2].v - legs[1].v);
    // Rows 1-3: d·(p̈_j − p̈_i) + |ḋ|² = 0 for the pairs 1-2, 1-3, 2-3.
    let a2 = d2 * (-dd2.norm_squared() / d2.norm_squared());
    let (r2, r3) = (-dd3.norm_squared(), d23.dot(&a2) - dd23.norm_squared());
    let (g11, g12, g22) = (d3.norm_squared(), d3.dot(&d23), d23.norm_squared());
    let det = g11 * g22 - g12 * g12;
    let a3 = d3 * ((r2 * g22 - r3 * g12) / det) + d23 * ((g11 * r3 - g12 * r2) / det);
    let mut p_ddot = [Vector3::zeros(), a2, a3, a2, a2, a2];
    // Rows 4-12: p̈_k = α p̈_2 + β p̈_3 + γ (p̈_2 × d_3 + 2 ḋ_2 × ḋ_3 + d_2 × p̈_3), relative to p̈_1 = 0.
    let twist = 2.0 * dd2.cross(&dd3);
    for (c, a) in cl.coef.iter().zip(&mut p_ddot[3..]) {
        *a = a2 * c.x + a3 * c.y + (a2.cross(&d3) + twist + d2.cross(&a3)) * c.z;
    }
    let mut q0 = Vector18::zeros();
    for (i, (leg, a)) in legs.iter().zip(&p_ddot).enumerate() {
        let qi = leg.jt_inv(&(a - leg.acc()));
        for (k, c) in cols(i).into_iter().enumerate() {
            q0[c] = qi[k];
        }
    }
    q0
}

const fn pair_cols(i: usize, j: usize) -> [usize; 6] {
    let (a, b) = (cols(i), cols(j));
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}

const fn point_cols(k: usize) -> [usize; 12] {
    let (a, b, c, d) = (cols(0), cols(1), cols(2), cols(k));
    [
        a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2],
    ]
}

const PAIR_COLS: [[usize; 6]; 3] = [pair_cols(0, 1), pair_cols(0, 2), pair_cols(1, 2)];
const POINT_COLS: [[usize; 12]; 3] = [point_cols(3), point_cols(4), point_cols(5)];

/// The columns of q where each row of J_η may be non-zero (`closure`): the coordinates of the legs whose
/// top joints the row involves.
pub(super) const J_ETA_ROWS: [&[usize]; 12] = [
    &PAIR_COLS[0],
    &PAIR_COLS[1],
    &PAIR_COLS[2],
    &POINT_COLS[0],
    &POINT_COLS[0],
    &POINT_COLS[0],
    &POINT_COLS[1],
    &POINT_COLS[1],
    &POINT_COLS[1],
    &POINT_COLS[2],
    &POINT_COLS[2],
    &POINT_COLS[2],
];
