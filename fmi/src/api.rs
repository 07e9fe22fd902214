//! The 34 functions of the FMI 2.0 common and Co-Simulation API as generic Rust functions,
//! one per C function, with the C argument list. `export_fmu!` forwards each exported
//! symbol to the function here of the same name (snake case).
//!
//! # Safety
//! Every `unsafe fn` here has the contract of the C function it implements (FMI 2.0.5 §2.1
//! and §4.2): pointers are NULL or valid for the given lengths, strings are NUL-terminated,
//! and a component is NULL or one that `instantiate::<S>` returned and that was not freed.
//! NULL pointers are checked and answered with fmi2Error.
#![allow(
    clippy::missing_safety_doc,
    clippy::too_many_arguments,
    non_upper_case_globals
)]

use std::os::raw::c_char;
use std::path::PathBuf;
use std::ptr;

use crate::boundary::{c_str, guard, null_arg, out, slice, slice_mut, with_instance};
use crate::state::{self, allowed, Data, Instance, Logger, ModelLog, Snapshot, State};
use crate::types::*;
use crate::variables::{Access, Causality, Slave, StepError, Variability, Variable};

/// How close `currentCommunicationPoint` must be to the instance's own time:
/// `1e-9 · max(1, |time|)`, far above the rounding a master accumulates by adding step
/// sizes (about 1e-16 per step) and far below any sensible step size.
pub fn time_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}

fn fail(inst: &Instance<impl Slave>, msg: &str) -> fmi2Status {
    inst.logger.error(msg);
    fmi2Error
}

fn status_of(r: Result<fmi2Status, String>, inst: &Instance<impl Slave>) -> fmi2Status {
    r.unwrap_or_else(|msg| fail(inst, &msg))
}

// ---------------------------------------------------------------------------------------
// Inquire platform and version, logging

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
    const F: &str = "fmi2SetDebugLogging";
    with_instance::<S>(c, F, allowed::SET_DEBUG_LOGGING, |inst| {
        let on = logging_on != fmi2False;
        let r = (|| {
            let names = unsafe { slice(categories, n_categories, F, "categories") }?;
            let mut enabled = inst.logger.enabled;
            if names.is_empty() {
                enabled = [on; state::CATEGORIES.len()];
            }
            for (i, &p) in names.iter().enumerate() {
                let name =
                    unsafe { c_str(p) }.ok_or_else(|| null_arg(F, &format!("categories[{i}]")))?;
                let k = state::CATEGORIES
                    .iter()
                    .position(|(n, _)| *n == name)
                    .ok_or_else(|| format!("{F}: unknown log category {name:?}"))?;
                enabled[k] = on;
            }
            inst.logger.enabled = enabled;
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

// ---------------------------------------------------------------------------------------
// Creation and destruction

/// `fmuResourceLocation` as a path: `file:///p`, `file://localhost/p` or `file:/p`,
/// percent-decoded.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("fmuResourceLocation {uri:?} is not a file: URI"))?;
    let path = match rest.strip_prefix("//") {
        Some(auth_path) => {
            let slash = auth_path.find('/').unwrap_or(auth_path.len());
            let (host, path) = auth_path.split_at(slash);
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!("fmuResourceLocation {uri:?} names a remote host"));
            }
            path
        }
        None => rest,
    };
    if !path.starts_with('/') {
        return Err(format!("fmuResourceLocation {uri:?} has no absolute path"));
    }
    let bytes = path.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = path
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("fmuResourceLocation {uri:?}: bad %-escape"))?;
            decoded.push(hex);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    #[cfg(unix)]
    let path = {
        use std::os::unix::ffi::OsStringExt;
        std::ffi::OsString::from_vec(decoded)
    };
    // Elsewhere a path is Unicode (H1's crate-based decoding replaces this).
    #[cfg(not(unix))]
    let path: std::ffi::OsString = String::from_utf8(decoded)
        .map_err(|_| format!("fmuResourceLocation {uri:?} is not UTF-8"))?
        .into();
    Ok(PathBuf::from(path))
}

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
        // The struct is only valid during this call: copy it.
        let callbacks = unsafe { *functions };
        let name = unsafe { c_str(instance_name) };
        let logger = Logger::new(
            callbacks,
            name.as_deref().unwrap_or("?"),
            logging_on != fmi2False,
        );
        let r = (|| {
            let name = name.ok_or_else(|| null_arg(F, "instanceName"))?;
            if name.is_empty() {
                return Err(format!("{F}: instanceName is empty"));
            }
            if fmu_type != fmi2CoSimulation {
                return Err(format!(
                    "{F}: fmuType {fmu_type} is not fmi2CoSimulation; this FMU only supports Co-Simulation"
                ));
            }
            let guid = unsafe { c_str(fmu_guid) }.ok_or_else(|| null_arg(F, "fmuGUID"))?;
            crate::variables::validate::<S>()
                .map_err(|e| format!("{F}: the FMU's variable table is invalid:\n{e}"))?;
            if guid != S::GUID {
                return Err(format!("{F}: fmuGUID {guid:?} differs from {:?}", S::GUID));
            }
            let resource_dir = match unsafe { c_str(fmu_resource_location) } {
                None => None,
                Some(uri) => Some(resource_path(&uri).map_err(|e| format!("{F}: {e}"))?),
            };
            Ok(resource_dir)
        })();
        match r {
            Ok(resource_dir) => {
                let inst = Box::new(Instance {
                    magic: state::INSTANCE_MAGIC,
                    data: Data::<S>::fresh(),
                    logger,
                    resource_dir,
                });
                Box::into_raw(inst) as fmi2Component
            }
            Err(msg) => {
                logger.error(&msg);
                ptr::null_mut()
            }
        }
    })
}

