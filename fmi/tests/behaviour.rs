//! Argument checks, set rules, stepping, status, FMU states, logging, reset, instantiation.
// The unsafe blocks here are calls of the FMI functions with the arguments the test means to
// pass (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use std::ffi::{c_void, CStr, CString};
use std::ptr;
use std::sync::atomic::{AtomicPtr, Ordering};
use std::sync::Mutex;

use common::*;
use fmi2::api;
use fmi2::types::*;

fn has(f: &Fmu, needle: &str) -> bool {
    f.texts().iter().any(|t| t.contains(needle))
}

#[test]
fn null_arrays_and_out_pointers_are_refused() {
    let f = Fmu::in_state("stepComplete");
    let mut x = [0.0];
    unsafe {
        assert_eq!(
            api::get_real::<Probe>(f.c, ptr::null(), 1, x.as_mut_ptr()),
            fmi2Error
        );
        assert!(has(&f, "argument vr is NULL"));
        assert_eq!(
            api::get_real::<Probe>(f.c, [U].as_ptr(), 1, ptr::null_mut()),
            fmi2Error
        );
        assert!(has(&f, "argument value is NULL"));
        assert_eq!(
            api::set_real::<Probe>(f.c, [U].as_ptr(), 1, ptr::null()),
            fmi2Error
        );
        // nvr = 0 with NULL arrays is fine, also for strings.
        assert_eq!(
            api::get_real::<Probe>(f.c, ptr::null(), 0, ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(
            api::set_string::<Probe>(f.c, ptr::null(), 0, ptr::null()),
            fmi2OK
        );
        assert_eq!(api::get_fmu_state::<Probe>(f.c, ptr::null_mut()), fmi2Error);
        assert_eq!(api::set_fmu_state::<Probe>(f.c, ptr::null_mut()), fmi2Error);
        assert_eq!(
            api::free_fmu_state::<Probe>(f.c, ptr::null_mut()),
            fmi2Error
        );
        let mut none: fmi2FMUstate = ptr::null_mut();
        assert_eq!(api::free_fmu_state::<Probe>(f.c, &mut none), fmi2OK);
        let mut s = ptr::null_mut();
        assert_eq!(f.get_state(&mut s), fmi2OK);
        f.clear();
        assert_eq!(
            api::serialized_fmu_state_size::<Probe>(f.c, s, ptr::null_mut()),
            fmi2Error
        );
        assert!(has(&f, "argument size is NULL"));
        assert_eq!(
            api::serialize_fmu_state::<Probe>(f.c, s, ptr::null_mut(), 1000),
            fmi2Error
        );
        assert_eq!(
            api::deserialize_fmu_state::<Probe>(f.c, ptr::null(), 10, &mut none),
            fmi2Error
        );
        let null = ptr::null_mut();
        assert_eq!(
            api::get_real_status::<Probe>(f.c, fmi2LastSuccessfulTime, null),
            fmi2Error
        );
        assert_eq!(
            api::set_debug_logging::<Probe>(f.c, 1, 2, ptr::null()),
            fmi2Error
        );
        assert!(has(&f, "argument categories is NULL"));
        f.free_state(&mut s);
    }
}

#[test]
fn unknown_and_mistyped_value_references_name_the_reference() {
    let f = Fmu::in_state("stepComplete");
    assert_eq!(f.get_real(&[99]).0, fmi2Error);
    assert!(has(&f, "unknown value reference 99"), "{:?}", f.texts());
    assert_eq!(f.get_integer(&[P_FIXED]).0, fmi2Error);
    assert!(has(&f, "fmi2GetInteger: unknown value reference 0"));
    assert_eq!(f.get_boolean(&[MODE]).0, fmi2Error);
    assert_eq!(f.set_real(&[MODE], &[1.0]), fmi2Error);
    assert!(has(&f, "fmi2SetReal: unknown value reference 3"));
    let mut s = ptr::null();
    assert_eq!(
        unsafe { api::get_string::<Probe>(f.c, [U].as_ptr(), 1, &mut s) },
        fmi2Error
    );
    assert!(has(&f, "fmi2GetString: unknown value reference 2"));
    let v = CString::new("x").unwrap();
    let p = v.as_ptr();
    assert_eq!(
        unsafe { api::set_string::<Probe>(f.c, [U].as_ptr(), 1, &p) },
        fmi2Error
    );
    // A good read after a bad one works and the values are right.
    let (st, v) = f.get_real(&[P_FIXED, P_TUN, U]);
    assert_eq!((st, v), (fmi2OK, vec![1.0, 2.0, 0.0]));
    assert_eq!(f.get_integer(&[IPAR, COUNT]), (fmi2OK, vec![5, 0]));
    assert_eq!(f.get_boolean(&[BPAR, FLAG]), (fmi2OK, vec![1, 0]));
}

#[test]
fn non_finite_and_out_of_range_values_are_refused_by_name_and_nothing_is_applied() {
    let f = Fmu::in_state("initializationMode");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        f.clear();
        assert_eq!(f.set_real(&[P_TUN, U], &[3.0, bad]), fmi2Error);
        assert!(
            has(&f, "variable \"u\" (value reference 2)"),
            "{:?}",
            f.texts()
        );
        assert!(has(&f, "is not finite"));
    }
    assert_eq!(f.set_real(&[P_TUN, P_FIXED], &[3.0, 10.5]), fmi2Error);
    assert!(
        has(&f, "\"p_fixed\"") && has(&f, "above max = 10"),
        "{:?}",
        f.texts()
    );
    assert_eq!(f.set_real(&[U], &[-5.5]), fmi2Error);
    assert!(has(&f, "below min = -5"));
    assert_eq!(f.set_integer(&[MODE], &[5]), fmi2Error);
    assert!(has(&f, "\"mode\""));
    // Nothing of the failed calls was applied.
    assert_eq!(
        f.get_real(&[P_TUN, P_FIXED, U]),
        (fmi2OK, vec![2.0, 1.0, 0.0])
    );
    // Bounds are inclusive.
    assert_eq!(f.set_real(&[P_FIXED, U], &[10.0, -5.0]), fmi2OK);
    assert_eq!(f.set_integer(&[MODE], &[3]), fmi2OK);
}

#[test]
fn refused_outputs_answer_error_with_the_message_and_write_nothing() {
    let f = Fmu::in_state("stepComplete");
    assert_eq!(f.set_real(&[U], &[REFUSED_U]), fmi2OK);
    f.clear();
    let (s, v) = f.get_real(&[P_TUN, Y]);
    assert_eq!(s, fmi2Error);
    assert!(v.iter().all(|x| x.is_nan()), "a value was written: {v:?}");
    assert!(
        has(
            &f,
            "fmi2GetReal: the outputs are refused: no y for the input u = -4.25"
        ),
        "{:?}",
        f.texts()
    );
    // Reading no output does not ask the model; the instance keeps its state and answers again
    // once the input is one it can answer.
    assert_eq!(f.get_real(&[P_TUN, U]), (fmi2OK, vec![2.0, REFUSED_U]));
    assert_eq!(f.set_real(&[U], &[1.0]), fmi2OK);
    assert_eq!(f.get_real(&[Y]).0, fmi2OK);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
}

#[test]
fn set_rules_follow_causality_variability_and_state() {
    // instantiated: parameters and inputs.
    let f = Fmu::in_state("instantiated");
    assert_eq!(f.set_real(&[P_FIXED, P_TUN, U], &[2.0, 3.0, 1.0]), fmi2OK);
    assert_eq!(f.set_integer(&[IPAR], &[6]), fmi2OK);
    assert_eq!(f.set_boolean(&[BPAR, FLAG], &[0, 7]), fmi2OK);
    assert_eq!(f.set_real(&[Y], &[1.0]), fmi2Error);
    assert!(has(
        &f,
        "variable \"y\" (value reference 5) has causality output"
    ));
    assert_eq!(f.set_real(&[T_SEEN], &[1.0]), fmi2Error);
    assert!(has(
        &f,
        "variable \"t_seen\" (value reference 8) has causality local"
    ));
    f.init(0.0);
    assert_eq!(f.get_boolean(&[BPAR, FLAG]), (fmi2OK, vec![0, 1]));
    // stepComplete: tunable parameters and inputs, not fixed parameters.
    f.clear();
    assert_eq!(f.set_real(&[P_TUN, U], &[4.0, 2.0]), fmi2OK);
    assert_eq!(f.set_boolean(&[BPAR], &[1]), fmi2OK);
    assert_eq!(f.set_real(&[P_TUN, P_FIXED], &[5.0, 1.0]), fmi2Error);
    assert!(has(
        &f,
        "\"p_fixed\" (value reference 0) is a fixed parameter"
    ));
    assert_eq!(f.set_integer(&[IPAR], &[1]), fmi2Error);
    assert!(has(&f, "\"ipar\""));
    assert_eq!(f.set_integer(&[COUNT], &[1]), fmi2Error);
    assert_eq!(f.get_real(&[P_TUN]), (fmi2OK, vec![4.0]));
}

#[test]
fn initialization_error_names_the_parameter_and_enters_error() {
    let f = Fmu::new();
    assert_eq!(f.set_integer(&[IPAR], &[13]), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2Error);
    assert!(has(&f, "fmi2ExitInitializationMode: parameter ipar = 13"));
    assert_eq!(f.step(0.0, 0.1), fmi2Error);
    assert!(has(&f, "not allowed in state error"));
    assert_eq!(f.get_integer(&[IPAR]), (fmi2OK, vec![13]));
    assert_eq!(unsafe { api::reset::<Probe>(f.c) }, fmi2OK);
    f.init(0.0);
}

#[test]
fn do_step_checks_time_and_step_size() {
    let f = Fmu::new();
    f.init(2.5);
    assert_eq!(f.step(0.0, 0.1), fmi2Error);
    assert!(has(
        &f,
        "currentCommunicationPoint = 0 differs from the FMU's time 2.5"
    ));
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(f.step(2.5, h), fmi2Error, "h = {h}");
    }
    assert!(has(&f, "communicationStepSize"));
    assert_eq!(f.step(f64::NAN, 0.1), fmi2Error);
    // Within the tolerance: accepted, and the step ends at the master's t + h.
    assert_eq!(f.step(2.5 + 1e-12, 0.5), fmi2OK);
    assert_eq!(f.real(T_SEEN), 2.5 + 1e-12);
    assert_eq!(f.last_successful_time(), (fmi2OK, 2.5 + 1e-12 + 0.5));
    assert_eq!(f.terminated(), (fmi2OK, 0));
}

