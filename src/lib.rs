//! SRSPM model: geometry, kinematics, dynamics, control, trajectory, integration. Knows nothing of FMI.
