//! The FMI 2.0 Model Exchange functions (§3.2) and fmi2GetDirectionalDerivative, generic over
//! [`Slave`]: a model without [`Slave::MODEL_EXCHANGE`] never reaches the ME states (its
//! fmi2Instantiate refuses fmi2ModelExchange), so every call answers fmi2Error there.

use crate::boundary::{out, slice, slice_mut, Ctx, Error};
use crate::model_exchange::{derivative_rows, input_rows, state_rows, ModelExchangeFns};
use crate::state::{allowed, ModelLog, State};
use crate::types::*;
use crate::variables::{Access, Causality, Num, Slave};

/// The model's ME functions, or why there are none.
fn fns<S: Slave>(func: &str) -> Result<ModelExchangeFns<S>, Error> {
    S::MODEL_EXCHANGE.ok_or_else(|| Error(format!("{func}: this FMU only supports Co-Simulation")))
}

/// How many continuous states the table defines.
pub fn state_count<S: Slave>() -> usize {
    derivative_rows(S::variables()).count()
}

/// `n` as the length the model needs, else a message naming the argument.
fn check_len(func: &str, arg: &str, n: usize, needed: usize) -> Result<(), Error> {
    if n == needed {
        Ok(())
    } else {
        Err(Error(format!(
            "{func}: {arg} = {n}, but the FMU has {needed}"
        )))
    }
}

/// Sets the state and answers fmi2OK.
fn go<S>(inst: &mut Ctx<'_, S>, state: State) -> Result<fmi2Status, Error> {
    inst.data.state = state;
    Ok(fmi2OK)
}

pub unsafe fn enter_event_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { enter_event_mode_as::<S>("fmi2EnterEventMode", c) }
}

/// [`enter_event_mode`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn enter_event_mode_as<S: Slave>(func: &'static str, c: fmi2Component) -> fmi2Status {
    on_instance!(c, func, allowed::ENTER_EVENT_MODE, |inst| {
        go(inst, State::EventMode)
    })
}

pub unsafe fn enter_continuous_time_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { enter_continuous_time_mode_as::<S>("fmi2EnterContinuousTimeMode", c) }
}

/// [`enter_continuous_time_mode`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn enter_continuous_time_mode_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
) -> fmi2Status {
    on_instance!(c, func, allowed::ENTER_CONTINUOUS_TIME_MODE, |inst| {
        go(inst, State::ContinuousTimeMode)
    })
}

/// The model's event update; `terminateSimulation` comes with a message from the model.
pub unsafe fn new_discrete_states<S: Slave>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { new_discrete_states_as::<S>("fmi2NewDiscreteStates", c, event_info) }
}

/// [`new_discrete_states`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn new_discrete_states_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    on_instance!(c, func, allowed::NEW_DISCRETE_STATES, |inst| {
        let me = fns::<S>(func)?;
        // SAFETY: `event_info` is NULL or valid for a write of one fmi2EventInfo.
        let info = unsafe { out(event_info, func, "fmi2eventInfo") }?;
        let mut log = ModelLog {
            logger: inst.logger,
            warned: false,
        };
        let d = &mut inst.body.data;
        let update =
            (me.event_update)(&mut d.slave, &mut log).map_err(|e| format!("{func}: {e}"))?;
        let next = (me.next_time_event)(&d.slave).filter(|t| t.is_finite());
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2False,
            terminateSimulation: fmi2Boolean::from(update.terminate),
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: fmi2Boolean::from(update.states_changed),
            nextEventTimeDefined: fmi2Boolean::from(next.is_some() && !update.terminate),
            nextEventTime: next.unwrap_or(0.0),
        };
        d.terminated = update.terminate;
        Ok(if log.warned { fmi2Warning } else { fmi2OK })
    })
}

/// No step events: both answers are always false.
pub unsafe fn completed_integrator_step<S: Slave>(
    c: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        completed_integrator_step_as::<S>(
            "fmi2CompletedIntegratorStep",
            c,
            _no_set_fmu_state_prior_to_current_point,
            enter_event_mode,
            terminate_simulation,
        )
    }
}

/// [`completed_integrator_step`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn completed_integrator_step_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    on_instance!(c, func, allowed::COMPLETED_INTEGRATOR_STEP, |_inst| {
        // SAFETY: both are NULL or valid for a write of one fmi2Boolean.
        let (event, stop) = unsafe {
            (
                out(enter_event_mode, func, "enterEventMode")?,
                out(terminate_simulation, func, "terminateSimulation")?,
            )
        };
        (*event, *stop) = (fmi2False, fmi2False);
        Ok(fmi2OK)
    })
}

pub unsafe fn set_time<S: Slave>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_time_as::<S>("fmi2SetTime", c, time) }
}

