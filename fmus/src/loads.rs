//! The rows of the external target and of the payload and external wrench (docs/model.md, "External
//! target" and "Payload and wrench"), with what they read and write.

use crate::rows::{
    choice, input, param, ranged, HasParams, Mass, KG, KG_M2, M, M_S, M_S2, N, ONE, PER_S, PER_S2,
};
use fmi2::{Access, Causality, Dependencies, Enumeration, Item, Variability, Variable};
use nalgebra::Vector6;
use srspm::kinematics::paper_start;
use srspm::params::Param;
use srspm::sim::{Input, Params, SimError};

/// The external target as the inputs set it, and whether the loop follows it
/// (`trajectory.source` = 2): one polynomial in the model's time (docs/model.md, "How a set target
/// evolves"), x_d(t) = x + ẋ (t − t_c) + ẍ (t − t_c)² / 2 from the time t_c of the last change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Target {
    pub follow: bool,
    /// x, ẋ, ẍ at `anchor`.
    pub value: [Vector6<f64>; 3],
    /// t_c: the model's time (since the start) of the last change.
    pub anchor: f64,
}

impl Default for Target {
    /// The paper's start pose at rest, not followed.
    fn default() -> Self {
        Self {
            follow: false,
            value: [paper_start(), Vector6::zeros(), Vector6::zeros()],
            anchor: 0.0,
        }
    }
}

impl Target {
    /// The polynomial, if the model follows it.
    pub fn input(&self) -> Option<Input<6>> {
        self.follow.then_some(self.polynomial())
    }

    fn polynomial(&self) -> Input<6> {
        let [x, x_dot, x_ddot] = self.value;
        Input {
            value: x,
            derivatives: Some((self.anchor, x_dot, x_ddot)),
        }
    }

    /// (x_d, ẋ_d, ẍ_d) at the model's time `t`.
    pub fn at(&self, t: f64) -> [Vector6<f64>; 3] {
        let (x, x_dot, x_ddot) = self.polynomial().taylor(t);
        [x, x_dot, x_ddot]
    }

    /// Element `k` (0-17: x_d, ẋ_d, ẍ_d) set to `v` at the model's time `now`: the polynomial is
    /// re-anchored at `now` (the same function) with that element replaced. A value it already has
    /// there changes nothing; false then.
    pub fn set(&mut self, now: f64, k: usize, v: f64) -> bool {
        let mut c = self.at(now);
        if c[k / 6][k % 6].to_bits() == v.to_bits() {
            return false;
        }
        c[k / 6][k % 6] = v;
        self.value = c;
        self.anchor = now;
        true
    }
}

/// A [`Target`] as `Slave::serialize` writes it: x, ẋ, ẍ, then t_c.
pub fn save_target(out: &mut Vec<u8>, t: &Target) {
    crate::put_f64s(out, t.value.iter().flatten().copied());
    crate::put_f64s(out, [t.anchor]);
}

/// The inverse of [`save_target`].
pub fn load_target(saved: &mut crate::rows::Saved, follow: bool) -> Result<Target, String> {
    let mut t = Target {
        follow,
        ..Target::default()
    };
    for v in &mut t.value {
        *v = saved.vector6("the target")?;
    }
    t.anchor = saved.next("the target's time")?;
    Ok(t)
}

/// An FMU with the wrench inputs (its value lives in `params.mechanism.wrench`).
pub trait HasWrench: HasParams {
    /// A target or wrench input changed: the FMU hands it on (in Model Exchange it enters the
    /// derivatives at once).
    fn loads_changed(&mut self);
}

/// An FMU with the target inputs too.
pub trait HasLoads: HasWrench {
    fn target(&self) -> &Target;
    fn target_mut(&mut self) -> &mut Target;
    /// The model's time since the start (0 before initialization).
    fn now(&self) -> f64;

    /// The model's parameters: the prepared ones with the target as set.
    fn model_params(&self) -> Params {
        let mut p = self.prepared_params();
        p.trajectory.target = self.target().input();
        p
    }
}

const CUBIC: i32 = 1;
const TARGET: i32 = 2;

/// `trajectory.source`'s items.
pub static TRAJECTORY_SOURCE: Enumeration = Enumeration {
    name: "TrajectorySource",
    description: "What the controller tracks",
    items: &[
        Item {
            name: "cubic",
            value: CUBIC,
            description: "The built-in cubic path (trajectory.*)",
        },
        Item {
            name: "target",
            value: TARGET,
            description: "The target inputs (target.*, target_rate.*, target_acc.*)",
        },
    ],
};

fn get_source<T: HasLoads>(s: &T, _: usize) -> i32 {
    if s.target().follow {
        TARGET
    } else {
        CUBIC
    }
}

fn set_source<T: HasLoads>(s: &mut T, _: usize, v: i32) {
    s.target_mut().follow = v == TARGET;
}

