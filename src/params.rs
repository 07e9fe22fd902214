//! Mass data (docs/model.md, "Mass data"), the assembled mechanism, and the model's parameters by name.

use crate::geometry::Geometry;
use crate::numbers::{Num, Sig};
use crate::payload::{validate_wrench, Payload};
use crate::stroke::Stroke;
use nalgebra::{Vector3, Vector6};
use std::borrow::Cow;

/// A rigid body with a diagonal inertia about its centre of mass, in its own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Mass (kg).
    pub mass: f64,
    /// (Ixx, Iyy, Izz) about the centre of mass (kg·m²); z is the leg axis for a leg part.
    pub inertia: Vector3<f64>,
}

/// A leg part; `com` is measured from the base joint (lower part) or down from the top joint (upper part).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegPart {
    pub body: Body,
    /// Distance of the centre of mass along the leg (m).
    pub com: f64,
}

/// Inertia of the moving bodies, and gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassData {
    pub platform: Body,
    /// Moves with the U-joint; its centre of mass is `com` from b_i along u_i.
    pub lower: LegPart,
    /// Slides with the platform joint; its centre of mass is at l_i − `com` from b_i.
    pub upper: LegPart,
    /// Gravity (m/s²) along −z of the base frame.
    pub gravity: f64,
    /// A rigid body fixed to the platform (docs/model.md, "Payload and wrench"); none by default.
    pub payload: Payload,
}

impl Default for MassData {
    fn default() -> Self {
        Self {
            platform: Body {
                mass: 24.5846,
                inertia: Vector3::new(1.7249, 1.7249, 3.4494),
            },
            lower: LegPart {
                body: Body {
                    mass: 2.31437,
                    inertia: Vector3::new(0.193273, 0.193273, 0.000817263),
                },
                com: 0.5,
            },
            upper: LegPart {
                body: Body {
                    mass: 11.3404,
                    inertia: Vector3::new(2.12719, 2.12719, 0.0017365),
                },
                com: 0.75,
            },
            gravity: 9.81,
            payload: Payload::default(),
        }
    }
}

impl MassData {
    /// The same with massless legs: the statics check Jᵀ f = (0, 0, m_p g, 0, 0, 0).
    pub fn massless_legs(mut self) -> Self {
        let zero = Body {
            mass: 0.0,
            inertia: Vector3::zeros(),
        };
        self.lower.body = zero;
        self.upper.body = zero;
        self
    }
}

/// The attachment points of one geometry.
#[derive(Clone, Debug)]
pub struct Points {
    /// The geometry they were computed from.
    geometry: Geometry,
    /// b_i in the base frame.
    pub b: [Vector3<f64>; 6],
    /// a_i in the platform frame.
    pub a: [Vector3<f64>; 6],
    /// The same axis by axis, `b_axes[k][i]` = b_i's coordinate k: what the loops over the legs
    /// read, so that they vectorize (`reduced`).
    pub b_axes: [[f64; 6]; 3],
    pub a_axes: [[f64; 6]; 3],
}

impl Points {
    fn of(geometry: Geometry) -> Self {
        let (b, a) = (geometry.base_points(), geometry.platform_points());
        let axes =
            |v: &[Vector3<f64>; 6]| std::array::from_fn(|k| std::array::from_fn(|i| v[i][k]));
        Self {
            b_axes: axes(&b),
            a_axes: axes(&a),
            b,
            a,
            geometry,
        }
    }
}

/// The physical platform: geometry and mass data, with the attachment points kept.
///
/// The points are read through `points()`, `a()` and `b()`, which check them against the geometry as
/// it is now: setting `geometry` can never leave stale points to be read.
#[derive(Clone, Debug)]
pub struct Mechanism {
    pub geometry: Geometry,
    pub mass: MassData,
    /// The legs' limits (docs/model.md, "Stroke limits").
    pub stroke: Stroke,
    /// The external wrench on the platform (F at p, M about p, base frame; docs/model.md, "Payload
    /// and wrench"): an input of the model, held until set again.
    pub wrench: Vector6<f64>,
    points: Points,
}

impl PartialEq for Mechanism {
    fn eq(&self, other: &Self) -> bool {
        self.geometry == other.geometry
            && self.mass == other.mass
            && self.stroke == other.stroke
            && self.wrench == other.wrench
    }
}

impl Mechanism {
    pub fn new(geometry: Geometry, mass: MassData) -> Self {
        Self {
            points: Points::of(geometry),
            geometry,
            mass,
            stroke: Stroke::default(),
            wrench: Vector6::zeros(),
        }
    }

