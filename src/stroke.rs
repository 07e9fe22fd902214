//! The legs' stroke and velocity limits (docs/model.md, "Stroke limits"): the margin to them, the
//! crossing of a limit located inside an integrator step, and the planned path's check.

use crate::kinematics::lengths_and_rates;
use crate::numbers::{Fixed, Num, Sig};
use crate::params::{check, limits, Mechanism, Param, ParamError};
use crate::trajectory::Trajectory;
use nalgebra::Vector6;

/// The limits every leg shares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    /// The shortest leg (m).
    pub min: f64,
    /// The longest leg (m).
    pub max: f64,
    /// The largest |l̇| (m/s); 0 = none.
    pub velocity_max: f64,
}

impl Default for Stroke {
    /// The actuator's range, docs/model.md, "Stroke limits".
    fn default() -> Self {
        Self {
            min: 1.55,
            max: 2.40,
            velocity_max: 0.0,
        }
    }
}

/// Which limit a leg left.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    Min,
    Max,
    Velocity,
}

/// Where a leg leaves its limits: leg `leg` (0-based) reaches `bound` at `time`, and has `value` at
/// `step_end` (a length in m, or |l̇| in m/s for the velocity limit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    pub leg: usize,
    pub limit: Limit,
    pub bound: f64,
    pub time: f64,
    pub value: f64,
    pub step_end: f64,
}

impl std::fmt::Display for Crossing {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (what, unit) = match self.limit {
            Limit::Min => ("length reached the stroke's lower limit", "m"),
            Limit::Max => ("length reached the stroke's upper limit", "m"),
            Limit::Velocity => ("extension rate reached the velocity limit", "m/s"),
        };
        write!(
            f,
            "leg {} left its stroke at t = {} s: its {what} {} {unit} (leg {}: {} {unit} at t = {} s)",
            self.leg + 1,
            Fixed(self.time, 12),
            Num(self.bound),
            self.leg + 1,
            Sig(self.value),
            Fixed(self.step_end, 12)
        )
    }
}

/// Leg lengths and rates at a time.
pub type LegState = (f64, Vector6<f64>, Vector6<f64>);