/// `trajectory.source`: 1 the built-in cubic, 2 the target inputs.
pub const fn source<T: HasLoads>() -> Variable<T> {
    choice(
        "trajectory.source",
        "1 = the built-in cubic path, 2 = the target inputs (target.*, target_rate.*, target_acc.*)",
        &TRAJECTORY_SOURCE,
        get_source::<T>,
        set_source::<T>,
    )
}

/// The target's element now, on its polynomial.
fn get_target<T: HasLoads>(s: &T, i: usize) -> f64 {
    s.target().at(s.now())[i / 6][i % 6]
}

pub(crate) fn set_target<T: HasLoads>(s: &mut T, i: usize, v: f64) {
    let now = s.now();
    if s.target_mut().set(now, i, v) {
        s.loads_changed();
    }
}

/// A target input: element `i % 6` of x_d, ẋ_d or ẍ_d (`i / 6`), within the model's ranges.
const fn target_row<T: HasLoads>(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
    i: usize,
) -> Variable<T> {
    let p = match i / 6 {
        0 => Param::Target(Some(i % 6)),
        1 => Param::TargetRate(i % 6),
        _ => Param::TargetAcc(i % 6),
    };
    let row = input(name, unit, description, get_target::<T>, set_target::<T>, i);
    ranged(row, p)
}

/// `target.*`, `target_rate.*`, `target_acc.*`.
#[rustfmt::skip]
pub const fn target<T: HasLoads>() -> [Variable<T>; 18] {
    [
        target_row::<T>("target.x", M, "External target (trajectory.source = 2): platform centre x", 0),
        target_row::<T>("target.y", M, "External target (trajectory.source = 2): platform centre y", 1),
        target_row::<T>("target.z", M, "External target (trajectory.source = 2): platform centre z", 2),
        target_row::<T>("target.c1", ONE, "External target (trajectory.source = 2): Rodrigues parameter c1", 3),
        target_row::<T>("target.c2", ONE, "External target (trajectory.source = 2): Rodrigues parameter c2", 4),
        target_row::<T>("target.c3", ONE, "External target (trajectory.source = 2): Rodrigues parameter c3", 5),
        target_row::<T>("target_rate.x", M_S, "Time derivative of the target: platform centre x", 6),
        target_row::<T>("target_rate.y", M_S, "Time derivative of the target: platform centre y", 7),
        target_row::<T>("target_rate.z", M_S, "Time derivative of the target: platform centre z", 8),
        target_row::<T>("target_rate.c1", PER_S, "Time derivative of the target: Rodrigues parameter c1", 9),
        target_row::<T>("target_rate.c2", PER_S, "Time derivative of the target: Rodrigues parameter c2", 10),
        target_row::<T>("target_rate.c3", PER_S, "Time derivative of the target: Rodrigues parameter c3", 11),
        target_row::<T>("target_acc.x", M_S2, "Second time derivative of the target (the law's feed-forward): platform centre x", 12),
        target_row::<T>("target_acc.y", M_S2, "Second time derivative of the target (the law's feed-forward): platform centre y", 13),
        target_row::<T>("target_acc.z", M_S2, "Second time derivative of the target (the law's feed-forward): platform centre z", 14),
        target_row::<T>("target_acc.c1", PER_S2, "Second time derivative of the target (the law's feed-forward): Rodrigues parameter c1", 15),
        target_row::<T>("target_acc.c2", PER_S2, "Second time derivative of the target (the law's feed-forward): Rodrigues parameter c2", 16),
        target_row::<T>("target_acc.c3", PER_S2, "Second time derivative of the target (the law's feed-forward): Rodrigues parameter c3", 17),
    ]
}

/// The payload's parameters: fields 15..25 of the [`Mass`] block.
#[rustfmt::skip]
pub const fn payload<T: HasParams>() -> [Variable<T>; 10] {
    [
        param::<T, Mass>("payload.mass", KG, "Mass of a rigid payload fixed to the platform; 0 = none", 15),
        param::<T, Mass>("payload.com.x", M, "Payload centre of mass in the platform frame, from the platform centre: x", 16),
        param::<T, Mass>("payload.com.y", M, "Payload centre of mass in the platform frame, from the platform centre: y", 17),
        param::<T, Mass>("payload.com.z", M, "Payload centre of mass in the platform frame, from the platform centre: z", 18),
        param::<T, Mass>("payload.Ixx", KG_M2, "Payload inertia tensor about its centre of mass, platform frame: xx", 19),
        param::<T, Mass>("payload.Iyy", KG_M2, "Payload inertia tensor about its centre of mass, platform frame: yy", 20),
        param::<T, Mass>("payload.Izz", KG_M2, "Payload inertia tensor about its centre of mass, platform frame: zz", 21),
        param::<T, Mass>("payload.Ixy", KG_M2, "Payload inertia tensor about its centre of mass, platform frame: the element xy (= yx)", 22),
        param::<T, Mass>("payload.Ixz", KG_M2, "Payload inertia tensor about its centre of mass, platform frame: the element xz (= zx)", 23),
        param::<T, Mass>("payload.Iyz", KG_M2, "Payload inertia tensor about its centre of mass, platform frame: the element yz (= zy)", 24),
    ]
}

