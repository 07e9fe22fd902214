//! StewartPlatformController.fmu: the computed-torque controller alone (actuated mode), on a measured pose.
//!
//! It makes the closed loop's checks on what it is given (`srspm::control::Controller::forces`):
//! inputs that leave no answer (a leg that cannot reach the pose, a det J sign change while the
//! forces are unbounded, an overflow) make fmi2GetReal of an output answer fmi2Error and
//! fmi2DoStep answer fmi2Discard, each with a message naming every input with its value and the
//! time; never a stand-in force.
//!
//! Its inputs accept derivatives (`crate::interpolation`: over a step they follow their polynomial),
//! and fmi2GetRealOutputDerivatives gives dF/dt of `force[i]` along them ([`force_rate`]).

use crate::interpolation;
use crate::loads::{self, HasLoads, HasWrench, Target};
use crate::names;
use crate::rows::{self, input, output, Saved, M, M_S, N, ONE, PER_S};
use crate::{has_params, inputs_text, put_f64s, DEFAULT_EXPERIMENT, UNITS};
use fmi2::{Dependencies, Experiment, Log, Num, Slave, StepError, Unit, Variable};
use nalgebra::{SVector, Vector6};

type Vector12 = SVector<f64, 12>;
use srspm::control::Controller;
use srspm::kinematics::paper_start;
use srspm::params::{Param, ParamError};
use srspm::sim::{Input, Params, PATH_SAMPLES};
use srspm::singularity;
use std::cell::OnceCell;

/// What the controller answers for the inputs as they are now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerOutputs {
    pub force: Vector6<f64>,
    pub reference: Vector6<f64>,
    pub error_position: f64,
}

/// Instance data: its own model of the plant (`params.mechanism`), the path and gains, the measured
/// pose and rate (elements 0-5 and 6-11 of one polynomial in the time since the start), and its time. The outputs follow the inputs directly (direct feedthrough).
#[derive(Clone, Debug)]
pub struct StewartPlatformController {
    params: Params,
    measured: Input<12>,
    start_time: f64,
    /// Time since the start (s).
    time: f64,
    /// The model as set at initialization.
    model: Option<Controller>,
    /// The outputs for the inputs and the time as they are, or why there are none; computed when
    /// first asked for ([`Slave::outputs`]), forgotten when an input or the time changes.
    out: OnceCell<Result<ControllerOutputs, String>>,
    /// The target inputs (docs/model.md, "External target").
    target: Target,
}

type S = StewartPlatformController;

has_params!(StewartPlatformController);

impl HasWrench for StewartPlatformController {
    /// The model follows the target's polynomial, and feeds the wrench forward.
    fn loads_changed(&mut self) {
        self.out = OnceCell::new();
        let (wrench, target) = (self.params.mechanism.wrench, self.target.input());
        if let Some(c) = &mut self.model {
            c.mechanism.wrench = wrench;
            c.trajectory.target = target;
        }
    }
}

impl HasLoads for StewartPlatformController {
    fn target(&self) -> &Target {
        &self.target
    }
    fn target_mut(&mut self) -> &mut Target {
        &mut self.target
    }
    fn now(&self) -> f64 {
        self.time
    }
}

impl StewartPlatformController {
    /// The measured pose now.
    fn pose(&self) -> Vector6<f64> {
        self.measured.at(self.time).fixed_rows::<6>(0).into()
    }

    /// The measured pose rate now.
    fn pose_rate(&self) -> Vector6<f64> {
        self.measured.at(self.time).fixed_rows::<6>(6).into()
    }

    /// Coefficient `order` of measured input `k` (pose 0-5, pose rate 6-11) from now on.
    fn set_measured(&mut self, k: usize, order: usize, v: f64) {
        interpolation::set(&mut self.measured, self.time, k, order, v);
        self.out = OnceCell::new();
    }

    /// The controller of the parameters as set, checked; the error names the variable.
    fn controller(&self) -> Result<Controller, String> {
        let p = self.model_params();
        Controller::new(p.mechanism, p.trajectory, p.control)
            .map_err(|e| names::message(Self::variables(), self, Self::model_params, &e))
    }

