//! Platform and version, logging, creation and destruction, initialization, termination, reset.

use std::os::raw::c_char;
use std::ptr;

use crate::boundary::{c_str, guard, null_arg, slice, Error};
use crate::resource::resource_path;
use crate::state::{self, allowed, Data, Instance, Logger, ModelLog, State};
use crate::types::*;
use crate::variables::{validate_once, Num, Slave};

pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

pub unsafe fn set_debug_logging<S: Slave>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_debug_logging_as::<S>(
            "fmi2SetDebugLogging",
            c,
            logging_on,
            n_categories,
            categories,
        )
    }
}

/// [`set_debug_logging`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn set_debug_logging_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    on_instance!(c, func, allowed::SET_DEBUG_LOGGING, |inst| {
        let on = logging_on != fmi2False;
        // SAFETY: the master passes `n_categories` strings at `categories`.
        let names = unsafe { slice(categories, n_categories, func, "categories") }?;
        let mut enabled = inst.logger.enabled.get();
        if names.is_empty() {
            enabled = [on; state::CATEGORIES.len()];
        }
        for (i, &p) in names.iter().enumerate() {
            // SAFETY: each entry is NULL or a NUL-terminated string.
            let name =
                unsafe { c_str(p) }.ok_or_else(|| null_arg(func, &format!("categories[{i}]")))?;
            let k = state::CATEGORIES
                .iter()
                .position(|(n, _)| *n == name)
                .ok_or_else(|| format!("{func}: unknown log category {name:?}"))?;
            enabled[k] = on;
        }
        inst.logger.enabled.set(enabled);
        Ok(fmi2OK)
    })
}

/// The checks of fmi2Instantiate that can fail; the resource location is not one of them.
fn check_instantiate<S: Slave>(
    name: Option<&str>,
    fmu_type: fmi2Type,
    guid: Option<String>,
) -> Result<(), Error> {
    const F: &str = "fmi2Instantiate";
    let name = name.ok_or_else(|| null_arg(F, "instanceName"))?;
    if name.is_empty() {
        return Err(format!("{F}: instanceName is empty").into());
    }
    let model_exchange = S::MODEL_EXCHANGE.is_some();
    if fmu_type == fmi2ModelExchange && !model_exchange {
        return Err(format!(
            "{F}: fmuType {fmu_type} is not fmi2CoSimulation; this FMU only supports Co-Simulation"
        )
        .into());
    }
    if fmu_type != fmi2CoSimulation && fmu_type != fmi2ModelExchange {
        return Err(format!(
            "{F}: fmuType {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
        )
        .into());
    }
    let guid = guid.ok_or_else(|| null_arg(F, "fmuGUID"))?;
    validate_once::<S>().map_err(|e| format!("{F}: the FMU's variable table is invalid:\n{e}"))?;
    if guid != S::GUID {
        return Err(format!("{F}: fmuGUID {guid:?} differs from {:?}", S::GUID).into());
    }
    Ok(())
}

/// A NULL or unusable `fmuResourceLocation` is logged (a warning) and the instance goes on
/// without a resource directory: these models need none.
pub unsafe fn instantiate<S: Slave>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    guard(|| {
        const F: &str = "fmi2Instantiate";
        if functions.is_null() || !functions.is_aligned() {
            return ptr::null_mut();
        }
        // SAFETY: non-null and aligned; the struct is only valid during this call: copy it.
        let callbacks = unsafe { *functions };
        // SAFETY: the three strings are NULL or NUL-terminated (the C contract).
        let (name, guid, location) = unsafe {
            (
                c_str(instance_name),
                c_str(fmu_guid),
                c_str(fmu_resource_location),
            )
        };
        let logger = Logger::new(
            callbacks,
            name.as_deref().unwrap_or("?"),
            logging_on != fmi2False,
        );
        if let Err(Error(msg)) = check_instantiate::<S>(name.as_deref(), fmu_type, guid) {
            logger.error(&msg);
            return ptr::null_mut();
        }
        let resource_dir = match location.as_deref().map(resource_path) {
            Some(Ok(dir)) => Some(dir),
            Some(Err(e)) => {
                logger.log(
                    fmi2Warning,
                    &format!("{F}: {e}; going on without a resource directory (none is needed)"),
                );
                None
            }
            None => {
                logger.log(
                    fmi2OK,
                    &format!("{F}: fmuResourceLocation is NULL; none is needed"),
                );
                None
            }
        };
        let me = fmu_type == fmi2ModelExchange;
        Box::into_raw(Box::new(Instance::<S>::new(logger, resource_dir, me))) as fmi2Component
    })
}