fn get_wrench<T: HasWrench>(s: &T, i: usize) -> f64 {
    s.params().mechanism.wrench[i]
}

fn set_wrench<T: HasWrench>(s: &mut T, i: usize, v: f64) {
    let w = &mut s.params_mut().mechanism.wrench[i];
    if w.to_bits() != v.to_bits() {
        *w = v;
        s.loads_changed();
    }
}

const N_M: Option<&str> = Some("N.m");

const fn wrench_row<T: HasWrench>(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
    i: usize,
) -> Variable<T> {
    let row = input(name, unit, description, get_wrench::<T>, set_wrench::<T>, i);
    ranged(row, Param::Wrench(i))
}

/// `payload.force.*` and `payload.moment.*`: the external wrench, base frame.
#[rustfmt::skip]
pub const fn wrench<T: HasWrench>(what: &'static [&'static str; 6]) -> [Variable<T>; 6] {
    [
        wrench_row::<T>("payload.force.x", N, what[0], 0),
        wrench_row::<T>("payload.force.y", N, what[1], 1),
        wrench_row::<T>("payload.force.z", N, what[2], 2),
        wrench_row::<T>("payload.moment.x", N_M, what[3], 3),
        wrench_row::<T>("payload.moment.y", N_M, what[4], 4),
        wrench_row::<T>("payload.moment.z", N_M, what[5], 5),
    ]
}

/// The plant's wrench: it acts on the platform.
pub const ACTING: [&str; 6] = [
    "External force on the platform at its centre, base frame: x",
    "External force on the platform at its centre, base frame: y",
    "External force on the platform at its centre, base frame: z",
    "External moment on the platform about its centre, base frame: x",
    "External moment on the platform about its centre, base frame: y",
    "External moment on the platform about its centre, base frame: z",
];

/// The controller's wrench: measured, fed forward.
pub const MEASURED: [&str; 6] = [
    "Measured external force on the platform at its centre, base frame (fed forward): x",
    "Measured external force on the platform at its centre, base frame (fed forward): y",
    "Measured external force on the platform at its centre, base frame (fed forward): z",
    "Measured external moment on the platform about its centre, base frame (fed forward): x",
    "Measured external moment on the platform about its centre, base frame (fed forward): y",
    "Measured external moment on the platform about its centre, base frame (fed forward): z",
];

fn get_flag<T: HasParams>(s: &T, i: usize) -> bool {
    let c = &s.params().control;
    [c.payload_known, c.wrench_feedforward][i]
}

fn set_flag<T: HasParams>(s: &mut T, i: usize, v: bool) {
    let c = &mut s.params_mut().control;
    *[&mut c.payload_known, &mut c.wrench_feedforward][i] = v;
}

const fn flag<T: HasParams>(
    name: &'static str,
    description: &'static str,
    i: usize,
) -> Variable<T> {
    Variable::new(
        name,
        description,
        Causality::Parameter,
        Variability::Fixed,
        Access::Boolean {
            get: get_flag::<T>,
            set: Some(set_flag::<T>),
        },
    )
    .at(i)
}

/// `control.payload_known` and `control.wrench_feedforward` (the closed loop).
pub const fn control_model<T: HasParams>() -> [Variable<T>; 2] {
    [
        flag::<T>(
            "control.payload_known",
            "The controller's model includes the payload (false: the PD alone holds it)",
            0,
        ),
        flag::<T>(
            "control.wrench_feedforward",
            "The controller feeds the external wrench forward (false: the PD alone holds it)",
            1,
        ),
    ]
}

/// The message of a step or a law refused for the target: the target's inputs with their values,
/// the time, and why.
pub fn target_message<T: HasLoads>(table: &[Variable<T>], s: &T, e: &SimError) -> String {
    let inputs: Vec<String> = table
        .iter()
        .filter(|v| v.causality == Causality::Input && v.name.starts_with("target"))
        .map(|v| format!("{} = {}", v.name, fmi2::Num(v.value(s))))
        .collect();
    format!("{e} (inputs {})", inputs.join(", "))
}

/// The same rows with `depends` as their dependencies.
pub const fn depending<T, const K: usize>(
    mut rows: [Variable<T>; K],
    depends: Dependencies,
) -> [Variable<T>; K] {
    let mut i = 0;
    while i < K {
        rows[i] = rows[i].depends_on(depends);
        i += 1;
    }
    rows
}

/// The inputs of the target's pose, on which the reference depends.
pub const TARGET_POSE: Dependencies = Dependencies::On(&[
    "target.x",
    "target.y",
    "target.z",
    "target.c1",
    "target.c2",
    "target.c3",
]);
