//! The closed loop against independent expectations: tracking, the critically damped closed form,
//! energy balance, the singularity, sampled control and exact continuation.

use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};
use srspm::control::{Control, Mode};
use srspm::integrate::{Dopri5, Tolerance};
use srspm::kinematics::{paper_end, paper_start};
use srspm::params::{MassData, Mechanism, Param};
use srspm::reduced::Dynamics;
use srspm::sim::{ClosedLoop, Formulation, Params, SimError};
use srspm::trajectory::Trajectory;

/// Runs the loop in 1 ms steps to `t_end`, calling `each` after every step.
fn run(params: Params, t_end: f64, mut each: impl FnMut(&ClosedLoop)) -> ClosedLoop {
    let mut lp = ClosedLoop::new(params).unwrap();
    let n = (t_end / 1e-3).round() as usize;
    for k in 1..=n {
        lp.advance(k as f64 * 1e-3).unwrap();
        each(&lp);
    }
    lp
}

fn translating() -> Trajectory {
    Trajectory {
        start: paper_start(),
        end: paper_start() + Vector6::new(0.12, -0.08, 0.1, 0.05, -0.04, 0.06),
        duration: 0.8,
        target: None,
    }
}

#[test]
fn half_way_and_translating_paths_track_to_1e_9() {
    for trajectory in [Params::default().trajectory, translating()] {
        let params = Params {
            trajectory,
            ..Params::default()
        };
        let (mut orientation, mut tops, mut position) = (0.0f64, 0.0f64, 0.0f64);
        run(params, 1.2, |lp| {
            let o = lp.outputs();
            orientation = orientation.max(o.error_orientation);
            position = position.max(o.error_position);
            tops = tops.max(lp.top_joint_error());
        });
        assert!(orientation <= 1e-9, "orientation error {orientation:e} rad");
        assert!(tops <= 1e-9, "top joint error {tops:e} m");
        assert!(position <= 1e-9, "position error {position:e} m");
    }
}

#[test]
fn an_initial_offset_decays_critically_damped() {
    let offset = Vector6::new(0.01, -0.008, 0.005, 0.02, -0.01, 0.015);
    let params = Params {
        initial_offset: offset,
        trajectory: translating(),
        ..Params::default()
    };
    let omega = params.control.kp.sqrt();
    let e0 = -offset;
    let mut worst = 0.0f64;
    run(params, 0.5, |lp| {
        let t = lp.time();
        let o = lp.outputs();
        let e = o.reference - o.pose;
        let expected = (e0 + omega * e0 * t) * (-omega * t).exp();
        worst = worst.max(((e - expected).component_div(&e0)).amax());
    });
    assert!(
        worst <= 1e-6,
        "deviation from the closed form: {worst:e} of e0"
    );
}

/// ẏ of the plant alone under a wrench.
fn plant(
    m: &Mechanism,
    y: &SVector<f64, 12>,
    wrench: impl Fn(&Dynamics) -> Vector6<f64>,
) -> SVector<f64, 12> {
    let x: Vector6<f64> = y.fixed_rows::<6>(0).into();
    let xd: Vector6<f64> = y.fixed_rows::<6>(6).into();
    let d = Dynamics::new(m, &x, &xd);
    let mut out = SVector::<f64, 12>::zeros();
    out.fixed_rows_mut::<6>(0).copy_from(&xd);
    out.fixed_rows_mut::<6>(6)
        .copy_from(&d.acceleration(&wrench(&d)));
    out
}

fn energy(m: &Mechanism, y: &SVector<f64, 12>) -> f64 {
    let x: Vector6<f64> = y.fixed_rows::<6>(0).into();
    let xd: Vector6<f64> = y.fixed_rows::<6>(6).into();
    let d = Dynamics::new(m, &x, &xd);
    d.kinetic_energy() + d.potential_energy(m, &x)
}

