//! What motion cueing is judged by, at a motion reference point fixed to the platform.

use crate::kinematics::PlatformMotion;
use nalgebra::{Vector3, Vector6};

/// The platform's motion seen at a point r (platform frame), all in the platform frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cues {
    /// Rᵀ (a − g), a the point's acceleration, g = (0, 0, −g) (m/s²).
    pub specific_force: Vector3<f64>,
    /// Rᵀ ω (rad/s).
    pub omega: Vector3<f64>,
    /// Rᵀ ω̇ (rad/s²): d/dt (Rᵀ ω) = Rᵀ ω̇, since Ṙᵀ ω = −Rᵀ \[ω\]× ω = 0.
    pub alpha: Vector3<f64>,
}

impl Cues {
    /// At the pose x moving with ẋ, ẍ, for the point `r` and gravity `g` (m/s², along −z).
    pub fn new(
        x: &Vector6<f64>,
        x_dot: &Vector6<f64>,
        x_ddot: &Vector6<f64>,
        r: &Vector3<f64>,
        g: f64,
    ) -> Self {
        let pm = PlatformMotion::new(x, x_dot, x_ddot);
        let (w, w_dot) = (pm.omega, pm.omega_dot);
        let rr = pm.rot * r;
        // a = p̈ + ω̇ × r + ω × (ω × r), r in the base frame.
        let a = pm.p_ddot + w_dot.cross(&rr) + w.cross(&w.cross(&rr));
        let rt = pm.rot.transpose();
        Self {
            specific_force: rt * (a - Vector3::new(0.0, 0.0, -g)),
            omega: rt * w,
            alpha: rt * w_dot,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::rotation;

    fn at(t: f64) -> (Vector6<f64>, Vector6<f64>, Vector6<f64>) {
        // A smooth motion with every coordinate moving.
        let x =
            Vector6::from_fn(|i, _| 0.1 * (i as f64 + 1.0) * (t * (1.0 + 0.3 * i as f64)).sin());
        let v = Vector6::from_fn(|i, _| {
            let k = 1.0 + 0.3 * i as f64;
            0.1 * (i as f64 + 1.0) * k * (t * k).cos()
        });
        let a = Vector6::from_fn(|i, _| {
            let k = 1.0 + 0.3 * i as f64;
            -0.1 * (i as f64 + 1.0) * k * k * (t * k).sin()
        });
        (x, v, a)
    }

    fn point(t: f64, r: &Vector3<f64>) -> Vector3<f64> {
        let (x, _, _) = at(t);
        let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
        Vector3::new(x[0], x[1], x[2]) + rotation(&c) * r
    }

    #[test]
    fn cues_match_finite_differences_of_the_motion() {
        let r = Vector3::new(0.1, -0.2, 0.3);
        let (t, h) = (0.7, 1e-4);
        let (x, v, a) = at(t);
        let cues = Cues::new(&x, &v, &a, &r, 9.81);
        let acc = (point(t + h, &r) - 2.0 * point(t, &r) + point(t - h, &r)) / (h * h);
        let rot = |t: f64| rotation(&at(t).0.fixed_rows::<3>(3).into());
        let big_r = rot(t);
        let expected = big_r.transpose() * (acc + Vector3::new(0.0, 0.0, 9.81));
        assert!(
            (cues.specific_force - expected).norm() < 1e-6,
            "{}",
            cues.specific_force - expected
        );
        // [ω_platform]× = Rᵀ Ṙ.
        let omega_of = |t: f64| {
            let w = rot(t).transpose() * (rot(t + h) - rot(t - h)) / (2.0 * h);
            Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)])
        };
        assert!((cues.omega - omega_of(t)).norm() < 1e-7);
        let alpha = (omega_of(t + h) - omega_of(t - h)) / (2.0 * h);
        assert!((cues.alpha - alpha).norm() < 1e-6, "{}", cues.alpha - alpha);
    }
}
