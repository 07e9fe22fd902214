//! Variable rows shared by the FMUs: each FMU keeps its parameters in a `Params`, so one set of rows
//! serves them all, and their parameter names cannot drift apart.

use fmi2::{Access, Causality, Dependencies, Variability, Variable};
use srspm::control::Mode;
use srspm::params::Mechanism;
use srspm::sim::{Formulation, Params};

/// An FMU's instance data that holds its parameters in a `Params`.
pub trait HasParams: 'static {
    fn params(&self) -> &Params;
    fn params_mut(&mut self) -> &mut Params;

    /// The parameters as the model needs them: the attachment points follow the geometry as set.
    fn prepared_params(&self) -> Params {
        let mut p = self.params().clone();
        p.mechanism = Mechanism::new(p.mechanism.geometry, p.mechanism.mass);
        p
    }
}

pub const M: Option<&str> = Some("m");
pub const RAD: Option<&str> = Some("rad");
pub const KG: Option<&str> = Some("kg");
pub const KG_M2: Option<&str> = Some("kg.m2");
pub const N: Option<&str> = Some("N");
pub const S: Option<&str> = Some("s");
pub const M_S: Option<&str> = Some("m/s");
/// Dimensionless (Rodrigues parameters, condition numbers).
pub const ONE: Option<&str> = None;

/// Adds a unit when there is one.
pub fn with_unit<T>(v: Variable<T>, unit: Option<&'static str>) -> Variable<T> {
    match unit {
        Some(u) => v.unit(u),
        None => v,
    }
}

/// A fixed Real parameter stored at `params.<path>` of an instance of `$t`.
#[macro_export]
macro_rules! parameter {
    ($t:ty, $name:literal, $unit:expr, $description:expr, $($path:tt)+) => {
        $crate::rows::with_unit(
            fmi2::Variable::new(
                $name,
                $description,
                fmi2::Causality::Parameter,
                fmi2::Variability::Fixed,
                fmi2::Access::Real {
                    get: |s: &$t| $crate::rows::HasParams::params(s).$($path)+,
                    set: Some(|s: &mut $t, v: f64| $crate::rows::HasParams::params_mut(s).$($path)+ = v),
                },
            ),
            $unit,
        )
    };
}

/// A continuous Real output computed by `$get` from an instance of `$t`.
#[macro_export]
macro_rules! output {
    ($t:ty, $name:expr, $unit:expr, $description:expr, $dependencies:expr, $get:expr) => {
        $crate::rows::with_unit(
            fmi2::Variable::new(
                $name,
                $description,
                fmi2::Causality::Output,
                fmi2::Variability::Continuous,
                fmi2::Access::Real {
                    get: $get,
                    set: None,
                },
            ),
            $unit,
        )
        .depends_on($dependencies)
    };
}

/// The six getters `s.<path>[i]`, as fn pointers.
#[macro_export]
macro_rules! getters {
    ($t:ty, $($path:tt)+) => {{
        let getters: [fn(&$t) -> f64; 6] = [
            |s: &$t| s.$($path)+[0],
            |s: &$t| s.$($path)+[1],
            |s: &$t| s.$($path)+[2],
            |s: &$t| s.$($path)+[3],
            |s: &$t| s.$($path)+[4],
            |s: &$t| s.$($path)+[5],
        ];
        getters
    }};
}

/// Six continuous Real outputs `$names[i]` read from `s.<path>[i]`.
#[macro_export]
macro_rules! indexed {
    ($t:ty, $names:expr, $units:expr, $descriptions:expr, $dependencies:expr, $($path:tt)+) => {{
        let (names, units, descriptions) = ($names, $units, $descriptions);
        let getters = $crate::getters!($t, $($path)+);
        (0..6).map(move |i| {
            $crate::output!($t, names[i], units[i], descriptions[i], $dependencies, getters[i])
        })
    }};
}