#[test]
fn every_step_ends_at_the_masters_time() {
    let f = Fmu::new();
    f.init(0.0);
    let h = 0.1;
    let mut t = 0.0;
    for k in 0..9_999 {
        assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.texts());
        // The model is told the master's point, and the step ends at exactly t + h.
        assert_eq!(f.real(T_SEEN).to_bits(), t.to_bits(), "step {k}");
        t += h;
        assert_eq!(f.last_successful_time(), (fmi2OK, t), "step {k}");
    }
    assert_ne!(
        t, 999.9,
        "the master's sum has drifted (else this test shows nothing)"
    );
    // A master that shortens its last step to land on 1000 ends there exactly.
    assert_eq!(f.step(t, 1000.0 - t), fmi2OK);
    assert_eq!(f.last_successful_time(), (fmi2OK, 1000.0));
    // A change of step size goes on from there.
    assert_eq!(f.step(1000.0, 0.25), fmi2OK);
    assert_eq!(f.last_successful_time().1, 1000.25);
}

#[test]
fn discard_sets_terminated_and_last_successful_time() {
    let f = Fmu::new();
    f.init(0.0);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    assert_eq!(f.step(0.1, 0.1), fmi2OK);
    assert_eq!(f.set_integer(&[MODE], &[1]), fmi2OK);
    assert_eq!(f.step(0.2, 0.1), fmi2Discard);
    let m = f
        .messages()
        .into_iter()
        .find(|m| m.status == fmi2Discard)
        .expect("discard logged");
    assert_eq!(m.category, "logStatusDiscard");
    assert!(m.text.contains("cannot go on"));
    assert_eq!(f.terminated(), (fmi2OK, 1));
    assert_eq!(f.last_successful_time(), (fmi2OK, 0.2));
    assert_eq!(f.get_integer(&[COUNT]), (fmi2OK, vec![2]));
    assert_eq!(f.step(0.2, 0.1), fmi2Error);
    assert_eq!(unsafe { api::terminate::<Probe>(f.c) }, fmi2OK);
    assert_eq!(f.terminated(), (fmi2OK, 1));
    let mut st = fmi2OK;
    assert_eq!(
        unsafe { api::get_status::<Probe>(f.c, fmi2DoStepStatus, &mut st) },
        fmi2Error
    );
    assert!(has(&f, "canRunAsynchronuously"));
    let mut i = 0;
    assert_eq!(
        unsafe { api::get_integer_status::<Probe>(f.c, fmi2Terminated, &mut i) },
        fmi2Error
    );
    let mut b = 0;
    assert_eq!(
        unsafe { api::get_boolean_status::<Probe>(f.c, fmi2LastSuccessfulTime, &mut b) },
        fmi2Error
    );
}

