//! The closed loop: one `Motion` driven by the controller, continuous or sampled (zero-order hold),
//! along the planned path.

use super::exchange::{InputChange, OutputChanges};
use super::motion::{Drive, Input, Motion};
use super::{count, set_wrench, Outputs, Params, SimError, PATH_SAMPLES};
use crate::control::passive_effort;
use crate::integrate::Stats;
use crate::kinematics::{leg_jacobian, legs, Vector18};
use crate::numbers::{Fixed, List, Num};
use crate::params::{Param, ParamError};
use crate::rotation::rotation;
use crate::singularity::{self, condition, Report};
use crate::stroke::Crossing;
use crate::trajectory::check_target;
use nalgebra::{Vector3, Vector6};

/// Samples one `advance` call may take: a communication step should need far fewer.
pub const MAX_SAMPLES: u64 = 100_000;

/// The zero-order hold: sample k at k·T_s, the forces held since the last one.
#[derive(Clone, Debug, PartialEq)]
struct Sampler {
    /// T_s (s); 0 = continuous control.
    period: f64,
    /// Samples taken so far.
    samples: u64,
    held: Input<18>,
}

/// The most samples a loop counts: past 2^52 periods the instants k·T_s are no longer distinct
/// doubles (and a saved count must stay an exact integer).
const MAX_SAMPLE_COUNT: f64 = 4_503_599_627_370_496.0;

impl Sampler {
    /// The next sample instant, if sampling.
    fn next(&self) -> Option<f64> {
        (self.period > 0.0).then_some(self.samples as f64 * self.period)
    }

    /// Whether sample instant `next` is due at `time` (reached, within rounding).
    fn is_due(next: f64, time: f64) -> bool {
        next <= time + 1e-12 * next.max(1.0)
    }

    /// After the sample at `time`: the instants an importer stepped over without an event (it
    /// set a later time) are not taken afterwards, so the next one is after `time` (one sample now
    /// stands for them).
    fn skip_to(&mut self, time: f64) {
        let instant = |k: u64| k as f64 * self.period;
        let mut k = self.samples.max((time / self.period).floor() as u64);
        while Self::is_due(instant(k), time) {
            k += 1;
        }
        self.samples = k;
    }
}

/// What drives the motion over a segment; `breakpoint`: the path's breakpoint the segment ends on
/// (see `Drive::Law`; the held forces of the sampled law do not see the path between samples).
fn drive<'a>(p: &'a Params, sampler: &'a Sampler, breakpoint: Option<f64>) -> Drive<'a> {
    if sampler.period > 0.0 {
        Drive::Forces {
            input: &sampler.held,
            legs_only: p.control.mode == crate::control::Mode::Actuated,
        }
    } else {
        Drive::Law {
            path: &p.trajectory,
            control: &p.control,
            breakpoint,
        }
    }
}

/// The running closed loop.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedLoop {
    params: Params,
    motion: Motion,
    sampler: Sampler,
    /// sign(det J) at the start; a change stops the actuated loop while its forces are unbounded.
    det_sign: f64,
}

impl ClosedLoop {
    /// Validates the parameters (cheaply: the planned path's check is `check_path`) and starts at the
    /// path's start plus the offset, moving with `initial_rate`.
    pub fn new(mut params: Params) -> Result<Self, ParamError> {
        params.mechanism.refresh();
        params.validate()?;
        let m = &params.mechanism;
        let x0 = params.trajectory.initial() + params.initial_offset;
        let motion = Motion::new(
            m,
            params.formulation,
            params.tolerance,
            &x0,
            &params.initial_rate,
        );
        let mut lp = Self {
            det_sign: motion.det_j(m).signum(),
            motion,
            sampler: Sampler {
                period: params.control.sample_period,
                samples: 0,
                held: Input::held(Vector18::zeros()),
            },
            params,
        };
        let law = lp.motion.control(
            &lp.params.mechanism,
            &lp.params.trajectory,
            &lp.params.control,
        );
        let Some(f) = law else {
            return Err(ParamError::new(
                Param::InitialRate(None),
                "the control law gives no finite forces at the initial state: the initial pose, rate or \
                 gains overflow it",
            ));
        };
        if lp.sampler.period > 0.0 {
            lp.sampler.held = Input::held(f);
            lp.sampler.samples = 1;
        }
        Ok(lp)
    }

