//! Generic FMI 3.0 Co-Simulation and Model Exchange layer. Knows nothing of any particular
//! model, and keeps nothing of its own that FMI 2.0 already has: the model side is the same
//! [`fmi2::Slave`] (and [`fmi2::ModelExchange`]) with the same static variable table, and the
//! per-instance data, state machine states, panic boundary, FMU-state registry and byte
//! format, value checks and packaging are `fmi2`'s. What is FMI 3.0's own is here:
//!
//! - [`types`]: the C types of `fmi3PlatformTypes.h`/`fmi3FunctionTypes.h`, by hand.
//! - [`api`]: one generic `unsafe fn` per C function of `fmi3Functions.h` (75), with the C
//!   argument list, and FMI 3.0's state masks ([`api::allowed`]); [`export_fmu3!`] holds the
//!   one list of their signatures.
//! - [`mod@model_description`]: modelDescription.xml per the FMI 3.0 schema.
//! - [`package`]: the `.fmu` with FMI 3.0's platform tuples (`x86_64-linux`, ...).
//!
//! How the table appears in FMI 3.0:
//! - every row is a scalar of the same name and value reference as in FMI 2.0 (Real →
//!   Float64, Integer → Int32, an enumeration → Enumeration of the same type, read and set
//!   through fmi3Get/SetInt64, Boolean → Boolean), with the same causality, variability,
//!   initial, start, unit and bounds;
//! - the layer adds `time` (causality independent, value reference = number of rows) and,
//!   with Model Exchange, `eventIndicator[k]` (k = 1 … n, right after `time`), because FMI 3.0
//!   wants the independent variable and the event indicators to be variables;
//! - the instantiation token is the table's fingerprint GUID without braces.
//!
//! ```
//! // Any fmi2::Slave, e.g. the store of the fmi2 crate's documentation (x' = u):
//! # use fmi2::{Access, Causality, Experiment, Log, Slave, StepError, Variability, Variable};
//! #
//! # /// A store that integrates its inflow: x' = u.
//! # #[derive(Clone)]
//! # struct Store { u: f64, x: f64 }
//! #
//! # static VARIABLES: [Variable<Store>; 2] = [
//! #     Variable::new("u", "Inflow", Causality::Input, Variability::Continuous,
//! #         Access::Real { get: |s, _| s.u, set: Some(|s, _, v| s.u = v) }),
//! #     Variable::new("x", "Content", Causality::Output, Variability::Continuous,
//! #         Access::Real { get: |s, _| s.x, set: None }),
//! # ];
//! #
//! # impl Slave for Store {
//! #     const MODEL_IDENTIFIER: &'static str = "store";
//! #     const GUID: &'static str = fmi2::guid!("store", VARIABLES);
//! #     const DESCRIPTION: &'static str = "x' = u";
//! #     const DEFAULT_EXPERIMENT: Experiment =
//! #         Experiment { start: 0.0, stop: 1.0, step: 0.1, tolerance: None };
//! #     const UNITS: &'static [fmi2::Unit] = &[];
//! #     fn variables() -> &'static [Variable<Self>] { &VARIABLES }
//! #     fn new() -> Self { Store { u: 0.0, x: 0.0 } }
//! #     fn exit_initialization(&mut self, _: f64, _: Option<f64>, _: &mut dyn Log) -> Result<(), String> {
//! #         Ok(())
//! #     }
//! #     fn do_step(&mut self, _t: f64, h: f64, _: &mut dyn Log) -> Result<(), StepError> {
//! #         self.x += self.u * h;
//! #         Ok(())
//! #     }
//! #     fn serialize(&self, out: &mut Vec<u8>) {
//! #         for v in [self.u, self.x] { out.extend_from_slice(&v.to_le_bytes()) }
//! #     }
//! #     fn deserialize(b: &[u8]) -> Result<Self, String> {
//! #         let f = |i: usize| b.get(8 * i..8 * i + 8).map(|c| f64::from_le_bytes(c.try_into().unwrap()));
//! #         match (f(0), f(1), b.len()) {
//! #             (Some(u), Some(x), 16) => Ok(Store { u, x }),
//! #             _ => Err(format!("{} bytes, expected 16", b.len())),
//! #         }
//! #     }
//! # }
//! let xml = fmi3::model_description::<Store>();
//! assert!(xml.contains(r#"fmiVersion="3.0""#) && xml.contains(r#"name="u""#));
//! assert!(xml.contains(r#"name="time""#) && xml.contains(r#"causality="independent""#));
//! // In the cdylib crate: fmi3::export_fmu3!(Store);
//! ```
//!
//! Choices where FMI 3.0 leaves room (the FMI 2.0 layer's choices hold too: refused calls keep
//! the state, errors always reach the logger, the importer's time is the truth in fmi3DoStep):
//! - Co-Simulation has no Event Mode (hasEventMode="false"): `eventModeUsed` = true is refused
//!   at instantiation. A sampled controller samples inside fmi3DoStep (its exact sample times
//!   stay the model's business); in Model Exchange its samples are time events
//!   (fmi3UpdateDiscreteStates' `nextEventTime`). No clocks: a time event reaches every
//!   importer that does Model Exchange, a clock only those that implement clocked
//!   Co-Simulation or Scheduled Execution.
//! - A discarded step answers fmi3Discard with `terminateSimulation` = true and the
//!   step's start as `lastSuccessfulTime`; then only fmi3Terminate, the getters, the
//!   FMU-state functions, fmi3Reset and fmi3FreeInstance are allowed.
//! - The log message callback gets plain text (FMI 3.0 messages are not printf formats).
//! - Functions of capabilities not claimed (clocks, configuration mode, adjoint derivatives,
//!   per-element dependencies, intermediate update, Scheduled Execution, and Model Exchange
//!   in a Co-Simulation-only FMU) are exported and refuse with fmi3Error and a message.

