//! StewartPlatform.fmu: the closed loop (trajectory → computed-torque controller → platform dynamics).

use crate::coupling;
use crate::exchange::{self, Derivative};
use crate::loads::{self, HasLoads, HasWrench, Target};
use crate::names;
use crate::rows::{self, output, param, Offset, Saved, M, N, ONE, RAD};
use crate::{has_params, put_f64s, DEFAULT_EXPERIMENT, UNITS};
use fmi2::{
    Dependencies, EventUpdate, Experiment, Log, ModelExchange, ModelExchangeFns, Slave, StepError,
    Unit, Variable,
};
use nalgebra::Vector6;
use srspm::sim::{ClosedLoop, InputChange, Outputs, Params, SimError};
use std::cell::OnceCell;

/// The FMU's instance data: parameters as set, and the running loop after initialization.
#[derive(Clone, Debug)]
pub struct StewartPlatform {
    params: Params,
    start_time: f64,
    run: Option<ClosedLoop>,
    /// The outputs at the current state, computed when first asked for.
    out: OnceCell<Outputs>,
    /// ẏ at the current state, computed when first asked for.
    derivative: Derivative,
    /// The saturation warning has been logged.
    saturation_logged: bool,
    /// The target inputs (docs/model.md, "External target").
    target: Target,
    /// The target as set at initialization, where the loop started from.
    started: Target,
    /// Why the running loop refused the inputs as last set: until they change, no outputs, no
    /// derivatives and no step.
    input_error: Option<SimError>,
}

type S = StewartPlatform;

has_params!(StewartPlatform);

impl HasWrench for StewartPlatform {
    fn loads_changed(&mut self) {
        self.changed();
        self.input_error = self.hand_on().err();
    }
}

impl HasLoads for StewartPlatform {
    fn target(&self) -> &Target {
        &self.target
    }
    fn target_mut(&mut self) -> &mut Target {
        &mut self.target
    }
    fn now(&self) -> f64 {
        self.run.as_ref().map_or(0.0, ClosedLoop::time)
    }
}

fn pose(s: &S, i: usize) -> f64 {
    s.out().pose[i]
}
fn reference(s: &S, i: usize) -> f64 {
    s.out().reference[i]
}
fn leg_length(s: &S, i: usize) -> f64 {
    s.out().leg_length[i]
}
fn leg_force(s: &S, i: usize) -> f64 {
    s.out().leg_force[i]
}
fn error_position(s: &S, _: usize) -> f64 {
    s.out().error_position
}
fn error_orientation(s: &S, _: usize) -> f64 {
    s.out().error_orientation
}
fn error_p1_x(s: &S, _: usize) -> f64 {
    s.out().error_p1_x
}
fn effort_passive(s: &S, _: usize) -> f64 {
    s.out().effort_passive
}
fn pose_rate(s: &S, i: usize) -> f64 {
    s.run
        .as_ref()
        .map_or(s.params.initial_rate[i], |run| run.pose().1[i])
}
/// NaN where there is none: `outputs` refuses it first.
fn pose_acc(s: &S, i: usize) -> f64 {
    s.derivative().as_ref().map_or(f64::NAN, |d| d[6 + i])
}
fn cue(s: &S, i: usize) -> f64 {
    let o = s.out();
    let x_dot = Vector6::from_fn(|k, _| pose_rate(s, k));
    let x_ddot = Vector6::from_fn(|k, _| pose_acc(s, k));
    coupling::cue(&s.params, &o.pose, &x_dot, &x_ddot, i)
}
fn stroke_margin(s: &S, _: usize) -> f64 {
    s.out().stroke_margin
}
fn condition(s: &S, _: usize) -> f64 {
    rows::shown_condition(s.out().jacobian_condition)
}
fn residual(s: &S, _: usize) -> f64 {
    s.out().constraint_residual
}

#[rustfmt::skip]
const OWN: [Variable<S>; 6] = [
    param::<S, Offset>("initial.offset.x", M, "Actual pose at t = 0 minus the path's start: x", 0),
    param::<S, Offset>("initial.offset.y", M, "Actual pose at t = 0 minus the path's start: y", 1),
    param::<S, Offset>("initial.offset.z", M, "Actual pose at t = 0 minus the path's start: z", 2),
    param::<S, Offset>("initial.offset.c1", ONE, "Actual pose at t = 0 minus the path's start: c1", 3),
    param::<S, Offset>("initial.offset.c2", ONE, "Actual pose at t = 0 minus the path's start: c2", 4),
    param::<S, Offset>("initial.offset.c3", ONE, "Actual pose at t = 0 minus the path's start: c3", 5),
];