    /// The singularity check of the planned path (`PATH_SAMPLES` samples, crossings bisected), to run
    /// once where the loop is started; the error names the path's end if the path leaves the workspace.
    pub fn check_path(&self) -> Result<Report, ParamError> {
        let p = &self.params;
        singularity::check(&p.mechanism, &p.trajectory, PATH_SAMPLES).map_err(|(t, e)| {
            ParamError::new(
                Param::End(None),
                format!(
                    "the path leaves the workspace at t = {} s: {e}",
                    Fixed(t, 4)
                ),
            )
        })
    }

    /// The first place where the planned path leaves the legs' limits, to warn of where it is started.
    pub fn check_stroke(&self) -> Option<Crossing> {
        let p = &self.params;
        p.mechanism
            .stroke
            .check_path(&p.mechanism, &p.trajectory, PATH_SAMPLES)
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn time(&self) -> f64 {
        self.motion.time()
    }

    /// The integrator's work so far.
    pub fn stats(&self) -> Stats {
        self.motion.stats()
    }

    pub fn motion(&self) -> &Motion {
        &self.motion
    }

    /// The next time event: the controller's next sample if it is sampled, else the path's next
    /// breakpoint, where the continuous law's forces jump (an importer's integrator restarts there).
    pub fn next_event(&self) -> Option<f64> {
        self.sampler
            .next()
            .or_else(|| self.params.trajectory.next_breakpoint(self.time()))
    }

    /// What drives the motion now: the held sample, or the continuous law.
    pub fn drive(&self) -> Drive<'_> {
        drive(&self.params, &self.sampler, None)
    }

    /// sign(det J) at the start while the actuated forces are unbounded: the singularity guard.
    fn guard(&self) -> Option<f64> {
        self.params.control.unbounded().then_some(self.det_sign)
    }

    /// The controller's forces now: the held sample, or the continuous law.
    fn forces(&self) -> Vector18 {
        match self.drive() {
            Drive::Forces { input, .. } => input.at(self.time()),
            Drive::Law { path, control, .. } => self
                .motion
                .control(&self.params.mechanism, path, control)
                // Every kept state had finite forces: the integrator evaluated the law there.
                .unwrap_or_else(Vector18::zeros),
        }
    }

    /// Takes the next zero-order-hold sample.
    fn sample(&mut self) -> Result<(), SimError> {
        let p = &self.params;
        let f = self
            .motion
            .control(&p.mechanism, &p.trajectory, &p.control)
            .ok_or_else(|| SimError::NotFinite {
                time: self.time(),
                what: "control law's forces",
                values: self.motion.state().to_vec(),
            })?;
        self.sampler.held = Input::held(f);
        self.sampler.samples += 1;
        self.motion.inputs_changed();
        Ok(())
    }

    /// The external target from now on (docs/model.md, "External target"): x_d, ẋ_d and ẍ_d now,
    /// followed over a step as x_d + ẋ_d (t − t_c) + ẍ_d (t − t_c)² / 2. Refused unless finite,
    /// reachable and within range; ignored unless the loop follows a target.
    pub fn set_target(
        &mut self,
        x: &Vector6<f64>,
        x_dot: &Vector6<f64>,
        x_ddot: &Vector6<f64>,
    ) -> Result<(), SimError> {
        let target = Input {
            value: *x,
            derivatives: Some((self.time(), *x_dot, *x_ddot)),
        };
        self.set_target_input(target)
    }

