//! The unsafe boundary: panics never cross `extern "C"`, and raw pointers become references
//! or slices only after a check.
//!
//! Every generic function of [`crate::api`] runs its body through [`guard`] (no instance
//! yet) or [`with_instance`] (NULL check, magic check, state-table check, then the body).
//! What a function answers on a panic is chosen by the [`OnPanic`] trait of its return type.

use std::any::Any;
use std::ops::{Deref, DerefMut};
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::ptr;
use std::sync::atomic::{AtomicU32, Ordering};

use crate::state::{Body, Instance, Logger, State, INSTANCE_MAGIC};
use crate::types::*;
use crate::variables::Slave;

/// The value an extern function answers when its body panicked.
pub trait OnPanic {
    fn on_panic() -> Self;
}
impl OnPanic for fmi2Status {
    fn on_panic() -> Self {
        fmi2Fatal
    }
}
impl OnPanic for fmi2Component {
    fn on_panic() -> Self {
        ptr::null_mut()
    }
}
impl OnPanic for *const c_char {
    fn on_panic() -> Self {
        ptr::null()
    }
}
impl OnPanic for () {
    fn on_panic() -> Self {}
}

/// Runs `f`, turning a panic into `R::on_panic()`.
pub fn guard<R: OnPanic>(f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| R::on_panic())
}

pub fn panic_message(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(no message)"
    }
}

/// Why a call failed: the message the logger gets with fmi2Error. Bodies return
/// `Result<fmi2Status, Error>` and use `?` on anything whose error is a `String`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error(pub String);

/// What a body answers: a status, or why the call failed.
pub type Answer = Result<fmi2Status, Error>;

impl From<String> for Error {
    fn from(msg: String) -> Self {
        Error(msg)
    }
}

impl From<&str> for Error {
    fn from(msg: &str) -> Self {
        Error(msg.to_owned())
    }
}

/// What a body works on: the instance's mutable part, with the logger and the resource path.
pub struct Ctx<'a, S> {
    pub logger: &'a Logger,
    pub resource_dir: Option<&'a Path>,
    /// The instance runs the Model Exchange state machine.
    pub model_exchange: bool,
    /// Made by the FMI 3.0 layer: messages name its states.
    pub fmi3: bool,
    pub body: &'a mut Body<S>,
}

impl<S> Deref for Ctx<'_, S> {
    type Target = Body<S>;
    fn deref(&self) -> &Body<S> {
        self.body
    }
}

impl<S> DerefMut for Ctx<'_, S> {
    fn deref_mut(&mut self) -> &mut Body<S> {
        self.body
    }
}

/// `c` as an instance of `S`, or `None` for NULL or a pointer that was not made by
/// fmi2Instantiate of this layer (magic check; a best effort, freed memory can't be told).
///
/// # Safety
/// `c` is NULL or points to readable memory at least as large as `Instance<S>`.
pub unsafe fn instance<'a, S: Slave>(c: fmi2Component) -> Option<&'a Instance<S>> {
    let p = c as *const Instance<S>;
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: non-null and aligned; the caller vouches for the memory. Only a shared
    // reference is made: the header is never written while the instance lives.
    let inst = unsafe { &*p };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Marks an instance busy for as long as it lives (also through an unwind).
struct Busy<'a>(&'a AtomicU32);

impl Drop for Busy<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