#[test]
fn passive_motion_conserves_kinetic_energy() {
    let mass = MassData {
        gravity: 0.0,
        ..Default::default()
    };
    let m = Mechanism::new(Default::default(), mass);
    let mut y = SVector::<f64, 12>::zeros();
    y.fixed_rows_mut::<6>(0).copy_from(&paper_start());
    y.fixed_rows_mut::<6>(6)
        .copy_from(&Vector6::new(0.05, -0.04, 0.03, 0.1, -0.08, 0.12));
    let e0 = energy(&m, &y);
    let mut ode = Dopri5::new(Tolerance {
        rel: 1e-12,
        abs: 1e-12,
    });
    let mut worst = 0.0f64;
    for k in 1..=100 {
        ode.integrate(
            |_, y| Ok::<_, ()>(plant(&m, y, |_| Vector6::zeros())),
            |_, _| Ok(false),
            f64::from(k - 1) * 0.01,
            &mut y,
            f64::from(k) * 0.01,
        )
        .unwrap();
        worst = worst.max((energy(&m, &y) - e0).abs() / e0);
    }
    assert!(worst <= 1e-9, "relative kinetic energy drift {worst:e}");
    assert!(y.fixed_rows::<6>(6).norm() > 0.01, "it moved");
}

/// With gravity and the actuated controller, E(t) − E(0) = ∫ Σ f_i l̇_i dt (the work integral is the 13th state).
#[test]
fn energy_balance_closes_under_actuation() {
    let m = Mechanism::default();
    let control = Control::default();
    let path = translating();
    let forces = |t: f64, d: &Dynamics, y: &SVector<f64, 13>| {
        let x: Vector6<f64> = y.fixed_rows::<6>(0).into();
        let xd: Vector6<f64> = y.fixed_rows::<6>(6).into();
        let r = path.at(t);
        let f = control
            .forces(&m, d, &control.pd((&r.x, &r.x_dot, &r.x_ddot), &x, &xd))
            .unwrap();
        Vector6::from(f.fixed_rows::<6>(0))
    };
    let rhs = |t: f64, y: &SVector<f64, 13>| {
        let x: Vector6<f64> = y.fixed_rows::<6>(0).into();
        let xd: Vector6<f64> = y.fixed_rows::<6>(6).into();
        let d = Dynamics::new(&m, &x, &xd);
        let f = forces(t, &d, y);
        let mut out = SVector::<f64, 13>::zeros();
        out.fixed_rows_mut::<6>(0).copy_from(&xd);
        out.fixed_rows_mut::<6>(6)
            .copy_from(&d.acceleration(&d.wrench_of_leg_forces(&f)));
        out[12] = f.dot(&d.leg_rates());
        Ok::<_, ()>(out)
    };
    let mut y = SVector::<f64, 13>::zeros();
    y.fixed_rows_mut::<6>(0)
        .copy_from(&(path.start + Vector6::new(0.01, 0.0, -0.01, 0.0, 0.02, 0.0)));
    let e = |y: &SVector<f64, 13>| energy(&m, &y.fixed_rows::<12>(0).into());
    let e0 = e(&y);
    let mut ode = Dopri5::new(Tolerance {
        rel: 1e-12,
        abs: 1e-12,
    });
    ode.integrate(rhs, |_, _| Ok(false), 0.0, &mut y, 1.0)
        .unwrap();
    let gained = e(&y) - e0;
    let work = y[12];
    assert!(work.abs() > 1.0, "the actuators did work: {work}");
    assert!(
        (gained - work).abs() <= 1e-9 * e0,
        "ΔE {gained} vs work {work}"
    );
}

fn papers_path(duration: f64) -> Trajectory {
    Trajectory {
        start: paper_start(),
        end: paper_end(),
        duration,
        target: None,
    }
}