    /// The external target as its polynomial from its own t_c (`set_target` takes the loop's time):
    /// to continue a stored run exactly.
    pub fn set_target_input(&mut self, target: Input<6>) -> Result<(), SimError> {
        if self.params.trajectory.target.is_none() {
            return Ok(());
        }
        let time = self.time();
        check_target(&self.params.mechanism, &target)
            .map_err(|why| SimError::Target { time, why })?;
        if self.params.trajectory.target != Some(target) {
            self.params.trajectory.target = Some(target);
            self.motion.inputs_changed();
        }
        Ok(())
    }

    /// The target followed now, if the loop follows one.
    pub fn target(&self) -> Option<Input<6>> {
        self.params.trajectory.target
    }

    /// The external wrench on the platform from now on (F at p, M about p, base frame; docs/model.md,
    /// "Payload and wrench"); refused unless within `limits::FORCE`.
    pub fn set_wrench(&mut self, w: &Vector6<f64>) -> Result<(), SimError> {
        let time = self.time();
        set_wrench(&mut self.params.mechanism, &mut self.motion, w, time)
    }

    /// Advances to `t_end`, sampling the controller at its instants. On failure the loop keeps the
    /// last good state and its time.
    pub fn advance(&mut self, t_end: f64) -> Result<(), SimError> {
        // A target the platform cannot reach at the step's end is refused before the step.
        self.params
            .trajectory
            .check_target_at(&self.params.mechanism, t_end)
            .map_err(|why| SimError::Target { time: t_end, why })?;
        let mut samples = 0u64;
        while self.time() < t_end {
            let time = self.time();
            let (segment_end, breakpoint) = match self.sampler.next() {
                Some(next) if Sampler::is_due(next, time) => {
                    samples += 1;
                    if samples > MAX_SAMPLES {
                        return Err(SimError::TooLong {
                            time,
                            steps: MAX_SAMPLES,
                        });
                    }
                    self.sample()?;
                    continue;
                }
                Some(next) => (next.min(t_end), None),
                None => self.to_breakpoint(t_end),
            };
            let guard = self.guard();
            let drive = drive(&self.params, &self.sampler, breakpoint);
            self.motion
                .advance(&self.params.mechanism, &drive, segment_end, guard)?;
            if breakpoint.is_some() {
                // The last derivative saw the path's left limit: the next segment starts from the right.
                self.motion.inputs_changed();
            }
        }
        Ok(())
    }

    /// The continuous law's next segment towards `t_end`: to the path's next breakpoint if that
    /// comes first, where the path's acceleration jumps, so that no step straddles it (the
    /// integrator would creep up to it with rejected steps). A breakpoint within rounding before
    /// `t_end` ends the segment at `t_end`, the left piece continued over the rounding.
    fn to_breakpoint(&self, t_end: f64) -> (f64, Option<f64>) {
        match self.params.trajectory.next_breakpoint(self.time()) {
            Some(b) if b <= t_end => {
                let on_end = b >= t_end - 1e-12 * b.abs().max(1.0);
                (if on_end { t_end } else { b }, Some(b))
            }
            _ => (t_end, None),
        }
    }

    /// The pose x and its rate ẋ.
    pub fn pose(&self) -> (Vector6<f64>, Vector6<f64>) {
        self.motion.pose(&self.params.mechanism)
    }

