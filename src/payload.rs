//! A rigid payload fixed to the platform and an external wrench on it (docs/model.md, "Payload and
//! wrench"): their mass properties, checks, and the terms they add to either formulation.
//!
//! The payload's centre of mass is at r = R c from p; with t = (ṗ, ω) its velocity is ṗ + ω × r, so in
//! twist coordinates it adds to M_t the spatial inertia about p,
//!   \[m I, −m \[r\]×; m \[r\]×, I_c + m (|r|² I − r rᵀ)\],   I_c = R I_b Rᵀ,
//! and to h_t the force m (ω × (ω × r) + g e_z) at r and the gyroscopic moment ω × I_c ω. The wrench
//! (F at p, M about p, base frame) is a generalized force that the legs need not supply: it is taken
//! off h_t (reduced) or off G through J_pqᵀ F + J_ωqᵀ M (the paper's 18 coordinates).

use crate::numbers::Num;
use crate::params::{check, limits, positive, Mechanism, Param, ParamError};
use crate::rotation::rotation;
use crate::scalar::{lift, Real};
use nalgebra::{Matrix3, Vector3, Vector6};

/// A rigid body fixed to the platform. Zero mass is no payload.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Payload {
    /// kg.
    pub mass: f64,
    /// Centre of mass in the platform frame (m), from p.
    pub com: Vector3<f64>,
    /// The inertia tensor's elements about the centre of mass in the platform frame (kg·m²):
    /// Ixx, Iyy, Izz, Ixy, Ixz, Iyz (the off-diagonal elements as they stand in the tensor).
    pub inertia: [f64; 6],
}

impl Payload {
    /// Whether there is a payload to carry.
    #[inline]
    pub fn is_some(&self) -> bool {
        self.mass != 0.0
    }

    /// The tensor in the platform frame.
    pub fn tensor(&self) -> Matrix3<f64> {
        let [xx, yy, zz, xy, xz, yz] = self.inertia;
        Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
    }

    /// The centre of mass (base frame, from p) and the tensor (base frame) at orientation `rot`.
    pub fn at<T: Real>(&self, rot: &Matrix3<T>) -> (Vector3<T>, Matrix3<T>) {
        (
            rot * lift(&self.com),
            rot * lift(&self.tensor()) * rot.transpose(),
        )
    }

    /// m g z of the centre of mass, at the platform centre p and orientation `rot`.
    pub fn potential(&self, p: &Vector3<f64>, rot: &Matrix3<f64>, g: f64) -> f64 {
        self.mass * g * (p + rot * self.com).z
    }

    /// ½ m |ṗ + ω × r|² + ½ ωᵀ I_c ω.
    pub fn kinetic(&self, rot: &Matrix3<f64>, p_dot: &Vector3<f64>, omega: &Vector3<f64>) -> f64 {
        let (r, i_c) = self.at(rot);
        let v = p_dot + omega.cross(&r);
        0.5 * self.mass * v.norm_squared() + 0.5 * omega.dot(&(i_c * omega))
    }

    /// Each value in range; with mass, an inertia that a rigid body can have (positive definite,
    /// each principal moment at most the sum of the other two); without, no inertia. The error
    /// names the parameter.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(Param::PayloadMass, self.mass, " kg")?;
        for (k, v) in self.com.iter().enumerate() {
            check(Param::PayloadCom(k), *v, " m")?;
        }
        for (k, v) in self.inertia.iter().enumerate() {
            check(Param::PayloadInertia(k), *v, " kg.m2")?;
        }
        if self.mass == 0.0 {
            return match self.inertia.iter().position(|v| *v != 0.0) {
                Some(k) => Err(ParamError::new(
                    Param::PayloadInertia(k),
                    format!(
                        "must be 0 while payload.mass is 0 (a body without mass has no inertia), got {}",
                        Num(self.inertia[k])
                    ),
                )),
                None => Ok(()),
            };
        }
        let i = &self.inertia;
        for (k, v) in i.iter().take(3).enumerate() {
            positive(Param::PayloadInertia(k), *v, limits::INERTIA, " kg.m2")?;
        }
        // The products of inertia: each 2×2 minor, then the determinant (Sylvester's criterion).
        let off = |a: usize, b: usize| 3 + a + b - 1; // (0,1) → Ixy, (0,2) → Ixz, (1,2) → Iyz
        for (a, b) in [(0, 1), (0, 2), (1, 2)] {
            let bound = (i[a] * i[b]).sqrt();
            if i[off(a, b)].abs() >= bound {
                return Err(ParamError::new(
                    Param::PayloadInertia(off(a, b)),
                    format!(
                        "leaves the payload's inertia tensor not positive definite: |{}| must be below \
                         sqrt of the product of the two moments ({}) kg.m2",
                        Num(i[off(a, b)]),
                        Num(bound)
                    ),
                ));
            }
        }
        let t = self.tensor();
        // The product of inertia that weighs most against its moments, to name.
        let worst = (3..6)
            .max_by(|&a, &b| {
                let rel = |k: usize| {
                    let (p, q) = [(0, 1), (0, 2), (1, 2)][k - 3];
                    i[k].abs() / (i[p] * i[q]).sqrt()
                };
                rel(a).total_cmp(&rel(b))
            })
            .unwrap_or(3);
        let det = t.determinant();
        if det.is_nan() || det <= 0.0 {
            return Err(ParamError::new(
                Param::PayloadInertia(worst),
                format!(
                    "leaves the payload's inertia tensor not positive definite (det = {} kg3.m6), got {}",
                    Num(det),
                    Num(i[worst])
                ),
            ));
        }
        for k in 0..3 {
            let others = i[(k + 1) % 3] + i[(k + 2) % 3];
            if i[k] > others * (1.0 + 1e-12) {
                return Err(ParamError::new(
                    Param::PayloadInertia(k),
                    format!(
                        "must be at most the sum of the other two moments ({}) kg.m2, as for every rigid body, got {}",
                        Num(others),
                        Num(i[k])
                    ),
                ));
            }
        }
        let mut principal: Vec<f64> = t.symmetric_eigenvalues().iter().copied().collect();
        principal.sort_by(f64::total_cmp);
        if principal[2] > (principal[0] + principal[1]) * (1.0 + 1e-12) {
            return Err(ParamError::new(
                Param::PayloadInertia(worst),
                format!(
                    "gives principal moments {}, {}, {} kg.m2: the largest must be at most the sum of the \
                     other two, as for every rigid body",
                    Num(principal[0]),
                    Num(principal[1]),
                    Num(principal[2])
                ),
            ));
        }
        Ok(())
    }
}

