//! FMU states: get, set, free, and their serialized form.
//!
//! Every state pointer is checked against the instance's registry of the states it made
//! and has not freed ([`crate::state::Body::states`]); a pointer not in it is never
//! dereferenced.

use std::ptr;

use crate::boundary::{out, slice, slice_mut, Ctx, Error};
use crate::state::{self, allowed, Data, Snapshot};
use crate::types::*;
use crate::variables::Slave;

/// `p` as a live snapshot of this instance, or a message.
fn snapshot<'a, S: Slave>(
    inst: &'a mut Ctx<'_, S>,
    p: fmi2FMUstate,
    func: &str,
) -> Result<&'a mut Snapshot<S>, Error> {
    let s = p.cast::<Snapshot<S>>();
    if s.is_null() {
        return Err(crate::boundary::null_arg(func, "FMUstate").into());
    }
    if !inst.owns(s) {
        return Err(Error(format!(
            "{func}: FMUstate {p:p} was not made by this instance, or was freed"
        )));
    }
    // SAFETY: a registered pointer is a live `Box<Snapshot<S>>` owned by this instance,
    // and the instance is borrowed mutably for `'a`.
    Ok(unsafe { &mut *s })
}

/// Stores `data` in `*slot`: in place if it holds a state of this instance, else in a new one.
fn store<S: Slave>(
    inst: &mut Ctx<'_, S>,
    slot: &mut fmi2FMUstate,
    data: Data<S>,
    func: &str,
) -> Result<(), Error> {
    if slot.is_null() {
        let p = Box::into_raw(Box::new(Snapshot { data }));
        inst.states.push(p);
        *slot = p.cast();
    } else {
        snapshot(inst, *slot, func)?.data = data;
    }
    Ok(())
}

pub unsafe fn get_fmu_state<S: Slave>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_fmu_state_as::<S>("fmi2GetFMUstate", c, fmu_state) }
}

/// [`get_fmu_state`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn get_fmu_state_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    on_instance!(c, func, allowed::FMU_STATE, |inst| {
        // SAFETY: `fmu_state` is NULL or valid for reads and writes of one pointer.
        let slot = unsafe { out(fmu_state, func, "FMUstate") }?;
        let data = inst.data.clone();
        store(inst, slot, data, func)?;
        Ok(fmi2OK)
    })
}

pub unsafe fn set_fmu_state<S: Slave>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_fmu_state_as::<S>("fmi2SetFMUstate", c, fmu_state) }
}

/// [`set_fmu_state`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn set_fmu_state_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
) -> fmi2Status {
    on_instance!(c, func, allowed::FMU_STATE, |inst| {
        let data = snapshot(inst, fmu_state, func)?.data.clone();
        inst.data = data;
        Ok(fmi2OK)
    })
}

/// A NULL `*FMUstate` is a no-op; a pointer this instance did not make (or already freed) is
/// fmi2Error, and nothing is freed.
pub unsafe fn free_fmu_state<S: Slave>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { free_fmu_state_as::<S>("fmi2FreeFMUstate", c, fmu_state) }
}

/// [`free_fmu_state`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn free_fmu_state_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    on_instance!(c, func, allowed::FMU_STATE, |inst| {
        // SAFETY: `fmu_state` is NULL or valid for reads and writes of one pointer.
        let slot = unsafe { out(fmu_state, func, "FMUstate") }?;
        if slot.is_null() {
            return Ok(fmi2OK);
        }
        let p = slot.cast::<Snapshot<S>>();
        let k = inst.states.iter().position(|&q| q == p).ok_or_else(|| {
            Error(format!(
                "{func}: FMUstate {p:p} was not made by this instance, or was already freed; nothing freed"
            ))
        })?;
        inst.states.swap_remove(k);
        // SAFETY: registered, so a live box of this instance; now out of the registry, so
        // freed exactly once.
        drop(unsafe { Box::from_raw(p) });
        *slot = ptr::null_mut();
        Ok(fmi2OK)
    })
}

pub unsafe fn serialized_fmu_state_size<S: Slave>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { serialized_fmu_state_size_as::<S>("fmi2SerializedFMUstateSize", c, fmu_state, size) }
}

/// [`serialized_fmu_state_size`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn serialized_fmu_state_size_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    on_instance!(c, func, allowed::FMU_STATE, |inst| {
        let n = state::encode(&snapshot(inst, fmu_state, func)?.data).len();
        // SAFETY: `size` is NULL or valid for a write of one `size_t`.
        *unsafe { out(size, func, "size") }? = n;
        Ok(fmi2OK)
    })
}

/// `size` must be at least what fmi2SerializedFMUstateSize answered; exactly that many
/// bytes are written.
pub unsafe fn serialize_fmu_state<S: Slave>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        serialize_fmu_state_as::<S>(
            "fmi2SerializeFMUstate",
            c,
            fmu_state,
            serialized_state,
            size,
        )
    }
}

/// [`serialize_fmu_state`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn serialize_fmu_state_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    on_instance!(c, func, allowed::FMU_STATE, |inst| {
        let bytes = state::encode(&snapshot(inst, fmu_state, func)?.data);
        if size < bytes.len() {
            return Err(Error(format!(
                "{func}: size = {size} is less than the {} bytes needed",
                bytes.len()
            )));
        }
        // SAFETY: the master passes room for `size` ≥ `bytes.len()` bytes.
        let dst = unsafe {
            slice_mut(
                serialized_state.cast::<u8>(),
                bytes.len(),
                func,
                "serializedState",
            )
        }?;
        dst.copy_from_slice(&bytes);
        Ok(fmi2OK)
    })
}

/// `size` must be exactly the serialized length. Every restored parameter and input passes
/// the checks of fmi2SetReal, then `Slave::restored`. On any error nothing is allocated and
/// `*FMUstate` is unchanged.
pub unsafe fn deserialize_fmu_state<S: Slave>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        deserialize_fmu_state_as::<S>(
            "fmi2DeSerializeFMUstate",
            c,
            serialized_state,
            size,
            fmu_state,
        )
    }
}

/// [`deserialize_fmu_state`] with the function name `func` in its messages (the FMI 3.0 layer's).
pub unsafe fn deserialize_fmu_state_as<S: Slave>(
    func: &'static str,
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    on_instance!(c, func, allowed::FMU_STATE, |inst| {
        // SAFETY: the master passes `size` bytes at `serialized_state`, and `fmu_state` is
        // NULL or valid for reads and writes of one pointer.
        let (bytes, slot) = unsafe {
            (
                slice(serialized_state.cast::<u8>(), size, func, "serializedState")?,
                out(fmu_state, func, "FMUstate")?,
            )
        };
        if !slot.is_null() {
            snapshot(inst, *slot, func)?;
        }
        let data = state::decode::<S>(bytes).map_err(|e| format!("{func}: {e}"))?;
        let (me, s, fmi3) = (inst.model_exchange, data.state, inst.fmi3);
        if (me && s.is_co_simulation()) || (!me && s.is_model_exchange()) {
            return Err(Error(format!(
                "{func}: the serialized state is in state {}, which a {} instance never reaches",
                s.name_in(fmi3),
                if me {
                    "Model Exchange"
                } else {
                    "Co-Simulation"
                }
            )));
        }
        store(inst, slot, data, func)?;
        Ok(fmi2OK)
    })
}
