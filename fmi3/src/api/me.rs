//! Model Exchange (§3.2) and fmi3GetDirectionalDerivative: fmi2's bodies over the same
//! [`fmi2::ModelExchange`] capability, with FMI 3.0's argument lists. A model without
//! `Slave::MODEL_EXCHANGE` has no Model Exchange instance, so each call is refused with a
//! message.

use fmi2::boundary::{null_arg, Error};
use fmi2::types::{fmi2Boolean, fmi2EventInfo, fmi2OK};
use fmi2::variables::Slave;

use super::unsupported::refuse;
use super::{allowed, flag};
use crate::types::*;

pub unsafe fn enter_event_mode<S: Slave>(c: fmi3Instance) -> fmi3Status {
    fmi2_call!(fmi2::api::enter_event_mode_as::<S>("fmi3EnterEventMode", c))
}

pub unsafe fn enter_continuous_time_mode<S: Slave>(c: fmi3Instance) -> fmi3Status {
    fmi2_call!(fmi2::api::enter_continuous_time_mode_as::<S>(
        "fmi3EnterContinuousTimeMode",
        c
    ))
}

/// The first of `ptrs` that is NULL, by argument name.
fn first_null(ptrs: &[(bool, &'static str)]) -> Option<&'static str> {
    ptrs.iter().find(|(null, _)| *null).map(|(_, name)| *name)
}

/// The model's event update and its next time event (the controller's next sample).
pub unsafe fn update_discrete_states<S: Slave>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    let missing = first_null(&[
        (
            discrete_states_need_update.is_null(),
            "discreteStatesNeedUpdate",
        ),
        (terminate_simulation.is_null(), "terminateSimulation"),
        (
            nominals_of_continuous_states_changed.is_null(),
            "nominalsOfContinuousStatesChanged",
        ),
        (
            values_of_continuous_states_changed.is_null(),
            "valuesOfContinuousStatesChanged",
        ),
        (next_event_time_defined.is_null(), "nextEventTimeDefined"),
        (next_event_time.is_null(), "nextEventTime"),
    ]);
    if let Some(arg) = missing {
        // SAFETY: forwarded contract.
        return unsafe { refuse::<S>(c, F, allowed::UPDATE_DISCRETE_STATES, null_arg(F, arg)) };
    }
    let mut info = fmi2EventInfo::default();
    let status = fmi2_call!(fmi2::api::new_discrete_states_as::<S>(F, c, &mut info));
    if matches!(status, fmi3OK | fmi3Warning) {
        let b = |x: fmi2Boolean| fmi3Boolean::from(x != 0);
        // SAFETY: all six checked non-NULL above; the C contract makes them writable.
        unsafe {
            *discrete_states_need_update = b(info.newDiscreteStatesNeeded);
            *terminate_simulation = b(info.terminateSimulation);
            *nominals_of_continuous_states_changed = b(info.nominalsOfContinuousStatesChanged);
            *values_of_continuous_states_changed = b(info.valuesOfContinuousStatesChanged);
            *next_event_time_defined = b(info.nextEventTimeDefined);
            *next_event_time = info.nextEventTime;
        }
    }
    status
}

/// No step events: both answers are always false (needsCompletedIntegratorStep="false").
pub unsafe fn completed_integrator_step<S: Slave>(
    c: fmi3Instance,
    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    const F: &str = "fmi3CompletedIntegratorStep";
    let missing = first_null(&[
        (enter_event_mode.is_null(), "enterEventMode"),
        (terminate_simulation.is_null(), "terminateSimulation"),
    ]);
    if let Some(arg) = missing {
        let mask = allowed::COMPLETED_INTEGRATOR_STEP;
        // SAFETY: forwarded contract.
        return unsafe { refuse::<S>(c, F, mask, null_arg(F, arg)) };
    }
    let (mut event, mut stop) = (0, 0);
    let no_prior = i32::from(flag(no_set_fmu_state_prior_to_current_point));
    let status = fmi2_call!(fmi2::api::completed_integrator_step_as::<S>(
        F, c, no_prior, &mut event, &mut stop
    ));
    if matches!(status, fmi3OK | fmi3Warning) {
        // SAFETY: both checked non-NULL above; the C contract makes them writable.
        unsafe {
            *enter_event_mode = fmi3Boolean::from(event != 0);
            *terminate_simulation = fmi3Boolean::from(stop != 0);
        }
    }
    status
}

pub unsafe fn set_time<S: Slave>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    fmi2_call!(fmi2::api::set_time_as::<S>("fmi3SetTime", c, time))
}

pub unsafe fn set_continuous_states<S: Slave>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: usize,
) -> fmi3Status {
    fmi2_call!(fmi2::api::set_continuous_states_as::<S>(
        "fmi3SetContinuousStates",
        c,
        x,
        nx
    ))
}