#[rustfmt::skip]
const CONTROL: [Variable<S>; 4] = [
    rows::mode::<S>(),
    rows::formulation::<S>(),
    rows::force_limit::<S>(),
    rows::sample_period::<S>(),
];

#[rustfmt::skip]
const FORCES: [Variable<S>; 6] = [
    output("leg[1].force", N, "Actuator force in leg 1, positive extending", leg_force, 0),
    output("leg[2].force", N, "Actuator force in leg 2, positive extending", leg_force, 1),
    output("leg[3].force", N, "Actuator force in leg 3, positive extending", leg_force, 2),
    output("leg[4].force", N, "Actuator force in leg 4, positive extending", leg_force, 3),
    output("leg[5].force", N, "Actuator force in leg 5, positive extending", leg_force, 4),
    output("leg[6].force", N, "Actuator force in leg 6, positive extending", leg_force, 5),
];

#[rustfmt::skip]
const ERRORS: [Variable<S>; 4] = [
    output("error.position", M, "Tracking error |p - p_ref|", error_position, 0),
    output("error.orientation", RAD, "Rotation angle of R_ref^T R", error_orientation, 0),
    output("error.p1_x", M, "x error of leg 1's top joint (the paper's Fig. 4d)", error_p1_x, 0),
    output("effort.passive", ONE, "Norm of the generalized force on the 12 passive U-joint coordinates (N.m; zero in actuated mode)", effort_passive, 0),
];

const PARTS: &[&[Variable<S>]] = &[
    &rows::mechanism::<S>(),
    &coupling::stroke::<S>(),
    &coupling::mrp::<S>(),
    &rows::trajectory::<S>(),
    &OWN,
    &rows::gains::<S>(),
    &CONTROL,
    &rows::pose::<S>(pose),
    &loads::depending(rows::reference::<S>(reference), loads::TARGET_POSE),
    &rows::leg_length::<S>(leg_length),
    &loads::depending(FORCES, Dependencies::All),
    &loads::depending(ERRORS, Dependencies::All),
    &rows::condition_and_residual::<S>(condition, residual),
    &rows::pose_rate::<S>(pose_rate),
    &rows::pose_acc::<S>(pose_acc),
    &[coupling::stroke_margin::<S>(
        stroke_margin,
        Dependencies::None,
    )],
    &coupling::cues::<S>(cue),
    &loads::payload::<S>(),
    &[loads::source::<S>()],
    &loads::control_model::<S>(),
    &loads::target::<S>(),
    &loads::wrench::<S>(&loads::ACTING),
];

// A const, for the GUID computed from it at compile time; the rows live in the static below.
#[allow(clippy::large_const_arrays)]
const TABLE: [Variable<S>; fmi2::table_len(PARTS)] = fmi2::table(PARTS);
static VARIABLES: [Variable<S>; TABLE.len()] = TABLE;

impl StewartPlatform {
    crate::run_state!(ClosedLoop, Outputs, start);

    /// The loop the parameters and inputs as set start; the error names the parameter.
    fn start(&self) -> Result<ClosedLoop, String> {
        let model = |s: &Self| s.model_params();
        ClosedLoop::new(self.model_params())
            .map_err(|e| names::message(Self::variables(), self, model, &e))
    }

    fn derivative(&self) -> &Result<[f64; 12], String> {
        if let Some(e) = self.refusal() {
            return self.derivative.get_or_init(|| Err(e));
        }
        exchange::derivative(&self.derivative, || {
            self.running()?.pose_derivative().map_err(|e| e.to_string())
        })
    }

    /// Why the inputs as set are refused, at the time now; the message names the inputs.
    fn refusal(&self) -> Option<String> {
        let mut e = self.input_error.clone()?;
        if let SimError::Target { time, .. } | SimError::Input { time, .. } = &mut e {
            *time = self.now() + self.start_time;
        }
        Some(loads::target_message(Self::variables(), self, &e))
    }

