//! One FMI 2.0 Co-Simulation instance of a loaded FMU library, and a whole run of it: the calls
//! and the statuses of the sweep's fmpy path (`worker.simulate` and `Instance.fresh`), call for
//! call, so that both give the same bits.

use std::ffi::{c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;
use std::sync::Mutex;

use fmi2::types::*;
use libloading::Library;

use crate::reduce::{Reducer, Reduction};

const WARNING: c_int = 1;
const ERROR: c_int = 3;
const FATAL: c_int = 4;
/// fmpy's logger proxy formats each message into a buffer of this size (with its NUL).
const MESSAGE_BUFFER: usize = 2048;

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type FreeInstance = unsafe extern "C" fn(fmi2Component);
type SetupExperiment = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
type Call = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean over values of type T.
type SetValues<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const T) -> fmi2Status;
type GetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Real,
) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;

/// The FMI functions a run calls: the struct, and its loading by symbol name.
macro_rules! api {
    ($($field:ident: $ty:ty = $symbol:literal,)*) => {
        struct Api {
            $($field: $ty,)*
        }

        impl Api {
            fn load(lib: &Library, path: &str) -> Result<Self, String> {
                Ok(Self {
                    $($field: {
                        // SAFETY: the symbol's type is the FMI 2.0 signature of that name (fmi2Functions.h).
                        *unsafe { lib.get::<$ty>(concat!($symbol, "\0").as_bytes()) }
                            .map_err(|e| format!("{path}: no {}: {e}", $symbol))?
                    },)*
                })
            }
        }
    };
}

api! {
    instantiate: Instantiate = "fmi2Instantiate",
    free_instance: FreeInstance = "fmi2FreeInstance",
    setup_experiment: SetupExperiment = "fmi2SetupExperiment",
    enter_initialization_mode: Call = "fmi2EnterInitializationMode",
    exit_initialization_mode: Call = "fmi2ExitInitializationMode",
    reset: Call = "fmi2Reset",
    set_real: SetValues<fmi2Real> = "fmi2SetReal",
    set_integer: SetValues<fmi2Integer> = "fmi2SetInteger",
    set_boolean: SetValues<fmi2Boolean> = "fmi2SetBoolean",
    get_real: GetReal = "fmi2GetReal",
    do_step: DoStep = "fmi2DoStep",
}

/// What the FMU logged at Warning and worse during the current run, as fmpy's logger proxy passes it
/// on: formatted (`%%` is `%`), at most 2047 bytes.
#[derive(Default)]
pub struct Log {
    messages: Mutex<Vec<(c_int, Vec<u8>)>>,
    /// A message at Warning or worse that needs printf arguments: only fmpy's path formats those.
    unformatted: Mutex<bool>,
}

impl Log {
    fn clear(&self) {
        lock(&self.messages).clear();
        *lock(&self.unformatted) = false;
    }

    pub fn messages(&self) -> std::sync::MutexGuard<'_, Vec<(c_int, Vec<u8>)>> {
        lock(&self.messages)
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// `message` as vsnprintf prints it with no argument, or None if it has a conversion that needs one.
fn format_without_arguments(message: &[u8]) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(message.len());
    let mut bytes = message.iter();
    while let Some(&b) = bytes.next() {
        if b == b'%' && bytes.next() != Some(&b'%') {
            return None;
        }
        out.push(b);
    }
    out.truncate(MESSAGE_BUFFER - 1);
    Some(out)
}

/// The logger (called through the variadic `fmi2CallbackLogger`: `fmi2::types::fixed_logger`).
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    message: fmi2String,
) {
    if env.is_null() || message.is_null() || status.0 < WARNING {
        return; // a row keeps Warning and worse only
    }
    // No panic may leave this function: the FMU called it.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: env is the `Log` this instance was given (it outlives the instance); the message a
        // NUL-terminated string for the call's duration (FMI 2.0.5 §2.1.5).
        let (log, text) = unsafe { (&*(env as *const Log), CStr::from_ptr(message).to_bytes()) };
        match format_without_arguments(text) {
            Some(text) => lock(&log.messages).push((status.0, text)),
            None => *lock(&log.unformatted) = true,
        }
    }));
}

/// One start value: fmi2SetReal, fmi2SetInteger or fmi2SetBoolean of one variable.
#[derive(Clone, Copy, Debug)]
pub enum Start {
    Real(fmi2ValueReference, f64),
    Integer(fmi2ValueReference, i32),
    Boolean(fmi2ValueReference, bool),
}

