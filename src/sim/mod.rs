//! The platform in motion: the closed loop (trajectory → computed-torque controller → dynamics) and the
//! open loop (the platform under forces set from outside), both one `Motion` integrated with error
//! control.
//!
//! - `plant`: the two formulations behind one trait (state, equations, the pose the state implies);
//! - `motion`: the state, its time and cached derivative, advanced under held or polynomial inputs;
//! - `checks`: what each accepted step checks (workspace, singularity guard, the legs for the stroke);
//! - `closed_loop`: Motion + the sampler + the path; `open_loop`: Motion + the held forces.

mod checks;
mod closed_loop;
mod exchange;
mod motion;
mod open_loop;
mod plant;

pub use closed_loop::{ClosedLoop, MAX_SAMPLES};
pub use exchange::{InputChange, OutputChanges};
pub use motion::{Drive, Input, Motion};
pub use open_loop::OpenLoop;
pub use plant::{PaperPlant, Plant, ReducedPlant};

use crate::control::Control;
use crate::kinematics::{check_pose, halfway_end, legs, paper_start, Unreachable};
use crate::numbers::{Fixed, List, Num, SigList};
use crate::params::{check, Mechanism, Param, ParamError, Parameters};
use crate::stroke::Crossing;
use crate::trajectory::Trajectory;
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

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

/// Everything a closed-loop run depends on.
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
    /// The motion reference point (platform frame, m) whose specific force is shown.
    pub mrp: Vector3<f64>,
}

impl Default for Params {
    /// The verified half-way path in 1 s (docs/model.md, "Cases"), the stand-in mass data, kp = 2000.
    fn default() -> Self {
        Self {
            mechanism: Mechanism::default(),
            trajectory: Trajectory {
                start: paper_start(),
                end: halfway_end(),
                duration: 1.0,
                target: None,
            },
            initial_offset: Vector6::zeros(),
            initial_rate: Vector6::zeros(),
            control: Control::default(),
            formulation: Formulation::Reduced,
            tolerance: 1e-10,
            mrp: Vector3::zeros(),
        }
    }
}

/// The initial state's checks, shared by both loops: the pose reachable and holding the legs' parts,
/// the rate finite and below `limits::RATE`, the tolerance in its range.
fn check_start(
    m: &Mechanism,
    pose: Param,
    x0: &Vector6<f64>,
    rate: &Vector6<f64>,
    tolerance: f64,
) -> Result<(), ParamError> {
    check_pose(m, pose, x0)?;
    let zero = Vector6::zeros();
    let lengths = legs(m, x0, &zero, &zero).map(|l| l.l);
    m.check_legs_hold(&lengths, "the initial pose")?;
    let s = &m.stroke;
    if s.margin(&Vector6::from(lengths)) < 0.0 {
        return Err(ParamError::new(
            pose,
            format!(
                "puts a leg outside its stroke [{}, {}] m: leg lengths {}",
                Num(s.min),
                Num(s.max),
                SigList(&lengths)
            ),
        ));
    }
    for (i, v) in rate.iter().enumerate() {
        let p = Param::InitialRate(Some(i));
        check(p, *v, " (m/s or 1/s)")?;
    }
    check(Param::Tolerance, tolerance, "")
}

/// The motion reference point: each coordinate within `limits::LENGTH`.
fn check_mrp(mrp: &Vector3<f64>) -> Result<(), ParamError> {
    for (i, v) in mrp.iter().enumerate() {
        check(Param::Mrp(i), *v, " m")?;
    }
    Ok(())
}

fn vector_value(v: &Vector6<f64>, i: Option<usize>) -> Option<f64> {
    i.and_then(|i| v.get(i).copied())
}

impl Params {
    /// Checks every parameter against its physical range; the error names the one at fault. Cheap:
    /// the planned path's singularity check is `ClosedLoop::check_path`.
    pub fn validate(&self) -> Result<(), ParamError> {
        let m = &self.mechanism;
        m.validate()?;
        self.trajectory.validate(m)?;
        self.control.validate()?;
        for (i, v) in self.initial_offset.iter().enumerate() {
            let p = Param::InitialOffset(Some(i));
            check(p, *v, "")?;
        }
        check_mrp(&self.mrp)?;
        let x0 = self.trajectory.initial() + self.initial_offset;
        check_start(
            m,
            Param::InitialOffset(None),
            &x0,
            &self.initial_rate,
            self.tolerance,
        )
    }
}

impl Parameters for Params {
    fn value(&self, p: Param) -> Option<f64> {
        let c = &self.control;
        match p {
            Param::Start(i) => vector_value(&self.trajectory.start, i),
            Param::End(i) => vector_value(&self.trajectory.end, i),
            Param::Duration => Some(self.trajectory.duration),
            Param::InitialOffset(i) => vector_value(&self.initial_offset, i),
            Param::InitialRate(i) => vector_value(&self.initial_rate, i),
            Param::Kp => Some(c.kp),
            Param::Kv => Some(c.kv),
            Param::ForceLimit => Some(c.force_limit),
            Param::SamplePeriod => Some(c.sample_period),
            Param::Tolerance => Some(self.tolerance),
            Param::InitialPose(_) => None,
            Param::Mrp(i) => self.mrp.get(i).copied(),
            Param::Target(i) => vector_value(&self.trajectory.target?.value, i),
            Param::TargetRate(i) => self.trajectory.target?.derivatives?.1.get(i).copied(),
            Param::TargetAcc(i) => self.trajectory.target?.derivatives?.2.get(i).copied(),
            _ => self.mechanism.value(p),
        }
    }
}