#[test]
fn step_error_enters_error_and_panic_enters_fatal() {
    let f = Fmu::new();
    f.init(0.0);
    assert_eq!(f.set_integer(&[MODE], &[2]), fmi2OK);
    assert_eq!(f.step(0.0, 0.1), fmi2Error);
    assert!(has(&f, "step from t = 0 failed: broken"));
    assert_eq!(f.get_real(&[Y]).0, fmi2OK);
    assert_eq!(f.terminated().0, fmi2Error);

    let g = Fmu::new();
    g.init(0.0);
    assert_eq!(g.set_integer(&[MODE], &[3]), fmi2OK);
    assert_eq!(g.step(0.0, 0.1), fmi2Fatal);
    let m = g.messages().pop().unwrap();
    assert_eq!(m.status, fmi2Fatal);
    assert!(
        m.text.contains("fmi2DoStep: panic: probe panics at t = 0"),
        "{}",
        m.text
    );
    assert_eq!(g.get_real(&[Y]).0, fmi2Error);
    assert_eq!(unsafe { api::reset::<Probe>(g.c) }, fmi2Error);
}

#[test]
fn warnings_escape_percent_and_return_warning() {
    let f = Fmu::new();
    f.init(0.0);
    assert_eq!(f.set_boolean(&[FLAG], &[1]), fmi2OK);
    f.clear();
    assert_eq!(f.step(0.0, 0.1), fmi2Warning);
    let m = f.messages().pop().unwrap();
    assert_eq!(m.status, fmi2Warning);
    assert_eq!(m.category, "logStatusWarning");
    assert_eq!(m.text, "100%% sure: %%d %%s");
    assert_eq!(m.instance, "probe1");
    // Errors are escaped as well.
    let bad = CString::new("50%").unwrap();
    let cats = [bad.as_ptr()];
    assert_eq!(
        unsafe { api::set_debug_logging::<Probe>(f.c, 1, 1, cats.as_ptr()) },
        fmi2Error
    );
    assert!(has(&f, "unknown log category \"50%%\""), "{:?}", f.texts());
}

