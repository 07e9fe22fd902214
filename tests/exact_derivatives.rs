//! The exact directional derivatives of Model Exchange (one pass of the reduced right-hand side in
//! dual numbers) against a Richardson-extrapolated central difference of ẏ (O(h⁶)), column by column,
//! for the closed loop in every mode, saturated, sampled and carrying a payload under a wrench, and for
//! the plant under leg forces; and the controller's exact dF/dt against a central difference.

use nalgebra::Vector6;
use srspm::control::{Control, Controller, Mode};
use srspm::payload::Payload;
use srspm::sim::{ClosedLoop, Input, InputChange, OpenLoop, Params, PlantParams, SimError};

/// D(0) of s ↦ f(s) by central differences at h, h/2, h/4, extrapolated twice (error O(h⁶)).
fn richardson(f: &dyn Fn(f64) -> Vec<f64>, h: f64) -> Vec<f64> {
    let central = |h: f64| -> Vec<f64> {
        let (p, m) = (f(h), f(-h));
        p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect()
    };
    let (d1, d2, d4) = (central(h), central(h / 2.0), central(h / 4.0));
    (0..d1.len())
        .map(|i| {
            let r1 = (4.0 * d2[i] - d1[i]) / 3.0;
            let r2 = (4.0 * d4[i] - d2[i]) / 3.0;
            (16.0 * r2 - r1) / 15.0
        })
        .collect()
}

/// The state the columns are taken at: off the path at t = 0.4 s, and moving.
fn state(params: &Params) -> Vec<f64> {
    let r = params.trajectory.at(0.4);
    let offset = [
        0.004, -0.003, 0.005, 0.01, -0.02, 0.015, 0.05, -0.04, 0.03, 0.2, -0.1, 0.15,
    ];
    r.x.iter()
        .chain(r.x_dot.iter())
        .zip(offset)
        .map(|(a, b)| a + b)
        .collect()
}

/// The largest |exact − difference| over every column, relative to the column's largest entry, or to
/// 1e-6 of the whole matrix's for a column that is zero but for rounding.
fn worst(
    exact: &dyn Fn(usize) -> Vec<f64>,
    at: &dyn Fn(usize, f64) -> Vec<f64>,
    columns: usize,
) -> f64 {
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let pairs: Vec<(Vec<f64>, Vec<f64>)> = (0..columns)
        .map(|j| (exact(j), richardson(&|s| at(j, s), 1e-3)))
        .collect();
    let whole = pairs.iter().fold(0.0f64, |a, (e, _)| a.max(amax(e)));
    assert!(whole > 0.0, "a zero matrix tests nothing");
    let mut worst = 0.0f64;
    for (e, fd) in &pairs {
        let scale = amax(e).max(1e-6 * whole);
        for (a, b) in e.iter().zip(fd) {
            worst = worst.max((a - b).abs() / scale);
        }
    }
    worst
}

fn closed_loop_agreement(params: Params) -> f64 {
    let y = state(&params);
    let mut lp = ClosedLoop::new(params).unwrap();
    lp.set_state(0.4, &y).unwrap();
    let base = lp.clone();
    let exact = |j: usize| base.directional(&unit(j), &InputChange::default()).unwrap();
    let at = |j: usize, s: f64| {
        let mut l = base.clone();
        let mut z = y.clone();
        z[j] += s;
        l.set_state(0.4, &z).unwrap();
        l.derivative().unwrap()
    };
    worst(&exact, &at, 12)
}

fn unit(j: usize) -> Vec<f64> {
    (0..12).map(|i| f64::from(u8::from(i == j))).collect()
}

fn with(f: impl FnOnce(&mut Params)) -> Params {
    let mut p = Params::default();
    f(&mut p);
    p
}

fn carrying(p: &mut Params) {
    p.mechanism.mass.payload = Payload {
        mass: 12.0,
        com: nalgebra::Vector3::new(0.05, -0.02, 0.3),
        inertia: [0.8, 0.9, 0.5, 0.05, -0.03, 0.02],
    };
    p.mechanism.wrench = Vector6::new(30.0, -20.0, -50.0, 4.0, -3.0, 6.0);
}

/// Within 1e-8 of each column's scale (the difference's own error is about 1e-10 here).
const AGREEMENT: f64 = 1e-8;

