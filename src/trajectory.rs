//! The planned path (Section 5): each pose coordinate follows a cubic with zero end velocities, then holds.

use crate::kinematics::{check_pose, legs};
use crate::numbers::{List, Num, SigList};
use crate::params::{check, Mechanism, Param, ParamError};
use crate::scalar::{lift, Real};
use crate::sim::Input;
use nalgebra::Vector6;

/// A cubic rest-to-rest path in the six pose coordinates x = (p, c), or a target set from outside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trajectory {
    pub start: Vector6<f64>,
    pub end: Vector6<f64>,
    /// t_f (s).
    pub duration: f64,
    /// The external target in place of the cubic (docs/model.md, "External target"): over a step
    /// it follows its Taylor polynomial x + ẋ (t − t_c) + ẍ (t − t_c)² / 2.
    pub target: Option<Input<6>>,
}

/// The path's pose and its first two time derivatives at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference<T = f64> {
    pub x: Vector6<T>,
    pub x_dot: Vector6<T>,
    pub x_ddot: Vector6<T>,
}

impl Trajectory {
    /// The duration in its range, and both poses reachable.
    pub fn validate(&self, m: &Mechanism) -> Result<(), ParamError> {
        check(Param::Duration, self.duration, " s")?;
        check_pose(m, Param::Start(None), &self.start)?;
        check_pose(m, Param::End(None), &self.end)?;
        match &self.target {
            Some(u) => check_target(m, u),
            None => Ok(()),
        }
    }
}

/// The target's polynomial at t; out of line, to keep the cubic's `at` small.
#[inline(never)]
fn target_at<T: Real>(u: &Input<6>, t: T) -> Reference<T> {
    let (x, x_dot, x_ddot) = u.taylor(t);
    Reference { x, x_dot, x_ddot }
}

/// The target's pose reachable, its rate and acceleration in their ranges (`Param::range`);
/// the error names the target's element.
pub fn check_target(m: &Mechanism, u: &Input<6>) -> Result<(), ParamError> {
    check_pose(m, Param::Target(None), &u.value)?;
    let zero = Vector6::zeros();
    let lengths = Vector6::from(legs(m, &u.value, &zero, &zero).map(|l| l.l));
    if m.stroke.margin(&lengths) < 0.0 {
        return Err(ParamError::new(
            Param::Target(None),
            format!(
                "the pose {} puts a leg outside its stroke [{}, {}] m: leg lengths {}",
                List(u.value.as_slice()),
                Num(m.stroke.min),
                Num(m.stroke.max),
                SigList(lengths.as_slice())
            ),
        ));
    }
    let (_, rate, acc) = u.derivatives.unwrap_or_default();
    for i in 0..6 {
        let (r, a) = (Param::TargetRate(i), Param::TargetAcc(i));
        check(r, rate[i], " (m/s or 1/s)")?;
        check(a, acc[i], " (m/s2 or 1/s2)")?;
    }
    Ok(())
}

impl Trajectory {
    /// The target at time t, checked as `check_target` (nothing to check without a target).
    pub fn check_target_at(&self, m: &Mechanism, t: f64) -> Result<(), ParamError> {
        let Some(u) = &self.target else {
            return Ok(());
        };
        let (x, x_dot, x_ddot) = u.taylor(t);
        check_target(
            m,
            &Input {
                value: x,
                derivatives: Some((t, x_dot, x_ddot)),
            },
        )
    }

    /// The cubic from `start` to `end` in `duration`.
    pub fn cubic(start: Vector6<f64>, end: Vector6<f64>, duration: f64) -> Self {
        Self {
            start,
            end,
            duration,
            target: None,
        }
    }

    /// The pose the path starts from: the target's, or the cubic's start.
    pub fn initial(&self) -> Vector6<f64> {
        self.target.map_or(self.start, |u| u.value)
    }

    /// s(τ) = 3τ² − 2τ³ on τ = t / t_f ∈ [0, 1], constant outside; or the target's polynomial. In
    /// the scalar of t (a dual t gives the path's time derivatives exactly).
    pub fn at<T: Real>(&self, t: T) -> Reference<T> {
        if let Some(u) = &self.target {
            return target_at(u, t);
        }
        // Right-continuous: at t = 0 the path already accelerates, at t_f it already holds.
        self.cubic_at(t, (0.0..self.duration).contains(&t.value()))
    }

