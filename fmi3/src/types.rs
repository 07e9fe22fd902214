//! FMI 3.0 C types, hand-written from `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h` (for the
//! same reason as `fmi2::types`: no bindgen, no crate exporting its own `fmi3*` symbols).
//!
//! `fmi3Boolean` and `fmi3Clock` are C `bool`s, read here as a byte: a Rust `bool` holding a
//! foreign value other than 0 or 1 would be undefined behaviour, a byte never is (any
//! non-zero byte is true). Enumerations passed by value are `c_int`s.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::os::raw::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// A C `bool`, read as a byte.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// A C `bool`, read as a byte.
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Status`, transparent over `int`: the same numbers as `fmi2Status` (FMI 3.0 has no
/// Pending).
#[repr(transparent)]
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug, Hash)]
pub struct fmi3Status(pub c_int);

pub const fmi3OK: fmi3Status = fmi3Status(0);
pub const fmi3Warning: fmi3Status = fmi3Status(1);
pub const fmi3Discard: fmi3Status = fmi3Status(2);
pub const fmi3Error: fmi3Status = fmi3Status(3);
pub const fmi3Fatal: fmi3Status = fmi3Status(4);

impl From<fmi2::types::fmi2Status> for fmi3Status {
    /// OK, Warning, Discard, Error and Fatal have the same numbers in both versions.
    fn from(s: fmi2::types::fmi2Status) -> Self {
        fmi3Status(s.0)
    }
}

impl fmi2::boundary::OnPanic for fmi3Status {
    fn on_panic() -> Self {
        fmi3Fatal
    }
}

pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

/// `fmi3LogMessageCallback(instanceEnvironment, status, category, message)`.
pub type fmi3LogMessageCallback = Option<fmi2::state::PlainLogger>;
/// `fmi3IntermediateUpdateCallback`, `fmi3ClockUpdateCallback`, `fmi3LockPreemptionCallback`
/// and `fmi3UnlockPreemptionCallback`: accepted as plain pointers and never called (this layer
/// has no intermediate update, no clocks and no scheduled execution).
pub type fmi3UnusedCallback = *const c_void;

pub const fmi3Version: &std::ffi::CStr = c"3.0";
