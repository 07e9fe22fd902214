//! Every control law: computed-torque control with PD (eqs 18-23) in three modes, in the pose
//! coordinates of the reduced plant and in the paper's 18 coordinates; and the controller alone, on a
//! measured pose, with the checks the closed loop makes.

use crate::kinematics::{check_legs, jacobian_of, joint_coordinates, legs, Unreachable, Vector18};
use crate::linalg::{finite, SVD_EPS, SVD_ITERATIONS};
use crate::paper;
use crate::params::{check, limits, within, Mechanism, Param, ParamError};
use crate::reduced::Dynamics;
use crate::rotation::rotation;
use crate::scalar::{derivatives, duals, lift, values, Dual64, Real};
use crate::sim::SimError;
use crate::singularity::condition;
use crate::trajectory::{Reference, Trajectory};
use nalgebra::{SVector, Vector6};

/// Which generalized forces the controller may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Only the six prismatic joints are driven: the U and S joints receive no generalized force.
    Actuated = 1,
    /// Eq 17 as printed: F = B^#(M q̈ + J_ηᵀ A⁻¹ J̇_η q̇) + C q̇ + G, so that F − C q̇ − G is the
    /// minimum-norm part (docs/model.md, "Control modes").
    Eq17 = 2,
    /// The minimum-norm F over all 18 generalized forces: argmin |F| subject to eq 18.
    MinNorm = 3,
}

impl Mode {
    /// The mode of its `control.mode` number, if there is one.
    pub fn from_number(v: i32) -> Option<Self> {
        [Self::Actuated, Self::Eq17, Self::MinNorm]
            .into_iter()
            .find(|m| *m as i32 == v)
    }
}

/// A law's (or an input's) generalized forces: the six leg forces alone (F zero off the leg
/// lengths, the actuated mode), or all 18.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Forces<T = f64> {
    Legs(Vector6<T>),
    All(SVector<T, 18>),
}

impl<T: Real> Forces<T> {
    /// The 18-vector F (out of line: off the hot path).
    #[inline(never)]
    pub fn full(&self) -> SVector<T, 18> {
        match self {
            Forces::Legs(f) => paper::leg_forces(f),
            Forces::All(f) => *f,
        }
    }

    /// The leg forces, F[0..6].
    pub fn legs(&self) -> Vector6<T> {
        match self {
            Forces::Legs(f) => *f,
            Forces::All(f) => f.fixed_rows::<6>(0).into(),
        }
    }

    /// The forces held: the six, or the 18.
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        match self {
            Forces::Legs(f) => f.as_mut_slice(),
            Forces::All(f) => f.as_mut_slice(),
        }
    }
}

/// The controller's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Control {
    /// K_p = kp I (eq 23).
    pub kp: f64,
    /// K_v = kv I; critically damped at 2√kp (eq 23).
    pub kv: f64,
    pub mode: Mode,
    /// Leg force saturation (N); 0 = none.
    pub force_limit: f64,
    /// Zero-order hold period (s); 0 = continuous, evaluated inside the integrator.
    pub sample_period: f64,
    /// The controller's model includes the payload (docs/model.md, "Payload and wrench").
    pub payload_known: bool,
    /// The controller feeds the external wrench forward.
    pub wrench_feedforward: bool,
}

impl Default for Control {
    fn default() -> Self {
        Self::critically_damped(2000.0)
    }
}

impl Control {
    pub fn critically_damped(kp: f64) -> Self {
        Self {
            kp,
            kv: 2.0 * kp.sqrt(),
            mode: Mode::Actuated,
            force_limit: 0.0,
            sample_period: 0.0,
            payload_known: true,
            wrench_feedforward: true,
        }
    }