/// Refused (fmi2Error logged, nothing freed) when called from inside another call on the same
/// instance, e.g. by its logger: the outer call still uses the memory.
pub unsafe fn free_instance<S: Slave>(c: fmi2Component) {
    // SAFETY: forwarded contract.
    unsafe { free_instance_as::<S>("fmi2FreeInstance", c) }
}

/// [`free_instance`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn free_instance_as<S: Slave>(func: &'static str, c: fmi2Component) {
    let mut accepted = false;
    let _ = on_instance!(c, func, allowed::FREE_INSTANCE, |_inst| {
        accepted = true;
        Ok(fmi2OK)
    });
    if accepted {
        guard(|| {
            let p = c.cast::<Instance<S>>();
            // SAFETY: accepted by the prologue: a live, idle instance made by
            // `instantiate::<S>`. The volatile store clears the magic so that a second free of
            // the same pointer is refused while the allocator has not reused the memory.
            unsafe {
                ptr::write_volatile(&raw mut (*p).magic, 0);
                drop(Box::from_raw(p));
            }
        });
    }
}

pub unsafe fn setup_experiment<S: Slave>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        setup_experiment_as::<S>(
            "fmi2SetupExperiment",
            c,
            tolerance_defined,
            tolerance,
            start_time,
            stop_time_defined,
            stop_time,
        )
    }
}

/// [`setup_experiment`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn setup_experiment_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    on_instance!(c, func, allowed::SETUP_EXPERIMENT, |inst| {
        let tolerance = (tolerance_defined != fmi2False).then_some(tolerance);
        let stop_time = (stop_time_defined != fmi2False).then_some(stop_time);
        if !start_time.is_finite() {
            return Err(format!("{func}: startTime = {} is not finite", Num(start_time)).into());
        }
        if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
            return Err(format!("{func}: tolerance = {} must be finite and > 0", Num(tol)).into());
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return Err(format!(
                "{func}: stopTime = {} must be finite and >= startTime = {}",
                Num(stop),
                Num(start_time)
            )
            .into());
        }
        let d = &mut inst.data;
        d.tolerance = tolerance;
        d.start_time = start_time;
        d.stop_time = stop_time;
        d.time = start_time;
        d.last_successful_time = start_time;
        Ok(fmi2OK)
    })
}

pub unsafe fn enter_initialization_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { enter_initialization_mode_as::<S>("fmi2EnterInitializationMode", c) }
}

/// [`enter_initialization_mode`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn enter_initialization_mode_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
) -> fmi2Status {
    on_instance!(c, func, allowed::ENTER_INITIALIZATION_MODE, |inst| {
        inst.data.state = State::InitializationMode;
        Ok(fmi2OK)
    })
}

pub unsafe fn exit_initialization_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { exit_initialization_mode_as::<S>("fmi2ExitInitializationMode", c) }
}

/// [`exit_initialization_mode`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn exit_initialization_mode_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
) -> fmi2Status {
    on_instance!(c, func, allowed::EXIT_INITIALIZATION_MODE, |inst| {
        let mut log = ModelLog {
            logger: inst.logger,
            warned: false,
        };
        let d = &mut inst.body.data;
        if let Err(msg) = d
            .slave
            .exit_initialization(d.start_time, d.tolerance, &mut log)
        {
            d.state = State::Error;
            return Err(format!("{func}: {msg}").into());
        }
        // Model Exchange: the model refuses here what only its own integrator can do.
        let start_me = S::MODEL_EXCHANGE.filter(|_| inst.model_exchange);
        if let Some(Err(msg)) = start_me.map(|me| (me.start)(&mut d.slave)) {
            d.state = State::Error;
            return Err(format!("{func}: {msg}").into());
        }
        d.state = if start_me.is_some() {
            State::EventMode
        } else {
            State::StepComplete
        };
        d.time = d.start_time;
        d.terminated = false;
        d.last_successful_time = d.start_time;
        Ok(if log.warned { fmi2Warning } else { fmi2OK })
    })
}

pub unsafe fn terminate<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { terminate_as::<S>("fmi2Terminate", c) }
}

/// [`terminate`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn terminate_as<S: Slave>(func: &'static str, c: fmi2Component) -> fmi2Status {
    on_instance!(c, func, allowed::TERMINATE, |inst| {
        inst.data.state = State::Terminated;
        Ok(fmi2OK)
    })
}

pub unsafe fn reset<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { reset_as::<S>("fmi2Reset", c) }
}

/// [`reset`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn reset_as<S: Slave>(func: &'static str, c: fmi2Component) -> fmi2Status {
    on_instance!(c, func, allowed::RESET, |inst| {
        inst.data = Data::fresh();
        Ok(fmi2OK)
    })
}