/// Everything the platform alone depends on: it starts at `initial_pose` moving with `initial_rate`.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantParams {
    pub mechanism: Mechanism,
    pub initial_pose: Vector6<f64>,
    pub initial_rate: Vector6<f64>,
    pub formulation: Formulation,
    pub tolerance: f64,
    /// The motion reference point (platform frame, m).
    pub mrp: Vector3<f64>,
}

impl Default for PlantParams {
    /// At rest at the paper's start pose.
    fn default() -> Self {
        let p = Params::default();
        Self {
            mechanism: p.mechanism,
            initial_pose: p.trajectory.start,
            initial_rate: p.initial_rate,
            formulation: p.formulation,
            tolerance: p.tolerance,
            mrp: p.mrp,
        }
    }
}

impl PlantParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        self.mechanism.validate()?;
        check_mrp(&self.mrp)?;
        check_start(
            &self.mechanism,
            Param::InitialPose(None),
            &self.initial_pose,
            &self.initial_rate,
            self.tolerance,
        )
    }
}

impl Parameters for PlantParams {
    fn value(&self, p: Param) -> Option<f64> {
        match p {
            Param::InitialPose(i) => vector_value(&self.initial_pose, i),
            Param::InitialRate(i) => vector_value(&self.initial_rate, i),
            Param::Tolerance => Some(self.tolerance),
            Param::Mrp(i) => self.mrp.get(i).copied(),
            _ => self.mechanism.value(p),
        }
    }
}

/// Why a loop, or the controller, cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// det J changed sign within the step ending at `step_end`, near `time` (linear in det J between
    /// the step's ends); cond J at the step's end. The actuated forces are unbounded there.
    Singular { time: f64, step_end: f64, cond: f64 },
    /// A leg left its stroke or passed the velocity limit.
    Stroke(Crossing),
    /// The platform left the workspace.
    Unreachable { time: f64, why: Unreachable },
    /// The integrator could not meet the tolerance.
    StepSize { time: f64, h: f64 },
    /// One call asked for far more integrator steps, or samples, than a communication step should need.
    TooLong { time: f64, steps: u64 },
    /// The external target cannot be followed at `time`: `why` names its element.
    Target { time: f64, why: ParamError },
    /// An input is out of its range at `time`: `why` names it.
    Input { time: f64, why: ParamError },
    /// A value that must be finite is not: an input, or the control law's forces (an overflow).
    NotFinite {
        time: f64,
        what: &'static str,
        values: Vec<f64>,
    },
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Singular { time, step_end, cond } => write!(
                f,
                "platform singularity at t = {} s (cond J = {:.3e} at t = {} s): det J changed sign, so the \
                 actuated leg forces are unbounded; set control.force_limit, or use control.mode = 2 or 3 (forces on all 18 coordinates)",
                Fixed(*time, 6),
                cond,
                Fixed(*step_end, 6)
            ),
            Self::Stroke(c) => write!(f, "{c}"),
            Self::Unreachable { time, why } => write!(
                f,
                "at t = {} s the platform left the workspace: {why}",
                Fixed(*time, 6)
            ),
            Self::StepSize { time, h } => write!(
                f,
                "at t = {} s the integrator's step fell to {:.3e} s",
                Fixed(*time, 6),
                h
            ),
            Self::TooLong { time, steps } => write!(
                f,
                "at t = {} s the step had taken {steps} integrator steps or samples: use a shorter communication step",
                Fixed(*time, 6)
            ),
            Self::Target { time, why } => write!(
                f,
                "at t = {} s the external target cannot be followed: {why}",
                Fixed(*time, 6)
            ),
            Self::Input { time, why } => write!(f, "at t = {} s an input is refused: {why}", Fixed(*time, 6)),
            Self::NotFinite { time, what, values } => write!(
                f,
                "at t = {} s the {what} is not finite (from {}): the values overflow the model",
                Fixed(*time, 6),
                List(values)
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
    /// The smallest distance of any leg to a stroke limit (m).
    pub stroke_margin: f64,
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
    /// The smallest distance of any leg to a stroke limit (m).
    pub stroke_margin: f64,
}

/// The rotation angle between two Rodrigues vectors, accurate near zero.
pub fn angle_between(c_ref: &Vector3<f64>, c: &Vector3<f64>) -> f64 {
    let q = |c: &Vector3<f64>| UnitQuaternion::from_quaternion(Quaternion::new(1.0, c.x, c.y, c.z));
    let rel = q(c_ref).inverse() * q(c);
    2.0 * rel.imag().norm().atan2(rel.w.abs())
}

/// Sets the plant's external wrench, refused unless within range; the motion's cached derivative is
/// dropped if it changed.
fn set_wrench(
    m: &mut Mechanism,
    motion: &mut Motion,
    w: &Vector6<f64>,
    time: f64,
) -> Result<(), SimError> {
    // The wrench held was checked where it was set (with the parameters, or here).
    if m.wrench != *w {
        crate::payload::validate_wrench(w).map_err(|why| SimError::Input { time, why })?;
        m.wrench = *w;
        motion.inputs_changed();
    }
    Ok(())
}

/// A saved number that must be a count: a non-negative integer below 2⁵³.
fn count(v: f64, what: &str) -> Result<u64, String> {
    if v >= 0.0 && v.fract() == 0.0 && v < 9.007_199_254_740_992e15 {
        Ok(v as u64)
    } else {
        Err(format!("the saved {what} must be a count, got {}", Num(v)))
    }
}
