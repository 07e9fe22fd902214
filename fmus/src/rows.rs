//! Variable rows shared by the FMUs, as plain const data: each FMU keeps its parameters in a
//! `Params`, so one set of rows serves them all, and their parameter names cannot drift apart.
//!
//! A row is one call: `param::<T, Mass>("platform.mass", KG, "Platform mass", 4)` reads and
//! writes field 4 of the [`Mass`] block of `Params`; `output("pose.x", M, "…", get, 0)`
//! reads element 0 of whatever `get` returns. The rows of an FMU are concatenated at compile
//! time by `fmi2::table`, so its table is static data.

use std::iter::once;

use fmi2::{Access, Causality, Dependencies, Enumeration, Item, Variability, Variable};
use srspm::control::{Control, Mode};
use srspm::geometry::Geometry;
use srspm::params::{MassData, Param, Part};
use srspm::sim::{Formulation, Params};
use srspm::trajectory::Trajectory;

/// An FMU's instance data that holds its parameters in a `Params`.
pub trait HasParams: 'static {
    fn params(&self) -> &Params;
    fn params_mut(&mut self) -> &mut Params;

    /// The parameters as the model needs them: the attachment points follow the geometry as set.
    fn prepared_params(&self) -> Params {
        let mut p = self.params().clone();
        p.mechanism.refresh();
        p
    }
}

/// `HasParams` for a type whose parameters are its field `params`.
#[macro_export]
macro_rules! has_params {
    ($t:ty) => {
        impl $crate::rows::HasParams for $t {
            fn params(&self) -> &srspm::sim::Params {
                &self.params
            }
            fn params_mut(&mut self) -> &mut srspm::sim::Params {
                &mut self.params
            }
        }
    };
}

pub const M: Option<&str> = Some("m");
pub const RAD: Option<&str> = Some("rad");
pub const KG: Option<&str> = Some("kg");
pub const KG_M2: Option<&str> = Some("kg.m2");
pub const N: Option<&str> = Some("N");
pub const S: Option<&str> = Some("s");
pub const M_S: Option<&str> = Some("m/s");
pub const M_S2: Option<&str> = Some("m/s2");
pub const PER_S: Option<&str> = Some("1/s");
pub const PER_S2: Option<&str> = Some("1/s2");
/// Dimensionless (Rodrigues parameters, condition numbers).
pub const ONE: Option<&str> = None;

/// A block of Real parameters inside `Params`: where it lives, and its `i`-th number. The
/// rows name a block and an index; a test checks that no two rows share a number.
pub trait Block: 'static {
    /// The model's name of number `i`: its range (`Param::range`) is the row's min and max, and
    /// a test checks that `field(i)` is what the model reads as `PARAMS[i]`.
    const PARAMS: &'static [Param];
    type Data: Copy;
    fn of(p: &Params) -> &Self::Data;
    fn of_mut(p: &mut Params) -> &mut Self::Data;
    /// The `i`-th number, or `None` past the end.
    fn field(d: &mut Self::Data, i: usize) -> Option<&mut f64>;
}

/// The six elements of a vector parameter.
macro_rules! vector6 {
    ($p:path) => {
        [
            $p(Some(0)),
            $p(Some(1)),
            $p(Some(2)),
            $p(Some(3)),
            $p(Some(4)),
            $p(Some(5)),
        ]
    };
}

/// `r_b`, `r_t`, `gamma_b`, `gamma_t`.
pub enum GeometryBlock {}
/// Platform mass and inertia, lower and upper leg parts, gravity (docs/model.md, "Mass data").
pub enum Mass {}
/// The planned path: `start[0..6]`, `end[0..6]`, `duration`.
pub enum Path {}
/// `initial_offset[0..6]`.
pub enum Offset {}
/// `initial_rate[0..6]`.
pub enum Rate {}
/// `kp`, `kv`, `force_limit`, `sample_period`.
pub enum Gains {}

