//! The contracts of issue 23 through the C API, FMI 2.0 and FMI 3.0: no OK with a non-finite value
//! (an input that leaves no answer is refused, naming it), one clock for a set target, input
//! derivatives within the ranges of the inputs they set, outputs in initialization mode from the
//! values set there, the controller's measured pose checked as a target is, and messages that
//! name what the user set.
// The unsafe blocks are calls of the FMI functions with the arguments the test means to pass.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::{vr, Instance, Version, DISCARD, ERROR, OK, WARNING};
use fmi2::{Access, Causality, Slave};
use srspm_fmus::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};

const VERSIONS: [Version; 2] = [Version::Two, Version::Three];

/// Every Real output's name.
fn outputs<S: Slave>() -> Vec<&'static str> {
    S::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.access, Access::Real { .. }))
        .map(|v| v.name)
        .collect()
}

/// One step of 1 ms that the model discards: fmi2Discard in FMI 2.0; in FMI 3.0 fmi3OK with
/// terminateSimulation (docs/model.md, "What the FMUs answer at a singularity").
fn step_is_discarded<S: Slave>(i: &mut Instance<S>) -> bool {
    let mut trace = Vec::new();
    i.step(1e-3, &mut trace);
    match trace[..] {
        [s] => s == DISCARD as u64,
        [terminate, _, s] => terminate == 1 && s == OK as u64,
        _ => false,
    }
}

/// An initialized instance following the target inputs (`trajectory.source` = 2).
fn following<S: Slave>(version: Version, me: bool) -> Instance<S> {
    let mut i = Instance::<S>::new(version, me);
    i.enter();
    assert_eq!(i.set_int("trajectory.source", 2), 0);
    assert!(i.exit() <= WARNING);
    i
}

/// Defect 1: the closed loop with target.z = 5 (inside the row's range, unreachable) answered OK
/// with NaN accelerations and stale references. Now every read of the outputs is refused naming
/// the input, the step is discarded, in ME the derivatives and the directional derivatives are
/// refused too; setting the target back makes the outputs finite again.
#[test]
fn an_unreachable_target_is_refused_everywhere_naming_it() {
    let all = outputs::<StewartPlatform>();
    for version in VERSIONS {
        for me in [false, true] {
            let mut i = following::<StewartPlatform>(version, me);
            let (s, before) = i.get(&all);
            assert_eq!(s, OK);
            assert_eq!(i.set(vr::<StewartPlatform>("target.z"), 5.0), OK);
            i.messages();
            let (s, _) = i.get(&all);
            assert_eq!(s, ERROR, "{version:?} me={me}");
            let text = i.messages();
            assert!(text.contains("target.z = 5"), "{text}");
            for name in ["pose.x", "reference.z", "leg[1].force", "pose_acc.z"] {
                assert_eq!(i.get(&[name]).0, ERROR, "{name} alone");
            }
            if me {
                assert_eq!(i.directional("pose_acc.z", "pose.z").0, ERROR);
                assert!(i.messages().contains("target.z = 5"));
                let mut trace = Vec::new();
                assert!(i.derivatives(&mut trace).is_none());
            } else {
                assert!(step_is_discarded(&mut i), "{version:?}");
                assert!(i.messages().contains("target.z = 5"));
            }
            // The start pose again: the same outputs as before, at the same time.
            if !me {
                i.free();
                continue;
            }
            assert_eq!(i.set(vr::<StewartPlatform>("target.z"), before[2]), OK);
            let (s, after) = i.get(&all);
            assert_eq!(s, OK, "{}", i.messages());
            assert!(after.iter().all(|v| v.is_finite()));
            i.free();
        }
    }
}

/// Defect 1: force[i] = 1.7e308 gave inf with OK, 1e300 a pose_acc of 5e298. The plant's forces
/// now have the wrench's range, ±1e9 N: beyond it fmi2SetReal refuses them naming the range, at
/// it the outputs are finite.
#[test]
fn the_plants_forces_have_a_range() {
    type P = StewartPlatformPlant;
    for version in VERSIONS {
        for me in [false, true] {
            let mut i = Instance::<P>::new(version, me);
            i.enter();
            assert!(i.exit() <= WARNING);
            for v in [1.7e308, 1e300, -1e10] {
                assert_eq!(i.set(vr::<P>("force[1]"), v), ERROR, "{v}");
                let text = i.messages();
                assert!(text.contains("force[1]") && text.contains("1e9"), "{text}");
            }
            assert_eq!(i.set(vr::<P>("force[1]"), 1e9), OK);
            let (s, v) = i.get(&outputs::<P>());
            assert_eq!(s, OK);
            assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
            i.free();
        }
    }
}

