//! The reduced formulation: the mechanism in the six platform coordinates x = (p, c), legs' inertia included.
//!
//! Kane's equations in twist coordinates t = (ṗ, ω). Every leg body moves linearly with its top joint's
//! velocity v_i = ṗ + ω × r_i, so each leg folds into a 3×3 effective mass at its top joint, and
//!
//!   M_t ṫ + h_t = w,    w = Jᵀ f  (leg forces)  or  w = Q_tᵀ F  (any 18-vector of generalized forces),
//!
//! where q̇ = Q_t t. This is the fast path; the paper's 18-coordinate form is `paper`.

use crate::kinematics::{jacobian_of, LegMotion, Vector18};
use crate::params::Mechanism;
use crate::rotation::{omega_map, omega_map_inverse, omega_map_rate, rotation, skew};
use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3, Vector6};
use std::ops::AddAssign;

/// ∂q/∂t: 18×6.
pub type Matrix18x6 = SMatrix<f64, 18, 6>;

const E_Y: Vector3<f64> = Vector3::new(0.0, 1.0, 0.0);
const E_Z: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);

/// One leg as seen from its top joint, whose velocity is v.
#[derive(Clone, Copy, Debug)]
struct LegMaps {
    /// φ̇ = g_phi · v, ψ̇ = g_psi · v; the leg's angular velocity is ω_l = φ̇ e_y + ψ̇ e_psi.
    g_phi: Vector3<f64>,
    g_psi: Vector3<f64>,
    /// R_y(φ) e_x: the ψ axis.
    e_psi: Vector3<f64>,
    /// R_l diag(I) R_lᵀ of both parts together, in the base frame.
    inertia: Matrix3<f64>,
    /// The effective 3×3 mass of the leg at its top joint: Σ V_kᵀ m_k V_k + Wᵀ I W.
    effective: Matrix3<f64>,
}

impl LegMaps {
    fn new(m: &Mechanism, leg: &LegMotion) -> Self {
        let (u, l) = (leg.u, leg.l);
        let md = &m.mass;
        // u = (sin φ cos ψ, −sin ψ, cos φ cos ψ), with cos ψ > 0.
        let cos_psi = (u.x * u.x + u.z * u.z).sqrt();
        let (sin_phi, cos_phi, sin_psi) = (u.x / cos_psi, u.z / cos_psi, -u.y);
        let e_psi = Vector3::new(cos_phi, 0.0, -sin_phi);
        let e_2 = Vector3::new(sin_phi * sin_psi, cos_psi, cos_phi * sin_psi);
        let i = md.lower.body.inertia + md.upper.body.inertia;
        let inertia =
            i.x * e_psi * e_psi.transpose() + i.y * e_2 * e_2.transpose() + i.z * u * u.transpose();
        // φ̇ = (u_z u̇_x − u_x u̇_z)/cos²ψ and ψ̇ = −u̇_y / cos ψ, with u̇ = (I − uuᵀ) v / l.
        let g_phi = Vector3::new(u.z, 0.0, -u.x) / (cos_psi * cos_psi * l);
        let g_psi = (u.y * u - E_Y) / (cos_psi * l);
        // The centres of mass move with V_lower = s_a P / l and V_upper = uuᵀ + (l − s_b) P / l,
        // P = I − uuᵀ; e_y and e_psi are principal directions of I_w, so Wᵀ I W has two terms.
        let uu = u * u.transpose();
        let (s_a, s_b) = (md.lower.com, l - md.upper.com);
        let k = (md.lower.body.mass * s_a * s_a + md.upper.body.mass * s_b * s_b) / (l * l);
        let i_yy = i.y * cos_psi * cos_psi + i.z * sin_psi * sin_psi;
        let effective = md.upper.body.mass * uu
            + k * (Matrix3::identity() - uu)
            + i_yy * g_phi * g_phi.transpose()
            + i.x * g_psi * g_psi.transpose();
        Self {
            g_phi,
            g_psi,
            e_psi,
            inertia,
            effective,
        }
    }

