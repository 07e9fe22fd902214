//! The native runner of `scripts/sweep`: whole runs of any FMI 2.0 Co-Simulation FMU in native code,
//! reduced to the sweep's metrics, behind a small C ABI that the sweep's worker calls through ctypes
//! (python/srspm/sweep/native.py declares the same structures).
//!
//! A runner is one loaded FMU library and one instance of it ([`fmu::Instance`]), reset between
//! runs, as the fmpy path keeps one per worker thread. A run makes the fmpy path's FMI calls in its
//! order, with its arguments and its reading of the statuses; the metrics are reduced as the samples
//! arrive ([`reduce`]), to the bits of the fmpy path's numpy reductions.
//!
//! Every function checks its pointers and arguments and answers an error naming the argument; no
//! panic crosses the boundary. A runner is used by one thread at a time.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::{ptr, slice};

pub mod fmu;
pub mod reduce;

use fmu::{Experiment, Instance, Start};
use reduce::Reduction;

/// One start value: `kind` 0 Real (`real`), 1 Integer (`integer`), 2 Boolean (`integer` != 0).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct SrspmStart {
    pub kind: c_int,
    pub vr: u32,
    pub real: f64,
    pub integer: c_int,
}

/// One metric: its reduction (0 max, 1 min, 2 final, 3 max-abs, 4 time-of-max) of the outputs
/// `columns[first .. first + count]` (indices into `outputs`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct SrspmMetric {
    pub reduction: c_int,
    pub first: usize,
    pub count: usize,
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct SrspmExperiment {
    pub start: *const SrspmStart,
    pub n_start: usize,
    pub stop_time: f64,
    pub step: f64,
    pub steps: u64,
    pub outputs: *const u32,
    pub n_outputs: usize,
    pub metrics: *const SrspmMetric,
    pub n_metrics: usize,
    pub columns: *const usize,
    pub n_columns: usize,
}

/// A message the FMU logged at Warning or worse (bytes, not NUL-terminated), valid until the
/// runner's next run or its close.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct SrspmMessage {
    pub status: c_int,
    pub text: *const u8,
    pub len: usize,
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct SrspmOutcome {
    /// The worst fmi2Status as the fmpy path reports it.
    pub status: c_int,
    /// The last communication point reached; NaN if initialization was refused.
    pub t_last: f64,
    /// 1 if fmi2GetReal failed (then `get_real_status` is its status and the metrics are NaN).
    pub get_real_failed: c_int,
    pub get_real_status: c_int,
    /// 1 if the instance was made anew for this run (after Fatal or a refused fmi2Reset).
    pub renewed: c_int,
    /// 1 if a message at Warning or worse needs printf arguments, which only fmpy formats.
    pub unformatted: c_int,
    /// The thread's CPU time over the run, ns (0 where the platform has no thread clock).
    pub cpu_ns: u64,
    pub messages: *const SrspmMessage,
    pub n_messages: usize,
}

/// A runner: the instance, and the messages of its last run.
pub struct Runner {
    instance: Instance,
    messages: Vec<(c_int, Vec<u8>)>,
    views: Vec<SrspmMessage>,
}

/// `s` as a C string for an error buffer of `len` bytes (cut at a character boundary).
///
/// # Safety
/// `buffer` is NULL or writable for `len` bytes.
unsafe fn write_error(s: &str, buffer: *mut c_char, len: usize) {
    if buffer.is_null() || len == 0 {
        return;
    }
    let mut n = s.len().min(len - 1);
    while !s.is_char_boundary(n) {
        n -= 1;
    }
    // SAFETY: the caller gave a writable buffer of len bytes; n + 1 <= len.
    unsafe {
        ptr::copy_nonoverlapping(s.as_ptr(), buffer.cast::<u8>(), n);
        *buffer.add(n) = 0;
    }
}

#[cfg(unix)]
fn thread_cpu_ns() -> u64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: t is a valid timespec to write.
    if unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) } != 0 {
        return 0;
    }
    (t.tv_sec as u64)
        .wrapping_mul(1_000_000_000)
        .wrapping_add(t.tv_nsec as u64)
}

