//! StewartPlatformPlant.fmu: the platform alone, moved by six actuator forces held over each step.

use crate::names;
use crate::rows::{self, HasParams, Saved, M, M_S, N, ONE};
use crate::{has_params, indexed, inputs, output, parameter, put_f64s, DEFAULT_EXPERIMENT, UNITS};
use fmi2::{Dependencies, Experiment, Log, Slave, StepError, Unit, Variable};
use nalgebra::Vector6;
use srspm::sim::{OpenLoop, Params, PlantOutputs, PlantParams};
use std::cell::OnceCell;
use std::sync::LazyLock;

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

static VARIABLES: LazyLock<Vec<Variable<S>>> = LazyLock::new(|| {
    let mut v = rows::mechanism::<S>();
    v.push(rows::formulation::<S>());
    v.extend([
        parameter!(
            S,
            "initial.x",
            M,
            "Initial pose: platform centre x",
            trajectory.start[0]
        ),
        parameter!(
            S,
            "initial.y",
            M,
            "Initial pose: platform centre y",
            trajectory.start[1]
        ),
        parameter!(
            S,
            "initial.z",
            M,
            "Initial pose: platform centre z",
            trajectory.start[2]
        ),
        parameter!(
            S,
            "initial.c1",
            ONE,
            "Initial pose: Rodrigues parameter c1",
            trajectory.start[3]
        ),
        parameter!(
            S,
            "initial.c2",
            ONE,
            "Initial pose: Rodrigues parameter c2",
            trajectory.start[4]
        ),
        parameter!(
            S,
            "initial.c3",
            ONE,
            "Initial pose: Rodrigues parameter c3",
            trajectory.start[5]
        ),
        parameter!(
            S,
            "initial.rate.x",
            M_S,
            "Initial rate of the platform centre x",
            initial_rate[0]
        ),
        parameter!(
            S,
            "initial.rate.y",
            M_S,
            "Initial rate of the platform centre y",
            initial_rate[1]
        ),
        parameter!(
            S,
            "initial.rate.z",
            M_S,
            "Initial rate of the platform centre z",
            initial_rate[2]
        ),
        parameter!(
            S,
            "initial.rate.c1",
            Some("1/s"),
            "Initial rate of c1",
            initial_rate[3]
        ),
        parameter!(
            S,
            "initial.rate.c2",
            Some("1/s"),
            "Initial rate of c2",
            initial_rate[4]
        ),
        parameter!(
            S,
            "initial.rate.c3",
            Some("1/s"),
            "Initial rate of c3",
            initial_rate[5]
        ),
    ]);
    v.extend(inputs!(
        S,
        rows::leg_names("force[#]"),
        [N; 6],
        rows::leg_descriptions("Actuator force in leg #, positive extending, held over the step"),
        forces
    ));
    // The forces act through the dynamics only: no output depends directly on them.
    let none = || Dependencies::None;
    let rate_units = [M_S, M_S, M_S, Some("1/s"), Some("1/s"), Some("1/s")];
    v.extend(indexed!(
        S,
        rows::pose_names("pose"),
        rows::POSE_UNITS,
        rows::pose_descriptions("Platform pose:"),
        none(),
        out().pose
    ));
    v.extend(indexed!(
        S,
        rows::pose_names("pose_rate"),
        rate_units,
        rows::pose_descriptions("Time derivative of the pose:"),
        none(),
        out().pose_rate
    ));
    v.extend(indexed!(
        S,
        rows::leg_names("leg[#].length"),
        [M; 6],
        rows::leg_descriptions("Length of leg #"),
        none(),
        out().leg_length
    ));
    v.extend(indexed!(
        S,
        rows::leg_names("leg[#].velocity"),
        [M_S; 6],
        rows::leg_descriptions("Extension rate of leg #"),
        none(),
        out().leg_velocity
    ));
    v.extend([
        output!(S, "jacobian.condition", ONE, "Condition number of the 6x6 leg Jacobian", none(), |s: &S| s.out().jacobian_condition),
        output!(S, "constraint.residual", ONE, "Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)", none(), |s: &S| s.out().constraint_residual),
    ]);
    v
});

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
        self.out.get_or_init(|| {
            let run = self
                .run
                .as_ref()
                .expect("the outputs are kept until the model runs");
            run.outputs()
        })
    }
}

impl Slave for StewartPlatformPlant {
    const MODEL_IDENTIFIER: &'static str = "StewartPlatformPlant";
    const GUID: &'static str = "{9a41c2d7-5e38-4b06-8f1a-2c7d9e4b6a13}";
    const DESCRIPTION: &'static str =
        "Semi-regular Stewart platform (Anwar & Bandyopadhyay) driven by six leg forces: \
        the paper's constrained-Lagrangian 18-coordinate dynamics or the reduced 6-coordinate form";
    const DEFAULT_EXPERIMENT: Experiment = DEFAULT_EXPERIMENT;
    const UNITS: &'static [Unit] = UNITS;

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn new() -> Self {
        let params = Params::default();
        let out = OpenLoop::new(PlantParams::default())
            .expect("the default parameters are valid")
            .outputs();
        Self {
            params,
            forces: Vector6::zeros(),
            start_time: 0.0,
            run: None,
            out: OnceCell::from(out),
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
        run.set_leg_forces(&self.forces)
            .map_err(|e| StepError::Discard(e.to_string()))?;
        let result = run.advance(t + h - self.start_time);
        self.out = OnceCell::new();
        result.map_err(|e| StepError::Discard(e.to_string()))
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
        let rest = saved.rest();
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
