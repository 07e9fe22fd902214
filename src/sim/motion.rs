//! One motion of the platform: the state of either formulation, its time, the integrator and the cached
//! derivative (first same as last), advanced under held or polynomial inputs, or under the control law.

use super::checks::{singular, workspace, Kept, Legs};
use super::plant::{PaperPlant, Plant, ReducedPlant};
use super::{count, Formulation, SimError};
use crate::control::{Control, Forces};
use crate::integrate::{Dopri5, Failure, Stats, Tolerance};
use crate::kinematics::{leg_jacobian, Vector18};
use crate::linalg::finite;
use crate::numbers::Num;
use crate::params::Mechanism;
use crate::scalar::{lift, Real};
use crate::singularity::{determinant, pose_jacobian};
use crate::stroke::Limit;
use crate::trajectory::Trajectory;
use nalgebra::{SVector, Vector6};
use std::borrow::Cow;
use std::cell::OnceCell;

/// An input over a step: u(t) = u + u̇ (t − t_c) + ü (t − t_c)² / 2. A zero-order hold is the case
/// with no derivatives, and then u(t) = u exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Input<const D: usize> {
    pub value: SVector<f64, D>,
    /// (t_c, u̇, ü), if the input varies over the step.
    pub derivatives: Option<(f64, SVector<f64, D>, SVector<f64, D>)>,
}

impl<const D: usize> Input<D> {
    /// u held constant.
    pub fn held(value: SVector<f64, D>) -> Self {
        Self {
            value,
            derivatives: None,
        }
    }

    pub fn at(&self, t: f64) -> SVector<f64, D> {
        match &self.derivatives {
            None => self.value,
            Some((t_c, rate, acceleration)) => {
                let dt = t - t_c;
                self.value + dt * rate + (0.5 * dt * dt) * acceleration
            }
        }
    }

    /// (u, u̇, ü) at t: the polynomial and its first two derivatives, in the scalar of t.
    pub fn taylor<T: Real>(&self, t: T) -> (SVector<T, D>, SVector<T, D>, SVector<T, D>) {
        let value = lift(&self.value);
        match &self.derivatives {
            None => (value, SVector::zeros(), SVector::zeros()),
            Some((t_c, rate, acceleration)) => {
                let dt = t - *t_c;
                let (rate, acceleration) = (lift(rate), lift(acceleration));
                (
                    value + rate * dt + acceleration * (dt * dt * 0.5),
                    rate + acceleration * dt,
                    acceleration,
                )
            }
        }
    }

    /// Every coefficient finite.
    pub fn is_finite(&self) -> bool {
        finite(&self.value)
            && self
                .derivatives
                .as_ref()
                .is_none_or(|(t, r, a)| t.is_finite() && finite(r) && finite(a))
    }
}

/// What moves the platform over a segment.
#[derive(Clone, Copy, Debug)]
pub enum Drive<'a> {
    /// Generalized forces given over the segment; `legs_only`: zero off the six leg lengths.
    Forces {
        input: &'a Input<18>,
        legs_only: bool,
    },
    /// The continuous control law on the path. With `breakpoint`, the segment ends on that
    /// breakpoint of the path, and from it on the law sees the path's left limit there.
    Law {
        path: &'a Trajectory,
        control: &'a Control,
        breakpoint: Option<f64>,
    },
}

/// The state vector of either formulation.
#[derive(Clone, Debug, PartialEq)]
enum State {
    Reduced(SVector<f64, 12>),
    Paper(SVector<f64, 36>),
}

impl From<SVector<f64, 12>> for State {
    fn from(y: SVector<f64, 12>) -> Self {
        State::Reduced(y)
    }
}

impl From<SVector<f64, 36>> for State {
    fn from(y: SVector<f64, 36>) -> Self {
        State::Paper(y)
    }
}