/// Six continuous Real inputs `$names[i]` stored at `s.<path>[i]`.
#[macro_export]
macro_rules! inputs {
    ($t:ty, $names:expr, $units:expr, $descriptions:expr, $($path:tt)+) => {{
        let (names, units, descriptions) = ($names, $units, $descriptions);
        let getters = $crate::getters!($t, $($path)+);
        let setters: [fn(&mut $t, f64); 6] = [
            |s: &mut $t, v: f64| s.$($path)+[0] = v,
            |s: &mut $t, v: f64| s.$($path)+[1] = v,
            |s: &mut $t, v: f64| s.$($path)+[2] = v,
            |s: &mut $t, v: f64| s.$($path)+[3] = v,
            |s: &mut $t, v: f64| s.$($path)+[4] = v,
            |s: &mut $t, v: f64| s.$($path)+[5] = v,
        ];
        (0..6).map(move |i| $crate::input!($t, names[i], units[i], descriptions[i], getters[i], setters[i]))
    }};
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

/// A continuous Real input stored by `$get`/`$set`.
#[macro_export]
macro_rules! input {
    ($t:ty, $name:expr, $unit:expr, $description:expr, $get:expr, $set:expr) => {
        $crate::rows::with_unit(
            fmi2::Variable::new(
                $name,
                $description,
                fmi2::Causality::Input,
                fmi2::Variability::Continuous,
                fmi2::Access::Real {
                    get: $get,
                    set: Some($set),
                },
            ),
            $unit,
        )
    };
}

/// The geometry and mass data (REFERENCE.md), under the names every FMU of the project uses.
pub fn mechanism<T: HasParams>() -> Vec<Variable<T>> {
    vec![
        parameter!(
            T,
            "geometry.r_b",
            M,
            "Base radius r_b",
            mechanism.geometry.r_b
        ),
        parameter!(
            T,
            "geometry.r_t",
            M,
            "Platform radius r_t",
            mechanism.geometry.r_t
        ),
        parameter!(
            T,
            "geometry.gamma_b",
            RAD,
            "Half the angular separation of a base pair",
            mechanism.geometry.gamma_b
        ),
        parameter!(
            T,
            "geometry.gamma_t",
            RAD,
            "Half the angular separation of a platform pair",
            mechanism.geometry.gamma_t
        ),
        parameter!(
            T,
            "platform.mass",
            KG,
            "Platform mass",
            mechanism.mass.platform.mass
        ),
        parameter!(
            T,
            "platform.Ixx",
            KG_M2,
            "Platform inertia about its centre, platform x",
            mechanism.mass.platform.inertia.x
        ),
        parameter!(
            T,
            "platform.Iyy",
            KG_M2,
            "Platform inertia about its centre, platform y",
            mechanism.mass.platform.inertia.y
        ),
        parameter!(
            T,
            "platform.Izz",
            KG_M2,
            "Platform inertia about its centre, platform z",
            mechanism.mass.platform.inertia.z
        ),
        parameter!(
            T,
            "leg.lower.mass",
            KG,
            "Mass of the lower leg part (moves with the U-joint)",
            mechanism.mass.lower.body.mass
        ),
        parameter!(
            T,
            "leg.lower.com",
            M,
            "Centre of mass of the lower part, from the base joint along the leg",
            mechanism.mass.lower.com
        ),
        parameter!(
            T,
            "leg.lower.Ixx",
            KG_M2,
            "Lower part inertia about its centre, leg x",
            mechanism.mass.lower.body.inertia.x
        ),
        parameter!(
            T,
            "leg.lower.Iyy",
            KG_M2,
            "Lower part inertia about its centre, leg y",
            mechanism.mass.lower.body.inertia.y
        ),
        parameter!(
            T,
            "leg.lower.Izz",
            KG_M2,
            "Lower part inertia about its centre, leg axis",
            mechanism.mass.lower.body.inertia.z
        ),
        parameter!(
            T,
            "leg.upper.mass",
            KG,
            "Mass of the upper leg part (slides with the platform joint)",
            mechanism.mass.upper.body.mass
        ),
        parameter!(
            T,
            "leg.upper.com",
            M,
            "Centre of mass of the upper part, below the top joint along the leg",
            mechanism.mass.upper.com
        ),
        parameter!(
            T,
            "leg.upper.Ixx",
            KG_M2,
            "Upper part inertia about its centre, leg x",
            mechanism.mass.upper.body.inertia.x
        ),
        parameter!(
            T,
            "leg.upper.Iyy",
            KG_M2,
            "Upper part inertia about its centre, leg y",
            mechanism.mass.upper.body.inertia.y
        ),
        parameter!(
            T,
            "leg.upper.Izz",
            KG_M2,
            "Upper part inertia about its centre, leg axis",
            mechanism.mass.upper.body.inertia.z
        ),
        parameter!(
            T,
            "gravity",
            Some("m/s2"),
            "Gravity along -z of the base frame",
            mechanism.mass.gravity
        ),
    ]
}

/// The planned path.
pub fn trajectory<T: HasParams>() -> Vec<Variable<T>> {
    vec![
        parameter!(
            T,
            "trajectory.start.x",
            M,
            "Start pose: platform centre x",
            trajectory.start[0]
        ),
        parameter!(
            T,
            "trajectory.start.y",
            M,
            "Start pose: platform centre y",
            trajectory.start[1]
        ),
        parameter!(
            T,
            "trajectory.start.z",
            M,
            "Start pose: platform centre z",
            trajectory.start[2]
        ),
        parameter!(
            T,
            "trajectory.start.c1",
            ONE,
            "Start pose: Rodrigues parameter c1",
            trajectory.start[3]
        ),
        parameter!(
            T,
            "trajectory.start.c2",
            ONE,
            "Start pose: Rodrigues parameter c2",
            trajectory.start[4]
        ),
        parameter!(
            T,
            "trajectory.start.c3",
            ONE,
            "Start pose: Rodrigues parameter c3",
            trajectory.start[5]
        ),
        parameter!(
            T,
            "trajectory.end.x",
            M,
            "End pose: platform centre x",
            trajectory.end[0]
        ),
        parameter!(
            T,
            "trajectory.end.y",
            M,
            "End pose: platform centre y",
            trajectory.end[1]
        ),
        parameter!(
            T,
            "trajectory.end.z",
            M,
            "End pose: platform centre z",
            trajectory.end[2]
        ),
        parameter!(
            T,
            "trajectory.end.c1",
            ONE,
            "End pose: Rodrigues parameter c1 (the paper's end pose: 0.4)",
            trajectory.end[3]
        ),
        parameter!(
            T,
            "trajectory.end.c2",
            ONE,
            "End pose: Rodrigues parameter c2 (the paper's end pose: 0.6)",
            trajectory.end[4]
        ),
        parameter!(
            T,
            "trajectory.end.c3",
            ONE,
            "End pose: Rodrigues parameter c3 (the paper's end pose: 0.9)",
            trajectory.end[5]
        ),
        parameter!(
            T,
            "trajectory.duration",
            S,
            "Duration t_f of the cubic path (1 s fast, 2 s slow)",
            trajectory.duration
        ),
    ]
}

/// The controller's gains and force limit.
pub fn gains<T: HasParams>() -> Vec<Variable<T>> {
    vec![
        parameter!(
            T,
            "control.kp",
            Some("1/s2"),
            "Proportional gain, K_p = kp I (eq 23)",
            control.kp
        ),
        parameter!(
            T,
            "control.kv",
            Some("1/s"),
            "Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)",
            control.kv
        ),
    ]
}

pub fn force_limit<T: HasParams>() -> Variable<T> {
    parameter!(
        T,
        "control.force_limit",
        N,
        "Leg force saturation; 0 = none",
        control.force_limit
    )
    .min(0.0)
}

fn integer<T>(
    name: &'static str,
    description: &'static str,
    get: fn(&T) -> i32,
    set: fn(&mut T, i32),
) -> Variable<T> {
    Variable::new(
        name,
        description,
        Causality::Parameter,
        Variability::Fixed,
        Access::Integer {
            get,
            set: Some(set),
        },
    )
    .min(1.0)
    .max(2.0)
}

pub fn mode<T: HasParams>() -> Variable<T> {
    integer(
        "control.mode",
        "1 = actuated (only the six prismatic joints are driven), 2 = paper (minimum-norm F over all 18 coordinates, eq 17)",
        |s| s.params().control.mode as i32,
        |s, v| s.params_mut().control.mode = if v == 2 { Mode::Paper } else { Mode::Actuated },
    )
}

pub fn formulation<T: HasParams>() -> Variable<T> {
    integer(
        "model.formulation",
        "1 = reduced (6 platform coordinates), 2 = the paper's 18 coordinates with 12 loop closures",
        |s| s.params().formulation as i32,
        |s, v| {
            s.params_mut().formulation = if v == 2 {
                Formulation::Paper
            } else {
                Formulation::Reduced
            }
        },
    )
}

/// The six pose coordinates' names under a prefix, with their units and descriptions.
pub const POSE: [(&str, Option<&str>, &str); 6] = [
    ("x", M, "platform centre x"),
    ("y", M, "platform centre y"),
    ("z", M, "platform centre z"),
    ("c1", ONE, "Rodrigues parameter c1"),
    ("c2", ONE, "Rodrigues parameter c2"),
    ("c3", ONE, "Rodrigues parameter c3"),
];

pub const POSE_UNITS: [Option<&str>; 6] = [M, M, M, ONE, ONE, ONE];

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// "`what` platform centre x" … "`what` Rodrigues parameter c3".
pub fn pose_descriptions(what: &str) -> [&'static str; 6] {
    std::array::from_fn(|i| leak(format!("{what} {}", POSE[i].2)))
}

/// `pattern` with # replaced by 1 … 6.
pub fn leg_descriptions(pattern: &str) -> [&'static str; 6] {
    leg_names(pattern)
}

/// "prefix.x" … "prefix.c3", leaked once per table (the tables are built once per process).
pub fn pose_names(prefix: &str) -> [&'static str; 6] {
    std::array::from_fn(|i| leak(format!("{prefix}.{}", POSE[i].0)))
}

/// "leg[1].suffix" … "leg[6].suffix".
pub fn leg_names(pattern: &str) -> [&'static str; 6] {
    std::array::from_fn(|i| leak(pattern.replace('#', &(i + 1).to_string())))
}

/// Every parameter's value through the table, as f64 (integers exactly).
pub fn save_parameters<T>(table: &[Variable<T>], s: &T) -> Vec<f64> {
    table
        .iter()
        .filter_map(|v| match (&v.causality, &v.access) {
            (Causality::Parameter, Access::Real { get, .. }) => Some(get(s)),
            (Causality::Parameter, Access::Integer { get, .. }) => Some(get(s) as f64),
            _ => None,
        })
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
        if !matches!(v.causality, Causality::Parameter) {
            continue;
        }
        let x = values
            .next()
            .ok_or_else(|| format!("the state ends before {}", v.name))?;
        let inside = x.is_finite() && v.min.is_none_or(|m| x >= m) && v.max.is_none_or(|m| x <= m);
        if !inside {
            return Err(format!(
                "the state holds {x} for {}, which it cannot take",
                v.name
            ));
        }
        match &v.access {
            Access::Real { set: Some(set), .. } => set(s, x),
            Access::Integer { set: Some(set), .. } if x.fract() == 0.0 => set(s, x as i32),
            _ => {
                return Err(format!(
                    "the state holds {x} for {}, which it cannot take",
                    v.name
                ))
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

    pub fn next(&mut self, what: &str) -> Result<f64, String> {
        self.0
            .next()
            .ok_or_else(|| format!("the state ends before {what}"))
    }

    pub fn vector6(&mut self, what: &str) -> Result<nalgebra::Vector6<f64>, String> {
        let mut v = nalgebra::Vector6::zeros();
        for x in v.iter_mut() {
            *x = self.next(what)?;
        }
        Ok(v)
    }

    /// What is left: the model's own dynamic state, if it was running.
    pub fn rest(self) -> Vec<f64> {
        self.0.collect()
    }
}

/// `Dependencies::On` over a list built at run time.
pub fn on(names: Vec<&'static str>) -> Dependencies {
    Dependencies::On(Box::leak(names.into_boxed_slice()))
}