#[test]
fn the_actuated_loop_stops_at_the_papers_singularity() {
    let params = Params {
        trajectory: papers_path(1.0),
        ..Params::default()
    };
    let mut lp = ClosedLoop::new(params).unwrap();
    let report = lp.check_path().unwrap();
    assert_eq!(report.crossings.len(), 1);
    let mut err = None;
    for k in 1..=1000 {
        if let Err(e) = lp.advance(f64::from(k) * 1e-3) {
            err = Some(e);
            break;
        }
        assert!(lp.outputs().leg_force.iter().all(|f| f.is_finite()));
    }
    match err {
        Some(SimError::Singular { time, cond, .. }) => {
            let planned = report.crossings[0].time;
            assert!(
                (time - planned).abs() < 1e-4,
                "crossing at {time}, planned {planned}"
            );
            assert!(cond > 100.0, "{cond}");
            assert!(
                lp.time() < time && lp.time() > 0.76,
                "kept the last good state"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn modes_2_and_3_and_a_force_limit_pass_the_singularity() {
    for control in [
        Control {
            mode: Mode::Eq17,
            ..Control::default()
        },
        Control {
            mode: Mode::MinNorm,
            ..Control::default()
        },
        Control {
            force_limit: 5000.0,
            ..Control::default()
        },
    ] {
        let mut params = Params {
            trajectory: papers_path(1.0),
            control,
            ..Params::default()
        };
        // Saturated near the singularity, the loop strays past the default stroke (2.40 m): this
        // test is about the singularity, so the legs get room.
        params.mechanism.stroke.max = 2.6;
        let mut peak = 0.0f64;
        let lp = run(params, 1.0, |lp| {
            let o = lp.outputs();
            assert!(o
                .leg_force
                .iter()
                .chain([&o.effort_passive])
                .all(|v| v.is_finite()));
            peak = peak.max(o.leg_force.amax());
        });
        if control.force_limit > 0.0 {
            assert!(peak <= 5000.0 && peak > 4999.0, "the limit binds: {peak}");
        } else {
            assert!(lp.outputs().effort_passive > 0.0);
            assert!(peak < 2000.0, "paper mode's forces stay bounded: {peak}");
        }
    }
}

#[test]
fn sampled_control_tracks_to_the_order_of_the_hold() {
    let mut errors = Vec::new();
    for period in [2e-3, 1e-3, 5e-4] {
        let params = Params {
            trajectory: translating(),
            control: Control {
                sample_period: period,
                ..Control::default()
            },
            ..Params::default()
        };
        let mut worst = 0.0f64;
        run(params, 1.0, |lp| {
            worst = worst.max(lp.outputs().error_position);
        });
        errors.push(worst);
    }
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((0.8..1.3).contains(&order), "{errors:?}");
    }
}

#[test]
fn a_restored_run_continues_bit_identically() {
    let params = Params {
        trajectory: translating(),
        control: Control {
            sample_period: 1e-3,
            ..Control::default()
        },
        ..Params::default()
    };
    let mut a = ClosedLoop::new(params.clone()).unwrap();
    a.advance(0.3).unwrap();
    let mut b = ClosedLoop::restore(params, &a.save()).unwrap();
    a.advance(0.6).unwrap();
    b.advance(0.6).unwrap();
    assert_eq!(a.save(), b.save());
    assert_eq!(a.outputs(), b.outputs());
}

/// Continuous control, at times whose last step ends by rounding: the cached derivative is
/// accepted, and the run continues bit-identically.
#[test]
fn a_restored_continuous_run_continues_bit_identically() {
    let params = Params {
        trajectory: translating(),
        ..Params::default()
    };
    let mut a = ClosedLoop::new(params.clone()).unwrap();
    for k in 1..=37 {
        a.advance(f64::from(k) * 0.0123457).unwrap();
    }
    let mut b = ClosedLoop::restore(params, &a.save()).unwrap();
    a.advance(0.6).unwrap();
    b.advance(0.6).unwrap();
    assert_eq!(a.save(), b.save());
}

#[test]
fn bad_parameters_are_named() {
    let mut p = Params::default();
    p.trajectory.duration = 0.0;
    assert_eq!(ClosedLoop::new(p).unwrap_err().param, Param::Duration);
    let mut p = Params::default();
    p.mechanism.mass.platform.mass = -1.0;
    assert_eq!(ClosedLoop::new(p).unwrap_err().param, Param::PlatformMass);
    let mut p = Params::default();
    p.trajectory.start[2] = -1.0;
    assert_eq!(ClosedLoop::new(p).unwrap_err().param, Param::Start(None));
    let mut p = Params::default();
    p.initial_offset[2] = -3.0;
    assert_eq!(
        ClosedLoop::new(p).unwrap_err().param,
        Param::InitialOffset(None)
    );
    let mut p = Params::default();
    p.trajectory.start[3] = f64::NAN;
    assert_eq!(ClosedLoop::new(p).unwrap_err().param, Param::Start(Some(3)));
}

/// The leg Jacobian at the pose x, built here from the geometry: rows [u_iᵀ, ((R a_i) × u_i)ᵀ], with R
/// the Rodrigues rotation R(c) = ((1 − cᵀc) I + 2 c cᵀ + 2 [c]×) / (1 + cᵀc) (docs/model.md, "Geometry",
/// "Rotation").
fn independent_leg_jacobian(m: &Mechanism, x: &Vector6<f64>) -> Matrix6<f64> {
    let p = Vector3::new(x[0], x[1], x[2]);
    let c = Vector3::new(x[3], x[4], x[5]);
    let cc = c.norm_squared();
    let rot = ((1.0 - cc) * Matrix3::identity() + 2.0 * c * c.transpose() + 2.0 * c.cross_matrix())
        / (1.0 + cc);
    let (a, b) = (m.a(), m.b());
    Matrix6::from_fn(|i, k| {
        let r = rot * a[i];
        let u = (p + r - b[i]).normalize();
        if k < 3 {
            u[k]
        } else {
            r.cross(&u)[k - 3]
        }
    })
}

#[test]
fn a_heavier_platform_raises_the_static_forces_as_statics_predicts() {
    let forces = |mass: f64| {
        let mut p = Params::default();
        p.trajectory.end = p.trajectory.start;
        p.mechanism.mass.platform.mass = mass;
        ClosedLoop::new(p).unwrap().outputs().leg_force
    };
    // 10 kg more on the platform: Jᵀ Δf = (0, 0, 10 g, 0, 0, 0).
    let m = Mechanism::default();
    let j = independent_leg_jacobian(&m, &paper_start());
    let extra = j
        .transpose()
        .lu()
        .solve(&Vector6::new(
            0.0,
            0.0,
            10.0 * m.mass.gravity,
            0.0,
            0.0,
            0.0,
        ))
        .unwrap();
    let delta = forces(m.mass.platform.mass + 10.0) - forces(m.mass.platform.mass);
    assert!(
        (delta - extra).norm() < 1e-9 * extra.norm(),
        "{delta} vs {extra}"
    );
}

/// A stroke limit inside the path's range stops the run where the planned path reaches it: the
/// loop tracks the path to ~1e-13 m, so the crossing located inside the integrator step agrees with
/// the path's own (bisected on exact leg lengths).
#[test]
fn a_leg_leaving_its_stroke_stops_the_run_at_the_path_crossing() {
    for formulation in [Formulation::Reduced, Formulation::Paper] {
        let mut params = Params {
            formulation,
            ..Params::default()
        };
        params.mechanism.stroke.max = 2.28;
        let mut lp = ClosedLoop::new(params).unwrap();
        let planned = lp.check_stroke().expect("the path crosses 2.28 m");
        let mut k = 0;
        let err = loop {
            k += 1;
            if let Err(e) = lp.advance(f64::from(k) * 1e-3) {
                break e;
            }
            assert!(k < 1000, "the run never left the stroke");
        };
        let SimError::Stroke(c) = err else {
            panic!("{err}")
        };
        assert_eq!((c.leg, planned.leg), (5, 5), "{c}");
        assert!((c.time - planned.time).abs() < 1e-9, "{c} vs {planned}");
        assert!(lp.time() <= c.time && c.time <= c.step_end);
        assert!(lp.outputs().stroke_margin > 0.0);
    }
}