    /// b_i and a_i of the geometry as it is now: the kept points, or computed afresh if the geometry
    /// was set since (call `refresh` to keep them).
    #[inline]
    pub fn points(&self) -> Cow<'_, Points> {
        if self.points.geometry == self.geometry {
            Cow::Borrowed(&self.points)
        } else {
            Cow::Owned(Points::of(self.geometry))
        }
    }

    /// Recomputes the kept points after the geometry was set.
    pub fn refresh(&mut self) {
        if self.points.geometry != self.geometry {
            self.points = Points::of(self.geometry);
        }
    }

    /// b_i in the base frame.
    pub fn b(&self) -> [Vector3<f64>; 6] {
        self.points().b
    }

    /// a_i in the platform frame.
    pub fn a(&self) -> [Vector3<f64>; 6] {
        self.points().a
    }
}

impl Default for Mechanism {
    fn default() -> Self {
        Self::new(Geometry::default(), MassData::default())
    }
}

/// Which leg part.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Part {
    Lower,
    Upper,
}

/// A model parameter, by its place in the model's parameter structures (never an FMI name: the
/// binding maps these to its variables). A pose or rate is six numbers (x, y, z, c1, c2, c3); `None`
/// is the whole vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Param {
    BaseRadius,
    PlatformRadius,
    BaseGamma,
    PlatformGamma,
    PlatformMass,
    /// Ixx, Iyy, Izz (0, 1, 2).
    PlatformInertia(usize),
    LegMass(Part),
    LegCom(Part),
    LegInertia(Part, usize),
    Gravity,
    /// The legs' limits.
    StrokeMin,
    StrokeMax,
    VelocityMax,
    /// The motion reference point (platform frame), x, y, z (0, 1, 2).
    Mrp(usize),
    PayloadMass,
    /// The payload's centre of mass, x, y, z (0, 1, 2).
    PayloadCom(usize),
    /// Ixx, Iyy, Izz, Ixy, Ixz, Iyz (0..6).
    PayloadInertia(usize),
    /// The external wrench: F (0, 1, 2) and M (3, 4, 5).
    Wrench(usize),
    /// The external target's pose, rate and acceleration (inputs).
    Target(Option<usize>),
    TargetRate(usize),
    TargetAcc(usize),
    /// The path's start pose.
    Start(Option<usize>),
    /// The path's end pose.
    End(Option<usize>),
    Duration,
    /// The closed loop's initial pose minus the path's start.
    InitialOffset(Option<usize>),
    /// The plant's initial pose.
    InitialPose(Option<usize>),
    /// ẋ at t = 0.
    InitialRate(Option<usize>),
    Kp,
    Kv,
    ForceLimit,
    SamplePeriod,
    Tolerance,
}

impl Param {
    /// The same parameter's element i, for a vector parameter.
    pub fn element(self, i: usize) -> Option<Param> {
        Some(match self {
            Param::Start(_) => Param::Start(Some(i)),
            Param::End(_) => Param::End(Some(i)),
            Param::InitialOffset(_) => Param::InitialOffset(Some(i)),
            Param::InitialPose(_) => Param::InitialPose(Some(i)),
            Param::InitialRate(_) => Param::InitialRate(Some(i)),
            Param::Target(_) => Param::Target(Some(i)),
            _ => return None,
        })
    }
}

