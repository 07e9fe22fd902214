//! Generic FMI 2.0 Co-Simulation layer. Knows nothing of any particular model.
//!
//! A model crate implements [`Slave`] with a static table of [`Variable`]s; a cdylib crate
//! writes `fmi2::export_fmu!(MyType);`, which expands to the 44 `extern "C"` functions of
//! the FMI 2.0 common, Co-Simulation and Model Exchange API. The same table generates modelDescription.xml,
//! so value references, start values, units and causalities cannot disagree.
//!
//! ```
//! use fmi2::{Access, Causality, Experiment, Log, Slave, StepError, Variability, Variable};
//!
//! /// A store that integrates its inflow: x' = u.
//! #[derive(Clone)]
//! struct Store { u: f64, x: f64 }
//!
//! static VARIABLES: [Variable<Store>; 2] = [
//!     Variable::new("u", "Inflow", Causality::Input, Variability::Continuous,
//!         Access::Real { get: |s, _| s.u, set: Some(|s, _, v| s.u = v) }),
//!     Variable::new("x", "Content", Causality::Output, Variability::Continuous,
//!         Access::Real { get: |s, _| s.x, set: None }),
//! ];
//!
//! impl Slave for Store {
//!     const MODEL_IDENTIFIER: &'static str = "store";
//!     const GUID: &'static str = fmi2::guid!("store", VARIABLES);
//!     const DESCRIPTION: &'static str = "x' = u";
//!     const DEFAULT_EXPERIMENT: Experiment =
//!         Experiment { start: 0.0, stop: 1.0, step: 0.1, tolerance: None };
//!     const UNITS: &'static [fmi2::Unit] = &[];
//!     fn variables() -> &'static [Variable<Self>] { &VARIABLES }
//!     fn new() -> Self { Store { u: 0.0, x: 0.0 } }
//!     fn exit_initialization(&mut self, _: f64, _: Option<f64>, _: &mut dyn Log) -> Result<(), String> {
//!         Ok(())
//!     }
//!     fn do_step(&mut self, _t: f64, h: f64, _: &mut dyn Log) -> Result<(), StepError> {
//!         self.x += self.u * h;
//!         Ok(())
//!     }
//!     fn serialize(&self, out: &mut Vec<u8>) {
//!         for v in [self.u, self.x] { out.extend_from_slice(&v.to_le_bytes()) }
//!     }
//!     fn deserialize(b: &[u8]) -> Result<Self, String> {
//!         let f = |i: usize| b.get(8 * i..8 * i + 8).map(|c| f64::from_le_bytes(c.try_into().unwrap()));
//!         match (f(0), f(1), b.len()) {
//!             (Some(u), Some(x), 16) => Ok(Store { u, x }),
//!             _ => Err(format!("{} bytes, expected 16", b.len())),
//!         }
//!     }
//! }
//!
//! fmi2::validate::<Store>()?; // what fmi2Instantiate checks of the table
//! let xml = fmi2::model_description::<Store>();
//! assert!(xml.contains(r#"name="u""#) && xml.contains(r#"modelIdentifier="store""#));
//! // In the cdylib crate: fmi2::export_fmu!(Store);
//! # Ok::<(), String>(())
//! ```
//!
//! Module layout:
//! - [`types`]: the C types of `fmi2TypesPlatform.h`/`fmi2FunctionTypes.h`, by hand.
//! - [`variables`]: what a model provides: [`Slave`], [`Variable`] (plain const data: one
//!   accessor `fn(&S, usize)` and an element index per row), [`Access`], [`Unit`],
//!   [`Experiment`], [`StepError`], [`Log`]; [`table()`] to build a static table from shared
//!   parts at compile time, [`guid!`] for a GUID that fingerprints it, and [`validate`].
//! - [`state`]: the per-instance data: the §4.2.4 state machine and its allowed-state masks,
//!   the time, the logger (categories, `%` escaping), the registry of live FMU states and
//!   their byte format (magic, version, GUID, fields, payload, FNV-1a 64 checksum).
//! - [`boundary`]: the unsafe boundary: `catch_unwind` around every body ([`boundary::OnPanic`]
//!   picks the answer to a panic), NULL/magic/re-entry/state checks, and
//!   [`boundary::with_instance`], whose bodies return `Result<fmi2Status, Error>`.
//! - [`api`]: one generic `unsafe fn` per C function (`api::do_step::<S>` for `fmi2DoStep`,
//!   ...), with the C argument list; [`export_fmu!`] holds the one list of the 44 signatures
//!   and forwards each symbol to its function.
//! - [`resource`]: `fmuResourceLocation` URIs as paths, for Windows and Unix.
//! - [`mod@model_description`]: modelDescription.xml from the table ([`model_description()`]).
//! - [`package`]: the `.fmu` zip.
//!
//! Nothing is global but a fixed array of atomics recording which tables passed
//! [`validate`] (so fmi2Instantiate checks a table once per process): all data lives in the
//! instance behind `fmi2Component`, so many instances, in one thread or many, are
//! independent, and no static holds heap memory, so unloading the library leaks nothing.
//!
//! `examples/oscillator.rs` (`fmi/examples/`) is a complete model crate and cdylib in one file:
//! `cargo build -p fmi2 --example oscillator` builds its FMU library, and `fmi/tests/oscillator.rs`
//! loads it through the C ABI and packages it.
//!
//! The FMI 3.0 layer (crate `fmi3`) serves the same [`Slave`] tables through this crate's
//! instance data, state machine states, boundary, checks, FMU-state format and zip: where a
//! body is the same in both versions, [`api`] has it as a `*_as` function taking the name
//! its messages use (`api::set_time_as`, ...), and [`state::Logger`] writes to either version's
//! callback ([`state::Sink`]).
//!
//! Choices where FMI 2.0.5 leaves room (all covered by the tests in `tests/`):
//! - Only a model's failure (`exit_initialization` or `do_step` returning `Err`) moves the
//!   instance to state `error`; a refused call (bad state, bad argument) answers fmi2Error
//!   and leaves the state as it was. A panic answers fmi2Fatal and moves it to `fatal`,
//!   where only fmi2FreeInstance is accepted (the table lists none, but memory must go).
//! - Errors, discards and the reason a run ends always reach the logger; warnings and infos
//!   only when their category or `logAll` is enabled. A model's warning is a message, and the
//!   call answers fmi2OK; only a degraded answer ([`Log::degraded`]) returns fmi2Warning.
//! - The master's time is the truth: a step ends at exactly `currentCommunicationPoint +
//!   communicationStepSize`. `currentCommunicationPoint` must equal the FMU's time within
//!   `1e-9 · max(1, |t|)` ([`api::time_tolerance`]); within it the model integrates from
//!   its own time to the master's `t + h`. A step past the stop time (if one was set) is
//!   refused.
//! - Re-entry: a call on an instance while another call on it is in progress (a logger
//!   calling back, or a second thread) answers fmi2Error and touches nothing. A nested
//!   fmi2FreeInstance is refused, not deferred: the outer call still uses the memory, and
//!   the master may free the instance once that call has returned.
//! - FMU states are registered per instance: fmi2SetFMUstate, fmi2FreeFMUstate and the
//!   serialization functions accept only a state this instance made and has not freed, and
//!   never dereference another pointer (a double free is fmi2Error with a message). States
//!   still live at fmi2FreeInstance are freed with the instance.
//! - fmi2DeSerializeFMUstate runs every restored parameter and input through the checks of
//!   fmi2SetReal (finite, within `[min, max]`), then [`Slave::restored`].
//! - A NULL or unusable `fmuResourceLocation` is logged and the instance has no resource
//!   directory; fmi2Instantiate does not fail for it.
//! - fmi2SerializeFMUstate needs `size` ≥ the answer of fmi2SerializedFMUstateSize;
//!   fmi2DeSerializeFMUstate needs exactly that many bytes.
//! - fmi2Instantiate also refuses a variable table that [`validate`] rejects.
//! - Numbers in messages are shortest round-trip, in exponent form outside [1e-4, 1e6)
//!   ([`variables::Num`]; the same thresholds as the model crate's formatter).
//! - Outputs a model cannot compute for the inputs as set (an input combination outside the
//!   model's domain, an overflow) are refused, never answered with a stand-in number: before
//!   fmi2GetReal/Integer/Boolean read any output they call [`Slave::outputs`], and its
//!   `Err(msg)` answers fmi2Error with `msg` logged and no value written. fmi2Error, not
//!   fmi2Discard: FMI 2.0.5 §2.1.3 defines fmi2Discard in Co-Simulation only for fmi2Set*,
//!   fmi2DoStep and fmi2Get*Status, and a master's reaction to fmi2Error (stop, or restore a
//!   saved FMU state) is the right one for an answer that does not exist. Errors always reach
//!   the logger, so the message is shown even without debug logging (a discard's is not,
//!   §2.1.3). The call is a refusal like a bad argument: the instance keeps its state, and a
//!   master that sets other inputs may ask again. A model's fmi2DoStep reports the same cause
//!   as fmi2Discard (the step cannot be taken with these inputs), as for any failed step.
//! - fmi2SetRealInputDerivatives / fmi2GetRealOutputDerivatives ([`api`]'s `derivatives`) are
//!   claimed by [`Slave::MAX_INPUT_DERIVATIVE_ORDER`] and [`Slave::MAX_OUTPUT_DERIVATIVE_ORDER`]
//!   (0 by default: refused as not supported). An input's derivatives are anchored at the time
//!   they are set, hold until set again, and are reset by fmi2SetReal of the input (the standard
//!   says neither; a value set alone is then held, as without interpolation).
//! - Build the cdylib with `panic = "unwind"` (the default): with `abort` no panic can be
//!   caught and turned into fmi2Fatal.