    pub fn outputs(&self) -> Outputs {
        let m = &self.params.mechanism;
        let (x, _) = self.pose();
        let f = self.forces();
        let reference = self.params.trajectory.at(self.time()).x;
        let (c, c_ref) = (
            x.fixed_rows::<3>(3).into(),
            reference.fixed_rows::<3>(3).into(),
        );
        let a1 = m.points().a[0];
        let p1 = |x: &Vector6<f64>, c: &Vector3<f64>| x[0] + (rotation(c) * a1).x;
        Outputs {
            pose: x,
            reference,
            leg_length: self.motion.leg_lengths(m),
            leg_force: f.fixed_rows::<6>(0).into(),
            error_position: (x.fixed_rows::<3>(0) - reference.fixed_rows::<3>(0)).norm(),
            error_orientation: super::angle_between(&c_ref, &c),
            error_p1_x: p1(&x, &c) - p1(&reference, &c_ref),
            effort_passive: passive_effort(&f),
            jacobian_condition: condition(&leg_jacobian(m, &x)),
            constraint_residual: self.motion.residual(m),
            stroke_margin: m.stroke.margin(&self.motion.leg_lengths(m)),
        }
    }

    /// The six top joints' distance from where the reference pose puts them (max over the six).
    pub fn top_joint_error(&self) -> f64 {
        let m = &self.params.mechanism;
        let zero = Vector6::zeros();
        let (x, _) = self.pose();
        let actual = legs(m, &x, &zero, &zero);
        let reference = legs(m, &self.params.trajectory.at(self.time()).x, &zero, &zero);
        let b = m.points().b;
        (0..6)
            .map(|i| {
                (b[i] + actual[i].l * actual[i].u - b[i] - reference[i].l * reference[i].u).norm()
            })
            .fold(0.0, f64::max)
    }

    /// T + V.
    pub fn energy(&self) -> f64 {
        self.motion.energy(&self.params.mechanism)
    }

    /// The dynamic state as plain numbers, so that a run can be stored and continued bit-identically.
    pub fn save(&self) -> Vec<f64> {
        let mut v = vec![self.sampler.samples as f64, self.det_sign];
        v.extend(self.sampler.held.value.iter());
        // The target followed now (its polynomial: t_c, x_d, ẋ_d, ẍ_d), if the loop follows one.
        if let Some(u) = &self.params.trajectory.target {
            let (t_c, rate, acc) = u.derivatives.unwrap_or_default();
            v.push(t_c);
            v.extend(u.value.iter().chain(&rate).chain(&acc));
        }
        self.motion.save(&mut v);
        v
    }

    /// A loop with `params`, continued from `save`'s numbers.
    pub fn restore(params: Params, saved: &[f64]) -> Result<Self, String> {
        let mut lp = Self::new(params).map_err(|e| e.to_string())?;
        lp.load(saved)?;
        Ok(lp)
    }

    /// Continues from `save`'s numbers, checked against the loop's invariants (see `Motion::load`;
    /// the sample count matches the time, det J's sign at the start is this loop's).
    pub fn load(&mut self, saved: &[f64]) -> Result<(), String> {
        const HEAD: usize = 20;
        if saved.len() < HEAD {
            return Err(format!(
                "a saved loop has more than {HEAD} numbers, got {}",
                saved.len()
            ));
        }
        let samples = count(saved[0], "sample count")?;
        if saved[1] != self.det_sign {
            return Err(format!(
                "the saved sign of det J at the start is {}, this loop's is {}",
                Num(saved[1]),
                Num(self.det_sign)
            ));
        }
        let held = Input::held(Vector18::from_column_slice(&saved[2..HEAD]));
        if !held.is_finite() {
            return Err(format!(
                "the saved forces are not finite: {}",
                List(held.value.as_slice())
            ));
        }
        let mut lp = self.clone();
        lp.sampler.held = held;
        let mut motion_at = HEAD;
        if self.params.trajectory.target.is_some() {
            const TARGET: usize = 19;
            let Some(r) = saved.get(HEAD..HEAD + TARGET) else {
                return Err("a saved loop that follows a target ends before the target".into());
            };
            let target = Input {
                value: Vector6::from_column_slice(&r[1..7]),
                derivatives: Some((
                    r[0],
                    Vector6::from_column_slice(&r[7..13]),
                    Vector6::from_column_slice(&r[13..19]),
                )),
            };
            if !target.is_finite() {
                return Err(format!("the saved target is not finite: {}", List(r)));
            }
            check_target(&self.params.mechanism, &target)
                .map_err(|e| format!("the saved target: {e}"))?;
            lp.params.trajectory.target = Some(target);
            motion_at += TARGET;
        }
        let m = &self.params.mechanism;
        lp.motion.load(
            m,
            &drive(&lp.params, &lp.sampler, None),
            &saved[motion_at..],
        )?;
        let period = lp.sampler.period;
        if period > 0.0 {
            // Sample k is taken at k·T_s once the loop reaches it: 1 + ⌊t / T_s⌋ of them, or one fewer
            // while the last instant is due.
            let due = 1.0 + (lp.time() / period * (1.0 + 1e-12)).floor();
            if !(samples as f64 >= due - 1.0 && samples as f64 <= due) {
                return Err(format!(
                    "the saved sample count {samples} does not match t = {} s at T_s = {} s",
                    lp.time(),
                    period
                ));
            }
        } else if samples != 0 {
            return Err(format!(
                "the saved loop is continuous but holds {samples} samples"
            ));
        }
        lp.sampler.samples = samples;
        *self = lp;
        Ok(())
    }
}

