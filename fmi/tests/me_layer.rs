//! The Model Exchange layer on a small model of its own: a forced oscillator (ẍ = −k x + u) with
//! a zero-crossing event indicator (x) and a time event every 0.25 s. Checked: every ME-relevant
//! function in every ME state against the FMI 2.0.5 §3.2.3 table (written out here independently of
//! the layer's masks), bad arguments, FMU states that keep the mode and the continuous states,
//! exact directional derivatives, and a CS-only model that refuses ME.
// The unsafe blocks here are calls of the FMI functions with the arguments the test means to
// pass (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use std::ffi::CString;
use std::ptr;
use std::sync::Mutex;

use common::{callbacks, instantiate_logged, Journal, Probe};
use fmi2::types::*;
use fmi2::{
    api, Access, Causality, EventUpdate, Experiment, Log, ModelExchange, ModelExchangeFns, Slave,
    StepError, Unit, Variability, Variable,
};

#[derive(Clone, Debug, PartialEq)]
struct Osc {
    k: f64,
    u: f64,
    t: f64,
    x: [f64; 2],
    events: i32,
}

const K: u32 = 0;
const U: u32 = 1;
const X: u32 = 2;
const V: u32 = 3;
const A: u32 = 4;
const EVENTS: u32 = 5;
const PERIOD: f64 = 0.25;

const fn real(
    name: &'static str,
    causality: Causality,
    variability: Variability,
    get: fn(&Osc, usize) -> f64,
    set: Option<fn(&mut Osc, usize, f64)>,
) -> Variable<Osc> {
    Variable::new(name, "", causality, variability, Access::Real { get, set })
}

static VARIABLES: [Variable<Osc>; 6] = [
    real(
        "k",
        Causality::Parameter,
        Variability::Fixed,
        |s, _| s.k,
        Some(|s, _, v| s.k = v),
    ),
    real(
        "u",
        Causality::Input,
        Variability::Continuous,
        |s, _| s.u,
        Some(|s, _, v| s.u = v),
    ),
    real(
        "x",
        Causality::Output,
        Variability::Continuous,
        |s, _| s.x[0],
        None,
    ),
    real(
        "v",
        Causality::Output,
        Variability::Continuous,
        |s, _| s.x[1],
        None,
    )
    .derivative_of("x"),
    real(
        "a",
        Causality::Output,
        Variability::Continuous,
        |s, _| s.accel(),
        None,
    )
    .derivative_of("v"),
    Variable::new(
        "events",
        "",
        Causality::Output,
        Variability::Discrete,
        Access::Integer {
            get: |s: &Osc, _| s.events,
            set: None,
        },
    ),
];

impl Osc {
    fn accel(&self) -> f64 {
        -self.k * self.x[0] + self.u
    }
}

