//! The planned path (Section 5): each pose coordinate follows a cubic with zero end velocities, then holds.

use crate::kinematics::check_pose;
use crate::params::{limits, within, Mechanism, Param, ParamError};
use crate::scalar::{lift, Real};
use nalgebra::Vector6;

/// A cubic rest-to-rest path in the six pose coordinates x = (p, c).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trajectory {
    pub start: Vector6<f64>,
    pub end: Vector6<f64>,
    /// t_f (s).
    pub duration: f64,
}

/// The path's pose and its first two time derivatives at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference<T = f64> {
    pub x: Vector6<T>,
    pub x_dot: Vector6<T>,
    pub x_ddot: Vector6<T>,
}

impl Trajectory {
    /// The duration in [`limits::MIN_TIME`, `limits::MAX_TIME`], and both poses reachable.
    pub fn validate(&self, m: &Mechanism) -> Result<(), ParamError> {
        within(
            Param::Duration,
            self.duration,
            limits::MIN_TIME,
            limits::MAX_TIME,
            " s",
        )?;
        check_pose(m, Param::Start(None), &self.start)?;
        check_pose(m, Param::End(None), &self.end)
    }

    /// s(τ) = 3τ² − 2τ³ on τ = t / t_f ∈ [0, 1], constant outside; in the scalar of t (a dual t
    /// gives the path's time derivatives exactly).
    pub fn at<T: Real>(&self, t: T) -> Reference<T> {
        let tf = self.duration;
        // Right-continuous: at t = 0 the path already accelerates, at t_f it already holds.
        let inside = (0.0..tf).contains(&t.value());
        let tau = if inside {
            t / tf
        } else {
            T::from((t.value() / tf).clamp(0.0, 1.0))
        };
        let s = tau * tau * (T::from(3.0) - tau * 2.0);
        let (s_dot, s_ddot) = if inside {
            (
                tau * 6.0 * (T::one() - tau) / tf,
                (T::one() - tau * 2.0) * 6.0 / (tf * tf),
            )
        } else {
            (T::zero(), T::zero())
        };
        let (start, d): (Vector6<T>, Vector6<T>) =
            (lift(&self.start), lift(&(self.end - self.start)));
        Reference {
            x: start + d * s,
            x_dot: d * s_dot,
            x_ddot: d * s_ddot,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{halfway_end, paper_start};

    fn path() -> Trajectory {
        Trajectory {
            start: paper_start(),
            end: halfway_end(),
            duration: 1.3,
        }
    }

    #[test]
    fn ends_at_rest_at_the_given_poses() {
        let tr = path();
        for (t, x) in [
            (0.0, tr.start),
            (-1.0, tr.start),
            (1.3, tr.end),
            (5.0, tr.end),
        ] {
            let r = tr.at(t);
            assert!((r.x - x).amax() < 1e-15);
            assert_eq!(r.x_dot, Vector6::zeros());
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let tr = path();
        let h = 1e-5;
        for t in [0.1, 0.5, 0.9, 1.2] {
            let (a, b, c) = (tr.at(t - h), tr.at(t), tr.at(t + h));
            assert!(((c.x - a.x) / (2.0 * h) - b.x_dot).amax() < 1e-9);
            assert!(((c.x_dot - a.x_dot) / (2.0 * h) - b.x_ddot).amax() < 1e-7);
        }
    }
}