/// For a model-exchange importer, which integrates the motion itself and handles the events.
impl ClosedLoop {
    /// Sets the time and the continuous state (checked, see `Motion::set_state`).
    pub fn set_state(&mut self, time: f64, y: &[f64]) -> Result<(), SimError> {
        let period = self.sampler.period;
        if period > 0.0 && time / period >= MAX_SAMPLE_COUNT {
            let why = ParamError::new(
                Param::SamplePeriod,
                format!(
                    "{} s cannot be kept this far from the start: past 2^52 periods the sample \
                     instants k·T_s are no longer distinct numbers",
                    Num(period)
                ),
            );
            return Err(SimError::Input { time, why });
        }
        // The target's polynomial is a function of time (docs/model.md, "How a set target
        // evolves"): it goes on from its own t_c.
        self.motion.set_state(&self.params.mechanism, time, y)
    }

    /// ẏ at the current time and state, under the held sample or the continuous law.
    pub fn derivative(&self) -> Result<Vec<f64>, SimError> {
        self.motion
            .derivative(&self.params.mechanism, &self.drive())
    }

    /// (ẋ, ẍ) of the pose now, in either formulation (see `Motion::pose_derivative`).
    pub fn pose_derivative(&self) -> Result<Vec<f64>, SimError> {
        self.motion
            .pose_derivative(&self.params.mechanism, &self.drive())
    }

    /// (∂ẏ/∂y) d + (∂ẏ/∂u) du (the target and the wrench), exactly (see `exchange::directional`;
    /// the held sample stays held).
    #[inline]
    pub fn directional(&self, d: &[f64], du: &InputChange) -> Result<Vec<f64>, SimError> {
        let m = &self.params.mechanism;
        super::exchange::directional(m, &self.motion, &self.drive(), d, du)
    }

    /// The outputs' directional derivatives along d and du (the target and the wrench), exactly (see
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

    /// The stroke error if a leg is outside its limits now (what CS discards a step for).
    pub fn stroke(&self) -> Option<SimError> {
        self.motion.stroke(&self.params.mechanism)
    }

