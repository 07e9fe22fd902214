//! StewartPlatform.fmu: the closed loop (trajectory → computed-torque controller → platform dynamics).

use crate::{get_f64s, put_f64s, UNITS};
use fmi2::{Access, Causality, Experiment, Log, Slave, StepError, Unit, Variability, Variable};
use srspm::control::Mode;
use srspm::params::Mechanism;
use srspm::sim::{ClosedLoop, Formulation, Outputs, Params};

/// The FMU's instance data: parameters as set, and the running loop after initialization.
#[derive(Clone, Debug)]
pub struct StewartPlatform {
    params: Params,
    start_time: f64,
    run: Option<ClosedLoop>,
    out: Outputs,
}

type S = StewartPlatform;

/// A fixed Real parameter stored at `s.params.<path>`.
macro_rules! parameter {
    ($name:literal, $unit:expr, $description:literal, $($path:tt)+) => {
        Variable::new(
            $name,
            $description,
            Causality::Parameter,
            Variability::Fixed,
            Access::Real {
                get: |s: &S| s.params.$($path)+,
                set: Some(|s: &mut S, v: f64| s.params.$($path)+ = v),
            },
        )
        .unit_opt($unit)
    };
}

/// A continuous Real output read from the latest outputs, `s.out.<path>`.
macro_rules! output {
    ($name:literal, $unit:expr, $description:literal, $($path:tt)+) => {
        Variable::new(
            $name,
            $description,
            Causality::Output,
            Variability::Continuous,
            Access::Real { get: |s: &S| s.out.$($path)+, set: None },
        )
        .unit_opt($unit)
        .depends_on(fmi2::Dependencies::None)
    };
}

const M: Option<&str> = Some("m");
const RAD: Option<&str> = Some("rad");
const KG: Option<&str> = Some("kg");
const KG_M2: Option<&str> = Some("kg.m2");
const N: Option<&str> = Some("N");
const ONE: Option<&str> = None;

trait UnitOpt {
    fn unit_opt(self, unit: Option<&'static str>) -> Self;
}

impl<T: 'static> UnitOpt for Variable<T> {
    fn unit_opt(self, unit: Option<&'static str>) -> Self {
        match unit {
            Some(u) => self.unit(u),
            None => self,
        }
    }
}

fn mode_of(v: i32) -> Mode {
    if v == 2 {
        Mode::Paper
    } else {
        Mode::Actuated
    }
}

fn formulation_of(v: i32) -> Formulation {
    if v == 2 {
        Formulation::Paper
    } else {
        Formulation::Reduced
    }
}