    /// The controller's model of the plant `m`: `m` itself, or `m` without the payload or the
    /// wrench that the controller does not know of.
    #[inline]
    pub fn model<'a>(&self, m: &'a Mechanism) -> std::borrow::Cow<'a, Mechanism> {
        if self.payload_known && self.wrench_feedforward {
            return std::borrow::Cow::Borrowed(m);
        }
        let drop_payload = !self.payload_known && m.mass.payload.is_some();
        let drop_wrench = !self.wrench_feedforward && m.wrench != Vector6::zeros();
        if !(drop_payload || drop_wrench) {
            return std::borrow::Cow::Borrowed(m);
        }
        let mut model = m.clone();
        if drop_payload {
            model.mass.payload = Default::default();
        }
        if drop_wrench {
            model.wrench = Vector6::zeros();
        }
        std::borrow::Cow::Owned(model)
    }

    /// Gains and limits in their ranges; a sample period is 0 (continuous) or at least
    /// `limits::MIN_TIME`.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(Param::Kp, self.kp, " 1/s2")?;
        check(Param::Kv, self.kv, " 1/s")?;
        check(Param::ForceLimit, self.force_limit, " N")?;
        check(
            Param::SamplePeriod,
            self.sample_period,
            " s (or 0 = continuous)",
        )?;
        if self.sample_period != 0.0 {
            within(
                Param::SamplePeriod,
                self.sample_period,
                limits::MIN_TIME,
                limits::MAX_TIME,
                " s (or 0 = continuous)",
            )?;
        }
        Ok(())
    }

    /// Unbounded actuated forces: the loop must stop at a singularity.
    pub fn unbounded(&self) -> bool {
        self.mode == Mode::Actuated && self.force_limit == 0.0
    }

    /// eq 21: F' = ẍ_d + K_v ė + K_p e, e = x_d − x, in whatever coordinates x lives.
    pub fn pd<T: Real, const N: usize>(
        &self,
        desired: (&SVector<T, N>, &SVector<T, N>, &SVector<T, N>),
        x: &SVector<T, N>,
        x_dot: &SVector<T, N>,
    ) -> SVector<T, N> {
        let (x_d, x_d_dot, x_d_ddot) = desired;
        SVector::from_fn(|i, _| self.pd_entry((x_d[i], x_d_dot[i], x_d_ddot[i]), x[i], x_dot[i]))
    }

    /// eq 21 for one coordinate: ẍ_d + k_v (ẋ_d − ẋ) + k_p (x_d − x).
    #[inline(always)]
    fn pd_entry<T: Real>(&self, desired: (T, T, T), x: T, x_dot: T) -> T {
        let (x_d, x_d_dot, x_d_ddot) = desired;
        x_d_ddot + (x_d_dot - x_dot) * T::from(self.kv) + (x_d - x) * T::from(self.kp)
    }

    /// Clamps the leg forces F[0..6] to ±force_limit, if there is one (a clamped force is constant).
    pub fn saturate<T: Real, const N: usize>(&self, f: &mut SVector<T, N>) {
        let limit = self.force_limit;
        if limit > 0.0 {
            for v in f.fixed_rows_mut::<6>(0).iter_mut() {
                if v.value() > limit || v.value() < -limit {
                    *v = T::from(v.value().clamp(-limit, limit));
                }
            }
        }
    }

    /// The generalized forces that give the reduced plant `d` of mechanism `m` the pose acceleration
    /// ẍ_cmd (eqs 18-19 in pose coordinates); `None` if they are not finite (an overflow, or no
    /// solution).
    pub fn forces<T: Real>(
        &self,
        m: &Mechanism,
        d: &Dynamics<T>,
        x_ddot_cmd: &Vector6<T>,
    ) -> Option<SVector<T, 18>> {
        self.forces_of(m, d, x_ddot_cmd).map(|f| f.full())
    }

    /// `forces`, the actuated mode's as the six leg forces alone.
    pub fn forces_of<T: Real>(
        &self,
        m: &Mechanism,
        d: &Dynamics<T>,
        x_ddot_cmd: &Vector6<T>,
    ) -> Option<Forces<T>> {
        let w = d.required_wrench(x_ddot_cmd);
        let f = match self.mode {
            Mode::Actuated => {
                let legs = match d.leg_forces(&w) {
                    Some(legs) => legs,
                    // Exactly singular J: the least-squares forces, bounded by the saturation below;
                    // in the values only (no derivative exists there, and an SVD of duals would
                    // double the library's code).
                    None if finite(&d.jacobian) && finite(&w) => lift(
                        &values(&d.jacobian)
                            .transpose()
                            .try_svd(true, true, SVD_EPS, SVD_ITERATIONS)?
                            .solve(&values(&w), 1e-12)
                            .ok()?,
                    ),
                    None => return None,
                };
                return self.checked(legs).map(Forces::Legs);
            }
            Mode::Eq17 => eq17_forces(m, d, &w),
            Mode::MinNorm => min_norm_forces(d, &w),
        };
        self.checked(f).map(Forces::All)
    }

    /// F saturated, if finite.
    #[inline]
    fn checked<T: Real, const N: usize>(&self, mut f: SVector<T, N>) -> Option<SVector<T, N>> {
        self.saturate(&mut f);
        finite(&f).then_some(f)
    }

    /// The reduced plant's law at time t on the path: PD on the pose (eq 21), then `forces`. The
    /// pose x and rate ẋ are read where they are (in a state vector, say), not copied.
    pub fn pose_law<T: Real>(
        &self,
        m: &Mechanism,
        path: &Trajectory,
        t: T,
        d: &Dynamics<T>,
        x: &[T; 6],
        x_dot: &[T; 6],
    ) -> Option<Forces<T>> {
        let pd = |i: usize, x_d: T, x_d_dot: T, x_d_ddot: T| {
            self.pd_entry((x_d, x_d_dot, x_d_ddot), x[i], x_dot[i])
        };
        let x_ddot_cmd = match path.profile(t) {
            // The cubic's x_d = a + d s, ẋ_d = d ṡ, ẍ_d = d s̈, without its three 6-vectors.
            Some((s, s_dot, s_ddot)) => Vector6::from_fn(|i, _| {
                let (a, d) = (path.start[i], path.end[i] - path.start[i]);
                let (a, d) = (T::from(a), T::from(d));
                pd(i, a + d * s, d * s_dot, d * s_ddot)
            }),
            None => {
                let r = path.at(t);
                Vector6::from_fn(|i, _| pd(i, r.x[i], r.x_dot[i], r.x_ddot[i]))
            }
        };
        self.forces_of(m, d, &x_ddot_cmd)
    }

    /// The same law on the reference r (the path's pose and its derivatives now).
    pub fn law_on<T: Real>(
        &self,
        m: &Mechanism,
        r: &Reference<T>,
        d: &Dynamics<T>,
        x: &Vector6<T>,
        x_dot: &Vector6<T>,
    ) -> Option<Forces<T>> {
        self.forces_of(m, d, &self.pd((&r.x, &r.x_dot, &r.x_ddot), x, x_dot))
    }

    /// The paper plant's law at time t on the path: PD on q (eqs 20-21), then eqs 17-19 in the 18
    /// coordinates; `None` if the forces are not finite.
    pub fn joint_law(
        &self,
        m: &Mechanism,
        path: &Trajectory,
        t: f64,
        q: &Vector18,
        q_dot: &Vector18,
        terms: &paper::Equations,
    ) -> Option<Vector18> {
        let r = path.at(t);
        let (q_d, q_d_dot, q_d_ddot) = joint_coordinates(&legs(m, &r.x, &r.x_dot, &r.x_ddot));
        let f_prime = self.pd((&q_d, &q_d_dot, &q_d_ddot), q, q_dot); // eqs 20-21
        self.checked(match self.mode {
            Mode::Actuated => paper::leg_forces(&paper::control_actuated(terms, &f_prime)),
            Mode::Eq17 => paper::control_eq17(terms, &f_prime),
            Mode::MinNorm => paper::control_min_norm(terms, &f_prime),
        })
    }
}

