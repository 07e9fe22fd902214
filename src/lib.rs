//! SRSPM model: geometry, kinematics, dynamics, control, trajectory, integration. Knows nothing of FMI.
//!
//! The specification is Anwar & Bandyopadhyay, "Trajectory-tracking Control of Semi-Regular Stewart
//! Platform Manipulator"; equation numbers in comments refer to it.
//!
//! The closed loop (trajectory, computed-torque control, platform dynamics) through the library:
//!
//! ```
//! use srspm::sim::{ClosedLoop, Params};
//!
//! let mut lp = ClosedLoop::new(Params::default())?; // the FMU's defaults: half-way path, actuated
//! lp.check_path()?; // the planned path's singularity check
//! lp.advance(0.5)?;
//! let out = lp.outputs();
//! assert!(lp.top_joint_error() < 1e-9);
//! println!("t = {} s, leg forces {:.1} N", lp.time(), out.leg_force.transpose());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! `examples/closed_loop.rs` runs the whole path and prints the tracking error and the peak leg
//! force (`cargo run --release --example closed_loop`).

pub mod cli;
pub mod control;
pub mod cues;
pub mod geometry;
pub mod integrate;
pub mod kinematics;
pub mod linalg;
pub mod numbers;
pub mod paper;
pub mod params;
pub mod payload;
pub mod reduced;
pub mod rotation;
pub mod scalar;
pub mod sim;
pub mod singularity;
pub mod stroke;
pub mod trajectory;