    /// The leg's inertial and gravity forces, reduced to its top joint, at the leg's accelerations.
    fn force(&self, m: &Mechanism, leg: &LegMotion) -> Vector3<f64> {
        let md = &m.mass;
        let (u, l) = (leg.u, leg.l);
        let gravity = md.gravity * E_Z;
        let omega_l = leg.phi_dot * E_Y + leg.psi_dot * self.e_psi;
        let alpha_l = leg.phi_ddot * E_Y
            + leg.psi_ddot * self.e_psi
            + leg.phi_dot * leg.psi_dot * E_Y.cross(&self.e_psi);
        let s_b = l - md.upper.com;
        let f_lower = md.lower.body.mass * (md.lower.com * leg.u_ddot + gravity);
        let f_upper = md.upper.body.mass
            * (leg.l_ddot * u + 2.0 * leg.l_dot * leg.u_dot + s_b * leg.u_ddot + gravity);
        let h = self.inertia * alpha_l + omega_l.cross(&(self.inertia * omega_l));
        let perpendicular = |f: Vector3<f64>| f - u.dot(&f) * u;
        perpendicular(md.lower.com * f_lower + s_b * f_upper) / l
            + u.dot(&f_upper) * u
            + E_Y.dot(&h) * self.g_phi
            + self.e_psi.dot(&h) * self.g_psi
    }
}

