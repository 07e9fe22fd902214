//! The platform alone: one `Motion` under leg forces set from outside and held until set again.

use super::exchange::{InputChange, OutputChanges};
use super::motion::{Drive, Input, Motion};
use super::{PlantOutputs, PlantParams, SimError};
use crate::integrate::Stats;
use crate::kinematics::{leg_jacobian, Vector18};
use crate::numbers::List;
use crate::paper;
use crate::params::ParamError;
use crate::singularity::condition;
use nalgebra::Vector6;

/// The platform alone, moved by six leg forces.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenLoop {
    params: PlantParams,
    motion: Motion,
    /// The leg forces as a generalized force on the 18 coordinates.
    held: Input<18>,
}

impl OpenLoop {
    /// Validates the parameters and starts at `initial_pose` moving with `initial_rate`, unforced.
    pub fn new(mut params: PlantParams) -> Result<Self, ParamError> {
        params.mechanism.refresh();
        params.validate()?;
        let motion = Motion::new(
            &params.mechanism,
            params.formulation,
            params.tolerance,
            &params.initial_pose,
            &params.initial_rate,
        );
        Ok(Self {
            params,
            motion,
            held: Input::held(Vector18::zeros()),
        })
    }

    /// The leg forces (N, positive extending) from now on; refused unless finite.
    pub fn set_leg_forces(&mut self, f: &Vector6<f64>) -> Result<(), SimError> {
        self.set_input(&Input {
            value: *f,
            derivatives: None,
        })
    }

    /// The leg forces as a polynomial in time from now on (`Input::held` for a zero-order hold).
    pub fn set_input(&mut self, f: &Input<6>) -> Result<(), SimError> {
        if !f.is_finite() {
            return Err(SimError::NotFinite {
                time: self.time(),
                what: "leg forces",
                values: f.value.as_slice().to_vec(),
            });
        }
        let held = Input {
            value: paper::leg_forces(&f.value),
            derivatives: f
                .derivatives
                .map(|(t, r, a)| (t, paper::leg_forces(&r), paper::leg_forces(&a))),
        };
        if held != self.held {
            self.held = held;
            self.motion.inputs_changed();
        }
        Ok(())
    }

    /// The external wrench on the platform from now on (F at p, M about p, base frame; docs/model.md,
    /// "Payload and wrench"); refused unless within `limits::FORCE`.
    pub fn set_wrench(&mut self, w: &Vector6<f64>) -> Result<(), SimError> {
        let time = self.time();
        super::set_wrench(&mut self.params.mechanism, &mut self.motion, w, time)
    }

    /// The leg forces now.
    pub fn leg_forces(&self) -> Vector6<f64> {
        self.held.at(self.time()).fixed_rows::<6>(0).into()
    }

    pub fn time(&self) -> f64 {
        self.motion.time()
    }

    pub fn params(&self) -> &PlantParams {
        &self.params
    }

    pub fn stats(&self) -> Stats {
        self.motion.stats()
    }

    pub fn motion(&self) -> &Motion {
        &self.motion
    }