/// A model's warning is a message (status and category Warning) on a call that answers OK:
/// strict masters stop on fmi2Warning, which is kept for a degraded answer (the `flag` above).
#[test]
fn a_warning_is_a_message_and_the_call_answers_ok() {
    let f = Fmu::new();
    f.init(0.0);
    assert_eq!(f.set_integer(&[MODE], &[4]), fmi2OK);
    f.clear();
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    let m = f.messages().pop().expect("the warning is logged");
    assert_eq!(m.status, fmi2Warning);
    assert_eq!(m.category, "logStatusWarning");
    assert_eq!(m.text, "a warning, and the step is fine");
}

/// With logging off (loggingOn = false), a discard still reaches the logger: the master has no
/// other way to learn why the run ended (FMI 2.0.5 §2.1.5 leaves this to the FMU).
#[test]
fn discards_reach_the_logger_with_logging_off() {
    let f = Fmu::with(GUID, fmi2CoSimulation, None, false).unwrap();
    f.init(0.0);
    assert_eq!(f.set_integer(&[MODE], &[1]), fmi2OK);
    f.clear();
    assert_eq!(f.step(0.0, 0.1), fmi2Discard);
    let m = f.messages();
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!(m[0].status, fmi2Discard);
    assert_eq!(m[0].category, "logStatusDiscard");
    assert!(m[0].text.contains("cannot go on"), "{m:?}");
    // A plain warning still respects the settings.
    assert_eq!(unsafe { api::reset::<Probe>(f.c) }, fmi2OK);
    f.init(0.0);
    assert_eq!(f.set_integer(&[MODE], &[4]), fmi2OK);
    f.clear();
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    assert!(f.texts().is_empty(), "{:?}", f.texts());
}

