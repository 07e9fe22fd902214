//! Every function in every reachable state, against the FMI 2.0.5 §4.2.4 table (written
//! out here independently of the layer's masks).
// The unsafe blocks here are calls of the FMI functions with the arguments the test means to
// pass (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use std::ffi::CString;
use std::ptr;

use common::*;
use fmi2::api;
use fmi2::types::*;

type Call = Box<dyn Fn(&Fmu) -> fmi2Status>;

const NOT_FATAL: &[&str] = &[
    "instantiated",
    "initializationMode",
    "stepComplete",
    "stepFailed",
    "terminated",
    "error",
];
const GETTERS: &[&str] = &[
    "initializationMode",
    "stepComplete",
    "stepFailed",
    "terminated",
    "error",
];
const SETTERS: &[&str] = &["instantiated", "initializationMode", "stepComplete"];
const STATUS: &[&str] = &["stepComplete", "stepFailed", "terminated"];

/// A serialized state of another instance, for fmi2DeSerializeFMUstate.
fn donor() -> Vec<u8> {
    let d = Fmu::in_state("stepComplete");
    let mut s = ptr::null_mut();
    assert_eq!(d.get_state(&mut s), fmi2OK);
    let bytes = d.serialize(s);
    assert_eq!(d.free_state(&mut s), fmi2OK);
    bytes
}

/// A live state of `f` itself (states are per instance), taken before the call under test; in
/// a state where fmi2GetFMUstate is refused, NULL, and the call under test is refused for its
/// state before it looks at the pointer. The journal is cleared after.
fn own_state(f: &Fmu) -> fmi2FMUstate {
    let mut s = ptr::null_mut();
    f.get_state(&mut s);
    f.clear();
    s
}

/// Frees what `own_state` gave, in any state (fatal included: then there is nothing).
fn drop_state(f: &Fmu, mut s: fmi2FMUstate) {
    if !s.is_null() {
        assert_eq!(f.free_state(&mut s), fmi2OK);
    }
}

