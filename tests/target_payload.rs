//! The external target, the payload and the external wrench in the closed loop, against independent
//! expectations: the built-in cubic given as a target, the other formulation, and tracking that the
//! controller's model is the plant's.

use nalgebra::{Vector3, Vector6};
use srspm::control::Control;
use srspm::kinematics::paper_start;
use srspm::params::Param;
use srspm::payload::Payload;
use srspm::sim::{ClosedLoop, Formulation, Input, Params, SimError};

const H: f64 = 1e-3;

fn payload() -> Payload {
    Payload {
        mass: 20.0,
        com: Vector3::new(0.08, -0.05, 0.25),
        inertia: [0.9, 1.1, 0.6, 0.04, -0.03, 0.05],
    }
}

fn wrench() -> Vector6<f64> {
    Vector6::new(60.0, -40.0, -150.0, 12.0, -8.0, 5.0)
}

fn loaded(formulation: Formulation, control: Control) -> Params {
    let mut p = Params {
        formulation,
        control,
        ..Params::default()
    };
    p.mechanism.mass.payload = payload();
    p.mechanism.wrench = wrench();
    p
}

/// The largest position error over 1.2 s in 1 ms steps, and the loop at the end.
fn worst_error(params: Params) -> (f64, ClosedLoop) {
    let mut lp = ClosedLoop::new(params).unwrap();
    let mut worst = 0.0f64;
    for k in 1..=1200 {
        lp.advance(f64::from(k) * H).unwrap();
        let o = lp.outputs();
        worst = worst.max(o.error_position).max(o.error_orientation);
    }
    (worst, lp)
}

#[test]
fn the_cubic_given_as_a_target_tracks_as_the_built_in_one() {
    let cubic = Params::default();
    let path = cubic.trajectory;
    let mut target = cubic.clone();
    target.trajectory.target = Some(Input::held(path.start));
    let mut a = ClosedLoop::new(cubic).unwrap();
    let mut b = ClosedLoop::new(target).unwrap();
    let mut worst = 0.0f64;
    for k in 0..1200 {
        let t = f64::from(k) * H;
        let r = path.at(t);
        b.set_target(&r.x, &r.x_dot, &r.x_ddot).unwrap();
        a.advance(t + H).unwrap();
        b.advance(t + H).unwrap();
        worst = worst.max((a.pose().0 - b.pose().0).amax());
        // The reference shown is the target's polynomial at the step's end.
        let shown = b.outputs().reference;
        let r1 = path.at(t + H);
        assert!((shown - r1.x).amax() < 1e-8, "{}", (shown - r1.x).amax());
    }
    // Over a step the target's acceleration lags the cubic's by jerk · (t − t_c), h/2 on average,
    // which the PD holds at e = jerk h / (2 kp); the cubic's jerk is 12 Δx / t_f³.
    let d = path.end - path.start;
    let lag = 12.0 * d.amax() / path.duration.powi(3) * H / (2.0 * Control::default().kp);
    assert!(worst < 1.2 * lag && worst > 0.8 * lag, "{worst:e} {lag:e}");
}

#[test]
fn an_unreachable_target_is_refused_with_its_element_and_time() {
    let mut p = Params::default();
    p.trajectory.target = Some(Input::held(paper_start()));
    let mut lp = ClosedLoop::new(p).unwrap();
    lp.advance(0.1).unwrap();
    let far = paper_start() + Vector6::new(0.0, 0.0, 5.0, 0.0, 0.0, 0.0);
    let e = lp.set_target(&far, &Vector6::zeros(), &Vector6::zeros());
    assert!(
        matches!(e, Err(SimError::Target { time, .. }) if time == 0.1),
        "{e:?}"
    );
    // A rate that carries it out of reach by the step's end: refused before the step.
    let rate = Vector6::new(0.0, 0.0, 100.0, 0.0, 0.0, 0.0);
    lp.set_target(&paper_start(), &rate, &Vector6::zeros())
        .unwrap();
    let e = lp.advance(0.2).unwrap_err();
    assert!(
        matches!(e, SimError::Target { time, .. } if time == 0.2),
        "{e}"
    );
    assert_eq!(lp.time(), 0.1);
    let nan = Vector6::repeat(f64::NAN);
    match lp.set_target(&paper_start(), &Vector6::zeros(), &nan) {
        Err(SimError::Target { why, .. }) => assert_eq!(why.param, Param::TargetAcc(0)),
        other => panic!("{other:?}"),
    }
}

/// With the payload and the wrench in its model, the computed-torque law tracks as without them; the
/// paper's 18 coordinates move as the reduced form does.
#[test]
fn a_known_payload_and_wrench_are_tracked_in_both_formulations() {
    let (bare, _) = worst_error(Params::default());
    let (reduced, a) = worst_error(loaded(Formulation::Reduced, Control::default()));
    let (paper, b) = worst_error(loaded(Formulation::Paper, Control::default()));
    assert!(
        reduced < 1e-9 && paper < 1e-8,
        "{bare:e} {reduced:e} {paper:e}"
    );
    let gap = (a.pose().0 - b.pose().0).amax();
    assert!(gap < 1e-8, "{gap:e}");
}

#[test]
fn an_unknown_payload_or_wrench_shows_as_tracking_error() {
    let (known, _) = worst_error(loaded(Formulation::Reduced, Control::default()));
    for control in [
        Control {
            payload_known: false,
            ..Control::default()
        },
        Control {
            wrench_feedforward: false,
            ..Control::default()
        },
    ] {
        let (unknown, _) = worst_error(loaded(Formulation::Reduced, control));
        // The PD alone holds the load: e ≈ |load| / (m kp), millimetres at kp = 2000.
        assert!(
            unknown > 1e-4 && unknown > 1e4 * known,
            "{unknown:e} {known:e}"
        );
    }
}