    /// Takes the controller's sample if one is due at the current time; true if it did. The next
    /// one is then after the current time, even where the importer skipped instants.
    pub fn sample_if_due(&mut self) -> Result<bool, SimError> {
        let time = self.time();
        match self.sampler.next() {
            Some(next) if Sampler::is_due(next, time) => {
                self.sample()?;
                self.sampler.skip_to(time);
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// The singularity error if det J has changed sign while the actuated forces are unbounded (what
    /// CS discards a step for), located at the current time, with cond J there.
    pub fn singularity(&self) -> Option<SimError> {
        let sign = self.guard()?;
        let det = self.motion.det_j(&self.params.mechanism);
        (det.signum() != sign || det == 0.0).then(|| {
            let x = self.pose().0;
            SimError::Singular {
                time: self.time(),
                step_end: self.time(),
                cond: condition(&leg_jacobian(&self.params.mechanism, &x)),
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default case (the half-way path, t_f = 1 s) advanced to each of `times`; the largest
    /// top-joint error after a step.
    fn stepped(times: impl IntoIterator<Item = f64>) -> (ClosedLoop, f64) {
        let mut lp = ClosedLoop::new(Params::default()).unwrap();
        let mut worst = 0.0f64;
        for t in times {
            lp.advance(t).unwrap();
            worst = worst.max(lp.top_joint_error());
        }
        (lp, worst)
    }

    /// 1 ms steps through t_f, at k·h and at a master's running sum (which ends a step just past
    /// t_f): no step is rejected, each 1 ms step is one integrator step of Dormand-Prince's six
    /// evaluations, plus the first one and one restart on t_f's right, and the tracking holds.
    #[test]
    fn the_path_end_costs_no_rejected_step() {
        let by_count: Vec<f64> = (1..=1500).map(|k| f64::from(k) * 1e-3).collect();
        let by_sum: Vec<f64> = by_count
            .iter()
            .scan(0.0, |t, _| {
                *t += 1e-3;
                Some(*t)
            })
            .collect();
        assert!(by_sum[999] > 1.0, "{}", by_sum[999]);
        for times in [by_count, by_sum] {
            let (lp, worst) = stepped(times);
            let s = lp.stats();
            assert_eq!((s.rejected, s.accepted), (0, 1500), "{s:?}");
            assert_eq!(s.evaluations, 1 + 6 * s.accepted + 1, "{s:?}");
            assert!(worst <= 1e-10, "top-joint error {worst:e} m");
        }
    }

    /// At t_f the loop has followed the cubic to its end at rest, as a run integrated to t_f in
    /// one call; past t_f it holds there (the path's right side).
    #[test]
    fn the_path_end_is_reached_at_rest_and_held() {
        let p = Params::default();
        let (end, tf) = (p.trajectory.end, p.trajectory.duration);
        let (mut by_steps, _) = stepped((1..=1000).map(|k| f64::from(k) * 1e-3));
        let mut at_once = ClosedLoop::new(p).unwrap();
        at_once.advance(tf).unwrap();
        assert_eq!((by_steps.time(), at_once.time()), (tf, tf));
        let gap = (by_steps.pose().0 - at_once.pose().0).amax();
        assert!(gap <= 1e-10, "{gap:e}");
        // Past t_f in one call: a few long steps, each within the tolerance of 1e-10.
        for lp in [&mut by_steps, &mut at_once] {
            for (t, bound) in [(tf, 1e-10), (1.5 * tf, 1e-9)] {
                lp.advance(t).unwrap();
                let (x, x_dot) = lp.pose();
                assert!((x - end).amax() <= bound, "t = {t}: {x}");
                assert!(x_dot.amax() <= bound, "t = {t}: {x_dot}");
            }
        }
    }

    /// A communication step over t_f is the step to t_f and the step from it, to the bit; a run
    /// stored on t_f continues bit-identically.
    #[test]
    fn a_step_over_the_path_end_stops_on_it() {
        let (mut over, _) = stepped([0.9, 1.15]);
        let (mut split, _) = stepped([0.9, 1.0]);
        let mut restored = ClosedLoop::restore(Params::default(), &split.save()).unwrap();
        split.advance(1.15).unwrap();
        restored.advance(1.15).unwrap();
        assert_eq!(over.save(), split.save());
        assert_eq!(restored.save(), split.save());
        over.advance(1.2).unwrap();
        split.advance(1.2).unwrap();
        assert_eq!(over.outputs(), split.outputs());
    }
}
