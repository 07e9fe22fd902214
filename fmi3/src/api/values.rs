//! Getting and setting values: Float64, Int32, Int64 and Boolean address the table's Real,
//! Integer, enumeration and Boolean rows (value reference = row index, as in FMI 2.0); the layer adds the independent
//! variable `time` and, with Model Exchange, one Float64 per event indicator ([`Extra`]).
//! The other types have no variables.

use fmi2::boundary::{slice, slice_mut, Ctx, Error};
use fmi2::state::State;
use fmi2::types::fmi2OK;
use fmi2::variables::{Access, Accessor, Causality, Slave, Value, Variability, Variable};

use super::allowed;
use crate::types::*;

/// A value reference that is not a row of the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extra {
    /// `time`, causality independent: value reference = number of rows.
    Time,
    /// Event indicator `k` (0-based), right after `time` (Model Exchange only).
    Indicator(usize),
}

/// The value reference of `time`.
pub fn time_vr<S: Slave>() -> fmi3ValueReference {
    S::variables().len() as fmi3ValueReference
}

/// How many event indicators the FMU has (0 without Model Exchange).
pub fn indicator_count<S: Slave>() -> usize {
    S::MODEL_EXCHANGE.map_or(0, |me| me.event_indicators)
}

/// `vr` as one of the layer's own variables, if it is one.
pub fn extra<S: Slave>(vr: fmi3ValueReference) -> Option<Extra> {
    let k = (vr as usize).checked_sub(S::variables().len())?;
    match k {
        0 => Some(Extra::Time),
        k if k <= indicator_count::<S>() => Some(Extra::Indicator(k - 1)),
        _ => None,
    }
}

/// An FMI 3.0 type backed by a table type `T`: the C value, the FMI 3.0 name and the rows it
/// addresses (Int32 the plain Integers, Int64 the enumerations, FMI 3.0 §2.4.7.6).
pub trait CValue {
    type T: Value;
    type C: Copy;
    const NAME: &'static str;
    fn admits<S>(_v: &Variable<S>) -> bool {
        true
    }
    fn to_c(x: Self::T) -> Self::C;
    /// The table's value of `c`; `Err` if the table type cannot hold it.
    fn from_c(c: Self::C) -> Result<Self::T, String>;
}

pub enum Float64 {}
pub enum Int32 {}
pub enum Int64 {}
pub enum Boolean {}

impl CValue for Float64 {
    type T = f64;
    type C = fmi3Float64;
    const NAME: &'static str = "Float64";
    fn to_c(x: f64) -> f64 {
        x
    }
    fn from_c(c: f64) -> Result<f64, String> {
        Ok(c)
    }
}

impl CValue for Int32 {
    type T = i32;
    type C = fmi3Int32;
    const NAME: &'static str = "Int32";
    fn admits<S>(v: &Variable<S>) -> bool {
        v.enumeration.is_none()
    }
    fn to_c(x: i32) -> i32 {
        x
    }
    fn from_c(c: i32) -> Result<i32, String> {
        Ok(c)
    }
}

impl CValue for Int64 {
    type T = i32;
    type C = fmi3Int64;
    const NAME: &'static str = "Int64";
    fn admits<S>(v: &Variable<S>) -> bool {
        v.enumeration.is_some()
    }
    fn to_c(x: i32) -> i64 {
        i64::from(x)
    }
    fn from_c(c: i64) -> Result<i32, String> {
        i32::try_from(c).map_err(|_| format!("value {c} is none of the items"))
    }
}

impl CValue for Boolean {
    type T = bool;
    type C = fmi3Boolean;
    const NAME: &'static str = "Boolean";
    fn to_c(x: bool) -> fmi3Boolean {
        fmi3Boolean::from(x)
    }
    fn from_c(c: fmi3Boolean) -> Result<bool, String> {
        Ok(c != fmi3False)
    }
}

fn unknown(func: &str, vr: fmi3ValueReference, ty: &str) -> Error {
    Error(format!(
        "{func}: unknown value reference {vr} (no {ty} variable has it)"
    ))
}

