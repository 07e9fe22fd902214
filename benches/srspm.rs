//! Prints the medians of the model's hot paths and whole closed loops (`cargo bench`).

use nalgebra::Vector6;
use srspm::control::{Control, Mode};
use srspm::kinematics::{joint_coordinates, legs, paper_end, paper_start};
use srspm::paper;
use srspm::params::Mechanism;
use srspm::reduced::Dynamics;
use srspm::sim::{ClosedLoop, Formulation, Params};
use std::hint::black_box;
use std::time::Instant;

/// Median over `rounds` of the mean time of `inner` calls, in seconds.
fn median(rounds: usize, inner: usize, mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..inner {
                f();
            }
            t.elapsed().as_secs_f64() / inner as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[rounds / 2]
}

fn main() {
    let m = Mechanism::default();
    let x = paper_start() + Vector6::new(0.01, -0.02, 0.03, 0.02, -0.01, 0.03);
    let x_dot = Vector6::new(0.1, -0.2, 0.15, 0.3, -0.1, 0.25);
    let x_ddot = Vector6::new(-0.4, 0.3, 0.2, 0.5, 0.7, -0.6);
    let f = Vector6::new(900.0, 1000.0, 1100.0, 950.0, 1050.0, 1000.0);
    let (q, q_dot, q_ddot) = joint_coordinates(&legs(&m, &x, &x_dot, &x_ddot));
    let control = Control::default();
    println!("one evaluation (median of 51 rounds):");
    let t = median(51, 20_000, || {
        let d = Dynamics::new(&m, black_box(&x), black_box(&x_dot));
        black_box(d.acceleration(&d.wrench_of_leg_forces(&f)));
    });
    println!("  forward dynamics, reduced            {:8.3} µs", t * 1e6);
    let t = median(51, 2_000, || {
        let terms = paper::equations(&m, black_box(&q), black_box(&q_dot));
        black_box(paper::forward_dynamics(&terms, &paper::leg_forces(&f)));
    });
    println!("  forward dynamics, paper (18 coords)  {:8.3} µs", t * 1e6);
    let d = Dynamics::new(&m, &x, &x_dot);
    let t = median(51, 20_000, || {
        black_box(control.forces(
            &m,
            black_box(&d),
            &control.pd((&x, &x_dot, &x_ddot), &x, &x_dot),
        ))
        .unwrap();
    });
    println!("  control law, reduced, actuated       {:8.3} µs", t * 1e6);
    let paper_mode = Control {
        mode: Mode::MinNorm,
        ..control
    };
    let t = median(51, 20_000, || {
        black_box(paper_mode.forces(&m, black_box(&d), &x_ddot)).unwrap();
    });
    println!("  control law, reduced, min-norm       {:8.3} µs", t * 1e6);
    let eq17 = Control {
        mode: Mode::Eq17,
        ..control
    };
    let t = median(51, 2_000, || {
        black_box(eq17.forces(&m, black_box(&d), &x_ddot)).unwrap();
    });
    println!("  control law, reduced, eq 17          {:8.3} µs", t * 1e6);
    let terms = paper::terms(&m, &q, &q_dot);
    let t = median(51, 2_000, || {
        black_box(paper::control_actuated(black_box(&terms), &q_ddot));
    });
    println!("  control law, paper, actuated         {:8.3} µs", t * 1e6);

    for (tolerance, step) in [(1e-10, 0.0), (1e-8, 0.01)] {
        if step > 0.0 {
            println!("whole closed loops at tolerance {tolerance:e}, checked every {step} s (median of 11):");
        } else {
            println!("whole closed loops, one advance(t_f) call at tolerance {tolerance:e} (median of 11):");
        }
        for (name, end, duration, mode) in [
            ("half-way, actuated", None, 1.0, Mode::Actuated),
            (
                "fast (1 s), min-norm",
                Some(paper_end()),
                1.0,
                Mode::MinNorm,
            ),
            (
                "slow (2 s), min-norm",
                Some(paper_end()),
                2.0,
                Mode::MinNorm,
            ),
        ] {
            for formulation in [Formulation::Reduced, Formulation::Paper] {
                let mut params = Params::default();
                if let Some(end) = end {
                    params.trajectory.end = end;
                }
                params.trajectory.duration = duration;
                params.control.mode = mode;
                params.formulation = formulation;
                params.tolerance = tolerance;
                let mut summary = (0, 0.0);
                let t = median(11, 1, || {
                    // As the FMU starts it: the parameter checks and the planned path's check.
                    let mut lp = ClosedLoop::new(params.clone()).unwrap();
                    black_box(lp.check_path().unwrap());
                    let mut worst: f64 = 0.0;
                    if step > 0.0 {
                        for k in 1..=(duration / step).round() as usize {
                            lp.advance(k as f64 * step).unwrap();
                            worst = worst.max(lp.top_joint_error());
                        }
                    } else {
                        lp.advance(duration).unwrap();
                        worst = lp.top_joint_error();
                    }
                    summary = (lp.stats().evaluations, worst);
                });
                println!(
                "  {name:24} {formulation:?}: {:8.3} ms, {} evaluations, {} top-joint error {:.1e} m",
                t * 1e3,
                summary.0,
                if step > 0.0 { "max" } else { "final" },
                summary.1
            );
            }
        }
    }
    let mut params = Params::default();
    let t = median(11, 1, || {
        let mut lp = ClosedLoop::new(params.clone()).unwrap();
        for k in 1..=1000 {
            lp.advance(f64::from(k) * 1e-3).unwrap();
        }
    });
    println!(
        "  half-way, actuated, 1000 steps of 1 ms, reduced: {:8.3} ms",
        t * 1e3
    );
    params.control.sample_period = 1e-3;
    let t = median(11, 1, || {
        let mut lp = ClosedLoop::new(params.clone()).unwrap();
        lp.advance(1.0).unwrap();
    });
    println!(
        "  half-way, actuated, sampled at 1 ms, reduced:    {:8.3} ms",
        t * 1e3
    );
    let t = median(51, 5, || {
        black_box(ClosedLoop::new(Params::default()).unwrap());
    });
    println!(
        "  set-up (parameter checks and the first sample):  {:8.3} ms",
        t * 1e3
    );
    let lp = ClosedLoop::new(Params::default()).unwrap();
    let t = median(51, 5, || {
        black_box(lp.check_path().unwrap());
    });
    println!(
        "  the 200-sample path check:                       {:8.3} ms",
        t * 1e3
    );
}