    /// The control law at the current time and inputs (eqs 18-21; saturated at
    /// `control.force_limit`), with the closed loop's checks (`Controller::forces`: inputs finite,
    /// every leg reachable, no det J sign change while the forces are unbounded, finite forces).
    /// The error names every input with its value, and the time.
    pub fn law(&self) -> Result<ControllerOutputs, String> {
        let before = || {
            let p = self.model_params();
            Controller::unchecked(p.mechanism, p.trajectory, p.control)
        };
        let c = self.model.as_ref().map_or_else(
            || std::borrow::Cow::Owned(before()),
            std::borrow::Cow::Borrowed,
        );
        let reference = c.trajectory.at(self.time).x;
        let pose = self.pose();
        let out = c
            .forces(self.time, &pose, &self.pose_rate())
            .map_err(|e| e.to_string())
            .map(|f| ControllerOutputs {
                force: Vector6::from(f.fixed_rows::<6>(0)),
                error_position: (pose.fixed_rows::<3>(0) - reference.fixed_rows::<3>(0)).norm(),
                reference,
            })
            .and_then(|o| {
                let all = o
                    .force
                    .iter()
                    .chain(&o.reference)
                    .chain([&o.error_position]);
                match all.copied().find(|v| !v.is_finite()) {
                    Some(v) => Err(format!("an output is {} (an overflow)", Num(v))),
                    None => Ok(o),
                }
            });
        out.map_err(|why| {
            format!(
                "no forces for the inputs {} at t = {} s: {why}",
                inputs_text(Self::variables(), self),
                Num(self.start_time + self.time)
            )
        })
    }

    /// The outputs as [`Self::law`] gives them, kept until an input or the time changes.
    fn cached(&self) -> &Result<ControllerOutputs, String> {
        self.out.get_or_init(|| self.law())
    }

    /// An output of the law. The FMI layer reads outputs only after [`Slave::outputs`] succeeded,
    /// so the NaN of a refused law reaches no master; it is there for a Rust caller that skips it.
    fn output(&self, f: impl Fn(&ControllerOutputs) -> f64) -> f64 {
        self.cached().as_ref().map_or(f64::NAN, f)
    }
}

/// dF/dt of the law's six leg forces along inputs that move with (`d_pose`, `d_pose_rate`) while
/// the time runs: ∂F/∂pose · d_pose + ∂F/∂pose_rate · d_pose_rate + ∂F/∂t, exact (one dual pass of
/// the law, [`Controller::forces_rate`]); at the path's ends the right-hand derivative, the one the
/// step that starts at t needs.
pub fn force_rate(
    c: &Controller,
    t: f64,
    pose: &Vector6<f64>,
    pose_rate: &Vector6<f64>,
    d_pose: &Vector6<f64>,
    d_pose_rate: &Vector6<f64>,
) -> Result<Vector6<f64>, String> {
    srspm_derivatives::forces_rate(c, t, pose, pose_rate, d_pose, d_pose_rate)
        .map(|(_, rate)| rate)
        .map_err(|e| e.to_string())
}

/// The input now (on its polynomial, if derivatives were set).
fn pose(s: &S, i: usize) -> f64 {
    s.pose()[i]
}
fn set_pose(s: &mut S, i: usize, v: f64) {
    s.set_measured(i, 0, v);
}
fn pose_rate(s: &S, i: usize) -> f64 {
    s.pose_rate()[i]
}
fn set_pose_rate(s: &mut S, i: usize, v: f64) {
    s.set_measured(6 + i, 0, v);
}
fn force(s: &S, i: usize) -> f64 {
    s.output(|o| o.force[i])
}
fn reference(s: &S, i: usize) -> f64 {
    s.output(|o| o.reference[i])
}
fn error_position(s: &S, _: usize) -> f64 {
    s.output(|o| o.error_position)
}
/// From the measured pose, with the controller's model of the legs.
fn stroke_margin(s: &S, _: usize) -> f64 {
    let m = s
        .model
        .as_ref()
        .map_or_else(|| s.model_params().mechanism, |c| c.mechanism.clone());
    let zero = Vector6::zeros();
    let legs = srspm::kinematics::legs(&m, &s.pose(), &zero, &zero);
    m.stroke.margin(&Vector6::from_fn(|i, _| legs[i].l))
}

