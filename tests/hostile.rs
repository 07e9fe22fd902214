//! Well-formed calls with absurd values: each is refused with the parameter or the value, or answered
//! in bounded time, never a hang, a panic or a non-finite number passed on as a result.

use nalgebra::Vector6;
use srspm::control::{Control, Controller, Mode};
use srspm::kinematics::{paper_end, paper_start};
use srspm::params::{Param, Part};
use srspm::reduced::Dynamics;
use srspm::sim::{ClosedLoop, OpenLoop, Params, PlantParams, SimError};
use srspm::trajectory::Trajectory;

/// A change to the defaults, and the parameter its refusal must name.
type Case = (Box<dyn Fn(&mut Params)>, Param);

fn refused(p: Params) -> srspm::params::ParamError {
    ClosedLoop::new(p).unwrap_err()
}

#[test]
fn values_without_physics_are_refused_naming_the_parameter_and_the_range() {
    let cases: Vec<Case> = vec![
        (
            Box::new(|p| p.mechanism.mass.platform.inertia.z = 100.0),
            Param::PlatformInertia(2),
        ),
        (
            Box::new(|p| p.mechanism.geometry.gamma_b = std::f64::consts::FRAC_PI_3),
            Param::BaseGamma,
        ),
        // π/3 as Python computes it, one ulp below Rust's constant: the points still coincide.
        (
            Box::new(|p| p.mechanism.geometry.gamma_t = 1.0471975511965976),
            Param::PlatformGamma,
        ),
        (
            Box::new(|p| p.trajectory.duration = 1e-160),
            Param::Duration,
        ),
        (Box::new(|p| p.trajectory.duration = 1e-12), Param::Duration),
        (
            Box::new(|p| p.mechanism.mass.platform.mass = 1e300),
            Param::PlatformMass,
        ),
        (
            Box::new(|p| p.mechanism.mass.upper.body.mass = 1e300),
            Param::LegMass(Part::Upper),
        ),
        (Box::new(|p| p.control.kp = 1e300), Param::Kp),
        (Box::new(|p| p.control.kv = 1e300), Param::Kv),
        (
            Box::new(|p| p.mechanism.mass.gravity = 1e300),
            Param::Gravity,
        ),
        (
            Box::new(|p| p.mechanism.mass.gravity = -1e307),
            Param::Gravity,
        ),
        (
            Box::new(|p| p.mechanism.mass.lower.com = 1e6),
            Param::LegCom(Part::Lower),
        ),
        // On the leg: not beyond the shortest leg at the initial pose (about 1.8 m).
        (
            Box::new(|p| p.mechanism.mass.upper.com = 2.5),
            Param::LegCom(Part::Upper),
        ),
        (
            Box::new(|p| p.mechanism.mass.lower.body.inertia.x = 1.0),
            Param::LegInertia(Part::Lower, 0),
        ),
        (
            Box::new(|p| p.control.sample_period = 1e-9),
            Param::SamplePeriod,
        ),
        (
            Box::new(|p| p.control.sample_period = 1e-300),
            Param::SamplePeriod,
        ),
        (
            Box::new(|p| p.initial_rate[1] = 1e154),
            Param::InitialRate(Some(1)),
        ),
        (
            Box::new(|p| p.trajectory.end[4] = 1e154),
            Param::End(Some(4)),
        ),
        (Box::new(|p| p.tolerance = 0.0), Param::Tolerance),
    ];
    for (set, param) in cases {
        let mut p = Params::default();
        set(&mut p);
        let e = refused(p);
        assert_eq!(e.param, param, "{e}");
        assert!(e.message.contains("must"), "{e}");
        assert!(e.to_string().len() < 300, "a short message: {e}");
    }
    let mut p = Params::default();
    p.mechanism.mass.platform.mass = 1e300;
    assert!(refused(p).message.contains("got 1e300"));
}

#[test]
fn the_defaults_and_a_flat_disc_are_accepted() {
    let mut p = Params::default();
    // A flat disc: Izz = Ixx + Iyy exactly.
    p.mechanism.mass.platform.inertia.z = 2.0 * p.mechanism.mass.platform.inertia.x;
    p.control.sample_period = 1e-6;
    ClosedLoop::new(p).unwrap();
}

