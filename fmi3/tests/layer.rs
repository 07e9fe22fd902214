//! The FMI 3.0 layer over fmi2's test slave (`Probe`, which can be told to discard, fail or
//! panic): modelDescription.xml, instantiation checks, the machine, values, steps, FMU states,
//! and a panic answered by fmi3Fatal. Everything through the generic `fmi3::api` functions, as
//! the exported symbols call them.
// The unsafe blocks are calls of the FMI functions with the arguments the test means to pass
// (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]

#[path = "../../fmi/tests/common/mod.rs"]
mod common;

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

use common::{Probe, ACC, BPAR, IPAR, MODE, P_FIXED, U, Y};
use fmi3::api;
use fmi3::types::*;

/// The messages an instance logged, as (status, text).
type Journal = Mutex<Vec<(c_int, String)>>;

unsafe extern "C" fn record(
    env: *mut c_void,
    status: c_int,
    _category: *const c_char,
    msg: *const c_char,
) {
    let journal = unsafe { &*(env as *const Journal) };
    let text = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    journal.lock().unwrap().push((status, text));
}

struct Fmu {
    c: fmi3Instance,
    journal: Box<Journal>,
}

impl Fmu {
    fn co_simulation() -> Self {
        Self::with(common::GUID.trim_matches(|c| c == '{' || c == '}'), false)
    }

    fn with(token: &str, event_mode_used: bool) -> Self {
        let journal = Box::new(Mutex::new(Vec::new()));
        let (name, token) = (
            CString::new("probe3").unwrap(),
            CString::new(token).unwrap(),
        );
        let env = &*journal as *const Journal as *mut c_void;
        let c = unsafe {
            api::instantiate_co_simulation::<Probe>(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                0,
                0,
                u8::from(event_mode_used),
                0,
                ptr::null(),
                0,
                env,
                Some(record),
                ptr::null(),
            )
        };
        Fmu { c, journal }
    }

    fn last(&self) -> String {
        self.journal
            .lock()
            .unwrap()
            .last()
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }

    fn init(&self) {
        assert_eq!(
            unsafe { api::enter_initialization_mode::<Probe>(self.c, 0, 0.0, 0.0, 1, 1.0) },
            fmi3OK
        );
        assert_eq!(
            unsafe { api::exit_initialization_mode::<Probe>(self.c) },
            fmi3OK
        );
    }