#[test]
fn logging_categories_filter_all_but_errors() {
    let f = Fmu::with(GUID, fmi2CoSimulation, None, false).unwrap();
    f.init(0.0); // exit_initialization logs an info message: suppressed.
    assert!(f.texts().is_empty(), "{:?}", f.texts());
    assert_eq!(f.get_real(&[99]).0, fmi2Error); // errors always reach the logger
    assert_eq!(f.messages().len(), 1);
    assert_eq!(f.messages()[0].category, "logStatusError");
    assert_eq!(f.set_boolean(&[FLAG], &[1]), fmi2OK);
    f.clear();
    assert_eq!(f.step(0.0, 0.1), fmi2Warning);
    assert!(f.texts().is_empty());
    // Enable only warnings.
    let w = CString::new("logStatusWarning").unwrap();
    let cats = [w.as_ptr()];
    assert_eq!(
        unsafe { api::set_debug_logging::<Probe>(f.c, 1, 1, cats.as_ptr()) },
        fmi2OK
    );
    assert_eq!(f.step(0.1, 0.1), fmi2Warning);
    assert_eq!(f.messages().len(), 1);
    // All on with nCategories = 0; then all off.
    assert_eq!(
        unsafe { api::set_debug_logging::<Probe>(f.c, 1, 0, ptr::null()) },
        fmi2OK
    );
    f.clear();
    assert_eq!(unsafe { api::reset::<Probe>(f.c) }, fmi2OK);
    f.init(0.0);
    assert!(has(&f, "exit_initialization done"));
    assert_eq!(
        unsafe { api::set_debug_logging::<Probe>(f.c, 0, 0, ptr::null()) },
        fmi2OK
    );
    assert_eq!(f.set_boolean(&[FLAG], &[1]), fmi2OK); // reset cleared it
    f.clear();
    assert_eq!(f.step(0.0, 0.1), fmi2Warning);
    assert!(f.texts().is_empty());
}

#[test]
fn instantiate_checks_its_arguments() {
    let e = Fmu::with("{wrong}", fmi2CoSimulation, None, true)
        .err()
        .unwrap();
    assert!(e[0].text.contains("fmuGUID \"{wrong}\" differs"), "{e:?}");
    let e = Fmu::with(GUID, fmi2ModelExchange, None, true)
        .err()
        .unwrap();
    assert!(e[0].text.contains("not fmi2CoSimulation"));
    // An unusable resource location is a warning, not a failure: the model needs none.
    for (uri, why) in [
        ("http://x/r", "not a file: URI"),
        ("file://remote/r", "remote host"),
    ] {
        let f = Fmu::with(GUID, fmi2CoSimulation, Some(uri), true).unwrap();
        let m = f.messages();
        assert_eq!(m.len(), 1, "{m:?}");
        assert_eq!(m[0].status, fmi2Warning, "{m:?}");
        assert!(m[0].text.contains(why), "{m:?}");
    }
    for ok in [
        "file:///tmp/a%20b/resources",
        "file:/tmp/r",
        "file://localhost/tmp/r",
    ] {
        Fmu::with(GUID, fmi2CoSimulation, Some(ok), true).unwrap_or_else(|e| panic!("{ok}: {e:?}"));
    }
    assert_eq!(
        api::resource_path("file:///tmp/a%20b/resources").unwrap(),
        std::path::PathBuf::from("/tmp/a b/resources")
    );

    let journal = Box::new(std::sync::Mutex::new(Vec::new()));
    let cb = callbacks(&journal);
    let guid = CString::new(GUID).unwrap();
    let empty = CString::new("").unwrap();
    unsafe {
        let c = api::instantiate::<Probe>(ptr::null(), 1, guid.as_ptr(), ptr::null(), &cb, 0, 0);
        assert!(c.is_null());
        let c = api::instantiate::<Probe>(empty.as_ptr(), 1, guid.as_ptr(), ptr::null(), &cb, 0, 0);
        assert!(c.is_null());
        let c = api::instantiate::<Probe>(
            empty.as_ptr(),
            1,
            ptr::null(),
            ptr::null(),
            ptr::null(),
            0,
            0,
        );
        assert!(c.is_null());
        // A NULL logger: works silently.
        let mut silent = cb;
        silent.logger = None;
        let name = CString::new("quiet").unwrap();
        let c =
            api::instantiate::<Probe>(name.as_ptr(), 1, guid.as_ptr(), ptr::null(), &silent, 0, 1);
        assert!(!c.is_null());
        assert_eq!(api::do_step::<Probe>(c, 0.0, 0.1, 0), fmi2Error);
        api::free_instance::<Probe>(c);
    }
    let j = journal.lock().unwrap();
    assert_eq!(j.len(), 2, "{j:?}");
    assert!(j[0].text.contains("instanceName is NULL"));
    assert!(j[1].text.contains("instanceName is empty"));
}

#[test]
fn reset_restores_defaults_and_keeps_logging() {
    let f = Fmu::with(GUID, fmi2CoSimulation, None, false).unwrap();
    assert_eq!(f.set_real(&[P_FIXED], &[7.0]), fmi2OK);
    f.init(1.0);
    assert_eq!(f.set_real(&[U], &[1.0]), fmi2OK);
    assert_eq!(f.step(1.0, 0.1), fmi2OK);
    assert_eq!(unsafe { api::reset::<Probe>(f.c) }, fmi2OK);
    assert_eq!(f.set_real(&[U], &[0.0]), fmi2OK); // instantiated again
    f.init(0.0); // start time back to what SetupExperiment says
    assert!(f.texts().is_empty(), "logging stayed off: {:?}", f.texts());
    assert_eq!(f.get_real(&[P_FIXED, ACC]), (fmi2OK, vec![1.0, 0.0]));
    assert_eq!(f.get_integer(&[COUNT]), (fmi2OK, vec![0]));
}