/// A row and its accessor of table type `T`.
type Row<S, T> = (&'static Variable<S>, Accessor<S, T>);

/// The table row behind `vr` with its typed accessor, if `K` addresses it; an enumeration or an
/// Integer asked for by the other Int type is named, with the functions that address it.
fn lookup<S: Slave, K: CValue>(func: &str, vr: fmi3ValueReference) -> Result<Row<S, K::T>, Error> {
    let v = S::variables().get(vr as usize);
    if let Some(v) = v.filter(|v| !K::admits(v) && matches!(v.access, Access::Integer { .. })) {
        let (what, with) = match v.enumeration {
            Some(e) => (format!("an Enumeration ({})", e.name), "Int64"),
            None => ("an Int32".to_string(), "Int32"),
        };
        return Err(Error(format!(
            "{func}: variable {:?} (value reference {vr}) is {what}: fmi3Get{with} and fmi3Set{with} address it",
            v.name
        )));
    }
    v.filter(|v| K::admits(v))
        .and_then(|v| Some((v, K::T::accessor(&v.access)?)))
        .ok_or_else(|| unknown(func, vr, K::NAME))
}

/// Whether `v` may be set in `state` (FMI 3.0 §2.3: parameters before and during
/// initialization, tunable ones also in Event Mode and Step Mode; inputs in every state
/// that allows a set, discrete ones not in Continuous-Time Mode); its setter if so.
fn settable<S, T>(
    func: &str,
    vr: fmi3ValueReference,
    v: &Variable<S>,
    access: &Accessor<S, T>,
    state: State,
) -> Result<fn(&mut S, usize, T), Error> {
    let who = format!("{func}: variable {:?} (value reference {vr})", v.name);
    let after_init = matches!(
        state,
        State::StepComplete | State::EventMode | State::ContinuousTimeMode
    );
    let msg = match (v.causality, v.variability, state, access.set) {
        (Causality::Output | Causality::Local, ..) => format!(
            "{who} has causality {} and cannot be set",
            v.causality.as_str()
        ),
        (Causality::Parameter, Variability::Fixed, ..) if after_init => {
            format!("{who} is a fixed parameter and cannot be set after initialization")
        }
        (Causality::Parameter, _, State::ContinuousTimeMode, _)
        | (_, Variability::Discrete, State::ContinuousTimeMode, _) => {
            format!("{who} can only be set in Event Mode, not in Continuous-Time Mode")
        }
        (.., None) => format!("{who} has no setter in the model's table"),
        (.., Some(set)) => return Ok(set),
    };
    Err(Error(msg))
}

/// `nValues` must be `nValueReferences`: every variable is a scalar.
fn check_counts(func: &str, nvr: usize, n_values: usize) -> Result<(), Error> {
    if nvr == n_values {
        Ok(())
    } else {
        Err(Error(format!(
            "{func}: nValues = {n_values}, but the {nvr} value references name {nvr} scalars"
        )))
    }
}

/// The value of `time` or of an event indicator.
fn extra_value<S: Slave>(func: &str, inst: &Ctx<'_, S>, e: Extra) -> Result<f64, Error> {
    match e {
        Extra::Time => Ok(inst.data.time),
        Extra::Indicator(k) => {
            let me = S::MODEL_EXCHANGE.ok_or_else(|| unknown(func, 0, "Float64"))?;
            let mut z = vec![0.0; me.event_indicators];
            (me.indicators)(&inst.data.slave, &mut z).map_err(|e| format!("{func}: {e}"))?;
            Ok(z[k])
        }
    }
}

/// The value of one of the layer's own variables behind a value reference, if it is one.
type ExtrasFn<S, T> = fn(&str, &Ctx<'_, S>, fmi3ValueReference) -> Result<Option<T>, Error>;

/// Shared body of fmi3GetFloat64, fmi3GetInt32, fmi3GetInt64 and fmi3GetBoolean.
unsafe fn get_values<S: Slave, K: CValue>(
    c: fmi3Instance,
    func: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut K::C,
    n_values: usize,
    extras: ExtrasFn<S, K::T>,
) -> fmi3Status {
    on_instance!(c, func, allowed::GET, |inst| {
        check_counts(func, nvr, n_values)?;
        // SAFETY: the importer passes `nvr` references at `vr` and room for `nValues` values.
        let (vrs, values) = unsafe {
            (
                slice(vr, nvr, func, "valueReferences")?,
                slice_mut(value, n_values, func, "values")?,
            )
        };
        let mut rows = Vec::with_capacity(nvr);
        for &r in vrs {
            rows.push(match extras(func, inst, r)? {
                Some(x) => Err(x),
                None => Ok(lookup::<S, K>(func, r)?),
            });
        }
        let reads_output = rows
            .iter()
            .any(|row| matches!(row, Ok((v, _)) if v.causality == Causality::Output));
        if reads_output {
            inst.data
                .slave
                .outputs()
                .map_err(|e| Error(format!("{func}: the outputs are refused: {e}")))?;
        }
        let read: Vec<K::T> = rows
            .iter()
            .map(|row| match row {
                Ok((v, a)) => (a.get)(&inst.data.slave, v.index),
                Err(x) => *x,
            })
            .collect();
        if let Some((row, x)) = rows
            .iter()
            .zip(&read)
            .find(|(_, x)| x.number().is_some_and(|n| !n.is_finite()))
        {
            let name = row.as_ref().map_or("an event indicator", |(v, _)| v.name);
            return Err(Error(format!(
                "{func}: {name} is {} here (not finite): refused",
                fmi2::Num(x.number().unwrap_or(f64::NAN))
            )));
        }
        for (slot, x) in values.iter_mut().zip(read) {
            *slot = K::to_c(x);
        }
        Ok(fmi2OK)
    })
}

fn float64_extras<S: Slave>(
    func: &str,
    inst: &Ctx<'_, S>,
    vr: fmi3ValueReference,
) -> Result<Option<f64>, Error> {
    extra::<S>(vr)
        .map(|e| extra_value(func, inst, e))
        .transpose()
}

fn no_extras<S: Slave, T>(
    _: &str,
    _: &Ctx<'_, S>,
    _: fmi3ValueReference,
) -> Result<Option<T>, Error> {
    Ok(None)
}

/// Shared body of fmi3SetFloat64, fmi3SetInt32, fmi3SetInt64 and fmi3SetBoolean: check every value, then
/// apply all.
unsafe fn set_values<S: Slave, K: CValue>(
    c: fmi3Instance,
    func: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const K::C,
    n_values: usize,
) -> fmi3Status {
    on_instance!(c, func, allowed::SET, |inst| {
        check_counts(func, nvr, n_values)?;
        // SAFETY: the importer passes `nvr` references at `vr` and `nValues` values.
        let (vrs, values) = unsafe {
            (
                slice(vr, nvr, func, "valueReferences")?,
                slice(value, n_values, func, "values")?,
            )
        };
        let mut checked = Vec::with_capacity(nvr);
        for (&r, &x) in vrs.iter().zip(values) {
            match extra::<S>(r).filter(|_| K::NAME == "Float64") {
                Some(Extra::Time) => {
                    return Err(Error(format!(
                        "{func}: value reference {r} is time, the independent variable: set it with fmi3DoStep or fmi3SetTime"
                    )))
                }
                Some(Extra::Indicator(k)) => {
                    return Err(Error(format!(
                        "{func}: value reference {r} is event indicator {} (causality local) and cannot be set",
                        k + 1
                    )))
                }
                None => {}
            }
            let (v, a) = lookup::<S, K>(func, r)?;
            let set = settable(func, r, v, &a, inst.data.state)?;
            let refuse =
                |e: String| format!("{func}: variable {:?} (value reference {r}): {e}", v.name);
            let x = K::from_c(x).map_err(refuse)?;
            if let Some(n) = x.number() {
                v.check(n).map_err(refuse)?;
            }
            checked.push((v, set, x));
        }
        for (v, set, x) in checked {
            set(&mut inst.data.slave, v.index, x);
        }
        Ok(fmi2OK)
    })
}

pub unsafe fn get_float64<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    let f = "fmi3GetFloat64";
    // SAFETY: forwarded contract.
    unsafe { get_values::<S, Float64>(c, f, vr, nvr, values, n_values, float64_extras::<S>) }
}

pub unsafe fn get_int32<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    let f = "fmi3GetInt32";
    // SAFETY: forwarded contract.
    unsafe { get_values::<S, Int32>(c, f, vr, nvr, values, n_values, no_extras::<S, i32>) }
}

