//! Singularity verification of a planned path (the paper's ref \[5\]): det J and cond J along it.

use crate::kinematics::{leg_jacobian, Unreachable};
use crate::linalg::{finite, SVD_EPS, SVD_ITERATIONS};
use crate::params::{Mechanism, Points};
use crate::rotation::{omega_map, rotation};
use crate::trajectory::Trajectory;
use nalgebra::{Matrix6, Vector3, Vector6};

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

/// The leg Jacobian at a pose alone, rows [u_iᵀ, (R a_i × u_i)ᵀ] as `jacobian_of` builds them, without
/// the legs' rates and angles: what each sample of the path check and each step's guard need. Fails as
/// `check_legs` does.
pub fn pose_jacobian(points: &Points, x: &Vector6<f64>) -> Result<Matrix6<f64>, Unreachable> {
    rows(points, x, |_, _, _, _| ())
}

/// `pose_jacobian` and, in the same pass, the legs' lengths and rates at the pose x moving with ẋ
/// (as `kinematics::lengths_and_rates` gives them, to the bit). The step checks take these from the
/// right-hand side's last evaluation (`sim::checks`); this one pass is what the tests hold them to.
#[cfg(test)]
#[allow(clippy::type_complexity)]
pub fn jacobian_and_legs(
    points: &Points,
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
) -> Result<(Matrix6<f64>, Vector6<f64>, Vector6<f64>), Unreachable> {
    let rate = leg_rate(x, x_dot);
    let (mut l, mut l_dot) = (Vector6::zeros(), Vector6::zeros());
    let j = rows(points, x, |i, r, u, length| {
        l[i] = length;
        l_dot[i] = rate(r, u);
    })?;
    Ok((j, l, l_dot))
}

/// The legs' rates of `jacobian_and_legs` at the pose x moving with ẋ, from the Jacobian J, the legs'
/// lengths l and their top joints r (`r[k][i]`) that the reduced dynamics computed at x
/// (`reduced::Dynamics::new`, the same numbers to the bit): refused as `rows` refuses.
pub fn leg_rates_at(
    j: &Matrix6<f64>,
    l: &Vector6<f64>,
    r: &[[f64; 6]; 3],
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
) -> Result<Vector6<f64>, Unreachable> {
    let rate = leg_rate(x, x_dot);
    let mut l_dot = Vector6::zeros();
    for i in 0..6 {
        let u = Vector3::new(j[(i, 0)], j[(i, 1)], j[(i, 2)]);
        reachable(i, l[i], &u)?;
        l_dot[i] = rate(&Vector3::new(r[0][i], r[1][i], r[2][i]), &u);
    }
    Ok(l_dot)
}

/// l̇_i = u_i · (ṗ + ω × r_i) at the pose x moving with ẋ, from leg i's top joint r_i and direction u_i.
fn leg_rate(
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
) -> impl Fn(&Vector3<f64>, &Vector3<f64>) -> f64 {
    let (c, c_dot): (Vector3<f64>, Vector3<f64>) =
        (x.fixed_rows::<3>(3).into(), x_dot.fixed_rows::<3>(3).into());
    let p_dot: Vector3<f64> = x_dot.fixed_rows::<3>(0).into();
    let omega = omega_map(&c) * c_dot;
    move |r, u| u.dot(&(p_dot + omega.cross(r)))
}

/// Leg i (of length l along u) is in the workspace: not degenerate, and its top above its base.
fn reachable(i: usize, l: f64, u: &Vector3<f64>) -> Result<(), Unreachable> {
    if l > 1e-9 && u.z > 1e-9 {
        Ok(())
    } else {
        Err(Unreachable::Leg {
            leg: i + 1,
            length: l,
            u_z: u.z,
        })
    }
}

/// The Jacobian's rows at x; `leg(i, R a_i, u_i, l_i)` sees each leg on the way.
#[inline(always)]
fn rows(
    points: &Points,
    x: &Vector6<f64>,
    mut leg: impl FnMut(usize, &Vector3<f64>, &Vector3<f64>, f64),
) -> Result<Matrix6<f64>, Unreachable> {
    let p: Vector3<f64> = x.fixed_rows::<3>(0).into();
    let rot = rotation(&x.fixed_rows::<3>(3).into());
    let mut j = Matrix6::zeros();
    for i in 0..6 {
        let r = rot * points.a[i];
        let d = (p + r) - points.b[i];
        let l = d.norm();
        let u = d / l;
        reachable(i, l, &u)?;
        leg(i, &r, &u, l);
        let w = r.cross(&u);
        for k in 0..3 {
            j[(i, k)] = u[k];
            j[(i, 3 + k)] = w[k];
        }
    }
    Ok(j)
}