impl Slave for Osc {
    const MODEL_IDENTIFIER: &'static str = "Osc";
    const GUID: &'static str = "{0sc00000-1111-2222-3333-444444444444}";
    const DESCRIPTION: &'static str = "oscillator";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start: 0.0,
        stop: 1.0,
        step: 0.1,
        tolerance: None,
    };
    const UNITS: &'static [Unit] = &[];
    const MODEL_EXCHANGE: Option<ModelExchangeFns<Self>> = Some(ModelExchangeFns::of());

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }
    fn new() -> Self {
        Osc {
            k: 4.0,
            u: 0.0,
            t: 0.0,
            x: [1.0, 0.0],
            events: 0,
        }
    }
    fn exit_initialization(
        &mut self,
        t: f64,
        _: Option<f64>,
        _: &mut dyn Log,
    ) -> Result<(), String> {
        if self.k == 13.0 {
            return Err("k = 13 is unlucky".into());
        }
        self.t = t;
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _: &mut dyn Log) -> Result<(), StepError> {
        Err(StepError::Error("CS is not the point here".into()))
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        for v in [
            self.k,
            self.u,
            self.t,
            self.x[0],
            self.x[1],
            f64::from(self.events),
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    fn deserialize(b: &[u8]) -> Result<Self, String> {
        let f = |i: usize| f64::from_le_bytes(b[8 * i..8 * i + 8].try_into().unwrap());
        if b.len() != 48 {
            return Err("bad length".into());
        }
        Ok(Osc {
            k: f(0),
            u: f(1),
            t: f(2),
            x: [f(3), f(4)],
            events: f(5) as i32,
        })
    }
}

impl ModelExchange for Osc {
    const EVENT_INDICATORS: usize = 1;
    fn states(&self, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(&self.x);
        Ok(())
    }
    fn set_time(&mut self, t: f64) -> Result<(), String> {
        self.t = t;
        Ok(())
    }
    fn set_states(&mut self, x: &[f64]) -> Result<(), String> {
        if x[0].abs() > 100.0 {
            return Err(format!("x = {} is out of range", x[0]));
        }
        self.x.copy_from_slice(x);
        Ok(())
    }
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), String> {
        dx.copy_from_slice(&[self.x[1], self.accel()]);
        Ok(())
    }
    fn event_indicators(&self, z: &mut [f64]) -> Result<(), String> {
        z[0] = self.x[0];
        Ok(())
    }
    fn next_time_event(&self) -> Option<f64> {
        Some(((self.t / PERIOD).floor() + 1.0) * PERIOD)
    }
    fn event_update(&mut self, log: &mut dyn Log) -> Result<EventUpdate, String> {
        self.events += 1;
        let terminate = self.events >= 3;
        if terminate {
            log.ending("three events: stopping");
        }
        Ok(EventUpdate {
            terminate,
            states_changed: false,
        })
    }
    fn directional_derivative(
        &self,
        dx: &[f64],
        du: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        out[0] = dx[1];
        out[1] = -self.k * dx[0] + du[0];
        Ok(())
    }
}

struct Me {
    c: fmi2Component,
    journal: Box<Journal>,
}

impl Me {
    fn new(ty: fmi2Type) -> Me {
        let journal = Box::new(Mutex::new(Vec::new()));
        let c = instantiate_logged::<Osc>(&journal, "osc", ty);
        Me { c, journal }
    }
    fn texts(&self) -> Vec<String> {
        self.journal
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.text.clone())
            .collect()
    }
    fn clear(&self) {
        self.journal.lock().unwrap().clear();
    }
    fn init(&self) -> fmi2Status {
        unsafe {
            api::setup_experiment::<Osc>(self.c, 0, 0.0, 0.0, 0, 0.0);
            api::enter_initialization_mode::<Osc>(self.c);
            api::exit_initialization_mode::<Osc>(self.c)
        }
    }
    /// An ME instance driven into `state`.
    fn in_state(state: &str) -> Me {
        let f = Me::new(fmi2ModelExchange);
        match state {
            "instantiated" => {}
            "initializationMode" => unsafe {
                api::enter_initialization_mode::<Osc>(f.c);
            },
            "eventMode" => assert_eq!(f.init(), fmi2OK),
            "continuousTimeMode" => {
                assert_eq!(f.init(), fmi2OK);
                assert_eq!(
                    unsafe { api::enter_continuous_time_mode::<Osc>(f.c) },
                    fmi2OK
                );
            }
            "terminated" => {
                assert_eq!(f.init(), fmi2OK);
                assert_eq!(unsafe { api::terminate::<Osc>(f.c) }, fmi2OK);
            }
            "error" => {
                let vr = [K];
                unsafe { api::set_real::<Osc>(f.c, vr.as_ptr(), 1, [13.0].as_ptr()) };
                assert_eq!(f.init(), fmi2Error);
            }
            _ => unreachable!(),
        }
        f.clear();
        f
    }
    fn get(&self, vr: u32) -> f64 {
        let mut v = 0.0;
        assert_eq!(
            unsafe { api::get_real::<Osc>(self.c, &vr, 1, &mut v) },
            fmi2OK
        );
        v
    }
}

impl Drop for Me {
    fn drop(&mut self) {
        unsafe { api::free_instance::<Osc>(self.c) };
    }
}

const STATES: [&str; 6] = [
    "instantiated",
    "initializationMode",
    "eventMode",
    "continuousTimeMode",
    "terminated",
    "error",
];

