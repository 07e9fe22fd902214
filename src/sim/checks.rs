//! The checks of each accepted step: the pose in the workspace (its leg Jacobian), det J's sign
//! under the singularity guard, and what the stroke check needs (the legs' lengths and rates).

use super::plant::{halves, PaperPlant, Plant, ReducedPlant};
use super::SimError;
use crate::kinematics::{lengths_and_rates, Unreachable};
use crate::linalg::finite;
use crate::params::{Mechanism, Points};
use crate::reduced::Dynamics;
use crate::singularity::{condition, determinant, leg_rates_at, pose_jacobian};
use nalgebra::{ArrayStorage, Matrix6, SVector, Vector6};

/// What the checks of an accepted step find, in place: the leg Jacobian J, the legs' lengths l and
/// rates l̇; and what they reuse of the right-hand side's evaluation at the step's end state
/// (Dormand-Prince's last stage, first same as last): the state y it was made at, J and l there and
/// the legs' top joints r (`r[k][i]`).
pub(super) struct Kept<const N: usize> {
    y: Option<SVector<f64, N>>,
    pub j: Matrix6<f64>,
    pub l: Vector6<f64>,
    pub l_dot: Vector6<f64>,
    r: [[f64; 6]; 3],
}

impl<const N: usize> Kept<N> {
    /// Nothing kept (a constant: built where it is stored).
    pub const NONE: Self = Self {
        y: None,
        j: Matrix6::from_array_storage(ArrayStorage([[0.0; 6]; 6])),
        l: Vector6::from_array_storage(ArrayStorage([[0.0; 6]; 1])),
        l_dot: Vector6::from_array_storage(ArrayStorage([[0.0; 6]; 1])),
        r: [[0.0; 6]; 3],
    };
}

impl<const N: usize> Kept<N> {
    /// Kept at y, bit for bit.
    fn at(&self, y: &SVector<f64, N>) -> bool {
        self.y
            .is_some_and(|k| k.iter().zip(y).all(|(a, b)| a.to_bits() == b.to_bits()))
    }
}

/// What the checks of each accepted step need of a state, in one pass of the kinematics in the
/// reduced formulation (where the pose and its rate are the state, and the legs' lengths do not
/// depend on the rates).
pub(super) trait Legs<const N: usize>: Plant<N> {
    /// The legs' lengths and rates.
    fn legs(m: &Mechanism, y: &SVector<f64, N>) -> (Vector6<f64>, Vector6<f64>) {
        (Self::leg_lengths(m, y), Self::leg_rates(m, y))
    }

    /// Keeps what `check` can reuse of the equations `e` at y (nothing here).
    fn keep(_e: &Self::Equations, _y: &SVector<f64, N>, _kept: &mut Kept<N>) {}

    /// The leg Jacobian at the pose (refused outside the workspace), and `legs`, into `kept`.
    fn check(
        m: &Mechanism,
        points: &Points,
        t: f64,
        y: &SVector<f64, N>,
        kept: &mut Kept<N>,
    ) -> Result<(), SimError> {
        kept.j = workspace(points, t, Self::position(m, y))?;
        (kept.l, kept.l_dot) = Self::legs(m, y);
        Ok(())
    }
}

impl Legs<12> for ReducedPlant {
    fn legs(m: &Mechanism, y: &SVector<f64, 12>) -> (Vector6<f64>, Vector6<f64>) {
        let (x, x_dot) = halves(y);
        lengths_and_rates(m, &x, &x_dot)
    }

    fn keep(d: &Dynamics, y: &SVector<f64, 12>, kept: &mut Kept<12>) {
        let (l, r) = d.lengths_and_top_joints();
        kept.y = Some(*y);
        kept.j = d.jacobian;
        kept.l = Vector6::from(*l);
        kept.r = *r;
    }

    /// From what was kept at y, else (not met after a Dormand-Prince step) from the equations there.
    fn check(
        m: &Mechanism,
        _: &Points,
        t: f64,
        y: &SVector<f64, 12>,
        kept: &mut Kept<12>,
    ) -> Result<(), SimError> {
        let (x, x_dot) = halves(y);
        let x = pose(t, Some(x))?;
        if !kept.at(y) {
            Self::keep(&Dynamics::new(m, &x, &x_dot), y, kept);
        }
        kept.l_dot = leg_rates_at(&kept.j, &kept.l, &kept.r, &x, &x_dot)
            .map_err(|why| SimError::Unreachable { time: t, why })?;
        Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{ClosedLoop, Params};

    /// J, det J, l and l̇ from what the right-hand side kept are the recomputed ones to the bit, at
    /// the states of a run (moving, and with other rates); a state it was not kept at recomputes.
    #[test]
    fn kept_legs_are_the_recomputed_ones_to_the_bit() {
        let mut p = Params::default();
        p.mechanism.refresh();
        let m = &p.mechanism;
        let points = m.points();
        let mut lp = ClosedLoop::new(p.clone()).unwrap();
        let mut other = SVector::<f64, 12>::zeros();
        for k in 1..=40 {
            lp.advance(f64::from(k) * 0.025).unwrap();
            let mut y = *lp.motion().reduced_state().unwrap();
            for rates in [false, true] {
                if rates {
                    for i in 6..12 {
                        y[i] += 0.1 * (i as f64 - 8.5);
                    }
                }
                let mut kept = Kept::NONE;
                ReducedPlant::keep(&ReducedPlant::equations(m, &y), &y, &mut kept);
                ReducedPlant::check(m, &points, 0.0, &y, &mut kept).unwrap();
                // The one pass of the kinematics the checks made before.
                let (x, x_dot) = halves::<f64, 6, 12>(&y);
                let mut fresh = Kept::<12>::NONE;
                (fresh.j, fresh.l, fresh.l_dot) =
                    crate::singularity::jacobian_and_legs(&points, &x, &x_dot).unwrap();
                let bits = |v: &[f64]| v.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(kept.j.as_slice()), bits(fresh.j.as_slice()), "t = {k}");
                assert_eq!(bits(kept.l.as_slice()), bits(fresh.l.as_slice()));
                assert_eq!(bits(kept.l_dot.as_slice()), bits(fresh.l_dot.as_slice()));
                let (det, det_fresh) = (determinant(&kept.j), determinant(&fresh.j));
                assert_eq!(det.to_bits(), det_fresh.to_bits());
                // Independently: the rates are J (ṗ, ω), the lengths |p + R a_i − b_i|.
                let omega = crate::rotation::omega_map(&x.fixed_rows::<3>(3).into())
                    * x_dot.fixed_rows::<3>(3);
                let twist =
                    Vector6::new(x_dot[0], x_dot[1], x_dot[2], omega[0], omega[1], omega[2]);
                assert!((kept.j * twist - kept.l_dot).amax() < 1e-12);
                assert!(
                    (crate::kinematics::lengths_and_rates(m, &x, &x_dot).0 - kept.l).amax() == 0.0
                );
                // Kept at another state: recomputed at this one.
                let mut stale = Kept::NONE;
                ReducedPlant::keep(&ReducedPlant::equations(m, &other), &other, &mut stale);
                ReducedPlant::check(m, &points, 0.0, &y, &mut stale).unwrap();
                assert_eq!(bits(stale.j.as_slice()), bits(fresh.j.as_slice()));
                assert_eq!(bits(stale.l.as_slice()), bits(fresh.l.as_slice()));
                assert_eq!(bits(stale.l_dot.as_slice()), bits(fresh.l_dot.as_slice()));
                other = y;
            }
        }
    }
}