pub unsafe fn get_boolean<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    let f = "fmi3GetBoolean";
    // SAFETY: forwarded contract.
    unsafe { get_values::<S, Boolean>(c, f, vr, nvr, values, n_values, no_extras::<S, bool>) }
}

pub unsafe fn set_float64<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<S, Float64>(c, "fmi3SetFloat64", vr, nvr, values, n_values) }
}

pub unsafe fn set_int32<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<S, Int32>(c, "fmi3SetInt32", vr, nvr, values, n_values) }
}

pub unsafe fn get_int64<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    let f = "fmi3GetInt64";
    // SAFETY: forwarded contract.
    unsafe { get_values::<S, Int64>(c, f, vr, nvr, values, n_values, no_extras::<S, i32>) }
}

pub unsafe fn set_int64<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<S, Int64>(c, "fmi3SetInt64", vr, nvr, values, n_values) }
}

pub unsafe fn set_boolean<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { set_values::<S, Boolean>(c, "fmi3SetBoolean", vr, nvr, values, n_values) }
}

/// The getters and setters of the types no variable has (Float32, Int8 … UInt64 but Int32 and Int64,
/// String, Binary, Clock): after the state and pointer checks, every value reference is
/// unknown. `values` is checked for `n_values` elements.
pub unsafe fn no_variables<S: Slave, P>(
    c: fmi3Instance,
    func: &'static str,
    ty: &'static str,
    mask: u16,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const P,
    n_values: usize,
) -> fmi3Status {
    on_instance!(c, func, mask, |_inst| {
        // SAFETY: the importer passes `nvr` references at `vr` and `nValues` values at
        // `values`.
        let vrs = unsafe {
            let vrs = slice(vr, nvr, func, "valueReferences")?;
            slice(values, n_values, func, "values")?;
            vrs
        };
        match vrs.first() {
            Some(&r) => Err(unknown(func, r, ty)),
            None => Ok(fmi2OK),
        }
    })
}

