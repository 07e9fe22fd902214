//! FMU states: fmi2's registry and byte format (`fmi2::state::encode`: magic, version, GUID,
//! machine state, times, the model's payload, FNV-1a checksum), under FMI 3.0's names.

use fmi2::variables::Slave;

use crate::types::*;

pub unsafe fn get_fmu_state<S: Slave>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    fmi2_call!(fmi2::api::get_fmu_state_as::<S>("fmi3GetFMUState", c, s))
}

pub unsafe fn set_fmu_state<S: Slave>(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
    fmi2_call!(fmi2::api::set_fmu_state_as::<S>("fmi3SetFMUState", c, s))
}

pub unsafe fn free_fmu_state<S: Slave>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    fmi2_call!(fmi2::api::free_fmu_state_as::<S>("fmi3FreeFMUState", c, s))
}

pub unsafe fn serialized_fmu_state_size<S: Slave>(
    c: fmi3Instance,
    s: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let f = "fmi3SerializedFMUStateSize";
    fmi2_call!(fmi2::api::serialized_fmu_state_size_as::<S>(f, c, s, size))
}

pub unsafe fn serialize_fmu_state<S: Slave>(
    c: fmi3Instance,
    s: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let f = "fmi3SerializeFMUState";
    fmi2_call!(fmi2::api::serialize_fmu_state_as::<S>(
        f,
        c,
        s,
        bytes.cast(),
        size
    ))
}

pub unsafe fn deserialize_fmu_state<S: Slave>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    s: *mut fmi3FMUState,
) -> fmi3Status {
    let f = "fmi3DeserializeFMUState";
    fmi2_call!(fmi2::api::deserialize_fmu_state_as::<S>(
        f,
        c,
        bytes.cast(),
        size,
        s
    ))
}