#[rustfmt::skip]
const INPUTS: [Variable<S>; 12] = [
    input("pose.x", M, "Measured pose: platform centre x", pose, set_pose, 0),
    input("pose.y", M, "Measured pose: platform centre y", pose, set_pose, 1),
    input("pose.z", M, "Measured pose: platform centre z", pose, set_pose, 2),
    input("pose.c1", ONE, "Measured pose: Rodrigues parameter c1", pose, set_pose, 3),
    input("pose.c2", ONE, "Measured pose: Rodrigues parameter c2", pose, set_pose, 4),
    input("pose.c3", ONE, "Measured pose: Rodrigues parameter c3", pose, set_pose, 5),
    input("pose_rate.x", M_S, "Measured time derivative of the pose: platform centre x", pose_rate, set_pose_rate, 0),
    input("pose_rate.y", M_S, "Measured time derivative of the pose: platform centre y", pose_rate, set_pose_rate, 1),
    input("pose_rate.z", M_S, "Measured time derivative of the pose: platform centre z", pose_rate, set_pose_rate, 2),
    input("pose_rate.c1", PER_S, "Measured time derivative of the pose: Rodrigues parameter c1", pose_rate, set_pose_rate, 3),
    input("pose_rate.c2", PER_S, "Measured time derivative of the pose: Rodrigues parameter c2", pose_rate, set_pose_rate, 4),
    input("pose_rate.c3", PER_S, "Measured time derivative of the pose: Rodrigues parameter c3", pose_rate, set_pose_rate, 5),
];

/// The forces follow every measured value, the target and the wrench directly.
const ALL_INPUTS: Dependencies = Dependencies::On(&[
    "pose.x",
    "pose.y",
    "pose.z",
    "pose.c1",
    "pose.c2",
    "pose.c3",
    "pose_rate.x",
    "pose_rate.y",
    "pose_rate.z",
    "pose_rate.c1",
    "pose_rate.c2",
    "pose_rate.c3",
    "target.x",
    "target.y",
    "target.z",
    "target.c1",
    "target.c2",
    "target.c3",
    "target_rate.x",
    "target_rate.y",
    "target_rate.z",
    "target_rate.c1",
    "target_rate.c2",
    "target_rate.c3",
    "target_acc.x",
    "target_acc.y",
    "target_acc.z",
    "target_acc.c1",
    "target_acc.c2",
    "target_acc.c3",
    "payload.force.x",
    "payload.force.y",
    "payload.force.z",
    "payload.moment.x",
    "payload.moment.y",
    "payload.moment.z",
]);

#[rustfmt::skip]
const FORCES: [Variable<S>; 6] = [
    output("force[1]", N, "Commanded actuator force in leg 1, positive extending", force, 0).depends_on(ALL_INPUTS),
    output("force[2]", N, "Commanded actuator force in leg 2, positive extending", force, 1).depends_on(ALL_INPUTS),
    output("force[3]", N, "Commanded actuator force in leg 3, positive extending", force, 2).depends_on(ALL_INPUTS),
    output("force[4]", N, "Commanded actuator force in leg 4, positive extending", force, 3).depends_on(ALL_INPUTS),
    output("force[5]", N, "Commanded actuator force in leg 5, positive extending", force, 4).depends_on(ALL_INPUTS),
    output("force[6]", N, "Commanded actuator force in leg 6, positive extending", force, 5).depends_on(ALL_INPUTS),
];

#[rustfmt::skip]
const ERROR: Variable<S> = output(
    "error.position",
    M,
    "Tracking error |p - p_ref| of the measured pose",
    error_position,
    0,
)
.depends_on(Dependencies::On(&[
    "pose.x", "pose.y", "pose.z", "target.x", "target.y", "target.z",
]));

const PARTS: &[&[Variable<S>]] = &[
    &rows::mechanism::<S>(),
    &crate::coupling::stroke::<S>(),
    &rows::trajectory::<S>(),
    &rows::gains::<S>(),
    &[rows::force_limit::<S>()],
    &INPUTS,
    &FORCES,
    &loads::depending(rows::reference::<S>(reference), loads::TARGET_POSE),
    &[ERROR],
    &[crate::coupling::stroke_margin::<S>(
        stroke_margin,
        Dependencies::On(&[
            "pose.x", "pose.y", "pose.z", "pose.c1", "pose.c2", "pose.c3",
        ]),
    )],
    &loads::payload::<S>(),
    &[loads::source::<S>()],
    &loads::target::<S>(),
    &loads::wrench::<S>(&loads::MEASURED),
];

// A const, for the GUID computed from it at compile time; the rows live in the static below.
#[allow(clippy::large_const_arrays)]
const TABLE: [Variable<S>; fmi2::table_len(PARTS)] = fmi2::table(PARTS);
static VARIABLES: [Variable<S>; TABLE.len()] = TABLE;

