//! The cost of one fmi2DoStep's model work at h = 1 ms, alone and with a read of every output (they
//! are computed when first read), of the whole 1 s run, through the binding as the FMI layer calls
//! it, and of an instance's life through the FMI functions: fmi2Instantiate + fmi2FreeInstance, and
//! fmi2Instantiate through fmi2ExitInitializationMode (`cargo bench -p srspm-fmus`); with `none`,
//! `setup` or `steps`, the callgrind target of `scripts/bench` (see `c_api`).

use fmi2::types::*;
use fmi2::{api, Access, Causality, Log, Slave};
use srspm_fmus::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};
use std::ffi::{c_void, CString};
use std::time::Instant;

struct Quiet;
impl Log for Quiet {
    fn warning(&mut self, _: &str) {}
    fn info(&mut self, _: &str) {}
}

unsafe extern "C" fn silent(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    _: fmi2String,
) {
}

fn callbacks() -> fmi2CallbackFunctions {
    let plain: fmi2CallbackLoggerFixed = silent;
    fmi2CallbackFunctions {
        // SAFETY: called with no variadic arguments (the layer escapes `%`), which the SysV and
        // AArch64 ABIs pass like a plain call.
        logger: unsafe { fixed_logger(plain) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Median seconds of `fmi2Instantiate` + `fmi2FreeInstance`, and of `fmi2Instantiate` through
/// `fmi2ExitInitializationMode` (+ free), over `n` instances each.
fn instance_life<S: Slave>(n: usize) -> (f64, f64) {
    let cb = callbacks();
    let make = || instantiate::<S>(&cb);
    // The first instantiation of the process validates the table: not part of the figure.
    // SAFETY: `make` gives a live instance.
    unsafe { api::free_instance::<S>(make()) };
    let mut free = Vec::with_capacity(n);
    let mut init = Vec::with_capacity(n);
    for _ in 0..n {
        let t0 = Instant::now();
        let c = make();
        // SAFETY: a live instance, freed once.
        unsafe { api::free_instance::<S>(c) };
        free.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        let c = make();
        // SAFETY: a live instance, driven through the start of the state machine, freed once.
        unsafe {
            assert_eq!(api::setup_experiment::<S>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(api::enter_initialization_mode::<S>(c), fmi2OK);
            assert!(api::exit_initialization_mode::<S>(c) <= fmi2Warning);
            api::free_instance::<S>(c);
        }
        init.push(t0.elapsed().as_secs_f64());
    }
    (median(free), median(init))
}

/// A live instance of `S` (fmi2Instantiate with valid strings and `cb`).
fn instantiate<S: Slave>(cb: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(S::GUID).unwrap();
    let uri = CString::new("file:///tmp/resources").unwrap();
    // SAFETY: valid strings and callbacks for the call.
    let c = unsafe {
        api::instantiate::<S>(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            cb,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!c.is_null());
    c
}

/// The callgrind target of `scripts/bench` (`do_step none|setup|steps|setup-paper|steps-paper`):
/// StewartPlatform's default case (the half-way path, actuated) through the exported C API,
/// fmi2Instantiate through the first fmi2DoStep at h = 1 ms (`setup`), then 1000 more (`steps`); the
/// `-paper` modes set `model.formulation` = 2 (the paper's 18 coordinates) by fmi2SetInteger before
/// initialization. `none` only starts the process. The counts' differences are the figures.
fn c_api(mode: &str) {
    if mode == "none" {
        return;
    }
    let cb = callbacks();
    let c = instantiate::<StewartPlatform>(&cb);
    let h = 1e-3;
    let steps = if mode.starts_with("setup") { 1 } else { 1001 };
    // SAFETY: a live instance driven through the state machine, freed once; `vr` and `paper` outlive
    // the calls that read them.
    unsafe {
        assert_eq!(
            api::setup_experiment::<StewartPlatform>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        if mode.ends_with("-paper") {
            let vr = StewartPlatform::variables()
                .iter()
                .position(|v| v.name == "model.formulation")
                .and_then(|i| fmi2ValueReference::try_from(i).ok())
                .expect("model.formulation in the table");
            let paper: fmi2Integer = 2;
            assert_eq!(
                api::set_integer::<StewartPlatform>(c, &vr, 1, &paper),
                fmi2OK
            );
        }
        assert_eq!(api::enter_initialization_mode::<StewartPlatform>(c), fmi2OK);
        assert!(api::exit_initialization_mode::<StewartPlatform>(c) <= fmi2Warning);
        for k in 0..steps {
            let status = api::do_step::<StewartPlatform>(c, f64::from(k) * h, h, fmi2True);
            assert_eq!(status, fmi2OK, "step {k}");
        }
        api::free_instance::<StewartPlatform>(c);
    }
}

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_default();
    if ["none", "setup", "steps", "setup-paper", "steps-paper"].contains(&mode.as_str()) {
        return c_api(&mode);
    }
    let outputs: Vec<_> = StewartPlatform::variables()
        .iter()
        .filter_map(|v| match (&v.causality, &v.access) {
            (Causality::Output, Access::Real { get, .. }) => Some((*get, v.index)),
            _ => None,
        })
        .collect();
    let (mut per_step, mut with_outputs, mut whole) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..21 {
        let t0 = Instant::now();
        let mut s = StewartPlatform::new();
        s.exit_initialization(0.0, None, &mut Quiet).unwrap();
        let t1 = Instant::now();
        for k in 0..1000 {
            s.do_step(f64::from(k) * 1e-3, 1e-3, &mut Quiet).unwrap();
        }
        let t2 = Instant::now();
        per_step.push((t2 - t1).as_secs_f64() / 1000.0);
        let mut sum = 0.0;
        for k in 1000..2000 {
            s.do_step(f64::from(k) * 1e-3, 1e-3, &mut Quiet).unwrap();
            sum += outputs.iter().map(|(get, i)| get(&s, *i)).sum::<f64>();
        }
        std::hint::black_box(sum);
        let t3 = Instant::now();
        with_outputs.push((t3 - t2).as_secs_f64() / 1000.0);
        whole.push((t2 - t0).as_secs_f64());
    }
    println!("StewartPlatform, default half-way path (median of 21 runs):");
    println!(
        "  one fmi2DoStep at h = 1 ms:                         {:6.2} µs",
        median(per_step) * 1e6
    );
    println!(
        "  one fmi2DoStep and a read of all {} outputs:        {:6.2} µs",
        outputs.len(),
        median(with_outputs) * 1e6
    );
    println!(
        "  whole 1 s run incl. instantiation and initialization: {:6.2} ms",
        median(whole) * 1e3
    );
    println!("Instance life through the FMI functions (median of 2000; targets 50 µs and 500 µs):");
    for (id, (free, init)) in [
        (
            StewartPlatform::MODEL_IDENTIFIER,
            instance_life::<StewartPlatform>(2000),
        ),
        (
            StewartPlatformPlant::MODEL_IDENTIFIER,
            instance_life::<StewartPlatformPlant>(2000),
        ),
        (
            StewartPlatformController::MODEL_IDENTIFIER,
            instance_life::<StewartPlatformController>(2000),
        ),
    ] {
        println!(
            "  {id:26} instantiate + free {:7.2} µs   instantiate → exitInitializationMode {:7.2} µs",
            free * 1e6,
            init * 1e6
        );
    }
}
