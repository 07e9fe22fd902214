//! End to end through the C ABI: load the `oscillator` example cdylib (built by
//! `cargo test` with the other examples), resolve all 34 symbols, simulate, compare with
//! the closed-form solution; and package it as an FMU.
// The unsafe blocks here are calls of the FMI functions with the arguments the test means to
// pass (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]

#[path = "../examples/oscillator.rs"]
#[allow(dead_code)]
mod oscillator;

use std::ffi::{c_void, CString};
use std::path::PathBuf;
use std::ptr;

use fmi2::types::*;

const SYMBOLS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

fn library() -> PathBuf {
    // target/<profile>/deps/<this test> → target/<profile>/examples/liboscillator.so
    let exe = std::env::current_exe().unwrap();
    let so = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples/liboscillator.so");
    assert!(
        so.exists(),
        "{} missing: run `cargo test -p fmi2` (it builds the examples)",
        so.display()
    );
    so
}

struct Lib(*mut c_void);

impl Lib {
    fn open() -> Lib {
        let path = CString::new(library().to_str().unwrap()).unwrap();
        let h = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!h.is_null(), "dlopen failed");
        Lib(h)
    }
    fn sym(&self, name: &str) -> *mut c_void {
        let n = CString::new(name).unwrap();
        unsafe { libc::dlsym(self.0, n.as_ptr()) }
    }
}

impl Drop for Lib {
    fn drop(&mut self) {
        unsafe { libc::dlclose(self.0) };
    }
}

macro_rules! f {
    ($lib:expr, $name:literal, $ty:ty) => {{
        let p = $lib.sym($name);
        assert!(!p.is_null(), $name);
        unsafe { std::mem::transmute::<*mut c_void, $ty>(p) }
    }};
}

#[test]
fn all_34_symbols_are_exported() {
    let lib = Lib::open();
    for s in SYMBOLS {
        assert!(!lib.sym(s).is_null(), "{s} not exported");
    }
}

#[test]
fn simulates_the_closed_form_solution_through_the_c_abi() {
    let lib = Lib::open();
    let instantiate = f!(
        lib,
        "fmi2Instantiate",
        unsafe extern "C" fn(
            fmi2String,
            fmi2Type,
            fmi2String,
            fmi2String,
            *const fmi2CallbackFunctions,
            fmi2Boolean,
            fmi2Boolean,
        ) -> fmi2Component
    );
    let setup = f!(
        lib,
        "fmi2SetupExperiment",
        unsafe extern "C" fn(
            fmi2Component,
            fmi2Boolean,
            fmi2Real,
            fmi2Real,
            fmi2Boolean,
            fmi2Real,
        ) -> fmi2Status
    );
    let enter = f!(
        lib,
        "fmi2EnterInitializationMode",
        unsafe extern "C" fn(fmi2Component) -> fmi2Status
    );
    let exit = f!(
        lib,
        "fmi2ExitInitializationMode",
        unsafe extern "C" fn(fmi2Component) -> fmi2Status
    );
    let set_real = f!(
        lib,
        "fmi2SetReal",
        unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status
    );
    let get_real = f!(
        lib,
        "fmi2GetReal",
        unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status
    );
    let do_step = f!(
        lib,
        "fmi2DoStep",
        unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status
    );
    let free = f!(lib, "fmi2FreeInstance", unsafe extern "C" fn(fmi2Component));
    let version = f!(lib, "fmi2GetVersion", unsafe extern "C" fn() -> *const i8);
    assert_eq!(
        unsafe { std::ffi::CStr::from_ptr(version()) }.to_str(),
        Ok("2.0")
    );

    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let name = CString::new("osc").unwrap();
    let guid = CString::new(<oscillator::Oscillator as fmi2::Slave>::GUID).unwrap();
    unsafe {
        let c = instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(setup(c, 0, 0.0, 0.0, 1, 5.0), fmi2OK);
        assert_eq!(enter(c), fmi2OK);
        // k = 4 (ω = 2), d = 0, x0 = 1, v0 = 0, u = 2 → x = 0.5 + 0.5 cos 2t.
        assert_eq!(
            set_real(
                c,
                [0, 1, 2, 3, 4].as_ptr(),
                5,
                [4.0, 0.0, 1.0, 0.0, 2.0].as_ptr()
            ),
            fmi2OK
        );
        assert_eq!(exit(c), fmi2OK);
        let h = 0.01;
        for n in 0..500 {
            let t = f64::from(n) * h;
            assert_eq!(do_step(c, t, h, 1), fmi2OK);
            let mut xva = [0.0; 3];
            assert_eq!(get_real(c, [5, 6, 7].as_ptr(), 3, xva.as_mut_ptr()), fmi2OK);
            let t = t + h;
            let (x, v) = (0.5 + 0.5 * (2.0 * t).cos(), -(2.0 * t).sin());
            assert!((xva[0] - x).abs() < 1e-9, "x({t}) = {} vs {x}", xva[0]);
            assert!((xva[1] - v).abs() < 1e-9, "v({t}) = {} vs {v}", xva[1]);
            assert!((xva[2] - (-4.0 * xva[0] + 2.0)).abs() < 1e-12);
        }
        // Fixed parameter after initialization: refused.
        assert_eq!(set_real(c, [0].as_ptr(), 1, [1.0].as_ptr()), fmi2Error);
        free(c);
    }
}

#[test]
fn packages_the_oscillator() {
    let dir = std::env::var_os("FMI2_KEEP_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join(format!("fmi2-osc-{}", std::process::id())));
    let docs: &[(&str, &[u8])] = &[("index.html", b"<html><body>Damped oscillator</body></html>")];
    let path = fmi2::write_fmu::<oscillator::Oscillator>(&library(), &dir, docs).unwrap();
    assert!(path.ends_with("oscillator.fmu"));
    let xml = fmi2::model_description::<oscillator::Oscillator>();
    assert!(
        xml.contains("<Unknown index=\"8\" dependencies=\"5\" dependenciesKind=\"dependent\"/>"),
        "{xml}"
    );
    if std::env::var_os("FMI2_KEEP_FMU").is_none() {
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
