//! The FMU-state property (issue 23): every state an FMU hands out restores, and continuing from
//! it is bit-identical to continuing without it. Random call sequences (the target, its rates,
//! the wrench, the measured pose, the plant's forces, input derivatives, communication steps; in
//! Model Exchange the time, the states and the event updates), for each FMU in Co-Simulation and
//! Model Exchange, through the FMI 2.0 and the FMI 3.0 functions as the exported symbols call
//! them. In each sequence a state is taken at a random call (get, serialize, free, deserialize);
//! the rest of the sequence runs, then the state is set and the rest runs again: every status,
//! every Real output, and in Model Exchange the derivatives, event indicators and the next event
//! time, must repeat to the bit.
mod common;

use common::{vr, Call, Instance, Version};
use fmi2::Slave;
use srspm_fmus::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};

/// Sequences per FMU, interface and FMI version.
const SEQUENCES: usize = 2000;

/// xorshift64*.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [−1, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, from: &[T]) -> T {
        from[self.below(from.len())]
    }
}

/// The inputs and calls one FMU takes.
struct Plan {
    /// (input, centre, spread): a value centre + spread · u, u in [−1, 1).
    inputs: Vec<(u32, f64, f64)>,
    /// (input, max order, spread) of fmi2SetRealInputDerivatives.
    derivatives: Vec<(u32, i32, f64)>,
    /// Values that are refused, or make the outputs impossible: (input, value).
    hostile: Vec<(u32, f64)>,
}

/// Runs `SEQUENCES` random sequences on one configured instance; the number of states taken
/// and compared.
fn property<S: Slave>(
    version: Version,
    me: bool,
    reals: &[(&str, f64)],
    ints: &[(&str, i32)],
    plan: &Plan,
    seed: u64,
) -> usize {
    let mut inst = Instance::<S>::new(version, me);
    inst.init(reals, ints);
    let base = inst.get_state();
    let (base_time, base_next) = (inst.time, inst.next);
    let mut rng = Rng(seed);
    let mut compared = 0;
    for k in 0..SEQUENCES {
        inst.set_state(base);
        (inst.time, inst.next) = (base_time, base_next);
        let n = 3 + rng.below(8);
        let take = rng.below(n);
        let mut calls = Vec::with_capacity(n + 1);
        for i in 0..n {
            if i == take {
                calls.push(Call::Take);
            }
            let roll = rng.below(20);
            calls.push(if roll < 7 {
                if me {
                    Call::Advance(rng.pick(&[1e-4, 3e-4, 1e-3]))
                } else {
                    Call::Step(rng.pick(&[1e-3, 1e-3, 2.5e-4, 3e-3]))
                }
            } else if roll < 8 && !plan.hostile.is_empty() {
                let (r, v) = rng.pick(&plan.hostile);
                Call::Set(r, v)
            } else if roll < 11 && !plan.derivatives.is_empty() && !me && version == Version::Two {
                let (r, max, spread) = rng.pick(&plan.derivatives);
                let order = 1 + i32::from(max > 1 && rng.below(2) == 1);
                Call::Derivative(r, order, spread * rng.unit())
            } else {
                let (r, centre, spread) = rng.pick(&plan.inputs);
                Call::Set(r, centre + spread * rng.unit())
            });
        }
        let mut first = Vec::new();
        let mut restored = None;
        let mut at = (0, 0.0, 0.0);
        for (i, &call) in calls.iter().enumerate() {
            if let Call::Take = call {
                let s = inst.take().unwrap_or_else(|e| {
                    panic!(
                        "{version:?} me={me} sequence {k}: {e} after {:?}",
                        &calls[..i]
                    )
                });
                restored = Some(s);
                at = (first.len(), inst.time, inst.next);
            }
            // On after a refusal too: the states of refused inputs and failed steps must restore.
            inst.call(call, &mut first);
        }
        let Some(state) = restored else { continue };
        inst.set_state(state);
        inst.free_state(state);
        (inst.time, inst.next) = (at.1, at.2);
        let mut again = Vec::new();
        let from = calls.iter().position(|c| matches!(c, Call::Take)).unwrap();
        for &call in &calls[from..] {
            inst.call(call, &mut again);
        }
        assert!(
            first[at.0..] == again[..],
            "{version:?} me={me} sequence {k}: the restored state goes on differently; calls {calls:?}"
        );
        compared += 1;
    }
    inst.free_state(base);
    inst.free();
    compared
}

/// Each input of `names` around its start value.
fn around<S: Slave>(names: &[&str], spread: f64) -> Vec<(u32, f64, f64)> {
    let s = S::new();
    names
        .iter()
        .map(|n| {
            let r = vr::<S>(n);
            (r, S::variables()[r as usize].value(&s), spread)
        })
        .collect()
}

