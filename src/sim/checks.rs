//! The checks of each accepted step: the pose in the workspace (its leg Jacobian), det J's sign
//! under the singularity guard, and what the stroke check needs (the legs' lengths and rates).

use super::plant::{halves, PaperPlant, Plant, ReducedPlant};
use super::SimError;
use crate::kinematics::{lengths_and_rates, Unreachable};
use crate::linalg::finite;
use crate::params::{Mechanism, Points};
use crate::singularity::{condition, determinant, jacobian_and_legs, pose_jacobian};
use nalgebra::{Matrix6, SVector, Vector6};

/// What the checks of each accepted step need of a state, in one pass of the kinematics in the
/// reduced formulation (where the pose and its rate are the state, and the legs' lengths do not
/// depend on the rates).
pub(super) trait Legs<const N: usize>: Plant<N> {
    /// The legs' lengths and rates.
    fn legs(m: &Mechanism, y: &SVector<f64, N>) -> (Vector6<f64>, Vector6<f64>) {
        (Self::leg_lengths(m, y), Self::leg_rates(m, y))
    }

    /// The leg Jacobian at the pose (refused outside the workspace), and `legs`.
    #[allow(clippy::type_complexity)]
    fn checked(
        m: &Mechanism,
        points: &Points,
        t: f64,
        y: &SVector<f64, N>,
    ) -> Result<(Matrix6<f64>, Vector6<f64>, Vector6<f64>), SimError> {
        let j = workspace(points, t, Self::position(m, y))?;
        let (lengths, rates) = Self::legs(m, y);
        Ok((j, lengths, rates))
    }
}

impl Legs<12> for ReducedPlant {
    fn legs(m: &Mechanism, y: &SVector<f64, 12>) -> (Vector6<f64>, Vector6<f64>) {
        let (x, x_dot) = halves(y);
        lengths_and_rates(m, &x, &x_dot)
    }

    fn checked(
        _: &Mechanism,
        points: &Points,
        t: f64,
        y: &SVector<f64, 12>,
    ) -> Result<(Matrix6<f64>, Vector6<f64>, Vector6<f64>), SimError> {
        let (x, x_dot) = halves(y);
        let x = pose(t, Some(x))?;
        jacobian_and_legs(points, &x, &x_dot).map_err(|why| SimError::Unreachable { time: t, why })
    }
}

impl Legs<36> for PaperPlant {}

/// The pose x, refused if there is none (or it is not finite).
fn pose(t: f64, x: Option<Vector6<f64>>) -> Result<Vector6<f64>, SimError> {
    x.filter(finite).ok_or(SimError::Unreachable {
        time: t,
        why: Unreachable::Orientation,
    })
}

/// The leg Jacobian at the pose x, refused if there is none or it is outside the workspace.
pub(super) fn workspace(
    points: &Points,
    t: f64,
    x: Option<Vector6<f64>>,
) -> Result<Matrix6<f64>, SimError> {
    pose_jacobian(points, &pose(t, x)?).map_err(|why| SimError::Unreachable { time: t, why })
}

/// Refuses a pose past a singularity while `guard` holds sign(det J) at the start; `previous` is
/// (t, det J) at the last accepted state, and becomes this one's (J: the leg Jacobian at t).
pub(super) fn singular(
    j: &Matrix6<f64>,
    t: f64,
    guard: Option<f64>,
    previous: &mut (f64, f64),
) -> Result<(), SimError> {
    if let Some(sign) = guard {
        let det = determinant(j);
        if det.signum() != sign {
            let (t0, det0) = *previous;
            return Err(SimError::Singular {
                time: t0 + (t - t0) * det0 / (det0 - det),
                step_end: t,
                cond: condition(j),
            });
        }
        *previous = (t, det);
    }
    Ok(())
}