impl Block for GeometryBlock {
    const PARAMS: &'static [Param] = &[
        Param::BaseRadius,
        Param::PlatformRadius,
        Param::BaseGamma,
        Param::PlatformGamma,
    ];
    type Data = Geometry;
    fn of(p: &Params) -> &Geometry {
        &p.mechanism.geometry
    }
    fn of_mut(p: &mut Params) -> &mut Geometry {
        &mut p.mechanism.geometry
    }
    fn field(g: &mut Geometry, i: usize) -> Option<&mut f64> {
        [&mut g.r_b, &mut g.r_t, &mut g.gamma_b, &mut g.gamma_t]
            .into_iter()
            .nth(i)
    }
}

impl Block for Mass {
    const PARAMS: &'static [Param] = {
        use Param::*;
        const L: Part = Part::Lower;
        const U: Part = Part::Upper;
        &[
            PlatformMass,
            PlatformInertia(0),
            PlatformInertia(1),
            PlatformInertia(2),
            LegMass(L),
            LegCom(L),
            LegInertia(L, 0),
            LegInertia(L, 1),
            LegInertia(L, 2),
            LegMass(U),
            LegCom(U),
            LegInertia(U, 0),
            LegInertia(U, 1),
            LegInertia(U, 2),
            Gravity,
            PayloadMass,
            PayloadCom(0),
            PayloadCom(1),
            PayloadCom(2),
            PayloadInertia(0),
            PayloadInertia(1),
            PayloadInertia(2),
            PayloadInertia(3),
            PayloadInertia(4),
            PayloadInertia(5),
        ]
    };
    type Data = MassData;
    fn of(p: &Params) -> &MassData {
        &p.mechanism.mass
    }
    fn of_mut(p: &mut Params) -> &mut MassData {
        &mut p.mechanism.mass
    }
    fn field(m: &mut MassData, i: usize) -> Option<&mut f64> {
        // Platform mass, Ixx, Iyy, Izz; lower mass, com, Ixx, Iyy, Izz; upper the same; g; the
        // payload's mass, com x, y, z, Ixx, Iyy, Izz, Ixy, Ixz, Iyz.
        let (p, lo, up) = (&mut m.platform, &mut m.lower, &mut m.upper);
        once(&mut p.mass)
            .chain(p.inertia.iter_mut())
            .chain([&mut lo.body.mass, &mut lo.com])
            .chain(lo.body.inertia.iter_mut())
            .chain([&mut up.body.mass, &mut up.com])
            .chain(up.body.inertia.iter_mut())
            .chain(once(&mut m.gravity))
            .chain(once(&mut m.payload.mass))
            .chain(m.payload.com.iter_mut())
            .chain(m.payload.inertia.iter_mut())
            .nth(i)
    }
}

impl Block for Path {
    const PARAMS: &'static [Param] = {
        use Param::{Duration, End, Start};
        &[
            Start(Some(0)),
            Start(Some(1)),
            Start(Some(2)),
            Start(Some(3)),
            Start(Some(4)),
            Start(Some(5)),
            End(Some(0)),
            End(Some(1)),
            End(Some(2)),
            End(Some(3)),
            End(Some(4)),
            End(Some(5)),
            Duration,
        ]
    };
    type Data = Trajectory;
    fn of(p: &Params) -> &Trajectory {
        &p.trajectory
    }
    fn of_mut(p: &mut Params) -> &mut Trajectory {
        &mut p.trajectory
    }
    fn field(t: &mut Trajectory, i: usize) -> Option<&mut f64> {
        match i {
            0..6 => t.start.get_mut(i),
            6..12 => t.end.get_mut(i - 6),
            12 => Some(&mut t.duration),
            _ => None,
        }
    }
}

impl Block for Offset {
    const PARAMS: &'static [Param] = &vector6!(Param::InitialOffset);
    type Data = nalgebra::Vector6<f64>;
    fn of(p: &Params) -> &Self::Data {
        &p.initial_offset
    }
    fn of_mut(p: &mut Params) -> &mut Self::Data {
        &mut p.initial_offset
    }
    fn field(v: &mut Self::Data, i: usize) -> Option<&mut f64> {
        v.get_mut(i)
    }
}

