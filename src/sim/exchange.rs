//! What a model-exchange importer needs of a motion, beyond what the internal integrator uses: the
//! state set from outside, ẏ at it, and the directional derivatives of ẏ along a change of the state
//! and of the leg forces. Those are exact in the reduced formulation: one pass of the same right-hand
//! side in dual numbers (`crate::scalar`). The paper's formulation, which Model Exchange refuses, has
//! no dual form: there a Richardson-extrapolated central difference (O(h⁶) plus rounding, about 1e-10
//! relative) gives the state part.

use super::motion::{drive_forces, Drive, Motion};
use super::plant::{halves, reduced_derivative};
use super::SimError;
use crate::linalg::finite;
use crate::params::Mechanism;
use crate::reduced::Dynamics;
use crate::scalar::{derivatives, duals, Dual64};
use nalgebra::{SVector, Vector6};
use std::borrow::Cow;

/// (∂ẏ/∂y) dy + (∂ẏ/∂f) df of the reduced formulation at (t, y) under `drive`, exactly: one pass of
/// the right-hand side in dual numbers seeded with (dy, df). `df` changes the six leg forces of a
/// `Drive::Forces`; a held sample or the continuous law ignore it. A saturated leg force of the law
/// is constant.
pub fn reduced_directional(
    m: &Mechanism,
    drive: &Drive,
    t: f64,
    y: &SVector<f64, 12>,
    dy: &SVector<f64, 12>,
    df: &Vector6<f64>,
) -> Result<SVector<f64, 12>, SimError> {
    let yd = duals(y, dy);
    let (x, x_dot) = halves(&yd);
    let d = Dynamics::new(m, &x, &x_dot);
    let (mut f, legs_only) = drive_forces(drive, t, y.as_slice(), |path, control| {
        // The law on the controller's model of the plant, as `motion::law`.
        let t = Dual64::from(t);
        match control.model(m) {
            Cow::Borrowed(_) => control.pose_law(m, path, t, &d, &x, &x_dot),
            Cow::Owned(model) => {
                let dm = Dynamics::new(&model, &x, &x_dot);
                control.pose_law(&model, path, t, &dm, &x, &x_dot)
            }
        }
    })?;
    if let Drive::Forces { .. } = drive {
        for (v, dv) in f.iter_mut().zip(df.iter()) {
            v.eps += dv;
        }
    }
    let out = derivatives(&reduced_derivative(&yd, &d, &f, legs_only));
    if !finite(&out) {
        return Err(SimError::NotFinite {
            time: t,
            what: "directional derivative",
            values: y.iter().chain(dy.iter()).copied().collect(),
        });
    }
    Ok(out)
}

/// (∂ẏ/∂y) d + (∂ẏ/∂f) df of `motion` under `drive`: exact in the reduced formulation; in the
/// paper's (see the module's text) by `state_directional`, with no force part.
pub fn directional(
    m: &Mechanism,
    motion: &Motion,
    drive: &Drive,
    d: &[f64],
    df: &Vector6<f64>,
) -> Result<Vec<f64>, SimError> {
    if let Some(y) = motion.reduced_state() {
        if d.len() != 12 {
            return Err(SimError::NotFinite {
                time: motion.time(),
                what: "state direction (of the right length)",
                values: d.to_vec(),
            });
        }
        let dy = SVector::<f64, 12>::from_column_slice(d);
        let out = reduced_directional(m, drive, motion.time(), y, &dy, df)?;
        return Ok(out.as_slice().to_vec());
    }
    let time = motion.time();
    if df.iter().any(|v| *v != 0.0) {
        return Err(SimError::NotFinite {
            time,
            what:
                "leg force direction (only the reduced formulation, model.formulation = 1, has one)",
            values: df.as_slice().to_vec(),
        });
    }
    state_directional(
        motion,
        d,
        |motion| motion.derivative(m, drive),
        |motion, y| motion.set_state(m, time, y),
    )
}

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