    /// Hands the target and the wrench as set on to the running loop; a refusal keeps the loop's.
    fn hand_on(&mut self) -> Result<(), SimError> {
        let Some(run) = self.run.as_mut() else {
            return Ok(());
        };
        run.set_wrench(&self.params.mechanism.wrench)?;
        match self.target.input() {
            Some(target) => run.set_target_input(target),
            None => Ok(()),
        }
    }

    /// The running loop (after initialization).
    pub fn closed_loop(&self) -> Option<&ClosedLoop> {
        self.run.as_ref()
    }
}

impl Slave for StewartPlatform {
    const MODEL_IDENTIFIER: &'static str = "StewartPlatform";
    const GUID: &'static str = fmi2::guid!("StewartPlatform", TABLE);
    const DESCRIPTION: &'static str = "Semi-regular Stewart platform under computed-torque trajectory tracking \
        (Anwar & Bandyopadhyay): cubic path, PD with feedback linearisation, constrained-Lagrangian or reduced dynamics";
    const VERSION: &'static str = crate::VERSION;
    const AUTHOR: &'static str = crate::AUTHOR;
    const LICENSE: &'static str = crate::LICENSE;
    const DEFAULT_EXPERIMENT: Experiment = DEFAULT_EXPERIMENT;
    const UNITS: &'static [Unit] = UNITS;
    const MODEL_EXCHANGE: Option<ModelExchangeFns<Self>> = Some(ModelExchangeFns::of());

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    /// Cheap: no model is built until fmi2ExitInitializationMode.
    fn new() -> Self {
        Self {
            params: Params::default(),
            start_time: 0.0,
            run: None,
            out: OnceCell::new(),
            derivative: OnceCell::new(),
            saturation_logged: false,
            target: Target::default(),
            started: Target::default(),
            input_error: None,
        }
    }

    fn exit_initialization(
        &mut self,
        start_time: f64,
        tolerance: Option<f64>,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        if let Some(tol) = tolerance {
            self.params.tolerance = tol;
        }
        let model = |s: &Self| s.model_params();
        let named = |e| names::message(Self::variables(), self, model, &e);
        let run = self.start()?;
        if self.target.follow {
            log.info("trajectory.source = 2: the target inputs are checked as they are set");
        } else {
            let report = run.check_path().map_err(named)?;
            if report.is_clean() {
                log.info(&format!("planned path verified: {report}"));
            } else {
                log.warning(&format!("planned path: {report}"));
            }
            if let Some(c) = run.check_stroke() {
                log.warning(&format!("planned path: {c}; the run will stop there"));
            }
        }
        self.changed();
        self.start_time = start_time;
        self.run = Some(run);
        self.started = self.target;
        self.saturation_logged = false;
        self.input_error = None;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), StepError> {
        if self.run.is_none() {
            return Err(StepError::Error("not initialized".into()));
        }
        if let Some(e) = self.refusal() {
            return Err(StepError::Discard(e));
        }
        let start = self.start_time;
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| StepError::Error("not initialized".into()))?;
        let result = run.advance(t + h - start).map_err(|e| match e {
            e @ srspm::sim::SimError::Target { .. } => {
                loads::target_message(Self::variables(), self, &e)
            }
            e => e.to_string(),
        });
        self.changed();
        let limit = self.params.control.force_limit;
        if limit > 0.0 && !self.saturation_logged && self.out().leg_force.amax() >= limit {
            self.saturation_logged = true;
            log.warning(&format!(
                "control.force_limit = {limit} N saturates the leg forces at t = {:.6} s: the platform no longer \
                 follows the path exactly (error.orientation = {:.3e} rad)",
                t + h,
                self.out().error_orientation
            ));
        }
        result.map_err(StepError::Discard)
    }

    /// Refused while the inputs as set are (naming them), and wherever an output is not finite.
    fn outputs(&mut self) -> Result<(), String> {
        match self.refusal() {
            Some(e) => Err(e),
            None => self.checked_outputs(),
        }
    }

    /// Every parameter through the table, then the loop's dynamic state.
    fn serialize(&self, out: &mut Vec<u8>) {
        put_f64s(out, rows::save_parameters(Self::variables(), self));
        put_f64s(
            out,
            [
                self.params.tolerance,
                self.start_time,
                f64::from(u8::from(self.saturation_logged)),
            ],
        );
        for t in [&self.target, &self.started] {
            loads::save_target(out, t);
        }
        put_f64s(out, self.params.mechanism.wrench.iter().copied());
        if let Some(run) = &self.run {
            put_f64s(out, run.save());
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let (mut s, mut saved) = Saved::open::<Self>(bytes)?;
        s.params.tolerance = saved.next("the tolerance")?;
        s.start_time = saved.next("the start time")?;
        s.saturation_logged = saved.next("the saturation flag")? != 0.0;
        let follow = s.target.follow;
        for t in [&mut s.target, &mut s.started] {
            *t = loads::load_target(&mut saved, follow)?;
        }
        s.params.mechanism.wrench = saved.vector6("the wrench")?;
        let rest = saved.rest()?;
        if !rest.is_empty() {
            // The loop as it started (its initial pose and det J's sign), then its saved state,
            // the target it follows included.
            let started = Self {
                target: s.started,
                ..s.clone()
            };
            let mut run = started.start()?;
            run.load(&rest)?;
            s.changed();
            s.run = Some(run);
            // Inputs the loop refused stay refused.
            let handed = s.run.as_ref().is_some_and(|r| {
                r.target() == s.target.input()
                    && r.params().mechanism.wrench == s.params.mechanism.wrench
            });
            if !handed {
                s.input_error = s.hand_on().err();
            }
        }
        Ok(s)
    }
}