impl Block for Rate {
    const PARAMS: &'static [Param] = &vector6!(Param::InitialRate);
    type Data = nalgebra::Vector6<f64>;
    fn of(p: &Params) -> &Self::Data {
        &p.initial_rate
    }
    fn of_mut(p: &mut Params) -> &mut Self::Data {
        &mut p.initial_rate
    }
    fn field(v: &mut Self::Data, i: usize) -> Option<&mut f64> {
        v.get_mut(i)
    }
}

impl Block for Gains {
    const PARAMS: &'static [Param] =
        &[Param::Kp, Param::Kv, Param::ForceLimit, Param::SamplePeriod];
    type Data = Control;
    fn of(p: &Params) -> &Control {
        &p.control
    }
    fn of_mut(p: &mut Params) -> &mut Control {
        &mut p.control
    }
    fn field(c: &mut Control, i: usize) -> Option<&mut f64> {
        [
            &mut c.kp,
            &mut c.kv,
            &mut c.force_limit,
            &mut c.sample_period,
        ]
        .into_iter()
        .nth(i)
    }
}

/// The row with the model's range of `p` as its min and max (none if `p` has no range).
pub const fn ranged<T>(row: Variable<T>, p: Param) -> Variable<T> {
    match p.range() {
        Some(r) => row.min(r.min).max(r.max),
        None => row,
    }
}

fn get<T: HasParams, B: Block>(s: &T, i: usize) -> f64 {
    let mut block = *B::of(s.params());
    B::field(&mut block, i).map_or(f64::NAN, |x| *x)
}

fn set<T: HasParams, B: Block>(s: &mut T, i: usize, v: f64) {
    if let Some(x) = B::field(B::of_mut(s.params_mut()), i) {
        *x = v;
    }
}

/// A fixed Real parameter: number `index` of block `B`, in the model's range of it.
pub const fn param<T: HasParams, B: Block>(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
    index: usize,
) -> Variable<T> {
    let access = Access::Real {
        get: get::<T, B>,
        set: Some(set::<T, B>),
    };
    let row = Variable::new(
        name,
        description,
        Causality::Parameter,
        Variability::Fixed,
        access,
    )
    .maybe_unit(unit)
    .at(index);
    ranged(row, B::PARAMS[index])
}

/// A continuous Real output: element `index` of what `get` reads.
pub const fn output<T>(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
    get: fn(&T, usize) -> f64,
    index: usize,
) -> Variable<T> {
    let access = Access::Real { get, set: None };
    Variable::new(
        name,
        description,
        Causality::Output,
        Variability::Continuous,
        access,
    )
    .maybe_unit(unit)
    .at(index)
    .depends_on(Dependencies::None)
}

/// A continuous Real input: element `index` of what `get`/`set` read and write.
pub const fn input<T>(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
    get: fn(&T, usize) -> f64,
    set: fn(&mut T, usize, f64),
    index: usize,
) -> Variable<T> {
    let access = Access::Real {
        get,
        set: Some(set),
    };
    Variable::new(
        name,
        description,
        Causality::Input,
        Variability::Continuous,
        access,
    )
    .maybe_unit(unit)
    .at(index)
}