impl Stroke {
    /// Each in its range (`Param::range`), and max above min.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(Param::StrokeMin, self.min, " m")?;
        check(Param::StrokeMax, self.max, " m")?;
        if self.max <= self.min {
            return Err(ParamError::new(
                Param::StrokeMax,
                format!(
                    "must be > the stroke's lower limit ({}) and <= {} m, got {}",
                    Num(self.min),
                    Num(limits::LENGTH),
                    Num(self.max)
                ),
            ));
        }
        check(Param::VelocityMax, self.velocity_max, " m/s (0 = none)")
    }

    /// The smallest distance of any leg to a stroke limit (m), negative outside.
    pub fn margin(&self, l: &Vector6<f64>) -> f64 {
        l.iter()
            .map(|l| (l - self.min).min(self.max - l))
            .fold(f64::INFINITY, f64::min)
    }

    /// velocity_max − max |l̇| (m/s), negative past the limit; 1 if there is none (an event
    /// indicator that never changes sign).
    pub fn velocity_margin(&self, l_dot: &Vector6<f64>) -> f64 {
        if self.velocity_max > 0.0 {
            self.velocity_max - l_dot.amax()
        } else {
            1.0
        }
    }

    /// The first limit leg i violates at (l, l̇), if any: the stroke before the velocity.
    fn violation(&self, l: &Vector6<f64>, l_dot: &Vector6<f64>, i: usize) -> Option<Limit> {
        let [below, above, fast] = self.outside(l[i], l_dot[i]);
        if below {
            Some(Limit::Min)
        } else if above {
            Some(Limit::Max)
        } else if fast {
            Some(Limit::Velocity)
        } else {
            None
        }
    }

    /// The three limit tests at (l, l̇): below the stroke, above it, faster than allowed (no
    /// velocity limit at 0). A NaN fails none of them.
    #[inline(always)]
    fn outside(&self, l: f64, l_dot: f64) -> [bool; 3] {
        let v_max = if self.velocity_max > 0.0 {
            self.velocity_max
        } else {
            f64::INFINITY
        };
        [l < self.min, l > self.max, l_dot.abs() > v_max]
    }

    fn bound(&self, limit: Limit) -> f64 {
        match limit {
            Limit::Min => self.min,
            Limit::Max => self.max,
            Limit::Velocity => self.velocity_max,
        }
    }

    /// The first leg outside its limits at `end`, with the crossing located after `start` (the last
    /// state inside): a length on the cubic Hermite interpolant of (l, l̇) at both ends (error
    /// O(h⁴)), a rate linearly. The earliest crossing of all legs.
    pub fn locate(&self, start: &LegState, end: &LegState) -> Option<Crossing> {
        let (t0, l0, v0) = start;
        let (t1, l1, v1) = end;
        // Nearly every step: every leg inside, `outside`'s tests over the six without a branch.
        let inside = |ok, (&l, &v): (&f64, &f64)| {
            let [below, above, fast] = self.outside(l, v);
            ok & !below & !above & !fast
        };
        if l1.iter().zip(v1.iter()).fold(true, inside) {
            return None;
        }
        let h = t1 - t0;
        let hermite = |i: usize, s: f64| {
            let (s2, s3) = (s * s, s * s * s);
            (2.0 * s3 - 3.0 * s2 + 1.0) * l0[i]
                + (s3 - 2.0 * s2 + s) * h * v0[i]
                + (-2.0 * s3 + 3.0 * s2) * l1[i]
                + (s3 - s2) * h * v1[i]
        };
        // A plain loop: on nearly every step no leg is outside, and nothing more is done.
        let mut first: Option<Crossing> = None;
        for i in 0..6 {
            let Some(limit) = self.violation(l1, v1, i) else {
                continue;
            };
            let bound = self.bound(limit);
            let (value, s) = match limit {
                Limit::Velocity => {
                    let (a, b) = (v0[i].abs(), v1[i].abs());
                    (b, if b > a { (bound - a) / (b - a) } else { 1.0 })
                }
                _ => {
                    let outside = |s: f64| (hermite(i, s) - bound) * (l1[i] - bound) > 0.0;
                    (l1[i], bisect(0.0, 1.0, 1e-15, outside))
                }
            };
            let time = t0 + s.clamp(0.0, 1.0) * h;
            // The earliest, the first of equals (as `min_by` picks under `total_cmp`).
            if first.is_none_or(|f| time.total_cmp(&f.time).is_lt()) {
                first = Some(Crossing {
                    leg: i,
                    limit,
                    bound,
                    time,
                    value,
                    step_end: *t1,
                });
            }
        }
        first
    }

    /// The first place where the planned path leaves the limits: sampled at `samples` + 1 equal
    /// times, the first violation bisected to 1e-12 s on the path's exact leg lengths and rates.
    pub fn check_path(&self, m: &Mechanism, path: &Trajectory, samples: usize) -> Option<Crossing> {
        let at = |t: f64| {
            let r = path.at(t);
            lengths_and_rates(m, &r.x, &r.x_dot)
        };
        let first = |t: f64| {
            let (l, v) = at(t);
            (0..6).find_map(|i| self.violation(&l, &v, i).map(|k| (i, k, l, v)))
        };
        let tf = path.duration;
        let mut previous = 0.0;
        for k in 0..=samples {
            let t = tf * k as f64 / samples as f64;
            if first(t).is_some() {
                let time = if k == 0 {
                    0.0
                } else {
                    previous
                        + (t - previous)
                            * bisect(0.0, 1.0, 1e-12 / (t - previous), |s| {
                                first(previous + s * (t - previous)).is_some()
                            })
                };
                let (leg, limit, l, v) = first(time).or_else(|| first(t))?;
                let value = if limit == Limit::Velocity {
                    v[leg].abs()
                } else {
                    l[leg]
                };
                return Some(Crossing {
                    leg,
                    limit,
                    bound: self.bound(limit),
                    time,
                    value,
                    step_end: time,
                });
            }
            previous = t;
        }
        None
    }
}

