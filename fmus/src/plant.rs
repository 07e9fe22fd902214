//! StewartPlatformPlant.fmu: the platform alone, moved by six actuator forces held over each step.

use crate::names;
use crate::rows::{
    self, input, output, param, HasParams, Path, Rate, Saved, M, M_S, N, ONE, PER_S,
};
use crate::{has_params, inputs_text, put_f64s, DEFAULT_EXPERIMENT, UNITS};
use fmi2::{Experiment, Log, Slave, StepError, Unit, Variable};
use nalgebra::Vector6;
use srspm::sim::{OpenLoop, Params, PlantOutputs, PlantParams};
use std::cell::OnceCell;
use std::sync::OnceLock;

/// Instance data: parameters (the initial pose lives in `params.trajectory.start`), the forces as
/// last set, and the plant after initialization.
#[derive(Clone, Debug)]
pub struct StewartPlatformPlant {
    params: Params,
    forces: Vector6<f64>,
    start_time: f64,
    run: Option<OpenLoop>,
    /// The outputs at the current state, computed when first asked for.
    out: OnceCell<PlantOutputs>,
}

type S = StewartPlatformPlant;

has_params!(StewartPlatformPlant);

fn force(s: &S, i: usize) -> f64 {
    s.forces[i]
}
fn set_force(s: &mut S, i: usize, v: f64) {
    s.forces[i] = v;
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
fn condition(s: &S, _: usize) -> f64 {
    s.out().jacobian_condition
}
fn residual(s: &S, _: usize) -> f64 {
    s.out().constraint_residual
}

#[rustfmt::skip]
const INITIAL: [Variable<S>; 12] = [
    param::<S, Path>("initial.x", M, "Initial pose: platform centre x", 0),
    param::<S, Path>("initial.y", M, "Initial pose: platform centre y", 1),
    param::<S, Path>("initial.z", M, "Initial pose: platform centre z", 2),
    param::<S, Path>("initial.c1", ONE, "Initial pose: Rodrigues parameter c1", 3),
    param::<S, Path>("initial.c2", ONE, "Initial pose: Rodrigues parameter c2", 4),
    param::<S, Path>("initial.c3", ONE, "Initial pose: Rodrigues parameter c3", 5),
    param::<S, Rate>("initial.rate.x", M_S, "Initial rate of the platform centre x", 0),
    param::<S, Rate>("initial.rate.y", M_S, "Initial rate of the platform centre y", 1),
    param::<S, Rate>("initial.rate.z", M_S, "Initial rate of the platform centre z", 2),
    param::<S, Rate>("initial.rate.c1", PER_S, "Initial rate of c1", 3),
    param::<S, Rate>("initial.rate.c2", PER_S, "Initial rate of c2", 4),
    param::<S, Rate>("initial.rate.c3", PER_S, "Initial rate of c3", 5),
];

#[rustfmt::skip]
const FORCES: [Variable<S>; 6] = [
    input("force[1]", N, "Actuator force in leg 1, positive extending, held over the step", force, set_force, 0),
    input("force[2]", N, "Actuator force in leg 2, positive extending, held over the step", force, set_force, 1),
    input("force[3]", N, "Actuator force in leg 3, positive extending, held over the step", force, set_force, 2),
    input("force[4]", N, "Actuator force in leg 4, positive extending, held over the step", force, set_force, 3),
    input("force[5]", N, "Actuator force in leg 5, positive extending, held over the step", force, set_force, 4),
    input("force[6]", N, "Actuator force in leg 6, positive extending, held over the step", force, set_force, 5),
];

// The forces act through the dynamics only: no output depends directly on them (the rows'
// `Dependencies::None`).
#[rustfmt::skip]
const RATES: [Variable<S>; 6] = [
    output("pose_rate.x", M_S, "Time derivative of the pose: platform centre x", pose_rate, 0),
    output("pose_rate.y", M_S, "Time derivative of the pose: platform centre y", pose_rate, 1),
    output("pose_rate.z", M_S, "Time derivative of the pose: platform centre z", pose_rate, 2),
    output("pose_rate.c1", PER_S, "Time derivative of the pose: Rodrigues parameter c1", pose_rate, 3),
    output("pose_rate.c2", PER_S, "Time derivative of the pose: Rodrigues parameter c2", pose_rate, 4),
    output("pose_rate.c3", PER_S, "Time derivative of the pose: Rodrigues parameter c3", pose_rate, 5),
];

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
    &[rows::formulation::<S>()],
    &INITIAL,
    &FORCES,
    &rows::pose::<S>(pose),
    &RATES,
    &rows::leg_length::<S>(leg_length),
    &VELOCITIES,
    &rows::condition_and_residual::<S>(condition, residual),
];

const TABLE: [Variable<S>; fmi2::table_len(PARTS)] = fmi2::table(PARTS);
static VARIABLES: [Variable<S>; TABLE.len()] = TABLE;

/// The outputs before initialization: those of the default parameters, once per process.
fn default_outputs() -> &'static PlantOutputs {
    static OUT: OnceLock<PlantOutputs> = OnceLock::new();
    OUT.get_or_init(|| {
        OpenLoop::new(PlantParams::default())
            .expect("the default parameters are valid")
            .outputs()
    })
}

impl StewartPlatformPlant {
    /// The plant's parameters: its initial pose is kept in `params.trajectory.start`.
    pub fn plant_params(&self) -> PlantParams {
        let p = self.prepared_params();
        PlantParams {
            mechanism: p.mechanism,
            initial_pose: p.trajectory.start,
            initial_rate: p.initial_rate,
            formulation: p.formulation,
            tolerance: p.tolerance,
        }
    }

    fn out(&self) -> &PlantOutputs {
        match &self.run {
            Some(run) => self.out.get_or_init(|| run.outputs()),
            None => default_outputs(),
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

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    /// Cheap: no model is built until fmi2ExitInitializationMode.
    fn new() -> Self {
        Self {
            params: Params::default(),
            forces: Vector6::zeros(),
            start_time: 0.0,
            run: None,
            out: OnceCell::new(),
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
        let run = OpenLoop::new(self.plant_params())
            .map_err(|e| names::message(Self::variables(), self, Self::plant_params, &e))?;
        self.out = OnceCell::new();
        self.start_time = start_time;
        self.run = Some(run);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), StepError> {
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| StepError::Error("not initialized".into()))?;
        let result = run
            .set_leg_forces(&self.forces)
            .and_then(|()| run.advance(t + h - self.start_time));
        self.out = OnceCell::new();
        // The message names what the plant was given: the forces are the likely cause.
        result.map_err(|e| {
            StepError::Discard(format!(
                "{e} (inputs {})",
                inputs_text(Self::variables(), self)
            ))
        })
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        put_f64s(out, rows::save_parameters(Self::variables(), self));
        put_f64s(out, self.forces.iter().copied());
        put_f64s(out, [self.params.tolerance, self.start_time]);
        if let Some(run) = &self.run {
            put_f64s(out, run.save());
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let (mut s, mut saved) = Saved::open::<Self>(bytes)?;
        s.forces = saved.vector6("the forces")?;
        s.params.tolerance = saved.next("the tolerance")?;
        s.start_time = saved.next("the start time")?;
        let rest = saved.rest()?;
        if !rest.is_empty() {
            let mut run = OpenLoop::new(s.plant_params())
                .map_err(|e| names::message(Self::variables(), &s, Self::plant_params, &e))?;
            run.load(&rest)?;
            s.out = OnceCell::new();
            s.run = Some(run);
        }
        Ok(s)
    }
}
