//! What a model-exchange importer needs of a motion, beyond what the internal integrator uses: the
//! state set from outside, ẏ at it, and the directional derivatives of ẏ along a change of the state
//! and of the inputs (leg forces, wrench, target). Those are exact in the reduced formulation: one
//! pass of the same right-hand side in dual numbers (`crate::scalar`). The paper's formulation, which Model Exchange refuses, has
//! no dual form: there a Richardson-extrapolated central difference (O(h⁶) plus rounding, about 1e-10
//! relative) gives the state part.

use super::motion::{drive_forces, Drive, Motion};
use super::plant::{halves, reduced_derivative};
use super::SimError;
use crate::control::Forces;
use crate::linalg::finite;
use crate::params::Mechanism;
use crate::reduced::Dynamics;
use crate::rotation::rotation;
use crate::scalar::{derivatives, duals, Dual64};
use nalgebra::ComplexField;
use nalgebra::{SVector, Vector3, Vector6};
use std::borrow::Cow;
use std::cell::Cell;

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

/// One pass of the reduced right-hand side in dual numbers seeded with (dy, du): the state, the
/// equations of motion, the forces, the reference the law follows (if it follows a path) and ẏ,
/// each with its directional derivative.
pub struct DualPass {
    pub y: SVector<Dual64, 12>,
    pub dynamics: Dynamics<Dual64>,
    pub forces: Forces<Dual64>,
    pub reference: Option<Vector6<Dual64>>,
    pub y_dot: SVector<Dual64, 12>,
}

/// (∂ẏ/∂y) dy + (∂ẏ/∂u) du of the reduced formulation at (t, y) under `drive`, exactly: one pass of
/// the right-hand side in dual numbers seeded with (dy, du). The leg forces change only a
/// `Drive::Forces`; the target only a law that follows one; the wrench acts on the plant, and on the
/// law's model if it feeds the wrench forward. A saturated leg force of the law is constant.
#[inline]
pub fn reduced_directional(
    m: &Mechanism,
    drive: &Drive,
    t: f64,
    y: &SVector<f64, 12>,
    dy: &SVector<f64, 12>,
    du: &InputChange,
) -> Result<SVector<f64, 12>, SimError> {
    let out = derivatives(&dual_pass(m, drive, t, y, dy, du)?.y_dot);
    if !finite(&out) {
        return Err(SimError::NotFinite {
            time: t,
            what: "directional derivative",
            values: y.iter().chain(dy.iter()).copied().collect(),
        });
    }
    Ok(out)
}

/// The [`DualPass`] of [`reduced_directional`].
#[inline]
pub fn dual_pass(
    m: &Mechanism,
    drive: &Drive,
    t: f64,
    y: &SVector<f64, 12>,
    dy: &SVector<f64, 12>,
    du: &InputChange,
) -> Result<DualPass, SimError> {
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
    let reference = Cell::new(None);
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
        reference.set(Some(r.x));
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
    let y_dot = reduced_derivative(&yd, &d, &f);
    Ok(DualPass {
        y: yd,
        dynamics: d,
        forces: f,
        reference: reference.get(),
        y_dot,
    })
}

/// |v| with its directional derivative, also at v = 0, where the norm has the one-sided
/// derivative |dv| (the outputs that are distances: zero while the platform tracks exactly).
fn norm(v: &[Dual64]) -> Dual64 {
    let re = v.iter().map(|a| a.re * a.re).sum::<f64>().sqrt();
    let eps = if re > 0.0 {
        v.iter().map(|a| a.re * a.eps).sum::<f64>() / re
    } else {
        v.iter().map(|a| a.eps * a.eps).sum::<f64>().sqrt()
    };
    Dual64::new(re, eps)
}

/// The directional derivatives of the outputs (the fields of `Outputs` and `PlantOutputs`, the
/// cues, ẍ) along the change of one `DualPass`, each exact: the dual parts of the same formulas.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OutputChanges {
    pub pose: Vector6<f64>,
    pub pose_rate: Vector6<f64>,
    pub pose_acc: Vector6<f64>,
    pub leg_length: Vector6<f64>,
    pub leg_velocity: Vector6<f64>,
    pub leg_force: Vector6<f64>,
    pub reference: Vector6<f64>,
    pub error_position: f64,
    pub error_orientation: f64,
    pub error_p1_x: f64,
    pub effort_passive: f64,
    pub jacobian_condition: f64,
    /// Zero: the reduced formulation has no constraints.
    pub constraint_residual: f64,
    pub stroke_margin: f64,
    /// Specific force, ω, α at the motion reference point, platform frame (`cues::Cues`).
    pub cues: [f64; 9],
}