/// The geometry and mass data (docs/model.md, "Geometry" and "Mass data"), under the names
/// every FMU of the project uses.
#[rustfmt::skip]
pub const fn mechanism<T: HasParams>() -> [Variable<T>; 19] {
    use GeometryBlock as G;
    [
        param::<T, G>("geometry.r_b", M, "Base radius r_b", 0),
        param::<T, G>("geometry.r_t", M, "Platform radius r_t", 1),
        param::<T, G>("geometry.gamma_b", RAD, "Half the angular separation of a base pair", 2),
        param::<T, G>("geometry.gamma_t", RAD, "Half the angular separation of a platform pair", 3),
        param::<T, Mass>("platform.mass", KG, "Platform mass", 0),
        param::<T, Mass>("platform.Ixx", KG_M2, "Platform inertia about its centre, platform x", 1),
        param::<T, Mass>("platform.Iyy", KG_M2, "Platform inertia about its centre, platform y", 2),
        param::<T, Mass>("platform.Izz", KG_M2, "Platform inertia about its centre, platform z", 3),
        param::<T, Mass>("leg.lower.mass", KG, "Mass of the lower leg part (moves with the U-joint)", 4),
        param::<T, Mass>("leg.lower.com", M, "Centre of mass of the lower part, from the base joint along the leg", 5),
        param::<T, Mass>("leg.lower.Ixx", KG_M2, "Lower part inertia about its centre, leg x", 6),
        param::<T, Mass>("leg.lower.Iyy", KG_M2, "Lower part inertia about its centre, leg y", 7),
        param::<T, Mass>("leg.lower.Izz", KG_M2, "Lower part inertia about its centre, leg axis", 8),
        param::<T, Mass>("leg.upper.mass", KG, "Mass of the upper leg part (slides with the platform joint)", 9),
        param::<T, Mass>("leg.upper.com", M, "Centre of mass of the upper part, below the top joint along the leg", 10),
        param::<T, Mass>("leg.upper.Ixx", KG_M2, "Upper part inertia about its centre, leg x", 11),
        param::<T, Mass>("leg.upper.Iyy", KG_M2, "Upper part inertia about its centre, leg y", 12),
        param::<T, Mass>("leg.upper.Izz", KG_M2, "Upper part inertia about its centre, leg axis", 13),
        param::<T, Mass>("gravity", M_S2, "Gravity along -z of the base frame", 14),
    ]
}

/// The planned path.
#[rustfmt::skip]
pub const fn trajectory<T: HasParams>() -> [Variable<T>; 13] {
    [
        param::<T, Path>("trajectory.start.x", M, "Start pose: platform centre x", 0),
        param::<T, Path>("trajectory.start.y", M, "Start pose: platform centre y", 1),
        param::<T, Path>("trajectory.start.z", M, "Start pose: platform centre z", 2),
        param::<T, Path>("trajectory.start.c1", ONE, "Start pose: Rodrigues parameter c1", 3),
        param::<T, Path>("trajectory.start.c2", ONE, "Start pose: Rodrigues parameter c2", 4),
        param::<T, Path>("trajectory.start.c3", ONE, "Start pose: Rodrigues parameter c3", 5),
        param::<T, Path>("trajectory.end.x", M, "End pose: platform centre x", 6),
        param::<T, Path>("trajectory.end.y", M, "End pose: platform centre y", 7),
        param::<T, Path>("trajectory.end.z", M, "End pose: platform centre z", 8),
        param::<T, Path>("trajectory.end.c1", ONE, "End pose: Rodrigues parameter c1 (the paper's end pose: 0.4)", 9),
        param::<T, Path>("trajectory.end.c2", ONE, "End pose: Rodrigues parameter c2 (the paper's end pose: 0.6)", 10),
        param::<T, Path>("trajectory.end.c3", ONE, "End pose: Rodrigues parameter c3 (the paper's end pose: 0.9)", 11),
        param::<T, Path>("trajectory.duration", S, "Duration t_f of the cubic path (1 s fast, 2 s slow)", 12),
    ]
}

/// The controller's gains.
#[rustfmt::skip]
pub const fn gains<T: HasParams>() -> [Variable<T>; 2] {
    [
        param::<T, Gains>("control.kp", PER_S2, "Proportional gain, K_p = kp I (eq 23)", 0),
        param::<T, Gains>("control.kv", PER_S, "Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)", 1),
    ]
}

#[rustfmt::skip]
pub const fn force_limit<T: HasParams>() -> Variable<T> {
    param::<T, Gains>("control.force_limit", N, "Leg force saturation; 0 = none", 2)
}

#[rustfmt::skip]
pub const fn sample_period<T: HasParams>() -> Variable<T> {
    param::<T, Gains>("control.sample_period", S, "Control sample period (zero-order hold); 0 = continuous, else at least 1e-6 s", 3)
}