    /// What drives the motion: the leg forces.
    pub fn drive(&self) -> Drive<'_> {
        Drive::Forces {
            input: &self.held,
            legs_only: true,
        }
    }

    /// Advances to `t_end` under the forces. On failure the plant keeps its last good state and time.
    pub fn advance(&mut self, t_end: f64) -> Result<(), SimError> {
        let drive = Drive::Forces {
            input: &self.held,
            legs_only: true,
        };
        self.motion
            .advance(&self.params.mechanism, &drive, t_end, None)
    }

    pub fn outputs(&self) -> PlantOutputs {
        let m = &self.params.mechanism;
        let (pose, pose_rate) = self.motion.pose(m);
        PlantOutputs {
            pose,
            pose_rate,
            leg_length: self.motion.leg_lengths(m),
            leg_velocity: self.motion.leg_rates(m),
            jacobian_condition: condition(&leg_jacobian(m, &pose)),
            constraint_residual: self.motion.residual(m),
            stroke_margin: m.stroke.margin(&self.motion.leg_lengths(m)),
        }
    }

    /// T + V.
    pub fn energy(&self) -> f64 {
        self.motion.energy(&self.params.mechanism)
    }

    /// The forces (their polynomial: t_c, u, u̇, ü, each 0 for a hold) and the motion, as plain numbers.
    pub fn save(&self) -> Vec<f64> {
        let (t_c, rate, acceleration) =
            self.held
                .derivatives
                .unwrap_or((0.0, Vector18::zeros(), Vector18::zeros()));
        let mut v = vec![f64::from(u8::from(self.held.derivatives.is_some())), t_c];
        for f in [&self.held.value, &rate, &acceleration] {
            v.extend(f.fixed_rows::<6>(0).iter());
        }
        self.motion.save(&mut v);
        v
    }

    pub fn restore(params: PlantParams, saved: &[f64]) -> Result<Self, String> {
        let mut lp = Self::new(params).map_err(|e| e.to_string())?;
        lp.load(saved)?;
        Ok(lp)
    }

    /// Continues from `save`'s numbers, checked (see `Motion::load`).
    pub fn load(&mut self, saved: &[f64]) -> Result<(), String> {
        const HEAD: usize = 20;
        if saved.len() < HEAD || !(saved[0] == 0.0 || saved[0] == 1.0) {
            return Err("a saved plant starts with its 20 force numbers".into());
        }
        let part = |k: usize| Vector6::from_column_slice(&saved[2 + 6 * k..8 + 6 * k]);
        let input = Input {
            value: part(0),
            derivatives: (saved[0] == 1.0).then(|| (saved[1], part(1), part(2))),
        };
        let mut lp = self.clone();
        lp.set_input(&input)
            .map_err(|_| format!("the saved forces are not finite: {}", List(&saved[..HEAD])))?;
        let mut motion = lp.motion.clone();
        motion.load(&self.params.mechanism, &lp.drive(), &saved[HEAD..])?;
        lp.motion = motion;
        *self = lp;
        Ok(())
    }
}

/// For a model-exchange importer, which integrates the motion itself.
impl OpenLoop {
    /// Sets the time and the continuous state (checked, see `Motion::set_state`).
    pub fn set_state(&mut self, time: f64, y: &[f64]) -> Result<(), SimError> {
        self.motion.set_state(&self.params.mechanism, time, y)
    }

    /// ẏ at the current time and state under the leg forces.
    pub fn derivative(&self) -> Result<Vec<f64>, SimError> {
        self.motion
            .derivative(&self.params.mechanism, &self.drive())
    }

    /// (ẋ, ẍ) of the pose now, in either formulation (see `Motion::pose_derivative`).
    pub fn pose_derivative(&self) -> Result<Vec<f64>, SimError> {
        self.motion
            .pose_derivative(&self.params.mechanism, &self.drive())
    }

    /// (∂ẏ/∂y) d + (∂ẏ/∂u) du (the leg forces and the wrench), exactly (see `exchange::directional`).
    #[inline]
    pub fn directional(&self, d: &[f64], du: &InputChange) -> Result<Vec<f64>, SimError> {
        let m = &self.params.mechanism;
        super::exchange::directional(m, &self.motion, &self.drive(), d, du)
    }

    /// The outputs' directional derivatives along d and du (the leg forces and the wrench), exactly (see
    /// `exchange::output_changes`).
    #[inline]
    pub fn output_changes(&self, d: &[f64], du: &InputChange) -> Result<OutputChanges, SimError> {
        let m = &self.params.mechanism;
        super::exchange::output_changes(m, &self.motion, &self.drive(), d, du, &self.params.mrp)
    }

    /// The event indicators, see `Motion::indicators`.
    pub fn indicators(&self) -> [f64; 3] {
        self.motion.indicators(&self.params.mechanism)
    }

    /// The stroke error if a leg is outside its limits now.
    pub fn stroke(&self) -> Option<SimError> {
        self.motion.stroke(&self.params.mechanism)
    }
}
