//! The master's time is the truth (FMI 2.0.5 §4.2.2): a master that adds up its steps and
//! shortens the last one to land on t_f (as the FMI Compliance Checker does) reads at t_f the same
//! outputs as a master that steps at n·h. The path's acceleration jumps at t_f, so a step that
//! ended even 1e-16 s short would read the forces from before the jump.
// The unsafe blocks are calls of the FMI functions with valid arguments.
#![allow(clippy::undocumented_unsafe_blocks)]

use fmi2::types::*;
use fmi2::{api, Causality, Slave};
use srspm_fmus::StewartPlatform;
use std::ffi::CString;

unsafe extern "C" fn fail_on_error(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    status: fmi2Status,
    _: fmi2String,
    message: fmi2String,
) {
    let text = unsafe { std::ffi::CStr::from_ptr(message) }.to_string_lossy();
    assert!(status < fmi2Error, "{text}");
}

fn instance() -> fmi2Component {
    let plain: fmi2CallbackLoggerFixed = fail_on_error;
    let cb = fmi2CallbackFunctions {
        // No variadic argument is ever passed (the layer escapes `%`).
        logger: unsafe { fixed_logger(plain) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let name = CString::new("master_time").unwrap();
    let guid = CString::new(StewartPlatform::GUID).unwrap();
    let c = unsafe {
        api::instantiate::<StewartPlatform>(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(
            api::setup_experiment::<StewartPlatform>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(api::enter_initialization_mode::<StewartPlatform>(c), fmi2OK);
        assert!(api::exit_initialization_mode::<StewartPlatform>(c) <= fmi2Warning);
    }
    c
}

/// Every output and the FMU's last successful time, after stepping through `points` (each
/// step from one point to the next).
fn run(points: &[f64]) -> (f64, Vec<(&'static str, f64)>) {
    let c = instance();
    for w in points.windows(2) {
        let st = unsafe { api::do_step::<StewartPlatform>(c, w[0], w[1] - w[0], fmi2True) };
        assert!(st <= fmi2Warning, "step from {}", w[0]);
    }
    let mut t = f64::NAN;
    unsafe {
        let st = api::get_real_status::<StewartPlatform>(c, fmi2LastSuccessfulTime, &mut t);
        assert_eq!(st, fmi2OK);
    }
    let outputs = StewartPlatform::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, v)| {
            let mut x = f64::NAN;
            let vr = [u32::try_from(vr).unwrap()];
            let st = unsafe { api::get_real::<StewartPlatform>(c, vr.as_ptr(), 1, &mut x) };
            assert_eq!(st, fmi2OK);
            (v.name, x)
        })
        .collect();
    unsafe { api::free_instance::<StewartPlatform>(c) };
    (t, outputs)
}

#[test]
fn an_adding_master_with_a_shortened_last_step_reads_the_outputs_of_an_n_h_master() {
    let e = StewartPlatform::DEFAULT_EXPERIMENT;
    let (h, t_f) = (e.step, e.stop);
    let n = ((t_f - e.start) / h).round() as u32;
    let exact: Vec<f64> = (0..=n).map(|k| e.start + f64::from(k) * h).collect();
    let mut adding = vec![e.start];
    let mut t = e.start;
    while t_f - t > 0.5 * h {
        let step = h.min(t_f - t);
        t += step;
        adding.push(t);
    }
    // Shorten (or lengthen) the last step so that it lands on t_f exactly.
    *adding.last_mut().unwrap() = t_f;
    assert_eq!(adding.len(), exact.len());
    let drifted = adding.iter().zip(&exact).filter(|(a, b)| a != b).count();
    assert!(
        drifted > 100,
        "the sums must drift (else this test shows nothing)"
    );

    let (t_exact, exact) = run(&exact);
    let (t_adding, adding) = run(&adding);
    assert_eq!(t_exact, t_f);
    assert_eq!(t_adding, t_f);
    for ((name, a), (_, b)) in adding.iter().zip(&exact) {
        // pose_acc.* (and the cues made of them) come from a solve with forces of 1e3 N: where they
        // are near zero their rounding is ~1e-14, so their floor is their own scale (1 m/s²) times 1e-3.
        let from_acc = ["pose_acc", "platform.alpha", "mrp.specific_force"];
        let floor = if from_acc.iter().any(|p| name.starts_with(p)) {
            1e-3
        } else {
            1e-6
        };
        let scale = a.abs().max(b.abs()).max(floor);
        assert!(
            (a - b).abs() <= 1e-9 * scale,
            "{name} at t_f: adding master {a}, n·h master {b}"
        );
    }
}