static VARIABLES: std::sync::LazyLock<Vec<Variable<S>>> = std::sync::LazyLock::new(|| {
    vec![
        parameter!("geometry.r_b", M, "Base radius r_b", mechanism.geometry.r_b),
        parameter!("geometry.r_t", M, "Platform radius r_t", mechanism.geometry.r_t),
        parameter!("geometry.gamma_b", RAD, "Half the angular separation of a base pair", mechanism.geometry.gamma_b),
        parameter!("geometry.gamma_t", RAD, "Half the angular separation of a platform pair", mechanism.geometry.gamma_t),
        parameter!("platform.mass", KG, "Platform mass", mechanism.mass.platform.mass),
        parameter!("platform.Ixx", KG_M2, "Platform inertia about its centre, platform x", mechanism.mass.platform.inertia.x),
        parameter!("platform.Iyy", KG_M2, "Platform inertia about its centre, platform y", mechanism.mass.platform.inertia.y),
        parameter!("platform.Izz", KG_M2, "Platform inertia about its centre, platform z", mechanism.mass.platform.inertia.z),
        parameter!("leg.lower.mass", KG, "Mass of the lower leg part (moves with the U-joint)", mechanism.mass.lower.body.mass),
        parameter!("leg.lower.com", M, "Centre of mass of the lower part, from the base joint along the leg", mechanism.mass.lower.com),
        parameter!("leg.lower.Ixx", KG_M2, "Lower part inertia about its centre, leg x", mechanism.mass.lower.body.inertia.x),
        parameter!("leg.lower.Iyy", KG_M2, "Lower part inertia about its centre, leg y", mechanism.mass.lower.body.inertia.y),
        parameter!("leg.lower.Izz", KG_M2, "Lower part inertia about its centre, leg axis", mechanism.mass.lower.body.inertia.z),
        parameter!("leg.upper.mass", KG, "Mass of the upper leg part (slides with the platform joint)", mechanism.mass.upper.body.mass),
        parameter!("leg.upper.com", M, "Centre of mass of the upper part, below the top joint along the leg", mechanism.mass.upper.com),
        parameter!("leg.upper.Ixx", KG_M2, "Upper part inertia about its centre, leg x", mechanism.mass.upper.body.inertia.x),
        parameter!("leg.upper.Iyy", KG_M2, "Upper part inertia about its centre, leg y", mechanism.mass.upper.body.inertia.y),
        parameter!("leg.upper.Izz", KG_M2, "Upper part inertia about its centre, leg axis", mechanism.mass.upper.body.inertia.z),
        parameter!("gravity", Some("m/s2"), "Gravity along -z of the base frame", mechanism.mass.gravity),
        parameter!("trajectory.start.x", M, "Start pose: platform centre x", trajectory.start[0]),
        parameter!("trajectory.start.y", M, "Start pose: platform centre y", trajectory.start[1]),
        parameter!("trajectory.start.z", M, "Start pose: platform centre z", trajectory.start[2]),
        parameter!("trajectory.start.c1", ONE, "Start pose: Rodrigues parameter c1", trajectory.start[3]),
        parameter!("trajectory.start.c2", ONE, "Start pose: Rodrigues parameter c2", trajectory.start[4]),
        parameter!("trajectory.start.c3", ONE, "Start pose: Rodrigues parameter c3", trajectory.start[5]),
        parameter!("trajectory.end.x", M, "End pose: platform centre x", trajectory.end[0]),
        parameter!("trajectory.end.y", M, "End pose: platform centre y", trajectory.end[1]),
        parameter!("trajectory.end.z", M, "End pose: platform centre z", trajectory.end[2]),
        parameter!("trajectory.end.c1", ONE, "End pose: Rodrigues parameter c1 (the paper's end pose: 0.4)", trajectory.end[3]),
        parameter!("trajectory.end.c2", ONE, "End pose: Rodrigues parameter c2 (the paper's end pose: 0.6)", trajectory.end[4]),
        parameter!("trajectory.end.c3", ONE, "End pose: Rodrigues parameter c3 (the paper's end pose: 0.9)", trajectory.end[5]),
        parameter!("trajectory.duration", Some("s"), "Duration t_f of the cubic path (1 s fast, 2 s slow)", trajectory.duration),
        parameter!("initial.offset.x", M, "Actual pose at t = 0 minus the path's start: x", initial_offset[0]),
        parameter!("initial.offset.y", M, "Actual pose at t = 0 minus the path's start: y", initial_offset[1]),
        parameter!("initial.offset.z", M, "Actual pose at t = 0 minus the path's start: z", initial_offset[2]),
        parameter!("initial.offset.c1", ONE, "Actual pose at t = 0 minus the path's start: c1", initial_offset[3]),
        parameter!("initial.offset.c2", ONE, "Actual pose at t = 0 minus the path's start: c2", initial_offset[4]),
        parameter!("initial.offset.c3", ONE, "Actual pose at t = 0 minus the path's start: c3", initial_offset[5]),
        parameter!("control.kp", Some("1/s2"), "Proportional gain, K_p = kp I (eq 23)", control.kp),
        parameter!("control.kv", Some("1/s"), "Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)", control.kv),
        Variable::new(
            "control.mode",
            "1 = actuated (only the six prismatic joints are driven), 2 = paper (minimum-norm F over all 18 coordinates, eq 17)",
            Causality::Parameter,
            Variability::Fixed,
            Access::Integer {
                get: |s: &S| s.params.control.mode as i32,
                set: Some(|s: &mut S, v: i32| s.params.control.mode = mode_of(v)),
            },
        )
        .min(1.0)
        .max(2.0),
        Variable::new(
            "model.formulation",
            "1 = reduced (6 platform coordinates), 2 = the paper's 18 coordinates with 12 loop closures",
            Causality::Parameter,
            Variability::Fixed,
            Access::Integer {
                get: |s: &S| s.params.formulation as i32,
                set: Some(|s: &mut S, v: i32| s.params.formulation = formulation_of(v)),
            },
        )
        .min(1.0)
        .max(2.0),
        parameter!("control.force_limit", N, "Leg force saturation; 0 = none", control.force_limit).min(0.0),
        parameter!("control.sample_period", Some("s"), "Control sample period (zero-order hold); 0 = continuous", control.sample_period).min(0.0),
        output!("pose.x", M, "Platform centre x", pose[0]),
        output!("pose.y", M, "Platform centre y", pose[1]),
        output!("pose.z", M, "Platform centre z", pose[2]),
        output!("pose.c1", ONE, "Platform Rodrigues parameter c1", pose[3]),
        output!("pose.c2", ONE, "Platform Rodrigues parameter c2", pose[4]),
        output!("pose.c3", ONE, "Platform Rodrigues parameter c3", pose[5]),
        output!("reference.x", M, "Planned platform centre x", reference[0]),
        output!("reference.y", M, "Planned platform centre y", reference[1]),
        output!("reference.z", M, "Planned platform centre z", reference[2]),
        output!("reference.c1", ONE, "Planned Rodrigues parameter c1", reference[3]),
        output!("reference.c2", ONE, "Planned Rodrigues parameter c2", reference[4]),
        output!("reference.c3", ONE, "Planned Rodrigues parameter c3", reference[5]),
        output!("leg[1].length", M, "Length of leg 1", leg_length[0]),
        output!("leg[2].length", M, "Length of leg 2", leg_length[1]),
        output!("leg[3].length", M, "Length of leg 3", leg_length[2]),
        output!("leg[4].length", M, "Length of leg 4", leg_length[3]),
        output!("leg[5].length", M, "Length of leg 5", leg_length[4]),
        output!("leg[6].length", M, "Length of leg 6", leg_length[5]),
        output!("leg[1].force", N, "Actuator force in leg 1, positive extending", leg_force[0]),
        output!("leg[2].force", N, "Actuator force in leg 2, positive extending", leg_force[1]),
        output!("leg[3].force", N, "Actuator force in leg 3, positive extending", leg_force[2]),
        output!("leg[4].force", N, "Actuator force in leg 4, positive extending", leg_force[3]),
        output!("leg[5].force", N, "Actuator force in leg 5, positive extending", leg_force[4]),
        output!("leg[6].force", N, "Actuator force in leg 6, positive extending", leg_force[5]),
        output!("error.position", M, "Tracking error |p - p_ref|", error_position),
        output!("error.orientation", RAD, "Rotation angle of R_ref^T R", error_orientation),
        output!("error.p1_x", M, "x error of leg 1's top joint (the paper's Fig. 4d)", error_p1_x),
        output!("effort.passive", ONE, "Norm of the generalized force on the 12 passive U-joint coordinates (N.m; zero in actuated mode)", effort_passive),
        output!("jacobian.condition", ONE, "Condition number of the 6x6 leg Jacobian", jacobian_condition),
        output!("constraint.residual", ONE, "Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)", constraint_residual),
    ]
});