/// det J by the LU below (the guard's sign test on every accepted step), without keeping the factors:
/// the same eliminations in the same order, each applied down a column of J's own storage, unrolled.
pub fn determinant(j: &Matrix6<f64>) -> f64 {
    let mut col: [[f64; 6]; 6] = (*j).into();
    let mut det = 1.0;
    macro_rules! eliminate {
        ($($c:literal)*) => {$({
            const C: usize = $c;
            let pivot = pivot_row(C, |r| col[C][r]);
            if pivot != C {
                for k in &mut col[C..] {
                    k.swap(pivot, C);
                }
                det = -det;
            }
            let d = col[C][C];
            det *= d;
            if d != 0.0 {
                let mut f = [0.0; 6];
                for r in C + 1..6 {
                    f[r] = col[C][r] / d;
                }
                for k in &mut col[C + 1..] {
                    let top = k[C];
                    for r in C + 1..6 {
                        k[r] -= f[r] * top;
                    }
                }
            }
        })*};
    }
    eliminate!(0 1 2 3 4);
    // The last column has no row below to pivot with or eliminate.
    det * col[5][5]
}

/// The row of the pivot in column `c` (`value(r)` at row r ≥ c): the last of the largest in
/// magnitude, as `Iterator::max_by` picks under `total_cmp` (as `Lu::new` does).
fn pivot_row(c: usize, value: impl Fn(usize) -> f64) -> usize {
    // |v|'s bits as integers: `total_cmp`'s order on values without a sign (NaN above ∞).
    let magnitude = |r| value(r).abs().to_bits();
    let (mut pivot, mut largest) = (c, magnitude(c));
    for r in c + 1..6 {
        let m = magnitude(r);
        if m >= largest {
            (pivot, largest) = (r, m);
        }
    }
    pivot
}

/// P J = L U with partial pivoting, for det J and the solves with J and Jᵀ of the condition estimate.
struct Lu {
    lu: Matrix6<f64>,
    perm: [usize; 6],
    det: f64,
}

impl Lu {
    fn new(mut lu: Matrix6<f64>) -> Self {
        let mut perm = [0, 1, 2, 3, 4, 5];
        let mut det = 1.0;
        for c in 0..6 {
            let pivot = (c..6)
                .max_by(|&a, &b| lu[(a, c)].abs().total_cmp(&lu[(b, c)].abs()))
                .unwrap_or(c);
            if pivot != c {
                lu.swap_rows(pivot, c);
                perm.swap(pivot, c);
                det = -det;
            }
            let d = lu[(c, c)];
            det *= d;
            if d == 0.0 {
                continue;
            }
            for r in c + 1..6 {
                let f = lu[(r, c)] / d;
                lu[(r, c)] = f;
                for k in c + 1..6 {
                    lu[(r, k)] -= f * lu[(c, k)];
                }
            }
        }
        Self { lu, perm, det }
    }

    /// J⁻¹ b.
    fn solve(&self, b: &Vector6<f64>) -> Vector6<f64> {
        let a = &self.lu;
        let mut y = Vector6::from_fn(|i, _| b[self.perm[i]]);
        for r in 0..6 {
            for k in 0..r {
                y[r] -= a[(r, k)] * y[k];
            }
        }
        for r in (0..6).rev() {
            for k in r + 1..6 {
                y[r] -= a[(r, k)] * y[k];
            }
            y[r] /= a[(r, r)];
        }
        y
    }

    /// J⁻ᵀ b (Jᵀ = Uᵀ Lᵀ P).
    fn solve_transpose(&self, b: &Vector6<f64>) -> Vector6<f64> {
        let a = &self.lu;
        let mut z = *b;
        for r in 0..6 {
            for k in 0..r {
                z[r] -= a[(k, r)] * z[k];
            }
            z[r] /= a[(r, r)];
        }
        for r in (0..6).rev() {
            for k in r + 1..6 {
                z[r] -= a[(k, r)] * z[k];
            }
        }
        let mut y = Vector6::zeros();
        for (i, &p) in self.perm.iter().enumerate() {
            y[p] = z[i];
        }
        y
    }
}

