//! The one-source proof of the ranges: for every parameter and input that modelDescription.xml
//! (FMI 2.0 and 3.0) declares a min or a max for, the FMU's setter accepts the bound itself and
//! refuses the nearest value past it with the variable's name, through the C API; the
//! enumerations are set through fmi2SetInteger and fmi3SetInt64 (FMI 3.0 §2.4.7.6), and
//! fmi3SetInt32 names them as the wrong type. And at least 90 % of the parameters declare both
//! bounds.
// The unsafe blocks are calls of the FMI functions with the arguments the test means to pass.
#![allow(clippy::undocumented_unsafe_blocks)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use fmi2::types::*;
use fmi2::Slave;
use fmi3::types::{fmi3Error, fmi3OK};
use srspm_fmus::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};

/// One settable variable as the XML declares it.
#[derive(Debug)]
struct Declared {
    name: String,
    vr: u32,
    causality: String,
    /// The type element: Real, Integer, Enumeration (FMI 2.0) or Float64, Int32, Enumeration.
    ty: String,
    min: Option<String>,
    max: Option<String>,
}

/// The value of attribute `name` in `text` (the first, preceded by white space).
fn attribute(text: &str, name: &str) -> Option<String> {
    for sep in [' ', '\n'] {
        let key = format!("{sep}{name}=\"");
        if let Some(i) = text.find(&key) {
            let rest = &text[i + key.len()..];
            return Some(rest[..rest.find('"')?].to_string());
        }
    }
    None
}

/// The variables of an FMI 2.0 modelDescription.xml.
fn declared2(xml: &str) -> Vec<Declared> {
    xml.split("<ScalarVariable")
        .skip(1)
        .map(|block| {
            let block = &block[..block.find("</ScalarVariable>").unwrap()];
            let element = &block[block.find(">\n      <").unwrap() + 9..];
            Declared {
                name: attribute(block, "name").unwrap(),
                vr: attribute(block, "valueReference").unwrap().parse().unwrap(),
                causality: attribute(block, "causality").unwrap(),
                ty: element[..element.find([' ', '/']).unwrap()].to_string(),
                min: attribute(element, "min"),
                max: attribute(element, "max"),
            }
        })
        .collect()
}

/// The variables of an FMI 3.0 modelDescription.xml (each element on its lines, `/>` ending it).
fn declared3(xml: &str) -> Vec<Declared> {
    let body = &xml[xml.find("<ModelVariables>").unwrap()..xml.find("</ModelVariables>").unwrap()];
    body.split("\n    <")
        .skip(1)
        .map(|block| Declared {
            name: attribute(block, "name").unwrap(),
            vr: attribute(block, "valueReference").unwrap().parse().unwrap(),
            causality: attribute(block, "causality").unwrap(),
            ty: block[..block.find('\n').unwrap()].to_string(),
            min: attribute(block, "min"),
            max: attribute(block, "max"),
        })
        .collect()
}

fn settable(d: &&Declared) -> bool {
    matches!(d.causality.as_str(), "parameter" | "input")
}

/// The values just inside (the bound) and just outside (the nearest past it) of each bound.
fn probes(d: &Declared) -> Vec<(f64, f64)> {
    let real = matches!(d.ty.as_str(), "Real" | "Float64");
    let bound = |b: &Option<String>, up: bool| {
        b.as_ref().map(|b| {
            let x: f64 = b.parse().unwrap();
            let past = match (real, up) {
                (true, true) => x.next_up(),
                (true, false) => x.next_down(),
                (false, true) => x + 1.0,
                (false, false) => x - 1.0,
            };
            (x, past)
        })
    };
    [bound(&d.min, false), bound(&d.max, true)]
        .into_iter()
        .flatten()
        .collect()
}

static LOG2: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn record2(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    message: fmi2String,
) {
    let text = unsafe { CStr::from_ptr(message) };
    LOG2.lock()
        .unwrap()
        .push(text.to_string_lossy().into_owned());
}