pub unsafe fn free_instance<S: Slave>(c: fmi2Component) {
    let mut accepted = false;
    let _ = with_instance::<S>(c, "fmi2FreeInstance", allowed::FREE_INSTANCE, |inst| {
        inst.magic = 0;
        accepted = true;
        fmi2OK
    });
    if accepted {
        // Accepted by the prologue: a live instance made by `instantiate::<S>`.
        guard(|| drop(unsafe { Box::from_raw(c as *mut Instance<S>) }))
    }
}

// ---------------------------------------------------------------------------------------
// Initialization, termination, reset

pub unsafe fn setup_experiment<S: Slave>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetupExperiment";
    with_instance::<S>(c, F, allowed::SETUP_EXPERIMENT, |inst| {
        let tolerance = (tolerance_defined != fmi2False).then_some(tolerance);
        let stop_time = (stop_time_defined != fmi2False).then_some(stop_time);
        if !start_time.is_finite() {
            return fail(
                inst,
                &format!("{F}: startTime = {start_time} is not finite"),
            );
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return fail(
                    inst,
                    &format!("{F}: tolerance = {tol} must be finite and > 0"),
                );
            }
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return fail(
                    inst,
                    &format!(
                        "{F}: stopTime = {stop} must be finite and >= startTime = {start_time}"
                    ),
                );
            }
        }
        let d = &mut inst.data;
        d.tolerance = tolerance;
        d.start_time = start_time;
        d.stop_time = stop_time;
        d.time = start_time;
        d.last_successful_time = start_time;
        fmi2OK
    })
}

pub unsafe fn enter_initialization_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    with_instance::<S>(
        c,
        "fmi2EnterInitializationMode",
        allowed::ENTER_INITIALIZATION_MODE,
        |inst| {
            inst.data.state = State::InitializationMode;
            fmi2OK
        },
    )
}

pub unsafe fn exit_initialization_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2ExitInitializationMode";
    with_instance::<S>(c, F, allowed::EXIT_INITIALIZATION_MODE, |inst| {
        let mut log = ModelLog {
            logger: &inst.logger,
            warned: false,
        };
        let d = &mut inst.data;
        match d
            .slave
            .exit_initialization(d.start_time, d.tolerance, &mut log)
        {
            Ok(()) => {
                let warned = log.warned;
                d.state = State::StepComplete;
                d.time = d.start_time;
                d.origin = d.start_time;
                d.step = 0.0;
                d.steps = 0;
                d.terminated = false;
                d.last_successful_time = d.start_time;
                if warned {
                    fmi2Warning
                } else {
                    fmi2OK
                }
            }
            Err(msg) => {
                d.state = State::Error;
                fail(inst, &format!("{F}: {msg}"))
            }
        }
    })
}