/// Whether `m` carries a payload or an external wrench.
#[inline(always)]
pub fn loaded(m: &Mechanism) -> bool {
    m.mass.payload.is_some() || m.wrench.iter().any(|w| *w != 0.0)
}

/// What the payload and the wrench add to the reduced equations at one state: a point mass at r
/// (base frame, from p) with the tensor I_c about it, and the forces at r and moments about p
/// they add to h_t beside I_c's gyroscopic ω × I_c ω.
#[derive(Clone, Copy, Debug)]
pub struct Folded<T = f64> {
    pub mass: T,
    pub r: Vector3<T>,
    pub inertia: Matrix3<T>,
    /// m (ω × (ω × r) + g e_z) − F.
    pub force: Vector3<T>,
    /// r × m (ω × (ω × r) + g e_z) − M.
    pub moment: Vector3<T>,
}

/// The payload and the wrench of `m` at the pose x moving with ẋ, to fold into the
/// platform's sums (in any scalar); out of line, as most runs carry neither.
#[cold]
#[inline(never)]
pub fn fold<T: Real>(m: &Mechanism, x: &Vector6<T>, x_dot: &Vector6<T>) -> Folded<T> {
    let c: Vector3<T> = x.fixed_rows::<3>(3).into();
    let c_dot: Vector3<T> = x_dot.fixed_rows::<3>(3).into();
    // ω = 2 (ċ + c × ċ) / (1 + cᵀc) (docs/model.md, "Rotation").
    let omega = &((c_dot + c.cross(&c_dot)) * (T::from(2.0) / (c.norm_squared() + 1.0)));
    let payload = &m.mass.payload;
    let mass = T::from(payload.mass);
    let (r, inertia) = payload.at(&rotation(&c));
    let g = Vector3::new(T::zero(), T::zero(), T::from(m.mass.gravity));
    let f = (omega.cross(&omega.cross(&r)) + g) * mass;
    let force: Vector3<T> = lift(&m.wrench.fixed_rows::<3>(0).into());
    let moment: Vector3<T> = lift(&m.wrench.fixed_rows::<3>(3).into());
    Folded {
        mass,
        r,
        inertia,
        force: f - force,
        moment: r.cross(&f) - moment,
    }
}