    /// (s, ṡ, s̈) of the cubic at t (`at`'s right-continuous piece), so that x_d = start + d s,
    /// ẋ_d = d ṡ, ẍ_d = d s̈ with d = end − start; `None` for a target.
    #[inline]
    pub fn profile<T: Real>(&self, t: T) -> Option<(T, T, T)> {
        let moving = (0.0..self.duration).contains(&t.value());
        self.target.is_none().then(|| self.profile_at(t, moving))
    }

    /// (s, ṡ, s̈) at t, on the moving piece or on a hold.
    #[inline]
    fn profile_at<T: Real>(&self, t: T, moving: bool) -> (T, T, T) {
        let tf = self.duration;
        let tau = if moving {
            t / tf
        } else {
            T::from((t.value() / tf).clamp(0.0, 1.0))
        };
        let s = tau * tau * (T::from(3.0) - tau * 2.0);
        if moving {
            (
                s,
                tau * 6.0 * (T::one() - tau) / tf,
                (T::one() - tau * 2.0) * 6.0 / (tf * tf),
            )
        } else {
            (s, T::zero(), T::zero())
        }
    }

    /// The cubic's pose and derivatives at t, on its moving piece or on a hold.
    fn cubic_at<T: Real>(&self, t: T, moving: bool) -> Reference<T> {
        let (s, s_dot, s_ddot) = self.profile_at(t, moving);
        let (start, d): (Vector6<T>, Vector6<T>) =
            (lift(&self.start), lift(&(self.end - self.start)));
        Reference {
            x: start + d * s,
            x_dot: d * s_dot,
            x_ddot: d * s_ddot,
        }
    }

    /// The first instant after t at which the path's acceleration jumps: 0 or t_f for the cubic;
    /// none for a target, whose polynomial changes only where it is set.
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        if self.target.is_some() {
            return None;
        }
        [0.0, self.duration].into_iter().find(|&b| b > t)
    }

    /// The path as the stages of a step that ends on the breakpoint `b` see it at b: the left limit
    /// there (pose, rate and acceleration of the piece that ends at b; `at` gives the right one), as
    /// a target polynomial anchored at b, continuing that piece beyond b to second order. Only at
    /// and just past b is it this path's piece.
    pub fn left_limit(&self, b: f64) -> Trajectory {
        if self.target.is_some() {
            return *self;
        }
        let r = self.cubic_at(b, 0.0 < b && b <= self.duration);
        Trajectory {
            target: Some(Input {
                value: r.x,
                derivatives: Some((b, r.x_dot, r.x_ddot)),
            }),
            ..*self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{halfway_end, paper_start};

    fn path() -> Trajectory {
        Trajectory::cubic(paper_start(), halfway_end(), 1.3)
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

    /// At each breakpoint `at` gives the right limit and `left_limit` the left one: both the
    /// limits of `at` from their side (within the cubic's third-order term).
    #[test]
    fn breakpoints_have_both_limits() {
        let tr = path();
        assert_eq!(tr.next_breakpoint(-1.0), Some(0.0));
        assert_eq!(tr.next_breakpoint(0.0), Some(1.3));
        assert_eq!(tr.next_breakpoint(1.3), None);
        let h = 1e-6;
        for b in [0.0, 1.3] {
            let (before, after) = (tr.at(b - h), tr.at(b + h));
            let (left, right) = (tr.left_limit(b).at(b), tr.at(b));
            for (one_side, limit) in [(before, left), (after, right)] {
                assert!((one_side.x - limit.x).amax() < 1e-11);
                assert!((one_side.x_dot - limit.x_dot).amax() < 1e-5);
                assert!((one_side.x_ddot - limit.x_ddot).amax() < 1e-4);
            }
            // The acceleration jumps by 6 d / t_f² at both ends.
            let jump = (right.x_ddot - left.x_ddot).amax();
            let expected = 6.0 * (tr.end - tr.start).amax() / (1.3 * 1.3);
            assert!(
                (jump - expected).abs() < 1e-12 * expected,
                "{jump} {expected}"
            );
        }
        let target = Trajectory {
            target: Some(Input::held(tr.end)),
            ..tr
        };
        assert_eq!(target.next_breakpoint(0.5), None);
        assert_eq!(target.left_limit(1.3), target);
    }
}