#[cfg(not(unix))]
fn thread_cpu_ns() -> u64 {
    0
}

/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn text<'a>(what: &str, p: *const c_char) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what}: NULL"));
    }
    // SAFETY: the caller's contract.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| format!("{what}: not UTF-8"))
}

/// # Safety
/// `p` points to `n` readable values, or n = 0.
unsafe fn array<'a, T>(what: &str, p: *const T, n: usize) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what}: NULL with {n} entries"));
    }
    // SAFETY: the caller's contract.
    Ok(unsafe { slice::from_raw_parts(p, n) })
}

/// Loads the FMU's shared library (`library`, the binary for this platform) and instantiates it as
/// `name` with the model description's `guid` and the `resources` URI. NULL on failure, with the
/// reason in `error` (`error_len` bytes, NUL-terminated).
///
/// # Safety
/// The strings are NULL or NUL-terminated; `error` is NULL or writable for `error_len` bytes.
#[no_mangle]
pub unsafe extern "C" fn srspm_runner_open(
    library: *const c_char,
    name: *const c_char,
    guid: *const c_char,
    resources: *const c_char,
    error: *mut c_char,
    error_len: usize,
) -> *mut c_void {
    let opened = catch_unwind(AssertUnwindSafe(|| -> Result<Box<Runner>, String> {
        // SAFETY: the caller's contract.
        let (library, name, guid, resources) = unsafe {
            (
                text("library", library)?,
                text("name", name)?,
                text("guid", guid)?,
                text("resources", resources)?,
            )
        };
        let instance = Instance::open(library, name, guid, resources)?;
        Ok(Box::new(Runner {
            instance,
            messages: Vec::new(),
            views: Vec::new(),
        }))
    }))
    .unwrap_or_else(|_| Err("srspm_runner_open: internal error (a panic)".into()));
    match opened {
        Ok(runner) => Box::into_raw(runner).cast(),
        Err(e) => {
            // SAFETY: the caller's contract.
            unsafe { write_error(&e, error, error_len) };
            ptr::null_mut()
        }
    }
}

/// Each metric's reduction and its columns of the outputs.
type Metrics<'a> = Vec<(Reduction, &'a [usize])>;

fn experiment_parts(e: &SrspmExperiment) -> Result<(Vec<Start>, &[u32], Metrics<'_>), String> {
    if !(e.step > 0.0 && e.step.is_finite()) {
        return Err(format!(
            "experiment.step: must be finite and > 0, got {}",
            e.step
        ));
    }
    if !e.stop_time.is_finite() {
        return Err(format!(
            "experiment.stop_time: must be finite, got {}",
            e.stop_time
        ));
    }
    // SAFETY: the caller's contract (srspm_runner_run).
    let (start, outputs, metrics, columns) = unsafe {
        (
            array("experiment.start", e.start, e.n_start)?,
            array("experiment.outputs", e.outputs, e.n_outputs)?,
            array("experiment.metrics", e.metrics, e.n_metrics)?,
            array("experiment.columns", e.columns, e.n_columns)?,
        )
    };
    let start = start
        .iter()
        .enumerate()
        .map(|(i, s)| match s.kind {
            0 => Ok(Start::Real(s.vr, s.real)),
            1 => Ok(Start::Integer(s.vr, s.integer)),
            2 => Ok(Start::Boolean(s.vr, s.integer != 0)),
            k => Err(format!(
                "experiment.start[{i}].kind: 0, 1 or 2 (Real, Integer, Boolean), got {k}"
            )),
        })
        .collect::<Result<_, _>>()?;
    if let Some(i) = columns.iter().position(|&c| c >= outputs.len()) {
        return Err(format!(
            "experiment.columns[{i}]: {} is not an index of the {} outputs",
            columns[i],
            outputs.len()
        ));
    }
    let metrics = metrics
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let reduction = Reduction::from_code(m.reduction).ok_or_else(|| {
                format!(
                    "experiment.metrics[{i}].reduction: 0 to 4, got {}",
                    m.reduction
                )
            })?;
            let cols = m
                .first
                .checked_add(m.count)
                .filter(|&end| m.count > 0 && end <= columns.len())
                .map(|end| &columns[m.first..end])
                .ok_or_else(|| {
                    format!(
                        "experiment.metrics[{i}]: columns {} + {} outside the {} given",
                        m.first,
                        m.count,
                        columns.len()
                    )
                })?;
            Ok((reduction, cols))
        })
        .collect::<Result<_, String>>()?;
    Ok((start, outputs, metrics))
}

