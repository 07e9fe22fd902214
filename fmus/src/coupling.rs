//! The rows of the coupling interfaces: the legs' limits (docs/model.md, "Stroke limits") and the
//! motion-reference-point outputs, with the blocks of `Params` they write.

use crate::rows::{output, param, Block, HasParams, M, M_S, M_S2};
use fmi2::{Dependencies, Variable};
use nalgebra::{Vector3, Vector6};
use srspm::cues::Cues;
use srspm::params::Param;
use srspm::sim::Params;
use srspm::stroke::Stroke;

/// `min`, `max`, `velocity_max` of the legs' limits.
pub enum StrokeBlock {}
/// `mrp[0..3]`.
pub enum Mrp {}

impl Block for StrokeBlock {
    const PARAMS: &'static [Param] = &[Param::StrokeMin, Param::StrokeMax, Param::VelocityMax];
    type Data = Stroke;
    fn of(p: &Params) -> &Stroke {
        &p.mechanism.stroke
    }
    fn of_mut(p: &mut Params) -> &mut Stroke {
        &mut p.mechanism.stroke
    }
    fn field(s: &mut Stroke, i: usize) -> Option<&mut f64> {
        [&mut s.min, &mut s.max, &mut s.velocity_max]
            .into_iter()
            .nth(i)
    }
}

impl Block for Mrp {
    const PARAMS: &'static [Param] = &[Param::Mrp(0), Param::Mrp(1), Param::Mrp(2)];
    type Data = Vector3<f64>;
    fn of(p: &Params) -> &Vector3<f64> {
        &p.mrp
    }
    fn of_mut(p: &mut Params) -> &mut Vector3<f64> {
        &mut p.mrp
    }
    fn field(v: &mut Vector3<f64>, i: usize) -> Option<&mut f64> {
        v.get_mut(i)
    }
}

/// `leg.stroke.min`, `leg.stroke.max`, `leg.velocity.max`.
#[rustfmt::skip]
pub const fn stroke<T: HasParams>() -> [Variable<T>; 3] {
    [
        param::<T, StrokeBlock>("leg.stroke.min", M, "Shortest leg length; a leg reaching it ends the run (fmi2Discard, terminated)", 0),
        param::<T, StrokeBlock>("leg.stroke.max", M, "Longest leg length; a leg reaching it ends the run (fmi2Discard, terminated)", 1),
        param::<T, StrokeBlock>("leg.velocity.max", M_S, "Largest leg extension rate |dl/dt|; 0 = none", 2),
    ]
}

/// `stroke.margin`; `depends` as the outputs of the pose.
pub const fn stroke_margin<T>(get: fn(&T, usize) -> f64, depends: Dependencies) -> Variable<T> {
    output(
        "stroke.margin",
        M,
        "Smallest distance of any leg to a stroke limit (negative outside)",
        get,
        0,
    )
    .depends_on(depends)
}

/// `mrp.x/y/z`: the motion reference point.
#[rustfmt::skip]
pub const fn mrp<T: HasParams>() -> [Variable<T>; 3] {
    [
        param::<T, Mrp>("mrp.x", M, "Motion reference point in the platform frame: x", 0),
        param::<T, Mrp>("mrp.y", M, "Motion reference point in the platform frame: y", 1),
        param::<T, Mrp>("mrp.z", M, "Motion reference point in the platform frame: z", 2),
    ]
}

const RAD_S: Option<&str> = Some("rad/s");
const RAD_S2: Option<&str> = Some("rad/s2");

/// `mrp.specific_force.*`, `platform.omega.*`, `platform.alpha.*`: element `i` of [`cue`]. Like
/// `pose_acc.*` the specific force and α need the acceleration, so they depend on every input
/// directly; ω only on the state, as `pose_rate.*`.
#[rustfmt::skip]
pub const fn cues<T>(get: fn(&T, usize) -> f64) -> [Variable<T>; 9] {
    const ALL: Dependencies = Dependencies::All;
    const NONE: Dependencies = Dependencies::None;
    [
        output("mrp.specific_force.x", M_S2, "Specific force R^T (a - g) at the motion reference point, platform x", get, 0).depends_on(ALL),
        output("mrp.specific_force.y", M_S2, "Specific force R^T (a - g) at the motion reference point, platform y", get, 1).depends_on(ALL),
        output("mrp.specific_force.z", M_S2, "Specific force R^T (a - g) at the motion reference point, platform z", get, 2).depends_on(ALL),
        output("platform.omega.x", RAD_S, "Angular velocity in the platform frame: x", get, 3).depends_on(NONE),
        output("platform.omega.y", RAD_S, "Angular velocity in the platform frame: y", get, 4).depends_on(NONE),
        output("platform.omega.z", RAD_S, "Angular velocity in the platform frame: z", get, 5).depends_on(NONE),
        output("platform.alpha.x", RAD_S2, "Angular acceleration in the platform frame: x", get, 6).depends_on(ALL),
        output("platform.alpha.y", RAD_S2, "Angular acceleration in the platform frame: y", get, 7).depends_on(ALL),
        output("platform.alpha.z", RAD_S2, "Angular acceleration in the platform frame: z", get, 8).depends_on(ALL),
    ]
}

/// Element `i` of (specific force, ω, α) at the pose x moving with ẋ, ẍ.
pub fn cue(
    p: &Params,
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
    x_ddot: &Vector6<f64>,
    i: usize,
) -> f64 {
    let c = Cues::new(x, x_dot, x_ddot, &p.mrp, p.mechanism.mass.gravity);
    [c.specific_force, c.omega, c.alpha][i / 3][i % 3]
}