/// A fixed parameter that is one of the items of `e`.
pub const fn choice<T>(
    name: &'static str,
    description: &'static str,
    e: &'static Enumeration,
    get: fn(&T, usize) -> i32,
    set: fn(&mut T, usize, i32),
) -> Variable<T> {
    let access = Access::Integer {
        get,
        set: Some(set),
    };
    Variable::new(
        name,
        description,
        Causality::Parameter,
        Variability::Fixed,
        access,
    )
    .enumeration(e)
}

const fn item(name: &'static str, value: i32, description: &'static str) -> Item {
    Item {
        name,
        value,
        description,
    }
}

/// `control.mode`'s items: the values of `srspm::control::Mode`.
pub static CONTROL_MODE: Enumeration = Enumeration {
    name: "ControlMode",
    description:
        "Which generalized forces the controller may use (docs/model.md, \"Control modes\")",
    items: &[
        item(
            "actuated",
            Mode::Actuated as i32,
            "Only the six prismatic joints are driven",
        ),
        item(
            "eq17",
            Mode::Eq17 as i32,
            "Eq 17 as printed: B^# of the inertial part, C q' + G added in full",
        ),
        item(
            "min_norm",
            Mode::MinNorm as i32,
            "The minimum-norm F over all 18 coordinates (argmin |F| subject to eq 18)",
        ),
    ],
};

/// `model.formulation`'s items: the values of `srspm::sim::Formulation`.
pub static FORMULATION: Enumeration = Enumeration {
    name: "Formulation",
    description: "Which equations of motion the plant integrates",
    items: &[
        item(
            "reduced",
            Formulation::Reduced as i32,
            "6 platform coordinates",
        ),
        item(
            "paper",
            Formulation::Paper as i32,
            "The paper's 18 coordinates with 12 loop closures",
        ),
    ],
};

fn get_mode<T: HasParams>(s: &T, _: usize) -> i32 {
    s.params().control.mode as i32
}

fn set_mode<T: HasParams>(s: &mut T, _: usize, v: i32) {
    s.params_mut().control.mode = Mode::from_number(v).unwrap_or(Mode::Actuated);
}

fn get_formulation<T: HasParams>(s: &T, _: usize) -> i32 {
    s.params().formulation as i32
}

fn set_formulation<T: HasParams>(s: &mut T, _: usize, v: i32) {
    s.params_mut().formulation = if v == Formulation::Paper as i32 {
        Formulation::Paper
    } else {
        Formulation::Reduced
    };
}

pub const fn mode<T: HasParams>() -> Variable<T> {
    choice(
        "control.mode",
        "1 = actuated (only the six prismatic joints are driven), 2 = eq 17 as printed (B^# of the inertial part, C q' + G added in full), 3 = the minimum-norm F over all 18 coordinates (argmin |F| subject to eq 18)",
        &CONTROL_MODE,
        get_mode::<T>,
        set_mode::<T>,
    )
}

pub const fn formulation<T: HasParams>() -> Variable<T> {
    choice(
        "model.formulation",
        "1 = reduced (6 platform coordinates), 2 = the paper's 18 coordinates with 12 loop closures",
        &FORMULATION,
        get_formulation::<T>,
        set_formulation::<T>,
    )
}

/// `pose.x` … `pose.c3`: element `i` of `get`.
#[rustfmt::skip]
pub const fn pose<T>(get: fn(&T, usize) -> f64) -> [Variable<T>; 6] {
    [
        output("pose.x", M, "Platform pose: platform centre x", get, 0),
        output("pose.y", M, "Platform pose: platform centre y", get, 1),
        output("pose.z", M, "Platform pose: platform centre z", get, 2),
        output("pose.c1", ONE, "Platform pose: Rodrigues parameter c1", get, 3),
        output("pose.c2", ONE, "Platform pose: Rodrigues parameter c2", get, 4),
        output("pose.c3", ONE, "Platform pose: Rodrigues parameter c3", get, 5),
    ]
}

