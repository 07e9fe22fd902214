//! FMI 2.0 C types, hand-written from `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`.
//!
//! Written by hand on purpose: the crates that offer them either run bindgen (libclang at
//! build time) or export their own `fmi2*` symbols, which would clash with `export_fmu!`.
//! Enumerations that C passes by value are plain `c_int` aliases with constants, so no
//! foreign value can ever be an invalid Rust enum.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::os::raw::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
/// A C `int`, not a Rust `bool`.
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status`, transparent over `int` so any value the master hands back stays valid.
#[repr(transparent)]
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug, Hash)]
pub struct fmi2Status(pub c_int);

pub const fmi2OK: fmi2Status = fmi2Status(0);
pub const fmi2Warning: fmi2Status = fmi2Status(1);
pub const fmi2Discard: fmi2Status = fmi2Status(2);
pub const fmi2Error: fmi2Status = fmi2Status(3);
pub const fmi2Fatal: fmi2Status = fmi2Status(4);
pub const fmi2Pending: fmi2Status = fmi2Status(5);

pub type fmi2Type = c_int;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

pub type fmi2StatusKind = c_int;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// The logger is variadic in C; the message is a printf format.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// The logger's type without the `...`, which a Rust function can have.
pub type fmi2CallbackLoggerFixed =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// `f` as an `fmi2CallbackLogger`, for masters and tests written in Rust (stable Rust cannot
/// define a variadic function).
///
/// # Safety
/// The result may only be called with no variadic arguments (this layer never passes any: it
/// escapes `%`), on an ABI that passes the fixed arguments of a variadic call as in a plain call
/// (SysV x86-64, AArch64, Win64: these are pointers and integers).
pub unsafe fn fixed_logger(f: fmi2CallbackLoggerFixed) -> fmi2CallbackLogger {
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    // SAFETY: the same function pointer; the contract above makes the call through it sound.
    Some(unsafe { std::mem::transmute::<fmi2CallbackLoggerFixed, Variadic>(f) })
}

pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

pub const fmi2TypesPlatform: &std::ffi::CStr = c"default";
pub const fmi2Version: &std::ffi::CStr = c"2.0";

/// `fmi2EventInfo` of fmi2NewDiscreteStates (Model Exchange, FMI 2.0.5 §3.2.2).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}