impl std::fmt::Display for Param {
    /// The model-side path of the value, as in the Rust structures.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let part = |p: &Part| match p {
            Part::Lower => "lower",
            Part::Upper => "upper",
        };
        let vector = |f: &mut std::fmt::Formatter<'_>, name: &str, i: &Option<usize>| match i {
            Some(i) => write!(f, "{name}[{i}]"),
            None => write!(f, "{name}"),
        };
        match self {
            Param::BaseRadius => write!(f, "geometry.r_b"),
            Param::PlatformRadius => write!(f, "geometry.r_t"),
            Param::BaseGamma => write!(f, "geometry.gamma_b"),
            Param::PlatformGamma => write!(f, "geometry.gamma_t"),
            Param::PlatformMass => write!(f, "mass.platform.mass"),
            Param::PlatformInertia(i) => write!(f, "mass.platform.inertia[{i}]"),
            Param::LegMass(p) => write!(f, "mass.{}.body.mass", part(p)),
            Param::LegCom(p) => write!(f, "mass.{}.com", part(p)),
            Param::LegInertia(p, i) => write!(f, "mass.{}.body.inertia[{i}]", part(p)),
            Param::Gravity => write!(f, "mass.gravity"),
            Param::StrokeMin => write!(f, "stroke.min"),
            Param::StrokeMax => write!(f, "stroke.max"),
            Param::VelocityMax => write!(f, "stroke.velocity_max"),
            Param::Mrp(i) => write!(f, "mrp[{i}]"),
            Param::PayloadMass => write!(f, "mass.payload.mass"),
            Param::PayloadCom(i) => write!(f, "mass.payload.com[{i}]"),
            Param::PayloadInertia(i) => write!(f, "mass.payload.inertia[{i}]"),
            Param::Wrench(i) => write!(f, "wrench[{i}]"),
            Param::Target(i) => vector(f, "target", i),
            Param::TargetRate(i) => write!(f, "target_rate[{i}]"),
            Param::TargetAcc(i) => write!(f, "target_acc[{i}]"),
            Param::Start(i) => vector(f, "trajectory.start", i),
            Param::End(i) => vector(f, "trajectory.end", i),
            Param::Duration => write!(f, "trajectory.duration"),
            Param::InitialOffset(i) => vector(f, "initial_offset", i),
            Param::InitialPose(i) => vector(f, "initial_pose", i),
            Param::InitialRate(i) => vector(f, "initial_rate", i),
            Param::Kp => write!(f, "control.kp"),
            Param::Kv => write!(f, "control.kv"),
            Param::ForceLimit => write!(f, "control.force_limit"),
            Param::SamplePeriod => write!(f, "control.sample_period"),
            Param::Tolerance => write!(f, "tolerance"),
        }
    }
}

/// A structure of model parameters that can be read by `Param` (what a binding needs to find which
/// of its variables sets which parameter).
pub trait Parameters {
    /// The value of `p`, if this structure holds it (a vector only element by element).
    fn value(&self, p: Param) -> Option<f64>;
}

impl Parameters for Mechanism {
    fn value(&self, p: Param) -> Option<f64> {
        let (g, m) = (&self.geometry, &self.mass);
        let part = |p: Part| match p {
            Part::Lower => &m.lower,
            Part::Upper => &m.upper,
        };
        Some(match p {
            Param::BaseRadius => g.r_b,
            Param::PlatformRadius => g.r_t,
            Param::BaseGamma => g.gamma_b,
            Param::PlatformGamma => g.gamma_t,
            Param::PlatformMass => m.platform.mass,
            Param::PlatformInertia(i) => *m.platform.inertia.get(i)?,
            Param::LegMass(p) => part(p).body.mass,
            Param::LegCom(p) => part(p).com,
            Param::LegInertia(p, i) => *part(p).body.inertia.get(i)?,
            Param::Gravity => m.gravity,
            Param::StrokeMin => self.stroke.min,
            Param::StrokeMax => self.stroke.max,
            Param::VelocityMax => self.stroke.velocity_max,
            Param::PayloadMass => m.payload.mass,
            Param::PayloadCom(i) => *m.payload.com.get(i)?,
            Param::PayloadInertia(i) => *m.payload.inertia.get(i)?,
            Param::Wrench(i) => *self.wrench.get(i)?,
            _ => return None,
        })
    }
}

/// A parameter that cannot be used, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub param: Param,
    pub message: String,
}

impl ParamError {
    pub fn new(param: Param, message: impl Into<String>) -> Self {
        Self {
            param,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.param, self.message)
    }
}

impl std::error::Error for ParamError {}

/// The ceilings of the magnitudes, so that no product in the equations overflows.
pub mod limits {
    /// Masses (kg).
    pub const MASS: f64 = 1e6;
    /// Moments of inertia (kg·m²).
    pub const INERTIA: f64 = 1e6;
    /// Radii and the platform's position (m).
    pub const LENGTH: f64 = 1e3;
    /// A Rodrigues parameter: 1e6 is within 2e-6 rad of a half-turn.
    pub const RODRIGUES: f64 = 1e6;
    /// |g| (m/s²).
    pub const GRAVITY: f64 = 1e3;
    /// kp (1/s²) and kv (1/s).
    pub const GAIN: f64 = 1e9;
    /// The force limit (N).
    pub const FORCE: f64 = 1e9;
    /// An initial rate, or a target's rate (m/s or 1/s).
    pub const RATE: f64 = 1e3;
    /// A target's acceleration (m/s² or 1/s²).
    pub const TARGET_ACC: f64 = 1e6;
    /// The shortest duration and sample period (s): below it the path's acceleration overflows
    /// and the sample loop would take too many samples.
    pub const MIN_TIME: f64 = 1e-6;
    /// The longest duration and sample period (s).
    pub const MAX_TIME: f64 = 1e9;
    /// The tolerance's range.
    pub const TOLERANCE: (f64, f64) = (1e-15, 1.0);
    /// The closest two attachment points of a hexagon may come, as an angle (rad): γ ∈
    /// [GAMMA_GAP / 2, π/3 − GAMMA_GAP / 2].
    pub const GAMMA_GAP: f64 = 1e-6;
    /// The floors of the quantities that must be positive, so that every range is closed (what an
    /// importer's min and max can say): far below any body or gain of a platform.
    pub const MIN_MASS: f64 = 1e-12;
    pub const MIN_INERTIA: f64 = 1e-12;
    pub const MIN_LENGTH: f64 = 1e-6;
    pub const MIN_GAIN: f64 = 1e-12;
}

