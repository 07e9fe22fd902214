//! Getting and setting variable values.

use crate::boundary::{slice, slice_mut, Error};
use crate::state::{allowed, State};
use crate::types::*;
use crate::variables::{Accessor, Causality, Num, Slave, Value, Variability, Variable};

/// The variable behind `vr` with its typed accessor, if it has type `T`; else a message
/// naming the reference.
fn lookup<S: Slave, T: Value>(
    func: &str,
    vr: fmi2ValueReference,
) -> Result<(&'static Variable<S>, Accessor<S, T>), Error> {
    S::variables()
        .get(vr as usize)
        .and_then(|v| Some((v, T::accessor(&v.access)?)))
        .ok_or_else(|| {
            Error(format!(
                "{func}: unknown value reference {vr} (no {} variable has it)",
                T::TYPE
            ))
        })
}

/// Whether `v` may be set in `state` (table of §4.2.4 and its footnotes); its setter if so.
fn settable<S, T>(
    func: &str,
    vr: fmi2ValueReference,
    v: &Variable<S>,
    access: &Accessor<S, T>,
    state: State,
) -> Result<fn(&mut S, usize, T), Error> {
    let who = format!("{func}: variable {:?} (value reference {vr})", v.name);
    match (v.causality, v.variability, state, access.set) {
        (Causality::Output | Causality::Local, ..) => Err(format!(
            "{who} has causality {} and cannot be set",
            v.causality.as_str()
        )),
        (
            Causality::Parameter,
            Variability::Fixed,
            State::StepComplete | State::EventMode | State::ContinuousTimeMode,
            _,
        ) => Err(format!(
            "{who} is a fixed parameter and cannot be set after initialization"
        )),
        (Causality::Parameter, _, State::ContinuousTimeMode, _)
        | (_, Variability::Discrete, State::ContinuousTimeMode, _) => Err(format!(
            "{who} can only be set in eventMode, not in continuousTimeMode (FMI 2.0.5 §3.2.3)"
        )),
        (.., None) => Err(format!("{who} has no setter in the model's table")),
        (.., Some(set)) => Ok(set),
    }
    .map_err(Error)
}