impl Slave for StewartPlatformController {
    const MODEL_IDENTIFIER: &'static str = "StewartPlatformController";
    const GUID: &'static str = fmi2::guid!("StewartPlatformController", TABLE);
    const DESCRIPTION: &'static str = "Computed-torque trajectory-tracking controller for the semi-regular Stewart platform \
        (Anwar & Bandyopadhyay, eqs 18-23): cubic path, PD with feedback linearisation, six leg forces";
    const VERSION: &'static str = crate::VERSION;
    const AUTHOR: &'static str = crate::AUTHOR;
    const LICENSE: &'static str = crate::LICENSE;
    const DEFAULT_EXPERIMENT: Experiment = DEFAULT_EXPERIMENT;
    const UNITS: &'static [Unit] = UNITS;

    /// The measured pose and rate follow u + u̇ (t − t_c) + ü (t − t_c)² / 2 over a step.
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = interpolation::MAX_ORDER;
    /// dF/dt of `force[i]`.
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 1;

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    /// pose.* (element `index`) and pose_rate.* (6 + `index`) follow their polynomials. The target
    /// has its derivatives as inputs: a derivative of target.* sets target_rate.* (order 1) or
    /// target_acc.* (order 2), one of target_rate.* sets target_acc.*; the model takes no higher
    /// one, and holds the measured wrench over a step (docs/model.md, "External target").
    fn set_input_derivative(&mut self, vr: usize, order: i32, value: f64) {
        let v = &Self::variables()[vr];
        let base = match v.name.split('.').next() {
            Some("pose") => Some(0),
            Some("pose_rate") => Some(6),
            _ => None,
        };
        if let Some(base) = base {
            return self.set_measured(base + v.index, order as usize, value);
        }
        // Element `index` of x_d (0-5), ẋ_d (6-11) or ẍ_d (12-17): its derivative is 6·order on.
        let k = v.index + 6 * order as usize;
        if v.name.starts_with("target") && k < 18 {
            loads::set_target(self, k, value);
        }
    }

    /// A derivative of target.* or target_rate.* is the value of target_rate.* or target_acc.*,
    /// and passes that row's range.
    fn input_derivative_row(vr: usize, order: i32) -> Option<usize> {
        let v = &Self::variables()[vr];
        let k = v.index + 6 * usize::try_from(order).ok()?;
        let target = |w: &Variable<S>| w.name.starts_with("target") && w.index == k;
        (v.name.starts_with("target") && k < 18)
            .then(|| Self::variables().iter().position(target))
            .flatten()
    }

    fn input_derivative_refused(vr: usize, order: i32) -> Option<String> {
        let v = &Self::variables()[vr];
        match v.name.split('.').next() {
            Some("pose" | "pose_rate") => None,
            Some("target" | "target_rate") if v.index + 6 * (order as usize) < 18 => None,
            Some(name) if name.starts_with("target") => Some(format!(
                "the target follows its Taylor polynomial to target_acc; order {order} of {} \
                 is beyond it",
                v.name
            )),
            _ => Some(crate::plant::HELD_WRENCH.to_string()),
        }
    }

    /// dF/dt of `force[i]` along the inputs' derivatives as set ([`force_rate`]); the other outputs
    /// give none.
    fn output_derivative(&self, vr: usize, _order: i32) -> Result<f64, String> {
        let v = &Self::variables()[vr];
        if !v.name.starts_with("force[") {
            return Err(format!(
                "{} has no time derivative here: only force[1..6] provide them",
                v.name
            ));
        }
        let c = self.model.as_ref().ok_or("not initialized")?;
        let d = interpolation::derivative(&self.measured, self.time, 1);
        let (d_pose, d_pose_rate) = (d.fixed_rows::<6>(0).into(), d.fixed_rows::<6>(6).into());
        let rate = force_rate(
            c,
            self.time,
            &self.pose(),
            &self.pose_rate(),
            &d_pose,
            &d_pose_rate,
        )
        .map_err(|why| {
            format!(
                "no dF/dt at t = {} s: {why}",
                Num(self.start_time + self.time)
            )
        })?;
        Ok(rate[v.index])
    }

    fn new() -> Self {
        Self {
            params: Params::default(),
            measured: Input::held(Vector12::from_fn(|k, _| {
                if k < 6 {
                    paper_start()[k]
                } else {
                    0.0
                }
            })),
            start_time: 0.0,
            time: 0.0,
            model: None,
            out: OnceCell::new(),
            target: Target::default(),
        }
    }