pub unsafe fn get_continuous_state_derivatives<S: Slave>(
    c: fmi3Instance,
    dx: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    fmi2_call!(fmi2::api::get_derivatives_in::<S>(
        "fmi3GetContinuousStateDerivatives",
        allowed::GET_CONTINUOUS_STATE_DERIVATIVES,
        c,
        dx,
        nx
    ))
}

pub unsafe fn get_event_indicators<S: Slave>(
    c: fmi3Instance,
    z: *mut fmi3Float64,
    nz: usize,
) -> fmi3Status {
    fmi2_call!(fmi2::api::get_event_indicators_as::<S>(
        "fmi3GetEventIndicators",
        c,
        z,
        nz
    ))
}

pub unsafe fn get_continuous_states<S: Slave>(
    c: fmi3Instance,
    x: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    fmi2_call!(fmi2::api::get_continuous_states_as::<S>(
        "fmi3GetContinuousStates",
        c,
        x,
        nx
    ))
}

pub unsafe fn get_nominals_of_continuous_states<S: Slave>(
    c: fmi3Instance,
    nominals: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    fmi2_call!(fmi2::api::get_nominals_of_continuous_states_as::<S>(
        "fmi3GetNominalsOfContinuousStates",
        c,
        nominals,
        nx
    ))
}

/// Shared body of the two counts.
unsafe fn count<S: Slave>(
    c: fmi3Instance,
    func: &'static str,
    n: *mut usize,
    value: fn(&fmi2::ModelExchangeFns<S>) -> usize,
) -> fmi3Status {
    on_instance!(c, func, allowed::ANY, |_inst| {
        let me = S::MODEL_EXCHANGE
            .ok_or_else(|| Error(format!("{func}: this FMU only supports Co-Simulation")))?;
        // SAFETY: `n` is NULL or valid for a write of one size_t.
        *unsafe { fmi2::boundary::out(n, func, "n") }? = value(&me);
        Ok(fmi2OK)
    })
}

pub unsafe fn get_number_of_event_indicators<S: Slave>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    let f = "fmi3GetNumberOfEventIndicators";
    // SAFETY: forwarded contract.
    unsafe { count::<S>(c, f, n, |me| me.event_indicators) }
}

pub unsafe fn get_number_of_continuous_states<S: Slave>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    let f = "fmi3GetNumberOfContinuousStates";
    // SAFETY: forwarded contract.
    unsafe { count::<S>(c, f, n, |_| fmi2::api::state_count::<S>()) }
}

/// Partial derivatives of the state derivatives and the Float64 outputs with respect to the
/// states and the Float64 inputs (providesDirectionalDerivatives="true" in Model Exchange only),
/// in Initialization, Event and Continuous-Time Mode and Terminated (§2.3); every variable is a
/// scalar, so `nSeed` = `nKnowns` and `nSensitivity` = `nUnknowns`.
pub unsafe fn get_directional_derivative<S: Slave>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetDirectionalDerivative";
    let bad = if n_seed != n_knowns {
        Some(format!(
            "{F}: nSeed = {n_seed} differs from nKnowns = {n_knowns}"
        ))
    } else if n_sensitivity != n_unknowns {
        Some(format!(
            "{F}: nSensitivity = {n_sensitivity} differs from nUnknowns = {n_unknowns}"
        ))
    } else {
        None
    };
    if let Some(msg) = bad {
        // SAFETY: forwarded contract.
        return unsafe { refuse::<S>(c, F, allowed::GET, msg) };
    }
    fmi2_call!(fmi2::api::get_directional_derivative_as::<S>(
        F,
        c,
        unknowns,
        n_unknowns,
        knowns,
        n_knowns,
        seed,
        sensitivity
    ))
}
