//! The plant alone under forces set from outside, and the controller alone: the two halves of the loop.

use nalgebra::Vector6;
use srspm::control::Control;
use srspm::control::Controller;
use srspm::kinematics::paper_start;
use srspm::sim::{ClosedLoop, Formulation, OpenLoop, Params, PlantParams};
use srspm::trajectory::Trajectory;

fn translating() -> Params {
    let mut p = Params {
        trajectory: Trajectory {
            end: paper_start() + Vector6::new(0.1, -0.05, 0.08, 0.05, 0.1, 0.1),
            target: None,
            ..Params::default().trajectory
        },
        initial_offset: Vector6::new(0.003, 0.0, -0.002, 0.0, 0.01, 0.0),
        ..Params::default()
    };
    // Leg 3 reaches the default stroke's 2.40 m at 0.89 s on this path: the legs get room.
    p.mechanism.stroke.max = 2.6;
    p
}

/// The plant of the loop's parameters, starting where the loop starts.
fn plant_of(params: &Params, formulation: Formulation) -> PlantParams {
    PlantParams {
        mechanism: params.mechanism.clone(),
        initial_pose: params.trajectory.start + params.initial_offset,
        initial_rate: params.initial_rate,
        formulation,
        tolerance: params.tolerance,
        mrp: params.mrp,
    }
}

/// Plant and controller wired by hand, the controller sampled every `h`: the leg lengths at each step.
fn wired(params: &Params, formulation: Formulation, h: f64, steps: usize) -> Vec<Vector6<f64>> {
    let mut plant = OpenLoop::new(plant_of(params, formulation)).unwrap();
    let controller =
        Controller::new(params.mechanism.clone(), params.trajectory, params.control).unwrap();
    let mut lengths = Vec::new();
    for k in 0..steps {
        let o = plant.outputs();
        let f = controller
            .forces(k as f64 * h, &o.pose, &o.pose_rate)
            .unwrap();
        plant.set_leg_forces(&f.fixed_rows::<6>(0).into()).unwrap();
        plant.advance((k + 1) as f64 * h).unwrap();
        lengths.push(plant.outputs().leg_length);
    }
    lengths
}

#[test]
fn plant_and_controller_wired_by_hand_are_the_sampled_closed_loop() {
    let params = translating();
    let h = 1e-3;
    let by_hand = wired(&params, Formulation::Reduced, h, 500);
    let mut lp = ClosedLoop::new(Params {
        control: Control {
            sample_period: h,
            ..params.control
        },
        ..params.clone()
    })
    .unwrap();
    for (k, lengths) in by_hand.iter().enumerate() {
        lp.advance((k + 1) as f64 * h).unwrap();
        let d = (lp.outputs().leg_length - lengths).amax();
        assert!(d <= 1e-13, "step {k}: {d:e} m");
    }
}

#[test]
fn the_controller_drives_either_formulation_to_the_same_trajectory() {
    let params = translating();
    let reduced = wired(&params, Formulation::Reduced, 1e-3, 1000);
    let paper = wired(&params, Formulation::Paper, 1e-3, 1000);
    let worst = reduced
        .iter()
        .zip(&paper)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max);
    assert!(worst <= 1e-9, "the formulations differ by {worst:e} m");
}

#[test]
fn an_unforced_plant_falls_and_keeps_its_energy() {
    let mut plant = OpenLoop::new(PlantParams {
        initial_rate: Vector6::new(0.0, 0.0, 0.1, 0.0, 0.0, 0.0),
        ..PlantParams::default()
    })
    .unwrap();
    let e0 = plant.energy();
    plant.advance(0.2).unwrap();
    let o = plant.outputs();
    assert!(o.pose[2] < paper_start()[2], "it falls under gravity");
    assert!((plant.energy() - e0).abs() < 1e-9 * e0.abs());
    let restored = OpenLoop::restore(plant.params().clone(), &plant.save()).unwrap();
    assert_eq!(restored.outputs(), o);
}