/// DoStep(0, 1e-14) then DoStep(1e-14, 1e-3): the tiny first step must leave a usable step size.
#[test]
fn a_tiny_first_step_leaves_the_loop_usable() {
    for sample_period in [0.0, 1e-3] {
        let mut p = Params::default();
        p.control.sample_period = sample_period;
        let mut lp = ClosedLoop::new(p.clone()).unwrap();
        lp.advance(1e-14).unwrap();
        lp.advance(1e-14 + 1e-3).unwrap();
        let mut reference = ClosedLoop::new(p).unwrap();
        reference.advance(1e-14 + 1e-3).unwrap();
        let d = (lp.outputs().pose - reference.outputs().pose).amax();
        assert!(d < 1e-12, "{d:e}");
    }
    let mut plant = OpenLoop::new(PlantParams::default()).unwrap();
    plant.advance(1e-14).unwrap();
    plant.advance(1e-14 + 1e-3).unwrap();
}

#[test]
fn the_sample_loop_is_capped() {
    let mut p = Params::default();
    p.control.sample_period = 1e-6;
    let mut lp = ClosedLoop::new(p).unwrap();
    // 10 ms is 10 000 samples: within the cap.
    lp.advance(0.01).unwrap();
    match lp.advance(1.0) {
        Err(SimError::TooLong { steps, .. }) => assert_eq!(steps, srspm::sim::MAX_SAMPLES),
        other => panic!("{other:?}"),
    }
}

fn controller(control: Control, end: Vector6<f64>) -> Controller {
    let p = Params::default();
    let path = Trajectory {
        end,
        ..p.trajectory
    };
    Controller::new(p.mechanism, path, control).unwrap()
}

#[test]
fn the_controller_refuses_what_the_closed_loop_refuses() {
    let c = controller(Control::default(), paper_end());
    let x = paper_start();
    let zero = Vector6::zeros();
    assert!(c
        .forces(0.0, &x, &zero)
        .unwrap()
        .iter()
        .all(|f| f.is_finite()));
    // A huge Rodrigues parameter: its rotation is not finite; the call returns, and refuses.
    let mut huge = x;
    huge[4] = 1e154;
    assert!(matches!(
        c.forces(0.0, &huge, &zero),
        Err(SimError::Unreachable { .. })
    ));
    // Legs pointing down.
    let mut below = x;
    below[2] = -1.0;
    assert!(matches!(
        c.forces(0.0, &below, &zero),
        Err(SimError::Unreachable { .. })
    ));
    // NaN in, a refusal naming it out.
    let mut nan = zero;
    nan[0] = f64::NAN;
    let e = c.forces(0.0, &x, &nan).unwrap_err();
    assert!(e.to_string().contains("measured pose rate"), "{e}");
    // A rate that overflows the law: refused, not zero forces.
    let fast = Vector6::repeat(1e154);
    assert!(matches!(
        c.forces(0.0, &x, &fast),
        Err(SimError::NotFinite { .. })
    ));
    // Past the paper path's singularity, det J has the other sign: unbounded actuated forces.
    let past = Trajectory {
        start: paper_start(),
        end: paper_end(),
        duration: 1.0,
        target: None,
    }
    .at(0.9)
    .x;
    assert!(matches!(
        c.forces(0.9, &past, &zero),
        Err(SimError::Singular { .. })
    ));
    // With a force limit, or in modes 2 and 3, the forces there are bounded and answered.
    for control in [
        Control {
            force_limit: 5000.0,
            ..Control::default()
        },
        Control {
            mode: Mode::Eq17,
            ..Control::default()
        },
        Control {
            mode: Mode::MinNorm,
            ..Control::default()
        },
    ] {
        let f = controller(control, paper_end())
            .forces(0.9, &past, &zero)
            .unwrap();
        assert!(f.iter().all(|v| v.is_finite() && v.abs() < 1e5), "{f}");
    }
}