/// Runs `n` steps of 0.1 from the FMU's current time and returns every output's bits.
fn trace(f: &Fmu, t0: f64, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for k in 0..n {
        let t = t0 + k as f64 * 0.1;
        assert_eq!(f.set_real(&[U], &[(t * 3.0).sin()]), fmi2OK);
        assert_eq!(f.step(t, 0.1), fmi2OK, "{:?}", f.texts());
        let (_, v) = f.get_real(&[Y, ACC, T_SEEN]);
        out.extend(v.iter().map(|x| x.to_bits()));
        out.push(f.get_integer(&[COUNT]).1[0] as u64);
    }
    out
}

#[test]
fn fmu_state_get_set_and_serialize_continue_bit_identically() {
    let f = Fmu::new();
    f.init(0.0);
    assert_eq!(f.set_real(&[P_TUN], &[1.7]), fmi2OK);
    trace(&f, 0.0, 10);
    let mut s = ptr::null_mut();
    assert_eq!(f.get_state(&mut s), fmi2OK);
    let bytes = f.serialize(s);
    let reference = trace(&f, 1.0, 20);

    // Same instance, restored in memory.
    assert_eq!(f.set_state(s), fmi2OK);
    assert_eq!(trace(&f, 1.0, 20), reference);
    // Updating an existing state in place keeps the pointer.
    let before = s;
    assert_eq!(f.get_state(&mut s), fmi2OK);
    assert_eq!(s, before);
    assert_eq!(f.free_state(&mut s), fmi2OK);
    assert!(s.is_null());

    // Another instance, from bytes, even one in another state.
    let g = Fmu::in_state("error");
    let mut t = ptr::null_mut();
    assert_eq!(g.deserialize(&bytes, &mut t), fmi2OK, "{:?}", g.texts());
    assert_eq!(g.set_state(t), fmi2OK);
    assert_eq!(g.last_successful_time(), (fmi2OK, 1.0));
    assert_eq!(trace(&g, 1.0, 20), reference);
    assert_eq!(g.serialize(t), bytes, "serialization is deterministic");
    assert_eq!(g.free_state(&mut t), fmi2OK);
}

#[test]
fn truncated_or_corrupted_states_are_refused_and_nothing_changes() {
    let f = Fmu::in_state("stepComplete");
    let mut s = ptr::null_mut();
    assert_eq!(f.get_state(&mut s), fmi2OK);
    let bytes = f.serialize(s);
    for n in 0..bytes.len() {
        let mut t = ptr::null_mut();
        assert_eq!(
            f.deserialize(&bytes[..n], &mut t),
            fmi2Error,
            "truncated to {n}"
        );
        assert!(t.is_null());
    }
    let mut long = bytes.clone();
    long.push(0);
    let mut t = ptr::null_mut();
    assert_eq!(f.deserialize(&long, &mut t), fmi2Error);
    for i in 0..bytes.len() {
        let mut bad = bytes.clone();
        bad[i] ^= 0x10;
        let mut t = ptr::null_mut();
        assert_eq!(f.deserialize(&bad, &mut t), fmi2Error, "byte {i} flipped");
        assert!(t.is_null());
    }
    assert!(has(&f, "checksum mismatch"));
    assert!(has(&f, "wrong magic bytes"));
    // An existing state given to DeSerialize is left as it was on error.
    let mut keep = s;
    assert_eq!(f.deserialize(&bytes[..10], &mut keep), fmi2Error);
    assert_eq!(keep, s);
    // Serialize into a too small buffer.
    let mut small = vec![0u8; bytes.len() - 1];
    let st = unsafe {
        api::serialize_fmu_state::<Probe>(f.c, s, small.as_mut_ptr() as *mut i8, small.len())
    };
    assert_eq!(st, fmi2Error);
    // A pointer that is no state of this layer.
    let mut junk = [7u64; 32];
    assert_eq!(f.set_state(junk.as_mut_ptr() as fmi2FMUstate), fmi2Error);
    assert!(has(&f, "was not made by this instance, or was freed"));
    assert_eq!(f.free_state(&mut s), fmi2OK);
}