type Call = fn(&Me) -> fmi2Status;

/// Where fmi2GetReal, fmi2GetEventIndicators and fmi2GetContinuousStates are allowed.
const GETTERS: &[&str] = &[
    "initializationMode",
    "eventMode",
    "continuousTimeMode",
    "terminated",
    "error",
];

/// §3.2.3, one row per function: the states it is allowed in.
fn rows() -> Vec<(&'static str, &'static [&'static str], Call)> {
    vec![
        (
            "fmi2EnterEventMode",
            &["eventMode", "continuousTimeMode"],
            |f| unsafe { api::enter_event_mode::<Osc>(f.c) },
        ),
        ("fmi2NewDiscreteStates", &["eventMode"], |f| unsafe {
            let mut info = fmi2EventInfo::default();
            api::new_discrete_states::<Osc>(f.c, &mut info)
        }),
        ("fmi2EnterContinuousTimeMode", &["eventMode"], |f| unsafe {
            api::enter_continuous_time_mode::<Osc>(f.c)
        }),
        (
            "fmi2CompletedIntegratorStep",
            &["continuousTimeMode"],
            |f| unsafe {
                let (mut e, mut t) = (0, 0);
                api::completed_integrator_step::<Osc>(f.c, 1, &mut e, &mut t)
            },
        ),
        (
            "fmi2SetTime",
            &["eventMode", "continuousTimeMode"],
            |f| unsafe { api::set_time::<Osc>(f.c, 0.1) },
        ),
        (
            "fmi2SetContinuousStates",
            &["continuousTimeMode"],
            |f| unsafe { api::set_continuous_states::<Osc>(f.c, [0.5, 0.0].as_ptr(), 2) },
        ),
        ("fmi2GetEventIndicators", GETTERS, |f| unsafe {
            let mut z = [0.0];
            api::get_event_indicators::<Osc>(f.c, z.as_mut_ptr(), 1)
        }),
        ("fmi2GetContinuousStates", GETTERS, |f| unsafe {
            let mut x = [0.0; 2];
            api::get_continuous_states::<Osc>(f.c, x.as_mut_ptr(), 2)
        }),
        (
            "fmi2GetDerivatives",
            &["eventMode", "continuousTimeMode", "terminated", "error"],
            |f| unsafe {
                let mut x = [0.0; 2];
                api::get_derivatives::<Osc>(f.c, x.as_mut_ptr(), 2)
            },
        ),
        (
            "fmi2GetNominalsOfContinuousStates",
            &[
                "instantiated",
                "eventMode",
                "continuousTimeMode",
                "terminated",
                "error",
            ],
            |f| unsafe {
                let mut x = [0.0; 2];
                api::get_nominals_of_continuous_states::<Osc>(f.c, x.as_mut_ptr(), 2)
            },
        ),
        (
            "fmi2Terminate",
            &["eventMode", "continuousTimeMode"],
            |f| unsafe { api::terminate::<Osc>(f.c) },
        ),
        ("fmi2GetReal", GETTERS, |f| unsafe {
            let mut v = 0.0;
            api::get_real::<Osc>(f.c, &X, 1, &mut v)
        }),
        (
            "fmi2SetReal",
            &[
                "instantiated",
                "initializationMode",
                "eventMode",
                "continuousTimeMode",
            ],
            |f| unsafe { api::set_real::<Osc>(f.c, &U, 1, &0.5) },
        ),
        ("fmi2GetFMUstate", &STATES, |f| unsafe {
            let mut s = ptr::null_mut();
            let r = api::get_fmu_state::<Osc>(f.c, &mut s);
            api::free_fmu_state::<Osc>(f.c, &mut s);
            r
        }),
        ("fmi2DoStep", &[], |f| unsafe {
            api::do_step::<Osc>(f.c, 0.0, 0.1, 1)
        }),
        ("fmi2GetBooleanStatus", &["terminated"], |f| unsafe {
            let mut v = 0;
            api::get_boolean_status::<Osc>(f.c, fmi2Terminated, &mut v)
        }),
    ]
}

#[test]
fn every_me_function_in_every_me_state() {
    for (func, allowed, call) in rows() {
        for state in STATES {
            let f = Me::in_state(state);
            let status = call(&f);
            let texts = f.texts();
            if allowed.contains(&state) {
                assert!(
                    !texts.iter().any(|t| t.contains("not allowed in state")),
                    "{func} refused in {state}: {texts:?}"
                );
                assert_ne!(status, fmi2Fatal, "{func} in {state}");
            } else {
                assert_eq!(status, fmi2Error, "{func} in {state} must be refused");
                let want = format!("{func}: not allowed in state {state}");
                assert!(texts.contains(&want), "{func} in {state}: {texts:?}");
            }
        }
    }
}

#[test]
fn an_me_run_integrates_and_reports_its_events() {
    let f = Me::in_state("eventMode");
    let mut info = fmi2EventInfo::default();
    assert_eq!(
        unsafe { api::new_discrete_states::<Osc>(f.c, &mut info) },
        fmi2OK
    );
    assert_eq!(info.nextEventTimeDefined, fmi2True);
    assert_eq!(info.nextEventTime, PERIOD);
    assert_eq!(info.terminateSimulation, fmi2False);
    assert_eq!(
        unsafe { api::enter_continuous_time_mode::<Osc>(f.c) },
        fmi2OK
    );
    // Explicit Euler to the time event: the states and derivatives go through the layer.
    let (mut x, mut dx) = ([0.0; 2], [0.0; 2]);
    let h = 1e-4;
    let n = (PERIOD / h).round() as usize;
    unsafe { api::get_continuous_states::<Osc>(f.c, x.as_mut_ptr(), 2) };
    for k in 0..n {
        unsafe {
            assert_eq!(api::get_derivatives::<Osc>(f.c, dx.as_mut_ptr(), 2), fmi2OK);
            x = [x[0] + h * dx[0], x[1] + h * dx[1]];
            assert_eq!(api::set_time::<Osc>(f.c, (k + 1) as f64 * h), fmi2OK);
            assert_eq!(
                api::set_continuous_states::<Osc>(f.c, x.as_ptr(), 2),
                fmi2OK
            );
        }
    }
    // x = cos(2t) to Euler's accuracy, read through the variable table too.
    assert!((f.get(X) - (2.0 * PERIOD).cos()).abs() < 1e-3);
    assert_eq!(f.get(V), x[1]);
    assert_eq!(f.get(A), -4.0 * x[0]);
    let mut z = [0.0];
    unsafe { api::get_event_indicators::<Osc>(f.c, z.as_mut_ptr(), 1) };
    assert_eq!(z[0], x[0]);
    unsafe { api::enter_event_mode::<Osc>(f.c) };
    // With logging off, the reason the run ends still reaches the logger; the call answers OK
    // with terminateSimulation (a strict importer stops on fmi2Warning).
    assert_eq!(
        unsafe { api::set_debug_logging::<Osc>(f.c, 0, 0, ptr::null()) },
        fmi2OK
    );
    for expected_terminate in [fmi2False, fmi2True] {
        assert_eq!(
            unsafe { api::new_discrete_states::<Osc>(f.c, &mut info) },
            fmi2OK
        );
        assert_eq!(info.terminateSimulation, expected_terminate);
    }
    assert_eq!(f.texts(), ["three events: stopping"]);
    assert_eq!(unsafe { api::terminate::<Osc>(f.c) }, fmi2OK);
}

#[test]
fn bad_arguments_are_refused_with_a_message() {
    let f = Me::in_state("continuousTimeMode");
    let mut x = [0.0; 3];
    let cases: Vec<(fmi2Status, &str)> = unsafe {
        vec![
            (
                api::get_derivatives::<Osc>(f.c, ptr::null_mut(), 2),
                "argument derivatives is NULL",
            ),
            (
                api::get_derivatives::<Osc>(f.c, x.as_mut_ptr(), 3),
                "nx = 3, but the FMU has 2",
            ),
            (
                api::get_event_indicators::<Osc>(f.c, x.as_mut_ptr(), 2),
                "ni = 2, but the FMU has 1",
            ),
            (
                api::get_continuous_states::<Osc>(f.c, x.as_mut_ptr(), 1),
                "nx = 1",
            ),
            (
                api::set_continuous_states::<Osc>(f.c, ptr::null(), 2),
                "argument x is NULL",
            ),
            (
                api::set_continuous_states::<Osc>(f.c, [f64::NAN, 0.0].as_ptr(), 2),
                "x[0] = NaN is not finite",
            ),
            (
                api::set_continuous_states::<Osc>(f.c, [1e3, 0.0].as_ptr(), 2),
                "out of range",
            ),
            (api::set_time::<Osc>(f.c, f64::INFINITY), "must be finite"),
            (api::set_time::<Osc>(f.c, -1.0), ">= the startTime"),
            (
                api::completed_integrator_step::<Osc>(f.c, 1, ptr::null_mut(), ptr::null_mut()),
                "enterEventMode is NULL",
            ),
            (api::set_real::<Osc>(f.c, &K, 1, &2.0), "fixed parameter"),
        ]
    };
    for (status, text) in cases {
        assert_eq!(status, fmi2Error, "{text}");
        assert!(
            f.texts().iter().any(|t| t.contains(text)),
            "{text}: {:?}",
            f.texts()
        );
    }
    // Nothing was applied: the states are the initial ones.
    assert_eq!([f.get(X), f.get(V)], [1.0, 0.0]);
    let mut info = fmi2EventInfo::default();
    let g = Me::in_state("eventMode");
    assert_eq!(
        unsafe { api::new_discrete_states::<Osc>(g.c, ptr::null_mut()) },
        fmi2Error
    );
    assert_eq!(
        unsafe { api::new_discrete_states::<Osc>(g.c, &mut info) },
        fmi2OK
    );
}

#[test]
fn fmu_states_keep_the_mode_and_the_continuous_states() {
    let f = Me::in_state("continuousTimeMode");
    unsafe { api::set_continuous_states::<Osc>(f.c, [0.25, -0.5].as_ptr(), 2) };
    let mut s = ptr::null_mut();
    assert_eq!(unsafe { api::get_fmu_state::<Osc>(f.c, &mut s) }, fmi2OK);
    let mut size = 0;
    unsafe { api::serialized_fmu_state_size::<Osc>(f.c, s, &mut size) };
    let mut bytes = vec![0i8; size];
    assert_eq!(
        unsafe { api::serialize_fmu_state::<Osc>(f.c, s, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    unsafe {
        api::set_continuous_states::<Osc>(f.c, [0.75, 0.5].as_ptr(), 2);
        api::enter_event_mode::<Osc>(f.c);
    }
    // A second instance restores the bytes: continuous-time mode and the states come back.
    let g = Me::in_state("eventMode");
    let mut t = ptr::null_mut();
    assert_eq!(unsafe { de_serialize(&g, &bytes, &mut t) }, fmi2OK);
    assert_eq!(unsafe { api::set_fmu_state::<Osc>(g.c, t) }, fmi2OK);
    assert_eq!([g.get(X), g.get(V)], [0.25, -0.5]);
    assert_eq!(
        unsafe { api::set_continuous_states::<Osc>(g.c, [0.1, 0.1].as_ptr(), 2) },
        fmi2OK
    );
    // The first, set back to its state, is in continuous-time mode again.
    assert_eq!(unsafe { api::set_fmu_state::<Osc>(f.c, s) }, fmi2OK);
    assert_eq!([f.get(X), f.get(V)], [0.25, -0.5]);
    assert_eq!(
        unsafe { api::enter_continuous_time_mode::<Osc>(f.c) },
        fmi2Error
    );
    // A CS instance never reaches continuous-time mode: it refuses the bytes.
    let cs = Me::new(fmi2CoSimulation);
    let mut u = ptr::null_mut();
    assert_eq!(unsafe { de_serialize(&cs, &bytes, &mut u) }, fmi2Error);
    assert!(
        cs.texts().iter().any(|t| t.contains("continuousTimeMode")),
        "{:?}",
        cs.texts()
    );
    unsafe {
        api::free_fmu_state::<Osc>(f.c, &mut s);
        api::free_fmu_state::<Osc>(g.c, &mut t);
    }
}

#[test]
fn directional_derivatives_pick_states_and_inputs() {
    let f = Me::in_state("continuousTimeMode");
    let (unknown, known) = ([A, V], [X, U, V]);
    let seed = [1.0, 10.0, 100.0];
    let mut out = [0.0; 2];
    let status = unsafe {
        api::get_directional_derivative::<Osc>(
            f.c,
            unknown.as_ptr(),
            2,
            known.as_ptr(),
            3,
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(status, fmi2OK, "{:?}", f.texts());
    // ∂a/∂x·1 + ∂a/∂u·10 = −4 + 10; ∂v/∂v·100 = 100.
    assert_eq!(out, [6.0, 100.0]);
    let bad = [EVENTS];
    let status = unsafe {
        api::get_directional_derivative::<Osc>(
            f.c,
            bad.as_ptr(),
            1,
            known.as_ptr(),
            3,
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(status, fmi2Error);
    assert!(f
        .texts()
        .iter()
        .any(|t| t.contains("value reference 5 is neither a state derivative nor a Real output")));
    // The FMI 2.0.5 ME table allows the call in initializationMode, terminated and error too.
    for state in ["initializationMode", "terminated", "error"] {
        let g = Me::in_state(state);
        let status = unsafe {
            api::get_directional_derivative::<Osc>(
                g.c,
                unknown.as_ptr(),
                2,
                known.as_ptr(),
                3,
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(status, fmi2OK, "{state}: {:?}", g.texts());
    }
    let cs = Me::new(fmi2CoSimulation);
    let status = unsafe {
        api::get_directional_derivative::<Osc>(
            cs.c,
            unknown.as_ptr(),
            2,
            known.as_ptr(),
            3,
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(status, fmi2Error);
}

#[test]
fn a_co_simulation_only_model_refuses_model_exchange() {
    let journal = Box::new(Mutex::new(Vec::new()));
    let cb = callbacks(&journal);
    let (name, guid) = (
        CString::new("p").unwrap(),
        CString::new(common::GUID).unwrap(),
    );
    let c = unsafe {
        api::instantiate::<Probe>(
            name.as_ptr(),
            fmi2ModelExchange,
            guid.as_ptr(),
            ptr::null(),
            &cb,
            0,
            1,
        )
    };
    assert!(c.is_null());
    assert!(journal.lock().unwrap()[0]
        .text
        .contains("only supports Co-Simulation"));
    let p = common::Fmu::in_state("stepComplete");
    let mut x = [0.0; 1];
    assert_eq!(
        unsafe { api::get_derivatives::<Probe>(p.c, x.as_mut_ptr(), 0) },
        fmi2Error
    );
    assert_eq!(unsafe { api::enter_event_mode::<Probe>(p.c) }, fmi2Error);
    let xml = fmi2::model_description::<Probe>();
    assert!(!xml.contains("<ModelExchange") && xml.contains("numberOfEventIndicators=\"0\""));
}

#[test]
fn the_description_declares_states_and_derivatives() {
    let xml = fmi2::model_description::<Osc>();
    assert!(xml.contains("numberOfEventIndicators=\"1\""));
    let me = xml.find("<ModelExchange").unwrap();
    assert!(me < xml.find("<CoSimulation").unwrap());
    // v (index 4) is der(x) (index 3), a (index 5) is der(v).
    assert!(xml.contains("<Real derivative=\"3\"/>") && xml.contains("<Real derivative=\"4\"/>"));
    let d = &xml[xml.find("<Derivatives>").unwrap()..xml.find("</Derivatives>").unwrap()];
    assert_eq!(d.matches("<Unknown").count(), 2);
    assert!(d.contains("index=\"4\"") && d.contains("index=\"5\""));
    fmi2::validate::<Osc>().unwrap();
}

/// fmi2DeSerializeFMUstate on `f`.
unsafe fn de_serialize(f: &Me, bytes: &[i8], s: &mut fmi2FMUstate) -> fmi2Status {
    unsafe { api::deserialize_fmu_state::<Osc>(f.c, bytes.as_ptr(), bytes.len(), s) }
}
