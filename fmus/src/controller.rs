//! StewartPlatformController.fmu: the computed-torque controller alone (actuated mode), on a measured pose.

use crate::names;
use crate::rows::{self, HasParams, Saved, M, N};
use crate::{has_params, indexed, inputs, output, put_f64s, DEFAULT_EXPERIMENT, UNITS};
use fmi2::{Dependencies, Experiment, Log, Slave, StepError, Unit, Variable};
use nalgebra::Vector6;
use srspm::control::Controller;
use srspm::kinematics::paper_start;
use srspm::sim::Params;
use std::sync::LazyLock;

/// What the controller answers for the inputs as they are now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerOutputs {
    pub force: Vector6<f64>,
    pub reference: Vector6<f64>,
    pub error_position: f64,
}

/// Instance data: its own model of the plant (`params.mechanism`), the path and gains, the measured
/// pose and rate, and its time. The outputs follow the inputs directly (direct feedthrough).
#[derive(Clone, Debug)]
pub struct StewartPlatformController {
    params: Params,
    pose: Vector6<f64>,
    pose_rate: Vector6<f64>,
    start_time: f64,
    /// Time since the start (s).
    time: f64,
    /// The model as set at initialization.
    model: Option<Controller>,
}

type S = StewartPlatformController;

has_params!(StewartPlatformController);

impl StewartPlatformController {
    /// The controller of the parameters as set, checked; the error names the variable.
    fn controller(&self) -> Result<Controller, String> {
        let p = self.prepared_params();
        Controller::new(p.mechanism, p.trajectory, p.control)
            .map_err(|e| names::message(Self::variables(), self, |s| s.prepared_params(), &e))
    }

    /// The control law at the current time and inputs (eqs 18-21; saturated at `control.force_limit`).
    pub fn outputs(&self) -> ControllerOutputs {
        let p = &self.params;
        let before = || Controller::unchecked(p.mechanism.clone(), p.trajectory, p.control);
        let c = self.model.as_ref().map_or_else(
            || std::borrow::Cow::Owned(before()),
            std::borrow::Cow::Borrowed,
        );
        let reference = c.trajectory.at(self.time).x;
        // The model refuses what it cannot answer (`srspm::sim::SimError`); until the getters can
        // report it, a refused law answers zero force, never a NaN.
        let force = c
            .forces(self.time, &self.pose, &self.pose_rate)
            .map_or_else(
                |_| Vector6::zeros(),
                |f| Vector6::from(f.fixed_rows::<6>(0)),
            );
        ControllerOutputs {
            force,
            error_position: (self.pose.fixed_rows::<3>(0) - reference.fixed_rows::<3>(0)).norm(),
            reference,
        }
    }
}

static VARIABLES: LazyLock<Vec<Variable<S>>> = LazyLock::new(|| {
    let mut v = rows::mechanism::<S>();
    v.extend(rows::trajectory::<S>());
    v.extend(rows::gains::<S>());
    v.push(rows::force_limit::<S>());
    let pose = rows::pose_names("pose");
    let pose_rate = rows::pose_names("pose_rate");
    let rate_units = [
        Some("m/s"),
        Some("m/s"),
        Some("m/s"),
        Some("1/s"),
        Some("1/s"),
        Some("1/s"),
    ];
    v.extend(inputs!(
        S,
        pose,
        rows::POSE_UNITS,
        rows::pose_descriptions("Measured pose:"),
        pose
    ));
    v.extend(inputs!(
        S,
        pose_rate,
        rate_units,
        rows::pose_descriptions("Measured time derivative of the pose:"),
        pose_rate
    ));
    let all_inputs = rows::on(pose.iter().chain(&pose_rate).copied().collect());
    let position = rows::on(pose[..3].to_vec());
    v.extend(indexed!(
        S,
        rows::leg_names("force[#]"),
        [N; 6],
        rows::leg_descriptions("Commanded actuator force in leg #, positive extending"),
        all_inputs,
        outputs().force
    ));
    v.extend(indexed!(
        S,
        rows::pose_names("reference"),
        rows::POSE_UNITS,
        rows::pose_descriptions("Planned pose:"),
        Dependencies::None,
        outputs().reference
    ));
    v.push(output!(
        S,
        "error.position",
        M,
        "Tracking error |p - p_ref| of the measured pose",
        position,
        |s: &S| s.outputs().error_position
    ));
    v
});

impl Slave for StewartPlatformController {
    const MODEL_IDENTIFIER: &'static str = "StewartPlatformController";
    const GUID: &'static str = "{c3e8a5f1-7b24-4d9e-a6c0-5f2b8d1e7a94}";
    const DESCRIPTION: &'static str = "Computed-torque trajectory-tracking controller for the semi-regular Stewart platform \
        (Anwar & Bandyopadhyay, eqs 18-23): cubic path, PD with feedback linearisation, six leg forces";
    const DEFAULT_EXPERIMENT: Experiment = DEFAULT_EXPERIMENT;
    const UNITS: &'static [Unit] = UNITS;

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn new() -> Self {
        Self {
            params: Params::default(),
            pose: paper_start(),
            pose_rate: Vector6::zeros(),
            start_time: 0.0,
            time: 0.0,
            model: None,
        }
    }

    fn exit_initialization(
        &mut self,
        start_time: f64,
        _tolerance: Option<f64>,
        _log: &mut dyn Log,
    ) -> Result<(), String> {
        // The controller's own model and path must be valid; the measured pose is checked when used.
        self.model = Some(self.controller()?);
        self.start_time = start_time;
        self.time = 0.0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), StepError> {
        self.time = t + h - self.start_time;
        Ok(())
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        put_f64s(out, rows::save_parameters(Self::variables(), self));
        put_f64s(out, self.pose.iter().chain(&self.pose_rate).copied());
        put_f64s(
            out,
            [
                self.start_time,
                self.time,
                self.model.is_some() as u8 as f64,
            ],
        );
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let (mut s, mut saved) = Saved::open::<Self>(bytes)?;
        s.pose = saved.vector6("the pose")?;
        s.pose_rate = saved.vector6("the pose rate")?;
        s.start_time = saved.next("the start time")?;
        s.time = saved.next("the time")?;
        if saved.next("the initialization flag")? != 0.0 {
            s.model = Some(s.controller()?);
        }
        Ok(s)
    }
}
