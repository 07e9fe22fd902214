//! Generic FMI 2.0 Co-Simulation layer. Knows nothing of any particular model.
//!
//! A model crate implements [`Slave`] with a static table of [`Variable`]s; a cdylib crate
//! writes `fmi2::export_fmu!(MyType);`, which expands to the 34 `extern "C"` functions of
//! the FMI 2.0 common and Co-Simulation API. The same table generates modelDescription.xml,
//! so value references, start values, units and causalities cannot disagree.
//!
//! Module layout:
//! - [`types`]: the C types of `fmi2TypesPlatform.h`/`fmi2FunctionTypes.h`, by hand.
//! - [`variables`]: what a model provides: [`Slave`], [`Variable`], [`Access`], [`Unit`],
//!   [`Experiment`], [`StepError`], [`Log`], and [`validate`] for the table.
//! - [`state`]: the per-instance data: the §4.2.4 state machine and its allowed-state masks,
//!   drift-free time, the logger (categories, `%` escaping), FMU-state snapshots and their
//!   byte format (magic, version, GUID, fields, payload, FNV-1a 64 checksum).
//! - [`boundary`]: the unsafe boundary: `catch_unwind` around every body ([`boundary::OnPanic`]
//!   picks the answer to a panic), NULL/magic/state checks, pointer-to-slice helpers.
//! - [`api`]: one generic `unsafe fn` per C function (`api::do_step::<S>` for `fmi2DoStep`,
//!   ...), with the C argument list; the macro forwards to them one line each.
//! - [`mod@model_description`]: modelDescription.xml from the table ([`model_description()`]).
//! - [`package`]: the `.fmu` zip.
//!
//! Nothing is global: all data lives in the instance behind `fmi2Component`, so many
//! instances, in one thread or many, are independent.
//!
//! `examples/oscillator.rs` is a complete model crate and cdylib in one file.
//!
//! Choices where FMI 2.0.5 leaves room (all covered by the tests in `tests/`):
//! - Only a model's failure (`exit_initialization` or `do_step` returning `Err`) moves the
//!   instance to state `error`; a refused call (bad state, bad argument) answers fmi2Error
//!   and leaves the state as it was. A panic answers fmi2Fatal and moves it to `fatal`,
//!   where only fmi2FreeInstance is accepted (the table lists none, but memory must go).
//! - Errors always reach the logger; warnings, discards and infos only when their category
//!   or `logAll` is enabled. A call during which the model warned returns fmi2Warning.
//! - `currentCommunicationPoint` must equal the FMU's time within
//!   `1e-9 · max(1, |t|)`; the model is stepped from the FMU's own time, kept as
//!   `origin + n·h` while `h` stays bitwise the same. The stop time is stored, not enforced.
//! - fmi2SerializeFMUstate needs `size` ≥ the answer of fmi2SerializedFMUstateSize;
//!   fmi2DeSerializeFMUstate needs exactly that many bytes.
//! - fmi2Instantiate also refuses a variable table that [`validate`] rejects.
//! - Build the cdylib with `panic = "unwind"` (the default): with `abort` no panic can be
//!   caught and turned into fmi2Fatal.

pub mod api;
pub mod boundary;
pub mod model_description;
pub mod package;
pub mod state;
pub mod types;
pub mod variables;

pub use model_description::model_description;
pub use package::write_fmu;
pub use variables::{
    validate, Access, Causality, Dependencies, Experiment, Log, Slave, StepError, Unit,
    Variability, Variable,
};

/// Exports the 34 FMI 2.0 Co-Simulation functions for slave type `$t` (use once per cdylib).
#[macro_export]
macro_rules! export_fmu {
    ($t:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        const _: () = {
            use ::std::os::raw::c_char;
            use $crate::api;
            use $crate::types::*;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                api::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                api::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                unsafe { api::set_debug_logging::<$t>(c, on, n, cats) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                log: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { api::instantiate::<$t>(name, ty, guid, res, f, visible, log) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { api::free_instance::<$t>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_def: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_def: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe { api::setup_experiment::<$t>(c, tol_def, tol, start, stop_def, stop) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { api::enter_initialization_mode::<$t>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { api::exit_initialization_mode::<$t>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { api::terminate::<$t>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { api::reset::<$t>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { api::get_real::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { api::get_integer::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::get_boolean::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { api::get_string::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { api::set_real::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { api::set_integer::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::set_boolean::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                unsafe { api::set_string::<$t>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::get_fmu_state::<$t>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::set_fmu_state::<$t>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::free_fmu_state::<$t>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { api::serialized_fmu_state_size::<$t>(c, s, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { api::serialize_fmu_state::<$t>(c, s, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::deserialize_fmu_state::<$t>(c, bytes, size, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                u: *const fmi2ValueReference,
                nu: usize,
                k: *const fmi2ValueReference,
                nk: usize,
                dk: *const fmi2Real,
                du: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { api::get_directional_derivative::<$t>(c, u, nu, k, nk, dk, du) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { api::set_real_input_derivatives::<$t>(c, vr, n, order, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { api::get_real_output_derivatives::<$t>(c, vr, n, order, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::do_step::<$t>(c, t, h, no_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { api::cancel_step::<$t>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { api::get_status::<$t>(c, s, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { api::get_real_status::<$t>(c, s, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { api::get_integer_status::<$t>(c, s, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::get_boolean_status::<$t>(c, s, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { api::get_string_status::<$t>(c, s, v) }
            }
        };
    };
}