#[test]
fn an_overflowing_law_gives_no_forces() {
    let m = srspm::params::Mechanism::default();
    let d = Dynamics::new(&m, &paper_start(), &Vector6::zeros());
    for mode in [Mode::Actuated, Mode::Eq17, Mode::MinNorm] {
        let c = Control {
            mode,
            ..Control::default()
        };
        assert!(c.forces(&m, &d, &Vector6::repeat(1e308)).is_none());
        assert!(c.forces(&m, &d, &Vector6::repeat(1.0)).is_some());
    }
}

/// One saved number changed (a checksum would be recomputed): the restore refuses it, or the loop
/// goes on in bounded time with finite outputs.
#[test]
fn a_restored_state_with_one_value_changed_never_hangs() {
    for (formulation, sample_period) in [
        (srspm::sim::Formulation::Reduced, 1e-3),
        (srspm::sim::Formulation::Reduced, 0.0),
        (srspm::sim::Formulation::Paper, 1e-3),
    ] {
        let p = Params {
            formulation,
            control: Control {
                sample_period,
                ..Control::default()
            },
            ..Params::default()
        };
        let mut lp = ClosedLoop::new(p.clone()).unwrap();
        lp.advance(0.0105).unwrap();
        let saved = lp.save();
        let (mut refused, mut ran) = (0, 0);
        for i in 0..saved.len() {
            for v in [
                1e300,
                -1e300,
                1e-300,
                0.0,
                1e154,
                3.0 * saved[i] + 1.0,
                f64::NAN,
            ] {
                let mut bad = saved.clone();
                bad[i] = v;
                match ClosedLoop::restore(p.clone(), &bad) {
                    Err(_) => refused += 1,
                    Ok(mut lp) => {
                        ran += 1;
                        if lp.advance(lp.time() + 1e-3).is_ok() {
                            let o = lp.outputs();
                            assert!(o
                                .leg_force
                                .iter()
                                .chain(o.pose.iter())
                                .all(|v| v.is_finite()));
                        }
                    }
                }
            }
        }
        // At least every NaN was refused; the rest ran in bounded time.
        assert!(
            refused >= saved.len() && ran > 0,
            "{refused} refused, {ran} ran"
        );
        let time = 20; // the motion's time, after the sampler's 2 + 18 numbers
        assert_eq!(saved[time], lp.time());
        for v in [1e300, -1.0] {
            let mut bad = saved.clone();
            bad[time] = v;
            assert!(ClosedLoop::restore(p.clone(), &bad).is_err());
        }
        // The saved state itself continues.
        ClosedLoop::restore(p, &saved).unwrap();
    }
}

#[test]
fn the_plant_refuses_non_finite_forces_and_names_its_initial_pose() {
    let mut plant = OpenLoop::new(PlantParams::default()).unwrap();
    let mut f = Vector6::zeros();
    f[2] = f64::INFINITY;
    assert!(plant.set_leg_forces(&f).is_err());
    let mut p = PlantParams::default();
    p.initial_pose[2] = -1.0;
    assert_eq!(
        OpenLoop::new(p).unwrap_err().param,
        Param::InitialPose(None)
    );
}

/// The model-exchange view: set the state, read ẏ = f(t, y, inputs) and det J, as functions of the
/// state; ẏ matches the motion the integrator follows.
#[test]
fn the_right_hand_side_is_a_function_of_the_state() {
    let p = Params::default();
    let mut lp = ClosedLoop::new(p).unwrap();
    lp.advance(0.2).unwrap();
    let m = lp.params().mechanism.clone();
    let (y, t) = (lp.motion().state().to_vec(), lp.time());
    let f = lp.motion().derivative(&m, &lp.drive()).unwrap();
    // ẏ's first half is the second half of y: (ẋ, ẍ).
    assert_eq!(&f[..6], &y[6..]);
    let mut fresh = ClosedLoop::new(Params::default()).unwrap().motion().clone();
    fresh.set_state(&m, t, &y).unwrap();
    assert_eq!(fresh.derivative(&m, &lp.drive()).unwrap(), f);
    assert!(fresh.det_j(&m) != 0.0 && fresh.det_j(&m).is_finite());
    assert!(fresh.set_state(&m, t, &y[..5]).is_err());
    let mut below = y.clone();
    below[2] = -1.0;
    assert!(fresh.set_state(&m, t, &below).is_err());
}
