//! fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives (FMI 2.0.5 §4.2.1): the
//! capabilities `canInterpolateInputs` and `maxOutputDerivativeOrder`, which a model claims with
//! [`Slave::MAX_INPUT_DERIVATIVE_ORDER`] and [`Slave::MAX_OUTPUT_DERIVATIVE_ORDER`].
//!
//! Every argument is checked before anything is applied or written: the pointers, each value
//! reference (a Real variable; an input, continuous, for the setter; an output for the getter),
//! each order (1 ..= the model's maximum: "0 is not allowed") and each value (finite). The
//! states are those of the §4.2.4 table (`allowed::SET_REAL_INPUT_DERIVATIVES`: instantiated,
//! initializationMode, stepComplete, "the same as for fmi2SetReal"; and
//! `allowed::GET_REAL_OUTPUT_DERIVATIVES`: stepComplete, stepFailed, stepCanceled, terminated,
//! error). A model that claims nothing answers fmi2Error, "not supported", in those states.

use crate::boundary::{slice, slice_mut, Error};
use crate::state::allowed;
use crate::types::*;
use crate::variables::{Access, Causality, Num, Slave, Variability, Variable};

/// The Real variable behind `vr`, with `causality`; for the setter also continuous.
fn real_row<S: Slave>(
    func: &str,
    vr: fmi2ValueReference,
    causality: Causality,
) -> Result<&'static Variable<S>, Error> {
    let v = S::variables()
        .get(vr as usize)
        .filter(|v| matches!(v.access, Access::Real { .. }))
        .ok_or_else(|| {
            Error(format!(
                "{func}: unknown value reference {vr} (no Real variable has it)"
            ))
        })?;
    let who = format!("{func}: variable {:?} (value reference {vr})", v.name);
    if v.causality != causality {
        return Err(Error(format!(
            "{who} has causality {}, not {}",
            v.causality.as_str(),
            causality.as_str()
        )));
    }
    if causality == Causality::Input && v.variability != Variability::Continuous {
        return Err(Error(format!(
            "{who} has variability {}: only continuous inputs are interpolated",
            v.variability.as_str()
        )));
    }
    Ok(v)
}

/// Both functions belong to Co-Simulation (FMI 2.0.5 §4.2.1): an instance of fmi2ModelExchange,
/// whose instantiated and initializationMode states the masks share, refuses them.
fn co_simulation_only(func: &str, model_exchange: bool) -> Result<(), Error> {
    if model_exchange {
        Err(Error(format!(
            "{func}: a Co-Simulation function, and this instance is fmi2ModelExchange"
        )))
    } else {
        Ok(())
    }
}

/// `order` within 1 ..= `max`; the message names the variable.
fn check_order(
    func: &str,
    vr: fmi2ValueReference,
    name: &str,
    order: i32,
    max: i32,
) -> Result<(), Error> {
    if (1..=max).contains(&order) {
        Ok(())
    } else {
        Err(Error(format!(
            "{func}: variable {name:?} (value reference {vr}): order {order} is not in 1 ..= {max}"
        )))
    }
}

pub unsafe fn set_real_input_derivatives<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    on_instance!(c, F, allowed::SET_REAL_INPUT_DERIVATIVES, |inst| {
        co_simulation_only(F, inst.model_exchange)?;
        let max = S::MAX_INPUT_DERIVATIVE_ORDER;
        if max < 1 {
            return Err(Error(format!(
                "{F}: not supported (canInterpolateInputs=\"false\")"
            )));
        }
        // SAFETY: the master passes `nvr` references, orders and values.
        let (vrs, orders, values) = unsafe {
            (
                slice(vr, nvr, F, "vr")?,
                slice(order, nvr, F, "order")?,
                slice(value, nvr, F, "value")?,
            )
        };
        let mut checked = Vec::with_capacity(nvr);
        for ((&r, &k), &x) in vrs.iter().zip(orders).zip(values) {
            let v = real_row::<S>(F, r, Causality::Input)?;
            check_order(F, r, v.name, k, max)?;
            if let Some(why) = S::input_derivative_refused(r as usize, k) {
                return Err(Error(format!(
                    "{F}: variable {:?} (value reference {r}): no derivative of order {k}: {why}",
                    v.name
                )));
            }
            if !x.is_finite() {
                return Err(Error(format!(
                    "{F}: variable {:?} (value reference {r}): derivative of order {k} = {} is not finite",
                    v.name,
                    Num(x)
                )));
            }
            if let Some(row) = S::input_derivative_row(r as usize, k) {
                let w = &S::variables()[row];
                w.check(x).map_err(|e| {
                    Error(format!(
                        "{F}: variable {:?} (value reference {r}): its derivative of order {k} is {}: {e}",
                        v.name, w.name
                    ))
                })?;
            }
            checked.push((r as usize, k, x));
        }
        for (r, k, x) in checked {
            inst.data.slave.set_input_derivative(r, k, x);
        }
        Ok(fmi2OK)
    })
}

pub unsafe fn get_real_output_derivatives<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_real_output_derivatives_as::<S>(
            "fmi2GetRealOutputDerivatives",
            c,
            vr,
            nvr,
            order,
            value,
        )
    }
}

/// [`get_real_output_derivatives`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn get_real_output_derivatives_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    on_instance!(c, func, allowed::GET_REAL_OUTPUT_DERIVATIVES, |inst| {
        co_simulation_only(func, inst.model_exchange)?;
        let max = S::MAX_OUTPUT_DERIVATIVE_ORDER;
        if max < 1 {
            return Err(Error(format!(
                "{func}: not supported (maxOutputDerivativeOrder=\"0\")"
            )));
        }
        // SAFETY: the master passes `nvr` references and orders, and room for `nvr` values.
        let (vrs, orders, values) = unsafe {
            (
                slice(vr, nvr, func, "vr")?,
                slice(order, nvr, func, "order")?,
                slice_mut(value, nvr, func, "value")?,
            )
        };
        let mut rows = Vec::with_capacity(nvr);
        for (&r, &k) in vrs.iter().zip(orders) {
            let v = real_row::<S>(func, r, Causality::Output)?;
            check_order(func, r, v.name, k, max)?;
            rows.push((r, v, k));
        }
        if rows.is_empty() {
            return Ok(fmi2OK);
        }
        let slave = &mut inst.data.slave;
        slave
            .outputs()
            .map_err(|e| Error(format!("{func}: the outputs are refused: {e}")))?;
        let mut answers = Vec::with_capacity(nvr);
        for (r, v, k) in rows {
            let who = format!("{func}: variable {:?} (value reference {r})", v.name);
            let d = slave
                .output_derivative(r as usize, k)
                .map_err(|e| Error(format!("{who}, order {k}: {e}")))?;
            if !d.is_finite() {
                return Err(Error(format!(
                    "{who}: the derivative of order {k} is {} (not finite)",
                    Num(d)
                )));
            }
            answers.push(d);
        }
        values.copy_from_slice(&answers);
        Ok(fmi2OK)
    })
}