#[test]
fn closed_loop_derivatives_are_exact_in_every_mode() {
    for mode in [Mode::Actuated, Mode::Eq17, Mode::MinNorm] {
        for limit in [0.0, 500.0] {
            let params = with(|p| {
                p.control.mode = mode;
                p.control.force_limit = limit;
            });
            let w = closed_loop_agreement(params);
            println!("mode {mode:?}, force limit {limit} N: exact vs difference {w:.1e} of scale");
            assert!(w < AGREEMENT, "{mode:?}, limit {limit}: {w:e}");
        }
    }
}

#[test]
fn sampled_and_loaded_loops_are_exact_too() {
    let cases = [
        ("sampled at 1 ms", with(|p| p.control.sample_period = 1e-3)),
        ("payload and wrench", with(carrying)),
        (
            "payload, wrench, min-norm",
            with(|p| {
                carrying(p);
                p.control.mode = Mode::MinNorm;
            }),
        ),
    ];
    for (what, params) in cases {
        let w = closed_loop_agreement(params);
        println!("{what}: exact vs difference {w:.1e} of scale");
        assert!(w < AGREEMENT, "{what}: {w:e}");
    }
}

#[test]
fn plant_derivatives_are_exact_in_states_and_forces() {
    let f = Vector6::new(900.0, 40.0, 170.0, -140.0, 800.0, -970.0);
    for loaded in [false, true] {
        let mut params = Params::default();
        if loaded {
            carrying(&mut params);
        }
        let y = state(&params);
        let pp = PlantParams {
            mechanism: params.mechanism.clone(),
            ..PlantParams::default()
        };
        let mut plant = OpenLoop::new(pp).unwrap();
        plant.set_state(0.4, &y).unwrap();
        plant.set_leg_forces(&f).unwrap();
        let base = plant;
        // Columns 0..12: the states; 12..18: the six leg forces; 18..24: the wrench.
        let exact = |j: usize| {
            if j < 12 {
                base.directional(&unit(j), &InputChange::default())
            } else if j < 18 {
                base.directional(&[0.0; 12], &InputChange::forces(&Vector6::ith(j - 12, 1.0)))
            } else {
                let wrench = Vector6::ith(j - 18, 1.0);
                base.directional(
                    &[0.0; 12],
                    &InputChange {
                        wrench,
                        ..Default::default()
                    },
                )
            }
            .unwrap()
        };
        let at = |j: usize, s: f64| {
            let mut p = base.clone();
            if j < 12 {
                let mut z = y.clone();
                z[j] += s;
                p.set_state(0.4, &z).unwrap();
                return p.derivative().unwrap();
            }
            // 1e3 N per unit of s: ẏ is affine in the forces and the wrench.
            if j < 18 {
                p.set_leg_forces(&(f + Vector6::ith(j - 12, 1e3 * s)))
            } else {
                let w = p.params().mechanism.wrench + Vector6::ith(j - 18, 1e3 * s);
                p.set_wrench(&w)
            }
            .unwrap();
            p.derivative().unwrap().iter().map(|v| v / 1e3).collect()
        };
        let w = worst(&exact, &at, 24);
        println!("plant (payload: {loaded}): exact vs difference {w:.1e} of scale");
        assert!(w < AGREEMENT, "plant, payload {loaded}: {w:e}");
    }
}