/// What a run does: the start values (in this order), the steps, the outputs read after
/// initialization and every accepted step, and the metrics over them (column indices into outputs).
pub struct Experiment<'a> {
    pub start: &'a [Start],
    pub stop_time: f64,
    pub step: f64,
    pub steps: u64,
    pub outputs: &'a [fmi2ValueReference],
    pub metrics: &'a [(Reduction, &'a [usize])],
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// The worst status as the fmpy path counts it (fmpy's doStep reports Warning as OK).
    pub status: c_int,
    /// The last communication point reached; NaN if none.
    pub t_last: f64,
    /// fmi2GetReal's status if it failed (the fmpy path raises there: an Error row, no metrics).
    pub get_real_failed: Option<c_int>,
    /// The instance was made anew for this run (after Fatal or a refused reset), not reset.
    pub renewed: bool,
    /// A message needs printf arguments (see `Log`).
    pub unformatted: bool,
}

/// A loaded FMU library and one instance of it, reset between runs.
pub struct Instance {
    api: Api,
    component: fmi2Component,
    // Boxed: the FMU may keep these pointers for the instance's life (FMI 2.0.5 §2.1.5).
    callbacks: Box<fmi2CallbackFunctions>,
    log: Box<Log>,
    name: CString,
    guid: CString,
    resources: CString,
    used: bool,
    fatal: bool,
    // Last: unloaded after the instance is freed.
    _library: Library,
}

fn c_string(what: &str, s: &str) -> Result<CString, String> {
    CString::new(s).map_err(|_| format!("{what}: contains a NUL byte: {s:?}"))
}

impl Instance {
    /// Loads the library and instantiates it (instance name, GUID and resource URI as fmpy passes
    /// them; logging on). Err: what failed (a missing symbol, a refused instantiation).
    pub fn open(library: &str, name: &str, guid: &str, resources: &str) -> Result<Self, String> {
        // SAFETY: loading runs the library's initializers; the FMU is what the user asked to run.
        let lib =
            unsafe { Library::new(library) }.map_err(|e| format!("{library}: cannot load: {e}"))?;
        let api = Api::load(&lib, library)?;
        let log = Box::<Log>::default();
        let callbacks = Box::new(fmi2CallbackFunctions {
            // SAFETY: `record` takes the five fixed arguments; the FMU's printf arguments, if any, it
            // never reads (such a message is flagged `unformatted`).
            logger: unsafe { fixed_logger(record) },
            allocateMemory: Some(libc::calloc),
            freeMemory: Some(libc::free),
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        });
        let mut instance = Self {
            api,
            component: ptr::null_mut(),
            callbacks,
            log,
            name: c_string("instance name", name)?,
            guid: c_string("guid", guid)?,
            resources: c_string("resource location", resources)?,
            used: false,
            fatal: false,
            _library: lib,
        };
        instance.instantiate()?;
        Ok(instance)
    }

    fn instantiate(&mut self) -> Result<(), String> {
        // SAFETY: the strings and the callbacks live as long as self, which frees the instance first.
        self.component = unsafe {
            (self.api.instantiate)(
                self.name.as_ptr(),
                fmi2CoSimulation,
                self.guid.as_ptr(),
                self.resources.as_ptr(),
                &*self.callbacks,
                fmi2False,
                fmi2True,
            )
        };
        if self.component.is_null() {
            return Err("Failed to instantiate model".into());
        }
        Ok(())
    }

    fn free(&mut self) {
        if !self.component.is_null() {
            // SAFETY: a live instance of this library, freed once.
            unsafe { (self.api.free_instance)(self.component) };
            self.component = ptr::null_mut();
        }
    }

    pub fn log(&self) -> &Log {
        &self.log
    }

    /// Back to the instantiated state: fmi2Reset, or after fmi2Fatal or a refused reset, a new instance.
    fn fresh(&mut self) -> Result<bool, String> {
        let mut renewed = false;
        if self.component.is_null() {
            self.instantiate()?; // the last renewal failed: try again, never call into a NULL instance
            renewed = true;
        } else if self.used {
            // SAFETY: a live instance (checked non-NULL above).
            if self.fatal || unsafe { (self.api.reset)(self.component) }.0 > WARNING {
                self.free();
                self.instantiate()?;
                renewed = true;
            }
        }
        self.used = true;
        self.fatal = false;
        self.log.clear();
        Ok(renewed)
    }

    /// One whole run; the metrics go to `metrics` (one per `e.metrics`, NaN without a sample).
    /// Err only if the instance could not be made anew (the fmpy path raises there too).
    pub fn run(&mut self, e: &Experiment, metrics: &mut [f64]) -> Result<Outcome, String> {
        let renewed = self.fresh()?;
        let mut reducers: Vec<Reducer> = e.metrics.iter().map(|(r, _)| Reducer::new(*r)).collect();
        let (status, t_last, get_real_failed) = self.simulate(e, &mut reducers);
        let sampled = get_real_failed.is_none();
        for (out, r) in metrics.iter_mut().zip(&reducers) {
            *out = if sampled { r.result() } else { f64::NAN };
        }
        Ok(Outcome {
            status,
            t_last,
            get_real_failed,
            renewed,
            unformatted: *lock(&self.log.unformatted),
        })
    }

