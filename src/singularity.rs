//! Singularity verification of a planned path (the paper's ref [5]): det J and cond J along it.

use crate::kinematics::{check_legs, jacobian_of, leg_jacobian, legs, Unreachable};
use crate::linalg::{finite, SVD_EPS, SVD_ITERATIONS};
use crate::params::Mechanism;
use crate::trajectory::Trajectory;
use nalgebra::{Matrix6, Vector6};

/// det J and cond J = σ_max / σ_min of the leg Jacobian at a pose.
pub fn measure(m: &Mechanism, x: &Vector6<f64>) -> (f64, f64) {
    let j = leg_jacobian(m, x);
    (j.determinant(), condition(&j))
}

/// cond J = σ_max / σ_min (∞ if singular, not finite, or if the SVD does not converge).
pub fn condition(j: &Matrix6<f64>) -> f64 {
    if !finite(j) {
        return f64::INFINITY;
    }
    let Some(svd) = j.try_svd(false, false, SVD_EPS, SVD_ITERATIONS) else {
        return f64::INFINITY;
    };
    let s = svd.singular_values;
    let (max, min) = (s.max(), s.min());
    if min > 0.0 {
        max / min
    } else {
        f64::INFINITY
    }
}

/// A place on the path: its fraction s ∈ [0, 1] of the way (the cubic's s(t/t_f)) and its time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint {
    pub fraction: f64,
    pub time: f64,
}

/// What a sampled path shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    pub samples: usize,
    pub min_abs_det: f64,
    pub min_abs_det_at: PathPoint,
    pub max_cond: f64,
    pub max_cond_at: PathPoint,
    /// Every sign change of det J, located to 1e-12 s.
    pub crossings: Vec<PathPoint>,
}

impl Report {
    pub fn is_clean(&self) -> bool {
        self.crossings.is_empty()
    }
}

impl std::fmt::Display for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "min |det J| = {:.4e} at t = {:.4} s ({:.1} % of the path), max cond J = {:.4e} at t = {:.4} s",
            self.min_abs_det,
            self.min_abs_det_at.time,
            100.0 * self.min_abs_det_at.fraction,
            self.max_cond,
            self.max_cond_at.time,
        )?;
        for c in &self.crossings {
            write!(
                f,
                "; det J changes sign at t = {:.6} s ({:.2} % of the path): the path crosses a platform singularity",
                c.time,
                100.0 * c.fraction
            )?;
        }
        Ok(())
    }
}

/// Samples the path at `samples` + 1 equal time steps over [0, t_f] and bisects each sign change of det J.
/// Fails with the time and the leg at the first unreachable pose.
pub fn check(
    m: &Mechanism,
    path: &Trajectory,
    samples: usize,
) -> Result<Report, (f64, Unreachable)> {
    let tf = path.duration;
    let point = |t: f64| PathPoint {
        fraction: {
            let tau = (t / tf).clamp(0.0, 1.0);
            tau * tau * (3.0 - 2.0 * tau)
        },
        time: t,
    };
    let det_at = |t: f64| measure(m, &path.at(t).x).0;
    let mut report = Report {
        samples: samples + 1,
        min_abs_det: f64::INFINITY,
        min_abs_det_at: point(0.0),
        max_cond: 0.0,
        max_cond_at: point(0.0),
        crossings: Vec::new(),
    };
    let mut previous: Option<(f64, f64)> = None;
    for k in 0..=samples {
        let t = tf * k as f64 / samples as f64;
        let zero = Vector6::zeros();
        let legs = legs(m, &path.at(t).x, &zero, &zero);
        check_legs(&legs).map_err(|e| (t, e))?;
        let j = jacobian_of(&legs);
        let (det, cond) = (j.determinant(), condition(&j));
        if det.abs() < report.min_abs_det {
            report.min_abs_det = det.abs();
            report.min_abs_det_at = point(t);
        }
        if cond > report.max_cond {
            report.max_cond = cond;
            report.max_cond_at = point(t);
        }
        if let Some((t0, det0)) = previous {
            if det0.signum() != det.signum() {
                let (mut a, mut b) = (t0, t);
                // To 1e-12 s, or to adjacent floats on a long path: at most 200 halvings.
                for _ in 0..200 {
                    let mid = 0.5 * (a + b);
                    if b - a <= 1e-12 || mid <= a || mid >= b {
                        break;
                    }
                    if det_at(mid).signum() == det0.signum() {
                        a = mid;
                    } else {
                        b = mid;
                    }
                }
                report.crossings.push(point(0.5 * (a + b)));
            }
        }
        previous = Some((t, det));
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{halfway_end, paper_end, paper_start};

    fn path(end: Vector6<f64>, duration: f64) -> Trajectory {
        Trajectory {
            start: paper_start(),
            end,
            duration,
            target: None,
        }
    }

    #[test]
    fn the_papers_path_crosses_a_singularity_near_86_percent() {
        let m = Mechanism::default();
        let fast = check(&m, &path(paper_end(), 1.0), 1000).unwrap();
        assert_eq!(fast.crossings.len(), 1, "{fast}");
        let c = fast.crossings[0];
        assert!((0.85..0.87).contains(&c.fraction), "{fast}");
        assert!((0.76..0.78).contains(&c.time), "{fast}");
        assert!(measure(&m, &path(paper_end(), 1.0).at(c.time).x).0.abs() < 1e-9);
        let slow = check(&m, &path(paper_end(), 2.0), 1000).unwrap();
        assert!((slow.crossings[0].fraction - c.fraction).abs() < 1e-9);
        assert!((slow.crossings[0].time - 2.0 * c.time).abs() < 1e-9);
    }

    #[test]
    fn the_halfway_path_is_clean() {
        let m = Mechanism::default();
        let r = check(&m, &path(halfway_end(), 1.0), 1000).unwrap();
        assert!(r.is_clean(), "{r}");
        assert!(r.max_cond < 100.0, "{r}");
    }

    #[test]
    fn condition_refuses_non_finite_and_huge_matrices_in_bounded_time() {
        assert_eq!(condition(&Matrix6::from_element(f64::NAN)), f64::INFINITY);
        let mut j = Matrix6::identity();
        j[(1, 2)] = 1e154;
        j[(4, 0)] = -1e154;
        assert!(condition(&j) > 1e100);
        j[(3, 3)] = f64::INFINITY;
        assert_eq!(condition(&j), f64::INFINITY);
    }

    #[test]
    fn a_crossing_on_a_very_long_path_is_located_in_bounded_time() {
        let m = Mechanism::default();
        let r = check(&m, &path(paper_end(), 1e9), 200).unwrap();
        assert_eq!(r.crossings.len(), 1);
        assert!((r.crossings[0].fraction - 0.8616).abs() < 1e-3, "{r}");
    }

    #[test]
    fn an_unreachable_path_names_the_time() {
        let m = Mechanism::default();
        let mut end = paper_start();
        end[2] = -2.0;
        let (t, e) = check(&m, &path(end, 1.0), 100).unwrap_err();
        assert!(t > 0.0 && t < 1.0);
        assert!(matches!(e, Unreachable::Leg { .. }));
    }
}
