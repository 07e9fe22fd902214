//! Model Exchange of StewartPlatform and StewartPlatformPlant through the C API: the exact directional
//! derivatives against central differences of fmi2GetDerivatives, the continuous states against the
//! table's `pose.*`/`pose_rate.*`, and the paper's formulation refused with its reason.
// The unsafe blocks are calls of the FMI functions with the arguments the test means to pass.
#![allow(clippy::undocumented_unsafe_blocks)]

use fmi2::types::*;
use fmi2::{api, Causality, Slave};
use srspm_fmus::{StewartPlatform, StewartPlatformPlant};
use std::ffi::{CStr, CString};
use std::sync::Mutex;

static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn record(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    message: fmi2String,
) {
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push(text);
}

fn vr<S: Slave>(name: &str) -> u32 {
    let i = S::variables().iter().position(|v| v.name == name);
    u32::try_from(i.unwrap_or_else(|| panic!("no {name}"))).unwrap()
}

/// A fresh fmi2ModelExchange instance of `S`, logging to `LOG`.
fn instantiated<S: Slave>() -> fmi2Component {
    let plain: fmi2CallbackLoggerFixed = record;
    let cb = fmi2CallbackFunctions {
        logger: unsafe { fixed_logger(plain) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let (name, guid) = (CString::new("me").unwrap(), CString::new(S::GUID).unwrap());
    let c = unsafe {
        api::instantiate::<S>(
            name.as_ptr(),
            fmi2ModelExchange,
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

/// An ME instance of `S` with `reals` and `ints` (Integer or Boolean) set, initialized and in
/// continuous-time mode; `None` (and the log) if initialization fails.
fn instance<S: Slave>(
    reals: &[(&str, f64)],
    ints: &[(&str, i32)],
) -> Result<fmi2Component, String> {
    let c = instantiated::<S>();
    unsafe {
        assert_eq!(api::setup_experiment::<S>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        for (n, v) in reals {
            assert_eq!(api::set_real::<S>(c, &vr::<S>(n), 1, v), fmi2OK, "{n}");
        }
        for (n, v) in ints {
            let r = vr::<S>(n);
            let status = match S::variables()[r as usize].access {
                fmi2::Access::Boolean { .. } => api::set_boolean::<S>(c, &r, 1, v),
                _ => api::set_integer::<S>(c, &r, 1, v),
            };
            assert_eq!(status, fmi2OK, "{n}");
        }
        assert_eq!(api::enter_initialization_mode::<S>(c), fmi2OK);
        if api::exit_initialization_mode::<S>(c) > fmi2Warning {
            api::free_instance::<S>(c);
            return Err(LOG.lock().unwrap().join("\n"));
        }
        assert_eq!(api::enter_continuous_time_mode::<S>(c), fmi2OK);
    }
    Ok(c)
}

fn derivatives<S: Slave>(c: fmi2Component, x: &[f64]) -> Vec<f64> {
    let mut dx = vec![0.0; 12];
    unsafe {
        assert_eq!(api::set_continuous_states::<S>(c, x.as_ptr(), 12), fmi2OK);
        assert_eq!(api::get_derivatives::<S>(c, dx.as_mut_ptr(), 12), fmi2OK);
    }
    dx
}

fn names(prefix: &str) -> Vec<String> {
    ["x", "y", "z", "c1", "c2", "c3"]
        .iter()
        .map(|c| format!("{prefix}.{c}"))
        .collect()
}

/// Column j of ∂ẏ/∂(known) by fmi2GetDirectionalDerivative (exact: dual numbers) against central
/// differences of fmi2GetDerivatives with the step `h`: the fourth-order one,
/// (−f(2h) + 8 f(h) − 8 f(−h) + f(−2h)) / 12h, to 1e-6 of the column's largest entry (the issue's
/// figure); and a Richardson extrapolation of the second-order one at 10h, 5h, 2.5h (error O(h⁶),
/// the larger steps for less rounding), whose distance from the exact column, relative to its scale,
/// is returned.
fn check_column<S: Slave>(
    c: fmi2Component,
    known: u32,
    h: f64,
    perturb: &dyn Fn(f64) -> Vec<f64>,
) -> f64 {
    let unknowns: Vec<u32> = names("pose_rate")
        .iter()
        .chain(&names("pose_acc"))
        .map(|n| vr::<S>(n))
        .collect();
    let mut exact = vec![0.0; 12];
    let st = unsafe {
        api::get_directional_derivative::<S>(
            c,
            unknowns.as_ptr(),
            12,
            &known,
            1,
            &1.0,
            exact.as_mut_ptr(),
        )
    };
    assert_eq!(st, fmi2OK, "{:?}", LOG.lock().unwrap());
    let (p2, p1, m1, m2) = (perturb(2.0 * h), perturb(h), perturb(-h), perturb(-2.0 * h));
    let central = |h: f64| -> Vec<f64> {
        let (p, m) = (perturb(h), perturb(-h));
        (0..12).map(|i| (p[i] - m[i]) / (2.0 * h)).collect()
    };
    let (d1, d2, d4) = (central(10.0 * h), central(5.0 * h), central(2.5 * h));
    perturb(0.0);
    let fd: Vec<f64> = (0..12)
        .map(|i| (-p2[i] + 8.0 * p1[i] - 8.0 * m1[i] + m2[i]) / (12.0 * h))
        .collect();
    let high: Vec<f64> = (0..12)
        .map(|i| {
            let (r1, r2) = ((4.0 * d2[i] - d1[i]) / 3.0, (4.0 * d4[i] - d2[i]) / 3.0);
            (16.0 * r2 - r1) / 15.0
        })
        .collect();
    let scale = fd.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let name = &S::variables()[known as usize].name;
    assert!(scale > 0.0, "{name}: a zero column tests nothing");
    let mut closeness = 0.0f64;
    for i in 0..12 {
        assert!(
            (exact[i] - fd[i]).abs() <= 1e-6 * scale,
            "∂ẏ[{i}]/∂{name}: {} vs central differences {} (column scale {scale})",
            exact[i],
            fd[i]
        );
        closeness = closeness.max((exact[i] - high[i]).abs() / scale);
    }
    closeness
}

/// Every state column at a state off the path and moving, and the column of each input (name, value,
/// step) given; the
/// largest distance of an exact column from the high-order difference (relative to its scale), which
/// must be below 1e-9 (the difference's own error; about 1e-11 is measured) and is printed.
fn check_jacobian<S: Slave>(c: fmi2Component, inputs: &[(&str, f64, f64)]) {
    let mut x = vec![0.0; 12];
    unsafe { api::get_continuous_states::<S>(c, x.as_mut_ptr(), 12) };
    let offset = [
        0.004, -0.003, 0.005, 0.01, -0.02, 0.015, 0.05, -0.04, 0.03, 0.2, -0.1, 0.15,
    ];
    let y: Vec<f64> = x.iter().zip(offset).map(|(a, b)| a + b).collect();
    derivatives::<S>(c, &y);
    let states: Vec<String> = names("pose")
        .into_iter()
        .chain(names("pose_rate"))
        .collect();
    let mut closeness = 0.0f64;
    for (j, name) in states.iter().enumerate() {
        let d = check_column::<S>(c, vr::<S>(name), 1e-4, &|h| {
            let mut z = y.clone();
            z[j] += h;
            derivatives::<S>(c, &z)
        });
        closeness = closeness.max(d);
    }
    for &(name, f, step) in inputs {
        let d = check_column::<S>(c, vr::<S>(name), step, &|h| {
            unsafe { api::set_real::<S>(c, &vr::<S>(name), 1, &(f + h)) };
            derivatives::<S>(c, &y)
        });
        closeness = closeness.max(d);
    }
    println!(
        "{}: exact directional derivatives within {closeness:.1e} of a Richardson-extrapolated \
         difference (relative to each column's scale)",
        S::MODEL_IDENTIFIER
    );
    assert!(closeness < 1e-9, "{closeness:e}");
}

#[test]
fn platform_directional_derivatives_match_central_differences() {
    let c = instance::<StewartPlatform>(&[], &[]).unwrap();
    check_jacobian::<StewartPlatform>(c, &[]);
    unsafe { api::free_instance::<StewartPlatform>(c) };
}

/// Following the target inputs under a wrench it does not feed forward: the target's and the
/// wrench's columns too (a wrench fed forward cancels: its columns are zero).
#[test]
fn platform_input_columns_match_central_differences() {
    let inputs = [
        ("target.x", 0.36, 1e-4),
        ("target.c2", 0.35, 1e-4),
        ("target_rate.z", 0.02, 1e-4),
        ("target_rate.c1", -0.05, 1e-4),
        ("target_acc.y", 0.3, 1e-3),
        ("target_acc.c3", -0.4, 1e-3),
        ("payload.force.x", 30.0, 10.0),
        ("payload.moment.z", -6.0, 10.0),
    ];
    let start = [0.3520, 0.7040, 1.7040, 0.2056, 0.3408, 0.5760];
    let mut reals: Vec<(String, f64)> = names("target").into_iter().zip(start).collect();
    reals.extend(inputs.iter().map(|&(n, v, _)| (n.to_string(), v)));
    let reals: Vec<(&str, f64)> = reals.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let c = instance::<StewartPlatform>(
        &reals,
        &[("trajectory.source", 2), ("control.wrench_feedforward", 0)],
    )
    .unwrap();
    check_jacobian::<StewartPlatform>(c, &inputs);
    unsafe { api::free_instance::<StewartPlatform>(c) };
}

#[test]
fn plant_directional_derivatives_match_central_differences() {
    let inputs = [
        ("force[1]", 900.0, 10.0),
        ("force[2]", 40.0, 10.0),
        ("force[3]", 170.0, 10.0),
        ("force[4]", -140.0, 10.0),
        ("force[5]", 800.0, 10.0),
        ("force[6]", -970.0, 10.0),
        ("payload.force.y", -20.0, 10.0),
        ("payload.moment.x", 4.0, 10.0),
    ];
    let reals: Vec<(&str, f64)> = inputs.iter().map(|&(n, v, _)| (n, v)).collect();
    let c = instance::<StewartPlatformPlant>(&reals, &[]).unwrap();
    check_jacobian::<StewartPlatformPlant>(c, &inputs);
    unsafe { api::free_instance::<StewartPlatformPlant>(c) };
}

#[test]
fn the_continuous_states_are_the_pose_and_its_rate() {
    let c = instance::<StewartPlatformPlant>(
        &[("initial.rate.z", 0.1), ("initial.rate.c2", -0.2)],
        &[],
    )
    .unwrap();
    let mut x = vec![0.0; 12];
    unsafe { api::get_continuous_states::<StewartPlatformPlant>(c, x.as_mut_ptr(), 12) };
    let table: Vec<f64> = names("pose")
        .iter()
        .chain(&names("pose_rate"))
        .map(|n| {
            let mut v = f64::NAN;
            unsafe {
                api::get_real::<StewartPlatformPlant>(c, &vr::<StewartPlatformPlant>(n), 1, &mut v)
            };
            v
        })
        .collect();
    assert_eq!(x, table);
    assert_eq!((x[2], x[8], x[10]), (1.704, 0.1, -0.2));
    // The derivatives' first half is the rate; the outputs pose_acc.* are the second half.
    let dx = derivatives::<StewartPlatformPlant>(c, &x);
    assert_eq!(dx[..6], x[6..]);
    let mut acc = f64::NAN;
    unsafe {
        api::get_real::<StewartPlatformPlant>(
            c,
            &vr::<StewartPlatformPlant>("pose_acc.z"),
            1,
            &mut acc,
        )
    };
    assert_eq!(acc, dx[8]);
    unsafe { api::free_instance::<StewartPlatformPlant>(c) };
}

#[test]
fn the_papers_formulation_is_refused_in_model_exchange() {
    let e = instance::<StewartPlatform>(&[], &[("model.formulation", 2)]).unwrap_err();
    assert!(
        e.contains("cannot project") && e.contains("model.formulation = 1"),
        "{e}"
    );
    let e = instance::<StewartPlatformPlant>(&[], &[("model.formulation", 2)]).unwrap_err();
    assert!(e.contains("cannot project"), "{e}");
    // The outputs that are states are continuous Real outputs.
    for v in StewartPlatform::variables()
        .iter()
        .filter(|v| v.derivative.is_some())
    {
        assert_eq!(v.causality, Causality::Output);
    }
}

/// fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives are Co-Simulation functions: an ME
/// instance of the plant (which claims both in Co-Simulation) refuses them in instantiated, a state
/// both machines share.
#[test]
fn the_derivative_functions_are_refused_in_model_exchange() {
    type P = StewartPlatformPlant;
    let c = instantiated::<P>();
    let (force, order, value) = (vr::<P>("force[1]"), 1, 1.0);
    assert_eq!(
        unsafe { api::set_real_input_derivatives::<P>(c, &force, 1, &order, &value) },
        fmi2Error
    );
    let says = |f: &str| {
        LOG.lock().unwrap().iter().any(|m| {
            m == &format!("{f}: a Co-Simulation function, and this instance is fmi2ModelExchange")
        })
    };
    assert!(says("fmi2SetRealInputDerivatives"));
    unsafe { api::free_instance::<P>(c) };
}

/// Sampled control: an importer that sets a time past sample instants (stepping over their events)
/// gets one sample at its next event mode, and a next time event after the current time; a state
/// serialized there restores. Past 2^52 periods fmi2SetTime is refused, naming the parameter.
#[test]
fn the_next_time_event_is_always_after_the_current_time() {
    type S = StewartPlatform;
    let period = 1e-3;
    let c = instance::<S>(&[("control.sample_period", period)], &[]).unwrap();
    let mut info = fmi2EventInfo::default();
    for t in [0.0105, 0.0105, 0.25, 0.2505, 3.0] {
        unsafe {
            assert_eq!(api::set_time::<S>(c, t), fmi2OK);
            assert_eq!(api::enter_event_mode::<S>(c), fmi2OK);
            assert_eq!(api::new_discrete_states::<S>(c, &mut info), fmi2OK);
            assert_eq!(api::enter_continuous_time_mode::<S>(c), fmi2OK);
        }
        assert_eq!(info.nextEventTimeDefined, fmi2True);
        let next = info.nextEventTime;
        assert!(
            next > t && next <= t + period * (1.0 + 1e-9),
            "t = {t}: next {next}"
        );
        assert_eq!(
            (next / period).round() * period,
            next,
            "t = {t}: next {next} is k·T_s"
        );
        // The state here serializes and restores.
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0usize;
        unsafe {
            assert_eq!(api::get_fmu_state::<S>(c, &mut st), fmi2OK);
            assert_eq!(
                api::serialized_fmu_state_size::<S>(c, st, &mut size),
                fmi2OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                api::serialize_fmu_state::<S>(c, st, bytes.as_mut_ptr().cast(), size),
                fmi2OK
            );
            let mut back: fmi2FMUstate = std::ptr::null_mut();
            let status = api::deserialize_fmu_state::<S>(c, bytes.as_ptr().cast(), size, &mut back);
            assert_eq!(status, fmi2OK, "t = {t}: {:?}", LOG.lock().unwrap().last());
            api::free_fmu_state::<S>(c, &mut back);
            api::free_fmu_state::<S>(c, &mut st);
        }
    }
    LOG.lock().unwrap().clear();
    assert_eq!(unsafe { api::set_time::<S>(c, 1e20) }, fmi2Error);
    let log = LOG.lock().unwrap().join("\n");
    assert!(log.contains("control.sample_period"), "{log}");
    unsafe { api::free_instance::<S>(c) };
}

/// The Real outputs of `S`, by value reference.
fn real_outputs<S: Slave>() -> Vec<u32> {
    (0..S::variables().len() as u32)
        .filter(|&r| {
            let v = &S::variables()[r as usize];
            v.causality == Causality::Output && matches!(v.access, fmi2::Access::Real { .. })
        })
        .collect()
}

fn outputs_now<S: Slave>(c: fmi2Component, vrs: &[u32]) -> Vec<f64> {
    let mut y = vec![0.0; vrs.len()];
    let st = unsafe { api::get_real::<S>(c, vrs.as_ptr(), vrs.len(), y.as_mut_ptr()) };
    assert_eq!(st, fmi2OK, "{:?}", LOG.lock().unwrap().last());
    y
}

/// ∂y/∂(known) of every Real output by fmi2GetDirectionalDerivative (exact: dual numbers) against
/// central differences of fmi2GetReal at 4h, 2h, h extrapolated twice (Richardson, O(h⁶)), each
/// within 1e-6 of max(1, |exact|). `perturb(e)` moves the known by e (and back with 0).
fn check_output_column<S: Slave>(c: fmi2Component, known: u32, h: f64, perturb: &dyn Fn(f64)) {
    let vrs = real_outputs::<S>();
    let mut exact = vec![0.0; vrs.len()];
    let st = unsafe {
        api::get_directional_derivative::<S>(
            c,
            vrs.as_ptr(),
            vrs.len(),
            &known,
            1,
            &1.0,
            exact.as_mut_ptr(),
        )
    };
    assert_eq!(st, fmi2OK, "{:?}", LOG.lock().unwrap().last());
    let central = |h: f64| -> Vec<f64> {
        perturb(h);
        let p = outputs_now::<S>(c, &vrs);
        perturb(-h);
        let m = outputs_now::<S>(c, &vrs);
        perturb(0.0);
        p.iter().zip(&m).map(|(p, m)| (p - m) / (2.0 * h)).collect()
    };
    let (d1, d2, d4) = (central(4.0 * h), central(2.0 * h), central(h));
    for (k, &vr) in vrs.iter().enumerate() {
        let r1 = (4.0 * d2[k] - d1[k]) / 3.0;
        let r2 = (4.0 * d4[k] - d2[k]) / 3.0;
        let fd = (16.0 * r2 - r1) / 15.0;
        let name = S::variables()[vr as usize].name;
        let known = S::variables()[known as usize].name;
        assert!(
            (exact[k] - fd).abs() <= 1e-6 * exact[k].abs().max(1.0),
            "d {name} / d {known}: exact {} differences {fd}",
            exact[k]
        );
    }
}

/// Every Real output's directional derivatives along each state and each Real input `inputs`
/// (name, value, step), at a state off the path (so that no distance output sits at its kink 0).
fn check_outputs<S: Slave>(c: fmi2Component, t: f64, inputs: &[(&str, f64, f64)]) {
    let mut x0 = vec![0.0; 12];
    unsafe {
        assert_eq!(api::set_time::<S>(c, t), fmi2OK);
        assert_eq!(
            api::get_continuous_states::<S>(c, x0.as_mut_ptr(), 12),
            fmi2OK
        );
    }
    for (i, x) in x0.iter_mut().enumerate() {
        *x += 1e-3 * (1.0 + i as f64) * if i % 2 == 0 { 1.0 } else { -1.0 };
    }
    let set_states = |x: &[f64]| unsafe {
        assert_eq!(api::set_continuous_states::<S>(c, x.as_ptr(), 12), fmi2OK);
    };
    set_states(&x0);
    let states: Vec<u32> = names("pose")
        .iter()
        .chain(&names("pose_rate"))
        .map(|n| vr::<S>(n))
        .collect();
    for (k, &known) in states.iter().enumerate() {
        let perturb = |e: f64| {
            let mut x = x0.clone();
            x[k] += e;
            set_states(&x);
        };
        check_output_column::<S>(c, known, 1e-4, &perturb);
    }
    for &(name, value, h) in inputs {
        let r = vr::<S>(name);
        let set = |u: f64| unsafe {
            assert_eq!(api::set_real::<S>(c, &r, 1, &u), fmi2OK, "{name} = {u}");
        };
        set(value);
        check_output_column::<S>(c, r, h, &|e| set(value + e));
    }
}

#[test]
fn every_outputs_directional_derivatives_match_central_differences() {
    type P = StewartPlatform;
    let c = instance::<P>(&[], &[]).unwrap();
    let wrench = [
        ("payload.force.x", 30.0, 0.1),
        ("payload.force.z", -50.0, 0.1),
        ("payload.moment.y", 5.0, 0.01),
    ];
    check_outputs::<P>(c, 0.3, &wrench);
    unsafe { api::free_instance::<P>(c) };
    // The paper's inverse dynamics (forces on all 18 coordinates: effort.passive > 0).
    let c = instance::<P>(&[], &[("control.mode", 2)]).unwrap();
    check_outputs::<P>(c, 0.3, &[]);
    unsafe { api::free_instance::<P>(c) };
    type Q = StewartPlatformPlant;
    let c = instance::<Q>(&[], &[]).unwrap();
    let forces: Vec<(String, f64)> = (1..=6)
        .map(|i| (format!("force[{i}]"), 400.0 + 30.0 * f64::from(i)))
        .collect();
    let inputs: Vec<(&str, f64, f64)> = forces
        .iter()
        .map(|(n, v)| (n.as_str(), *v, 0.1))
        .chain(wrench)
        .collect();
    check_outputs::<Q>(c, 0.0, &inputs);
    unsafe { api::free_instance::<Q>(c) };
}

/// The FMI 2.0.5 ME table allows fmi2GetDirectionalDerivative in initializationMode (of the
/// values set there) and terminated too.
#[test]
fn directional_derivatives_are_served_in_initialization_mode_and_terminated() {
    type P = StewartPlatform;
    let c = instantiated::<P>();
    let (unknown, known) = (vr::<P>("leg[1].length"), vr::<P>("pose.z"));
    let ask = |c| {
        let mut v = f64::NAN;
        let st = unsafe {
            api::get_directional_derivative::<P>(c, &unknown, 1, &known, 1, &1.0, &mut v)
        };
        (st, v)
    };
    unsafe {
        assert_eq!(api::setup_experiment::<P>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(api::enter_initialization_mode::<P>(c), fmi2OK);
    }
    let (st, in_init) = ask(c);
    assert_eq!(st, fmi2OK, "{:?}", LOG.lock().unwrap().last());
    // dl₁/dz = u₁·e_z, the z part of leg 1's unit vector: positive for legs that rise to the top.
    assert!(in_init > 0.0 && in_init <= 1.0, "{in_init}");
    unsafe {
        assert!(api::exit_initialization_mode::<P>(c) <= fmi2Warning);
        assert_eq!(api::terminate::<P>(c), fmi2OK);
    }
    assert_eq!(ask(c), (fmi2OK, in_init));
    unsafe { api::free_instance::<P>(c) };
}
