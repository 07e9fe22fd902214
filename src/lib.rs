//! SRSPM model: geometry, kinematics, dynamics, control, trajectory, integration. Knows nothing of FMI.
//!
//! The specification is Anwar & Bandyopadhyay, "Trajectory-tracking Control of Semi-Regular Stewart
//! Platform Manipulator"; equation numbers in comments refer to it.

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
pub mod sim;
pub mod singularity;
pub mod stroke;
pub mod trajectory;