impl OutputChanges {
    /// The changes at `pass` on mechanism `m`, for the motion reference point `mrp`.
    #[inline]
    pub fn of(m: &Mechanism, pass: &DualPass, mrp: &Vector3<f64>) -> Self {
        let d = &pass.dynamics;
        let eps6 = |v: &Vector6<Dual64>| v.map(|a| a.eps);
        let (x, x_dot): (Vector6<Dual64>, Vector6<Dual64>) = halves(&pass.y);
        let x_ddot: Vector6<Dual64> = pass.y_dot.fixed_rows::<6>(6).into();
        let (l, _) = d.lengths_and_top_joints();
        let l = Vector6::from(*l);
        let legs = pass.forces.legs();
        let full = match &pass.forces {
            Forces::All(f) => Some(*f),
            Forces::Legs(_) => None,
        };
        let r = pass.reference.unwrap_or(x);
        let p = |v: &Vector6<Dual64>| -> Vector3<Dual64> { v.fixed_rows::<3>(0).into() };
        let c = |v: &Vector6<Dual64>| -> Vector3<Dual64> { v.fixed_rows::<3>(3).into() };
        let a1 = m.points().a[0].map(Dual64::from);
        let p1 = |v: &Vector6<Dual64>| v[0] + (rotation(&c(v)) * a1).x;
        // Rotation angle of R_ref^T R by unit quaternions q = (1, c)/|(1, c)| (`angle_between`).
        let q = |c: &Vector3<Dual64>| {
            let n = (c.norm_squared() + 1.0).sqrt();
            (Dual64::from(1.0) / n, c / n)
        };
        let ((w0, v0), (w1, v1)) = (q(&c(&r)), q(&c(&x)));
        // conj(q_ref) q = (w0 w1 + v0·v1, w0 v1 − w1 v0 − v0 × v1).
        let rel_w = w0 * w1 + v0.dot(&v1);
        let rel_v = v1 * w0 - v0 * w1 - v0.cross(&v1);
        let s = norm(rel_v.as_slice());
        let angle = (s / rel_w.abs()).atan() * 2.0;
        // cond J = σ_max/σ_min, dσ_i = u_iᵀ dJ v_i (simple singular values).
        let j = d.jacobian.map(|a| a.re);
        let dj = d.jacobian.map(|a| a.eps);
        let svd = j.svd(true, true);
        let (k_max, k_min) = (svd.singular_values.imax(), svd.singular_values.imin());
        let dsigma = |k: usize| match (&svd.u, &svd.v_t) {
            (Some(u), Some(v_t)) => (u.column(k).transpose() * dj * v_t.row(k).transpose())[0],
            _ => f64::NAN,
        };
        let (s_max, s_min) = (svd.singular_values[k_max], svd.singular_values[k_min]);
        let condition = (dsigma(k_max) * s_min - s_max * dsigma(k_min)) / (s_min * s_min);
        // The nearest limit of the leg nearest to one (`Stroke::margin`).
        let margins = l.map(|l| {
            let (low, high) = (l - m.stroke.min, -l + m.stroke.max);
            if low.re <= high.re {
                low
            } else {
                high
            }
        });
        let margin = margins[margins.map(|a| a.re).imin()];
        // Cues at the reference point r_m: a = p̈ + ω̇ × R r_m + ω × (ω × R r_m), all as Rᵀ (·).
        let twist_rate = d.twist_rate(&x_ddot);
        let omega: Vector3<Dual64> = d.twist.fixed_rows::<3>(3).into();
        let omega_dot: Vector3<Dual64> = twist_rate.fixed_rows::<3>(3).into();
        let rot = rotation(&c(&x));
        let rr = rot * mrp.map(Dual64::from);
        let acc = p(&twist_rate) + omega_dot.cross(&rr) + omega.cross(&omega.cross(&rr));
        let g = Vector3::new(0.0, 0.0, m.mass.gravity).map(Dual64::from);
        let rt = rot.transpose();
        let (sf, om, al) = (rt * (acc + g), rt * omega, rt * omega_dot);
        let mut cues = [0.0; 9];
        for (k, v) in sf.iter().chain(om.iter()).chain(al.iter()).enumerate() {
            cues[k] = v.eps;
        }
        OutputChanges {
            pose: eps6(&x),
            pose_rate: eps6(&x_dot),
            pose_acc: eps6(&x_ddot),
            leg_length: eps6(&l),
            leg_velocity: eps6(&d.leg_rates()),
            leg_force: eps6(&legs),
            reference: eps6(&r),
            error_position: norm((p(&x) - p(&r)).as_slice()).eps,
            error_orientation: angle.eps,
            error_p1_x: (p1(&x) - p1(&r)).eps,
            effort_passive: full.map_or(0.0, |f| norm(f.fixed_rows::<12>(6).as_slice()).eps),
            jacobian_condition: condition,
            constraint_residual: 0.0,
            stroke_margin: margin.eps,
            cues,
        }
    }
}

/// The [`OutputChanges`] of `motion` under `drive` along (d, du): the reduced formulation only (the
/// paper's, which Model Exchange refuses, has no dual form).
#[inline]
pub fn output_changes(
    m: &Mechanism,
    motion: &Motion,
    drive: &Drive,
    d: &[f64],
    du: &InputChange,
    mrp: &Vector3<f64>,
) -> Result<OutputChanges, SimError> {
    let time = motion.time();
    let (Some(y), 12) = (motion.reduced_state(), d.len()) else {
        return Err(SimError::NotFinite {
            time,
            what: "state direction (of the reduced formulation, model.formulation = 1)",
            values: d.to_vec(),
        });
    };
    let dy = SVector::<f64, 12>::from_column_slice(d);
    let pass = dual_pass(m, drive, time, y, &dy, du)?;
    Ok(OutputChanges::of(m, &pass, mrp))
}

/// (∂ẏ/∂y) d + (∂ẏ/∂u) du of `motion` under `drive`: exact in the reduced formulation; in the
/// paper's (see the module's text) by `state_directional`, with no input part.
#[inline]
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
