//! Version, logging, the three instantiation functions, initialization, termination, reset.

use std::os::raw::c_char;
use std::path::PathBuf;
use std::ptr;

use fmi2::boundary::{c_str, guard, null_arg, Error};
use fmi2::state::{Instance, Logger, Sink};
use fmi2::types::fmi2OK;
use fmi2::variables::{validate_once, Slave};

use super::flag;
use crate::types::*;

pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr()
}

/// The instantiation token of `S`: its fingerprint GUID without the braces (the form FMI 3.0's
/// examples use). The same table gives the same token in FMI 2.0 (`guid`, with braces).
pub fn token<S: Slave>() -> &'static str {
    S::GUID.trim_start_matches('{').trim_end_matches('}')
}

pub unsafe fn set_debug_logging<S: Slave>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let on = i32::from(flag(logging_on));
    fmi2_call!(fmi2::api::set_debug_logging_as::<S>(
        "fmi3SetDebugLogging",
        c,
        on,
        n_categories,
        categories
    ))
}

/// The checks of the three instantiate functions that can fail.
fn check_instantiate<S: Slave>(
    func: &str,
    name: Option<&str>,
    instantiation_token: Option<String>,
    model_exchange: bool,
) -> Result<(), Error> {
    let name = name.ok_or_else(|| null_arg(func, "instanceName"))?;
    if name.is_empty() {
        return Err(format!("{func}: instanceName is empty").into());
    }
    if model_exchange && S::MODEL_EXCHANGE.is_none() {
        return Err(format!(
            "{func}: this FMU only supports Co-Simulation (modelDescription.xml has no <ModelExchange>)"
        )
        .into());
    }
    let token_given = instantiation_token.ok_or_else(|| null_arg(func, "instantiationToken"))?;
    validate_once::<S>()
        .map_err(|e| format!("{func}: the FMU's variable table is invalid:\n{e}"))?;
    if token_given != token::<S>() {
        return Err(format!(
            "{func}: instantiationToken {token_given:?} differs from {:?}",
            token::<S>()
        )
        .into());
    }
    Ok(())
}

/// The shared body of fmi3InstantiateModelExchange and fmi3InstantiateCoSimulation. FMI 3.0's
/// `resourcePath` is a plain path (not a URI); NULL is logged and the instance has no resource
/// directory (these models need none).
unsafe fn instantiate<S: Slave>(
    func: &str,
    model_exchange: bool,
    strings: (fmi3String, fmi3String, fmi3String),
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    extra_check: impl FnOnce() -> Result<(), String>,
) -> fmi3Instance {
    guard(|| {
        // SAFETY: the three strings are NULL or NUL-terminated (the C contract).
        let (name, instantiation_token, resources) =
            unsafe { (c_str(strings.0), c_str(strings.1), c_str(strings.2)) };
        let sink = Sink::Plain {
            log: log_message,
            environment,
        };
        let logger = Logger::with_sink(sink, name.as_deref().unwrap_or("?"), flag(logging_on));
        let checked =
            check_instantiate::<S>(func, name.as_deref(), instantiation_token, model_exchange)
                .and_then(|()| extra_check().map_err(Error));
        if let Err(Error(msg)) = checked {
            logger.error(&msg);
            return ptr::null_mut();
        }
        let resource_dir = match resources.filter(|r| !r.is_empty()) {
            Some(r) => Some(PathBuf::from(r)),
            None => {
                logger.log(
                    fmi2OK,
                    &format!("{func}: resourcePath is NULL or empty; none is needed"),
                );
                None
            }
        };
        let mut inst = Instance::<S>::new(logger, resource_dir, model_exchange);
        inst.fmi3 = true;
        Box::into_raw(Box::new(inst)).cast()
    })
}

pub unsafe fn instantiate_model_exchange<S: Slave>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let strings = (instance_name, instantiation_token, resource_path);
    // SAFETY: forwarded contract.
    unsafe {
        instantiate::<S>(
            "fmi3InstantiateModelExchange",
            true,
            strings,
            logging_on,
            environment,
            log_message,
            || Ok(()),
        )
    }
}

/// `eventModeUsed` is refused (hasEventMode="false": the controller's samples are handled
/// inside fmi3DoStep), as is a non-empty list of required intermediate variables
/// (providesIntermediateUpdate="false"); `earlyReturnAllowed` is accepted and never used.
pub unsafe fn instantiate_co_simulation<S: Slave>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3UnusedCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let extra = || {
        if flag(event_mode_used) {
            return Err(format!(
                "{F}: eventModeUsed = true, but this FMU has no event mode in Co-Simulation (hasEventMode=\"false\")"
            ));
        }
        if n_required_intermediate_variables > 0 {
            return Err(format!(
                "{F}: nRequiredIntermediateVariables = {n_required_intermediate_variables}, but this FMU has no intermediate update (providesIntermediateUpdate=\"false\")"
            ));
        }
        Ok(())
    };
    let strings = (instance_name, instantiation_token, resource_path);
    // SAFETY: forwarded contract.
    unsafe {
        instantiate::<S>(
            F,
            false,
            strings,
            logging_on,
            environment,
            log_message,
            extra,
        )
    }
}

/// Scheduled Execution is not offered (no `<ScheduledExecution>` in modelDescription.xml): the
/// refusal is logged and the answer is NULL.
pub unsafe fn instantiate_scheduled_execution<S: Slave>(
    _instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3UnusedCallback,
    _lock_preemption: fmi3UnusedCallback,
    _unlock_preemption: fmi3UnusedCallback,
) -> fmi3Instance {
    guard(|| {
        let sink = Sink::Plain {
            log: log_message,
            environment,
        };
        Logger::with_sink(sink, "?", flag(logging_on)).error(
            "fmi3InstantiateScheduledExecution: not supported (this FMU offers Co-Simulation and Model Exchange only)",
        );
        ptr::null_mut()
    })
}

pub unsafe fn free_instance<S: Slave>(c: fmi3Instance) {
    // SAFETY: forwarded contract.
    unsafe { fmi2::api::free_instance_as::<S>("fmi3FreeInstance", c) }
}

/// FMI 2.0's fmi2SetupExperiment and fmi2EnterInitializationMode in one call, with the same
/// checks (start finite, tolerance > 0, stop ≥ start).
pub unsafe fn enter_initialization_mode<S: Slave>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3EnterInitializationMode";
    let (tol, stop) = (
        i32::from(flag(tolerance_defined)),
        i32::from(flag(stop_time_defined)),
    );
    let setup = fmi2_call!(fmi2::api::setup_experiment_as::<S>(
        F, c, tol, tolerance, start_time, stop, stop_time
    ));
    if setup != fmi3OK {
        return setup;
    }
    fmi2_call!(fmi2::api::enter_initialization_mode_as::<S>(F, c))
}

/// Co-Simulation goes to Step Mode, Model Exchange to Event Mode.
pub unsafe fn exit_initialization_mode<S: Slave>(c: fmi3Instance) -> fmi3Status {
    fmi2_call!(fmi2::api::exit_initialization_mode_as::<S>(
        "fmi3ExitInitializationMode",
        c
    ))
}

pub unsafe fn terminate<S: Slave>(c: fmi3Instance) -> fmi3Status {
    fmi2_call!(fmi2::api::terminate_as::<S>("fmi3Terminate", c))
}

pub unsafe fn reset<S: Slave>(c: fmi3Instance) -> fmi3Status {
    fmi2_call!(fmi2::api::reset_as::<S>("fmi3Reset", c))
}
