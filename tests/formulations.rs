//! The paper's 18-coordinate formulation against the reduced one, and the paper formulation's closed loop.

use nalgebra::Vector6;
use srspm::control::{Control, Mode};
use srspm::kinematics::{joint_coordinates, legs, paper_end, paper_start, Vector18};
use srspm::paper;
use srspm::params::Mechanism;
use srspm::reduced::Dynamics;
use srspm::sim::{ClosedLoop, Formulation, Params};
use srspm::trajectory::Trajectory;

/// Deterministic test states near the paper's start (xorshift64*).
struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn vector6(&mut self, scale: f64) -> Vector6<f64> {
        Vector6::from_fn(|_, _| scale * self.uniform())
    }
}

fn relative(a: &Vector18, b: &Vector18) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn both_formulations_give_the_same_accelerations_and_forces() {
    let m = Mechanism::default();
    let mut rng = Rng(2024);
    let (mut worst_acc, mut worst_force, mut worst_min_norm) = (0.0f64, 0.0f64, 0.0f64);
    let mut worst_eq17 = 0.0f64;
    let eq17 = Control {
        mode: Mode::Eq17,
        ..Control::default()
    };
    for _ in 0..200 {
        let x = paper_start() + rng.vector6(0.15);
        let x_dot = rng.vector6(0.5);
        let x_ddot = rng.vector6(2.0);
        let d = Dynamics::new(&m, &x, &x_dot);
        let (q, q_dot, q_ddot) = joint_coordinates(&legs(&m, &x, &x_dot, &x_ddot));
        let terms = paper::terms(&m, &q, &q_dot);

        // Forward: the same leg forces give the same motion.
        let f = rng.vector6(800.0);
        let reduced_acc = d.acceleration(&d.wrench_of_leg_forces(&f));
        let (_, _, q_ddot_reduced) = joint_coordinates(&legs(&m, &x, &x_dot, &reduced_acc));
        let q_ddot_paper = paper::forward_dynamics(&terms, &paper::leg_forces(&f));
        worst_acc = worst_acc.max(relative(&q_ddot_paper, &q_ddot_reduced));

        // Inverse: the same motion needs the same actuator forces, and the same minimum-norm F.
        let wrench = d.required_wrench(&x_ddot);
        let f_reduced = d.leg_forces(&wrench).unwrap();
        let f_paper = paper::control_actuated(&terms, &q_ddot);
        worst_force = worst_force.max((f_paper - f_reduced).norm() / f_reduced.norm());
        let min_reduced = d.min_norm_forces(&wrench);
        worst_min_norm = worst_min_norm.max(relative(
            &paper::control_min_norm(&terms, &q_ddot),
            &min_reduced,
        ));
        // Eq 17 as printed: the reduced plant through the inverse kinematics, the paper's directly.
        let eq17_reduced = eq17.forces(&m, &d, &x_ddot).unwrap();
        worst_eq17 = worst_eq17.max(relative(
            &paper::control_eq17(&terms, &q_ddot),
            &eq17_reduced,
        ));
    }
    println!(
        "reduced vs paper's: accelerations {worst_acc:e}, actuator forces {worst_force:e}, minimum-norm \
         {worst_min_norm:e}, eq 17 {worst_eq17:e}"
    );
    assert!(worst_eq17 <= 1e-9, "eq 17 forces differ by {worst_eq17:e}");
    assert!(worst_acc <= 1e-9, "accelerations differ by {worst_acc:e}");
    assert!(
        worst_force <= 1e-9,
        "actuator forces differ by {worst_force:e}"
    );
    assert!(
        worst_min_norm <= 1e-9,
        "minimum-norm forces differ by {worst_min_norm:e}"
    );
}

fn run(params: Params, t_end: f64, mut each: impl FnMut(&ClosedLoop)) -> ClosedLoop {
    let mut lp = ClosedLoop::new(params).unwrap();
    for k in 1..=(t_end / 1e-3).round() as usize {
        lp.advance(k as f64 * 1e-3).unwrap();
        each(&lp);
    }
    lp
}

fn paper_formulation(trajectory: Trajectory, mode: Mode) -> Params {
    Params {
        trajectory,
        control: Control {
            mode,
            ..Control::default()
        },
        formulation: Formulation::Paper,
        ..Params::default()
    }
}