/// The common prologue of every function that takes an instance: NULL component →
/// fmi2Error without logging; a call while another on the same instance is in progress (a
/// logger calling back, another thread) → fmi2Error; a state outside `mask` → fmi2Error with
/// a message; `Err(e)` from `body` → fmi2Error with `e` logged; a panic inside `body` →
/// fmi2Fatal with a message and the instance in state `fatal`.
///
/// # Safety
/// As [`instance`].
pub unsafe fn with_instance<S: Slave>(
    c: fmi2Component,
    func: &str,
    mask: u16,
    body: impl FnOnce(&mut Ctx<'_, S>) -> Result<fmi2Status, Error>,
) -> fmi2Status {
    guard(|| {
        // SAFETY: forwarded contract.
        let Some(inst) = (unsafe { instance::<S>(c) }) else {
            return fmi2Error;
        };
        let depth = inst.depth.fetch_add(1, Ordering::AcqRel);
        let _busy = Busy(&inst.depth);
        if depth > 0 {
            // Only the first nested call logs: a logger that calls back on every message
            // must not recurse without end.
            if depth == 1 {
                inst.logger.error(&format!(
                    "{func}: refused: another call on this instance is in progress (a logger calling back into it?)"
                ));
            }
            return fmi2Error;
        }
        let cell = inst.body.get();
        // SAFETY: `depth` was 0, so no other call holds a reference into the body, and none
        // can make one until `_busy` drops.
        let state = unsafe { (*cell).data.state };
        if state.bit() & mask == 0 {
            let name = state.name_in(inst.fmi3);
            inst.logger
                .error(&format!("{func}: not allowed in state {name}"));
            return fmi2Error;
        }
        let run = || {
            let mut ctx = Ctx {
                logger: &inst.logger,
                resource_dir: inst.resource_dir.as_deref(),
                model_exchange: inst.model_exchange,
                fmi3: inst.fmi3,
                // SAFETY: as above: this call is the only one inside the body.
                body: unsafe { &mut *cell },
            };
            body(&mut ctx)
        };
        match catch_unwind(AssertUnwindSafe(run)) {
            Ok(Ok(status)) => status,
            Ok(Err(Error(msg))) => {
                inst.logger.error(&msg);
                fmi2Error
            }
            Err(payload) => {
                // SAFETY: the borrow given to `body` ended with the unwind; still the only call.
                unsafe { (*cell).data.state = State::Fatal };
                let msg = panic_message(payload.as_ref());
                let _ = catch_unwind(AssertUnwindSafe(|| {
                    inst.logger.log(fmi2Fatal, &format!("{func}: panic: {msg}"));
                }));
                fmi2Fatal
            }
        }
    })
}

/// Why a pointer argument was refused; the message names the argument.
pub fn null_arg(func: &str, arg: &str) -> String {
    format!("{func}: argument {arg} is NULL")
}

/// `n` elements at `p`; `n == 0` gives an empty slice whatever `p` is.
///
/// # Safety
/// If `n > 0` and `p` is non-null, `p` points to `n` readable, initialized `T`s that stay
/// valid and unaliased by writes for `'a`.
pub unsafe fn slice<'a, T>(
    p: *const T,
    n: usize,
    func: &str,
    arg: &str,
) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(null_arg(func, arg))
    } else if !p.is_aligned() {
        Err(format!("{func}: argument {arg} is misaligned"))
    } else {
        // SAFETY: caller's contract.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Mutable twin of [`slice()`].
///
/// # Safety
/// If `n > 0` and `p` is non-null, `p` points to `n` writable `T`s, not otherwise accessed
/// for `'a`.
pub unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    func: &str,
    arg: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(null_arg(func, arg))
    } else if !p.is_aligned() {
        Err(format!("{func}: argument {arg} is misaligned"))
    } else {
        // SAFETY: caller's contract.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A single out-parameter.
///
/// # Safety
/// `p` is NULL or valid for writes of a `T`.
pub unsafe fn out<'a, T>(p: *mut T, func: &str, arg: &str) -> Result<&'a mut T, String> {
    if p.is_null() {
        Err(null_arg(func, arg))
    } else if !p.is_aligned() {
        Err(format!("{func}: argument {arg} is misaligned"))
    } else {
        // SAFETY: caller's contract.
        Ok(unsafe { &mut *p })
    }
}

/// A C string argument as UTF-8 (lossy), or `None` for NULL.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string.
pub unsafe fn c_str(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: caller's contract.
        Some(
            unsafe { std::ffi::CStr::from_ptr(p) }
                .to_string_lossy()
                .into_owned(),
        )
    }
}