/// The external wrench (F at p, M about p, base frame): each component within `limits::FORCE`.
pub fn validate_wrench(w: &Vector6<f64>) -> Result<(), ParamError> {
    for (k, v) in w.iter().enumerate() {
        let unit = if k < 3 { " N" } else { " N.m" };
        check(Param::Wrench(k), *v, unit)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{joint_coordinates, legs};
    use crate::paper;
    use crate::reduced::Dynamics;

    fn body() -> Payload {
        Payload {
            mass: 12.0,
            com: Vector3::new(0.05, -0.02, 0.3),
            inertia: [0.8, 0.9, 0.5, 0.05, -0.03, 0.02],
        }
    }

    #[test]
    fn a_valid_body_passes_and_each_fault_names_its_parameter() {
        assert_eq!(body().validate(), Ok(()));
        assert_eq!(Payload::default().validate(), Ok(()));
        let fault = |f: &dyn Fn(&mut Payload)| {
            let mut p = body();
            f(&mut p);
            p.validate().unwrap_err().param
        };
        assert_eq!(fault(&|p| p.mass = -1.0), Param::PayloadMass);
        assert_eq!(fault(&|p| p.mass = f64::NAN), Param::PayloadMass);
        assert_eq!(fault(&|p| p.com.y = f64::INFINITY), Param::PayloadCom(1));
        assert_eq!(fault(&|p| p.inertia[2] = 0.0), Param::PayloadInertia(2));
        assert_eq!(fault(&|p| p.inertia[0] = 2.0), Param::PayloadInertia(0));
        assert_eq!(fault(&|p| p.inertia[4] = 0.7), Param::PayloadInertia(4));
        assert_eq!(
            fault(&|p| {
                p.mass = 0.0;
                p.inertia[5] = 0.0;
            }),
            Param::PayloadInertia(0)
        );
        // Each minor positive but the determinant not.
        assert_eq!(
            fault(&|p| p.inertia = [1.0, 1.0, 1.0, 0.75, 0.7, -0.7]),
            Param::PayloadInertia(3)
        );
    }

    fn loaded() -> Mechanism {
        let mut m = Mechanism::default();
        m.mass.payload = body();
        m.wrench = Vector6::new(40.0, -25.0, 60.0, 8.0, -5.0, 3.0);
        m
    }

    /// A payload centred on p with a diagonal tensor is the same as a heavier platform.
    #[test]
    fn a_centred_payload_is_a_heavier_platform() {
        let x = crate::kinematics::paper_start();
        let x_dot = Vector6::new(0.1, -0.2, 0.15, 0.3, -0.1, 0.2);
        let mut m = Mechanism::default();
        m.mass.payload = Payload {
            mass: 7.0,
            com: Vector3::zeros(),
            inertia: [0.4, 0.5, 0.6, 0.0, 0.0, 0.0],
        };
        let mut heavier = Mechanism::default();
        heavier.mass.platform.mass += 7.0;
        heavier.mass.platform.inertia += Vector3::new(0.4, 0.5, 0.6);
        let a = Dynamics::new(&m, &x, &x_dot);
        let b = Dynamics::new(&heavier, &x, &x_dot);
        assert!((a.mass - b.mass).amax() < 1e-12 * b.mass.amax());
        assert!((a.bias - b.bias).amax() < 1e-12 * b.bias.amax());
    }

    /// The reduced formulation and the paper's 18 coordinates give the same motion under the same
    /// leg forces with a payload and a wrench (two derivations of the same terms).
    #[test]
    fn both_formulations_carry_the_payload_and_the_wrench() {
        let m = loaded();
        let x =
            crate::kinematics::paper_start() + Vector6::new(0.02, -0.01, 0.03, 0.05, -0.04, 0.02);
        let x_dot = Vector6::new(0.1, -0.2, 0.15, 0.3, -0.1, 0.2);
        let f = Vector6::new(300.0, 250.0, 320.0, 280.0, 310.0, 260.0);
        let d = Dynamics::new(&m, &x, &x_dot);
        let x_ddot = d.acceleration(&d.wrench_of_leg_forces(&f));
        let (q, q_dot, q_ddot) = joint_coordinates(&legs(&m, &x, &x_dot, &x_ddot));
        let t = paper::terms(&m, &q, &q_dot);
        let q_ddot_paper = paper::forward_dynamics(&t, &paper::leg_forces(&f));
        assert!(
            (q_ddot_paper - q_ddot).amax() < 1e-9 * q_ddot.amax(),
            "{}",
            (q_ddot_paper - q_ddot).amax()
        );
        // And the loads matter: without them the motion differs.
        let bare = Dynamics::new(&Mechanism::default(), &x, &x_dot);
        let x_ddot_bare = bare.acceleration(&bare.wrench_of_leg_forces(&f));
        assert!((x_ddot_bare - x_ddot).amax() > 0.1);
        // Energies: the payload's share is in T and V of both.
        let (t_paper, v_paper) = paper::energy(&m, &q, &q_dot);
        assert!((d.kinetic_energy() - t_paper).abs() < 1e-12 * t_paper);
        assert!((d.potential_energy(&m, &x) - v_paper).abs() < 1e-12 * v_paper);
    }

    /// The payload's share of T = ½ tᵀ M_t t is its own ½ m |ṗ + ω × r|² + ½ ωᵀ I_c ω.
    #[test]
    fn the_payloads_kinetic_energy_is_its_own() {
        let x = crate::kinematics::paper_start() + Vector6::new(0.01, 0.02, -0.01, 0.1, -0.2, 0.3);
        let x_dot = Vector6::new(0.3, -0.1, 0.2, -0.4, 0.5, 0.9);
        let mut m = Mechanism::default();
        let bare = Dynamics::new(&m, &x, &x_dot).kinetic_energy();
        m.mass.payload = body();
        let loaded = Dynamics::new(&m, &x, &x_dot);
        let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
        let p_dot: Vector3<f64> = x_dot.fixed_rows::<3>(0).into();
        let omega = loaded.twist.fixed_rows::<3>(3).into();
        let own = body().kinetic(&crate::rotation::rotation(&c), &p_dot, &omega);
        let share = loaded.kinetic_energy() - bare;
        assert!((share - own).abs() < 1e-12 * own, "{share} {own}");
    }
}