#[macro_use]
pub mod api;
pub mod model_description;
pub mod package;
pub mod types;

pub use api::token;
pub use model_description::model_description;

/// Exports the 75 functions of `fmi3Functions.h` for model type `$t` (use once per cdylib).
/// Each line gives the symbol, the function of [`api`] it forwards to, and the C arguments.
#[macro_export]
macro_rules! export_fmu3 {
    ($t:ty) => {
        $crate::__fmi3_functions! { $t;
            plain fmi3GetVersion = get_version() -> *const ::std::os::raw::c_char;
            generic fmi3SetDebugLogging = set_debug_logging(c: fmi3Instance, on: fmi3Boolean, n: usize, categories: *const fmi3String) -> fmi3Status;
            generic fmi3InstantiateModelExchange = instantiate_model_exchange(name: fmi3String, token: fmi3String, resources: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback) -> fmi3Instance;
            generic fmi3InstantiateCoSimulation = instantiate_co_simulation(name: fmi3String, token: fmi3String, resources: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean, event_mode_used: fmi3Boolean, early_return_allowed: fmi3Boolean, required: *const fmi3ValueReference, n_required: usize, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, update: fmi3UnusedCallback) -> fmi3Instance;
            generic fmi3InstantiateScheduledExecution = instantiate_scheduled_execution(name: fmi3String, token: fmi3String, resources: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, clock_update: fmi3UnusedCallback, lock: fmi3UnusedCallback, unlock: fmi3UnusedCallback) -> fmi3Instance;
            generic fmi3FreeInstance = free_instance(c: fmi3Instance);
            generic fmi3EnterInitializationMode = enter_initialization_mode(c: fmi3Instance, tolerance_defined: fmi3Boolean, tolerance: fmi3Float64, start: fmi3Float64, stop_defined: fmi3Boolean, stop: fmi3Float64) -> fmi3Status;
            generic fmi3ExitInitializationMode = exit_initialization_mode(c: fmi3Instance) -> fmi3Status;
            generic fmi3EnterEventMode = enter_event_mode(c: fmi3Instance) -> fmi3Status;
            generic fmi3Terminate = terminate(c: fmi3Instance) -> fmi3Status;
            generic fmi3Reset = reset(c: fmi3Instance) -> fmi3Status;
            generic fmi3GetFloat32 = get_float32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Float32, n: usize) -> fmi3Status;
            generic fmi3GetFloat64 = get_float64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Float64, n: usize) -> fmi3Status;
            generic fmi3GetInt8 = get_int8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Int8, n: usize) -> fmi3Status;
            generic fmi3GetUInt8 = get_uint8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3UInt8, n: usize) -> fmi3Status;
            generic fmi3GetInt16 = get_int16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Int16, n: usize) -> fmi3Status;
            generic fmi3GetUInt16 = get_uint16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3UInt16, n: usize) -> fmi3Status;
            generic fmi3GetInt32 = get_int32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Int32, n: usize) -> fmi3Status;
            generic fmi3GetUInt32 = get_uint32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3UInt32, n: usize) -> fmi3Status;
            generic fmi3GetInt64 = get_int64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Int64, n: usize) -> fmi3Status;
            generic fmi3GetUInt64 = get_uint64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3UInt64, n: usize) -> fmi3Status;
            generic fmi3GetBoolean = get_boolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Boolean, n: usize) -> fmi3Status;
            generic fmi3GetString = get_string(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3String, n: usize) -> fmi3Status;
            generic fmi3GetBinary = get_binary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, sizes: *mut usize, v: *mut fmi3Binary, n: usize) -> fmi3Status;
            generic fmi3GetClock = get_clock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Clock) -> fmi3Status;
            generic fmi3SetFloat32 = set_float32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Float32, n: usize) -> fmi3Status;
            generic fmi3SetFloat64 = set_float64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Float64, n: usize) -> fmi3Status;
            generic fmi3SetInt8 = set_int8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Int8, n: usize) -> fmi3Status;
            generic fmi3SetUInt8 = set_uint8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3UInt8, n: usize) -> fmi3Status;
            generic fmi3SetInt16 = set_int16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Int16, n: usize) -> fmi3Status;
            generic fmi3SetUInt16 = set_uint16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3UInt16, n: usize) -> fmi3Status;
            generic fmi3SetInt32 = set_int32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Int32, n: usize) -> fmi3Status;
            generic fmi3SetUInt32 = set_uint32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3UInt32, n: usize) -> fmi3Status;
            generic fmi3SetInt64 = set_int64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Int64, n: usize) -> fmi3Status;
            generic fmi3SetUInt64 = set_uint64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3UInt64, n: usize) -> fmi3Status;
            generic fmi3SetBoolean = set_boolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Boolean, n: usize) -> fmi3Status;
            generic fmi3SetString = set_string(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3String, n: usize) -> fmi3Status;
            generic fmi3SetBinary = set_binary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, sizes: *const usize, v: *const fmi3Binary, n: usize) -> fmi3Status;
            generic fmi3SetClock = set_clock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Clock) -> fmi3Status;
            generic fmi3GetNumberOfVariableDependencies = get_number_of_variable_dependencies(c: fmi3Instance, vr: fmi3ValueReference, n: *mut usize) -> fmi3Status;
            generic fmi3GetVariableDependencies = get_variable_dependencies(c: fmi3Instance, dependent: fmi3ValueReference, element: *mut usize, independents: *mut fmi3ValueReference, elements: *mut usize, kinds: *mut fmi3DependencyKind, n: usize) -> fmi3Status;
            generic fmi3GetFMUState = get_fmu_state(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status;
            generic fmi3SetFMUState = set_fmu_state(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status;
            generic fmi3FreeFMUState = free_fmu_state(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status;
            generic fmi3SerializedFMUStateSize = serialized_fmu_state_size(c: fmi3Instance, s: fmi3FMUState, size: *mut usize) -> fmi3Status;
            generic fmi3SerializeFMUState = serialize_fmu_state(c: fmi3Instance, s: fmi3FMUState, bytes: *mut fmi3Byte, size: usize) -> fmi3Status;
            generic fmi3DeserializeFMUState = deserialize_fmu_state(c: fmi3Instance, bytes: *const fmi3Byte, size: usize, s: *mut fmi3FMUState) -> fmi3Status;
            generic fmi3GetDirectionalDerivative = get_directional_derivative(c: fmi3Instance, unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64, n_seed: usize, sensitivity: *mut fmi3Float64, n_sensitivity: usize) -> fmi3Status;
            generic fmi3GetAdjointDerivative = get_adjoint_derivative(c: fmi3Instance, unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64, n_seed: usize, sensitivity: *mut fmi3Float64, n_sensitivity: usize) -> fmi3Status;
            generic fmi3EnterConfigurationMode = enter_configuration_mode(c: fmi3Instance) -> fmi3Status;
            generic fmi3ExitConfigurationMode = exit_configuration_mode(c: fmi3Instance) -> fmi3Status;
            generic fmi3GetIntervalDecimal = get_interval_decimal(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
            generic fmi3GetIntervalFraction = get_interval_fraction(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
            generic fmi3GetShiftDecimal = get_shift_decimal(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64) -> fmi3Status;
            generic fmi3GetShiftFraction = get_shift_fraction(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) -> fmi3Status;
            generic fmi3SetIntervalDecimal = set_interval_decimal(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64) -> fmi3Status;
            generic fmi3SetIntervalFraction = set_interval_fraction(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
            generic fmi3SetShiftDecimal = set_shift_decimal(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64) -> fmi3Status;
            generic fmi3SetShiftFraction = set_shift_fraction(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
            generic fmi3EvaluateDiscreteStates = evaluate_discrete_states(c: fmi3Instance) -> fmi3Status;
            generic fmi3UpdateDiscreteStates = update_discrete_states(c: fmi3Instance, need_update: *mut fmi3Boolean, terminate: *mut fmi3Boolean, nominals_changed: *mut fmi3Boolean, values_changed: *mut fmi3Boolean, next_defined: *mut fmi3Boolean, next: *mut fmi3Float64) -> fmi3Status;
            generic fmi3EnterContinuousTimeMode = enter_continuous_time_mode(c: fmi3Instance) -> fmi3Status;
            generic fmi3CompletedIntegratorStep = completed_integrator_step(c: fmi3Instance, no_prior: fmi3Boolean, enter_event_mode: *mut fmi3Boolean, terminate: *mut fmi3Boolean) -> fmi3Status;
            generic fmi3SetTime = set_time(c: fmi3Instance, time: fmi3Float64) -> fmi3Status;
            generic fmi3SetContinuousStates = set_continuous_states(c: fmi3Instance, x: *const fmi3Float64, nx: usize) -> fmi3Status;
            generic fmi3GetContinuousStateDerivatives = get_continuous_state_derivatives(c: fmi3Instance, dx: *mut fmi3Float64, nx: usize) -> fmi3Status;
            generic fmi3GetEventIndicators = get_event_indicators(c: fmi3Instance, z: *mut fmi3Float64, nz: usize) -> fmi3Status;
            generic fmi3GetContinuousStates = get_continuous_states(c: fmi3Instance, x: *mut fmi3Float64, nx: usize) -> fmi3Status;
            generic fmi3GetNominalsOfContinuousStates = get_nominals_of_continuous_states(c: fmi3Instance, x: *mut fmi3Float64, nx: usize) -> fmi3Status;
            generic fmi3GetNumberOfEventIndicators = get_number_of_event_indicators(c: fmi3Instance, n: *mut usize) -> fmi3Status;
            generic fmi3GetNumberOfContinuousStates = get_number_of_continuous_states(c: fmi3Instance, n: *mut usize) -> fmi3Status;
            generic fmi3EnterStepMode = enter_step_mode(c: fmi3Instance) -> fmi3Status;
            generic fmi3GetOutputDerivatives = get_output_derivatives(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, orders: *const fmi3Int32, v: *mut fmi3Float64, n: usize) -> fmi3Status;
            generic fmi3DoStep = do_step(c: fmi3Instance, t: fmi3Float64, h: fmi3Float64, no_prior: fmi3Boolean, event_handling_needed: *mut fmi3Boolean, terminate: *mut fmi3Boolean, early_return: *mut fmi3Boolean, last_successful_time: *mut fmi3Float64) -> fmi3Status;
            generic fmi3ActivateModelPartition = activate_model_partition(c: fmi3Instance, clock: fmi3ValueReference, time: fmi3Float64) -> fmi3Status;
        }
    };
}

/// The expansion of [`export_fmu3!`]'s list: one `extern "C"` function per line.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    ($t:ty; $($kind:ident $name:ident = $f:ident($($a:ident: $at:ty),*) $(-> $r:ty)?;)*) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        const _: () = {
            use $crate::types::*;
            $($crate::__fmi3_function!($kind $t, $name, $f, ($($a: $at),*) $(-> $r)?);)*
        };
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_function {
    (plain $t:ty, $name:ident, $f:ident, () -> $r:ty) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name() -> $r {
            $crate::api::$f()
        }
    };
    (generic $t:ty, $name:ident, $f:ident, ($($a:ident: $at:ty),*) $(-> $r:ty)?) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($a: $at),*) $(-> $r)? {
            // SAFETY: the C caller's contract (FMI 3.0 §2.2) is the one of the api function.
            unsafe { $crate::api::$f::<$t>($($a),*) }
        }
    };
}