/// [`set_time`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn set_time_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    time: fmi2Real,
) -> fmi2Status {
    on_instance!(c, func, allowed::SET_TIME, |inst| {
        let me = fns::<S>(func)?;
        if !time.is_finite() || time < inst.data.start_time {
            return Err(Error(format!(
                "{func}: time = {} must be finite and >= the startTime {}",
                Num(time),
                Num(inst.data.start_time)
            )));
        }
        (me.set_time)(&mut inst.data.slave, time).map_err(|e| format!("{func}: {e}"))?;
        inst.data.time = time;
        Ok(fmi2OK)
    })
}

pub unsafe fn set_continuous_states<S: Slave>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_continuous_states_as::<S>("fmi2SetContinuousStates", c, x, nx) }
}

/// [`set_continuous_states`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn set_continuous_states_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    on_instance!(c, func, allowed::SET_CONTINUOUS_STATES, |inst| {
        let me = fns::<S>(func)?;
        check_len(func, "nx", nx, state_count::<S>())?;
        // SAFETY: the importer passes `nx` values at `x`.
        let x = unsafe { slice(x, nx, func, "x") }?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(Error(format!(
                "{func}: x[{k}] = {} is not finite",
                Num(x[k])
            )));
        }
        (me.set_states)(&mut inst.data.slave, x).map_err(|e| format!("{func}: {e}"))?;
        Ok(fmi2OK)
    })
}

/// Shared body of the four functions that fill an array of the model's.
unsafe fn fill<S: Slave>(
    c: fmi2Component,
    func: &'static str,
    mask: u16,
    arg: (&str, &str),
    values: *mut fmi2Real,
    n: usize,
    needed: impl FnOnce(&ModelExchangeFns<S>) -> usize,
    write: impl FnOnce(&ModelExchangeFns<S>, &S, &mut [f64]) -> Result<(), String>,
) -> fmi2Status {
    on_instance!(c, func, mask, |inst| {
        let me = fns::<S>(func)?;
        check_len(func, arg.1, n, needed(&me))?;
        // SAFETY: the importer passes room for `n` values.
        let values = unsafe { slice_mut(values, n, func, arg.0) }?;
        write(&me, &inst.data.slave, values).map_err(|e| format!("{func}: {e}"))?;
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(Error(format!(
                "{func}: {}[{k}] = {} is not finite",
                arg.0,
                Num(values[k])
            )));
        }
        Ok(fmi2OK)
    })
}

pub unsafe fn get_derivatives<S: Slave>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_derivatives_as::<S>("fmi2GetDerivatives", c, derivatives, nx) }
}

/// [`get_derivatives`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn get_derivatives_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_derivatives_in::<S>(func, allowed::GET_DERIVATIVES, c, derivatives, nx) }
}

/// [`get_derivatives_as`] in the states of `mask` (FMI 3.0 also allows Initialization Mode).
pub unsafe fn get_derivatives_in<S: Slave>(
    func: &'static str,
    mask: u16,
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = func;
    let n = |_: &ModelExchangeFns<S>| state_count::<S>();
    // SAFETY: forwarded contract.
    unsafe {
        fill::<S>(
            c,
            f,
            mask,
            ("derivatives", "nx"),
            derivatives,
            nx,
            n,
            |me, s, v| (me.derivatives)(s, v),
        )
    }
}

pub unsafe fn get_event_indicators<S: Slave>(
    c: fmi2Component,
    indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_event_indicators_as::<S>("fmi2GetEventIndicators", c, indicators, ni) }
}

/// [`get_event_indicators`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn get_event_indicators_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    let (f, mask) = (func, allowed::GET_EVENT_INDICATORS);
    let n = |me: &ModelExchangeFns<S>| me.event_indicators;
    // SAFETY: forwarded contract.
    unsafe {
        fill::<S>(
            c,
            f,
            mask,
            ("eventIndicators", "ni"),
            indicators,
            ni,
            n,
            |me, s, v| (me.indicators)(s, v),
        )
    }
}

pub unsafe fn get_continuous_states<S: Slave>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_continuous_states_as::<S>("fmi2GetContinuousStates", c, x, nx) }
}

/// [`get_continuous_states`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn get_continuous_states_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let (f, mask) = (func, allowed::GET_EVENT_INDICATORS);
    let n = |_: &ModelExchangeFns<S>| state_count::<S>();
    // SAFETY: forwarded contract.
    unsafe {
        fill::<S>(c, f, mask, ("x", "nx"), x, nx, n, |me, s, v| {
            (me.states)(s, v)
        })
    }
}

pub unsafe fn get_nominals_of_continuous_states<S: Slave>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_nominals_of_continuous_states_as::<S>(
            "fmi2GetNominalsOfContinuousStates",
            c,
            x_nominal,
            nx,
        )
    }
}

/// [`get_nominals_of_continuous_states`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn get_nominals_of_continuous_states_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let (f, mask) = (func, allowed::GET_NOMINALS);
    let n = |_: &ModelExchangeFns<S>| state_count::<S>();
    // SAFETY: forwarded contract.
    unsafe {
        fill::<S>(
            c,
            f,
            mask,
            ("x_nominal", "nx"),
            x_nominal,
            nx,
            n,
            |me, s, v| {
                (me.nominals)(s, v);
                Ok(())
            },
        )
    }
}