/// `pose_rate.x` … `pose_rate.c3`: ẋ, element `i` of `get`; der(`pose.*`) in Model Exchange.
#[rustfmt::skip]
pub const fn pose_rate<T>(get: fn(&T, usize) -> f64) -> [Variable<T>; 6] {
    [
        output("pose_rate.x", M_S, "Time derivative of the pose: platform centre x", get, 0).derivative_of("pose.x"),
        output("pose_rate.y", M_S, "Time derivative of the pose: platform centre y", get, 1).derivative_of("pose.y"),
        output("pose_rate.z", M_S, "Time derivative of the pose: platform centre z", get, 2).derivative_of("pose.z"),
        output("pose_rate.c1", PER_S, "Time derivative of the pose: Rodrigues parameter c1", get, 3).derivative_of("pose.c1"),
        output("pose_rate.c2", PER_S, "Time derivative of the pose: Rodrigues parameter c2", get, 4).derivative_of("pose.c2"),
        output("pose_rate.c3", PER_S, "Time derivative of the pose: Rodrigues parameter c3", get, 5).derivative_of("pose.c3"),
    ]
}

/// `pose_acc.x` … `pose_acc.c3`: ẍ, element `i` of `get`; der(`pose_rate.*`) in Model Exchange. It
/// depends on every input directly (the plant's forces).
#[rustfmt::skip]
pub const fn pose_acc<T>(get: fn(&T, usize) -> f64) -> [Variable<T>; 6] {
    const ALL: Dependencies = Dependencies::All;
    [
        output("pose_acc.x", M_S2, "Second time derivative of the pose: platform centre x", get, 0).derivative_of("pose_rate.x").depends_on(ALL),
        output("pose_acc.y", M_S2, "Second time derivative of the pose: platform centre y", get, 1).derivative_of("pose_rate.y").depends_on(ALL),
        output("pose_acc.z", M_S2, "Second time derivative of the pose: platform centre z", get, 2).derivative_of("pose_rate.z").depends_on(ALL),
        output("pose_acc.c1", PER_S2, "Second time derivative of the pose: Rodrigues parameter c1", get, 3).derivative_of("pose_rate.c1").depends_on(ALL),
        output("pose_acc.c2", PER_S2, "Second time derivative of the pose: Rodrigues parameter c2", get, 4).derivative_of("pose_rate.c2").depends_on(ALL),
        output("pose_acc.c3", PER_S2, "Second time derivative of the pose: Rodrigues parameter c3", get, 5).derivative_of("pose_rate.c3").depends_on(ALL),
    ]
}

/// `reference.x` … `reference.c3`: the planned pose, element `i` of `get`.
#[rustfmt::skip]
pub const fn reference<T>(get: fn(&T, usize) -> f64) -> [Variable<T>; 6] {
    [
        output("reference.x", M, "Planned pose: platform centre x", get, 0),
        output("reference.y", M, "Planned pose: platform centre y", get, 1),
        output("reference.z", M, "Planned pose: platform centre z", get, 2),
        output("reference.c1", ONE, "Planned pose: Rodrigues parameter c1", get, 3),
        output("reference.c2", ONE, "Planned pose: Rodrigues parameter c2", get, 4),
        output("reference.c3", ONE, "Planned pose: Rodrigues parameter c3", get, 5),
    ]
}

/// `leg[1].length` … `leg[6].length`.
#[rustfmt::skip]
pub const fn leg_length<T>(get: fn(&T, usize) -> f64) -> [Variable<T>; 6] {
    [
        output("leg[1].length", M, "Length of leg 1", get, 0),
        output("leg[2].length", M, "Length of leg 2", get, 1),
        output("leg[3].length", M, "Length of leg 3", get, 2),
        output("leg[4].length", M, "Length of leg 4", get, 3),
        output("leg[5].length", M, "Length of leg 5", get, 4),
        output("leg[6].length", M, "Length of leg 6", get, 5),
    ]
}

/// cond J as `jacobian.condition` shows it: at most 1/ε (≈ 4.5e15), singular to working precision,
/// where σ_min = 0 makes it infinite (an output is never a non-finite number).
pub fn shown_condition(cond: f64) -> f64 {
    cond.min(1.0 / f64::EPSILON)
}