    /// fmi3DoStep and its four outputs.
    fn step(&self, t: f64, h: f64) -> (fmi3Status, [bool; 3], f64) {
        let (mut event, mut stop, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        let s = unsafe {
            api::do_step::<Probe>(
                self.c, t, h, 1, &mut event, &mut stop, &mut early, &mut last,
            )
        };
        (s, [event == 1, stop == 1, early == 1], last)
    }

    fn get(&self, vr: u32) -> (fmi3Status, f64) {
        let mut x = f64::NAN;
        (
            unsafe { api::get_float64::<Probe>(self.c, &vr, 1, &mut x, 1) },
            x,
        )
    }

    fn set(&self, vr: u32, x: f64) -> fmi3Status {
        unsafe { api::set_float64::<Probe>(self.c, &vr, 1, &x, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { api::free_instance::<Probe>(self.c) };
    }
}

fn time_vr() -> u32 {
    api::time_vr::<Probe>()
}

#[test]
fn the_model_description_keeps_the_table_and_adds_time() {
    let xml = fmi3::model_description::<Probe>();
    assert!(xml.contains("fmiVersion=\"3.0\""));
    assert!(xml.contains("instantiationToken=\"00000000-1111-2222-3333-444444444444\""));
    // row k keeps value reference k; time comes after the last row
    assert!(xml.contains("<Float64\n      name=\"p_fixed\"\n      valueReference=\"0\""));
    assert!(xml.contains(&format!(
        "name=\"time\"\n      valueReference=\"{}\"",
        time_vr()
    )));
    assert!(xml.contains("causality=\"independent\""));
    assert!(xml.contains(&format!("<Output valueReference=\"{Y}\"")));
    assert!(xml.contains("<Int32\n      name=\"ipar\""));
    assert!(xml.contains("<Boolean\n      name=\"bpar\""));
    assert!(
        !xml.contains("<ModelExchange"),
        "Probe has no Model Exchange"
    );
    assert!(
        !xml.contains("canNotUseMemoryManagementFunctions"),
        "an FMI 2.0 attribute"
    );
}

#[test]
fn instantiation_checks_the_token_and_the_options() {
    let bad = Fmu::with("{00000000-1111-2222-3333-444444444444}", false);
    assert!(bad.c.is_null());
    assert!(bad.last().contains("instantiationToken"), "{}", bad.last());
    let event_mode = Fmu::with("00000000-1111-2222-3333-444444444444", true);
    assert!(event_mode.c.is_null() && event_mode.last().contains("eventModeUsed"));
    let name = CString::new("me").unwrap();
    let token = CString::new("00000000-1111-2222-3333-444444444444").unwrap();
    let me = unsafe {
        api::instantiate_model_exchange::<Probe>(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            ptr::null_mut(),
            None,
        )
    };
    assert!(me.is_null(), "Probe offers Co-Simulation only");
    assert_eq!(
        unsafe { CStr::from_ptr(api::get_version()) }.to_str(),
        Ok("3.0")
    );
}

#[test]
fn a_run_gets_time_and_outputs_and_refuses_what_the_state_forbids() {
    let f = Fmu::co_simulation();
    assert!(!f.c.is_null());
    assert_eq!(f.get(time_vr()).0, fmi3Error, "no getter in Instantiated");
    assert!(
        f.last().contains("not allowed in state Instantiated"),
        "{}",
        f.last()
    );
    assert_eq!(f.set(U, 0.5), fmi3OK);
    f.init();
    let (s, flags, last) = f.step(0.0, 0.1);
    assert_eq!((s, flags, last), (fmi3OK, [false; 3], 0.1));
    assert_eq!(f.get(time_vr()), (fmi3OK, 0.1));
    assert_eq!(f.get(ACC).0, fmi3OK);
    assert_eq!(f.set(time_vr(), 1.0), fmi3Error);
    assert!(f.last().contains("independent variable"));
    assert_eq!(f.set(P_FIXED, 2.0), fmi3Error);
    assert!(f.last().contains("fixed parameter"));
    let mut i = 0;
    assert_eq!(
        unsafe { api::get_int32::<Probe>(f.c, &IPAR, 1, &mut i, 1) },
        fmi3OK
    );
    assert_eq!(i, 5);
    let mut b = 9u8;
    assert_eq!(
        unsafe { api::get_boolean::<Probe>(f.c, &BPAR, 1, &mut b, 1) },
        fmi3OK
    );
    assert_eq!(b, 1);
    // beyond the stop time of fmi3EnterInitializationMode
    assert_eq!(f.step(0.1, 5.0).0, fmi3Error);
    assert!(f.last().contains("stopTime"), "{}", f.last());
    assert_eq!(
        unsafe { api::enter_initialization_mode::<Probe>(f.c, 0, 0.0, 0.0, 0, 0.0) },
        fmi3Error
    );
    assert!(
        f.last().contains("not allowed in state Step Mode"),
        "{}",
        f.last()
    );
    assert_eq!(unsafe { api::terminate::<Probe>(f.c) }, fmi3OK);
    assert_eq!(f.step(0.1, 0.1).0, fmi3Error);
}

/// The model's discard answers fmi3OK with terminateSimulation and lastSuccessfulTime = the step's
/// start (FMI 3.0 §4.2.1), where fmpy and fmusim stop cleanly; the reason reaches the logger with
/// logging off, and only fmi3Terminate, the getters and the FMU states are allowed after it.
#[test]
fn a_discarded_step_requests_termination_at_its_start() {
    let g = Fmu::co_simulation();
    g.init();
    assert_eq!(g.step(0.0, 0.1).0, fmi3OK);
    let mut mode = 1;
    assert_eq!(
        unsafe { api::set_int32::<Probe>(g.c, &MODE, 1, &mode, 1) },
        fmi3OK
    );
    g.journal.lock().unwrap().clear();
    let (s, [event, stop, early], last) = g.step(0.1, 0.1);
    assert_eq!(
        (s, event, stop, early, last),
        (fmi3OK, false, true, false, 0.1)
    );
    let logged = g.journal.lock().unwrap().clone();
    assert_eq!(logged.len(), 1, "{logged:?}");
    assert_eq!(logged[0].0, fmi3Warning.0);
    assert!(
        logged[0]
            .1
            .contains("the run ends at t = 0.1 (terminateSimulation = true")
            && logged[0].1.contains("cannot go on"),
        "{logged:?}"
    );
    assert_eq!(g.get(ACC).0, fmi3OK, "the outputs at the step's start");
    assert_eq!(g.step(0.1, 0.1).0, fmi3Error, "no step after it");
    assert!(
        g.last()
            .contains("not allowed in state Step Mode (after terminateSimulation)"),
        "{}",
        g.last()
    );
    assert_eq!(unsafe { api::terminate::<Probe>(g.c) }, fmi3OK);
    mode = 3;
    let p = Fmu::co_simulation();
    assert_eq!(
        unsafe { api::set_int32::<Probe>(p.c, &MODE, 1, &mode, 1) },
        fmi3OK
    );
    p.init();
    assert_eq!(p.step(0.0, 0.1).0, fmi3Fatal, "a panic is fmi3Fatal");
    assert_eq!(
        p.get(time_vr()).0,
        fmi3Error,
        "nothing but fmi3FreeInstance after fatal"
    );
}

#[test]
fn a_serialized_state_continues_bit_identically() {
    let f = Fmu::co_simulation();
    assert_eq!(f.set(U, 0.7), fmi3OK);
    f.init();
    for k in 0..3 {
        assert_eq!(f.step(0.1 * f64::from(k), 0.1).0, fmi3OK);
    }
    let mut s: fmi3FMUState = ptr::null_mut();
    assert_eq!(unsafe { api::get_fmu_state::<Probe>(f.c, &mut s) }, fmi3OK);
    let mut size = 0;
    assert_eq!(
        unsafe { api::serialized_fmu_state_size::<Probe>(f.c, s, &mut size) },
        fmi3OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { api::serialize_fmu_state::<Probe>(f.c, s, bytes.as_mut_ptr(), size) },
        fmi3OK
    );
    let t = f.get(time_vr()).1;
    assert_eq!(f.step(t, 0.1).0, fmi3OK);
    let expected = f.get(ACC).1;
    let mut restored: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        unsafe { api::deserialize_fmu_state::<Probe>(f.c, bytes.as_ptr(), size, &mut restored) },
        fmi3OK
    );
    assert_eq!(
        unsafe { api::set_fmu_state::<Probe>(f.c, restored) },
        fmi3OK
    );
    assert_eq!(f.get(time_vr()).1, t);
    assert_eq!(f.step(t, 0.1).0, fmi3OK);
    assert_eq!(f.get(ACC).1.to_bits(), expected.to_bits());
    bytes[size / 2] ^= 1;
    let mut broken: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        unsafe { api::deserialize_fmu_state::<Probe>(f.c, bytes.as_ptr(), size, &mut broken) },
        fmi3Error
    );
    assert!(broken.is_null());
    for mut p in [s, restored] {
        assert_eq!(unsafe { api::free_fmu_state::<Probe>(f.c, &mut p) }, fmi3OK);
    }
}

#[test]
fn the_functions_of_unclaimed_capabilities_refuse_with_the_reason() {
    let f = Fmu::co_simulation();
    f.init();
    assert_eq!(
        unsafe { api::enter_configuration_mode::<Probe>(f.c) },
        fmi3Error
    );
    assert!(f.last().contains("structural parameters"));
    assert_eq!(unsafe { api::set_time::<Probe>(f.c, 0.5) }, fmi3Error);
    assert!(f.last().contains("fmi3SetTime"), "{}", f.last());
    let mut n = 0usize;
    assert_eq!(
        unsafe { api::get_number_of_continuous_states::<Probe>(f.c, &mut n) },
        fmi3Error
    );
    assert!(
        f.last().contains("only supports Co-Simulation"),
        "{}",
        f.last()
    );
    assert_eq!(
        unsafe { api::evaluate_discrete_states::<Probe>(f.c) },
        fmi3Error
    );
    assert!(f.last().contains("providesEvaluateDiscreteStates"));
    assert_eq!(unsafe { api::enter_step_mode::<Probe>(f.c) }, fmi3Error);
    let v = [Y];
    let mut x = 0.0f32;
    assert_eq!(
        unsafe { api::get_float32::<Probe>(f.c, v.as_ptr(), 1, &mut x, 1) },
        fmi3Error
    );
    assert!(f.last().contains("no Float32 variable"), "{}", f.last());
}
