//! M of eqs 11-12 by its structure: each leg's 3×3 block couples only its own coordinates, and the platform
//! (with the payload) adds J_xᵀ W J_x, J_x = [J_pq; J_ωq] (6×18) and W its 6×6 spatial inertia about p in the
//! base frame. M v then costs a few hundred flops and M N a few thousand, without the 18×18 matrix.

use super::bodies::{Leg, Platform};
use super::{cols, Matrix18};
use crate::params::Mechanism;
use crate::rotation::skew;
use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3};

/// M = diag(D_i) + J_xᵀ W J_x.
#[derive(Clone, Debug)]
pub(super) struct Mass {
    /// D_i, leg i's block in its (l_i, φ_i, ψ_i) (eq 12).
    legs: [Matrix3<f64>; 6],
    /// Leg i's columns of J_x: J_top/6 over the platform's block of J_ωq (eqs 4, 10).
    jx: [SMatrix<f64, 6, 3>; 6],
    /// W = [[m I, −m_c [r]×], [m_c [r]×, I_p + I_c − m_c [r]×²]], m = m_p + m_c (eq 11 and the payload).
    w: Matrix6<f64>,
}

impl Mass {
    pub(super) fn new(m: &Mechanism, legs: &[Leg; 6], pl: &Platform) -> Self {
        let md = &m.mass;
        let (ma, mb) = (md.lower.body.mass, md.upper.body.mass);
        let i_leg = Matrix3::from_diagonal(&(md.lower.body.inertia + md.upper.body.inertia));
        let blocks = std::array::from_fn(|i| {
            let leg = &legs[i];
            let (ja, jb, jw) = (
                leg.lower(md.lower.com).0,
                leg.upper(md.upper.com).0,
                leg.omega().0,
            );
            ja.transpose() * ma * ja + jb.transpose() * mb * jb + jw.transpose() * i_leg * jw
            // eq 12
        });
        let jx = std::array::from_fn(|i| {
            let mut b = SMatrix::<f64, 6, 3>::zeros();
            b.fixed_rows_mut::<3>(0).copy_from(&(legs[i].jt / 6.0));
            b.fixed_rows_mut::<3>(3).copy_from(&pl.jw[i]);
            b
        });
        let mut mass = md.platform.mass;
        let mut rot_inertia =
            pl.rot * Matrix3::from_diagonal(&md.platform.inertia) * pl.rot.transpose();
        let mut coupling = Matrix3::zeros();
        if md.payload.is_some() {
            // The payload at r = R c from p moves with ṗ − [r]× ω (docs/model.md, "Payload and wrench").
            let mc = md.payload.mass;
            let (r, i_c): (Vector3<f64>, Matrix3<f64>) = md.payload.at(&pl.rot);
            let rx = skew(&r);
            mass += mc;
            coupling = rx * mc;
            rot_inertia += i_c - rx * rx * mc;
        }
        let mut w = Matrix6::zeros();
        w.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * mass));
        w.fixed_view_mut::<3, 3>(0, 3).copy_from(&-coupling);
        w.fixed_view_mut::<3, 3>(3, 0).copy_from(&coupling);
        w.fixed_view_mut::<3, 3>(3, 3).copy_from(&rot_inertia);
        Self {
            legs: blocks,
            jx,
            w,
        }
    }

    /// M X for any 18×K X (a vector, or N).
    pub(super) fn times<const K: usize>(&self, x: &SMatrix<f64, 18, K>) -> SMatrix<f64, 18, K> {
        let xi: [SMatrix<f64, 3, K>; 6] =
            std::array::from_fn(|i| SMatrix::from_fn(|r, c| x[(cols(i)[r], c)]));
        let mut jx_x = SMatrix::<f64, 6, K>::zeros();
        for (j, b) in self.jx.iter().zip(&xi) {
            jx_x += j * b;
        }
        let w_jx_x = self.w * jx_x;
        let mut out = SMatrix::<f64, 18, K>::zeros();
        for (i, b) in xi.iter().enumerate() {
            let yi = self.legs[i] * b + self.jx[i].tr_mul(&w_jx_x);
            for (r, row) in cols(i).into_iter().enumerate() {
                out.row_mut(row).copy_from(&yi.row(r));
            }
        }
        out
    }

    /// M itself, for the literal eqs 16-17 (`Terms`).
    pub(super) fn dense(&self) -> Matrix18 {
        self.times(&Matrix18::identity())
    }
}