const POSE: [&str; 6] = ["x", "y", "z", "c1", "c2", "c3"];
const WRENCH: [&str; 6] = [
    "payload.force.x",
    "payload.force.y",
    "payload.force.z",
    "payload.moment.x",
    "payload.moment.y",
    "payload.moment.z",
];

fn named(prefix: &str) -> Vec<String> {
    POSE.iter().map(|c| format!("{prefix}.{c}")).collect()
}

fn refs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

/// The target, its rate and acceleration, the wrench; the values of issue 23 among them.
fn target_plan<S: Slave>() -> Plan {
    let (x, rate, acc) = (named("target"), named("target_rate"), named("target_acc"));
    let mut inputs = around::<S>(&refs(&x), 0.01);
    inputs.extend(around::<S>(&refs(&rate), 0.05));
    inputs.extend(around::<S>(&refs(&acc), 0.5));
    inputs.extend(around::<S>(&WRENCH, 50.0));
    inputs.push((vr::<S>("target_rate.z"), 0.01, 0.0));
    let hostile = vec![
        (vr::<S>("target.z"), 5.0),
        (vr::<S>("target_rate.x"), 5000.0),
        (vr::<S>("payload.force.z"), 1e12),
    ];
    Plan {
        inputs,
        derivatives: Vec::new(),
        hostile,
    }
}

#[test]
fn every_state_of_the_closed_loop_restores_and_continues_bit_identically() {
    let follow = [("trajectory.source", 2)];
    let mut compared = 0;
    for version in [Version::Two, Version::Three] {
        let plan = target_plan::<StewartPlatform>();
        compared += property::<StewartPlatform>(version, false, &[], &follow, &plan, 1);
        let sampled = [("control.sample_period", 1e-3)];
        compared += property::<StewartPlatform>(version, false, &sampled, &follow, &plan, 2);
        compared += property::<StewartPlatform>(version, true, &[], &follow, &plan, 3);
    }
    assert!(compared >= 6 * SEQUENCES * 3 / 4, "{compared}");
}

#[test]
fn every_state_of_the_plant_restores_and_continues_bit_identically() {
    let forces: Vec<String> = (1..=6).map(|i| format!("force[{i}]")).collect();
    let refs: Vec<&str> = forces.iter().map(String::as_str).collect();
    let mut inputs = around::<StewartPlatformPlant>(&refs, 0.0);
    // About the forces that hold the platform against gravity, give or take.
    for i in &mut inputs {
        (i.1, i.2) = (300.0, 200.0);
    }
    inputs.extend(around::<StewartPlatformPlant>(&WRENCH, 50.0));
    let plan = Plan {
        derivatives: inputs[..6].iter().map(|i| (i.0, 2, 1e4)).collect(),
        hostile: vec![
            (vr::<StewartPlatformPlant>("force[1]"), 1.7e308),
            (vr::<StewartPlatformPlant>("force[2]"), 1e300),
        ],
        inputs,
    };
    let mut compared = 0;
    for version in [Version::Two, Version::Three] {
        for me in [false, true] {
            compared += property::<StewartPlatformPlant>(version, me, &[], &[], &plan, 4);
        }
    }
    assert!(compared >= 4 * SEQUENCES * 3 / 4, "{compared}");
}

#[test]
fn every_state_of_the_controller_restores_and_continues_bit_identically() {
    type C = StewartPlatformController;
    let mut plan = target_plan::<C>();
    let (pose, rate) = (named("pose"), named("pose_rate"));
    plan.inputs.extend(around::<C>(&refs(&pose), 0.01));
    plan.inputs.extend(around::<C>(&refs(&rate), 0.05));
    plan.hostile.push((vr::<C>("pose.z"), 999.0));
    plan.derivatives = around::<C>(&refs(&pose), 0.0)
        .into_iter()
        .map(|(r, ..)| (r, 2, 0.1))
        .chain(
            around::<C>(&refs(&named("target")), 0.0)
                .into_iter()
                .map(|(r, ..)| (r, 2, 0.1)),
        )
        .collect();
    plan.derivatives.push((vr::<C>("target.x"), 1, 5000.0));
    let follow = [("trajectory.source", 2)];
    let mut compared = 0;
    for version in [Version::Two, Version::Three] {
        compared += property::<C>(version, false, &[], &follow, &plan, 5);
        compared += property::<C>(version, false, &[], &[], &plan, 6);
    }
    assert!(compared >= 4 * SEQUENCES * 3 / 4, "{compared}");
}