/// The closed interval one parameter's value must lie in, whatever the others are: the one
/// definition that the model's checks use and that a binding declares (an FMU's min and max).
/// What involves several parameters (an inertia's triangle inequality, a reachable pose, the
/// stroke's max above its min) is checked on top.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
}

const fn range(min: f64, max: f64) -> Option<Range> {
    Some(Range { min, max })
}

const fn symmetric(limit: f64) -> Option<Range> {
    range(-limit, limit)
}

/// Element `i` of any pose (x, y, z, c1, c2, c3): the centre within `LENGTH`, a Rodrigues parameter
/// within `RODRIGUES`.
pub const fn pose_range(i: usize) -> Range {
    let limit = if i < 3 {
        limits::LENGTH
    } else {
        limits::RODRIGUES
    };
    Range {
        min: -limit,
        max: limit,
    }
}

impl Param {
    /// The parameter's [`Range`]; `None` for a whole vector (its elements have one) or an element
    /// past its end.
    pub const fn range(self) -> Option<Range> {
        use limits::*;
        let half_gap = 0.5 * GAMMA_GAP;
        match self {
            Param::BaseRadius | Param::PlatformRadius => range(MIN_LENGTH, LENGTH),
            Param::BaseGamma | Param::PlatformGamma => {
                range(half_gap, std::f64::consts::FRAC_PI_3 - half_gap)
            }
            Param::PlatformMass | Param::LegMass(_) => range(MIN_MASS, MASS),
            Param::PlatformInertia(0..3) => range(MIN_INERTIA, INERTIA),
            Param::LegCom(_) => range(0.0, LENGTH),
            Param::LegInertia(_, 0..3) => range(0.0, INERTIA),
            Param::Gravity => symmetric(GRAVITY),
            // The max is above the min too (`Stroke::validate`).
            Param::StrokeMin | Param::StrokeMax => range(MIN_LENGTH, LENGTH),
            Param::VelocityMax => range(0.0, RATE),
            Param::Mrp(0..3) | Param::PayloadCom(0..3) => symmetric(LENGTH),
            Param::PayloadMass => range(0.0, MASS),
            Param::PayloadInertia(0..3) => range(0.0, INERTIA),
            Param::PayloadInertia(3..6) => symmetric(INERTIA),
            Param::Wrench(0..6) => symmetric(FORCE),
            Param::Target(Some(i @ 0..6))
            | Param::Start(Some(i @ 0..6))
            | Param::End(Some(i @ 0..6))
            | Param::InitialPose(Some(i @ 0..6)) => Some(pose_range(i)),
            Param::TargetRate(0..6) | Param::InitialRate(Some(0..6)) => symmetric(RATE),
            Param::TargetAcc(0..6) => symmetric(TARGET_ACC),
            Param::Duration => range(MIN_TIME, MAX_TIME),
            Param::InitialOffset(Some(0..6)) => symmetric(RODRIGUES),
            Param::Kp => range(MIN_GAIN, GAIN),
            Param::Kv => range(0.0, GAIN),
            Param::ForceLimit => range(0.0, FORCE),
            // 0 = continuous; a period in (0, MIN_TIME) is refused too (`Control::validate`).
            Param::SamplePeriod => range(0.0, MAX_TIME),
            Param::Tolerance => range(TOLERANCE.0, TOLERANCE.1),
            _ => None,
        }
    }
}

/// `Ok` if `value` is in `param`'s [`Range`] (finite), else an error naming `param` and the range,
/// in `unit`.
pub fn check(param: Param, value: f64, unit: &str) -> Result<(), ParamError> {
    match param.range() {
        Some(r) => within(param, value, r.min, r.max, unit),
        None => Err(ParamError::new(param, "has no range of its own")),
    }
}