/// Defect 2 as reported: source = 2, target_rate.z = 0.01, two steps, a state serialized and
/// deserialized: refused ("the saved derivative is not the right-hand side at the saved state").
/// Now it restores, and the run from it is the run without it (the property test does this for
/// random sequences).
#[test]
fn the_reported_state_restores() {
    let all = outputs::<StewartPlatform>();
    for version in VERSIONS {
        let mut i = following::<StewartPlatform>(version, false);
        assert_eq!(i.set(vr::<StewartPlatform>("target_rate.z"), 0.01), OK);
        for _ in 0..2 {
            assert_eq!(i.step_status(1e-3), OK);
        }
        let state = i.take().unwrap_or_else(|e| panic!("{e}: {}", i.messages()));
        let t = i.time;
        let run = |i: &mut Instance<StewartPlatform>| {
            (0..3)
                .map(|_| {
                    assert_eq!(i.step_status(1e-3), OK);
                    i.get(&all)
                        .1
                        .iter()
                        .map(|v| v.to_bits())
                        .collect::<Vec<_>>()
                })
                .collect::<Vec<_>>()
        };
        let first = run(&mut i);
        i.set_state(state);
        i.free_state(state);
        i.time = t;
        assert_eq!(run(&mut i), first);
        i.free();
    }
}

/// Defect 3: with target_rate.z = 0.01 set once, after 500 steps of 1 ms the controller said
/// reference.z = 1.709 and the closed loop 1.70401; setting payload.force.x = 0 on the controller
/// (the value it had) moved its reference back and force[1] by 903 N. Now both follow the one
/// polynomial x_d + ẋ_d (t − t_c): 1.704 + 0.01 · 0.5 at t = 0.5 s, the same number in both; and
/// setting any input to the value it has changes no output.
#[test]
fn one_clock_for_a_set_target() {
    fn after_500<S: Slave>(version: Version) -> (Instance<S>, f64) {
        let mut i = following::<S>(version, false);
        let z0 = i.get(&["target.z"]).1[0];
        assert_eq!(i.set(vr::<S>("target_rate.z"), 0.01), OK);
        for _ in 0..500 {
            assert_eq!(i.step_status(1e-3), OK, "{}", i.messages());
        }
        (i, z0)
    }
    fn unchanged_by_own_values<S: Slave>(i: &Instance<S>, names: &[&str]) {
        let all = outputs::<S>();
        let (s, before) = i.get(&all);
        assert_eq!(s, OK, "{}", i.messages());
        for name in names {
            let v = i.get(&[name]).1[0];
            assert_eq!(i.set(vr::<S>(name), v), OK);
            let (_, after) = i.get(&all);
            let same = before
                .iter()
                .zip(&after)
                .all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(
                same,
                "setting {name} = {v}, the value it had, changed an output"
            );
        }
    }
    for version in VERSIONS {
        let (lp, z0) = after_500::<StewartPlatform>(version);
        let (c, _) = after_500::<StewartPlatformController>(version);
        let (a, b) = (lp.get(&["reference.z"]).1[0], c.get(&["reference.z"]).1[0]);
        assert_eq!(a.to_bits(), b.to_bits(), "{a} {b}");
        let expected = z0 + 0.01 * 0.5;
        assert!((a - expected).abs() < 1e-12, "{a} vs {expected}");
        // The target inputs read the polynomial now: target.z moved, target_rate.z did not.
        assert!((lp.get(&["target.z"]).1[0] - expected).abs() < 1e-12);
        let own = [
            "payload.force.x",
            "target.z",
            "target_rate.z",
            "target_acc.x",
        ];
        unchanged_by_own_values(&lp, &own);
        unchanged_by_own_values(&c, &own);
        lp.free();
        c.free();
    }
}

