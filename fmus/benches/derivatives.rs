//! The cost of fmi2GetDerivatives right after fmi2SetContinuousStates (so nothing is cached), through
//! the FMI functions, in Model Exchange: the closed loop (continuous and sampled law) and the plant.
//! Also the pair, and one fmi2GetDirectionalDerivative column (`cargo bench -p srspm-fmus --bench
//! derivatives`).

use fmi2::types::*;
use fmi2::{api, Slave};
use srspm_fmus::{StewartPlatform, StewartPlatformPlant};
use std::ffi::CString;
use std::hint::black_box;
use std::time::Instant;

unsafe extern "C" fn silent(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    _: fmi2String,
) {
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// An ME instance in continuous-time mode, with `period` as control.sample_period if it has one.
fn instance<S: Slave>(period: Option<f64>) -> fmi2Component {
    let plain: fmi2CallbackLoggerFixed = silent;
    let cb = fmi2CallbackFunctions {
        // SAFETY: no variadic argument is ever passed (the layer escapes `%`).
        logger: unsafe { fixed_logger(plain) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let (name, guid) = (
        CString::new("bench").unwrap(),
        CString::new(S::GUID).unwrap(),
    );
    // SAFETY: valid strings, callbacks and a live instance throughout.
    unsafe {
        let c = api::instantiate::<S>(
            name.as_ptr(),
            fmi2ModelExchange,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        api::setup_experiment::<S>(c, 0, 0.0, 0.0, 0, 0.0);
        if let Some(p) = period {
            let vr = S::variables()
                .iter()
                .position(|v| v.name == "control.sample_period")
                .unwrap() as u32;
            api::set_real::<S>(c, &vr, 1, &p);
        }
        api::enter_initialization_mode::<S>(c);
        assert!(api::exit_initialization_mode::<S>(c) <= fmi2Warning);
        assert_eq!(api::enter_continuous_time_mode::<S>(c), fmi2OK);
        c
    }
}

/// Median seconds of fmi2GetDerivatives after a fresh fmi2SetContinuousStates, of the pair, and of
/// one directional-derivative column, over `n` calls.
fn measure<S: Slave>(label: &str, period: Option<f64>, n: usize) {
    let c = instance::<S>(period);
    let mut x = [0.0; 12];
    let mut dx = [0.0; 12];
    // SAFETY: `c` is live; the arrays hold 12 values.
    unsafe { api::get_continuous_states::<S>(c, x.as_mut_ptr(), 12) };
    let states = [x, {
        let mut y = x;
        y[6] += 1e-3;
        y[9] -= 2e-3;
        y
    }];
    let (mut get, mut pair, mut column) =
        (Vec::with_capacity(n), Vec::with_capacity(n), Vec::new());
    for k in 0..n {
        let y = &states[k % 2];
        // SAFETY: as above.
        unsafe {
            let t0 = Instant::now();
            assert_eq!(api::set_continuous_states::<S>(c, y.as_ptr(), 12), fmi2OK);
            let t1 = Instant::now();
            assert_eq!(api::get_derivatives::<S>(c, dx.as_mut_ptr(), 12), fmi2OK);
            let t2 = Instant::now();
            black_box(&dx);
            get.push((t2 - t1).as_secs_f64());
            pair.push((t2 - t0).as_secs_f64());
        }
    }
    let unknown: Vec<u32> = (0..S::variables().len() as u32)
        .filter(|&i| S::variables()[i as usize].derivative.is_some())
        .collect();
    let known = S::variables()
        .iter()
        .position(|v| v.name == "pose.c1")
        .unwrap() as u32;
    for _ in 0..n / 100 {
        let t0 = Instant::now();
        // SAFETY: 12 unknowns, one known, room for 12 answers.
        let st = unsafe {
            api::get_directional_derivative::<S>(
                c,
                unknown.as_ptr(),
                12,
                &known,
                1,
                &1.0,
                dx.as_mut_ptr(),
            )
        };
        assert_eq!(st, fmi2OK);
        column.push(t0.elapsed().as_secs_f64());
    }
    println!(
        "{label:<34} fmi2GetDerivatives {:>7.3} us   set + get {:>7.3} us   one directional column {:>7.2} us",
        1e6 * median(get),
        1e6 * median(pair),
        1e6 * median(column)
    );
    // SAFETY: live instance, freed once.
    unsafe { api::free_instance::<S>(c) };
}

fn main() {
    let n = 200_000;
    measure::<StewartPlatform>("StewartPlatform (continuous law)", None, n);
    measure::<StewartPlatform>("StewartPlatform (sampled 1 ms)", Some(1e-3), n);
    measure::<StewartPlatformPlant>("StewartPlatformPlant", None, n);
}