    /// (worst status, t_last, fmi2GetReal's status if it failed).
    fn simulate(
        &mut self,
        e: &Experiment,
        reducers: &mut [Reducer],
    ) -> (c_int, f64, Option<c_int>) {
        let fmu = Live {
            api: &self.api,
            c: self.component,
        };
        // fmpy raises for a status worse than Warning: the first such call ends the initialization.
        let refused = |s: fmi2Status| if s.0 > WARNING { Err(s.0) } else { Ok(s.0) };
        let initialized = || -> Result<c_int, c_int> {
            refused(fmu.setup_experiment(e.stop_time))?;
            for s in e.start {
                refused(fmu.set(*s))?;
            }
            Ok(fmu.enter_initialization_mode().0)
        };
        let mut worst = initialized().unwrap_or_else(|s| s);
        if worst <= WARNING {
            worst = worst.max(fmu.exit_initialization_mode().0);
        }
        if worst > WARNING {
            self.fatal = worst >= FATAL;
            return (worst, f64::NAN, None);
        }
        let mut row = vec![0.0; e.outputs.len()];
        let mut sample = |t: f64| -> Result<(), c_int> {
            refused(fmu.get_real(e.outputs, &mut row))?;
            for (r, (_, columns)) in reducers.iter_mut().zip(e.metrics) {
                r.observe(t, columns.iter().map(|&i| row[i]));
            }
            Ok(())
        };
        let mut done = 0u64;
        let mut sampled = sample(0.0);
        while sampled.is_ok() && done < e.steps {
            // The communication points k h, not a running sum: the same in every engine.
            let s = fmu.do_step(done as f64 * e.step, e.step).0;
            // fmpy's doStep returns nothing: the fmpy path counts a Warning of a step as OK.
            let status = if s > WARNING { s } else { 0 };
            worst = worst.max(status);
            if status > WARNING {
                self.fatal = status >= FATAL;
                break;
            }
            done += 1;
            sampled = sample(done as f64 * e.step);
        }
        match sampled {
            Ok(()) => (worst, done as f64 * e.step, None),
            Err(s) => {
                self.fatal = true; // as the fmpy path after an exception: the next run starts anew
                (ERROR, f64::NAN, Some(s))
            }
        }
    }
}

/// A live instance's calls, with the arguments the fmpy path passes.
#[derive(Clone, Copy)]
struct Live<'a> {
    api: &'a Api,
    c: fmi2Component,
}

// SAFETY (every call below): `c` is a live instance of the library `api` came from (a `Live` is made
// only by `Instance::simulate`, on its own instance); each array is passed with its length.
impl Live<'_> {
    fn setup_experiment(self, stop_time: f64) -> fmi2Status {
        // SAFETY: see the impl.
        unsafe { (self.api.setup_experiment)(self.c, fmi2False, 0.0, 0.0, fmi2True, stop_time) }
    }

    fn set(self, start: Start) -> fmi2Status {
        match start {
            // SAFETY: see the impl.
            Start::Real(vr, x) => unsafe { (self.api.set_real)(self.c, &vr, 1, &x) },
            // SAFETY: see the impl.
            Start::Integer(vr, x) => unsafe { (self.api.set_integer)(self.c, &vr, 1, &x) },
            // SAFETY: see the impl.
            Start::Boolean(vr, x) => unsafe {
                (self.api.set_boolean)(self.c, &vr, 1, &fmi2Boolean::from(x))
            },
        }
    }

    fn enter_initialization_mode(self) -> fmi2Status {
        // SAFETY: see the impl.
        unsafe { (self.api.enter_initialization_mode)(self.c) }
    }

    fn exit_initialization_mode(self) -> fmi2Status {
        // SAFETY: see the impl.
        unsafe { (self.api.exit_initialization_mode)(self.c) }
    }

    fn get_real(self, vrs: &[fmi2ValueReference], values: &mut [f64]) -> fmi2Status {
        debug_assert_eq!(vrs.len(), values.len());
        // SAFETY: see the impl; values has vrs.len() entries.
        unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }
    }

    fn do_step(self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: see the impl.
        unsafe { (self.api.do_step)(self.c, t, h, fmi2True) }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        self.free();
    }
}

#[cfg(test)]
mod tests {
    use super::format_without_arguments as f;

    #[test]
    fn messages_are_formatted_as_vsnprintf_without_arguments() {
        assert_eq!(
            f(b"cond J = 95 %% of the limit").as_deref(),
            Some(&b"cond J = 95 % of the limit"[..])
        );
        assert_eq!(f(b"x = %g"), None);
        assert_eq!(f(b"trailing %"), None);
        assert_eq!(f(&[b'a'; 3000]).map(|v| v.len()), Some(2047));
    }
}