/// The smallest s in [a, b] with `outside(s)` (false at a, true at b), to `tol` (at most 200 halvings).
fn bisect(mut a: f64, mut b: f64, tol: f64, outside: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if b - a <= tol || mid <= a || mid >= b {
            break;
        }
        if outside(mid) {
            b = mid;
        } else {
            a = mid;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::legs;
    use crate::kinematics::{halfway_end, paper_end, paper_start};

    fn path(end: Vector6<f64>) -> Trajectory {
        Trajectory {
            start: paper_start(),
            end,
            duration: 1.0,
            target: None,
        }
    }

    fn lengths(m: &Mechanism, p: &Trajectory, t: f64) -> Vector6<f64> {
        let zero = Vector6::zeros();
        let legs = legs(m, &p.at(t).x, &zero, &zero);
        Vector6::from_fn(|i, _| legs[i].l)
    }

    #[test]
    fn the_default_stroke_holds_both_paths() {
        let m = Mechanism::default();
        for end in [halfway_end(), paper_end()] {
            assert_eq!(m.stroke.check_path(&m, &path(end), 200), None);
        }
    }

    #[test]
    fn a_lowered_upper_limit_is_crossed_where_the_path_reaches_it() {
        let mut m = Mechanism::default();
        m.stroke.max = 2.3;
        let p = path(paper_end());
        let c = m.stroke.check_path(&m, &p, 200).expect("crosses");
        assert_eq!(c.limit, Limit::Max);
        let l = lengths(&m, &p, c.time);
        assert!((l[c.leg] - 2.3).abs() < 1e-11, "{}", l[c.leg]);
        assert_eq!(c.leg, 5);
        // Inside everywhere before: the margin at a time just before is positive.
        assert!(m.stroke.margin(&lengths(&m, &p, c.time - 1e-6)) > 0.0);
        assert!(m.stroke.margin(&lengths(&m, &p, c.time + 1e-6)) < 0.0);
    }

    #[test]
    fn locate_finds_a_crossing_of_a_cubic_exactly() {
        let s = Stroke::default();
        // l(t) = 2.3 + t³, the limit 2.4 reached at t = 0.1^(1/3).
        let l = |t: f64| Vector6::from_element(2.3 + t * t * t);
        let v = |t: f64| Vector6::from_element(3.0 * t * t);
        let c = s
            .locate(&(0.3, l(0.3), v(0.3)), &(0.6, l(0.6), v(0.6)))
            .unwrap();
        assert!((c.time - 0.1f64.cbrt()).abs() < 1e-12, "{}", c.time);
        assert_eq!((c.leg, c.limit), (0, Limit::Max));
        assert_eq!(
            s.locate(&(0.0, l(0.0), v(0.0)), &(0.3, l(0.3), v(0.3))),
            None
        );
    }

    #[test]
    fn the_velocity_limit_is_located_linearly() {
        let s = Stroke {
            velocity_max: 0.5,
            ..Stroke::default()
        };
        let l = Vector6::from_element(2.0);
        let mut v1 = Vector6::zeros();
        v1[4] = -1.0;
        let c = s
            .locate(&(0.0, l, Vector6::zeros()), &(1.0, l, v1))
            .unwrap();
        assert_eq!((c.leg, c.limit), (4, Limit::Velocity));
        assert!((c.time - 0.5).abs() < 1e-15);
        assert!((s.velocity_margin(&v1) + 0.5).abs() < 1e-15);
    }

    #[test]
    fn bad_limits_are_refused_by_name() {
        let bad = [
            (
                Stroke {
                    min: 0.0,
                    ..Stroke::default()
                },
                Param::StrokeMin,
            ),
            (
                Stroke {
                    min: f64::NAN,
                    ..Stroke::default()
                },
                Param::StrokeMin,
            ),
            (
                Stroke {
                    max: 1.5,
                    ..Stroke::default()
                },
                Param::StrokeMax,
            ),
            (
                Stroke {
                    max: f64::INFINITY,
                    ..Stroke::default()
                },
                Param::StrokeMax,
            ),
            (
                Stroke {
                    velocity_max: -1.0,
                    ..Stroke::default()
                },
                Param::VelocityMax,
            ),
            (
                Stroke {
                    velocity_max: f64::NAN,
                    ..Stroke::default()
                },
                Param::VelocityMax,
            ),
        ];
        for (s, p) in bad {
            assert_eq!(s.validate().unwrap_err().param, p, "{s:?}");
        }
        assert!(Stroke::default().validate().is_ok());
    }
}