/// The largest eigenvalue of Aᵀ A by power iteration from the unit vector `v` (left at its eigenvector):
/// the Rayleigh quotient |A v|², a lower bound that converges quadratically in the vector's error. `None`
/// if it has not settled to 1e-11 in 60 iterations or is not finite.
fn power(
    a: impl Fn(&Vector6<f64>) -> Vector6<f64>,
    at: impl Fn(&Vector6<f64>) -> Vector6<f64>,
    v: &mut Vector6<f64>,
) -> Option<f64> {
    let mut previous = f64::NAN;
    for _ in 0..60 {
        let w = a(v);
        let rho = w.norm_squared();
        let next = at(&w);
        let n = next.norm();
        if !(rho.is_finite() && n.is_finite() && n > 0.0) {
            return None;
        }
        *v = next / n;
        if (rho - previous).abs() <= 1e-11 * rho {
            return Some(rho);
        }
        previous = rho;
    }
    None
}

/// cond J along a path: σ_max² and σ_min⁻² by power iteration on Jᵀ J and J⁻¹ J⁻ᵀ, each started from
/// the previous sample's singular vector (the path is smooth, so a few iterations settle); the SVD where
/// they do not.
struct Condition {
    v_max: Vector6<f64>,
    v_min: Vector6<f64>,
}

impl Condition {
    fn new() -> Self {
        let v = Vector6::from_element(1.0 / 6f64.sqrt());
        Self { v_max: v, v_min: v }
    }

    fn at(&mut self, j: &Matrix6<f64>, lu: &Lu) -> f64 {
        if lu.det == 0.0 || !lu.det.is_finite() {
            return condition(j);
        }
        let max = power(|v| j * v, |w| j.tr_mul(w), &mut self.v_max);
        let min = power(|v| lu.solve_transpose(v), |w| lu.solve(w), &mut self.v_min);
        match (max, min) {
            (Some(max), Some(inv_min)) => (max * inv_min).sqrt(),
            _ => {
                *self = Self::new();
                condition(j)
            }
        }
    }
}