pub unsafe fn terminate<S: Slave>(c: fmi2Component) -> fmi2Status {
    with_instance::<S>(c, "fmi2Terminate", allowed::TERMINATE, |inst| {
        inst.data.state = State::Terminated;
        fmi2OK
    })
}

pub unsafe fn reset<S: Slave>(c: fmi2Component) -> fmi2Status {
    with_instance::<S>(c, "fmi2Reset", allowed::RESET, |inst| {
        inst.data = Data::fresh();
        fmi2OK
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

/// The variable behind `vr` if it has type `ty`, else a message naming the reference.
fn lookup<S: Slave>(
    func: &str,
    vr: fmi2ValueReference,
    ty: &str,
) -> Result<&'static Variable<S>, String> {
    S::variables()
        .get(vr as usize)
        .filter(|v| v.access.type_name() == ty)
        .ok_or_else(|| format!("{func}: unknown value reference {vr} (no {ty} variable has it)"))
}

/// Whether `v` may be set in `state` (table of §4.2.4 and its footnotes).
fn check_settable<S>(
    func: &str,
    vr: fmi2ValueReference,
    v: &Variable<S>,
    state: State,
) -> Result<(), String> {
    let who = format!("{func}: variable {:?} (value reference {vr})", v.name);
    match (v.causality, v.variability, state) {
        (Causality::Output | Causality::Local, ..) => Err(format!(
            "{who} has causality {} and cannot be set",
            v.causality.as_str()
        )),
        (Causality::Parameter, Variability::Fixed, State::StepComplete) => Err(format!(
            "{who} is a fixed parameter and cannot be set after initialization"
        )),
        (Causality::Parameter | Causality::Input, ..) if !v.access.has_setter() => {
            Err(format!("{who} has no setter in the model's table"))
        }
        (Causality::Parameter | Causality::Input, ..) => Ok(()),
    }
}

fn check_range<S>(
    func: &str,
    vr: fmi2ValueReference,
    v: &Variable<S>,
    x: f64,
) -> Result<(), String> {
    let who = format!("{func}: variable {:?} (value reference {vr})", v.name);
    if !x.is_finite() {
        return Err(format!("{who}: value {x} is not finite"));
    }
    if let Some(lo) = v.min.filter(|&lo| x < lo) {
        return Err(format!("{who}: value {x} is below min = {lo}"));
    }
    if let Some(hi) = v.max.filter(|&hi| x > hi) {
        return Err(format!("{who}: value {x} is above max = {hi}"));
    }
    Ok(())
}

/// Shared body of the three typed getters.
unsafe fn get_values<S: Slave, T>(
    c: fmi2Component,
    func: &'static str,
    ty: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    read: impl Fn(&Access<S>, &S) -> T,
) -> fmi2Status {
    with_instance::<S>(c, func, allowed::GET, |inst| {
        let r = (|| {
            let vrs = unsafe { slice(vr, nvr, func, "vr") }?;
            let values = unsafe { slice_mut(value, nvr, func, "value") }?;
            let vars = vrs
                .iter()
                .map(|&r| lookup::<S>(func, r, ty))
                .collect::<Result<Vec<_>, _>>()?;
            for (slot, v) in values.iter_mut().zip(vars) {
                *slot = read(&v.access, &inst.data.slave);
            }
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

/// Shared body of the three typed setters: validate every value, then apply all.
unsafe fn set_values<S: Slave, T: Copy>(
    c: fmi2Component,
    func: &'static str,
    ty: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    range: impl Fn(T) -> Option<f64>,
    write: impl Fn(&Access<S>, &mut S, T),
) -> fmi2Status {
    with_instance::<S>(c, func, allowed::SET, |inst| {
        let r = (|| {
            let vrs = unsafe { slice(vr, nvr, func, "vr") }?;
            let values = unsafe { slice(value, nvr, func, "value") }?;
            let mut checked = Vec::with_capacity(nvr);
            for (&r, &x) in vrs.iter().zip(values) {
                let v = lookup::<S>(func, r, ty)?;
                check_settable(func, r, v, inst.data.state)?;
                if let Some(x) = range(x) {
                    check_range(func, r, v, x)?;
                }
                checked.push((v, x));
            }
            for (v, x) in checked {
                write(&v.access, &mut inst.data.slave, x);
            }
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

pub unsafe fn get_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values::<S, _>(c, "fmi2GetReal", "Real", vr, nvr, value, |a, s| match a {
        Access::Real { get, .. } => get(s),
        _ => unreachable!("lookup checked the type"),
    })
}

pub unsafe fn get_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values::<S, _>(
        c,
        "fmi2GetInteger",
        "Integer",
        vr,
        nvr,
        value,
        |a, s| match a {
            Access::Integer { get, .. } => get(s),
            _ => unreachable!("lookup checked the type"),
        },
    )
}

pub unsafe fn get_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values::<S, _>(
        c,
        "fmi2GetBoolean",
        "Boolean",
        vr,
        nvr,
        value,
        |a, s| match a {
            Access::Boolean { get, .. } => fmi2Boolean::from(get(s)),
            _ => unreachable!("lookup checked the type"),
        },
    )
}

/// The model has no String variables: every value reference is unknown.
pub unsafe fn get_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    get_values::<S, _>(c, "fmi2GetString", "String", vr, nvr, value, |_, _| {
        ptr::null()
    })
}

pub unsafe fn set_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values::<S, _>(c, "fmi2SetReal", "Real", vr, nvr, value, Some, |a, s, x| {
        if let Access::Real { set: Some(set), .. } = a {
            set(s, x)
        }
    })
}

pub unsafe fn set_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values::<S, _>(
        c,
        "fmi2SetInteger",
        "Integer",
        vr,
        nvr,
        value,
        |x| Some(f64::from(x)),
        |a, s, x| {
            if let Access::Integer { set: Some(set), .. } = a {
                set(s, x)
            }
        },
    )
}

pub unsafe fn set_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values::<S, _>(
        c,
        "fmi2SetBoolean",
        "Boolean",
        vr,
        nvr,
        value,
        |_| None,
        |a, s, x| {
            if let Access::Boolean { set: Some(set), .. } = a {
                set(s, x != fmi2False)
            }
        },
    )
}

/// The model has no String variables: every value reference is unknown.
pub unsafe fn set_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set_values::<S, _>(
        c,
        "fmi2SetString",
        "String",
        vr,
        nvr,
        value,
        |_| None,
        |_, _, _| {},
    )
}

// ---------------------------------------------------------------------------------------
// FMU state

/// `p` as a snapshot made by this layer for model `S`, or a message.
unsafe fn snapshot<'a, S: Slave>(
    p: fmi2FMUstate,
    func: &str,
) -> Result<&'a mut Snapshot<S>, String> {
    let s = p as *mut Snapshot<S>;
    if s.is_null() {
        return Err(null_arg(func, "FMUstate"));
    }
    if !s.is_aligned() {
        return Err(format!("{func}: FMUstate was not made by this FMU"));
    }
    let snap = unsafe { &mut *s };
    if snap.magic != state::SNAPSHOT_MAGIC || snap.guid != S::GUID {
        return Err(format!(
            "{func}: FMUstate was not made by this FMU (or was freed)"
        ));
    }
    Ok(snap)
}

/// Stores `data` in `*slot`: in place if it already holds a snapshot, else in a new one.
unsafe fn store<S: Slave>(
    slot: &mut fmi2FMUstate,
    data: Data<S>,
    func: &str,
) -> Result<(), String> {
    if slot.is_null() {
        let snap = Box::new(Snapshot {
            magic: state::SNAPSHOT_MAGIC,
            guid: S::GUID,
            data,
        });
        *slot = Box::into_raw(snap) as fmi2FMUstate;
    } else {
        unsafe { snapshot::<S>(*slot, func) }?.data = data;
    }
    Ok(())
}

pub unsafe fn get_fmu_state<S: Slave>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    with_instance::<S>(c, F, allowed::FMU_STATE, |inst| {
        let r = (|| {
            let slot = unsafe { out(fmu_state, F, "FMUstate") }?;
            unsafe { store(slot, inst.data.clone(), F) }?;
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

pub unsafe fn set_fmu_state<S: Slave>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    with_instance::<S>(c, F, allowed::FMU_STATE, |inst| {
        let r = (|| {
            let snap = unsafe { snapshot::<S>(fmu_state, F) }?;
            inst.data = snap.data.clone();
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

pub unsafe fn free_fmu_state<S: Slave>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with_instance::<S>(c, F, allowed::FMU_STATE, |inst| {
        let r = (|| {
            let slot = unsafe { out(fmu_state, F, "FMUstate") }?;
            if slot.is_null() {
                return Ok(fmi2OK);
            }
            let snap = unsafe { snapshot::<S>(*slot, F) }?;
            snap.magic = 0;
            drop(unsafe { Box::from_raw(snap as *mut Snapshot<S>) });
            *slot = ptr::null_mut();
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

pub unsafe fn serialized_fmu_state_size<S: Slave>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance::<S>(c, F, allowed::FMU_STATE, |inst| {
        let r = (|| {
            let snap = unsafe { snapshot::<S>(fmu_state, F) }?;
            let size = unsafe { out(size, F, "size") }?;
            *size = state::encode(&snap.data).len();
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

/// `size` must be at least what fmi2SerializedFMUstateSize answered; exactly that many
/// bytes are written.
pub unsafe fn serialize_fmu_state<S: Slave>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with_instance::<S>(c, F, allowed::FMU_STATE, |inst| {
        let r = (|| {
            let snap = unsafe { snapshot::<S>(fmu_state, F) }?;
            let bytes = state::encode(&snap.data);
            if size < bytes.len() {
                return Err(format!(
                    "{F}: size = {size} is less than the {} bytes needed",
                    bytes.len()
                ));
            }
            let dst = unsafe {
                slice_mut(
                    serialized_state as *mut u8,
                    bytes.len(),
                    F,
                    "serializedState",
                )
            }?;
            dst.copy_from_slice(&bytes);
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

/// `size` must be exactly the serialized length. On any error nothing is allocated and
/// `*FMUstate` is unchanged.
pub unsafe fn deserialize_fmu_state<S: Slave>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_instance::<S>(c, F, allowed::FMU_STATE, |inst| {
        let r = (|| {
            let bytes =
                unsafe { slice(serialized_state as *const u8, size, F, "serializedState") }?;
            let slot = unsafe { out(fmu_state, F, "FMUstate") }?;
            if !slot.is_null() {
                unsafe { snapshot::<S>(*slot, F) }?;
            }
            let data = state::decode::<S>(bytes).map_err(|e| format!("{F}: {e}"))?;
            unsafe { store(slot, data, F) }?;
            Ok(fmi2OK)
        })();
        status_of(r, inst)
    })
}

// ---------------------------------------------------------------------------------------
// Unclaimed capabilities

unsafe fn unsupported<S: Slave>(c: fmi2Component, func: &str, mask: u16, why: &str) -> fmi2Status {
    with_instance::<S>(c, func, mask, |inst| {
        fail(inst, &format!("{func}: not supported ({why})"))
    })
}

pub unsafe fn get_directional_derivative<S: Slave>(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<S>(
        c,
        "fmi2GetDirectionalDerivative",
        allowed::GET,
        "providesDirectionalDerivative=\"false\"",
    )
}

pub unsafe fn set_real_input_derivatives<S: Slave>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported::<S>(
        c,
        "fmi2SetRealInputDerivatives",
        allowed::SET_REAL_INPUT_DERIVATIVES,
        "canInterpolateInputs=\"false\"",
    )
}

pub unsafe fn get_real_output_derivatives<S: Slave>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<S>(
        c,
        "fmi2GetRealOutputDerivatives",
        allowed::GET_REAL_OUTPUT_DERIVATIVES,
        "maxOutputDerivativeOrder=\"0\"",
    )
}

pub unsafe fn cancel_step<S: Slave>(c: fmi2Component) -> fmi2Status {
    // Only allowed in stepInProgress, which a synchronous FMU never reaches.
    unsupported::<S>(
        c,
        "fmi2CancelStep",
        allowed::CANCEL_STEP,
        "canRunAsynchronuously=\"false\"",
    )
}

// ---------------------------------------------------------------------------------------
// Stepping

/// `noSetFMUStatePriorToCurrentPoint` is ignored. The model is stepped from the instance's
/// own (drift-free) time, which `currentCommunicationPoint` must match within
/// [`time_tolerance`].
pub unsafe fn do_step<S: Slave>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2DoStep";
    with_instance::<S>(c, F, allowed::DO_STEP, |inst| {
        let (t, h) = (current_communication_point, communication_step_size);
        let now = inst.data.time;
        if !(h.is_finite() && h > 0.0) {
            return fail(
                inst,
                &format!("{F}: communicationStepSize = {h} must be finite and > 0"),
            );
        }
        if !t.is_finite() || (t - now).abs() > time_tolerance(now) {
            return fail(
                inst,
                &format!("{F}: currentCommunicationPoint = {t} differs from the FMU's time {now}"),
            );
        }
        if let Some(stop) = inst.data.stop_time {
            if t + h > stop + time_tolerance(stop) {
                return fail(
                    inst,
                    &format!("{F}: currentCommunicationPoint + communicationStepSize = {} passes the stopTime {stop} of fmi2SetupExperiment", t + h),
                );
            }
        }
        let mut log = ModelLog {
            logger: &inst.logger,
            warned: false,
        };
        let d = &mut inst.data;
        match d.slave.do_step(now, h, &mut log) {
            Ok(()) => {
                let warned = log.warned;
                d.advance(h);
                if warned {
                    fmi2Warning
                } else {
                    fmi2OK
                }
            }
            Err(StepError::Discard(msg)) => {
                d.state = State::StepFailed;
                d.terminated = true;
                d.last_successful_time = now;
                inst.logger.log(
                    fmi2Discard,
                    &format!("{F}: step from t = {now} discarded: {msg}"),
                );
                fmi2Discard
            }
            Err(StepError::Error(msg)) => {
                d.state = State::Error;
                fail(inst, &format!("{F}: step from t = {now} failed: {msg}"))
            }
        }
    })
}

// ---------------------------------------------------------------------------------------
// Status

unsafe fn status_query<S: Slave, T>(
    c: fmi2Component,
    func: &'static str,
    value: *mut T,
    answer: impl FnOnce(&Data<S>) -> Result<T, String>,
) -> fmi2Status {
    with_instance::<S>(c, func, allowed::GET_STATUS, |inst| {
        let r = (|| {
            let slot = unsafe { out(value, func, "value") }?;
            *slot = answer(&inst.data)?;
            Ok(fmi2OK)
        })();
        status_of(r, inst)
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

pub unsafe fn get_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    status_query::<S, _>(c, F, value, |_| {
        Err(format!(
            "{F}: {} is not provided (steps are synchronous: canRunAsynchronuously=\"false\")",
            kind_name(s)
        ))
    })
}

pub unsafe fn get_real_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    status_query::<S, _>(c, F, value, |d| match s {
        fmi2LastSuccessfulTime => Ok(d.last_successful_time),
        _ => Err(format!("{F}: {} is not a Real status", kind_name(s))),
    })
}

pub unsafe fn get_integer_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    status_query::<S, _>(c, F, value, |_| {
        Err(format!("{F}: {} is not an Integer status", kind_name(s)))
    })
}

pub unsafe fn get_boolean_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    status_query::<S, _>(c, F, value, |d| match s {
        fmi2Terminated => Ok(fmi2Boolean::from(d.terminated)),
        _ => Err(format!("{F}: {} is not a Boolean status", kind_name(s))),
    })
}

pub unsafe fn get_string_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    status_query::<S, _>(c, F, value, |_| {
        Err(format!(
            "{F}: {} is not provided (steps are synchronous: canRunAsynchronuously=\"false\")",
            kind_name(s)
        ))
    })
}
