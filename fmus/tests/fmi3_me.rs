//! FMI 3.0 Model Exchange of StewartPlatform through the C API: what FMI 3.0 allows in
//! Initialization Mode (§2.3.3: the state derivatives and the directional derivatives, of the
//! values set there), and messages that name FMI 3.0's states.
// The unsafe blocks are calls of the FMI functions with the arguments the test means to pass.
#![allow(clippy::undocumented_unsafe_blocks)]

use fmi2::Slave;
use fmi3::api;
use fmi3::types::*;
use srspm_fmus::StewartPlatform as S;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

type Journal = Mutex<Vec<String>>;

unsafe extern "C" fn record(env: *mut c_void, _: c_int, _: *const c_char, msg: *const c_char) {
    let journal = unsafe { &*(env as *const Journal) };
    let text = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    journal.lock().unwrap().push(text);
}

fn vr(name: &str) -> u32 {
    let i = S::variables().iter().position(|v| v.name == name).unwrap();
    u32::try_from(i).unwrap()
}

fn instance(journal: &Journal, model_exchange: bool) -> fmi3Instance {
    let (name, token) = (
        CString::new("me3").unwrap(),
        CString::new(fmi3::token::<S>()).unwrap(),
    );
    let env = journal as *const Journal as *mut c_void;
    let c = unsafe {
        if model_exchange {
            api::instantiate_model_exchange::<S>(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                0,
                0,
                env,
                Some(record),
            )
        } else {
            api::instantiate_co_simulation::<S>(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                0,
                0,
                0,
                0,
                std::ptr::null(),
                0,
                env,
                Some(record),
                std::ptr::null(),
            )
        }
    };
    assert!(!c.is_null(), "{:?}", journal.lock().unwrap());
    c
}

fn state_derivatives(c: fmi3Instance) -> (fmi3Status, Vec<f64>) {
    let mut dx = vec![f64::NAN; 12];
    let st = unsafe { api::get_continuous_state_derivatives::<S>(c, dx.as_mut_ptr(), 12) };
    (st, dx)
}

#[test]
fn initialization_mode_serves_the_derivatives_of_the_values_set() {
    let journal = Journal::new(Vec::new());
    let c = instance(&journal, true);
    let (unknown, known) = (vr("leg[1].length"), vr("pose.z"));
    let mut dl = f64::NAN;
    unsafe {
        assert_eq!(
            api::enter_initialization_mode::<S>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
    }
    let (st, in_init) = state_derivatives(c);
    assert_eq!(st, fmi3OK, "{:?}", journal.lock().unwrap());
    let st = unsafe {
        api::get_directional_derivative::<S>(c, &unknown, 1, &known, 1, &1.0, 1, &mut dl, 1)
    };
    assert_eq!(st, fmi3OK, "{:?}", journal.lock().unwrap());
    assert!(dl > 0.0 && dl <= 1.0, "{dl}");
    // The same model after initialization: the same derivatives, bit for bit.
    unsafe { assert_eq!(api::exit_initialization_mode::<S>(c), fmi3OK) };
    let (st, after) = state_derivatives(c);
    assert_eq!(st, fmi3OK);
    assert_eq!(
        in_init.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert!(after.iter().all(|v| v.is_finite()));
    unsafe { api::free_instance::<S>(c) };
}

/// No message of an FMI 3.0 instance names an FMI 2.0 state (initializationMode, eventMode, ...).
#[test]
fn messages_name_fmi3_states() {
    let journal = Journal::new(Vec::new());
    let c = instance(&journal, true);
    let (unknown, known) = (vr("pose_acc.z"), vr("pose.z"));
    let mut v = 0.0;
    let (mut a, mut b, mut d, mut e, mut f) = (0u8, 0u8, 0u8, 0u8, 0u8);
    let mut next = 0.0;
    unsafe {
        // Instantiated: the directional derivative is not allowed yet.
        let st =
            api::get_directional_derivative::<S>(c, &unknown, 1, &known, 1, &1.0, 1, &mut v, 1);
        assert_eq!(st, fmi3Error);
        assert_eq!(
            api::enter_initialization_mode::<S>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        let st =
            api::update_discrete_states::<S>(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut next);
        assert_eq!(st, fmi3Error);
        assert_eq!(api::exit_initialization_mode::<S>(c), fmi3OK);
    }
    // An Event Mode state handed to a Co-Simulation instance.
    let mut st: fmi3FMUState = std::ptr::null_mut();
    let mut size = 0;
    let cs = instance(&journal, false);
    unsafe {
        assert_eq!(api::get_fmu_state::<S>(c, &mut st), fmi3OK);
        assert_eq!(
            api::serialized_fmu_state_size::<S>(c, st, &mut size),
            fmi3OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            api::serialize_fmu_state::<S>(c, st, bytes.as_mut_ptr(), size),
            fmi3OK
        );
        let mut back: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            api::deserialize_fmu_state::<S>(cs, bytes.as_ptr(), size, &mut back),
            fmi3Error
        );
        api::free_instance::<S>(cs);
        api::free_instance::<S>(c);
    }
    let log = journal.lock().unwrap().join("\n");
    for want in [
        "not allowed in state Instantiated",
        "not allowed in state Initialization Mode",
        "in state Event Mode, which a Co-Simulation instance never reaches",
    ] {
        assert!(log.contains(want), "{want}: {log}");
    }
    for fmi2_name in [
        "instantiated",
        "initializationMode",
        "eventMode",
        "continuousTimeMode",
    ] {
        assert!(!log.contains(fmi2_name), "{fmi2_name}: {log}");
    }
}