/// Samples the path at `samples` + 1 equal time steps over [0, t_f] and bisects each sign change of det J.
/// The largest cond J of the samples is the SVD's at the sample the estimate picks.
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
    let points = m.points();
    let jacobian = |t: f64| pose_jacobian(&points, &path.at(t).x).map_err(|e| (t, e));
    let det_at = |t: f64| jacobian(t).map_or(f64::NAN, |j| Lu::new(j).det);
    let mut report = Report {
        samples: samples + 1,
        min_abs_det: f64::INFINITY,
        min_abs_det_at: point(0.0),
        max_cond: 0.0,
        max_cond_at: point(0.0),
        crossings: Vec::new(),
    };
    let mut estimate = Condition::new();
    let mut max_cond_j = None;
    let mut previous: Option<(f64, f64)> = None;
    for k in 0..=samples {
        let t = tf * k as f64 / samples as f64;
        let j = jacobian(t)?;
        let lu = Lu::new(j);
        let (det, cond) = (lu.det, estimate.at(&j, &lu));
        if det.abs() < report.min_abs_det {
            report.min_abs_det = det.abs();
            report.min_abs_det_at = point(t);
        }
        if cond > report.max_cond {
            report.max_cond = cond;
            report.max_cond_at = point(t);
            max_cond_j = Some(j);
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
    if let Some(j) = max_cond_j {
        report.max_cond = condition(&j);
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One pass gives the Jacobian and the legs as their own functions do, to the bit.
    #[test]
    fn jacobian_and_legs_match_their_functions() {
        let m = Mechanism::default();
        let path = Trajectory::cubic(paper_start(), halfway_end(), 1.0);
        for t in [0.0, 0.2, 0.5, 0.9] {
            let r = path.at(t);
            let x_dot = r.x_dot + Vector6::new(0.1, -0.2, 0.05, 0.3, -0.1, 0.2);
            let (j, l, l_dot) = jacobian_and_legs(&m.points(), &r.x, &x_dot).unwrap();
            assert_eq!(j, pose_jacobian(&m.points(), &r.x).unwrap());
            let (l_ref, l_dot_ref) = crate::kinematics::lengths_and_rates(&m, &r.x, &x_dot);
            assert_eq!((l, l_dot), (l_ref, l_dot_ref));
            // l̇ = J (ṗ, ω): the rows are the legs' directions and moment arms.
            let c: Vector3<f64> = r.x.fixed_rows::<3>(3).into();
            let omega = omega_map(&c) * x_dot.fixed_rows::<3>(3);
            let twist = Vector6::new(x_dot[0], x_dot[1], x_dot[2], omega[0], omega[1], omega[2]);
            assert!((j * twist - l_dot).amax() < 1e-14);
        }
        let far = Vector6::new(0.0, 0.0, -5.0, 0.0, 0.0, 0.0);
        assert!(jacobian_and_legs(&m.points(), &far, &Vector6::zeros()).is_err());
    }

    /// The guard's determinant is the LU's, bit for bit, and nalgebra's to rounding, also with
    /// equal pivots and a zero one.
    #[test]
    fn determinant_is_the_lus() {
        let m = Mechanism::default();
        let mut js = vec![Matrix6::from_fn(|r, c| if r == c { 1.0 } else { 0.0 })];
        js.push(Matrix6::from_fn(
            |r, c| if (r + c) % 2 == 0 { 1.0 } else { -1.0 },
        ));
        js.push(Matrix6::from_fn(|r, c| ((r * 7 + c * 3) % 5) as f64 - 2.0));
        for t in [0.0, 0.3, 0.7, 1.0] {
            let x = Trajectory::cubic(
                crate::kinematics::paper_start(),
                crate::kinematics::halfway_end(),
                1.0,
            )
            .at(t)
            .x;
            js.push(leg_jacobian(&m, &x));
        }
        for j in &js {
            let (det, lu) = (determinant(j), Lu::new(*j).det);
            assert_eq!(det.to_bits(), lu.to_bits(), "{j}");
            assert!(
                (det - j.determinant()).abs() <= 1e-12 * j.norm().powi(6),
                "{det} {}",
                j.determinant()
            );
        }
    }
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

    /// The SVD at every sample, for the paths that reach near the singularity and stay clear of it.
    #[test]
    fn the_estimated_condition_is_the_svds_at_every_sample() {
        let m = Mechanism::default();
        for (end, n) in [
            (paper_end(), 200),
            (halfway_end(), 200),
            (paper_end(), 1000),
        ] {
            let p = path(end, 1.0);
            let r = check(&m, &p, n).unwrap();
            let mut estimate = Condition::new();
            let (mut max, mut at) = (0.0, 0.0);
            for k in 0..=n {
                let t = k as f64 / n as f64;
                let j = leg_jacobian(&m, &p.at(t).x);
                let lu = Lu::new(j);
                assert!((lu.det - j.determinant()).abs() <= 1e-12 * j.norm().powi(6));
                let b = Vector6::new(0.3, -1.0, 2.0, 0.5, -0.7, 1.1);
                assert!((j * lu.solve(&b) - b).norm() < 1e-9 * r.max_cond);
                assert!((j.transpose() * lu.solve_transpose(&b) - b).norm() < 1e-9 * r.max_cond);
                let svd = condition(&j);
                assert!((estimate.at(&j, &lu) - svd).abs() < 1e-9 * svd, "t = {t}");
                if svd > max {
                    (max, at) = (svd, t);
                }
            }
            assert_eq!((r.max_cond, r.max_cond_at.time), (max, at), "{r}");
        }
    }

    /// The located time against a second determinant (nalgebra's LU of the full legs' Jacobian).
    #[test]
    fn the_crossing_is_where_the_legs_determinant_changes_sign() {
        let m = Mechanism::default();
        let p = path(paper_end(), 1.0);
        let c = check(&m, &p, 200).unwrap().crossings[0];
        let det = |t: f64| measure(&m, &p.at(t).x).0;
        assert!(
            det(c.time - 1e-11) * det(c.time + 1e-11) < 0.0,
            "{}",
            c.time
        );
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