    fn exit_initialization(
        &mut self,
        start_time: f64,
        _tolerance: Option<f64>,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        // The controller's own model and path must be valid, and the path is checked for
        // singularities as in the closed loop; the measured pose is checked when used.
        let model = self.controller()?;
        if self.target.follow {
            log.info("trajectory.source = 2: the target inputs are checked as they are used");
        } else {
            let report = singularity::check(&model.mechanism, &model.trajectory, PATH_SAMPLES)
                .map_err(|(t, e)| {
                    let why = format!("the path leaves the workspace at t = {} s: {e}", Num(t));
                    let e = ParamError::new(Param::End(None), why);
                    names::message(Self::variables(), self, Self::model_params, &e)
                })?;
            if report.is_clean() {
                log.info(&format!("planned path verified: {report}"));
            } else {
                log.warning(&format!("planned path: {report}"));
            }
            let m = &model.mechanism;
            if let Some(c) = m.stroke.check_path(m, &model.trajectory, PATH_SAMPLES) {
                log.warning(&format!("planned path: {c}"));
            }
        }
        self.model = Some(model);
        self.start_time = start_time;
        self.time = 0.0;
        self.out = OnceCell::new();
        Ok(())
    }

    /// The law must answer for the inputs held over the step, at its end (what a master reads
    /// next); if it cannot, the step is discarded with the law's message and the time stays.
    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), StepError> {
        let before = self.time;
        self.time = t + h - self.start_time;
        self.out = OnceCell::new();
        if let Err(e) = self.cached() {
            let e = e.clone();
            self.time = before;
            self.out = OnceCell::new();
            return Err(StepError::Discard(e));
        }
        Ok(())
    }

    /// Computed afresh on every read: a parameter set in initialization mode changes the law too.
    fn outputs(&mut self) -> Result<(), String> {
        self.out = OnceCell::new();
        self.cached().as_ref().map(|_| ()).map_err(Clone::clone)
    }

    /// The times must be finite; the inputs passed the layer's checks, and the law checks them
    /// again when the outputs are read.
    fn restored(&mut self) -> Result<(), String> {
        for (what, v) in [("start time", self.start_time), ("time", self.time)] {
            if !v.is_finite() {
                return Err(format!("the restored {what} {} is not finite", Num(v)));
            }
        }
        Ok(())
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        put_f64s(out, rows::save_parameters(Self::variables(), self));
        put_f64s(out, interpolation::save(&self.measured));
        loads::save_target(out, &self.target);
        put_f64s(out, self.params.mechanism.wrench.iter().copied());
        put_f64s(
            out,
            [
                self.start_time,
                self.time,
                f64::from(u8::from(self.model.is_some())),
            ],
        );
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let (mut s, mut saved) = Saved::open::<Self>(bytes)?;
        s.measured = interpolation::load(|what| saved.next(what))?;
        s.target = loads::load_target(&mut saved, s.target.follow)?;
        s.params.mechanism.wrench = saved.vector6("the wrench")?;
        s.start_time = saved.next("the start time")?;
        s.time = saved.next("the time")?;
        if saved.next("the initialization flag")? != 0.0 {
            // The parameters as initialization checked them; the target since is checked where
            // the law uses it (one set unreachable is refused there, and stays in the state).
            let mut without = s.clone();
            without.target.follow = false;
            let mut model = without.controller()?;
            model.trajectory.target = s.target.input();
            s.model = Some(model);
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `force_rate` against a plain central difference of the law along the same line (step 1e-5:
    /// O(h²) plus rounding, about 1e-8 relative), at a time inside the path, off the path's pose.
    #[test]
    fn force_rate_is_the_derivative_along_the_inputs_and_time() {
        let p = Params::default();
        let c = Controller::new(p.mechanism, p.trajectory, p.control).unwrap();
        let t = 0.3;
        let pose = paper_start() + Vector6::new(0.002, -0.001, 0.003, 0.01, -0.02, 0.015);
        let rate = Vector6::new(0.01, 0.02, -0.03, 0.1, 0.05, -0.08);
        let (d_pose, d_rate) = (rate, Vector6::new(0.3, -0.2, 0.5, 1.0, -0.7, 0.4));
        let f = |s: f64| -> Vector6<f64> {
            let f = c.forces(t + s, &(pose + s * d_pose), &(rate + s * d_rate));
            f.unwrap().fixed_rows::<6>(0).into()
        };
        let h = 1e-5;
        let central = (f(h) - f(-h)) / (2.0 * h);
        let got = force_rate(&c, t, &pose, &rate, &d_pose, &d_rate).unwrap();
        assert!(
            (got - central).norm() <= 1e-7 * central.norm(),
            "{got} vs {central}"
        );
        assert!(central.norm() > 1e3, "the forces do change: {central}");
    }
}