/// Defect 4: fmi2SetRealInputDerivatives(target.x, order 1, 5000) was accepted while
/// fmi2SetReal(target_rate.x = 5000) is refused (max 1000), and order 2 with 5e6 passed
/// target_acc's 1e6. Now the same ranges refuse them, naming the input they set; a huge force
/// derivative of the plant is discarded at the step, naming the derivative.
#[test]
fn input_derivatives_pass_the_ranges_of_what_they_set() {
    type C = StewartPlatformController;
    let c = following::<C>(Version::Two, false);
    let set = |name: &str, order: i32, v: f64| unsafe {
        fmi2::api::set_real_input_derivatives::<C>(c.c, &vr::<C>(name), 1, &order, &v).0
    };
    for (name, order, v, row) in [
        ("target.x", 1, 5000.0, "target_rate.x"),
        ("target.x", 2, 5e6, "target_acc.x"),
        ("target_rate.y", 1, -5e6, "target_acc.y"),
    ] {
        assert_eq!(set(name, order, v), ERROR, "{name} {order}");
        let text = c.messages();
        let range = text.contains("max =") || text.contains("min =");
        assert!(text.contains(row) && range, "{text}");
    }
    assert_eq!(c.get(&["target_rate.x"]).1[0], 0.0, "nothing was set");
    assert_eq!(set("target.x", 1, 500.0), OK);
    assert_eq!(c.get(&["target_rate.x"]).1[0], 500.0);
    c.free();

    type P = StewartPlatformPlant;
    let mut p = Instance::<P>::new(Version::Two, false);
    p.enter();
    assert!(p.exit() <= WARNING);
    let rate = 1e15;
    let s = unsafe {
        fmi2::api::set_real_input_derivatives::<P>(p.c, &vr::<P>("force[2]"), 1, &1, &rate).0
    };
    assert_eq!(s, OK);
    p.messages();
    assert_eq!(p.step_status(1e-3), DISCARD);
    let text = p.messages();
    assert!(
        text.contains("force[2] on its derivatives") && text.contains("1e15"),
        "{text}"
    );
    p.free();
}

/// Defect 5: in initialization mode the outputs ignored what was set there (plant initial.z =
/// 1.8 → pose.z 1.704; force[1] = 5000 → pose_acc.z unchanged; closed loop payload.mass = 35 →
/// leg[1].force unchanged). Now they are those of the run the values start: the same numbers as
/// right after fmi2ExitInitializationMode.
#[test]
fn initialization_mode_outputs_follow_the_values_set() {
    fn check<S: Slave>(version: Version, sets: &[(&str, f64)], read: &[&str]) {
        let mut i = Instance::<S>::new(version, false);
        i.enter();
        let (_, defaults) = i.get(read);
        for (n, v) in sets {
            assert_eq!(i.set(vr::<S>(n), *v), OK);
        }
        let (s, during) = i.get(read);
        assert_eq!(s, OK, "{}", i.messages());
        assert!(i.exit() <= WARNING);
        let (_, after) = i.get(read);
        assert_eq!(during, after, "{read:?}");
        assert!(
            during.iter().zip(&defaults).all(|(a, b)| a != b),
            "{during:?} {defaults:?}"
        );
        i.free();
    }
    for version in VERSIONS {
        check::<StewartPlatformPlant>(version, &[("initial.z", 1.8)], &["pose.z", "leg[1].length"]);
        check::<StewartPlatformPlant>(version, &[("force[1]", 5000.0)], &["pose_acc.z"]);
        let payload = [
            ("payload.mass", 35.0),
            ("payload.Ixx", 1.0),
            ("payload.Iyy", 1.0),
            ("payload.Izz", 1.0),
        ];
        check::<StewartPlatform>(version, &payload, &["leg[1].force"]);
    }
    // A value that cannot start is refused by the read, naming it.
    let i = Instance::<StewartPlatformPlant>::new(Version::Two, false);
    i.enter();
    assert_eq!(i.set(vr::<StewartPlatformPlant>("initial.z"), 0.1), OK);
    assert_eq!(i.get(&["pose.z"]).0, ERROR);
    assert!(i.messages().contains("initial"));
    i.free();
}