/// Declares the getter and setter of a type without variables.
macro_rules! without_variables {
    ($($get:ident $set:ident $ty:ty, $name:literal;)*) => {$(
        pub unsafe fn $get<S: Slave>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $ty,
            n_values: usize,
        ) -> fmi3Status {
            let f = concat!("fmi3Get", $name);
            // SAFETY: forwarded contract.
            unsafe { no_variables::<S, $ty>(c, f, $name, allowed::GET, vr, nvr, values, n_values) }
        }

        pub unsafe fn $set<S: Slave>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $ty,
            n_values: usize,
        ) -> fmi3Status {
            let f = concat!("fmi3Set", $name);
            // SAFETY: forwarded contract.
            unsafe { no_variables::<S, $ty>(c, f, $name, allowed::SET, vr, nvr, values, n_values) }
        }
    )*};
}

without_variables! {
    get_float32 set_float32 fmi3Float32, "Float32";
    get_int8 set_int8 fmi3Int8, "Int8";
    get_uint8 set_uint8 fmi3UInt8, "UInt8";
    get_int16 set_int16 fmi3Int16, "Int16";
    get_uint16 set_uint16 fmi3UInt16, "UInt16";
    get_uint32 set_uint32 fmi3UInt32, "UInt32";
    get_uint64 set_uint64 fmi3UInt64, "UInt64";
    get_string set_string fmi3String, "String";
}

pub unsafe fn get_binary<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value_sizes: *mut usize,
    values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    let (f, mask) = ("fmi3GetBinary", allowed::GET);
    // SAFETY: the sizes array has `nValues` entries too.
    if let Err(e) = unsafe { slice_mut(value_sizes, n_values, f, "valueSizes") } {
        return on_instance!(c, f, mask, |_inst| { Err(Error(e)) });
    }
    // SAFETY: forwarded contract.
    unsafe { no_variables::<S, fmi3Binary>(c, f, "Binary", mask, vr, nvr, values, n_values) }
}

pub unsafe fn set_binary<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value_sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    let (f, mask) = ("fmi3SetBinary", allowed::SET);
    // SAFETY: the sizes array has `nValues` entries too.
    if let Err(e) = unsafe { slice(value_sizes, n_values, f, "valueSizes") } {
        return on_instance!(c, f, mask, |_inst| { Err(Error(e)) });
    }
    // SAFETY: forwarded contract.
    unsafe { no_variables::<S, fmi3Binary>(c, f, "Binary", mask, vr, nvr, values, n_values) }
}

/// Clocks have one value per value reference.
pub unsafe fn get_clock<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    let f = "fmi3GetClock";
    // SAFETY: forwarded contract.
    unsafe { no_variables::<S, fmi3Clock>(c, f, "Clock", allowed::GET, vr, nvr, values, nvr) }
}

pub unsafe fn set_clock<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    let f = "fmi3SetClock";
    // SAFETY: forwarded contract.
    unsafe { no_variables::<S, fmi3Clock>(c, f, "Clock", allowed::SET, vr, nvr, values, nvr) }
}
