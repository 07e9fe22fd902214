//! The 44 functions of the FMI 2.0 common, Co-Simulation and Model Exchange API as generic Rust functions,
//! one per C function, with the C argument list. `export_fmu!` forwards each exported
//! symbol to the function here of the same name (snake case); the list of signatures lives
//! once, in [`crate::export_fmu!`].
//!
//! Every body runs inside [`crate::boundary::with_instance`] and returns
//! `Result<fmi2Status, Error>`: an `Err` is logged and answered with fmi2Error.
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

/// Runs the block on the instance behind `c` through [`crate::boundary::with_instance`]: the
/// block sees `inst: &mut Ctx<S>` and returns `Result<fmi2Status, Error>`.
// rustfmt is not idempotent on this body (it moves the `Result<` arguments back and forth).
#[rustfmt::skip]
macro_rules! on_instance {
    ($c:expr, $func:expr, $mask:expr, |$inst:ident| $body:block) => {{
        let body = |$inst: &mut $crate::boundary::Ctx<'_, S>| -> $crate::boundary::Answer { $body };
        // SAFETY: the enclosing function's contract (`c` is NULL or a live component made by
        // `instantiate::<S>`) is the one `with_instance` needs.
        unsafe { $crate::boundary::with_instance::<S>($c, $func, $mask, body) }
    }};
}

mod cs;
mod derivatives;
mod lifecycle;
mod me;
mod state;
mod values;

pub use crate::resource::resource_path;
pub use cs::*;
pub use derivatives::*;
pub use lifecycle::*;
pub use me::*;
pub use state::*;
pub use values::*;

/// How far `currentCommunicationPoint` may be from the instance's own time before a step is
/// refused: `1e-9 · max(1, |time|)`, far above the rounding a master accumulates by adding
/// step sizes (about 1e-16 per step) and far below any sensible step size. Within it, the
/// step still ends at exactly the master's `t + h`.
pub fn time_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}