/// Eq 17 as printed for the reduced plant, to the same result as in the paper's 18 coordinates: C q̇ + G
/// of the paper's model at the joint state of the pose (inverse kinematics, eqs 1-2), and the F closest
/// to it with Q_tᵀ F = w. The set of F with B F = eq 18's right-hand side is that of Q_tᵀ F = w, and
/// B^# picks in it the F − C q̇ − G of least norm: F = C q̇ + G + Q_t (Q_tᵀ Q_t)⁻¹ (w − Q_tᵀ (C q̇ + G)).
/// The joint state is on the constraint manifold, where the paper's R(q) is the pose's R(c).
#[inline(never)]
fn eq17_forces<T: Real>(m: &Mechanism, d: &Dynamics<T>, w: &Vector6<T>) -> SVector<T, 18> {
    let (q, q_dot, _) = joint_coordinates(&d.legs(m));
    let b = paper::bias(m, &q, &q_dot, rotation(&d.rodrigues()));
    b + d.min_norm_forces(&(w - d.wrench_of(&b)))
}

/// `Dynamics::min_norm_forces`, out of line: the actuated mode's law stays small.
#[inline(never)]
fn min_norm_forces<T: Real>(d: &Dynamics<T>, w: &Vector6<T>) -> SVector<T, 18> {
    d.min_norm_forces(w)
}

/// |F| over the twelve passive coordinates (φ, ψ), in either mode that drives them (2 and 3).
pub fn passive_effort(f: &Vector18) -> f64 {
    f.fixed_rows::<12>(6).norm()
}