/// The loop following an external target, under a wrench it feeds forward or not: every state column,
/// and the 18 target and 6 wrench columns, against the difference of ẏ under changed inputs.
#[test]
fn target_and_wrench_columns_are_exact() {
    for feedforward in [true, false] {
        let mut params = with(carrying);
        params.control.wrench_feedforward = feedforward;
        let r0 = params.trajectory.at(0.4);
        params.trajectory.target = Some(Input::held(params.trajectory.start));
        let y = state(&params);
        let mut lp = ClosedLoop::new(params).unwrap();
        lp.set_state(0.4, &y).unwrap();
        let target = [r0.x, r0.x_dot * 1.1, r0.x_ddot * 0.9];
        lp.set_target(&target[0], &target[1], &target[2]).unwrap();
        let base = lp;
        let change = |j: usize| {
            let mut c = InputChange::default();
            match j {
                12..30 => c.target[(j - 12) / 6][(j - 12) % 6] = 1.0,
                _ => c.wrench[j - 30] = 1.0,
            }
            c
        };
        let exact = |j: usize| {
            if j < 12 {
                base.directional(&unit(j), &InputChange::default())
            } else {
                base.directional(&[0.0; 12], &change(j))
            }
            .unwrap()
        };
        let at = |j: usize, s: f64| {
            let mut l = base.clone();
            if j < 12 {
                let mut z = y.clone();
                z[j] += s;
                l.set_state(0.4, &z).unwrap();
                return l.derivative().unwrap();
            }
            // Steps of 1 (m, rad, m/s, …) and 1e3 N per unit of s.
            let c = change(j);
            let k = if j < 30 { 1.0 } else { 1e3 };
            let t: Vec<Vector6<f64>> = (0..3).map(|i| target[i] + c.target[i] * (k * s)).collect();
            let w = l.params().mechanism.wrench + c.wrench * (k * s);
            l.set_wrench(&w).unwrap();
            l.set_target(&t[0], &t[1], &t[2]).unwrap();
            l.derivative().unwrap().iter().map(|v| v / k).collect()
        };
        let w = worst(&exact, &at, 36);
        println!(
            "target and wrench (feedforward: {feedforward}): exact vs difference {w:.1e} of scale"
        );
        assert!(w < AGREEMENT, "feedforward {feedforward}: {w:e}");
        // Fed forward, the computed torque cancels the wrench: ẍ does not depend on it.
        let amax = |j: usize| exact(j).iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let by_wrench = (30..36).map(amax).fold(0.0, f64::max);
        let by_target = (12..30).map(amax).fold(0.0, f64::max);
        assert_eq!(
            by_wrench < 1e-12 * by_target,
            feedforward,
            "{by_wrench:e} vs {by_target:e}"
        );
    }
}

/// dF/dt along a measured motion, against the fourth-order central difference of F along
/// (t + s, x + s ẋ_m, ẋ + s ẍ_m), in each mode, with and without saturation.
#[test]
fn forces_rate_is_the_time_derivative_of_the_forces() {
    let p = Params::default();
    let y = state(&p);
    let x = Vector6::from_column_slice(&y[..6]);
    let x_dot = Vector6::from_column_slice(&y[6..]);
    let d_x = x_dot + Vector6::new(0.01, 0.0, -0.02, 0.03, 0.0, 0.01);
    let d_x_dot = Vector6::new(0.3, -0.2, 0.5, 1.0, -0.7, 0.4);
    for mode in [Mode::Actuated, Mode::Eq17, Mode::MinNorm] {
        let controller = |force_limit: f64| {
            let control = Control {
                mode,
                force_limit,
                ..Control::default()
            };
            Controller::new(p.mechanism.clone(), p.trajectory, control).unwrap()
        };
        // Unlimited, then with a limit that the largest of the six forces passes.
        let free = controller(0.0).forces(0.4, &x, &x_dot).unwrap();
        for limit in [0.0, 0.8 * free.fixed_rows::<6>(0).amax()] {
            let c = controller(limit);
            let (f, rate) = c.forces_rate(0.4, &x, &x_dot, &d_x, &d_x_dot).unwrap();
            let at = |s: f64| -> Result<Vector6<f64>, SimError> {
                let f = c.forces(0.4 + s, &(x + d_x * s), &(x_dot + d_x_dot * s))?;
                Ok(f.fixed_rows::<6>(0).into())
            };
            let f0 = at(0.0).unwrap();
            assert!(
                (f - f0).amax() <= 1e-12 * f0.amax(),
                "{mode:?}: F {f} vs {f0}"
            );
            let h = 1e-4;
            let fd = (-at(2.0 * h).unwrap() + 8.0 * at(h).unwrap() - 8.0 * at(-h).unwrap()
                + at(-2.0 * h).unwrap())
                / (12.0 * h);
            let scale = fd.amax();
            let w = (rate - fd).amax() / scale;
            println!(
                "forces_rate, mode {mode:?}, limit {limit} N: {w:.1e} of scale {scale:.3e} N/s"
            );
            assert!(w < 1e-7, "{mode:?}, limit {limit}: dF/dt {rate} vs {fd}");
            if limit > 0.0 {
                let saturated: Vec<usize> = (0..6).filter(|&i| f[i].abs() == limit).collect();
                assert!(!saturated.is_empty() && saturated.len() < 6, "{f}");
                for i in saturated {
                    assert_eq!(rate[i], 0.0, "a saturated force is constant");
                }
            }
        }
    }
}