impl State {
    fn as_slice(&self) -> &[f64] {
        match self {
            State::Reduced(y) => y.as_slice(),
            State::Paper(y) => y.as_slice(),
        }
    }

    /// A state vector of the same formulation holding `values`.
    fn like(&self, values: &[f64]) -> State {
        match self {
            State::Reduced(_) => State::Reduced(SVector::from_column_slice(values)),
            State::Paper(_) => State::Paper(SVector::from_column_slice(values)),
        }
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

/// ẏ = f(t, y, inputs): the one right-hand side both integrators call; into `kept`, what the step
/// checks reuse of its equations.
fn rhs<P: Legs<N>, const N: usize>(
    m: &Mechanism,
    drive: &Drive,
    t: f64,
    y: &SVector<f64, N>,
    kept: Option<&mut Kept<N>>,
) -> Result<SVector<f64, N>, SimError> {
    let e = P::equations(m, y);
    if let Some(kept) = kept {
        P::keep(&e, y, kept);
    }
    with_forces(
        drive,
        t,
        y.as_slice(),
        |path, control| law::<P, N>(m, path, control, t, y, &e),
        |f| P::derivative(y, &e, f),
    )
}

/// The generalized forces of `drive` at t (`law` evaluates the control law), in the scalar of
/// `law`; an error naming the state `y` if the law's are not finite.
pub(crate) fn drive_forces<T: Real>(
    drive: &Drive,
    t: f64,
    y: &[f64],
    law: impl FnOnce(&Trajectory, &Control) -> Option<Forces<T>>,
) -> Result<Forces<T>, SimError> {
    with_forces(drive, t, y, law, |f| *f)
}

/// `then` of `drive_forces`' forces, in one place for both drives (the forces are not moved first).
#[inline]
fn with_forces<T: Real, R>(
    drive: &Drive,
    t: f64,
    y: &[f64],
    law: impl FnOnce(&Trajectory, &Control) -> Option<Forces<T>>,
    then: impl FnOnce(&Forces<T>) -> R,
) -> Result<R, SimError> {
    let f = match drive {
        Drive::Forces { input, legs_only } => {
            let f = lift(&input.at(t));
            Some(match legs_only {
                true => Forces::Legs(f.fixed_rows::<6>(0).into()),
                false => Forces::All(f),
            })
        }
        Drive::Law {
            path,
            control,
            breakpoint,
        } => {
            let left;
            let path = match breakpoint {
                Some(b) if t >= *b => {
                    left = path.left_limit(*b);
                    &left
                }
                _ => *path,
            };
            law(path, control)
        }
    };
    // Only the law's forces can be missing.
    f.as_ref().map(then).ok_or_else(|| SimError::NotFinite {
        time: t,
        what: "control law's forces",
        values: y.to_vec(),
    })
}

/// The control law's forces at (t, y), from the controller's model of the plant `m`
/// (`Control::model`): the plant's equations `e` when it is the same.
#[inline]
fn law<P: Plant<N>, const N: usize>(
    m: &Mechanism,
    path: &Trajectory,
    control: &Control,
    t: f64,
    y: &SVector<f64, N>,
    e: &P::Equations,
) -> Option<Forces> {
    if control.payload_known && control.wrench_feedforward {
        return P::control(m, path, control, t, y, e);
    }
    law_on_model::<P, N>(m, path, control, t, y, e)
}

/// `law` when the controller's model may differ from the plant's (out of line, so that the common
/// case inlines).
#[inline(never)]
fn law_on_model<P: Plant<N>, const N: usize>(
    m: &Mechanism,
    path: &Trajectory,
    control: &Control,
    t: f64,
    y: &SVector<f64, N>,
    e: &P::Equations,
) -> Option<Forces> {
    match control.model(m) {
        Cow::Borrowed(_) => P::control(m, path, control, t, y, e),
        Cow::Owned(model) => P::control(&model, path, control, t, y, &P::equations(&model, y)),
    }
}

/// The platform's state, time, integrator and cached derivative.
#[derive(Clone, Debug)]
pub struct Motion {
    state: State,
    time: f64,
    ode: Dopri5,
    /// ẏ at the current state, kept from the last step (first same as last); none after a change.
    fsal: Option<State>,
    /// The legs' lengths and rates at the current state: kept from the last step's stroke check,
    /// else computed when first asked for.
    legs: OnceCell<(Vector6<f64>, Vector6<f64>)>,
    /// det J at the current state: kept from the last step's singularity guard, else computed
    /// when first asked for.
    det: OnceCell<f64>,
}

/// The caches are functions of the state (and of the mechanism the motion is advanced with): two
/// motions are equal if their state, time, integrator and derivative are.
impl PartialEq for Motion {
    fn eq(&self, other: &Self) -> bool {
        (self.state == other.state)
            && (self.time == other.time)
            && (self.ode == other.ode)
            && (self.fsal == other.fsal)
    }
}

/// Numbers `Motion::save` writes before the state vector.
const HEAD: usize = 5;

impl Motion {
    /// At t = 0 at the pose x0 moving with v0.
    pub fn new(
        m: &Mechanism,
        formulation: Formulation,
        tolerance: f64,
        x0: &Vector6<f64>,
        v0: &Vector6<f64>,
    ) -> Self {
        let state = match formulation {
            Formulation::Reduced => State::Reduced(ReducedPlant::start(m, x0, v0)),
            Formulation::Paper => State::Paper(PaperPlant::start(m, x0, v0)),
        };
        Self {
            state,
            time: 0.0,
            ode: Dopri5::new(Tolerance {
                rel: tolerance,
                abs: tolerance,
            }),
            fsal: None,
            legs: OnceCell::new(),
            det: OnceCell::new(),
        }
    }

    /// A new state: what was cached of the old one no longer holds.
    fn replace_state(&mut self, state: State, time: f64) {
        self.state = state;
        self.time = time;
        self.fsal = None;
        self.legs = OnceCell::new();
        self.det = OnceCell::new();
    }

    /// The legs' lengths and rates.
    fn lengths_and_rates(&self, m: &Mechanism) -> &(Vector6<f64>, Vector6<f64>) {
        self.legs
            .get_or_init(|| with_plant!(&self.state, |y, P| P::legs(m, y)))
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The integrator's work so far.
    pub fn stats(&self) -> Stats {
        self.ode.stats
    }

    /// The continuous state y: (x, ẋ) or (q, q̇).
    pub fn state(&self) -> &[f64] {
        self.state.as_slice()
    }

    /// Sets the time and the continuous state y (as a model-exchange importer does), checked: the
    /// length, finite values, and a pose with every leg reachable. Drops the cached derivative.
    pub fn set_state(&mut self, m: &Mechanism, time: f64, y: &[f64]) -> Result<(), SimError> {
        let n = self.state.as_slice().len();
        if y.len() != n || !time.is_finite() || y.iter().any(|v| !v.is_finite()) {
            return Err(SimError::NotFinite {
                time,
                what: "continuous state (of the right length)",
                values: y.to_vec(),
            });
        }
        let state = self.state.like(y);
        let x = with_plant!(&state, |y, P| P::position(m, y));
        workspace(&m.points(), time, x)?;
        self.replace_state(state, time);
        Ok(())
    }

    /// The inputs changed: the cached derivative no longer holds.
    pub fn inputs_changed(&mut self) {
        self.fsal = None;
    }

    /// y of the reduced formulation; `None` in the paper's.
    pub fn reduced_state(&self) -> Option<&SVector<f64, 12>> {
        match &self.state {
            State::Reduced(y) => Some(y),
            State::Paper(_) => None,
        }
    }

    /// ẏ = f(t, y, inputs) at the current state.
    pub fn derivative(&self, m: &Mechanism, drive: &Drive) -> Result<Vec<f64>, SimError> {
        with_plant!(&self.state, |y, P| rhs::<P, _>(
            m, drive, self.time, y, None
        )
        .map(|k| k.as_slice().to_vec()))
    }

    /// (ẋ, ẍ) of the pose at the current state: ẏ itself in the reduced formulation; in the
    /// paper's, the reduced equations at the pose and rate the state implies under the generalized
    /// forces `drive` gives there (the same dynamics in six coordinates, `reduced`).
    pub fn pose_derivative(&self, m: &Mechanism, drive: &Drive) -> Result<Vec<f64>, SimError> {
        let State::Paper(y) = &self.state else {
            return self.derivative(m, drive);
        };
        let t = self.time;
        let e = PaperPlant::equations(m, y);
        let law = |path: &Trajectory, control: &Control| {
            law::<PaperPlant, 36>(m, path, control, t, y, &e)
        };
        let f = with_forces(drive, t, y.as_slice(), law, Forces::full)?;
        let (x, x_dot) = self.pose(m);
        let y = SVector::<f64, 12>::from_iterator(x.iter().chain(x_dot.iter()).copied());
        let input = Input::held(f);
        let forces = Drive::Forces {
            input: &input,
            legs_only: false,
        };
        rhs::<ReducedPlant, 12>(m, &forces, t, &y, None).map(|k| k.as_slice().to_vec())
    }

    /// The control law's forces at the current state (a sample); `None` if not finite.
    pub fn control(&self, m: &Mechanism, path: &Trajectory, control: &Control) -> Option<Vector18> {
        with_plant!(&self.state, |y, P| {
            let e = P::equations(m, y);
            law::<P, _>(m, path, control, self.time, y, &e).map(|f| f.full())
        })
    }

    /// The pose x the state implies.
    pub fn position(&self, m: &Mechanism) -> Option<Vector6<f64>> {
        with_plant!(&self.state, |y, P| P::position(m, y))
    }

    /// The pose x and its rate ẋ.
    pub fn pose(&self, m: &Mechanism) -> (Vector6<f64>, Vector6<f64>) {
        with_plant!(&self.state, |y, P| P::pose(m, y))
            .expect("a motion only keeps states whose pose was recovered")
    }

    pub fn leg_lengths(&self, m: &Mechanism) -> Vector6<f64> {
        self.lengths_and_rates(m).0
    }

    pub fn leg_rates(&self, m: &Mechanism) -> Vector6<f64> {
        self.lengths_and_rates(m).1
    }

    pub fn residual(&self, m: &Mechanism) -> f64 {
        with_plant!(&self.state, |y, P| P::residual(m, y))
    }

    /// T + V at the current state.
    pub fn energy(&self, m: &Mechanism) -> f64 {
        let (x, x_dot) = self.pose(m);
        let d = crate::reduced::Dynamics::new(m, &x, &x_dot);
        d.kinetic_energy() + d.potential_energy(m, &x)
    }

    /// det J at the current pose: the event indicator of a platform singularity.
    pub fn det_j(&self, m: &Mechanism) -> f64 {
        *self.det.get_or_init(|| {
            self.position(m).map_or(f64::NAN, |x| {
                let j = pose_jacobian(&m.points(), &x);
                j.map_or_else(|_| leg_jacobian(m, &x).determinant(), |j| determinant(&j))
            })
        })
    }

    /// The event indicators: det J (the singularity), the stroke margin (m) and the velocity
    /// margin (m/s, 1 if there is no velocity limit).
    pub fn indicators(&self, m: &Mechanism) -> [f64; 3] {
        let [a, b] = self.stroke_indicators(m);
        [self.det_j(m), a, b]
    }

    fn stroke_indicators(&self, m: &Mechanism) -> [f64; 2] {
        [
            m.stroke.margin(&self.leg_lengths(m)),
            m.stroke.velocity_margin(&self.leg_rates(m)),
        ]
    }

    /// The limit a leg is past now, as an error at the current time (within `EVENT_SLACK`: a state
    /// event is located on either side of the crossing).
    pub fn stroke(&self, m: &Mechanism) -> Option<SimError> {
        let [a, b] = self.stroke_indicators(m);
        if a > EVENT_SLACK && b > EVENT_SLACK {
            return None;
        }
        let mut s = m.stroke;
        s.min += EVENT_SLACK;
        s.max -= EVENT_SLACK;
        if s.velocity_max > 0.0 {
            s.velocity_max -= EVENT_SLACK;
        }
        let now = (self.time, self.leg_lengths(m), self.leg_rates(m));
        let mut c = s.locate(&now, &now)?;
        c.bound = match c.limit {
            Limit::Min => m.stroke.min,
            Limit::Max => m.stroke.max,
            Limit::Velocity => m.stroke.velocity_max,
        };
        Some(SimError::Stroke(c))
    }

    /// Advances to `t_end` under `drive`. With `guard` = sign(det J) at the start, a change of sign
    /// stops the motion. On failure the motion keeps its last good state and time.
    pub fn advance(
        &mut self,
        m: &Mechanism,
        drive: &Drive,
        t_end: f64,
        guard: Option<f64>,
    ) -> Result<(), SimError> {
        let mut ode = self.ode;
        let (state, fsal, checked) = with_plant!(&self.state, |y, P| {
            let mut y = *y;
            let mut k = self
                .fsal
                .as_ref()
                .map(|f| SVector::from_column_slice(f.as_slice()));
            let checked =
                self.integrate::<P, _>(m, drive, guard, &mut y, &mut ode, t_end, &mut k)?;
            (State::from(y), k.map(State::from), checked)
        });
        self.state = state;
        self.ode = ode;
        self.fsal = fsal;
        self.time = t_end;
        if let Some((legs, det)) = checked {
            self.legs = OnceCell::from(legs);
            self.det = det.map_or_else(OnceCell::new, OnceCell::from);
        }
        Ok(())
    }

    /// Integrates y from the motion's time to `t_end`, checking each accepted step; what the checks
    /// found at the last one (the legs' lengths and rates, det J if guarded), if one was taken.
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn integrate<P: Legs<N>, const N: usize>(
        &self,
        m: &Mechanism,
        drive: &Drive,
        guard: Option<f64>,
        y: &mut SVector<f64, N>,
        ode: &mut Dopri5,
        t_end: f64,
        fsal: &mut Option<SVector<f64, N>>,
    ) -> Result<Option<((Vector6<f64>, Vector6<f64>), Option<f64>)>, SimError> {
        let mut previous = (self.time, 0.0);
        if guard.is_some() {
            previous.1 = self.det_j(m);
        }
        let &(lengths, rates) = self.lengths_and_rates(m);
        let mut inside = (self.time, lengths, rates);
        let mut stepped = false;
        let points = m.points();
        let mut kept = Kept::NONE;
        let result = ode.integrate_fsal(
            &mut kept,
            |kept, t, y, end| rhs::<P, N>(m, drive, t, y, end.then_some(kept)),
            |kept, t, y| {
                let corrected = P::project(m, y);
                P::check(m, &points, t, y, kept)?;
                singular(&kept.j, t, guard, &mut previous)?;
                let now = (t, kept.l, kept.l_dot);
                if let Some(c) = m.stroke.locate(&inside, &now) {
                    return Err(SimError::Stroke(c));
                }
                inside = now;
                stepped = true;
                Ok(corrected)
            },
            self.time,
            y,
            t_end,
            fsal,
        );
        match result {
            Ok(()) => Ok(stepped.then_some(((inside.1, inside.2), guard.map(|_| previous.1)))),
            Err(Failure::Model { error, .. }) => Err(error),
            Err(Failure::StepSize { time, h }) => Err(SimError::StepSize { time, h }),
            Err(Failure::TooManySteps { time, steps }) => Err(SimError::TooLong { time, steps }),
        }
    }

    /// Appends time, step size, work counters, the state and the cached derivative.
    pub fn save(&self, out: &mut Vec<f64>) {
        let s = self.ode.stats;
        out.extend([
            self.time,
            self.ode.h,
            s.evaluations as f64,
            s.accepted as f64,
            s.rejected as f64,
        ]);
        out.extend(self.state.as_slice());
        if let Some(k) = &self.fsal {
            out.extend(k.as_slice());
        }
    }

    /// The inverse of `save`, checked: finite, a time and step size in range, counts, a state whose
    /// pose is recovered with every leg reachable (and on the constraint manifold), and a cached
    /// derivative that is the right-hand side at the state under `drive`.
    pub fn load(&mut self, m: &Mechanism, drive: &Drive, saved: &[f64]) -> Result<(), String> {
        let n = self.state.as_slice().len();
        if saved.len() != HEAD + n && saved.len() != HEAD + 2 * n {
            return Err(format!(
                "a saved motion has {} or {} numbers, got {}",
                HEAD + n,
                HEAD + 2 * n,
                saved.len()
            ));
        }
        if let Some(v) = saved.iter().find(|v| !v.is_finite()) {
            return Err(format!("the saved state holds a non-finite number ({v})"));
        }
        let (time, h) = (saved[0], saved[1]);
        if !(0.0..=crate::params::limits::MAX_TIME).contains(&time) {
            return Err(format!("the saved time {} s is out of range", Num(time)));
        }
        if h != 0.0 && !(self.ode.h_min..=MAX_STEP).contains(&h) {
            return Err(format!(
                "the saved step size {} s is not 0 or in [{}, {}] s",
                Num(h),
                Num(self.ode.h_min),
                Num(MAX_STEP)
            ));
        }
        let stats = Stats {
            evaluations: count(saved[2], "evaluation count")?,
            accepted: count(saved[3], "step count")?,
            rejected: count(saved[4], "rejection count")?,
        };
        let state = self.state.like(&saved[HEAD..HEAD + n]);
        let x = with_plant!(&state, |y, P| P::position(m, y));
        workspace(&m.points(), time, x).map_err(|e| format!("the saved state: {e}"))?;
        let residual = with_plant!(&state, |y, P| P::residual(m, y));
        if residual > MAX_RESIDUAL {
            return Err(format!(
                "the saved state is off the loop closures by {} (at most {})",
                Num(residual),
                Num(MAX_RESIDUAL)
            ));
        }
        let derivative = with_plant!(&state, |y, P| rhs::<P, _>(m, drive, time, y, None)
            .map(|k| k.as_slice().to_vec()))
        .map_err(|e| format!("the saved state: {e}"))?;
        let fsal = (saved.len() > HEAD + n).then(|| &saved[HEAD + n..]);
        // Equal up to the rounding of the last step's end time, at which the integrator evaluated it.
        let close = |k: &[f64]| {
            k.iter()
                .zip(&derivative)
                .all(|(a, b)| (a - b).abs() <= 1e-9 * (1.0 + b.abs()))
        };
        if fsal.is_some_and(|k| !close(k)) {
            return Err(
                "the saved derivative is not the right-hand side at the saved state".into(),
            );
        }
        let fsal = fsal.map(|k| state.like(k));
        self.replace_state(state, time);
        self.fsal = fsal;
        self.ode.h = h;
        self.ode.stats = stats;
        Ok(())
    }
}

/// How far past a limit a located state event may lie (m or m/s).
const EVENT_SLACK: f64 = 1e-9;

/// The largest step size a restored state may carry (s).
const MAX_STEP: f64 = 1e3;

/// The largest loop-closure residual a restored state may hold (drift is kept near 1e-10).
const MAX_RESIDUAL: f64 = 1e-6;