#[test]
fn freed_and_foreign_states_are_refused_without_being_read() {
    let f = Fmu::in_state("stepComplete");
    let g = Fmu::in_state("stepComplete");
    let mut s = ptr::null_mut();
    assert_eq!(f.get_state(&mut s), fmi2OK);
    let freed = s;
    assert_eq!(f.free_state(&mut s), fmi2OK);
    assert!(s.is_null());
    // Every use of the freed pointer is an error with a message; nothing is read or freed
    // twice (valgrind and the allocator would see it).
    f.clear();
    assert_eq!(f.set_state(freed), fmi2Error);
    let mut again = freed;
    assert_eq!(f.free_state(&mut again), fmi2Error);
    assert_eq!(again, freed, "a refused free leaves the pointer");
    let mut n = 0;
    assert_eq!(
        unsafe { api::serialized_fmu_state_size::<Probe>(f.c, freed, &mut n) },
        fmi2Error
    );
    let texts = f.texts();
    assert_eq!(texts.len(), 3, "{texts:?}");
    assert!(texts[1].contains("fmi2FreeFMUstate") && texts[1].contains("nothing freed"));
    // A live state of another instance is not this instance's.
    let mut t = ptr::null_mut();
    assert_eq!(g.get_state(&mut t), fmi2OK);
    assert_eq!(f.set_state(t), fmi2Error);
    assert_eq!(f.free_state(&mut t), fmi2Error);
    assert_eq!(g.free_state(&mut t), fmi2OK);
    // States still live at fmi2FreeInstance go with the instance (valgrind: no leak).
    let mut live = ptr::null_mut();
    assert_eq!(f.get_state(&mut live), fmi2OK);
}

