//! The model's parameters under the binding's names: the one place where a `srspm::params::Param`
//! becomes a variable name, found through the variable table itself (no second list).
//!
//! For a parameter p, the name is that of the Real parameter (or input) row whose setter moves p in the model
//! parameters the binding hands on (`model`): each row's setter is tried with two probe values on a
//! copy of the instance. A whole pose (`Param::Start(None)`) is named by the common prefix of its
//! six rows ("trajectory.start"). A parameter no row sets (the tolerance, set by
//! fmi2SetupExperiment) keeps the model's own name.

use fmi2::{Access, Causality, Variable};
use srspm::params::{Param, ParamError, Parameters};

/// Two values no default holds, to tell which row sets a parameter.
const PROBES: [f64; 2] = [0.123_456_789_012_345_6, -9.876_543_210_987_654];

fn row_of<S: Clone, P: Parameters>(
    table: &[Variable<S>],
    s: &S,
    model: &impl Fn(&S) -> P,
    p: Param,
) -> Option<&'static str> {
    table.iter().find_map(|v| match (&v.causality, &v.access) {
        (Causality::Parameter | Causality::Input, Access::Real { set: Some(set), .. }) => {
            let moves = PROBES.iter().all(|&probe| {
                let mut t = s.clone();
                set(&mut t, v.index, probe);
                model(&t).value(p) == Some(probe)
            });
            moves.then_some(v.name)
        }
        _ => None,
    })
}

/// The binding's name of `p` (see the module's comment).
pub fn name<S: Clone, P: Parameters>(
    table: &[Variable<S>],
    s: &S,
    model: impl Fn(&S) -> P,
    p: Param,
) -> String {
    if let Some(name) = row_of(table, s, &model, p) {
        return name.to_string();
    }
    let elements: Option<Vec<&str>> = (0..6)
        .map(|i| p.element(i).and_then(|e| row_of(table, s, &model, e)))
        .collect();
    match elements {
        Some(names) => {
            let first = names[0];
            let common = names.iter().fold(first.len(), |n, name| {
                first
                    .bytes()
                    .zip(name.bytes())
                    .take(n)
                    .take_while(|(a, b)| a == b)
                    .count()
            });
            first[..common].trim_end_matches('.').to_string()
        }
        None => p.to_string(),
    }
}

/// The error as the user of the FMU reads it: `"<variable>: <why>"` when the user set that
/// variable; else (a default made invalid by another value, or a start pose the values set move)
/// the values set away from their defaults first, which are what the user can change:
/// `"leg.stroke.min = 3: with it, leg.stroke.max (not set) must be > …"`, `"geometry.r_t = 2: with
/// it, the start pose (initial.offset not set) puts a leg outside …"`.
pub fn message<S: fmi2::Slave, P: Parameters>(
    table: &[Variable<S>],
    s: &S,
    model: impl Fn(&S) -> P,
    e: &ParamError,
) -> String {
    let blamed = name(table, s, model, e.param);
    let defaults = S::new();
    let differs = |v: &Variable<S>| v.value(s).to_bits() != v.value(&defaults).to_bits();
    let settable =
        |v: &&Variable<S>| matches!(v.causality, Causality::Parameter | Causality::Input);
    let rows: Vec<&Variable<S>> = table
        .iter()
        .filter(settable)
        .filter(|v| {
            v.name == blamed
                || v.name
                    .strip_prefix(blamed.as_str())
                    .is_some_and(|r| r.starts_with('.'))
        })
        .collect();
    let changed: Vec<String> = table
        .iter()
        .filter(settable)
        .filter(|v| differs(v))
        .map(|v| format!("{} = {}", v.name, fmi2::Num(v.value(s))))
        .collect();
    if rows.is_empty() || rows.iter().any(|v| differs(v)) || changed.is_empty() {
        return format!("{blamed}: {}", e.message);
    }
    let pose = matches!(
        e.param,
        Param::Start(None) | Param::InitialOffset(None) | Param::InitialPose(None)
    );
    let what = if pose {
        format!("the start pose ({blamed} not set)")
    } else {
        format!("{blamed} (not set)")
    };
    let with = if changed.len() == 1 { "it" } else { "them" };
    format!("{}: with {with}, {what} {}", changed.join(", "), e.message)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loads::HasLoads;
    use crate::rows::HasParams;
    use crate::{StewartPlatform, StewartPlatformPlant};
    use fmi2::Slave;
    use srspm::params::Part;

    fn closed_loop(p: Param) -> String {
        let s = StewartPlatform::new();
        name(StewartPlatform::variables(), &s, |s| s.params().clone(), p)
    }

    #[test]
    fn model_parameters_get_the_tables_names() {
        assert_eq!(closed_loop(Param::PlatformMass), "platform.mass");
        assert_eq!(closed_loop(Param::PlatformInertia(2)), "platform.Izz");
        assert_eq!(closed_loop(Param::LegCom(Part::Upper)), "leg.upper.com");
        assert_eq!(closed_loop(Param::Start(Some(4))), "trajectory.start.c2");
        assert_eq!(closed_loop(Param::Start(None)), "trajectory.start");
        assert_eq!(closed_loop(Param::InitialOffset(None)), "initial.offset");
        assert_eq!(closed_loop(Param::SamplePeriod), "control.sample_period");
        assert_eq!(closed_loop(Param::Tolerance), "tolerance");
        assert_eq!(closed_loop(Param::PayloadMass), "payload.mass");
        assert_eq!(closed_loop(Param::PayloadCom(2)), "payload.com.z");
        assert_eq!(closed_loop(Param::PayloadInertia(3)), "payload.Ixy");
        // The inputs too: the target's, when the loop follows it.
        let mut s = StewartPlatform::new();
        s.target_mut().follow = true;
        let target = |p| {
            name(
                StewartPlatform::variables(),
                &s,
                crate::loads::HasLoads::model_params,
                p,
            )
        };
        assert_eq!(target(Param::Target(Some(3))), "target.c1");
        assert_eq!(target(Param::Target(None)), "target");
        assert_eq!(target(Param::TargetAcc(2)), "target_acc.z");
        let s = StewartPlatformPlant::new();
        let plant = |p| {
            name(
                StewartPlatformPlant::variables(),
                &s,
                StewartPlatformPlant::plant_params,
                p,
            )
        };
        assert_eq!(plant(Param::InitialPose(None)), "initial");
        assert_eq!(plant(Param::InitialPose(Some(0))), "initial.x");
        assert_eq!(plant(Param::InitialRate(Some(3))), "initial.rate.c1");
    }
}
