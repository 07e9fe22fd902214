//! Co-Simulation (§4.2): fmi3DoStep, fmi3EnterStepMode, fmi3GetOutputDerivatives.

use fmi2::api::{step, Discarded};
use fmi2::boundary::{out, Error};
use fmi2::variables::Slave;

use super::allowed;
use super::unsupported::refuse;
use crate::types::*;

/// `noSetFMUStatePriorToCurrentPoint` is ignored. As in FMI 2.0 (`fmi2::api::do_step`), the
/// importer's time is the truth: the step ends at exactly `currentCommunicationPoint +
/// communicationStepSize`, and a communication point farther from the FMU's time than
/// `fmi2::api::time_tolerance` is refused. The model's discard (a singularity, a leg outside its
/// limits) answers fmi3OK with `terminateSimulation` = true and `lastSuccessfulTime` = the step's
/// start, where the FMU still is (§4.2.1 lets `lastSuccessfulTime` differ from the step's end
/// without `earlyReturn`); the reason is logged whatever the settings, and the instance is left
/// where only fmi3Terminate, the getters and the FMU-state functions are allowed. A standard
/// master stops there with its results so far, as an FMI 2.0 master does after fmi2Discard.
/// `eventHandlingNeeded` and `earlyReturn` are always false (no events in Co-Simulation; the
/// early return is only for importers that allow it, and the stop needs none).
pub unsafe fn do_step<S: Slave>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    on_instance!(c, F, allowed::DO_STEP, |inst| {
        // SAFETY: each is NULL or valid for a write of one value.
        let (event, stop, early, last) = unsafe {
            (
                out(event_handling_needed, F, "eventHandlingNeeded")?,
                out(terminate_simulation, F, "terminateSimulation")?,
                out(early_return, F, "earlyReturn")?,
                out(last_successful_time, F, "lastSuccessfulTime")?,
            )
        };
        let (t, h) = (current_communication_point, communication_step_size);
        (*event, *stop, *early, *last) = (fmi3False, fmi3False, fmi3False, inst.data.time);
        let status = step(
            inst,
            F,
            "fmi3EnterInitializationMode",
            t,
            h,
            Discarded::Terminate,
        )?;
        *last = inst.data.last_successful_time;
        *stop = if inst.data.terminated {
            fmi3True
        } else {
            fmi3False
        };
        Ok(status)
    })
}

/// Only after Event Mode in Co-Simulation, which an instance of this layer never enters.
pub unsafe fn enter_step_mode<S: Slave>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterStepMode";
    on_instance!(c, F, allowed::ENTER_STEP_MODE, |inst| {
        Err(Error(format!(
            "{F}: not allowed in {} (a Co-Simulation instance of this FMU never uses Event Mode)",
            if inst.model_exchange {
                "a Model Exchange instance"
            } else {
                "this state"
            }
        )))
    })
}

/// The model's output derivatives (`Slave::output_derivative`, up to
/// `Slave::MAX_OUTPUT_DERIVATIVE_ORDER`, which modelDescription.xml declares), with FMI 2.0's
/// checks; every variable is a scalar, so `nValues` = `nValueReferences`.
pub unsafe fn get_output_derivatives<S: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetOutputDerivatives";
    if n_values != nvr {
        let msg =
            format!("{F}: nValues = {n_values}, but the {nvr} value references name {nvr} scalars");
        // SAFETY: forwarded contract.
        return unsafe { refuse::<S>(c, F, allowed::GET_OUTPUT_DERIVATIVES, msg) };
    }
    fmi2_call!(fmi2::api::get_real_output_derivatives_as::<S>(
        F, c, vr, nvr, orders, values
    ))
}