fn rows() -> Vec<(&'static str, &'static [&'static str], Call)> {
    let vr = [U];
    let mut rows: Vec<(&'static str, &'static [&'static str], Call)> = Vec::new();
    rows.push((
        "fmi2SetDebugLogging",
        NOT_FATAL,
        Box::new(|f| unsafe { api::set_debug_logging::<Probe>(f.c, fmi2True, 0, ptr::null()) }),
    ));
    rows.push((
        "fmi2SetupExperiment",
        &["instantiated"],
        Box::new(|f| f.setup(0.0)),
    ));
    rows.push((
        "fmi2EnterInitializationMode",
        &["instantiated"],
        Box::new(common::Fmu::enter),
    ));
    rows.push((
        "fmi2ExitInitializationMode",
        &["initializationMode"],
        Box::new(common::Fmu::exit),
    ));
    rows.push((
        "fmi2Terminate",
        &["stepComplete", "stepFailed"],
        Box::new(|f| unsafe { api::terminate::<Probe>(f.c) }),
    ));
    rows.push((
        "fmi2Reset",
        NOT_FATAL,
        Box::new(|f| unsafe { api::reset::<Probe>(f.c) }),
    ));
    rows.push(("fmi2GetReal", GETTERS, Box::new(move |f| f.get_real(&vr).0)));
    rows.push((
        "fmi2GetInteger",
        GETTERS,
        Box::new(|f| f.get_integer(&[MODE]).0),
    ));
    rows.push((
        "fmi2GetBoolean",
        GETTERS,
        Box::new(|f| f.get_boolean(&[FLAG]).0),
    ));
    rows.push((
        "fmi2GetString",
        GETTERS,
        Box::new(|f| unsafe { api::get_string::<Probe>(f.c, ptr::null(), 0, ptr::null_mut()) }),
    ));
    rows.push((
        "fmi2SetReal",
        SETTERS,
        Box::new(move |f| f.set_real(&vr, &[0.5])),
    ));
    rows.push((
        "fmi2SetInteger",
        SETTERS,
        Box::new(|f| f.set_integer(&[MODE], &[0])),
    ));
    rows.push((
        "fmi2SetBoolean",
        SETTERS,
        Box::new(|f| f.set_boolean(&[FLAG], &[0])),
    ));
    rows.push((
        "fmi2SetString",
        SETTERS,
        Box::new(|f| unsafe { api::set_string::<Probe>(f.c, ptr::null(), 0, ptr::null()) }),
    ));
    rows.push((
        "fmi2GetFMUstate",
        NOT_FATAL,
        Box::new(|f| {
            let mut s = ptr::null_mut();
            let r = f.get_state(&mut s);
            if !s.is_null() {
                let mut s2 = s;
                unsafe { api::free_fmu_state::<Probe>(f.c, &mut s2) };
                if !s2.is_null() {
                    // Freeing was refused (not expected): leak rather than crash.
                }
            }
            r
        }),
    ));
    rows.push((
        "fmi2SetFMUstate",
        NOT_FATAL,
        Box::new(|f| {
            let s = own_state(f);
            let r = f.set_state(s);
            drop_state(f, s);
            r
        }),
    ));
    rows.push((
        "fmi2FreeFMUstate",
        NOT_FATAL,
        Box::new(|f| {
            let s = own_state(f);
            let mut s2 = s;
            let r = f.free_state(&mut s2);
            drop_state(f, s2);
            r
        }),
    ));
    rows.push((
        "fmi2SerializedFMUstateSize",
        NOT_FATAL,
        Box::new(|f| {
            let s = own_state(f);
            let mut n = 0;
            let r = unsafe { api::serialized_fmu_state_size::<Probe>(f.c, s, &mut n) };
            drop_state(f, s);
            r
        }),
    ));
    rows.push((
        "fmi2SerializeFMUstate",
        NOT_FATAL,
        Box::new(|f| {
            let s = own_state(f);
            let mut buf = vec![0u8; donor().len()];
            let r = unsafe {
                api::serialize_fmu_state::<Probe>(f.c, s, buf.as_mut_ptr() as *mut i8, buf.len())
            };
            drop_state(f, s);
            r
        }),
    ));
    rows.push((
        "fmi2DeSerializeFMUstate",
        NOT_FATAL,
        Box::new(|f| {
            let bytes = donor();
            let mut t = ptr::null_mut();
            let r = f.deserialize(&bytes, &mut t);
            drop_state(f, t);
            r
        }),
    ));
    rows.push((
        "fmi2GetDirectionalDerivative",
        GETTERS,
        Box::new(|f| unsafe {
            let (u, k, dk, mut du) = ([Y], [U], [1.0], [0.0]);
            api::get_directional_derivative::<Probe>(
                f.c,
                u.as_ptr(),
                1,
                k.as_ptr(),
                1,
                dk.as_ptr(),
                du.as_mut_ptr(),
            )
        }),
    ));
    rows.push((
        "fmi2SetRealInputDerivatives",
        SETTERS,
        Box::new(|f| unsafe {
            api::set_real_input_derivatives::<Probe>(
                f.c,
                [U].as_ptr(),
                1,
                [1].as_ptr(),
                [0.0].as_ptr(),
            )
        }),
    ));
    rows.push((
        "fmi2GetRealOutputDerivatives",
        &["stepComplete", "stepFailed", "terminated", "error"],
        Box::new(|f| unsafe {
            let mut v = [0.0];
            api::get_real_output_derivatives::<Probe>(
                f.c,
                [Y].as_ptr(),
                1,
                [1].as_ptr(),
                v.as_mut_ptr(),
            )
        }),
    ));
    rows.push((
        "fmi2DoStep",
        &["stepComplete"],
        Box::new(|f| f.step(0.0, 0.1)),
    ));
    rows.push((
        "fmi2CancelStep",
        &[],
        Box::new(|f| unsafe { api::cancel_step::<Probe>(f.c) }),
    ));
    rows.push((
        "fmi2GetStatus",
        STATUS,
        Box::new(|f| unsafe {
            let mut v = fmi2OK;
            api::get_status::<Probe>(f.c, fmi2DoStepStatus, &mut v)
        }),
    ));
    rows.push((
        "fmi2GetRealStatus",
        STATUS,
        Box::new(|f| f.last_successful_time().0),
    ));
    rows.push((
        "fmi2GetIntegerStatus",
        STATUS,
        Box::new(|f| unsafe {
            let mut v = 0;
            api::get_integer_status::<Probe>(f.c, fmi2LastSuccessfulTime, &mut v)
        }),
    ));
    rows.push((
        "fmi2GetBooleanStatus",
        STATUS,
        Box::new(|f| f.terminated().0),
    ));
    rows.push((
        "fmi2GetStringStatus",
        STATUS,
        Box::new(|f| unsafe {
            let mut v = ptr::null();
            api::get_string_status::<Probe>(f.c, fmi2PendingStatus, &mut v)
        }),
    ));
    rows
}

#[test]
fn every_function_in_every_state() {
    let mut checked = 0;
    for (func, allowed, call) in rows() {
        for state in STATES {
            let f = Fmu::in_state(state);
            let status = call(&f);
            let texts = f.texts();
            let refused = texts.iter().any(|t| t.contains("not allowed in state"));
            if allowed.contains(&state) {
                assert!(!refused, "{func} refused in {state}: {texts:?}");
                assert_ne!(status, fmi2Fatal, "{func} in {state}");
            } else {
                assert_eq!(status, fmi2Error, "{func} in {state} must be refused");
                let want = format!("{func}: not allowed in state {state}");
                assert!(
                    texts.iter().any(|t| t == &want),
                    "{func} in {state}: {texts:?}"
                );
            }
            checked += 1;
        }
    }
    // 31 functions take an instance; fmi2FreeInstance is checked below.
    assert_eq!(checked, 30 * STATES.len());
}

#[test]
fn free_instance_in_every_state() {
    for state in STATES {
        let mut f = Fmu::in_state(state);
        unsafe { api::free_instance::<Probe>(f.c) };
        assert!(f.texts().is_empty(), "{state}: {:?}", f.texts());
        f.c = ptr::null_mut(); // Drop frees NULL: a silent no-op.
    }
}

#[test]
fn platform_and_version() {
    let p = unsafe { std::ffi::CStr::from_ptr(api::get_types_platform()) };
    let v = unsafe { std::ffi::CStr::from_ptr(api::get_version()) };
    assert_eq!(p.to_str().unwrap(), "default");
    assert_eq!(v.to_str().unwrap(), "2.0");
}

#[test]
fn null_component_answers_error_silently() {
    let c = ptr::null_mut();
    let vr = [U];
    let mut x = [0.0];
    unsafe {
        assert_eq!(
            api::set_debug_logging::<Probe>(c, 1, 0, ptr::null()),
            fmi2Error
        );
        assert_eq!(
            api::setup_experiment::<Probe>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Error
        );
        assert_eq!(api::enter_initialization_mode::<Probe>(c), fmi2Error);
        assert_eq!(api::exit_initialization_mode::<Probe>(c), fmi2Error);
        assert_eq!(api::terminate::<Probe>(c), fmi2Error);
        assert_eq!(api::reset::<Probe>(c), fmi2Error);
        assert_eq!(
            api::get_real::<Probe>(c, vr.as_ptr(), 1, x.as_mut_ptr()),
            fmi2Error
        );
        assert_eq!(
            api::set_real::<Probe>(c, vr.as_ptr(), 1, x.as_ptr()),
            fmi2Error
        );
        assert_eq!(api::do_step::<Probe>(c, 0.0, 0.1, 1), fmi2Error);
        assert_eq!(api::cancel_step::<Probe>(c), fmi2Error);
        let mut s = ptr::null_mut();
        assert_eq!(api::get_fmu_state::<Probe>(c, &mut s), fmi2Error);
        assert!(s.is_null());
        let mut b = 0;
        assert_eq!(
            api::get_boolean_status::<Probe>(c, fmi2Terminated, &mut b),
            fmi2Error
        );
        api::free_instance::<Probe>(c);
    }
    // And a pointer that is not an instance (wrong magic) is refused the same way.
    let mut junk = [0u64; 64];
    let c = junk.as_mut_ptr() as fmi2Component;
    assert_eq!(unsafe { api::do_step::<Probe>(c, 0.0, 0.1, 1) }, fmi2Error);
    unsafe { api::free_instance::<Probe>(c) };
    let _ = CString::new("keep imports used").unwrap();
}
