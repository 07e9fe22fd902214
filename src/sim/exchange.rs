//! What a model-exchange importer needs of a motion, beyond what the internal integrator uses: the
//! state set from outside, ẏ at it, and the directional derivatives of ẏ along a change of the state
//! and of the inputs (leg forces, wrench, target). Those are exact in the reduced formulation: one
//! pass of the same right-hand side in dual numbers (`crate::scalar`). The paper's formulation, which Model Exchange refuses, has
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

/// A change of the inputs a model-exchange importer sets: the direction of a directional derivative.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct InputChange {
    /// The six leg forces of a `Drive::Forces` (the plant's `force[i]`).
    pub forces: Vector6<f64>,
    /// The external wrench (F at p, M about p, base frame).
    pub wrench: Vector6<f64>,
    /// The external target's pose, rate and acceleration now (if the law follows one).
    pub target: [Vector6<f64>; 3],
}

impl InputChange {
    /// A change of the leg forces alone.
    pub fn forces(df: &Vector6<f64>) -> Self {
        Self {
            forces: *df,
            ..Self::default()
        }
    }

    fn is_zero(&self) -> bool {
        *self == Self::default()
    }
}

/// (∂ẏ/∂y) dy + (∂ẏ/∂u) du of the reduced formulation at (t, y) under `drive`, exactly: one pass of
/// the right-hand side in dual numbers seeded with (dy, du). The leg forces change only a
/// `Drive::Forces`; the target only a law that follows one; the wrench acts on the plant, and on the
/// law's model if it feeds the wrench forward. A saturated leg force of the law is constant.
pub fn reduced_directional(
    m: &Mechanism,
    drive: &Drive,
    t: f64,
    y: &SVector<f64, 12>,
    dy: &SVector<f64, 12>,
    du: &InputChange,
) -> Result<SVector<f64, 12>, SimError> {
    let yd = duals(y, dy);
    let (x, x_dot) = halves(&yd);
    // The wrench enters h_t as −w (`payload::fold`).
    let seed_wrench = |d: &mut Dynamics<Dual64>| {
        for (b, dw) in d.bias.iter_mut().zip(du.wrench.iter()) {
            b.eps -= dw;
        }
    };
    let mut d = Dynamics::new(m, &x, &x_dot);
    seed_wrench(&mut d);
    let mut f = drive_forces(drive, t, y.as_slice(), |path, control| {
        let mut r = path.at(Dual64::from(t));
        if path.target.is_some() {
            // The target inputs are x_d, ẋ_d and ẍ_d now (docs/model.md, "How a set target
            // evolves"): a change of one moves that one.
            let [dv, dr, da] = du.target;
            for (r, s) in [(&mut r.x, dv), (&mut r.x_dot, dr), (&mut r.x_ddot, da)] {
                for (v, e) in r.iter_mut().zip(s.iter()) {
                    v.eps += e;
                }
            }
        }
        // The law on the controller's model of the plant, as `motion::law`.
        let sees_wrench = control.wrench_feedforward || du.wrench == Vector6::zeros();
        match control.model(m) {
            Cow::Borrowed(_) if sees_wrench => control.law_on(m, &r, &d, &x, &x_dot),
            model => {
                let mut dm = Dynamics::new(&model, &x, &x_dot);
                if control.wrench_feedforward {
                    seed_wrench(&mut dm);
                }
                control.law_on(&model, &r, &dm, &x, &x_dot)
            }
        }
    })?;
    if let Drive::Forces { .. } = drive {
        for (v, dv) in f.as_mut_slice().iter_mut().zip(du.forces.iter()) {
            v.eps += dv;
        }
    }
    let out = derivatives(&reduced_derivative(&yd, &d, &f));
    if !finite(&out) {
        return Err(SimError::NotFinite {
            time: t,
            what: "directional derivative",
            values: y.iter().chain(dy.iter()).copied().collect(),
        });
    }
    Ok(out)
}

/// (∂ẏ/∂y) d + (∂ẏ/∂u) du of `motion` under `drive`: exact in the reduced formulation; in the
/// paper's (see the module's text) by `state_directional`, with no input part.
pub fn directional(
    m: &Mechanism,
    motion: &Motion,
    drive: &Drive,
    d: &[f64],
    du: &InputChange,
) -> Result<Vec<f64>, SimError> {
    let time = motion.time();
    if let Some(y) = motion.reduced_state() {
        if d.len() != 12 {
            return Err(SimError::NotFinite {
                time,
                what: "state direction (of the right length)",
                values: d.to_vec(),
            });
        }
        let dy = SVector::<f64, 12>::from_column_slice(d);
        let out = reduced_directional(m, drive, time, y, &dy, du)?;
        return Ok(out.as_slice().to_vec());
    }
    if !du.is_zero() {
        return Err(SimError::NotFinite {
            time,
            what: "input direction (only the reduced formulation, model.formulation = 1, has one)",
            values: [du.forces, du.wrench].iter().flatten().copied().collect(),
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