/// Recomputes the FNV-1a 64 checksum at the end of a serialized state.
fn fix_checksum(bytes: &mut [u8]) {
    let n = bytes.len() - 8;
    let sum = fmi2::state::fnv1a64(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
}

#[test]
fn restored_values_pass_the_checks_of_set_real() {
    let f = Fmu::in_state("stepComplete");
    assert_eq!(f.set_real(&[U], &[1.5]), fmi2OK);
    let mut s = ptr::null_mut();
    assert_eq!(f.get_state(&mut s), fmi2OK);
    let bytes = f.serialize(s);
    // The probe's payload holds u as f64 bits; 1.5 is no other field's value.
    let at = bytes
        .windows(8)
        .position(|w| w == 1.5f64.to_le_bytes())
        .expect("the probe's u field");
    let mut good = bytes.clone();
    fix_checksum(&mut good);
    assert_eq!(good, bytes, "the checksum is the layer's FNV-1a 64");
    for (u, why) in [
        (f64::NAN, "is not finite"),
        (f64::NEG_INFINITY, "is not finite"),
        (6.0, "above max = 5"),
        (-1e300, "below min = -5"),
    ] {
        let mut bad = bytes.clone();
        bad[at..at + 8].copy_from_slice(&u.to_le_bytes());
        fix_checksum(&mut bad);
        f.clear();
        let mut t = ptr::null_mut();
        assert_eq!(f.deserialize(&bad, &mut t), fmi2Error, "u = {u}");
        assert!(t.is_null());
        let texts = f.texts();
        assert_eq!(texts.len(), 1, "{texts:?}");
        assert!(
            texts[0].contains("variable \"u\" (value reference 2)"),
            "{texts:?}"
        );
        assert!(texts[0].contains(why), "{texts:?}");
        // Numbers are printed short: no 301-digit decimal.
        assert!(texts[0].len() < 200, "{texts:?}");
    }
    assert!(has(&f, "value -1e300 is below"), "{:?}", f.texts());
    assert_eq!(f.free_state(&mut s), fmi2OK);
}

static REENTRY_C: AtomicPtr<c_void> = AtomicPtr::new(ptr::null_mut());
static REENTRY_LOG: Mutex<Vec<(fmi2Status, String)>> = Mutex::new(Vec::new());
static REENTRY_ANSWERS: Mutex<Vec<fmi2Status>> = Mutex::new(Vec::new());

/// A logger that, on a warning, calls back into the instance that is warning: DoStep, Reset
/// and FreeInstance.
unsafe extern "C" fn calls_back(
    _env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    message: fmi2String,
) {
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    REENTRY_LOG.lock().unwrap().push((status, text));
    if status == fmi2Warning {
        let c = REENTRY_C.load(Ordering::SeqCst);
        let answers = unsafe {
            [
                api::do_step::<Probe>(c, 0.1, 0.1, 0),
                api::reset::<Probe>(c),
                {
                    api::free_instance::<Probe>(c);
                    fmi2OK
                },
            ]
        };
        REENTRY_ANSWERS.lock().unwrap().extend(answers);
    }
}

#[test]
fn a_logger_calling_back_into_its_instance_is_refused() {
    let journal = Mutex::new(Vec::new());
    let mut cb = callbacks(&journal);
    let plain: fmi2CallbackLoggerFixed = calls_back;
    // SAFETY: as in common::callbacks: no variadic argument is ever passed.
    cb.logger = unsafe { fixed_logger(plain) };
    let name = CString::new("reentrant").unwrap();
    let guid = CString::new(GUID).unwrap();
    let c = unsafe {
        api::instantiate::<Probe>(name.as_ptr(), 1, guid.as_ptr(), ptr::null(), &cb, 0, 1)
    };
    assert!(!c.is_null());
    REENTRY_C.store(c, Ordering::SeqCst);
    unsafe {
        assert_eq!(
            api::setup_experiment::<Probe>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(api::enter_initialization_mode::<Probe>(c), fmi2OK);
        assert_eq!(api::exit_initialization_mode::<Probe>(c), fmi2OK);
        assert_eq!(
            api::set_boolean::<Probe>(c, [FLAG].as_ptr(), 1, [1].as_ptr()),
            fmi2OK
        );
        assert_eq!(api::do_step::<Probe>(c, 0.0, 0.1, 0), fmi2Warning);
    }
    assert_eq!(
        *REENTRY_ANSWERS.lock().unwrap(),
        vec![fmi2Error, fmi2Error, fmi2OK]
    );
    let log = REENTRY_LOG.lock().unwrap().clone();
    let refused: Vec<_> = log
        .iter()
        .filter(|(st, t)| {
            *st == fmi2Error && t.contains("another call on this instance is in progress")
        })
        .map(|(_, t)| t.split(':').next().unwrap().to_owned())
        .collect();
    assert_eq!(
        refused,
        ["fmi2DoStep", "fmi2Reset", "fmi2FreeInstance"],
        "{log:?}"
    );
    // The instance is intact: not freed, not reset, and it steps on from 0.1.
    let mut t = 0.0;
    unsafe {
        assert_eq!(
            api::get_real_status::<Probe>(c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert_eq!(t, 0.1);
        assert_eq!(
            api::set_boolean::<Probe>(c, [FLAG].as_ptr(), 1, [0].as_ptr()),
            fmi2OK
        );
        assert_eq!(api::do_step::<Probe>(c, 0.1, 0.1, 0), fmi2OK);
        api::free_instance::<Probe>(c);
    }
}
#[test]
fn unsupported_capabilities_answer_error_with_a_message() {
    let f = Fmu::in_state("stepComplete");
    unsafe {
        let mut v = [0.0];
        assert_eq!(
            api::get_real_output_derivatives::<Probe>(
                f.c,
                [Y].as_ptr(),
                1,
                [1].as_ptr(),
                v.as_mut_ptr()
            ),
            fmi2Error
        );
        assert!(has(&f, "fmi2GetRealOutputDerivatives: not supported"));
        assert_eq!(
            api::set_real_input_derivatives::<Probe>(
                f.c,
                [U].as_ptr(),
                1,
                [1].as_ptr(),
                [0.0].as_ptr()
            ),
            fmi2Error
        );
        assert_eq!(
            api::get_directional_derivative::<Probe>(
                f.c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            fmi2Error
        );
        assert!(has(&f, "providesDirectionalDerivative"));
        let mut s = ptr::null();
        assert_eq!(
            api::get_string_status::<Probe>(f.c, fmi2PendingStatus, &mut s),
            fmi2Error
        );
    }
}

#[test]
fn instances_are_independent_across_threads() {
    let handles: Vec<_> = (0..4)
        .map(|k| {
            std::thread::spawn(move || {
                let f = Fmu::new();
                f.init(0.0);
                assert_eq!(f.set_real(&[P_TUN], &[1.0 + f64::from(k)]), fmi2OK);
                trace(&f, 0.0, 200)
            })
        })
        .collect();
    let traces: Vec<_> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    // Same computation alone in this thread gives the same bits.
    let f = Fmu::new();
    f.init(0.0);
    assert_eq!(f.set_real(&[P_TUN], &[3.0]), fmi2OK);
    assert_eq!(trace(&f, 0.0, 200), traces[2]);
    assert_ne!(traces[0], traces[1]);
}
