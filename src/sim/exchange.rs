//! What a model-exchange importer needs of a motion, beyond what the internal integrator uses: the
//! state set from outside, ẏ at it, and derivatives of ẏ along a change of the state, by a
//! Richardson-extrapolated central difference (not exact: O(h⁶) plus rounding, about 1e-10
//! relative), and along a change of the leg forces, exactly (ẍ is affine in them).

use super::motion::Motion;
use super::SimError;
use crate::params::Mechanism;
use crate::reduced::Dynamics;
use nalgebra::Vector6;

/// (∂f/∂y) d at y, for f = ẏ of `motion` under what `derivative` applies: central differences at
/// steps h, h/2, h/4 extrapolated twice (Richardson), h = 1e-3 / |d|∞.
pub fn state_directional(
    motion: &Motion,
    d: &[f64],
    derivative: impl Fn(&Motion) -> Result<Vec<f64>, SimError>,
    set: impl Fn(&mut Motion, &[f64]) -> Result<(), SimError>,
) -> Result<Vec<f64>, SimError> {
    let n = motion.state().len();
    let scale = d.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if scale == 0.0 {
        return Ok(vec![0.0; n]);
    }
    let y = motion.state().to_vec();
    let central = |h: f64| -> Result<Vec<f64>, SimError> {
        let at = |sign: f64| {
            let yp: Vec<f64> = y.iter().zip(d).map(|(a, b)| a + sign * h * b).collect();
            let mut m = motion.clone();
            set(&mut m, &yp)?;
            derivative(&m)
        };
        let (plus, minus) = (at(1.0)?, at(-1.0)?);
        Ok(plus
            .iter()
            .zip(&minus)
            .map(|(p, m)| (p - m) / (2.0 * h))
            .collect())
    };
    let h = 1e-3 / scale;
    let (d1, d2, d4) = (central(h)?, central(h / 2.0)?, central(h / 4.0)?);
    // D(h) = f' + a h² + b h⁴ + …: two eliminations leave O(h⁶).
    Ok((0..n)
        .map(|i| {
            let r1 = (4.0 * d2[i] - d1[i]) / 3.0;
            let r2 = (4.0 * d4[i] - d2[i]) / 3.0;
            (16.0 * r2 - r1) / 15.0
        })
        .collect())
}

/// ∂ẏ/∂f · δf of the reduced formulation under leg forces: (0, ∂ẍ/∂w Jᵀ δf), exact.
pub fn leg_force_directional(m: &Mechanism, motion: &Motion, df: &Vector6<f64>) -> Vec<f64> {
    wrench_change(m, motion, |d| d.wrench_of_leg_forces(df))
}

/// ∂ẏ/∂w · δw of the reduced formulation under a change of the external wrench, exact.
pub fn wrench_directional(m: &Mechanism, motion: &Motion, dw: &Vector6<f64>) -> Vec<f64> {
    wrench_change(m, motion, |_| *dw)
}

/// (0, ∂ẍ/∂w δw) for the wrench change δw `of` the equations at the motion's state.
fn wrench_change(
    m: &Mechanism,
    motion: &Motion,
    of: impl Fn(&Dynamics) -> Vector6<f64>,
) -> Vec<f64> {
    let (x, x_dot) = motion.pose(m);
    let d = Dynamics::new(m, &x, &x_dot);
    let dx_ddot = d.acceleration_change(&of(&d));
    let mut out = vec![0.0; motion.state().len()];
    out[6..12].copy_from_slice(dx_ddot.as_slice());
    out
}