/// The computed-torque controller alone, on a measured pose (eqs 18-21 in pose coordinates, reduced
/// model), with the closed loop's checks: the pose and rate finite, every leg reachable, no platform
/// singularity between the path's start and the pose while the actuated forces are unbounded, and
/// finite forces.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    pub mechanism: Mechanism,
    pub trajectory: Trajectory,
    pub control: Control,
    /// sign(det J) at the path's start.
    det_sign: f64,
}

impl Controller {
    /// Checks the model, the path and the gains; the error names the parameter.
    pub fn new(
        mut mechanism: Mechanism,
        trajectory: Trajectory,
        control: Control,
    ) -> Result<Self, ParamError> {
        mechanism.refresh();
        mechanism.validate()?;
        trajectory.validate(&mechanism)?;
        control.validate()?;
        Ok(Self::unchecked(mechanism, trajectory, control))
    }

    /// The controller of parameters not (yet) checked: its answers are still checked.
    pub fn unchecked(mut mechanism: Mechanism, trajectory: Trajectory, control: Control) -> Self {
        mechanism.refresh();
        let det = jacobian_of(&legs(
            &mechanism,
            &trajectory.start,
            &Vector6::zeros(),
            &Vector6::zeros(),
        ))
        .determinant();
        Self {
            mechanism,
            trajectory,
            control,
            det_sign: det.signum(),
        }
    }

    /// The generalized forces for the pose x moving with ẋ at time t, or why there are none.
    pub fn forces(
        &self,
        t: f64,
        x: &Vector6<f64>,
        x_dot: &Vector6<f64>,
    ) -> Result<Vector18, SimError> {
        self.check(t, x, x_dot)?;
        self.law(t, x, x_dot).map(|f| f.full())
    }

    /// The leg forces F (the first six generalized forces) at (t, x, ẋ) and their exact time
    /// derivative dF/dt along a measured motion with ẋ = `d_x`, ẍ = `d_x_dot` (which need not be
    /// the `x_dot` given): one pass of the law in dual numbers seeded with (d_x, d_x_dot, ∂t = 1).
    /// A saturated force has dF/dt = 0.
    #[inline]
    pub fn forces_rate(
        &self,
        t: f64,
        x: &Vector6<f64>,
        x_dot: &Vector6<f64>,
        d_x: &Vector6<f64>,
        d_x_dot: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, Vector6<f64>), SimError> {
        self.check(t, x, x_dot)?;
        let f = self.law(Dual64::new(t, 1.0), &duals(x, d_x), &duals(x_dot, d_x_dot))?;
        let legs = f.legs();
        Ok((values(&legs), derivatives(&legs)))
    }

    /// The closed loop's checks on a measured state (see the struct's text).
    fn check(&self, t: f64, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> Result<(), SimError> {
        for (what, v) in [("measured pose", x), ("measured pose rate", x_dot)] {
            if !finite(v) {
                return Err(SimError::NotFinite {
                    time: t,
                    what,
                    values: v.as_slice().to_vec(),
                });
            }
        }
        let m = &self.mechanism;
        self.trajectory
            .check_target_at(m, t)
            .map_err(|why| SimError::Target { time: t, why })?;
        let zero = Vector6::zeros();
        let legs = legs(m, x, &zero, &zero);
        check_legs(&legs).map_err(|why| SimError::Unreachable { time: t, why })?;
        // A measured pose no leg can take, as a target's (`check_target`).
        let s = &m.stroke;
        if let Some(i) = (0..6).find(|&i| !(s.min..=s.max).contains(&legs[i].l)) {
            let why = Unreachable::Stroke {
                leg: i + 1,
                length: legs[i].l,
                min: s.min,
                max: s.max,
            };
            return Err(SimError::Unreachable { time: t, why });
        }
        if self.control.unbounded() {
            let j = jacobian_of(&legs);
            if j.determinant().signum() != self.det_sign {
                return Err(SimError::Singular {
                    time: t,
                    step_end: t,
                    cond: condition(&j),
                });
            }
        }
        Ok(())
    }

    /// The law at a checked state, in any scalar.
    fn law<T: Real>(
        &self,
        t: T,
        x: &Vector6<T>,
        x_dot: &Vector6<T>,
    ) -> Result<Forces<T>, SimError> {
        let m = &self.mechanism;
        let d = Dynamics::new(m, x, x_dot);
        self.control
            // The vectors' own [T; 6].
            .pose_law(m, &self.trajectory, t, &d, &x.data.0[0], &x_dot.data.0[0])
            .ok_or_else(|| SimError::NotFinite {
                time: t.value(),
                what: "control law's forces",
                values: values(x)
                    .iter()
                    .chain(values(x_dot).iter())
                    .copied()
                    .collect(),
            })
    }
}
