//! The 75 functions of `fmi3Functions.h` as generic Rust functions, one per C function, with
//! the C argument list; [`crate::export_fmu3!`] forwards each exported symbol to the one here
//! of the same name (snake case).
//!
//! Where FMI 3.0 does what FMI 2.0 did, the body is `fmi2`'s (its `*_as` functions, which take
//! the name the messages use), and only the arguments are translated: one state machine,
//! one FMU-state registry and byte format, one panic boundary for both versions.
//!
//! # Safety
//! Every `unsafe fn` here has the contract of the C function it implements (FMI 3.0 §2.2):
//! pointers are NULL or valid for the given lengths, strings are NUL-terminated, and an
//! instance is NULL or one that an `instantiate_*::<S>` returned and that was not freed.
//! NULL pointers are checked and answered with fmi3Error.
#![allow(
    clippy::missing_safety_doc,
    clippy::too_many_arguments,
    non_upper_case_globals
)]

/// Runs the block on the instance behind `c` through `fmi2::boundary::with_instance` (NULL,
/// magic, re-entry and state checks, panic boundary): the block sees `inst: &mut Ctx<S>` and
/// returns `Result<fmi2Status, Error>`; the answer is an `fmi3Status`.
#[rustfmt::skip]
macro_rules! on_instance {
    ($c:expr, $func:expr, $mask:expr, |$inst:ident| $body:block) => {{
        let body = |$inst: &mut fmi2::boundary::Ctx<'_, S>| -> fmi2::boundary::Answer { $body };
        // SAFETY: the enclosing function's contract (`c` is NULL or a live instance made by
        // this layer for `S`) is the one `with_instance` needs.
        $crate::types::fmi3Status::from(unsafe { fmi2::boundary::with_instance::<S>($c, $func, $mask, body) })
    }};
}

/// An fmi2 function's answer as an `fmi3Status`.
macro_rules! fmi2_call {
    ($e:expr) => {
        // SAFETY: the enclosing function forwards its own C contract, argument for argument.
        $crate::types::fmi3Status::from(unsafe { $e })
    };
}

mod cs;
mod lifecycle;
mod me;
mod state;
mod unsupported;
mod values;

pub use cs::*;
pub use lifecycle::*;
pub use me::*;
pub use state::*;
pub use unsupported::*;
pub use values::*;

use crate::types::{fmi3Boolean, fmi3False};

/// A C `bool` argument as a Rust `bool` (any non-zero byte is true).
pub fn flag(b: fmi3Boolean) -> bool {
    b != fmi3False
}

/// Which states allow which function in FMI 3.0 (§2.3, §3.2, §4.2), as masks over the state
/// set `fmi2::state::State`: Step Mode is its `StepComplete`, Step Mode after fmi3DoStep asked
/// to terminate its `StepFailed`. Where FMI 3.0 keeps FMI 2.0's rule, the mask is fmi2's.
pub mod allowed {
    pub use fmi2::state::allowed::*;
    use fmi2::state::State;

    /// Every state but `fatal` (after fmi3Fatal only fmi3FreeInstance is of use): the
    /// queries that need no particular state (number of states and event indicators) and the
    /// functions this layer refuses whatever the state (clocks, configuration mode, ...).
    pub const ANY: u16 = !State::Fatal.bit() & ((1 << State::ALL.len()) - 1);
    /// fmi3EnterStepMode: Event Mode of a Co-Simulation instance (`eventModeUsed`), which
    /// this layer never enters (hasEventMode="false").
    pub const ENTER_STEP_MODE: u16 = State::EventMode.bit();
    /// fmi3UpdateDiscreteStates (Model Exchange, Event Mode).
    pub const UPDATE_DISCRETE_STATES: u16 = NEW_DISCRETE_STATES;
    /// fmi3GetContinuousStateDerivatives: fmi2GetDerivatives' states and Initialization Mode
    /// (§2.3.3: the derivatives of the values set there).
    pub const GET_CONTINUOUS_STATE_DERIVATIVES: u16 =
        GET_DERIVATIVES | State::InitializationMode.bit();
    /// fmi3GetOutputDerivatives: after a step.
    pub const GET_OUTPUT_DERIVATIVES: u16 = GET_REAL_OUTPUT_DERIVATIVES;
}
