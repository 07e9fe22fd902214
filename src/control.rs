//! Computed-torque control with PD (eqs 18-23), in two actuation modes.

use crate::kinematics::Vector18;
use crate::params::{non_negative, positive, ParamError};
use crate::reduced::Dynamics;
use nalgebra::{SVector, Vector6};

/// Which generalized forces the controller may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Only the six prismatic joints are driven: the U and S joints receive no generalized force.
    Actuated = 1,
    /// F = B^#(…) of eqs 17-19: the minimum-norm vector over all 18 generalized forces.
    Paper = 2,
}

/// The controller's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Control {
    /// K_p = kp I (eq 23).
    pub kp: f64,
    /// K_v = kv I; critically damped at 2√kp (eq 23).
    pub kv: f64,
    pub mode: Mode,
    /// Leg force saturation (N); 0 = none.
    pub force_limit: f64,
    /// Zero-order hold period (s); 0 = continuous, evaluated inside the integrator.
    pub sample_period: f64,
}

impl Default for Control {
    fn default() -> Self {
        Self::critically_damped(2000.0)
    }
}

impl Control {
    pub fn critically_damped(kp: f64) -> Self {
        Self {
            kp,
            kv: 2.0 * kp.sqrt(),
            mode: Mode::Actuated,
            force_limit: 0.0,
            sample_period: 0.0,
        }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        positive("control.kp", self.kp)?;
        non_negative("control.kv", self.kv)?;
        non_negative("control.force_limit", self.force_limit)?;
        non_negative("control.sample_period", self.sample_period)
    }

    /// eq 21: F' = ẍ_d + K_v ė + K_p e, e = x_d − x, in whatever coordinates x lives.
    pub fn pd<const N: usize>(
        &self,
        desired: (&SVector<f64, N>, &SVector<f64, N>, &SVector<f64, N>),
        x: &SVector<f64, N>,
        x_dot: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        let (x_d, x_d_dot, x_d_ddot) = desired;
        x_d_ddot + self.kv * (x_d_dot - x_dot) + self.kp * (x_d - x)
    }

    /// Clamps the leg forces F[0..6] to ±force_limit, if there is one.
    pub fn saturate(&self, f: &mut Vector18) {
        if self.force_limit > 0.0 {
            for v in f.fixed_rows_mut::<6>(0).iter_mut() {
                *v = v.clamp(-self.force_limit, self.force_limit);
            }
        }
    }

    /// The generalized forces that give the plant the pose acceleration ẍ_cmd (eqs 18-19 in pose coordinates).
    pub fn forces(&self, d: &Dynamics, x_ddot_cmd: &Vector6<f64>) -> Vector18 {
        let w = d.required_wrench(x_ddot_cmd);
        let mut f = match self.mode {
            Mode::Actuated => {
                let legs = d.leg_forces(&w).unwrap_or_else(|| {
                    // Exactly singular J: the least-squares forces, bounded by the saturation below.
                    d.jacobian
                        .transpose()
                        .svd(true, true)
                        .solve(&w, 1e-12)
                        .unwrap_or_else(|_| Vector6::zeros())
                });
                let mut f = Vector18::zeros();
                f.fixed_rows_mut::<6>(0).copy_from(&legs);
                f
            }
            Mode::Paper => d.min_norm_forces(&w),
        };
        self.saturate(&mut f);
        f
    }
}

/// |F| over the twelve passive coordinates (φ, ψ).
pub fn passive_effort(f: &Vector18) -> f64 {
    f.fixed_rows::<12>(6).norm()
}
