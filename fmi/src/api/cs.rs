//! Stepping, status, and the asynchronous steps the FMUs do not offer.

use crate::api::time_tolerance;
use crate::boundary::{out, Ctx, Error};
use crate::state::{allowed, Data, ModelLog, State};
use crate::types::*;
use crate::variables::{Num, Slave, StepError};

unsafe fn unsupported<S: Slave>(c: fmi2Component, func: &str, mask: u16, why: &str) -> fmi2Status {
    on_instance!(c, func, mask, |_inst| {
        Err(Error(format!("{func}: not supported ({why})")))
    })
}

pub unsafe fn cancel_step<S: Slave>(c: fmi2Component) -> fmi2Status {
    // Only allowed in stepInProgress, which a synchronous FMU never reaches.
    let why = "canRunAsynchronuously=\"false\"";
    // SAFETY: forwarded contract.
    unsafe { unsupported::<S>(c, "fmi2CancelStep", allowed::CANCEL_STEP, why) }
}

/// `noSetFMUStatePriorToCurrentPoint` is ignored. The master's time is the truth (§4.2.2):
/// the step ends at exactly `currentCommunicationPoint + communicationStepSize`. The FMU's
/// own time only refuses a communication point farther from it than [`time_tolerance`]; one
/// that differs by rounding is accepted, and the model integrates from where it is to
/// `t + h`.
pub unsafe fn do_step<S: Slave>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2DoStep";
    on_instance!(c, F, allowed::DO_STEP, |inst| {
        let (t, h) = (current_communication_point, communication_step_size);
        step(inst, F, "fmi2SetupExperiment", t, h, Discarded::Discard)
    })
}

/// How [`step`] answers the model's discard (the instance terminated, at the step's start).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Discarded {
    /// fmi2Discard, the message logged with it: FMI 2.0's master then reads fmi2Terminated and
    /// fmi2LastSuccessfulTime and stops there (§4.2.3).
    Discard,
    /// fmi2OK, the message logged as a warning whatever the settings: FMI 3.0's fmi3DoStep
    /// answers OK with terminateSimulation and lastSuccessfulTime = the step's start (§4.2.1),
    /// where a standard master stops cleanly with its results so far (a discard raises in fmpy
    /// and fails fmusim).
    Terminate,
}

/// One communication step from `t` to exactly `t + h`, shared by fmi2DoStep and fmi3DoStep
/// (`setup` names the call that set the stop time): the checks of `t` and `h`, the model's step,
/// and the instance's time and state after it. A discard leaves `last_successful_time` at the
/// step's start and the instance terminated, and is answered as `discarded` says.
pub fn step<S: Slave>(
    inst: &mut Ctx<'_, S>,
    func: &str,
    setup: &str,
    t: f64,
    h: f64,
    discarded: Discarded,
) -> Result<fmi2Status, Error> {
    let now = inst.data.time;
    if !(h.is_finite() && h > 0.0) {
        return Err(Error(format!(
            "{func}: communicationStepSize = {} must be finite and > 0",
            Num(h)
        )));
    }
    if !t.is_finite() || (t - now).abs() > time_tolerance(now) {
        return Err(Error(format!(
            "{func}: currentCommunicationPoint = {} differs from the FMU's time {}",
            Num(t),
            Num(now)
        )));
    }
    let end = t + h;
    if let Some(stop) = inst.data.stop_time {
        if end > stop + time_tolerance(stop) {
            return Err(Error(format!(
                "{func}: currentCommunicationPoint + communicationStepSize = {} passes the stopTime {} of {setup}",
                Num(end),
                Num(stop)
            )));
        }
    }
    let mut log = ModelLog {
        logger: inst.logger,
        warned: false,
    };
    let d = &mut inst.body.data;
    match d.slave.do_step(t, h, &mut log) {
        Ok(()) => {
            d.time = end;
            d.last_successful_time = end;
            Ok(if log.warned { fmi2Warning } else { fmi2OK })
        }
        Err(StepError::Discard(msg)) => {
            d.state = State::StepFailed;
            d.terminated = true;
            d.last_successful_time = now;
            if discarded == Discarded::Terminate {
                inst.logger.ending(
                    fmi2Warning,
                    &format!(
                        "{func}: the run ends at t = {} (terminateSimulation = true, \
                         lastSuccessfulTime = {}), the step to {} not taken: {msg}",
                        Num(now),
                        Num(now),
                        Num(end)
                    ),
                );
                return Ok(fmi2OK);
            }
            inst.logger.log(
                fmi2Discard,
                &format!("{func}: step from t = {} discarded: {msg}", Num(now)),
            );
            Ok(fmi2Discard)
        }
        Err(StepError::Error(msg)) => {
            d.state = State::Error;
            Err(Error(format!(
                "{func}: step from t = {} failed: {msg}",
                Num(now)
            )))
        }
    }
}

unsafe fn status_query<S: Slave, T>(
    c: fmi2Component,
    func: &'static str,
    value: *mut T,
    answer: impl FnOnce(&Data<S>) -> Result<T, String>,
) -> fmi2Status {
    on_instance!(c, func, allowed::GET_STATUS, |inst| {
        // SAFETY: `value` is NULL or valid for a write of one `T`.
        let slot = unsafe { out(value, func, "value") }?;
        *slot = answer(&inst.data)?;
        Ok(fmi2OK)
    })
}

fn kind_name(s: fmi2StatusKind) -> String {
    match s {
        fmi2DoStepStatus => "fmi2DoStepStatus".into(),
        fmi2PendingStatus => "fmi2PendingStatus".into(),
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime".into(),
        fmi2Terminated => "fmi2Terminated".into(),
        k => format!("status kind {k}"),
    }
}

fn asynchronous_only(func: &str, s: fmi2StatusKind) -> String {
    format!(
        "{func}: {} is not provided (steps are synchronous: canRunAsynchronuously=\"false\")",
        kind_name(s)
    )
}

pub unsafe fn get_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    // SAFETY: forwarded contract.
    unsafe { status_query::<S, _>(c, F, value, |_| Err(asynchronous_only(F, s))) }
}

pub unsafe fn get_real_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    let answer = |d: &Data<S>| match s {
        fmi2LastSuccessfulTime => Ok(d.last_successful_time),
        _ => Err(format!("{F}: {} is not a Real status", kind_name(s))),
    };
    // SAFETY: forwarded contract.
    unsafe { status_query::<S, _>(c, F, value, answer) }
}

pub unsafe fn get_integer_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    let answer = |_: &Data<S>| Err(format!("{F}: {} is not an Integer status", kind_name(s)));
    // SAFETY: forwarded contract.
    unsafe { status_query::<S, _>(c, F, value, answer) }
}

pub unsafe fn get_boolean_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    let answer = |d: &Data<S>| match s {
        fmi2Terminated => Ok(fmi2Boolean::from(d.terminated)),
        _ => Err(format!("{F}: {} is not a Boolean status", kind_name(s))),
    };
    // SAFETY: forwarded contract.
    unsafe { status_query::<S, _>(c, F, value, answer) }
}

pub unsafe fn get_string_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    // SAFETY: forwarded contract.
    unsafe { status_query::<S, _>(c, F, value, |_| Err(asynchronous_only(F, s))) }
}