impl StewartPlatform {
    /// The running loop (after initialization).
    pub fn closed_loop(&self) -> Option<&ClosedLoop> {
        self.run.as_ref()
    }

    fn prepared_params(&self) -> Params {
        let mut p = self.params.clone();
        // The attachment points follow the geometry as set.
        p.mechanism = Mechanism::new(p.mechanism.geometry, p.mechanism.mass);
        p
    }
}

impl Slave for StewartPlatform {
    const MODEL_IDENTIFIER: &'static str = "StewartPlatform";
    const GUID: &'static str = "{5d0f3a8e-2b71-4c59-9e14-7a6b3c2d1f08}";
    const DESCRIPTION: &'static str = "Semi-regular Stewart platform under computed-torque trajectory tracking \
        (Anwar & Bandyopadhyay): cubic path, PD with feedback linearisation, constrained-Lagrangian or reduced dynamics";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start: 0.0,
        stop: 1.0,
        step: 1e-3,
        tolerance: None,
    };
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
            out,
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
        let run = ClosedLoop::new(self.prepared_params()).map_err(|e| e.to_string())?;
        let report = run.path_report();
        if report.is_clean() {
            log.info(&format!("planned path verified: {report}"));
        } else {
            log.warning(&format!("planned path: {report}"));
        }
        self.out = run.outputs();
        self.start_time = start_time;
        self.run = Some(run);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), StepError> {
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| StepError::Error("not initialized".into()))?;
        let result = run.advance(t + h - self.start_time);
        self.out = run.outputs();
        result.map_err(|e| StepError::Discard(e.to_string()))
    }

    /// Every parameter through the table, then the loop's dynamic state.
    fn serialize(&self, out: &mut Vec<u8>) {
        let params = Self::variables()
            .iter()
            .filter_map(|v| match (&v.causality, &v.access) {
                (Causality::Parameter, Access::Real { get, .. }) => Some(get(self)),
                (Causality::Parameter, Access::Integer { get, .. }) => Some(get(self) as f64),
                _ => None,
            });
        put_f64s(out, params);
        put_f64s(out, [self.params.tolerance, self.start_time]);
        if let Some(run) = &self.run {
            put_f64s(out, run.save());
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let values = get_f64s(bytes)?;
        let mut s = Self::new();
        let mut it = values.iter();
        let mut next = |what: &str| {
            it.next()
                .copied()
                .ok_or_else(|| format!("state ends before {what}"))
        };
        for v in Self::variables() {
            match (&v.causality, &v.access) {
                (Causality::Parameter, Access::Real { set: Some(set), .. }) => {
                    set(&mut s, next(v.name)?)
                }
                (Causality::Parameter, Access::Integer { set: Some(set), .. }) => {
                    set(&mut s, next(v.name)? as i32)
                }
                _ => {}
            }
        }
        s.params.tolerance = next("tolerance")?;
        s.start_time = next("start time")?;
        let rest: Vec<f64> = it.copied().collect();
        if !rest.is_empty() {
            let run = ClosedLoop::restore(s.prepared_params(), &rest)?;
            s.out = run.outputs();
            s.run = Some(run);
        }
        Ok(s)
    }
}
