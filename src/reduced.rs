//! The reduced formulation: the mechanism in the six platform coordinates x = (p, c), legs' inertia included.
//!
//! Kane's equations in twist coordinates t = (ṗ, ω). Every leg body moves linearly with its top joint's
//! velocity v_i = ṗ + ω × r_i, so each leg folds into a 3×3 effective mass at its top joint, and
//!
//!   M_t ṫ + h_t = w,    w = Jᵀ f  (leg forces)  or  w = Q_tᵀ F  (any 18-vector of generalized forces),
//!
//! where q̇ = Q_t t. This is the fast path; the paper's 18-coordinate form is `paper`.
//!
//! The per-leg terms are kept leg by leg in arrays (`legs`) and computed in loops over the legs with
//! the sums after them, so that the loops vectorize (two legs to an SSE2 instruction in f64).

use crate::kinematics::LegMotion;
pub use crate::linalg::Matrix18x6;
use crate::linalg::{solve_rows, spd_solve};
use crate::params::Mechanism;
use crate::rotation::rotation;
use crate::scalar::{lift, Real};
use legs::{frame_mass, leg_of, legs_mass, set_leg, sum_legs, symmetric, total, tri, Legs3, Six};
use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};
use std::array::from_fn;

mod legs;

/// The row [vᵀ, (r × v)ᵀ] = vᵀ T.
fn wrench_row<T: Real>(r: &Vector3<T>, v: &Vector3<T>) -> Vector6<T> {
    let w = r.cross(v);
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// (a, b) as one 6-vector.
fn stack<T: Real>(a: &Vector3<T>, b: &Vector3<T>) -> Vector6<T> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// (g_φ, g_ψ, cos ψ) of the leg along u (1/l = `inv_l`): φ̇ = g_φ · v and ψ̇ = g_ψ · v for its top
/// joint's velocity v, g_φ = e_ψ / (l cos ψ), e_ψ = R_y(φ) e_x, g_ψ = −R_l e_y / l, from
/// u = (sin φ cos ψ, −sin ψ, cos φ cos ψ) with cos ψ > 0.
#[inline(always)]
fn joint_gradients<T: Real>(u: &Vector3<T>, inv_l: T) -> (Vector3<T>, Vector3<T>, T) {
    let cos_psi = (u.x * u.x + u.z * u.z).sqrt();
    let inv_cos = T::one() / cos_psi;
    let (sin_phi, cos_phi, sin_psi) = (u.x * inv_cos, u.z * inv_cos, -u.y);
    let e_psi = Vector3::new(cos_phi, T::zero(), -sin_phi);
    let e_2 = Vector3::new(sin_phi * sin_psi, cos_psi, cos_phi * sin_psi);
    (e_psi * (inv_cos * inv_l), e_2 * -inv_l, cos_psi)
}

/// The reduced equations of motion at one state (x, ẋ), in the scalar `T` (`f64`, or a dual number
/// for exact derivatives: `crate::scalar`). The legs' own terms are kept leg by leg; `legs` gives
/// their full motion.
#[derive(Clone, Debug)]
pub struct Dynamics<T = f64> {
    /// t = (ṗ, ω).
    pub twist: Vector6<T>,
    /// The leg Jacobian, l̇ = J t: row i is [u_iᵀ, (r_i × u_i)ᵀ], leg i's l̇ row of Q_t.
    pub jacobian: Matrix6<T>,
    /// M_t.
    pub mass: Matrix6<T>,
    /// h_t: velocity-dependent inertial forces plus gravity.
    pub bias: Vector6<T>,
    /// r_i = R a_i: the top joints relative to p.
    r: Legs3<T>,
    l: Six<T>,
    l_dot: Six<T>,
    p: Vector3<T>,
    c: Vector3<T>,
    /// Ḣ ċ, so that ω̇ = H c̈ + Ḣ ċ.
    omega_rate_bias: Vector3<T>,
}

/// ω = H v = 2 (v + c × v) / (1 + cᵀc).
fn h_times<T: Real>(c: &Vector3<T>, v: &Vector3<T>) -> Vector3<T> {
    (v + c.cross(v)) * (T::from(2.0) / (c.norm_squared() + 1.0))
}

/// H⁻¹ v = ½ (v − c × v + c (c · v)).
fn h_inverse_times<T: Real>(c: &Vector3<T>, v: &Vector3<T>) -> Vector3<T> {
    (v - c.cross(v) + c * c.dot(v)) * T::from(0.5)
}

impl<T: Real> Dynamics<T> {
    pub fn new(m: &Mechanism, x: &Vector6<T>, x_dot: &Vector6<T>) -> Self {
        let loads = crate::payload::loaded(m).then(|| crate::payload::fold(m, x, x_dot));
        let p: Vector3<T> = x.fixed_rows::<3>(0).into();
        let c: Vector3<T> = x.fixed_rows::<3>(3).into();
        let p_dot: Vector3<T> = x_dot.fixed_rows::<3>(0).into();
        let c_dot: Vector3<T> = x_dot.fixed_rows::<3>(3).into();
        let rot = rotation(&c);
        let omega = h_times(&c, &c_dot);
        // Ḣ ċ = −4 (c·ċ)/s² (I + [c]×) ċ + (2/s) ċ × ċ = −2 (c·ċ)/s ω, s = 1 + cᵀc.
        let omega_rate_bias = omega * (c.dot(&c_dot) * -2.0 / (c.norm_squared() + 1.0));
        let twist = stack(&p_dot, &omega);

        let md = &m.mass;
        let (lower, upper) = (&md.lower, &md.upper);
        let (m_lower, m_upper) = (T::from(lower.body.mass), T::from(upper.body.mass));
        let (com_lower, com_upper) = (T::from(lower.com), T::from(upper.com));
        let gravity = Vector3::new(T::zero(), T::zero(), T::from(md.gravity));
        let i: Vector3<T> = lift(&(lower.body.inertia + upper.body.inertia));
        let g_z = T::from(md.gravity);
        let (d_i, ml_sa) = (i.z - i.y, m_lower * com_lower);
        let (d_i2, ml_sa2, mu_su) = (d_i * 2.0, ml_sa * com_lower, m_upper * com_upper);

        // M_t = platform + Σ Tᵀ A_i T with T = [I, S], S = −[r]×, and the leg's effective mass at its
        // top joint A = m_u uuᵀ + k (I − uuᵀ) + i_yy g_φ g_φᵀ + i_x g_ψ g_ψᵀ (V_lower = s_a P / l,
        // V_upper = uuᵀ + s_b P / l, P = I − uuᵀ, k = (m_l s_a² + m_u s_b²)/l², i_yy = i_y cos²ψ + i_z sin²ψ).
        // With u, e_ψ, e_2 orthonormal, g_ψ g_ψᵀ = (I − uuᵀ)/l² − cos²ψ g_φ g_φᵀ, so
        // A = k' I + (m_u − k') uuᵀ + (i_yy − i_x cos²ψ) g_φ g_φᵀ, k' = k + i_x/l², and
        // Tᵀ A T leg by leg (`legs::frame_mass`, g_φ ∥ w), in the same loop as the rest.
        let zero = T::zero();
        let [mut force, mut moment] = [[[zero; 6]; 3]; 2];
        let mut each = [[zero; 6]; 21];
        // Filled in place, so that it is built where it is returned and not copied there.
        let mut d = Self {
            twist,
            jacobian: Matrix6::zeros(),
            mass: Matrix6::zeros(),
            bias: Vector6::zeros(),
            r: [[zero; 6]; 3],
            l: [zero; 6],
            l_dot: [zero; 6],
            p,
            c,
            omega_rate_bias,
        };
        let points = m.points();
        let (a, b) = (&points.a_axes, &points.b_axes);
        for n in 0..6 {
            let r = rot * Vector3::new(T::from(a[0][n]), T::from(a[1][n]), T::from(a[2][n]));
            let w_r = omega.cross(&r);
            let b_n = Vector3::new(T::from(b[0][n]), T::from(b[1][n]), T::from(b[2][n]));
            let acc = omega.cross(&w_r);
            let leg = LegMotion::new(&b_n, &(p + r), r, p_dot + w_r, acc);
            let (u, l, l_dot, u_dot) = (leg.u, leg.l, leg.l_dot, leg.u_dot);
            let inv_l = T::one() / l;
            // The leg's angles through w = e_y × u = (u_z, 0, −u_x) = l cos²ψ g_φ, without cos ψ itself:
            // cos²ψ φ̇ = w·u̇, cos ψ ψ̇ = −u̇_y, and its rotation's generalized forces by Lagrange,
            // Q_φ = i_yy φ̈ + 2 (i_z − i_y) sin ψ cos ψ ψ̇ φ̇, Q_ψ = i_x ψ̈ − (i_z − i_y) sin ψ cos ψ φ̇².
            // l̈ = u·acc + l |u̇|², ü_y = (acc_y − u_y l̈ − 2 l̇ u̇_y) / l, w·ü = (w·acc − 2 l̇ w·u̇) / l.
            let l_dot2 = l_dot * 2.0;
            let (u_acc, q) = (u.dot(&acc), u_dot.norm_squared());
            let l_ddot = u_acc + l * q;
            let u_ddot_y = (acc.y - u.y * l_ddot - u_dot.y * l_dot2) * inv_l;
            let w_u_dot = u.z * u_dot.x - u.x * u_dot.z;
            let w_u_ddot = (u.z * acc.x - u.x * acc.z - w_u_dot * l_dot2) * inv_l;
            // J, r, l, l̇ stored here, after acc's uses but the force's: fewer values live across
            // the loop's body, which spills.
            let ru = r.cross(&u);
            let jacobian = &mut d.jacobian.data.0;
            for j in 0..3 {
                (jacobian[j][n], jacobian[3 + j][n]) = (u[j], ru[j]);
            }
            set_leg(&mut d.r, n, &r);
            (d.l[n], d.l_dot[n]) = (l, l_dot);
            // rho2 = cos²ψ, sin ψ = −u_y, sps = sin ψ cos ψ ψ̇ φ̇; d/dt cos²ψ = −2 sin ψ cos ψ ψ̇.
            let (rho2, sin2_psi) = (u.x * u.x + u.z * u.z, u.y * u.y);
            let inv_rho2 = T::one() / rho2;
            let phi_dot = w_u_dot * inv_rho2;
            let sps = u.y * u_dot.y * phi_dot;
            let phi_ddot = (w_u_ddot + sps * 2.0) * inv_rho2;
            // ψ̈ / cos ψ and Q_ψ / cos ψ; then g_φ Q_φ + g_ψ Q_ψ with g_φ = w / (l cos²ψ),
            // g_ψ = −(e_y − u_y u) / (l cos ψ).
            let psi_ddot_c = -(u.y * u_dot.y * u_dot.y * inv_rho2 + u_ddot_y) * inv_rho2;
            let q_phi = (i.y * rho2 + i.z * sin2_psi) * phi_ddot + sps * d_i2;
            let q_psi_c = i.x * psi_ddot_c + d_i * u.y * phi_dot * phi_dot;
            let g2 = inv_rho2 * inv_l;
            let (a_r, b_r) = (q_phi * g2, q_psi_c * inv_l);

            // The legs' parts reduced to the top joint: V_lower = s_a P / l, V_upper = uuᵀ + s_b P / l,
            // P = I − uuᵀ, with P ü = (P acc − 2 l̇ u̇) / l and u·ü = −|u̇|²:
            // f = κ acc + α u̇ + β g + γ u, κ = K / l², β = (m_l s_a + m_u s_b) / l, K = m_l s_a² + m_u s_b²,
            // α = 2 l̇ (m_u s_b − K / l) / l, γ = (m_u − κ) u·acc + m_u s_u |u̇|² + (m_u − β) g u_z,
            // s_b = l − s_u; the rotation's a_r w − b_r (e_y − u_y u) added in.
            let s_b = l - com_upper;
            let mu_sb = m_upper * s_b;
            let kk = mu_sb * s_b + ml_sa2;
            let inv_l2 = inv_l * inv_l;
            let kappa = kk * inv_l2;
            let beta = (mu_sb + ml_sa) * inv_l;
            let alpha = (mu_sb - kk * inv_l) * (l_dot2 * inv_l);
            let gamma =
                (m_upper - kappa) * u_acc + mu_su * q + (m_upper - beta) * (g_z * u.z) + b_r * u.y;
            let f = Vector3::new(
                kappa * acc.x + alpha * u_dot.x + gamma * u.x + a_r * u.z,
                kappa * acc.y + alpha * u_dot.y + gamma * u.y - b_r,
                kappa * acc.z + alpha * u_dot.z + gamma * u.z - a_r * u.x + beta * g_z,
            );
            set_leg(&mut force, n, &f);
            set_leg(&mut moment, n, &r.cross(&f));

            let k = (kk + i.x) * inv_l2;
            // b g_φ g_φᵀ = b' w wᵀ, b = i_yy − i_x cos²ψ, b' = b / (l cos²ψ)².
            let b_w = ((i.y - i.x) * rho2 + i.z * sin2_psi) * (g2 * g2);
            let t = frame_mass(k, m_upper - k, &u, b_w, &r);
            for (e, v) in each.iter_mut().zip(t) {
                e[n] = v;
            }
        }
        // R diag(I_p) Rᵀ, its lower triangle mirrored.
        let ri = Matrix3::from_fn(|i, k| rot[(i, k)] * T::from(md.platform.inertia[k]));
        let mut platform_inertia =
            Matrix3::from_fn(|i, j| ri.row(i.max(j)).dot(&rot.row(i.min(j))));
        let mut bias_f = gravity * T::from(md.platform.mass);
        let mut bias_m = Vector3::zeros();
        // M_t's lower triangle: the legs', the platform's mass and inertia, a payload's.
        let mut mass = sum_legs(&each);
        // A payload is a point mass at r and I_c in the platform's inertia; the wrench is taken
        // off the bias (docs/model.md, "Payload and wrench").
        if let Some(l) = &loads {
            for (e, v) in mass
                .iter_mut()
                .zip(frame_mass(l.mass, zero, &l.r, zero, &l.r))
            {
                *e += v;
            }
            platform_inertia += l.inertia;
            bias_f += l.force;
            bias_m += l.moment;
        }
        for i in 0..3 {
            mass[tri(i, i)] += T::from(md.platform.mass);
            for j in 0..=i {
                mass[tri(3 + i, 3 + j)] += platform_inertia[(i, j)];
            }
        }
        bias_f += Vector3::from_fn(|j, _| total(&force[j]));
        bias_m +=
            Vector3::from_fn(|j, _| total(&moment[j])) + omega.cross(&(platform_inertia * omega));
        (d.mass, d.bias) = (symmetric(&mass), stack(&bias_f, &bias_m));
        d
    }

    /// The six legs' full motion at ṫ = 0 (their accelerations are the velocity-dependent parts),
    /// as `new` computed it; `m` is the mechanism of `new`.
    pub fn legs(&self, m: &Mechanism) -> [LegMotion<T>; 6] {
        let p_dot: Vector3<T> = self.twist.fixed_rows::<3>(0).into();
        let omega: Vector3<T> = self.twist.fixed_rows::<3>(3).into();
        let b = &m.points().b_axes;
        from_fn(|n| {
            let r = leg_of(&self.r, n);
            let w_r = omega.cross(&r);
            let b_n = Vector3::new(T::from(b[0][n]), T::from(b[1][n]), T::from(b[2][n]));
            LegMotion::new(&b_n, &(self.p + r), r, p_dot + w_r, omega.cross(&w_r))
        })
    }

    /// ṫ = (p̈, ω̇) of ẍ.
    pub fn twist_rate(&self, x_ddot: &Vector6<T>) -> Vector6<T> {
        let c_ddot: Vector3<T> = x_ddot.fixed_rows::<3>(3).into();
        let omega_dot = h_times(&self.c, &c_ddot) + self.omega_rate_bias;
        let mut t = *x_ddot;
        t.fixed_rows_mut::<3>(3).copy_from(&omega_dot);
        t
    }

    /// ẍ of ṫ.
    pub fn pose_acceleration(&self, twist_rate: &Vector6<T>) -> Vector6<T> {
        let omega_dot: Vector3<T> = twist_rate.fixed_rows::<3>(3).into();
        let c_ddot = h_inverse_times(&self.c, &(omega_dot - self.omega_rate_bias));
        let mut x_ddot = *twist_rate;
        x_ddot.fixed_rows_mut::<3>(3).copy_from(&c_ddot);
        x_ddot
    }

    /// Forward dynamics: ẍ under the wrench w (about p, base frame).
    pub fn acceleration(&self, wrench: &Vector6<T>) -> Vector6<T> {
        let twist_rate = spd_solve(&self.mass, &(wrench - self.bias))
            .unwrap_or_else(|| Vector6::repeat(T::from(f64::NAN)));
        self.pose_acceleration(&twist_rate)
    }

    /// ∂ẍ/∂w · δw: forward dynamics is affine in the wrench, and this is its linear part, exactly.
    pub fn acceleration_change(&self, wrench_change: &Vector6<T>) -> Vector6<T> {
        let dt = spd_solve(&self.mass, wrench_change)
            .unwrap_or_else(|| Vector6::repeat(T::from(f64::NAN)));
        let d_omega: Vector3<T> = dt.fixed_rows::<3>(3).into();
        let mut dx = dt;
        dx.fixed_rows_mut::<3>(3)
            .copy_from(&h_inverse_times(&self.c, &d_omega));
        dx
    }

    /// Inverse dynamics: the wrench that gives ẍ.
    pub fn required_wrench(&self, x_ddot: &Vector6<T>) -> Vector6<T> {
        let mut w = self.bias;
        w.gemv(T::one(), &self.mass, &self.twist_rate(x_ddot), T::one());
        w
    }

    /// Jᵀ f.
    pub fn wrench_of_leg_forces(&self, f: &Vector6<T>) -> Vector6<T> {
        self.jacobian.tr_mul(f)
    }

    /// The leg forces with Jᵀ f = w; `None` at a singular J.
    pub fn leg_forces(&self, wrench: &Vector6<T>) -> Option<Vector6<T>> {
        // J's columns, as stored, are the rows of Jᵀ.
        solve_rows(&self.jacobian.data.0, wrench)
    }

    /// u_i.
    fn u(&self, i: usize) -> Vector3<T> {
        self.jacobian.fixed_view::<1, 3>(i, 0).transpose()
    }

    /// The rows of Q_t for leg i, as 3-vectors acting on its top joint's velocity: l̇, φ̇, ψ̇ = g · v.
    fn joint_rows(&self, i: usize) -> [Vector3<T>; 3] {
        let u = self.u(i);
        let (g_phi, g_psi, _) = joint_gradients(&u, T::one() / self.l[i]);
        [u, g_phi, g_psi]
    }

    /// Q_tᵀ F: the wrench of any generalized force on the 18 coordinates, leg by leg.
    pub fn wrench_of(&self, f: &SVector<T, 18>) -> Vector6<T> {
        let (mut w_f, mut w_m) = (Vector3::zeros(), Vector3::zeros());
        for i in 0..6 {
            let [u, g_phi, g_psi] = self.joint_rows(i);
            let v = u * f[i] + g_phi * f[6 + i] + g_psi * f[12 + i];
            w_f += v;
            w_m += leg_of(&self.r, i).cross(&v);
        }
        stack(&w_f, &w_m)
    }

    /// The minimum-norm 18-vector F with Q_tᵀ F = w: the paper's eq 17 choice, since every F + J_ηᵀ λ
    /// gives the same motion and null(Q_tᵀ) = range(J_ηᵀ). F = Q_t (Q_tᵀ Q_t)⁻¹ w, with Q_tᵀ Q_t
    /// assembled leg by leg like M_t: leg i gives Tᵀ (uuᵀ + g_φ g_φᵀ + g_ψ g_ψᵀ) T, and with
    /// g_ψ g_ψᵀ = (I − uuᵀ)/l² − cos²ψ g_φ g_φᵀ that is
    /// TᵀT / l² + (1 − 1/l²) ŵ_u ŵ_uᵀ + sin²ψ ŵ_φ ŵ_φᵀ.
    pub fn min_norm_forces(&self, wrench: &Vector6<T>) -> SVector<T, 18> {
        let k: Six<T> = from_fn(|n| {
            let inv_l = T::one() / self.l[n];
            inv_l * inv_l
        });
        let coef_u = k.map(|k| T::one() - k);
        let j = &self.jacobian.data.0;
        // sin²ψ g_φ g_φᵀ = b w wᵀ, b = sin²ψ / (l cos²ψ)² (`legs::frame_mass`).
        let coef_w = from_fn(|n| {
            let (u_x, u_y, u_z) = (j[0][n], j[1][n], j[2][n]);
            let inv_rho2 = T::one() / (u_x * u_x + u_z * u_z);
            u_y * u_y * k[n] * inv_rho2 * inv_rho2
        });
        let gram = legs_mass(&k, &coef_u, &[j[0], j[1], j[2]], &coef_w, &self.r);
        let Some(z) = spd_solve(&gram, wrench) else {
            return SVector::repeat(T::from(f64::NAN));
        };
        let (z_p, z_omega): (Vector3<T>, Vector3<T>) =
            (z.fixed_rows::<3>(0).into(), z.fixed_rows::<3>(3).into());
        let mut f = SVector::zeros();
        for i in 0..6 {
            let v = z_p + z_omega.cross(&leg_of(&self.r, i));
            let [u, g_phi, g_psi] = self.joint_rows(i);
            (f[i], f[6 + i], f[12 + i]) = (u.dot(&v), g_phi.dot(&v), g_psi.dot(&v));
        }
        f
    }

    /// c, the pose's Rodrigues parameters.
    pub fn rodrigues(&self) -> Vector3<T> {
        self.c
    }

    /// l̇.
    pub fn leg_rates(&self) -> Vector6<T> {
        Vector6::from(self.l_dot)
    }

    /// l and the top joints r_i = R a_i (`r[k][i]`: component k of leg i's), as `new` computed them.
    pub fn lengths_and_top_joints(&self) -> (&[T; 6], &[[T; 6]; 3]) {
        (&self.l, &self.r)
    }
}

impl Dynamics {
    /// Q_t = ∂q/∂t, so that q̇ = Q_t t.
    pub fn joint_map(&self) -> Matrix18x6 {
        let mut q = Matrix18x6::zeros();
        for i in 0..6 {
            for (k, g) in self.joint_rows(i).iter().enumerate() {
                q.fixed_view_mut::<1, 6>(6 * k + i, 0)
                    .copy_from(&wrench_row(&leg_of(&self.r, i), g).transpose());
            }
        }
        q
    }

    /// T = ½ tᵀ M_t t.
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.twist.dot(&(self.mass * self.twist))
    }

    /// V = Σ m g z over the platform and the twelve leg parts (base plane datum).
    pub fn potential_energy(&self, m: &Mechanism, x: &Vector6<f64>) -> f64 {
        let md = &m.mass;
        let legs: f64 = (0..6)
            .zip(&m.b())
            .map(|(i, b)| {
                let (l, u_z) = (self.l[i], self.jacobian[(i, 2)]);
                md.lower.body.mass * (b.z + md.lower.com * u_z)
                    + md.upper.body.mass * (b.z + (l - md.upper.com) * u_z)
            })
            .sum();
        let payload = if md.payload.is_some() {
            let p: Vector3<f64> = x.fixed_rows::<3>(0).into();
            md.payload
                .potential(&p, &rotation(&x.fixed_rows::<3>(3).into()), md.gravity)
        } else {
            0.0
        };
        md.gravity * (md.platform.mass * x[2] + legs) + payload
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::kinematics::{joint_coordinates, legs, paper_start, PlatformMotion, Vector18};
    use crate::params::MassData;
    use crate::rotation::{omega_map, omega_map_inverse};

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
