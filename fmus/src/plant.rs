//! StewartPlatformPlant.fmu: the platform alone, moved by six actuator forces held over each step, or
//! following the polynomial of fmi2SetRealInputDerivatives (`crate::interpolation`).

use crate::coupling;
use crate::exchange::{self, Derivative};
use crate::interpolation;
use crate::loads::{self, HasWrench};
use crate::names;
use crate::rows::{
    self, input, output, param, HasParams, Path, Rate, Saved, M, M_S, N, ONE, PER_S,
};
use crate::{has_params, inputs_text, put_f64s, DEFAULT_EXPERIMENT, UNITS};
use fmi2::{
    Dependencies, EventUpdate, Experiment, Log, ModelExchange, ModelExchangeFns, Slave, StepError,
    Unit, Variable,
};
use nalgebra::Vector6;
use srspm::params::limits;
use srspm::sim::{Input, InputChange, OpenLoop, Params, PlantOutputs, PlantParams};
use std::cell::OnceCell;

/// Instance data: parameters (the initial pose lives in `params.trajectory.start`), the forces as
/// last set (a polynomial in the plant's time since the start), and the plant after initialization.
#[derive(Clone, Debug)]
pub struct StewartPlatformPlant {
    params: Params,
    forces: Input<6>,
    start_time: f64,
    run: Option<OpenLoop>,
    /// The outputs at the current state, computed when first asked for.
    out: OnceCell<PlantOutputs>,
    /// ẏ at the current state and forces, computed when first asked for.
    derivative: Derivative,
}

type S = StewartPlatformPlant;

has_params!(StewartPlatformPlant);

impl HasWrench for StewartPlatformPlant {
    /// The wrench reaches the running plant at once, as the forces do.
    fn loads_changed(&mut self) {
        self.changed();
        let w = self.params.mechanism.wrench;
        if let Some(run) = &mut self.run {
            // The layer has checked `w` against the rows' range, which is the model's.
            let _ = run.set_wrench(&w);
        }
    }
}