/// Partial derivatives of the derivatives and the Real outputs with respect to the states and the
/// Real inputs (providesDirectionalDerivative="true" in ModelExchange only): the unknowns of
/// ModelStructure (derivatives, outputs), the knowns states or inputs. Allowed where the FMI 2.0.5
/// ME table allows it: initializationMode, eventMode, continuousTimeMode, terminated, error.
pub unsafe fn get_directional_derivative<S: Slave>(
    c: fmi2Component,
    v_unknown_ref: *const fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_directional_derivative_as::<S>(
            "fmi2GetDirectionalDerivative",
            c,
            v_unknown_ref,
            n_unknown,
            v_known_ref,
            n_known,
            dv_known,
            dv_unknown,
        )
    }
}

/// Where an unknown of a directional derivative is found.
enum Unknown {
    /// Element `k` of ẋ.
    Derivative(usize),
    /// The Real output with this value reference.
    Output(usize),
}

/// [`get_directional_derivative`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn get_directional_derivative_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    v_unknown_ref: *const fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    on_instance!(c, func, allowed::GET, |inst| {
        let Some(me) = S::MODEL_EXCHANGE.filter(|_| inst.model_exchange) else {
            return Err(Error(format!(
                "{func}: not supported in Co-Simulation (providesDirectionalDerivative=\"false\")"
            )));
        };
        // SAFETY: the importer passes the arrays with the lengths given.
        let (unknowns, knowns, seed, result) = unsafe {
            (
                slice(v_unknown_ref, n_unknown, func, "vUnknown_ref")?,
                slice(v_known_ref, n_known, func, "vKnown_ref")?,
                slice(dv_known, n_known, func, "dvKnown")?,
                slice_mut(dv_unknown, n_unknown, func, "dvUnknown")?,
            )
        };
        let vars = S::variables();
        let states: Vec<usize> = state_rows(vars).collect();
        let inputs: Vec<usize> = input_rows(vars).collect();
        let (mut dx, mut du) = (vec![0.0; states.len()], vec![0.0; inputs.len()]);
        for (&vr, &v) in knowns.iter().zip(seed) {
            let r = vr as usize;
            if !v.is_finite() {
                return Err(Error(format!(
                    "{func}: dvKnown for value reference {vr} is not finite"
                )));
            }
            match (
                states.iter().position(|&i| i == r),
                inputs.iter().position(|&i| i == r),
            ) {
                (Some(k), _) => dx[k] += v,
                (None, Some(k)) => du[k] += v,
                _ => {
                    return Err(Error(format!(
                    "{func}: value reference {vr} is neither a continuous state nor a Real input"
                )))
                }
            }
        }
        let derivatives: Vec<usize> = derivative_rows(vars).collect();
        let picks = unknowns
            .iter()
            .map(|&vr| {
                let r = vr as usize;
                if let Some(k) = derivatives.iter().position(|&i| i == r) {
                    return Ok(Unknown::Derivative(k));
                }
                match vars.get(r) {
                    Some(v)
                        if v.causality == Causality::Output
                            && matches!(v.access, Access::Real { .. }) =>
                    {
                        Ok(Unknown::Output(r))
                    }
                    _ => Err(Error(format!(
                        "{func}: value reference {vr} is neither a state derivative nor a Real output"
                    ))),
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        let slave = &inst.data.slave;
        let mut all = vec![0.0; derivatives.len()];
        if picks.iter().any(|p| matches!(p, Unknown::Derivative(_))) {
            (me.directional_derivative)(slave, &dx, &du, &mut all)
                .map_err(|e| format!("{func}: {e}"))?;
        }
        let outputs: Vec<usize> = picks
            .iter()
            .filter_map(|p| match p {
                Unknown::Output(r) => Some(*r),
                Unknown::Derivative(_) => None,
            })
            .collect();
        let mut changes = vec![0.0; outputs.len()];
        if !outputs.is_empty() {
            (me.output_directional)(slave, &outputs, &dx, &du, &mut changes)
                .map_err(|e| format!("{func}: {e}"))?;
        }
        let mut changes = changes.into_iter();
        let answers: Vec<f64> = picks
            .iter()
            .map(|p| match p {
                Unknown::Derivative(k) => all[*k],
                Unknown::Output(_) => changes.next().unwrap_or(f64::NAN),
            })
            .collect();
        // Nothing is written unless every answer is finite.
        if let Some(k) = answers.iter().position(|v| !v.is_finite()) {
            return Err(Error(format!(
                "{func}: dvUnknown[{k}] (value reference {}) = {} is not finite",
                unknowns[k],
                Num(answers[k])
            )));
        }
        result.copy_from_slice(&answers);
        Ok(fmi2OK)
    })
}