/// Model Exchange: the importer integrates the 12 states (x, ẋ) of the reduced formulation; the
/// sampled controller updates at time events, and the continuous law's forces jump at one (the
/// path's end); det J changing sign, and a leg reaching a limit (the stroke margin, the velocity
/// margin), are state events.
impl ModelExchange for StewartPlatform {
    const EVENT_INDICATORS: usize = 3;

    crate::model_exchange_states!();

    fn next_time_event(&self) -> Option<f64> {
        Some(self.run.as_ref()?.next_event()? + self.start_time)
    }

    /// A due sample is taken; past a singularity of the unbounded actuated law, or with a leg
    /// outside its limits, the run stops.
    fn event_update(&mut self, log: &mut dyn Log) -> Result<EventUpdate, String> {
        let start = self.start_time;
        let run = self.run_mut()?;
        run.sample_if_due().map_err(|e| e.to_string())?;
        let error = run.singularity().or_else(|| run.stroke());
        Ok(exchange::stop_if(error, run.time() + start, log))
    }

    /// The state and the input parts (the target, the wrench), exactly: one pass in dual numbers
    /// through the closed loop's right-hand side; in Initialization Mode of the values set.
    fn directional_derivative(
        &self,
        dx: &[f64],
        du: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let change = self.input_change(du)?;
        let run = self.running()?;
        let d = srspm_derivatives::closed_loop(&run, dx, &change).map_err(|e| e.to_string())?;
        exchange::copy(out, &d)
    }

    /// Every output's, exactly: the dual parts of the same pass.
    fn output_directional(
        &self,
        outputs: &[usize],
        dx: &[f64],
        du: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let change = self.input_change(du)?;
        let run = self.running()?;
        let changes =
            srspm_derivatives::closed_loop_outputs(&run, dx, &change).map_err(|e| e.to_string())?;
        exchange::output_changes(Self::variables(), &changes, outputs, out)
    }
}

impl StewartPlatform {
    /// The Real inputs' change, in table order: the target's pose, rate and acceleration, the
    /// wrench; refused where the inputs as set are.
    fn input_change(&self, du: &[f64]) -> Result<InputChange, String> {
        if let Some(e) = self.refusal() {
            return Err(e);
        }
        input_change(du)
    }
}

fn input_change(du: &[f64]) -> Result<InputChange, String> {
    let mut change = InputChange::default();
    if du.iter().any(|v| *v != 0.0) {
        if du.len() != 24 {
            return Err(format!("24 input changes expected, {} given", du.len()));
        }
        let part = |k: usize| Vector6::from_column_slice(&du[6 * k..6 * k + 6]);
        change.target = [part(0), part(1), part(2)];
        change.wrench = part(3);
    }
    Ok(change)
}