/// The force now (on its polynomial, if derivatives were set).
fn force(s: &S, i: usize) -> f64 {
    s.forces.at(s.now())[i]
}
/// The forces reach the running plant at once: in Model Exchange they enter the derivatives.
fn set_force(s: &mut S, i: usize, v: f64) {
    s.set_forces(i, 0, v);
}
/// NaN where there is none: `outputs` refuses it first.
fn pose_acc(s: &S, i: usize) -> f64 {
    s.derivative().as_ref().map_or(f64::NAN, |d| d[6 + i])
}
fn pose(s: &S, i: usize) -> f64 {
    s.out().pose[i]
}
fn pose_rate(s: &S, i: usize) -> f64 {
    s.out().pose_rate[i]
}
fn leg_length(s: &S, i: usize) -> f64 {
    s.out().leg_length[i]
}
fn leg_velocity(s: &S, i: usize) -> f64 {
    s.out().leg_velocity[i]
}
fn cue(s: &S, i: usize) -> f64 {
    let o = s.out();
    let x_ddot = Vector6::from_fn(|k, _| pose_acc(s, k));
    coupling::cue(&s.params, &o.pose, &o.pose_rate, &x_ddot, i)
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
/// Why the wrench inputs take no derivatives: the model holds the wrench over a step.
pub(crate) const HELD_WRENCH: &str =
    "the wrench (payload.force.*, payload.moment.*) is held over a step";

const INITIAL: [Variable<S>; 12] = [
    param::<S, Path>("initial.x", M, "Initial pose: platform centre x", 0),
    param::<S, Path>("initial.y", M, "Initial pose: platform centre y", 1),
    param::<S, Path>("initial.z", M, "Initial pose: platform centre z", 2),
    param::<S, Path>("initial.c1", ONE, "Initial pose: Rodrigues parameter c1", 3),
    param::<S, Path>("initial.c2", ONE, "Initial pose: Rodrigues parameter c2", 4),
    param::<S, Path>("initial.c3", ONE, "Initial pose: Rodrigues parameter c3", 5),
    param::<S, Rate>(
        "initial.rate.x",
        M_S,
        "Initial rate of the platform centre x",
        0,
    ),
    param::<S, Rate>(
        "initial.rate.y",
        M_S,
        "Initial rate of the platform centre y",
        1,
    ),
    param::<S, Rate>(
        "initial.rate.z",
        M_S,
        "Initial rate of the platform centre z",
        2,
    ),
    param::<S, Rate>("initial.rate.c1", PER_S, "Initial rate of c1", 3),
    param::<S, Rate>("initial.rate.c2", PER_S, "Initial rate of c2", 4),
    param::<S, Rate>("initial.rate.c3", PER_S, "Initial rate of c3", 5),
];

/// A leg force input, within ±`limits::FORCE` (the wrench's range and the force limit's ceiling).
const fn force_row(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
    get: fn(&S, usize) -> f64,
    set: fn(&mut S, usize, f64),
    index: usize,
) -> Variable<S> {
    input(name, unit, description, get, set, index)
        .min(-limits::FORCE)
        .max(limits::FORCE)
}

#[rustfmt::skip]
const FORCES: [Variable<S>; 6] = [
    force_row("force[1]", N, "Actuator force in leg 1, positive extending, held over the step (or on its derivatives)", force, set_force, 0),
    force_row("force[2]", N, "Actuator force in leg 2, positive extending, held over the step (or on its derivatives)", force, set_force, 1),
    force_row("force[3]", N, "Actuator force in leg 3, positive extending, held over the step (or on its derivatives)", force, set_force, 2),
    force_row("force[4]", N, "Actuator force in leg 4, positive extending, held over the step (or on its derivatives)", force, set_force, 3),
    force_row("force[5]", N, "Actuator force in leg 5, positive extending, held over the step (or on its derivatives)", force, set_force, 4),
    force_row("force[6]", N, "Actuator force in leg 6, positive extending, held over the step (or on its derivatives)", force, set_force, 5),
];

// The forces act through the dynamics only: no output but `pose_acc.*` depends directly on them.
#[rustfmt::skip]
const VELOCITIES: [Variable<S>; 6] = [
    output("leg[1].velocity", M_S, "Extension rate of leg 1", leg_velocity, 0),
    output("leg[2].velocity", M_S, "Extension rate of leg 2", leg_velocity, 1),
    output("leg[3].velocity", M_S, "Extension rate of leg 3", leg_velocity, 2),
    output("leg[4].velocity", M_S, "Extension rate of leg 4", leg_velocity, 3),
    output("leg[5].velocity", M_S, "Extension rate of leg 5", leg_velocity, 4),
    output("leg[6].velocity", M_S, "Extension rate of leg 6", leg_velocity, 5),
];

const PARTS: &[&[Variable<S>]] = &[
    &rows::mechanism::<S>(),
    &coupling::stroke::<S>(),
    &coupling::mrp::<S>(),
    &[rows::formulation::<S>()],
    &INITIAL,
    &FORCES,
    &rows::pose::<S>(pose),
    &rows::pose_rate::<S>(pose_rate),
    &rows::leg_length::<S>(leg_length),
    &VELOCITIES,
    &rows::condition_and_residual::<S>(condition, residual),
    &rows::pose_acc::<S>(pose_acc),
    &[coupling::stroke_margin::<S>(
        stroke_margin,
        Dependencies::None,
    )],
    &coupling::cues::<S>(cue),
    &loads::payload::<S>(),
    &loads::wrench::<S>(&loads::ACTING),
];

// A const, for the GUID computed from it at compile time; the rows live in the static below.
#[allow(clippy::large_const_arrays)]
const TABLE: [Variable<S>; fmi2::table_len(PARTS)] = fmi2::table(PARTS);
static VARIABLES: [Variable<S>; TABLE.len()] = TABLE;

impl StewartPlatformPlant {
    crate::run_state!(OpenLoop, PlantOutputs, start);

    /// The plant the parameters and inputs as set start; the error names the parameter.
    fn start(&self) -> Result<OpenLoop, String> {
        let mut run = OpenLoop::new(self.plant_params())
            .map_err(|e| names::message(Self::variables(), self, Self::plant_params, &e))?;
        run.set_input(&self.forces)
            .and_then(|()| run.set_wrench(&self.params.mechanism.wrench))
            .map_err(|e| e.to_string())?;
        Ok(run)
    }

    /// The plant's parameters: its initial pose is kept in `params.trajectory.start`.
    pub fn plant_params(&self) -> PlantParams {
        let p = self.prepared_params();
        PlantParams {
            mechanism: p.mechanism,
            initial_pose: p.trajectory.start,
            initial_rate: p.initial_rate,
            formulation: p.formulation,
            tolerance: p.tolerance,
            mrp: p.mrp,
        }
    }

    fn derivative(&self) -> &Result<[f64; 12], String> {
        exchange::derivative(&self.derivative, || {
            self.running()?.pose_derivative().map_err(|e| e.to_string())
        })
    }

    /// The plant's time since the start (0 before initialization).
    fn now(&self) -> f64 {
        self.run.as_ref().map_or(0.0, OpenLoop::time)
    }

    /// The forces on their polynomial within their rows' range up to `t_end` (at its ends and at
    /// its extremum): else the message names the force and its derivatives.
    fn forces_within(&self, t_end: f64) -> Result<(), String> {
        let Some((t_c, rate, acc)) = self.forces.derivatives else {
            return Ok(());
        };
        let now = self.now();
        for (i, v) in FORCES.iter().enumerate() {
            let vertex = (acc[i] != 0.0).then(|| t_c - rate[i] / acc[i]);
            let times = [
                Some(now),
                Some(t_end),
                vertex.filter(|t| (now..=t_end).contains(t)),
            ];
            for time in times.into_iter().flatten() {
                let f = self.forces.at(time)[i];
                if let Err(e) = v.check(f) {
                    return Err(format!(
                        "{} on its derivatives (order 1 = {} N/s, order 2 = {} N/s2 from t = {} s, \
                         set by fmi2SetRealInputDerivatives) is {} N at t = {} s: {e}",
                        v.name,
                        fmi2::Num(rate[i]),
                        fmi2::Num(acc[i]),
                        fmi2::Num(t_c + self.start_time),
                        fmi2::Num(f),
                        fmi2::Num(time + self.start_time),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Coefficient `order` of force `i` (see `interpolation::set`), at once in the running plant.
    fn set_forces(&mut self, i: usize, order: usize, v: f64) {
        let now = self.now();
        interpolation::set(&mut self.forces, now, i, order, v);
        self.changed();
        if let Some(run) = &mut self.run {
            // The layer has checked `v` finite, so this cannot fail; a failure keeps the old forces.
            let _ = run.set_input(&self.forces);
        }
    }
}

impl Slave for StewartPlatformPlant {
    const MODEL_IDENTIFIER: &'static str = "StewartPlatformPlant";
    const GUID: &'static str = fmi2::guid!("StewartPlatformPlant", TABLE);
    const DESCRIPTION: &'static str =
        "Semi-regular Stewart platform (Anwar & Bandyopadhyay) driven by six leg forces: \
        the paper's constrained-Lagrangian 18-coordinate dynamics or the reduced 6-coordinate form";
    const VERSION: &'static str = crate::VERSION;
    const AUTHOR: &'static str = crate::AUTHOR;
    const LICENSE: &'static str = crate::LICENSE;
    const DEFAULT_EXPERIMENT: Experiment = DEFAULT_EXPERIMENT;
    const UNITS: &'static [Unit] = UNITS;
    const MODEL_EXCHANGE: Option<ModelExchangeFns<Self>> = Some(ModelExchangeFns::of());

    /// The forces follow u + u̇ (t − t_c) + ü (t − t_c)² / 2 over a step.
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = interpolation::MAX_ORDER;
    /// pose.*: order 1 is pose_rate.*, order 2 pose_acc.*; pose_rate.*: order 1 is pose_acc.*.
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 2;

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    /// The forces, element `index` of their row, follow their polynomials; the external wrench is
    /// held over a step (docs/model.md, "Payload and wrench").
    fn set_input_derivative(&mut self, vr: usize, order: i32, value: f64) {
        let v = &Self::variables()[vr];
        if v.name.starts_with("force[") {
            self.set_forces(v.index, order as usize, value);
        }
    }

    fn input_derivative_refused(vr: usize, _order: i32) -> Option<String> {
        let v = &Self::variables()[vr];
        (!v.name.starts_with("force[")).then(|| HELD_WRENCH.to_string())
    }

    /// The exact time derivatives of the pose and its rate: the state's own ẋ and the dynamics' ẍ
    /// (under the forces as they are now). The jerk (order 2 of pose_rate.*) is not provided.
    fn output_derivative(&self, vr: usize, order: i32) -> Result<f64, String> {
        let v = &Self::variables()[vr];
        let i = v.index;
        let acceleration = || match self.derivative() {
            Ok(d) => Ok(d[6 + i]),
            Err(e) => Err(format!("no pose_acc at this state: {e}")),
        };
        match (v.name.split('.').next(), order) {
            (Some("pose"), 1) => Ok(self.out().pose_rate[i]),
            (Some("pose"), 2) | (Some("pose_rate"), 1) => acceleration(),
            (Some("pose_rate"), _) => Err(format!(
                "order {order} of {} (the jerk) is not provided; order 1 is pose_acc",
                v.name
            )),
            _ => Err(format!(
                "{} has no time derivative here: only pose.* and pose_rate.* provide them",
                v.name
            )),
        }
    }

    /// Cheap: no model is built until fmi2ExitInitializationMode.
    fn new() -> Self {
        Self {
            params: Params::default(),
            forces: Input::held(Vector6::zeros()),
            start_time: 0.0,
            run: None,
            out: OnceCell::new(),
            derivative: OnceCell::new(),
        }
    }

    fn exit_initialization(
        &mut self,
        start_time: f64,
        tolerance: Option<f64>,
        _log: &mut dyn Log,
    ) -> Result<(), String> {
        if let Some(tol) = tolerance {
            self.params.tolerance = tol;
        }
        let run = self.start()?;
        self.changed();
        self.start_time = start_time;
        self.run = Some(run);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), StepError> {
        self.forces_within(t + h - self.start_time)
            .map_err(StepError::Discard)?;
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| StepError::Error("not initialized".into()))?;
        let result = run
            .set_input(&self.forces)
            .and_then(|()| run.advance(t + h - self.start_time));
        self.changed();
        // The message names what the plant was given: the forces are the likely cause.
        result.map_err(|e| {
            StepError::Discard(format!(
                "{e} (inputs {})",
                inputs_text(Self::variables(), self)
            ))
        })
    }

    /// Refused wherever an output is not finite, naming it.
    fn outputs(&mut self) -> Result<(), String> {
        self.checked_outputs()
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        put_f64s(out, rows::save_parameters(Self::variables(), self));
        put_f64s(out, interpolation::save(&self.forces));
        put_f64s(out, [self.params.tolerance, self.start_time]);
        put_f64s(out, self.params.mechanism.wrench.iter().copied());
        if let Some(run) = &self.run {
            put_f64s(out, run.save());
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let (mut s, mut saved) = Saved::open::<Self>(bytes)?;
        s.forces = interpolation::load(|what| saved.next(what))?;
        s.params.tolerance = saved.next("the tolerance")?;
        s.start_time = saved.next("the start time")?;
        s.params.mechanism.wrench = saved.vector6("the wrench")?;
        let rest = saved.rest()?;
        if !rest.is_empty() {
            let mut run = OpenLoop::new(s.plant_params())
                .map_err(|e| names::message(Self::variables(), &s, Self::plant_params, &e))?;
            run.load(&rest)?;
            s.changed();
            s.run = Some(run);
        }
        Ok(s)
    }
}

/// Model Exchange: the importer integrates the 12 states (x, ẋ); the forces enter the derivatives
/// directly; det J changing sign is a state event (the plant goes on: no controller to stop), and a
/// leg reaching a limit (the stroke margin, the velocity margin) is one that stops the run.
impl ModelExchange for StewartPlatformPlant {
    const EVENT_INDICATORS: usize = 3;

    crate::model_exchange_states!();

    fn next_time_event(&self) -> Option<f64> {
        None
    }

    /// A leg outside its limits stops the run.
    fn event_update(&mut self, log: &mut dyn Log) -> Result<EventUpdate, String> {
        let start = self.start_time;
        let run = self.run_mut()?;
        let error = run.stroke();
        Ok(exchange::stop_if(error, run.time() + start, log))
    }

    /// The state and the input parts (the leg forces, the wrench), exactly: one pass in dual
    /// numbers; in Initialization Mode of the values set.
    fn directional_derivative(
        &self,
        dx: &[f64],
        du: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let change = input_change(du)?;
        let run = self.running()?;
        let d = srspm_derivatives::open_loop(&run, dx, &change).map_err(|e| e.to_string())?;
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
        let change = input_change(du)?;
        let run = self.running()?;
        let changes =
            srspm_derivatives::open_loop_outputs(&run, dx, &change).map_err(|e| e.to_string())?;
        exchange::output_changes(Self::variables(), &changes, outputs, out)
    }
}

/// The Real inputs' change, in table order: the leg forces, the wrench.
fn input_change(du: &[f64]) -> Result<InputChange, String> {
    if du.len() != 12 {
        return Err(format!("12 input changes expected, {} given", du.len()));
    }
    Ok(InputChange {
        forces: Vector6::from_column_slice(&du[..6]),
        wrench: Vector6::from_column_slice(&du[6..]),
        ..InputChange::default()
    })
}