/// One run: the metrics to `metrics` (`experiment.n_metrics` values), the rest to `outcome`.
/// 0, or -1 with the reason in `error` (a bad argument, or an instance that could not be made anew).
///
/// # Safety
/// `runner` is NULL or from srspm_runner_open and not closed; the experiment's arrays have the
/// lengths given; `metrics` is writable for n_metrics values; `error` as in srspm_runner_open.
#[no_mangle]
pub unsafe extern "C" fn srspm_runner_run(
    runner: *mut c_void,
    experiment: *const SrspmExperiment,
    metrics: *mut f64,
    outcome: *mut SrspmOutcome,
    error: *mut c_char,
    error_len: usize,
) -> c_int {
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
        if runner.is_null() || experiment.is_null() || outcome.is_null() {
            return Err("srspm_runner_run: runner, experiment and outcome must not be NULL".into());
        }
        // SAFETY: the caller's contract.
        let (runner, e) = unsafe { (&mut *runner.cast::<Runner>(), &*experiment) };
        let (start, outputs, metric_columns) = experiment_parts(e)?;
        let out: &mut [f64] = match (e.n_metrics, metrics.is_null()) {
            (0, _) => &mut [],
            (_, true) => return Err("srspm_runner_run: metrics: NULL".into()),
            // SAFETY: the caller's contract: writable for n_metrics values.
            (n, false) => unsafe { slice::from_raw_parts_mut(metrics, n) },
        };
        let experiment = Experiment {
            start: &start,
            stop_time: e.stop_time,
            step: e.step,
            steps: e.steps,
            outputs,
            metrics: &metric_columns,
        };
        let cpu0 = thread_cpu_ns();
        let o = runner.instance.run(&experiment, out)?;
        let cpu_ns = thread_cpu_ns().saturating_sub(cpu0);
        runner.messages = std::mem::take(&mut *runner.instance.log().messages());
        runner.views = runner
            .messages
            .iter()
            .map(|(status, text)| SrspmMessage {
                status: *status,
                text: text.as_ptr(),
                len: text.len(),
            })
            .collect();
        // SAFETY: checked non-NULL above; the caller's contract makes it writable.
        unsafe {
            *outcome = SrspmOutcome {
                status: o.status,
                t_last: o.t_last,
                get_real_failed: o.get_real_failed.is_some().into(),
                get_real_status: o.get_real_failed.unwrap_or(0),
                renewed: o.renewed.into(),
                unformatted: o.unformatted.into(),
                cpu_ns,
                messages: runner.views.as_ptr(),
                n_messages: runner.views.len(),
            };
        }
        Ok(())
    }))
    .unwrap_or_else(|_| Err("srspm_runner_run: internal error (a panic)".into()));
    match result {
        Ok(()) => 0,
        Err(e) => {
            // SAFETY: the caller's contract.
            unsafe { write_error(&e, error, error_len) };
            -1
        }
    }
}

/// Frees the instance and unloads the library. NULL is ignored.
///
/// # Safety
/// `runner` is NULL or from srspm_runner_open, and not used again.
#[no_mangle]
pub unsafe extern "C" fn srspm_runner_close(runner: *mut c_void) {
    if !runner.is_null() {
        // SAFETY: the caller's contract: a Box from srspm_runner_open, closed once.
        let runner = unsafe { Box::from_raw(runner.cast::<Runner>()) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(runner)));
    }
}
