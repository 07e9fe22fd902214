//! StewartPlatform.fmu: the closed loop (trajectory → computed-torque controller → platform dynamics).

use crate::names;
use crate::rows::{self, HasParams, Saved, M, N, ONE, RAD};
use crate::{has_params, indexed, output, parameter, put_f64s, DEFAULT_EXPERIMENT, UNITS};
use fmi2::{Dependencies, Experiment, Log, Slave, StepError, Unit, Variable};
use srspm::sim::{ClosedLoop, Outputs, Params};
use std::cell::OnceCell;
use std::sync::LazyLock;

/// The FMU's instance data: parameters as set, and the running loop after initialization.
#[derive(Clone, Debug)]
pub struct StewartPlatform {
    params: Params,
    start_time: f64,
    run: Option<ClosedLoop>,
    /// The outputs at the current state, computed when first asked for.
    out: OnceCell<Outputs>,
    /// The saturation warning has been logged.
    saturation_logged: bool,
}

type S = StewartPlatform;

has_params!(StewartPlatform);

static VARIABLES: LazyLock<Vec<Variable<S>>> = LazyLock::new(|| {
    let mut v = rows::mechanism::<S>();
    v.extend(rows::trajectory::<S>());
    v.extend([
        parameter!(
            S,
            "initial.offset.x",
            M,
            "Actual pose at t = 0 minus the path's start: x",
            initial_offset[0]
        ),
        parameter!(
            S,
            "initial.offset.y",
            M,
            "Actual pose at t = 0 minus the path's start: y",
            initial_offset[1]
        ),
        parameter!(
            S,
            "initial.offset.z",
            M,
            "Actual pose at t = 0 minus the path's start: z",
            initial_offset[2]
        ),
        parameter!(
            S,
            "initial.offset.c1",
            ONE,
            "Actual pose at t = 0 minus the path's start: c1",
            initial_offset[3]
        ),
        parameter!(
            S,
            "initial.offset.c2",
            ONE,
            "Actual pose at t = 0 minus the path's start: c2",
            initial_offset[4]
        ),
        parameter!(
            S,
            "initial.offset.c3",
            ONE,
            "Actual pose at t = 0 minus the path's start: c3",
            initial_offset[5]
        ),
    ]);
    v.extend(rows::gains::<S>());
    v.extend([
        rows::mode::<S>(),
        rows::formulation::<S>(),
        rows::force_limit::<S>(),
    ]);
    v.push(
        parameter!(
            S,
            "control.sample_period",
            Some("s"),
            "Control sample period (zero-order hold); 0 = continuous",
            control.sample_period
        )
        .min(0.0),
    );
    let none = || Dependencies::None;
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
        rows::pose_names("reference"),
        rows::POSE_UNITS,
        rows::pose_descriptions("Planned pose:"),
        none(),
        out().reference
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
        rows::leg_names("leg[#].force"),
        [N; 6],
        rows::leg_descriptions("Actuator force in leg #, positive extending"),
        none(),
        out().leg_force
    ));
    v.extend([
        output!(S, "error.position", M, "Tracking error |p - p_ref|", none(), |s: &S| s.out().error_position),
        output!(S, "error.orientation", RAD, "Rotation angle of R_ref^T R", none(), |s: &S| s.out().error_orientation),
        output!(S, "error.p1_x", M, "x error of leg 1's top joint (the paper's Fig. 4d)", none(), |s: &S| s.out().error_p1_x),
        output!(S, "effort.passive", ONE, "Norm of the generalized force on the 12 passive U-joint coordinates (N.m; zero in actuated mode)", none(), |s: &S| s.out().effort_passive),
        output!(S, "jacobian.condition", ONE, "Condition number of the 6x6 leg Jacobian", none(), |s: &S| s.out().jacobian_condition),
        output!(S, "constraint.residual", ONE, "Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)", none(), |s: &S| s.out().constraint_residual),
    ]);
    v
});

impl StewartPlatform {
    fn out(&self) -> &Outputs {
        self.out.get_or_init(|| {
            let run = self
                .run
                .as_ref()
                .expect("the outputs are kept until the model runs");
            run.outputs()
        })
    }

    /// The running loop (after initialization).
    pub fn closed_loop(&self) -> Option<&ClosedLoop> {
        self.run.as_ref()
    }
}

impl Slave for StewartPlatform {
    const MODEL_IDENTIFIER: &'static str = "StewartPlatform";
    const GUID: &'static str = "{5d0f3a8e-2b71-4c59-9e14-7a6b3c2d1f08}";
    const DESCRIPTION: &'static str = "Semi-regular Stewart platform under computed-torque trajectory tracking \
        (Anwar & Bandyopadhyay): cubic path, PD with feedback linearisation, constrained-Lagrangian or reduced dynamics";
    const DEFAULT_EXPERIMENT: Experiment = DEFAULT_EXPERIMENT;
    const UNITS: &'static [Unit] = UNITS;

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn new() -> Self {
        let params = Params::default();
        let out = ClosedLoop::new(params.clone())
            .expect("the default parameters are valid")
            .outputs();
        Self {
            params,
            start_time: 0.0,
            run: None,
            out: OnceCell::from(out),
            saturation_logged: false,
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
        let model = |s: &Self| s.prepared_params();
        let named = |e| names::message(Self::variables(), self, model, &e);
        let run = ClosedLoop::new(self.prepared_params()).map_err(named)?;
        let report = run.check_path().map_err(named)?;
        if report.is_clean() {
            log.info(&format!("planned path verified: {report}"));
        } else {
            log.warning(&format!("planned path: {report}"));
        }
        self.out = OnceCell::new();
        self.start_time = start_time;
        self.run = Some(run);
        self.saturation_logged = false;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), StepError> {
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| StepError::Error("not initialized".into()))?;
        let result = run.advance(t + h - self.start_time);
        self.out = OnceCell::new();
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
        result.map_err(|e| StepError::Discard(e.to_string()))
    }

    /// Every parameter through the table, then the loop's dynamic state.
    fn serialize(&self, out: &mut Vec<u8>) {
        put_f64s(out, rows::save_parameters(Self::variables(), self));
        put_f64s(
            out,
            [
                self.params.tolerance,
                self.start_time,
                self.saturation_logged as u8 as f64,
            ],
        );
        if let Some(run) = &self.run {
            put_f64s(out, run.save());
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let (mut s, mut saved) = Saved::open::<Self>(bytes)?;
        s.params.tolerance = saved.next("the tolerance")?;
        s.start_time = saved.next("the start time")?;
        s.saturation_logged = saved.next("the saturation flag")? != 0.0;
        let rest = saved.rest();
        if !rest.is_empty() {
            let mut run = ClosedLoop::new(s.prepared_params())
                .map_err(|e| names::message(Self::variables(), &s, |s| s.prepared_params(), &e))?;
            run.load(&rest)?;
            s.out = OnceCell::new();
            s.run = Some(run);
        }
        Ok(s)
    }
}
