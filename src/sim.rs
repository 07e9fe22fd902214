//! The closed loop: trajectory → computed-torque controller → platform dynamics, integrated with error control.

use crate::control::{passive_effort, Control, Mode};
use crate::integrate::{Dopri5, Failure, Tolerance};
use crate::kinematics::{
    check_legs, forward, halfway_end, inverse_position, jacobian_of, joint_coordinates,
    leg_jacobian, legs, paper_start, Unreachable, Vector18,
};
use crate::paper;
use crate::params::{positive, Mechanism, ParamError};
use crate::reduced::Dynamics;
use crate::rotation::{omega_map_inverse, rotation};
use crate::singularity::{self, condition, Report};
use crate::trajectory::Trajectory;
use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3, Vector6};

/// Samples of the planned path's singularity check (sign changes are then bisected to 1e-12 s).
pub const PATH_SAMPLES: usize = 200;

/// Which equations of motion the plant integrates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formulation {
    /// Six platform coordinates (`reduced`).
    Reduced = 1,
    /// The paper's 18 coordinates with 12 loop closures (`paper`).
    Paper = 2,
}

/// Everything a run depends on.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    pub mechanism: Mechanism,
    pub trajectory: Trajectory,
    /// The actual pose at t = 0 minus the path's start.
    pub initial_offset: Vector6<f64>,
    /// ẋ at t = 0.
    pub initial_rate: Vector6<f64>,
    pub control: Control,
    pub formulation: Formulation,
    /// Relative and absolute local error per integrator step.
    pub tolerance: f64,
}

impl Default for Params {
    /// The verified half-way path in 1 s (REFERENCE.md), reference mass data, kp = 2000.
    fn default() -> Self {
        Self {
            mechanism: Mechanism::default(),
            trajectory: Trajectory {
                start: paper_start(),
                end: halfway_end(),
                duration: 1.0,
            },
            initial_offset: Vector6::zeros(),
            initial_rate: Vector6::zeros(),
            control: Control::default(),
            formulation: Formulation::Reduced,
            tolerance: 1e-10,
        }
    }
}

fn reachable(m: &Mechanism, name: &'static str, x: &Vector6<f64>) -> Result<(), ParamError> {
    inverse_position(m, x).map(|_| ()).map_err(|e| ParamError {
        name,
        message: format!("the pose {:?} cannot be reached: {e}", x.as_slice()),
    })
}

impl Params {
    /// Checks every parameter; the error names the one at fault.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.mechanism.validate()?;
        positive("trajectory.duration", self.trajectory.duration)?;
        self.control.validate()?;
        positive("tolerance", self.tolerance)?;
        let m = &self.mechanism;
        reachable(m, "trajectory.start", &self.trajectory.start)?;
        reachable(m, "trajectory.end", &self.trajectory.end)?;
        reachable(
            m,
            "initial.offset",
            &(self.trajectory.start + self.initial_offset),
        )
    }
}

/// Why the loop cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// det J changed sign within the step ending at `step_end`, near `time` (linear in det J between
    /// the step's ends); cond J at the step's end. The actuated forces are unbounded there.
    Singular { time: f64, step_end: f64, cond: f64 },
    /// The platform left the workspace.
    Unreachable { time: f64, why: Unreachable },
    /// The integrator could not meet the tolerance.
    StepSize { time: f64, h: f64 },
    /// One call asked for far more integrator steps than a communication step should need.
    TooLong { time: f64, steps: u64 },
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Singular { time, step_end, cond } => write!(
                f,
                "platform singularity at t = {time:.6} s (cond J = {cond:.3e} at t = {step_end:.6} s): det J changed sign, so the \
                 actuated leg forces are unbounded; set control.force_limit, or use control.mode = 2 (paper)"
            ),
            Self::Unreachable { time, why } => write!(f, "at t = {time:.6} s the platform left the workspace: {why}"),
            Self::StepSize { time, h } => {
                write!(f, "at t = {time:.6} s the integrator's step fell to {h:.3e} s")
            }
            Self::TooLong { time, steps } => write!(
                f,
                "at t = {time:.6} s the step had taken {steps} integrator steps: use a shorter communication step"
            ),
        }
    }
}