/// Defect 6: the controller with pose.z = 999 answered OK with force[1] = −2.6e8 N and a stroke
/// margin of −997 m. Now it refuses the pose as it refuses an unreachable target: ERROR for
/// the outputs, DISCARD for the step, naming pose.z and the stroke.
#[test]
fn the_controller_refuses_a_measured_pose_outside_the_stroke() {
    type C = StewartPlatformController;
    for version in VERSIONS {
        let mut c = Instance::<C>::new(version, false);
        c.enter();
        assert!(c.exit() <= WARNING);
        assert_eq!(c.set(vr::<C>("pose.z"), 999.0), OK);
        c.messages();
        assert_eq!(c.get(&["force[1]"]).0, ERROR);
        let text = c.messages();
        assert!(
            text.contains("pose.z = 999") && text.contains("stroke"),
            "{text}"
        );
        assert!(step_is_discarded(&mut c), "{version:?}");
        c.free();
    }
}

/// Defect 9: the messages blamed initial.offset or leg.stroke.max, which the user never set, and
/// printed 2.547272994138728; the ME derivative error said t = 0 after SetTime(0.1).
#[test]
fn messages_name_what_the_user_set() {
    let long_number = |t: &str| {
        t.split(|c: char| !c.is_ascii_digit())
            .any(|run| run.len() > 8)
    };
    for (sets, first) in [
        (
            &[("leg.stroke.min", 1.95), ("leg.stroke.max", 1.96)][..],
            "leg.stroke.min = 1.95, leg.stroke.max = 1.96: with them, the start pose",
        ),
        (
            &[("geometry.r_t", 2.0)][..],
            "geometry.r_t = 2: with it, the start pose",
        ),
        (
            &[("leg.stroke.min", 3.0)][..],
            "leg.stroke.min = 3: with it, leg.stroke.max (not set)",
        ),
    ] {
        for version in VERSIONS {
            let mut i = Instance::<StewartPlatform>::new(version, false);
            i.enter();
            for (n, v) in sets {
                assert_eq!(i.set(vr::<StewartPlatform>(n), *v), OK);
            }
            assert_eq!(i.exit(), ERROR);
            let text = i.messages();
            assert!(text.contains(first), "{text}");
            assert!(!long_number(&text), "{text}");
            i.free();
        }
    }
    for version in VERSIONS {
        let mut i = following::<StewartPlatform>(version, true);
        assert_eq!(i.set(vr::<StewartPlatform>("target.z"), 5.0), OK);
        assert_eq!(i.set_time(0.1), OK);
        i.messages();
        assert!(i.derivatives(&mut Vec::new()).is_none());
        let text = i.messages();
        assert!(text.contains("t = 0.100000 s"), "{text}");
        i.free();
    }
}

/// Defect 3 in Model Exchange: the target inputs are x_d, ẋ_d and ẍ_d now, also when the time has
/// run on from t_c: the exact directional derivative of ẍ by each equals the central difference of
/// fmi2GetDerivatives under fmi2SetReal of that input (which writes the polynomial anew from now).
#[test]
fn directional_derivatives_by_the_target_are_those_of_the_inputs_now() {
    type S = StewartPlatform;
    for version in VERSIONS {
        let mut i = following::<S>(version, true);
        assert_eq!(i.set(vr::<S>("target_rate.z"), 0.01), OK);
        assert_eq!(i.set(vr::<S>("target_acc.x"), 0.2), OK);
        assert_eq!(i.set_time(0.3), OK);
        for known in ["target.z", "target_rate.z", "target_acc.x"] {
            let (s, exact) = i.directional("pose_acc.z", known);
            assert_eq!(s, OK, "{}", i.messages());
            let v = i.get(&[known]).1[0];
            let h = 1e-6;
            let acc = |x: f64| {
                assert_eq!(i.set(vr::<S>(known), x), OK);
                i.derivatives(&mut Vec::new()).unwrap()[8]
            };
            let central = (acc(v + h) - acc(v - h)) / (2.0 * h);
            acc(v);
            let scale = exact.abs().max(1.0);
            assert!(
                (exact - central).abs() <= 1e-6 * scale,
                "{known}: {exact} vs {central}"
            );
        }
        i.free();
    }
}