/// Shared body of the typed getters.
unsafe fn get_values<S: Slave, T: Value + CValue>(
    c: fmi2Component,
    func: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> fmi2Status {
    on_instance!(c, func, allowed::GET, |inst| {
        // SAFETY: the master passes `nvr` references at `vr` and room for `nvr` values.
        let (vrs, values) = unsafe {
            (
                slice(vr, nvr, func, "vr")?,
                slice_mut(value, nvr, func, "value")?,
            )
        };
        let vars = vrs
            .iter()
            .map(|&r| lookup::<S, T>(func, r))
            .collect::<Result<Vec<_>, _>>()?;
        if vars.iter().any(|(v, _)| v.causality == Causality::Output) {
            inst.data
                .slave
                .outputs()
                .map_err(|e| Error(format!("{func}: the outputs are refused: {e}")))?;
        }
        let read: Vec<T> = vars
            .iter()
            .map(|(v, a)| (a.get)(&inst.data.slave, v.index))
            .collect();
        not_finite(func, &vars, &read)?;
        for (slot, x) in values.iter_mut().zip(read) {
            *slot = T::to_c(x);
        }
        Ok(fmi2OK)
    })
}

/// No value is answered with fmi2OK unless finite: the first that is not refuses the read,
/// named (a model's `outputs` should have refused it first, saying why).
fn not_finite<S, T: Value>(
    func: &str,
    vars: &[(&Variable<S>, Accessor<S, T>)],
    read: &[T],
) -> Result<(), Error> {
    match vars
        .iter()
        .zip(read)
        .find(|(_, x)| x.number().is_some_and(|n| !n.is_finite()))
    {
        Some(((v, _), x)) => Err(Error(format!(
            "{func}: variable {:?} is {} here (not finite): refused",
            v.name,
            Num(x.number().unwrap_or(f64::NAN))
        ))),
        None => Ok(()),
    }
}

/// Shared body of the typed setters: validate every value, then apply all.
unsafe fn set_values<S: Slave, T: Value + CValue>(
    c: fmi2Component,
    func: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> fmi2Status {
    on_instance!(c, func, allowed::SET, |inst| {
        // SAFETY: the master passes `nvr` references at `vr` and `nvr` values at `value`.
        let (vrs, values) = unsafe {
            (
                slice(vr, nvr, func, "vr")?,
                slice(value, nvr, func, "value")?,
            )
        };
        let mut checked = Vec::with_capacity(nvr);
        for (&r, &x) in vrs.iter().zip(values) {
            let (v, a) = lookup::<S, T>(func, r)?;
            let set = settable(func, r, v, &a, inst.data.state)?;
            let x = T::from_c(x);
            if let Some(n) = x.number() {
                let t = inst.data.time;
                v.check(n).map_err(|e| {
                    format!(
                        "{func}: variable {:?} (value reference {r}) at t = {}: {e}",
                        v.name,
                        Num(t)
                    )
                })?;
            }
            checked.push((v, set, x));
        }
        for (v, set, x) in checked {
            set(&mut inst.data.slave, v.index, x);
        }
        Ok(fmi2OK)
    })
}

/// How a [`Value`] travels through the C API.
pub trait CValue: Value {
    type C: Copy;
    fn to_c(self) -> Self::C;
    fn from_c(c: Self::C) -> Self;
}

impl CValue for f64 {
    type C = fmi2Real;
    fn to_c(self) -> fmi2Real {
        self
    }
    fn from_c(c: fmi2Real) -> f64 {
        c
    }
}

impl CValue for i32 {
    type C = fmi2Integer;
    fn to_c(self) -> fmi2Integer {
        self
    }
    fn from_c(c: fmi2Integer) -> i32 {
        c
    }
}

impl CValue for bool {
    type C = fmi2Boolean;
    fn to_c(self) -> fmi2Boolean {
        fmi2Boolean::from(self)
    }
    fn from_c(c: fmi2Boolean) -> bool {
        c != fmi2False
    }
}

/// The layer has no String variables: after the pointer checks, every value reference is
/// unknown.
unsafe fn no_strings<S: Slave, P>(
    c: fmi2Component,
    func: &'static str,
    mask: u16,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const P,
) -> fmi2Status {
    on_instance!(c, func, mask, |_inst| {
        // SAFETY: the master passes `nvr` references at `vr` and `nvr` strings at `value`.
        let vrs = unsafe {
            let vrs = slice(vr, nvr, func, "vr")?;
            slice(value, nvr, func, "value")?;
            vrs
        };
        match vrs.first() {
            Some(r) => Err(Error(format!(
                "{func}: unknown value reference {r} (no String variable has it)"
            ))),
            None => Ok(fmi2OK),
        }
    })
}

pub unsafe fn get_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_values::<S, f64>(c, "fmi2GetReal", vr, nvr, value) }
}

pub unsafe fn get_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_values::<S, i32>(c, "fmi2GetInteger", vr, nvr, value) }
}

pub unsafe fn get_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_values::<S, bool>(c, "fmi2GetBoolean", vr, nvr, value) }
}

pub unsafe fn get_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { no_strings::<S, _>(c, "fmi2GetString", allowed::GET, vr, nvr, value) }
}

pub unsafe fn set_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<S, f64>(c, "fmi2SetReal", vr, nvr, value) }
}

pub unsafe fn set_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<S, i32>(c, "fmi2SetInteger", vr, nvr, value) }
}

pub unsafe fn set_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<S, bool>(c, "fmi2SetBoolean", vr, nvr, value) }
}

pub unsafe fn set_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { no_strings::<S, _>(c, "fmi2SetString", allowed::SET, vr, nvr, value) }
}