impl std::error::Error for SimError {}

/// What the loop shows at the current time.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    pub pose: Vector6<f64>,
    pub reference: Vector6<f64>,
    pub leg_length: Vector6<f64>,
    /// N, positive extending.
    pub leg_force: Vector6<f64>,
    /// |p − p_ref|.
    pub error_position: f64,
    /// The rotation angle of R_refᵀ R.
    pub error_orientation: f64,
    /// x error of leg 1's top joint (Fig. 4d).
    pub error_p1_x: f64,
    /// |F| on the twelve passive coordinates.
    pub effort_passive: f64,
    pub jacobian_condition: f64,
    /// |η(q)|: zero by construction in the reduced formulation.
    pub constraint_residual: f64,
}

/// The rotation angle between two Rodrigues vectors, accurate near zero.
pub fn angle_between(c_ref: &Vector3<f64>, c: &Vector3<f64>) -> f64 {
    let q = |c: &Vector3<f64>| UnitQuaternion::from_quaternion(Quaternion::new(1.0, c.x, c.y, c.z));
    let rel = q(c_ref).inverse() * q(c);
    2.0 * rel.imag().norm().atan2(rel.w.abs())
}

/// The computed-torque controller on the measured pose (eqs 18-21 in pose coordinates, reduced model):
/// the generalized forces it asks for at time t.
pub fn pose_controller(p: &Params, t: f64, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> Vector18 {
    let d = Dynamics::new(&p.mechanism, x, x_dot);
    p.control.forces(&d, &ReducedPlant::command(p, t, x, x_dot))
}

/// One formulation's state vector and equations, behind the common loop.
trait Plant<const N: usize> {
    /// At the pose x moving with ẋ.
    fn start(m: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> SVector<f64, N>;
    /// The pose x and its rate ẋ.
    fn pose(m: &Mechanism, y: &SVector<f64, N>) -> Option<(Vector6<f64>, Vector6<f64>)>;
    /// The controller's generalized forces at (t, y).
    fn control(p: &Params, t: f64, y: &SVector<f64, N>) -> Vector18;
    /// ẏ under the held forces, or under the continuous control law.
    fn rhs(p: &Params, t: f64, y: &SVector<f64, N>, held: Option<&Vector18>) -> SVector<f64, N>;
    /// Corrects constraint drift after an accepted step; true if y changed.
    fn project(m: &Mechanism, y: &mut SVector<f64, N>) -> bool;
    fn leg_lengths(m: &Mechanism, y: &SVector<f64, N>) -> Vector6<f64>;
    fn leg_rates(m: &Mechanism, y: &SVector<f64, N>) -> Vector6<f64>;
    /// |η(q)|.
    fn residual(m: &Mechanism, y: &SVector<f64, N>) -> f64;
}

fn halves<const H: usize, const N: usize>(
    y: &SVector<f64, N>,
) -> (SVector<f64, H>, SVector<f64, H>) {
    (y.fixed_rows::<H>(0).into(), y.fixed_rows::<H>(H).into())
}

fn join<const H: usize, const N: usize>(
    a: &SVector<f64, H>,
    b: &SVector<f64, H>,
) -> SVector<f64, N> {
    let mut y = SVector::<f64, N>::zeros();
    y.fixed_rows_mut::<H>(0).copy_from(a);
    y.fixed_rows_mut::<H>(H).copy_from(b);
    y
}

/// y = (x, ẋ), the six pose coordinates: `reduced`.
struct ReducedPlant;

impl ReducedPlant {
    fn command(p: &Params, t: f64, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> Vector6<f64> {
        let r = p.trajectory.at(t);
        p.control.pd((&r.x, &r.x_dot, &r.x_ddot), x, x_dot)
    }
}

impl Plant<12> for ReducedPlant {
    fn start(_: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> SVector<f64, 12> {
        join(x, x_dot)
    }

    fn pose(_: &Mechanism, y: &SVector<f64, 12>) -> Option<(Vector6<f64>, Vector6<f64>)> {
        Some(halves(y))
    }

    fn control(p: &Params, t: f64, y: &SVector<f64, 12>) -> Vector18 {
        let (x, x_dot) = halves(y);
        pose_controller(p, t, &x, &x_dot)
    }

    fn rhs(p: &Params, t: f64, y: &SVector<f64, 12>, held: Option<&Vector18>) -> SVector<f64, 12> {
        let (x, x_dot) = halves(y);
        let d = Dynamics::new(&p.mechanism, &x, &x_dot);
        let control = &p.control;
        // The plant moves under the forces the controller computed, not under the wrench it wanted.
        let f = match held {
            Some(f) => *f,
            None => control.forces(&d, &Self::command(p, t, &x, &x_dot)),
        };
        let wrench = match control.mode {
            Mode::Actuated => d.wrench_of_leg_forces(&f.fixed_rows::<6>(0).into()),
            Mode::Paper => d.wrench_of(&f),
        };
        join(&x_dot, &d.acceleration(&wrench))
    }

    fn project(_: &Mechanism, _: &mut SVector<f64, 12>) -> bool {
        false
    }

    fn leg_lengths(m: &Mechanism, y: &SVector<f64, 12>) -> Vector6<f64> {
        let (x, _) = halves(y);
        let zero = Vector6::zeros();
        let legs = legs(m, &x, &zero, &zero);
        Vector6::from_fn(|i, _| legs[i].l)
    }

    fn leg_rates(m: &Mechanism, y: &SVector<f64, 12>) -> Vector6<f64> {
        let (x, x_dot) = halves(y);
        let legs = legs(m, &x, &x_dot, &Vector6::zeros());
        Vector6::from_fn(|i, _| legs[i].l_dot)
    }

    fn residual(_: &Mechanism, _: &SVector<f64, 12>) -> f64 {
        0.0
    }
}

/// y = (q, q̇), the paper's 18 coordinates: `paper`. The PD acts on q (eq 21).
struct PaperPlant;

impl PaperPlant {
    fn forces(
        p: &Params,
        t: f64,
        q: &Vector18,
        q_dot: &Vector18,
        terms: &paper::Terms,
    ) -> Vector18 {
        let r = p.trajectory.at(t);
        let (q_d, q_d_dot, q_d_ddot) =
            joint_coordinates(&legs(&p.mechanism, &r.x, &r.x_dot, &r.x_ddot));
        let f_prime = p.control.pd((&q_d, &q_d_dot, &q_d_ddot), q, q_dot); // eqs 20-21
        let mut f = match p.control.mode {
            Mode::Actuated => paper::leg_forces(&paper::control_actuated(terms, &f_prime)),
            Mode::Paper => paper::control_min_norm(terms, &f_prime),
        };
        p.control.saturate(&mut f);
        f
    }
}

impl Plant<36> for PaperPlant {
    fn start(m: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> SVector<f64, 36> {
        let (q, q_dot) = paper::state_of_pose(m, x, x_dot);
        join(&q, &q_dot)
    }

    fn pose(m: &Mechanism, y: &SVector<f64, 36>) -> Option<(Vector6<f64>, Vector6<f64>)> {
        let (q, q_dot) = halves::<18, 36>(y);
        let x = forward(m, &q)?;
        let j = paper::jacobians(m, &q, &q_dot);
        let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
        let c_dot = omega_map_inverse(&c) * (j.j_omega_q * q_dot);
        Some((x, join(&(j.j_pq * q_dot), &c_dot)))
    }

    fn control(p: &Params, t: f64, y: &SVector<f64, 36>) -> Vector18 {
        let (q, q_dot) = halves(y);
        Self::forces(p, t, &q, &q_dot, &paper::terms(&p.mechanism, &q, &q_dot))
    }

    fn rhs(p: &Params, t: f64, y: &SVector<f64, 36>, held: Option<&Vector18>) -> SVector<f64, 36> {
        let (q, q_dot) = halves(y);
        let terms = paper::terms(&p.mechanism, &q, &q_dot);
        let f = match held {
            Some(f) => *f,
            None => Self::forces(p, t, &q, &q_dot, &terms),
        };
        join(&q_dot, &paper::forward_dynamics(&terms, &f)) // eq 16
    }

    fn project(m: &Mechanism, y: &mut SVector<f64, 36>) -> bool {
        let (mut q, mut q_dot) = halves(y);
        paper::project(m, &mut q, &mut q_dot);
        *y = join(&q, &q_dot);
        true
    }

    fn leg_lengths(_: &Mechanism, y: &SVector<f64, 36>) -> Vector6<f64> {
        y.fixed_rows::<6>(0).into()
    }

    fn leg_rates(_: &Mechanism, y: &SVector<f64, 36>) -> Vector6<f64> {
        y.fixed_rows::<6>(18).into()
    }

    fn residual(m: &Mechanism, y: &SVector<f64, 36>) -> f64 {
        paper::constraints(m, &y.fixed_rows::<18>(0).into()).norm()
    }
}

/// The state vector of either formulation.
#[derive(Clone, Debug, PartialEq)]
enum State {
    Reduced(SVector<f64, 12>),
    Paper(SVector<f64, 36>),
}

impl State {
    fn as_slice(&self) -> &[f64] {
        match self {
            State::Reduced(y) => y.as_slice(),
            State::Paper(y) => y.as_slice(),
        }
    }
}

/// A state vector of the same formulation as `like`, holding `values`.
fn state_like(like: &State, values: &[f64]) -> State {
    match like {
        State::Reduced(_) => State::Reduced(SVector::from_column_slice(values)),
        State::Paper(_) => State::Paper(SVector::from_column_slice(values)),
    }
}

/// Runs `$body` with `$y` bound to the state vector and `$P` to its plant.
macro_rules! with_plant {
    ($state:expr, |$y:ident, $P:ident| $body:expr) => {
        match $state {
            State::Reduced($y) => {
                type $P = ReducedPlant;
                $body
            }
            State::Paper($y) => {
                type $P = PaperPlant;
                $body
            }
        }
    };
}

/// The running closed loop.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedLoop {
    params: Params,
    path: Report,
    time: f64,
    state: State,
    ode: Dopri5,
    /// Zero-order hold: the samples taken so far (sample k at k·T_s) and the forces held.
    samples: u64,
    held: Vector18,
    /// sign(det J) at the start; a change stops the actuated loop.
    det_sign: f64,
    /// The forces are set from outside (`OpenLoop`) instead of by the controller.
    external: bool,
    /// ẏ at the current state, kept from the last step (first same as last); none after a change.
    fsal: Option<State>,
}

impl ClosedLoop {
    /// Validates the parameters and starts at the path's start plus the offset, moving with `initial_rate`.
    pub fn new(params: Params) -> Result<Self, ParamError> {
        params.validate()?;
        let path = singularity::check(&params.mechanism, &params.trajectory, PATH_SAMPLES)
            .map_err(|(t, e)| ParamError {
                name: "trajectory.end",
                message: format!("the path leaves the workspace at t = {t:.4} s: {e}"),
            })?;
        Ok(Self::start(params, path, false))
    }

    fn start(params: Params, path: Report, external: bool) -> Self {
        let m = &params.mechanism;
        let x0 = params.trajectory.start + params.initial_offset;
        let v0 = params.initial_rate;
        let state = match params.formulation {
            Formulation::Reduced => State::Reduced(ReducedPlant::start(m, &x0, &v0)),
            Formulation::Paper => State::Paper(PaperPlant::start(m, &x0, &v0)),
        };
        let tol = params.tolerance;
        let mut lp = Self {
            det_sign: singularity::measure(m, &x0).0.signum(),
            path,
            time: 0.0,
            state,
            ode: Dopri5::new(Tolerance { rel: tol, abs: tol }),
            samples: 0,
            held: Vector18::zeros(),
            external,
            fsal: None,
            params,
        };
        lp.sample();
        lp
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The singularity check of the planned path, done at the start.
    pub fn path_report(&self) -> &Report {
        &self.path
    }

    /// The integrator's work so far.
    pub fn stats(&self) -> crate::integrate::Stats {
        self.ode.stats
    }

    /// The forces are held over segments: set from outside, or sampled by the controller.
    fn sampled(&self) -> bool {
        self.external || self.params.control.sample_period > 0.0
    }

    /// The controller's forces now: the held sample, or the continuous law.
    fn forces(&self) -> Vector18 {
        if self.sampled() {
            self.held
        } else {
            with_plant!(&self.state, |y, P| P::control(&self.params, self.time, y))
        }
    }

    /// Takes the next zero-order-hold sample, if sampling.
    fn sample(&mut self) {
        if self.params.control.sample_period > 0.0 && !self.external {
            self.held = with_plant!(&self.state, |y, P| P::control(&self.params, self.time, y));
            self.fsal = None;
            self.samples += 1;
        }
    }

    /// Unbounded actuated forces stop the loop at a singularity.
    fn guards_singularity(&self) -> bool {
        let control = &self.params.control;
        control.mode == Mode::Actuated && control.force_limit == 0.0 && !self.external
    }

    /// Refuses a pose outside the workspace, or past a singularity while the actuated forces are
    /// unbounded; `previous` is (t, det J) at the last accepted state, and becomes this one's.
    fn check(
        &self,
        t: f64,
        x: Option<Vector6<f64>>,
        previous: &mut (f64, f64),
    ) -> Result<(), SimError> {
        let m = &self.params.mechanism;
        let x = x
            .filter(|x| x.iter().all(|v| v.is_finite()))
            .ok_or(SimError::Unreachable {
                time: t,
                why: Unreachable::Orientation,
            })?;
        let zero = Vector6::zeros();
        let legs = legs(m, &x, &zero, &zero);
        check_legs(&legs).map_err(|why| SimError::Unreachable { time: t, why })?;
        if self.guards_singularity() {
            let j = jacobian_of(&legs);
            let det = j.determinant();
            if det.signum() != self.det_sign {
                let (t0, det0) = *previous;
                return Err(SimError::Singular {
                    time: t0 + (t - t0) * det0 / (det0 - det),
                    step_end: t,
                    cond: condition(&j),
                });
            }
            *previous = (t, det);
        }
        Ok(())
    }

    /// Integrates one segment of constant held forces (or continuous control).
    fn integrate<P: Plant<N>, const N: usize>(
        &self,
        y: &mut SVector<f64, N>,
        ode: &mut Dopri5,
        t_end: f64,
        fsal: &mut Option<SVector<f64, N>>,
    ) -> Result<(), SimError> {
        let held = self.sampled().then_some(self.held);
        let m = &self.params.mechanism;
        let mut previous = (self.time, 0.0);
        if self.guards_singularity() {
            previous.1 = leg_jacobian(m, &self.pose().0).determinant();
        }
        let result = ode.integrate_fsal(
            |t, y| Ok::<_, SimError>(P::rhs(&self.params, t, y, held.as_ref())),
            |t, y| {
                let corrected = P::project(m, y);
                let x = if N == 12 {
                    Some(y.fixed_rows::<6>(0).into())
                } else {
                    forward(m, &y.fixed_rows::<18>(0).into())
                };
                self.check(t, x, &mut previous).map(|_| corrected)
            },
            self.time,
            y,
            t_end,
            fsal,
        );
        match result {
            Ok(()) => Ok(()),
            Err(Failure::Model { error, .. }) => Err(error),
            Err(Failure::StepSize { time, h }) => Err(SimError::StepSize { time, h }),
            Err(Failure::TooManySteps { time, steps }) => Err(SimError::TooLong { time, steps }),
        }
    }

    /// Advances to `t_end`. On failure the loop keeps the last good state and its time.
    pub fn advance(&mut self, t_end: f64) -> Result<(), SimError> {
        while self.time < t_end {
            let segment_end = if self.sampled() && !self.external {
                let next = self.samples as f64 * self.params.control.sample_period;
                if next <= self.time + 1e-12 * next.max(1.0) {
                    self.sample();
                    continue;
                }
                next.min(t_end)
            } else {
                t_end
            };
            let mut state = self.state.clone();
            let mut ode = self.ode;
            let mut fsal = self.fsal.clone();
            with_plant!(&mut state, |y, P| {
                let mut k = fsal
                    .as_ref()
                    .map(|f| SVector::from_column_slice(f.as_slice()));
                self.integrate::<P, _>(y, &mut ode, segment_end, &mut k)?;
                fsal = k.map(|k| state_like(&self.state, k.as_slice()));
                Ok::<_, SimError>(())
            })?;
            self.state = state;
            self.ode = ode;
            self.fsal = fsal;
            self.time = segment_end;
        }
        Ok(())
    }

    /// The pose x and its rate ẋ.
    pub fn pose(&self) -> (Vector6<f64>, Vector6<f64>) {
        let m = &self.params.mechanism;
        with_plant!(&self.state, |y, P| P::pose(m, y))
            .expect("the loop only keeps states whose pose was recovered")
    }

    pub fn outputs(&self) -> Outputs {
        let m = &self.params.mechanism;
        let (x, _) = self.pose();
        let f = self.forces();
        let reference = self.params.trajectory.at(self.time).x;
        let (c, c_ref) = (
            x.fixed_rows::<3>(3).into(),
            reference.fixed_rows::<3>(3).into(),
        );
        let p1 = |x: &Vector6<f64>, c: &Vector3<f64>| x[0] + (rotation(c) * m.a[0]).x;
        let (leg_length, constraint_residual) = with_plant!(&self.state, |y, P| (
            P::leg_lengths(m, y),
            P::residual(m, y)
        ));
        Outputs {
            pose: x,
            reference,
            leg_length,
            leg_force: f.fixed_rows::<6>(0).into(),
            error_position: (x.fixed_rows::<3>(0) - reference.fixed_rows::<3>(0)).norm(),
            error_orientation: angle_between(&c_ref, &c),
            error_p1_x: p1(&x, &c) - p1(&reference, &c_ref),
            effort_passive: passive_effort(&f),
            jacobian_condition: condition(&leg_jacobian(m, &x)),
            constraint_residual,
        }
    }

    /// The six top joints' distance from where the reference pose puts them (max over the six).
    pub fn top_joint_error(&self) -> f64 {
        let m = &self.params.mechanism;
        let zero = Vector6::zeros();
        let (x, _) = self.pose();
        let actual = legs(m, &x, &zero, &zero);
        let reference = legs(m, &self.params.trajectory.at(self.time).x, &zero, &zero);
        (0..6)
            .map(|i| {
                (m.b[i] + actual[i].l * actual[i].u - m.b[i] - reference[i].l * reference[i].u)
                    .norm()
            })
            .fold(0.0, f64::max)
    }

    /// T + V.
    pub fn energy(&self) -> f64 {
        let (x, x_dot) = self.pose();
        let d = Dynamics::new(&self.params.mechanism, &x, &x_dot);
        d.kinetic_energy() + d.potential_energy(&self.params.mechanism, &x)
    }

    /// The dynamic state as plain numbers, so that a run can be stored and continued bit-identically.
    pub fn save(&self) -> Vec<f64> {
        let mut v = vec![self.time, self.ode.h, self.samples as f64, self.det_sign];
        let s = self.ode.stats;
        v.extend([s.evaluations as f64, s.accepted as f64, s.rejected as f64]);
        v.extend(self.state.as_slice());
        v.extend(self.held.iter());
        if let Some(k) = &self.fsal {
            v.extend(k.as_slice());
        }
        v
    }

    /// A loop with `params`, continued from `save`'s numbers.
    pub fn restore(params: Params, saved: &[f64]) -> Result<Self, String> {
        let mut lp = Self::new(params).map_err(|e| e.to_string())?;
        lp.load(saved)?;
        Ok(lp)
    }

    fn load(&mut self, saved: &[f64]) -> Result<(), String> {
        let n = self.state.as_slice().len();
        let expected = 7 + n + self.held.len();
        if saved.len() != expected && saved.len() != expected + n {
            return Err(format!(
                "a saved state has {expected} or {} numbers, got {}",
                expected + n,
                saved.len()
            ));
        }
        if !saved.iter().all(|v| v.is_finite()) {
            return Err("the saved state holds a non-finite number".into());
        }
        self.time = saved[0];
        self.ode.h = saved[1];
        self.samples = saved[2] as u64;
        self.det_sign = saved[3];
        self.ode.stats.evaluations = saved[4] as u64;
        self.ode.stats.accepted = saved[5] as u64;
        self.ode.stats.rejected = saved[6] as u64;
        with_plant!(&mut self.state, |y, _P| y.copy_from_slice(&saved[7..7 + n]));
        self.held.copy_from_slice(&saved[7 + n..expected]);
        self.fsal = (saved.len() > expected).then(|| state_like(&self.state, &saved[expected..]));
        Ok(())
    }
}

/// What the platform alone shows.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantOutputs {
    pub pose: Vector6<f64>,
    pub pose_rate: Vector6<f64>,
    pub leg_length: Vector6<f64>,
    pub leg_velocity: Vector6<f64>,
    pub jacobian_condition: f64,
    pub constraint_residual: f64,
}

/// The platform alone, moved by leg forces set from outside and held until they are set again.
/// Its parameters are `Params`' mechanism, formulation and tolerance; it starts at `trajectory.start`
/// (+ `initial_offset`) moving with `initial_rate`.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenLoop(ClosedLoop);

impl OpenLoop {
    pub fn new(mut params: Params) -> Result<Self, ParamError> {
        params.trajectory.end = params.trajectory.start;
        params.validate()?;
        let empty = Report {
            samples: 0,
            min_abs_det: f64::NAN,
            min_abs_det_at: singularity::PathPoint {
                fraction: 0.0,
                time: 0.0,
            },
            max_cond: f64::NAN,
            max_cond_at: singularity::PathPoint {
                fraction: 0.0,
                time: 0.0,
            },
            crossings: Vec::new(),
        };
        Ok(Self(ClosedLoop::start(params, empty, true)))
    }

    /// The leg forces (N, positive extending) from now on.
    pub fn set_leg_forces(&mut self, f: &Vector6<f64>) {
        let held = paper::leg_forces(f);
        if held != self.0.held {
            self.0.held = held;
            self.0.fsal = None;
        }
    }

    pub fn leg_forces(&self) -> Vector6<f64> {
        self.0.held.fixed_rows::<6>(0).into()
    }

    pub fn time(&self) -> f64 {
        self.0.time
    }

    pub fn params(&self) -> &Params {
        &self.0.params
    }

    pub fn advance(&mut self, t_end: f64) -> Result<(), SimError> {
        self.0.advance(t_end)
    }

    pub fn outputs(&self) -> PlantOutputs {
        let lp = &self.0;
        let m = &lp.params.mechanism;
        let (pose, pose_rate) = lp.pose();
        let (leg_length, leg_velocity, constraint_residual) = with_plant!(&lp.state, |y, P| (
            P::leg_lengths(m, y),
            P::leg_rates(m, y),
            P::residual(m, y)
        ));
        PlantOutputs {
            pose,
            pose_rate,
            leg_length,
            leg_velocity,
            jacobian_condition: condition(&leg_jacobian(m, &pose)),
            constraint_residual,
        }
    }

    /// T + V.
    pub fn energy(&self) -> f64 {
        self.0.energy()
    }

    pub fn save(&self) -> Vec<f64> {
        self.0.save()
    }

    pub fn restore(params: Params, saved: &[f64]) -> Result<Self, String> {
        let mut lp = Self::new(params).map_err(|e| e.to_string())?;
        lp.0.load(saved)?;
        Ok(lp)
    }
}