/// `Ok` if `lo ≤ value ≤ hi` (finite), else an error naming `param` and the range, in `unit`.
pub fn within(param: Param, value: f64, lo: f64, hi: f64, unit: &str) -> Result<(), ParamError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(ParamError::new(
            param,
            format!(
                "must be in [{}, {}]{unit}, got {}",
                Num(lo),
                Num(hi),
                Num(value)
            ),
        ))
    }
}

/// `Ok` if `0 < value ≤ hi`, else an error naming `param` and the range.
pub fn positive(param: Param, value: f64, hi: f64, unit: &str) -> Result<(), ParamError> {
    if value.is_finite() && value > 0.0 && value <= hi {
        Ok(())
    } else {
        Err(ParamError::new(
            param,
            format!("must be > 0 and <= {}{unit}, got {}", Num(hi), Num(value)),
        ))
    }
}

/// The principal moments of one body: each in its range, and each at most the sum of the other two
/// (the triangle inequality every rigid body's inertia satisfies).
fn inertia(param: impl Fn(usize) -> Param, i: &Vector3<f64>) -> Result<(), ParamError> {
    for k in 0..3 {
        check(param(k), i[k], " kg.m2")?;
    }
    for k in 0..3 {
        let others = i[(k + 1) % 3] + i[(k + 2) % 3];
        if i[k] > others * (1.0 + 1e-12) {
            return Err(ParamError::new(
                param(k),
                format!(
                    "must be at most the sum of the other two moments ({}) kg.m2, as for every rigid body, got {}",
                    Num(others),
                    Num(i[k])
                ),
            ));
        }
    }
    Ok(())
}

impl Mechanism {
    /// Checks every value against its physical range; the error names the parameter and the range.
    /// The legs' centres of mass are checked against the leg lengths at a pose by `check_legs_hold`.
    pub fn validate(&self) -> Result<(), ParamError> {
        let g = &self.geometry;
        check(Param::BaseRadius, g.r_b, " m")?;
        check(Param::PlatformRadius, g.r_t, " m")?;
        let half_gap = 0.5 * limits::GAMMA_GAP;
        for (param, v) in [
            (Param::BaseGamma, g.gamma_b),
            (Param::PlatformGamma, g.gamma_t),
        ] {
            if check(param, v, "").is_err() {
                return Err(ParamError::new(
                    param,
                    format!(
                        "must be in [{}, π/3 − {}] rad so that the six attachment points stay distinct \
                         (at π/3 neighbouring pairs coincide), got {}",
                        Num(half_gap),
                        Num(half_gap),
                        Num(v)
                    ),
                ));
            }
        }
        self.stroke.validate()?;
        let m = &self.mass;
        check(Param::PlatformMass, m.platform.mass, " kg")?;
        inertia(Param::PlatformInertia, &m.platform.inertia)?;
        for (part, body) in [(Part::Lower, &m.lower), (Part::Upper, &m.upper)] {
            check(Param::LegMass(part), body.body.mass, " kg")?;
            check(Param::LegCom(part), body.com, " m")?;
            inertia(|k| Param::LegInertia(part, k), &body.body.inertia)?;
        }
        check(Param::Gravity, m.gravity, " m/s2")?;
        m.payload.validate()?;
        validate_wrench(&self.wrench)
    }

    /// Each leg part's centre of mass lies on the leg at the pose whose leg lengths are `lengths`:
    /// 0 ≤ com ≤ the shortest leg.
    pub fn check_legs_hold(&self, lengths: &[f64; 6], at: &str) -> Result<(), ParamError> {
        let shortest = lengths.iter().copied().fold(f64::INFINITY, f64::min);
        for (part, body) in [
            (Part::Lower, &self.mass.lower),
            (Part::Upper, &self.mass.upper),
        ] {
            if body.com > shortest {
                return Err(ParamError::new(
                    Param::LegCom(part),
                    format!(
                        "must lie on the leg: in [0, {}] m, the shortest leg at {at}, got {}",
                        Sig(shortest),
                        Num(body.com)
                    ),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn setting_the_geometry_never_leaves_stale_points() {
        let mut m = Mechanism::default();
        let before = m.a();
        m.geometry.r_t = 0.7;
        let after = m.a();
        assert!((after[0].norm() - 0.7).abs() < 1e-15, "{}", after[0].norm());
        assert!((before[0].norm() - 0.5803).abs() < 1e-15);
        assert_eq!(
            m.points().b,
            Geometry {
                r_t: 0.7,
                ..Geometry::default()
            }
            .base_points()
        );
        m.refresh();
        assert!(matches!(m.points(), Cow::Borrowed(_)));
        assert_eq!(m.a(), after);
    }
}