fn papers_fast_path() -> Trajectory {
    Trajectory {
        start: paper_start(),
        end: paper_end(),
        duration: 1.0,
        target: None,
    }
}

#[test]
fn constraint_residual_stays_below_1e_10() {
    for params in [
        paper_formulation(papers_fast_path(), Mode::Eq17),
        paper_formulation(papers_fast_path(), Mode::MinNorm),
        paper_formulation(Params::default().trajectory, Mode::Actuated),
    ] {
        let mut worst = 0.0f64;
        let lp = run(params, 1.0, |lp| {
            worst = worst.max(lp.outputs().constraint_residual);
        });
        assert!(worst <= 1e-10, "residual {worst:e}");
        assert!((lp.outputs().pose - lp.params().trajectory.end).amax() < 1e-8);
    }
}

#[test]
fn the_paper_formulation_tracks_the_half_way_path() {
    let mut worst = (0.0f64, 0.0f64);
    run(
        paper_formulation(Params::default().trajectory, Mode::Actuated),
        1.0,
        |lp| {
            worst.0 = worst.0.max(lp.outputs().error_orientation);
            worst.1 = worst.1.max(lp.top_joint_error());
        },
    );
    assert!(worst.0 <= 1e-9 && worst.1 <= 1e-9, "{worst:?}");
}

/// Both closed loops on a translating and rotating path: the leg lengths and forces agree.
#[test]
fn closed_loops_of_both_formulations_agree() {
    let mut trajectories = Vec::new();
    for formulation in [Formulation::Reduced, Formulation::Paper] {
        let mut params = Params {
            trajectory: Trajectory {
                end: paper_start() + Vector6::new(0.1, -0.05, 0.08, 0.05, 0.1, 0.1),
                target: None,
                ..Params::default().trajectory
            },
            formulation,
            ..Params::default()
        };
        // Leg 3 reaches the default stroke's 2.40 m at 0.89 s on this path: the legs get room.
        params.mechanism.stroke.max = 2.6;
        let mut legs = Vec::new();
        run(params, 1.0, |lp| {
            let o = lp.outputs();
            legs.push((o.leg_length, o.leg_force));
        });
        trajectories.push(legs);
    }
    let (mut length, mut force) = (0.0f64, 0.0f64);
    for (a, b) in trajectories[0].iter().zip(&trajectories[1]) {
        length = length.max((a.0 - b.0).amax());
        force = force.max((a.1 - b.1).amax() / a.1.amax());
    }
    assert!(length <= 1e-9, "leg lengths differ by {length:e} m");
    assert!(force <= 1e-6, "leg forces differ by {force:e} relative");
}

/// In the paper's formulation the PD acts on q, and e_q = q_d − q is not a consistent acceleration
/// off the path: B^# projects F' onto the constraint manifold. What holds is the closed form to second
/// order in the offset: the deviation, relative to e0, halves when the offset halves.
#[test]
fn paper_formulation_offset_decay_is_critically_damped_to_second_order() {
    let deviation = |scale: f64| {
        let offset = scale * Vector6::new(0.01, -0.008, 0.005, 0.02, -0.01, 0.015);
        let params = Params {
            initial_offset: offset,
            formulation: Formulation::Paper,
            ..Params::default()
        };
        let omega = params.control.kp.sqrt();
        let m = params.mechanism.clone();
        let reference_lengths = |o: &srspm::sim::Outputs| {
            let zero = Vector6::zeros();
            Vector6::from_iterator(legs(&m, &o.reference, &zero, &zero).iter().map(|leg| leg.l))
        };
        let mut lp = ClosedLoop::new(params).unwrap();
        let e0 = reference_lengths(&lp.outputs()) - lp.outputs().leg_length;
        let mut worst = 0.0f64;
        for k in 1..=300 {
            lp.advance(f64::from(k) * 1e-3).unwrap();
            let t = lp.time();
            let o = lp.outputs();
            let e = reference_lengths(&o) - o.leg_length;
            let expected = (e0 + omega * e0 * t) * (-omega * t).exp();
            worst = worst.max((e - expected).amax() / e0.amax());
        }
        worst
    };
    let (big, small) = (deviation(1.0), deviation(0.5));
    assert!(big < 0.05, "{big}");
    let order = (big / small).log2();
    assert!(
        (0.9..1.1).contains(&order),
        "relative deviation {big:e} → {small:e}: order {order}"
    );
}