pub mod api;
pub mod boundary;
pub mod model_description;
pub mod model_exchange;
pub mod package;
pub mod resource;
pub mod state;
pub mod table;
pub mod types;
pub mod variables;

pub use model_description::model_description;
pub use model_exchange::{EventUpdate, ModelExchange, ModelExchangeFns};
pub use package::write_fmu;
pub use table::{table, table_len};
pub use variables::{
    validate, Access, Causality, Dependencies, Enumeration, Experiment, Item, Log, Num, Slave,
    StepError, Unit, Variability, Variable,
};

/// Exports the 44 FMI 2.0 functions (common, Co-Simulation, Model Exchange) for slave type `$t`
/// (use once per cdylib). A model without `Slave::MODEL_EXCHANGE` exports the ME functions
/// too, as importers resolve every symbol; they answer fmi2Error.
/// This is the one list of their C signatures: each line gives the symbol, the function of
/// [`api`] it forwards to, and the C arguments.
#[macro_export]
macro_rules! export_fmu {
    ($t:ty) => {
        $crate::__fmi2_functions! { $t;
            plain fmi2GetTypesPlatform = get_types_platform() -> *const ::std::os::raw::c_char;
            plain fmi2GetVersion = get_version() -> *const ::std::os::raw::c_char;
            generic fmi2SetDebugLogging = set_debug_logging(c: fmi2Component, on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status;
            generic fmi2Instantiate = instantiate(name: fmi2String, ty: fmi2Type, guid: fmi2String, resources: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean) -> fmi2Component;
            generic fmi2FreeInstance = free_instance(c: fmi2Component);
            generic fmi2SetupExperiment = setup_experiment(c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real, start: fmi2Real, stop_defined: fmi2Boolean, stop: fmi2Real) -> fmi2Status;
            generic fmi2EnterInitializationMode = enter_initialization_mode(c: fmi2Component) -> fmi2Status;
            generic fmi2ExitInitializationMode = exit_initialization_mode(c: fmi2Component) -> fmi2Status;
            generic fmi2Terminate = terminate(c: fmi2Component) -> fmi2Status;
            generic fmi2Reset = reset(c: fmi2Component) -> fmi2Status;
            generic fmi2GetReal = get_real(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Real) -> fmi2Status;
            generic fmi2GetInteger = get_integer(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Integer) -> fmi2Status;
            generic fmi2GetBoolean = get_boolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Boolean) -> fmi2Status;
            generic fmi2GetString = get_string(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2String) -> fmi2Status;
            generic fmi2SetReal = set_real(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Real) -> fmi2Status;
            generic fmi2SetInteger = set_integer(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Integer) -> fmi2Status;
            generic fmi2SetBoolean = set_boolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Boolean) -> fmi2Status;
            generic fmi2SetString = set_string(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2String) -> fmi2Status;
            generic fmi2GetFMUstate = get_fmu_state(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status;
            generic fmi2SetFMUstate = set_fmu_state(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status;
            generic fmi2FreeFMUstate = free_fmu_state(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status;
            generic fmi2SerializedFMUstateSize = serialized_fmu_state_size(c: fmi2Component, s: fmi2FMUstate, size: *mut usize) -> fmi2Status;
            generic fmi2SerializeFMUstate = serialize_fmu_state(c: fmi2Component, s: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) -> fmi2Status;
            generic fmi2DeSerializeFMUstate = deserialize_fmu_state(c: fmi2Component, bytes: *const fmi2Byte, size: usize, s: *mut fmi2FMUstate) -> fmi2Status;
            generic fmi2GetDirectionalDerivative = get_directional_derivative(c: fmi2Component, unknown: *const fmi2ValueReference, n_unknown: usize, known: *const fmi2ValueReference, n_known: usize, dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real) -> fmi2Status;
            generic fmi2SetRealInputDerivatives = set_real_input_derivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *const fmi2Real) -> fmi2Status;
            generic fmi2GetRealOutputDerivatives = get_real_output_derivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *mut fmi2Real) -> fmi2Status;
            generic fmi2DoStep = do_step(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_prior: fmi2Boolean) -> fmi2Status;
            generic fmi2CancelStep = cancel_step(c: fmi2Component) -> fmi2Status;
            generic fmi2GetStatus = get_status(c: fmi2Component, s: fmi2StatusKind, v: *mut fmi2Status) -> fmi2Status;
            generic fmi2GetRealStatus = get_real_status(c: fmi2Component, s: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status;
            generic fmi2GetIntegerStatus = get_integer_status(c: fmi2Component, s: fmi2StatusKind, v: *mut fmi2Integer) -> fmi2Status;
            generic fmi2GetBooleanStatus = get_boolean_status(c: fmi2Component, s: fmi2StatusKind, v: *mut fmi2Boolean) -> fmi2Status;
            generic fmi2GetStringStatus = get_string_status(c: fmi2Component, s: fmi2StatusKind, v: *mut fmi2String) -> fmi2Status;
            generic fmi2EnterEventMode = enter_event_mode(c: fmi2Component) -> fmi2Status;
            generic fmi2NewDiscreteStates = new_discrete_states(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status;
            generic fmi2EnterContinuousTimeMode = enter_continuous_time_mode(c: fmi2Component) -> fmi2Status;
            generic fmi2CompletedIntegratorStep = completed_integrator_step(c: fmi2Component, no_prior: fmi2Boolean, enter_event_mode: *mut fmi2Boolean, terminate: *mut fmi2Boolean) -> fmi2Status;
            generic fmi2SetTime = set_time(c: fmi2Component, time: fmi2Real) -> fmi2Status;
            generic fmi2SetContinuousStates = set_continuous_states(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status;
            generic fmi2GetDerivatives = get_derivatives(c: fmi2Component, dx: *mut fmi2Real, nx: usize) -> fmi2Status;
            generic fmi2GetEventIndicators = get_event_indicators(c: fmi2Component, z: *mut fmi2Real, ni: usize) -> fmi2Status;
            generic fmi2GetContinuousStates = get_continuous_states(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status;
            generic fmi2GetNominalsOfContinuousStates = get_nominals_of_continuous_states(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status;
        }
    };
}

/// The expansion of [`export_fmu!`]'s list: one `extern "C"` function per line.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ($t:ty; $($kind:ident $name:ident = $f:ident($($a:ident: $at:ty),*) $(-> $r:ty)?;)*) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        const _: () = {
            use $crate::types::*;
            $($crate::__fmi2_function!($kind $t, $name, $f, ($($a: $at),*) $(-> $r)?);)*
        };
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_function {
    (plain $t:ty, $name:ident, $f:ident, () -> $r:ty) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name() -> $r {
            $crate::api::$f()
        }
    };
    (generic $t:ty, $name:ident, $f:ident, ($($a:ident: $at:ty),*) $(-> $r:ty)?) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($a: $at),*) $(-> $r)? {
            // SAFETY: the C caller's contract (FMI 2.0.5 §2.1) is the one of the api function.
            unsafe { $crate::api::$f::<$t>($($a),*) }
        }
    };
}