/// `jacobian.condition` and `constraint.residual`.
#[rustfmt::skip]
pub const fn condition_and_residual<T>(
    condition: fn(&T, usize) -> f64,
    residual: fn(&T, usize) -> f64,
) -> [Variable<T>; 2] {
    [
        output("jacobian.condition", ONE, "Condition number of the 6x6 leg Jacobian", condition, 0),
        output("constraint.residual", ONE, "Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)", residual, 0),
    ]
}

/// Every parameter's value through the table, as f64 (integers exactly).
pub fn save_parameters<T>(table: &[Variable<T>], s: &T) -> Vec<f64> {
    table
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| v.value(s))
        .collect()
}

/// The inverse of `save_parameters`: consumes one value per parameter from `values`, refusing what
/// fmi2SetReal/fmi2SetInteger would refuse (non-finite, outside [min, max]).
pub fn load_parameters<T>(
    table: &[Variable<T>],
    s: &mut T,
    values: &mut impl Iterator<Item = f64>,
) -> Result<(), String> {
    for v in table {
        if v.causality != Causality::Parameter {
            continue;
        }
        let x = values
            .next()
            .ok_or_else(|| format!("the state ends before {}", v.name))?;
        let refuse = |why: String| {
            format!(
                "the state holds a value for {} that it cannot take: {why}",
                v.name
            )
        };
        v.check(x).map_err(refuse)?;
        match v.access {
            Access::Real { set: Some(set), .. } => set(s, v.index, x),
            Access::Integer { set: Some(set), .. } if x.fract() == 0.0 => {
                set(s, v.index, x as i32);
            }
            Access::Boolean { set: Some(set), .. } if x == 0.0 || x == 1.0 => {
                set(s, v.index, x == 1.0);
            }
            _ => {
                return Err(refuse(format!(
                    "{} is not an integer or a Boolean",
                    fmi2::Num(x)
                )))
            }
        }
    }
    Ok(())
}

/// A state that `Slave::serialize` wrote as the parameters (`save_parameters`) and then plain f64
/// records, read back in the same order.
pub struct Saved(std::vec::IntoIter<f64>);

impl Saved {
    /// A fresh `T::new()` with the saved parameters set, and the records that follow them.
    pub fn open<T: fmi2::Slave>(bytes: &[u8]) -> Result<(T, Saved), String> {
        let mut values = crate::get_f64s(bytes)?.into_iter();
        let mut s = T::new();
        load_parameters(T::variables(), &mut s, &mut values)?;
        Ok((s, Saved(values)))
    }

