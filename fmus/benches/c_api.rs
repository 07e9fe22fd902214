//! The callgrind target of `scripts/bench`: StewartPlatform's default case driven through the exported
//! C API. `c_api setup` runs fmi2Instantiate through the first fmi2DoStep at h = 1 ms; `c_api steps`
//! runs the set-up and then 1000 more fmi2DoStep calls; `c_api none` only starts the process. The
//! differences of the three callgrind counts are the set-up's and the 1000 steps' costs.

use fmi2::types::*;
use fmi2::{api, Slave};
use srspm_fmus::StewartPlatform;
use std::ffi::{c_void, CString};

unsafe extern "C" fn silent(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    _: fmi2String,
) {
}

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_else(|| "steps".into());
    if mode == "none" {
        return;
    }
    let plain: fmi2CallbackLoggerFixed = silent;
    let cb = fmi2CallbackFunctions {
        // SAFETY: called with no variadic arguments (the layer escapes `%`), which the SysV and
        // AArch64 ABIs pass like a plain call.
        logger: unsafe { fixed_logger(plain) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    };
    let name = CString::new("bench").unwrap();
    let guid = CString::new(StewartPlatform::GUID).unwrap();
    let uri = CString::new("file:///tmp/resources").unwrap();
    let h = 1e-3;
    // SAFETY: valid strings and callbacks; one live instance driven through the state machine, freed once.
    unsafe {
        let c = api::instantiate::<StewartPlatform>(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null());
        assert_eq!(
            api::setup_experiment::<StewartPlatform>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(api::enter_initialization_mode::<StewartPlatform>(c), fmi2OK);
        assert!(api::exit_initialization_mode::<StewartPlatform>(c) <= fmi2Warning);
        let steps = if mode == "setup" { 1 } else { 1001 };
        for k in 0..steps {
            let status = api::do_step::<StewartPlatform>(c, f64::from(k) * h, h, fmi2True);
            assert_eq!(status, fmi2OK, "step {k}");
        }
        api::free_instance::<StewartPlatform>(c);
    }
}