/// The row [vᵀ, (r × v)ᵀ] = vᵀ T.
fn wrench_row(r: &Vector3<f64>, v: &Vector3<f64>) -> Vector6<f64> {
    let w = r.cross(v);
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// The reduced equations of motion at one state (x, ẋ).
#[derive(Clone, Debug)]
pub struct Dynamics {
    /// The legs at ṫ = 0: their accelerations are the velocity-dependent parts.
    pub legs: [LegMotion; 6],
    /// t = (ṗ, ω).
    pub twist: Vector6<f64>,
    /// The leg Jacobian, l̇ = J t.
    pub jacobian: Matrix6<f64>,
    /// M_t.
    pub mass: Matrix6<f64>,
    /// h_t: velocity-dependent inertial forces plus gravity.
    pub bias: Vector6<f64>,
    maps: [LegMaps; 6],
    c: Vector3<f64>,
    c_dot: Vector3<f64>,
}

impl Dynamics {
    pub fn new(m: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> Self {
        let p: Vector3<f64> = x.fixed_rows::<3>(0).into();
        let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
        let p_dot: Vector3<f64> = x_dot.fixed_rows::<3>(0).into();
        let c_dot: Vector3<f64> = x_dot.fixed_rows::<3>(3).into();
        let rot = rotation(&c);
        let omega = omega_map(&c) * c_dot;
        let mut twist = Vector6::zeros();
        twist.fixed_rows_mut::<3>(0).copy_from(&p_dot);
        twist.fixed_rows_mut::<3>(3).copy_from(&omega);

        let md = &m.mass;
        let gravity = md.gravity * E_Z;
        let platform_inertia = rot * Matrix3::from_diagonal(&md.platform.inertia) * rot.transpose();
        let mut mass = Matrix6::zeros();
        mass.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(md.platform.mass * Matrix3::identity()));
        mass.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&platform_inertia);
        let mut bias = Vector6::zeros();
        bias.fixed_rows_mut::<3>(0)
            .copy_from(&(md.platform.mass * gravity));
        bias.fixed_rows_mut::<3>(3)
            .copy_from(&omega.cross(&(platform_inertia * omega)));

        let legs: [LegMotion; 6] = std::array::from_fn(|i| {
            let r = rot * m.a[i];
            let v = p_dot + omega.cross(&r);
            let acc = omega.cross(&omega.cross(&r));
            LegMotion::new(&m.b[i], &(p + r), r, v, acc)
        });
        let maps: [LegMaps; 6] = std::array::from_fn(|i| LegMaps::new(m, &legs[i]));
        // Each leg adds Tᵀ M_i T and Tᵀ F_i, T = [I, S], S = −[r]×, block by block.
        let (mut m12, mut m22) = (Matrix3::zeros(), Matrix3::zeros());
        for (leg, map) in legs.iter().zip(&maps) {
            let s = -skew(&leg.r);
            let a = map.effective;
            let a_s = a * s;
            mass.fixed_view_mut::<3, 3>(0, 0).add_assign(&a);
            m12 += a_s;
            m22 += s.tr_mul(&a_s);
            let f = map.force(m, leg);
            bias.fixed_rows_mut::<3>(0).add_assign(&f);
            bias.fixed_rows_mut::<3>(3).add_assign(&leg.r.cross(&f));
        }
        mass.fixed_view_mut::<3, 3>(0, 3).copy_from(&m12);
        mass.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&m12.transpose());
        mass.fixed_view_mut::<3, 3>(3, 3).add_assign(&m22);
        Self {
            jacobian: jacobian_of(&legs),
            legs,
            twist,
            mass,
            bias,
            maps,
            c,
            c_dot,
        }
    }

    /// ṫ = (p̈, ω̇) of ẍ.
    pub fn twist_rate(&self, x_ddot: &Vector6<f64>) -> Vector6<f64> {
        let c_ddot: Vector3<f64> = x_ddot.fixed_rows::<3>(3).into();
        let omega_dot =
            omega_map(&self.c) * c_ddot + omega_map_rate(&self.c, &self.c_dot) * self.c_dot;
        let mut t = *x_ddot;
        t.fixed_rows_mut::<3>(3).copy_from(&omega_dot);
        t
    }

    /// ẍ of ṫ.
    pub fn pose_acceleration(&self, twist_rate: &Vector6<f64>) -> Vector6<f64> {
        let omega_dot: Vector3<f64> = twist_rate.fixed_rows::<3>(3).into();
        let c_ddot = omega_map_inverse(&self.c)
            * (omega_dot - omega_map_rate(&self.c, &self.c_dot) * self.c_dot);
        let mut x_ddot = *twist_rate;
        x_ddot.fixed_rows_mut::<3>(3).copy_from(&c_ddot);
        x_ddot
    }

    /// Forward dynamics: ẍ under the wrench w (about p, base frame).
    pub fn acceleration(&self, wrench: &Vector6<f64>) -> Vector6<f64> {
        let rhs = wrench - self.bias;
        let twist_rate = match self.mass.cholesky() {
            Some(ch) => ch.solve(&rhs),
            None => Vector6::repeat(f64::NAN),
        };
        self.pose_acceleration(&twist_rate)
    }

    /// Inverse dynamics: the wrench that gives ẍ.
    pub fn required_wrench(&self, x_ddot: &Vector6<f64>) -> Vector6<f64> {
        self.mass * self.twist_rate(x_ddot) + self.bias
    }

    /// Jᵀ f.
    pub fn wrench_of_leg_forces(&self, f: &Vector6<f64>) -> Vector6<f64> {
        self.jacobian.tr_mul(f)
    }

    /// The leg forces with Jᵀ f = w; `None` at a singular J.
    pub fn leg_forces(&self, wrench: &Vector6<f64>) -> Option<Vector6<f64>> {
        self.jacobian.transpose().lu().solve(wrench)
    }

    /// Q_t = ∂q/∂t, so that q̇ = Q_t t.
    pub fn joint_map(&self) -> Matrix18x6 {
        let mut q = Matrix18x6::zeros();
        for (i, (leg, map)) in self.legs.iter().zip(&self.maps).enumerate() {
            for (k, g) in [leg.u, map.g_phi, map.g_psi].iter().enumerate() {
                q.fixed_view_mut::<1, 6>(6 * k + i, 0)
                    .copy_from(&wrench_row(&leg.r, g).transpose());
            }
        }
        q
    }

    /// The rows of Q_t for leg i, as 3-vectors acting on its top joint's velocity: l̇, φ̇, ψ̇ = g · v.
    fn joint_rows(&self, i: usize) -> [Vector3<f64>; 3] {
        [self.legs[i].u, self.maps[i].g_phi, self.maps[i].g_psi]
    }

    /// Q_tᵀ F: the wrench of any generalized force on the 18 coordinates, leg by leg.
    pub fn wrench_of(&self, f: &Vector18) -> Vector6<f64> {
        let mut w = Vector6::zeros();
        for i in 0..6 {
            let [u, g_phi, g_psi] = self.joint_rows(i);
            let v = f[i] * u + f[6 + i] * g_phi + f[12 + i] * g_psi;
            w.fixed_rows_mut::<3>(0).add_assign(&v);
            w.fixed_rows_mut::<3>(3)
                .add_assign(&self.legs[i].r.cross(&v));
        }
        w
    }

    /// The minimum-norm 18-vector F with Q_tᵀ F = w: the paper's eq 17 choice, since every F + J_ηᵀ λ
    /// gives the same motion and null(Q_tᵀ) = range(J_ηᵀ). F = Q_t (Q_tᵀ Q_t)⁻¹ w, with Q_tᵀ Q_t
    /// assembled leg by leg like M_t.
    pub fn min_norm_forces(&self, wrench: &Vector6<f64>) -> Vector18 {
        let mut gram = Matrix6::zeros();
        let (mut g12, mut g22) = (Matrix3::zeros(), Matrix3::zeros());
        for i in 0..6 {
            let [u, g_phi, g_psi] = self.joint_rows(i);
            let a = u * u.transpose() + g_phi * g_phi.transpose() + g_psi * g_psi.transpose();
            let s = -skew(&self.legs[i].r);
            let a_s = a * s;
            gram.fixed_view_mut::<3, 3>(0, 0).add_assign(&a);
            g12 += a_s;
            g22 += s.tr_mul(&a_s);
        }
        gram.fixed_view_mut::<3, 3>(0, 3).copy_from(&g12);
        gram.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&g12.transpose());
        gram.fixed_view_mut::<3, 3>(3, 3).copy_from(&g22);
        let Some(z) = gram.cholesky().map(|ch| ch.solve(wrench)) else {
            return Vector18::repeat(f64::NAN);
        };
        let (z_p, z_omega): (Vector3<f64>, Vector3<f64>) =
            (z.fixed_rows::<3>(0).into(), z.fixed_rows::<3>(3).into());
        let mut f = Vector18::zeros();
        for i in 0..6 {
            let v = z_p + z_omega.cross(&self.legs[i].r);
            let [u, g_phi, g_psi] = self.joint_rows(i);
            (f[i], f[6 + i], f[12 + i]) = (u.dot(&v), g_phi.dot(&v), g_psi.dot(&v));
        }
        f
    }

    /// T = ½ tᵀ M_t t.
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.twist.dot(&(self.mass * self.twist))
    }

    /// V = Σ m g z over the platform and the twelve leg parts (base plane datum).
    pub fn potential_energy(&self, m: &Mechanism, x: &Vector6<f64>) -> f64 {
        let md = &m.mass;
        let legs: f64 = self
            .legs
            .iter()
            .zip(&m.b)
            .map(|(leg, b)| {
                md.lower.body.mass * (b.z + md.lower.com * leg.u.z)
                    + md.upper.body.mass * (b.z + (leg.l - md.upper.com) * leg.u.z)
            })
            .sum();
        md.gravity * (md.platform.mass * x[2] + legs)
    }

    /// l̇.
    pub fn leg_rates(&self) -> Vector6<f64> {
        Vector6::from_fn(|i, _| self.legs[i].l_dot)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::kinematics::{joint_coordinates, legs, paper_start, PlatformMotion};
    use crate::params::MassData;

    /// A deterministic generator for test states (xorshift64*).
    pub struct Rng(pub u64);
    impl Rng {
        pub fn uniform(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 * 2.0
                - 1.0
        }
        pub fn vector6(&mut self, scale: f64) -> Vector6<f64> {
            Vector6::from_fn(|_, _| scale * self.uniform())
        }
        /// A pose near the paper's start, its rate and acceleration.
        pub fn state(&mut self) -> (Vector6<f64>, Vector6<f64>, Vector6<f64>) {
            (
                paper_start() + self.vector6(0.15),
                self.vector6(0.5),
                self.vector6(2.0),
            )
        }
    }

    /// T summed body by body from the leg motions: independent of M_t.
    fn kinetic_energy_of_bodies(m: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> f64 {
        let md = &m.mass;
        let pm = PlatformMotion::new(x, x_dot, &Vector6::zeros());
        let ip = pm.rot * Matrix3::from_diagonal(&md.platform.inertia) * pm.rot.transpose();
        let mut t =
            0.5 * md.platform.mass * pm.p_dot.norm_squared() + 0.5 * pm.omega.dot(&(ip * pm.omega));
        for leg in legs(m, x, x_dot, &Vector6::zeros()) {
            let v_lower = md.lower.com * leg.u_dot;
            let v_upper = leg.l_dot * leg.u + (leg.l - md.upper.com) * leg.u_dot;
            // R_l = R_y(φ) R_x(ψ); body angular velocity Ω = R_lᵀ Ṙ_l = (ψ̇, φ̇ cos ψ, −φ̇ sin ψ) (eq 8).
            let body = Vector3::new(
                leg.psi_dot,
                leg.phi_dot * leg.angles().1.cos(),
                -leg.phi_dot * leg.angles().1.sin(),
            );
            let i = md.lower.body.inertia + md.upper.body.inertia;
            t += 0.5 * md.lower.body.mass * v_lower.norm_squared()
                + 0.5 * md.upper.body.mass * v_upper.norm_squared()
                + 0.5 * body.component_mul(&body).dot(&i);
        }
        t
    }

    fn potential(m: &Mechanism, x: &Vector6<f64>) -> f64 {
        Dynamics::new(m, x, &Vector6::zeros()).potential_energy(m, x)
    }

    #[test]
    fn kinetic_energy_matches_the_sum_over_bodies() {
        let m = Mechanism::default();
        let mut rng = Rng(7);
        for _ in 0..20 {
            let (x, xd, _) = rng.state();
            let a = Dynamics::new(&m, &x, &xd).kinetic_energy();
            let b = kinetic_energy_of_bodies(&m, &x, &xd);
            assert!((a - b).abs() <= 1e-13 * b, "{a} {b}");
        }
    }

    /// Lagrange's equations d/dt ∂L/∂ẋ − ∂L/∂x = Eᵀ w, E = blockdiag(I, H), by finite differences of
    /// the body-by-body Lagrangian, against Kane's equations in twist coordinates.
    #[test]
    fn equations_of_motion_match_lagrange_by_finite_differences() {
        let m = Mechanism::default();
        let lagrangian = |x: &Vector6<f64>, xd: &Vector6<f64>| {
            kinetic_energy_of_bodies(&m, x, xd) - potential(&m, x)
        };
        let grad = |f: &dyn Fn(&Vector6<f64>) -> f64, at: &Vector6<f64>, h: f64| {
            Vector6::from_fn(|k, _| {
                let e = Vector6::ith(k, h);
                (f(&(at + e)) - f(&(at - e))) / (2.0 * h)
            })
        };
        let mut rng = Rng(11);
        for _ in 0..5 {
            let (x, xd, _) = rng.state();
            let w = rng.vector6(300.0);
            let dynamics = Dynamics::new(&m, &x, &xd);
            let xdd = dynamics.acceleration(&w);
            let momentum = |x: &Vector6<f64>, xd: &Vector6<f64>| {
                grad(&|v: &Vector6<f64>| lagrangian(x, v), xd, 1e-4)
            };
            let h = 1e-4;
            let ahead = momentum(&(x + h * xd + 0.5 * h * h * xdd), &(xd + h * xdd));
            let behind = momentum(&(x - h * xd + 0.5 * h * h * xdd), &(xd - h * xdd));
            let lhs = (ahead - behind) / (2.0 * h)
                - grad(&|y: &Vector6<f64>| lagrangian(y, &xd), &x, 1e-5);
            let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
            let mut e = Matrix6::identity();
            e.fixed_view_mut::<3, 3>(3, 3).copy_from(&omega_map(&c));
            let rhs = e.transpose() * w;
            assert!((lhs - rhs).norm() < 1e-6 * rhs.norm(), "{lhs} {rhs}");
        }
    }

    #[test]
    fn inverse_dynamics_inverts_forward_dynamics() {
        let m = Mechanism::default();
        let mut rng = Rng(3);
        for _ in 0..20 {
            let (x, xd, xdd) = rng.state();
            let d = Dynamics::new(&m, &x, &xd);
            let back = d.acceleration(&d.required_wrench(&xdd));
            assert!((back - xdd).norm() < 1e-12 * xdd.norm());
            let f = d.leg_forces(&d.required_wrench(&xdd)).unwrap();
            assert!(
                (d.acceleration(&d.wrench_of_leg_forces(&f)) - xdd).norm() < 1e-11 * xdd.norm()
            );
        }
    }

    #[test]
    fn joint_map_gives_the_joint_rates() {
        let m = Mechanism::default();
        let mut rng = Rng(5);
        let (x, xd, _) = rng.state();
        let d = Dynamics::new(&m, &x, &xd);
        let (_, q_dot, _) = joint_coordinates(&legs(&m, &x, &xd, &Vector6::zeros()));
        assert!((d.joint_map() * d.twist - q_dot).norm() < 1e-14 * q_dot.norm());
    }

    #[test]
    fn min_norm_forces_are_the_pseudo_inverse_solution() {
        let m = Mechanism::default();
        let mut rng = Rng(9);
        let (x, xd, _) = rng.state();
        let d = Dynamics::new(&m, &x, &xd);
        let w = rng.vector6(100.0);
        let f = d.min_norm_forces(&w);
        let pinv = d.joint_map().transpose().pseudo_inverse(1e-14).unwrap();
        assert!((f - pinv * w).norm() < 1e-10 * f.norm());
        assert!((d.wrench_of(&f) - w).norm() < 1e-10 * w.norm());
        let mut legs_only = Vector18::zeros();
        legs_only.fixed_rows_mut::<6>(0).copy_from(&w);
        assert!((d.wrench_of(&legs_only) - d.wrench_of_leg_forces(&w)).norm() < 1e-12 * w.norm());
    }

    /// Statics by virtual work: at rest Jᵀ f = ∇V over a twist displacement (δp, δθ).
    #[test]
    fn static_leg_forces_balance_the_weights() {
        for mass in [MassData::default(), MassData::default().massless_legs()] {
            let m = Mechanism::new(Default::default(), mass);
            let x = paper_start();
            let d = Dynamics::new(&m, &x, &Vector6::zeros());
            let f = d.leg_forces(&d.required_wrench(&Vector6::zeros())).unwrap();
            let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
            let h = 1e-6;
            let dv = Vector6::from_fn(|k, _| {
                let mut dx = Vector6::ith(k, h);
                if k >= 3 {
                    let dc = omega_map_inverse(&c) * dx.fixed_rows::<3>(3);
                    dx.fixed_rows_mut::<3>(3).copy_from(&dc);
                }
                (potential(&m, &(x + dx)) - potential(&m, &(x - dx))) / (2.0 * h)
            });
            let jt_f = d.wrench_of_leg_forces(&f);
            assert!((jt_f - dv).norm() < 1e-7 * dv.norm(), "{jt_f} {dv}");
            if mass.lower.body.mass == 0.0 {
                let w = Vector6::new(
                    0.0,
                    0.0,
                    m.mass.platform.mass * m.mass.gravity,
                    0.0,
                    0.0,
                    0.0,
                );
                assert!((jt_f - w).norm() < 1e-12 * w.norm());
            }
        }
    }
}
