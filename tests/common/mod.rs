//! Shared by the integration tests of the paper's model (`tests/paper.rs`, `tests/modes.rs`).
// Each test crate uses a part of this module.
#![allow(dead_code)]

use nalgebra::{SMatrix, Vector6};
use srspm::kinematics::Vector18;
use srspm::paper::Terms;

/// xorshift64*, uniform in [−1, 1).
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (v >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    pub fn v6(&mut self, s: f64) -> Vector6<f64> {
        Vector6::from_fn(|_, _| s * self.next())
    }
    pub fn v12(&mut self, s: f64) -> SMatrix<f64, 12, 1> {
        SMatrix::from_fn(|_, _| s * self.next())
    }
    pub fn v18(&mut self, s: f64) -> Vector18 {
        Vector18::from_fn(|_, _| s * self.next())
    }
}

/// Eq 16 literally, with M⁻¹ and A = J_η M⁻¹ J_ηᵀ: q̈ under the generalized force F.
pub fn eq16(t: &Terms, f_ext: &Vector18) -> Vector18 {
    let m_inv = t.mass.try_inverse().unwrap();
    let f = f_ext - t.coriolis - t.gravity;
    let a = t.j_eta * m_inv * t.j_eta.transpose();
    let lam = a.try_inverse().unwrap() * (t.j_eta_dot_q_dot + t.j_eta * m_inv * f);
    m_inv * (f - t.j_eta.transpose() * lam)
}