    /// The next record; every one must be finite (a saved flag or time as much as a pose).
    pub fn next(&mut self, what: &str) -> Result<f64, String> {
        let x = self
            .0
            .next()
            .ok_or_else(|| format!("the state ends before {what}"))?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(format!("{what} is {}: not finite", fmi2::Num(x)))
        }
    }

    pub fn vector6(&mut self, what: &str) -> Result<nalgebra::Vector6<f64>, String> {
        let mut v = nalgebra::Vector6::zeros();
        for x in v.iter_mut() {
            *x = self.next(what)?;
        }
        Ok(v)
    }

    /// What is left: the model's own dynamic state, if it was running; every record finite
    /// (even one the model would not read).
    pub fn rest(self) -> Result<Vec<f64>, String> {
        let rest: Vec<f64> = self.0.collect();
        match rest.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(format!(
                "record {i} of the model's state is {}: not finite",
                fmi2::Num(rest[i])
            )),
            None => Ok(rest),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::HasParams;
    use crate::loads::HasLoads;
    use crate::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};
    use fmi2::{Access, Causality, Slave};
    use srspm::params::{ParamError, Parameters};
    use srspm::sim::{Formulation, Params, PlantParams};

    /// Every Real parameter row writes its own number: set each to a distinct value through
    /// its row, then every row reads back exactly its own (so no two rows share a field, and
    /// no index is past its block).
    fn fields_are_distinct<T: Slave>() {
        let mut s = T::new();
        let rows: Vec<_> = T::variables()
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .collect();
        for (k, v) in rows.iter().enumerate() {
            if let Access::Real { set: Some(set), .. } = v.access {
                set(&mut s, v.index, 1000.0 + k as f64);
            }
        }
        for (k, v) in rows.iter().enumerate() {
            if let Access::Real { get, .. } = v.access {
                assert_eq!(get(&s, v.index), 1000.0 + k as f64, "{}", v.name);
            }
        }
    }

    #[test]
    fn every_parameter_row_has_its_own_field() {
        fields_are_distinct::<StewartPlatform>();
        fields_are_distinct::<StewartPlatformPlant>();
        fields_are_distinct::<StewartPlatformController>();
    }

    /// The model's side of the one range: every Real parameter or input row with a min or a max,
    /// written just outside it (past the layer's check, straight through the row), makes the
    /// model's own validation fail for that row's parameter, with the row's name.
    fn model_refuses_just_outside<T: Slave, P: Parameters>(
        s: &T,
        model: impl Fn(&T) -> P,
        validate: impl Fn(&P) -> Result<(), ParamError>,
    ) {
        validate(&model(s)).expect("the defaults are valid");
        let mut checked = 0;
        for v in T::variables() {
            let Access::Real {
                set: Some(set),
                get,
            } = v.access
            else {
                continue;
            };
            // The plant's forces are inputs of no parameter: their one range is the row's, which
            // the layer's setter enforces (fmus/tests/ranges.rs sets every declared bound).
            if v.name.starts_with("force[") {
                continue;
            }
            let outside = [v.min.map(f64::next_down), v.max.map(f64::next_up)];
            for x in outside.into_iter().flatten() {
                let mut t = s.clone();
                set(&mut t, v.index, x);
                let e = validate(&model(&t)).expect_err(v.name);
                let named = crate::names::name(T::variables(), s, &model, e.param);
                assert_eq!(named, v.name, "{x}: {e}");
                // ... and the declared bounds are the range of the parameter refused.
                let r = e.param.range().expect("a refused parameter has a range");
                assert_eq!((v.min, v.max), (Some(r.min), Some(r.max)), "{}", v.name);
                checked += 1;
            }
            // The bounds are the model's own: the default sits inside them.
            let x = get(s, v.index);
            assert!(v.check(x).is_ok(), "{}: {x}", v.name);
        }
        assert!(checked > 40, "{checked}");
    }

    #[test]
    fn the_model_refuses_just_outside_every_declared_range_naming_the_row() {
        let mut closed = StewartPlatform::new();
        closed.target_mut().follow = true;
        model_refuses_just_outside(&closed, HasLoads::model_params, Params::validate);
        let mut controller = StewartPlatformController::new();
        controller.target_mut().follow = true;
        model_refuses_just_outside(&controller, HasLoads::model_params, Params::validate);
        model_refuses_just_outside(
            &StewartPlatformPlant::new(),
            StewartPlatformPlant::plant_params,
            PlantParams::validate,
        );
    }

    /// The items of each enumeration are exactly the values the model has a choice for.
    #[test]
    fn the_enumerations_items_are_the_models_choices() {
        use super::{CONTROL_MODE, FORMULATION};
        for v in -3..8 {
            let mode = srspm::control::Mode::from_number(v);
            assert_eq!(CONTROL_MODE.item(v).is_some(), mode.is_some(), "{v}");
            if let Some(m) = mode {
                let mut s = StewartPlatform::new();
                let row = StewartPlatform::variables()
                    .iter()
                    .find(|r| r.name == "control.mode")
                    .unwrap();
                if let Access::Integer { set: Some(set), .. } = row.access {
                    set(&mut s, 0, v);
                }
                assert_eq!(s.params().control.mode, m);
            }
        }
        let values: Vec<i32> = FORMULATION.items.iter().map(|i| i.value).collect();
        assert_eq!(
            values,
            [Formulation::Reduced as i32, Formulation::Paper as i32]
        );
    }
}