fn instance2<S: Slave>() -> fmi2Component {
    let plain: fmi2CallbackLoggerFixed = record2;
    let cb = fmi2CallbackFunctions {
        logger: unsafe { fixed_logger(plain) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let (name, guid) = (
        CString::new("ranges").unwrap(),
        CString::new(S::GUID).unwrap(),
    );
    let c = unsafe {
        fmi2::api::instantiate::<S>(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

/// Sets `x` through the setter of `d`'s type; the status and what was logged.
fn set2<S: Slave>(c: fmi2Component, d: &Declared, x: f64) -> (fmi2Status, String) {
    LOG2.lock().unwrap().clear();
    let status = match d.ty.as_str() {
        "Real" => unsafe { fmi2::api::set_real::<S>(c, &d.vr, 1, &x) },
        "Integer" | "Enumeration" => {
            let i = x as i32;
            unsafe { fmi2::api::set_integer::<S>(c, &d.vr, 1, &i) }
        }
        ty => panic!("{}: a bound on a {ty}", d.name),
    };
    (status, LOG2.lock().unwrap().join("\n"))
}

/// Every declared bound of `S`'s FMI 2.0 XML is what fmi2SetReal / fmi2SetInteger enforce; the
/// share of parameters with both bounds.
fn fmi2_bounds_are_enforced<S: Slave>() -> f64 {
    let xml = fmi2::model_description::<S>();
    let vars = declared2(&xml);
    let c = instance2::<S>();
    for d in vars.iter().filter(settable) {
        for (inside, outside) in probes(d) {
            let (status, log) = set2::<S>(c, d, inside);
            assert_eq!(status, fmi2OK, "{} = {inside}: {log}", d.name);
            let (status, log) = set2::<S>(c, d, outside);
            assert_eq!(status, fmi2Error, "{} = {outside} accepted", d.name);
            assert!(log.contains(&format!("\"{}\"", d.name)), "{log}");
        }
    }
    unsafe { fmi2::api::free_instance::<S>(c) };
    let params: Vec<_> = vars.iter().filter(|d| d.causality == "parameter").collect();
    let both = params
        .iter()
        .filter(|d| d.min.is_some() && d.max.is_some())
        .count();
    both as f64 / params.len() as f64
}

#[test]
fn fmi2_setters_enforce_exactly_the_declared_ranges() {
    for share in [
        fmi2_bounds_are_enforced::<StewartPlatform>(),
        fmi2_bounds_are_enforced::<StewartPlatformPlant>(),
        fmi2_bounds_are_enforced::<StewartPlatformController>(),
    ] {
        assert!(share >= 0.9, "{share}");
    }
}

type Journal = Mutex<Vec<String>>;

unsafe extern "C" fn record3(env: *mut c_void, _: c_int, _: *const c_char, msg: *const c_char) {
    let journal = unsafe { &*(env as *const Journal) };
    let text = unsafe { CStr::from_ptr(msg) };
    journal
        .lock()
        .unwrap()
        .push(text.to_string_lossy().into_owned());
}

/// Every declared bound of `S`'s FMI 3.0 XML is what fmi3SetFloat64 / fmi3SetInt64 enforce, and
/// an enumeration is refused by fmi3SetInt32 and fmi3GetInt32 with its name.
fn fmi3_bounds_are_enforced<S: Slave>() {
    use fmi3::api;
    let xml = fmi3::model_description::<S>();
    let vars = declared3(&xml);
    let journal: Box<Journal> = Box::new(Mutex::new(Vec::new()));
    let (name, token) = (
        CString::new("ranges3").unwrap(),
        CString::new(api::token::<S>()).unwrap(),
    );
    let env = &*journal as *const Journal as *mut c_void;
    let c = unsafe {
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
            Some(record3),
            std::ptr::null(),
        )
    };
    assert!(!c.is_null());
    let set = |d: &Declared, x: f64| {
        journal.lock().unwrap().clear();
        let status = match d.ty.as_str() {
            "Float64" => unsafe { api::set_float64::<S>(c, &d.vr, 1, &x, 1) },
            "Int32" => unsafe { api::set_int32::<S>(c, &d.vr, 1, &(x as i32), 1) },
            "Enumeration" => unsafe { api::set_int64::<S>(c, &d.vr, 1, &(x as i64), 1) },
            ty => panic!("{}: a bound on a {ty}", d.name),
        };
        (status, journal.lock().unwrap().join("\n"))
    };
    let mut enumerations = 0;
    for d in vars.iter().filter(settable) {
        for (inside, outside) in probes(d) {
            let (status, log) = set(d, inside);
            assert_eq!(status, fmi3OK, "{} = {inside}: {log}", d.name);
            let (status, log) = set(d, outside);
            assert_eq!(status, fmi3Error, "{} = {outside} accepted", d.name);
            assert!(log.contains(&format!("\"{}\"", d.name)), "{log}");
        }
        if d.ty == "Enumeration" {
            enumerations += 1;
            let one = 1;
            journal.lock().unwrap().clear();
            let status = unsafe { api::set_int32::<S>(c, &d.vr, 1, &one, 1) };
            assert_eq!(status, fmi3Error, "{}", d.name);
            let log = journal.lock().unwrap().join("\n");
            assert!(
                log.contains(&d.name) && log.contains("fmi3SetInt64"),
                "{log}"
            );
        }
    }
    // Read in Initialization Mode (FMI 3.0 has no getters before it).
    let status = unsafe { api::enter_initialization_mode::<S>(c, 0, 0.0, 0.0, 0, 0.0) };
    assert_eq!(status, fmi3OK);
    for d in vars.iter().filter(|d| d.ty == "Enumeration") {
        journal.lock().unwrap().clear();
        let mut got = 0i32;
        let status = unsafe { api::get_int32::<S>(c, &d.vr, 1, &mut got, 1) };
        assert_eq!(status, fmi3Error, "{}", d.name);
        let log = journal.lock().unwrap().join("\n");
        assert!(
            log.contains(&d.name) && log.contains("fmi3GetInt64"),
            "{log}"
        );
        let mut got = 0i64;
        let status = unsafe { api::get_int64::<S>(c, &d.vr, 1, &mut got, 1) };
        assert_eq!(status, fmi3OK, "{}", d.name);
        // The last value set: the max.
        assert_eq!(Some(got.to_string()), d.max, "{}", d.name);
    }
    assert!(enumerations >= 1);
    unsafe { api::free_instance::<S>(c) };
}

#[test]
fn fmi3_setters_enforce_exactly_the_declared_ranges() {
    fmi3_bounds_are_enforced::<StewartPlatform>();
    fmi3_bounds_are_enforced::<StewartPlatformPlant>();
    fmi3_bounds_are_enforced::<StewartPlatformController>();
}

/// The parser above reads what the XML says: the closed loop's mode is an enumeration from 1 to
/// 3, its platform mass a Real in the model's range.
#[test]
fn the_xml_is_read_as_written() {
    let vars = declared2(&fmi2::model_description::<StewartPlatform>());
    let mode = vars.iter().find(|d| d.name == "control.mode").unwrap();
    assert_eq!(
        (mode.ty.as_str(), mode.min.as_deref(), mode.max.as_deref()),
        ("Enumeration", Some("1"), Some("3"))
    );
    let mass = vars.iter().find(|d| d.name == "platform.mass").unwrap();
    let r = srspm::params::Param::PlatformMass.range().unwrap();
    assert_eq!(mass.ty, "Real");
    assert_eq!(mass.min.as_deref(), Some(format!("{:?}", r.min).as_str()));
    assert_eq!(mass.max.as_deref(), Some(format!("{:?}", r.max).as_str()));
    let vars = declared3(&fmi3::model_description::<StewartPlatform>());
    let mode = vars.iter().find(|d| d.name == "control.mode").unwrap();
    assert_eq!(mode.ty, "Enumeration");
}
