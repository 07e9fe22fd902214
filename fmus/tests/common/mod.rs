//! In-process calls of the exported FMI 2.0 and FMI 3.0 functions for the tests of `fmus/`: an
//! instance of either version, either interface, with its own log.
// The unsafe blocks are calls of the FMI functions with the arguments the test means to pass.
#![allow(clippy::undocumented_unsafe_blocks, dead_code)]

use fmi2::types::*;
use fmi2::{Access, Causality, Slave};
use fmi3::types::{fmi3Boolean, fmi3FMUState, fmi3Float64};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::marker::PhantomData;
use std::ptr;
use std::sync::Mutex;

/// Statuses as plain numbers (FMI 2.0 and 3.0 share them).
pub const OK: i32 = 0;
pub const WARNING: i32 = 1;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;

/// The messages of one instance.
pub type Journal = Mutex<Vec<String>>;

fn record(env: *mut c_void, msg: *const c_char) {
    let journal = unsafe { &*(env as *const Journal) };
    let text = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    journal.lock().unwrap().push(text);
}

unsafe extern "C" fn log2(
    env: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    msg: fmi2String,
) {
    record(env, msg);
}

unsafe extern "C" fn log3(env: *mut c_void, _: c_int, _: *const c_char, msg: *const c_char) {
    record(env, msg);
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Version {
    Two,
    Three,
}

/// One call of a sequence.
#[derive(Clone, Copy, Debug)]
pub enum Call {
    /// fmi2SetReal / fmi3SetFloat64 of one input.
    Set(u32, f64),
    /// fmi2SetRealInputDerivatives (FMI 2.0 Co-Simulation).
    Derivative(u32, i32, f64),
    /// A communication step of this size.
    Step(f64),
    /// Model Exchange: an explicit Euler step of this size (time, states, the integrator step,
    /// an event update where one is due).
    Advance(f64),
    /// Take the state here.
    Take,
}

/// An instance through the C API of one FMI version.
pub struct Instance<S> {
    pub c: *mut c_void,
    pub version: Version,
    pub me: bool,
    /// What the instance logged.
    pub log: Box<Journal>,
    /// The FMU's time as the master keeps it.
    pub time: f64,
    /// The next time event the FMU announced (Model Exchange).
    pub next: f64,
    outputs: Vec<u32>,
    _s: PhantomData<S>,
}

pub fn vr<S: Slave>(name: &str) -> u32 {
    let i = S::variables().iter().position(|v| v.name == name);
    u32::try_from(i.unwrap_or_else(|| panic!("no {name}"))).unwrap()
}

impl<S: Slave> Instance<S> {
    pub fn new(version: Version, me: bool) -> Self {
        let token = match version {
            Version::Two => S::GUID,
            Version::Three => fmi3::api::token::<S>(),
        };
        let (name, guid) = (CString::new("p").unwrap(), CString::new(token).unwrap());
        let log = Box::new(Journal::default());
        let env = &*log as *const Journal as *mut c_void;
        let c = match version {
            Version::Two => {
                let cb = fmi2CallbackFunctions {
                    logger: unsafe { fixed_logger(log2) },
                    allocateMemory: None,
                    freeMemory: None,
                    stepFinished: None,
                    componentEnvironment: env,
                };
                let ty = if me {
                    fmi2ModelExchange
                } else {
                    fmi2CoSimulation
                };
                unsafe {
                    fmi2::api::instantiate::<S>(
                        name.as_ptr(),
                        ty,
                        guid.as_ptr(),
                        ptr::null(),
                        &cb,
                        0,
                        1,
                    )
                }
            }
            Version::Three if me => unsafe {
                fmi3::api::instantiate_model_exchange::<S>(
                    name.as_ptr(),
                    guid.as_ptr(),
                    ptr::null(),
                    0,
                    1,
                    env,
                    Some(log3),
                )
            },
            Version::Three => unsafe {
                fmi3::api::instantiate_co_simulation::<S>(
                    name.as_ptr(),
                    guid.as_ptr(),
                    ptr::null(),
                    0,
                    1,
                    0,
                    0,
                    ptr::null(),
                    0,
                    env,
                    Some(log3),
                    ptr::null(),
                )
            },
        };
        assert!(!c.is_null());
        let outputs = S::variables()
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.causality == Causality::Output && matches!(v.access, Access::Real { .. })
            })
            .map(|(i, _)| u32::try_from(i).unwrap())
            .collect();
        Self {
            c,
            version,
            me,
            log,
            time: 0.0,
            next: f64::INFINITY,
            outputs,
            _s: PhantomData,
        }
    }

    pub fn two(&self) -> bool {
        self.version == Version::Two
    }

    /// Through initialization with `reals` and `ints` set; Model Exchange ends in continuous-time
    /// mode.
    pub fn init(&mut self, reals: &[(&str, f64)], ints: &[(&str, i32)]) {
        unsafe {
            if self.two() {
                assert_eq!(
                    fmi2::api::setup_experiment::<S>(self.c, 0, 0.0, 0.0, 0, 0.0).0,
                    OK
                );
                assert_eq!(fmi2::api::enter_initialization_mode::<S>(self.c).0, OK);
            } else {
                let s = fmi3::api::enter_initialization_mode::<S>(self.c, 0, 0.0, 0.0, 0, 0.0);
                assert_eq!(s.0, 0);
            }
            for (n, v) in reals {
                assert_eq!(self.set(vr::<S>(n), *v), 0, "{n}");
            }
            for (n, v) in ints {
                assert_eq!(self.set_int(n, *v), 0, "{n}");
            }
            let s = if self.two() {
                fmi2::api::exit_initialization_mode::<S>(self.c).0
            } else {
                fmi3::api::exit_initialization_mode::<S>(self.c).0
            };
            assert!(s <= WARNING, "exit initialization: {s}");
        }
        if self.me {
            self.next = self.event(&mut Vec::new());
        }
    }

    pub fn set(&self, r: u32, v: f64) -> i32 {
        unsafe {
            if self.two() {
                fmi2::api::set_real::<S>(self.c, &r, 1, &v).0
            } else {
                fmi3::api::set_float64::<S>(self.c, &r, 1, &v, 1).0
            }
        }
    }

    /// Every Real output (the status, then the values' bits unless refused).
    pub fn outputs(&self, trace: &mut Vec<u64>) {
        let mut v = vec![0.0; self.outputs.len()];
        let (r, n) = (self.outputs.as_ptr(), self.outputs.len());
        let s = unsafe {
            if self.two() {
                fmi2::api::get_real::<S>(self.c, r, n, v.as_mut_ptr()).0
            } else {
                fmi3::api::get_float64::<S>(self.c, r, n, v.as_mut_ptr(), n).0
            }
        };
        trace.push(s as u64);
        if s <= WARNING {
            assert!(
                v.iter().all(|x| x.is_finite()),
                "non-finite with {s}: {v:?}"
            );
            trace.extend(v.iter().map(|x| x.to_bits()));
        }
    }

    /// The derivatives and the event indicators (Model Exchange).
    pub fn derivatives(&self, trace: &mut Vec<u64>) -> Option<Vec<f64>> {
        let (mut dx, mut z) = ([0.0; 12], [0.0; 3]);
        let (a, b) = unsafe {
            if self.two() {
                (
                    fmi2::api::get_derivatives::<S>(self.c, dx.as_mut_ptr(), 12).0,
                    fmi2::api::get_event_indicators::<S>(self.c, z.as_mut_ptr(), 3).0,
                )
            } else {
                (
                    fmi3::api::get_continuous_state_derivatives::<S>(self.c, dx.as_mut_ptr(), 12).0,
                    fmi3::api::get_event_indicators::<S>(self.c, z.as_mut_ptr(), 3).0,
                )
            }
        };
        trace.extend([a as u64, b as u64]);
        if b <= WARNING {
            assert!(z.iter().all(|x| x.is_finite()), "{z:?}");
            trace.extend(z.iter().map(|x| x.to_bits()));
        }
        (a <= WARNING).then(|| {
            assert!(dx.iter().all(|x| x.is_finite()), "{dx:?}");
            trace.extend(dx.iter().map(|x| x.to_bits()));
            dx.to_vec()
        })
    }

    /// Event mode, the discrete update until none is needed, continuous-time mode; the next
    /// event time (infinite if none).
    pub fn event(&mut self, trace: &mut Vec<u64>) -> f64 {
        unsafe {
            let mut next = f64::INFINITY;
            for _ in 0..10 {
                if self.two() {
                    let mut info: fmi2EventInfo = std::mem::zeroed();
                    let s = fmi2::api::new_discrete_states::<S>(self.c, &mut info).0;
                    trace.push(s as u64);
                    if info.nextEventTimeDefined != 0 {
                        next = info.nextEventTime;
                    }
                    trace.push(next.to_bits());
                    if s > WARNING || info.newDiscreteStatesNeeded == 0 {
                        break;
                    }
                } else {
                    let mut flags: [fmi3Boolean; 5] = [0; 5];
                    let mut t: fmi3Float64 = 0.0;
                    let [a, b, c, d, e] = &mut flags;
                    let s = fmi3::api::update_discrete_states::<S>(self.c, a, b, c, d, e, &mut t).0;
                    trace.push(s as u64);
                    if flags[4] != 0 {
                        next = t;
                    }
                    trace.push(next.to_bits());
                    if s > WARNING || flags[0] == 0 {
                        break;
                    }
                }
            }
            let s = if self.two() {
                fmi2::api::enter_continuous_time_mode::<S>(self.c).0
            } else {
                fmi3::api::enter_continuous_time_mode::<S>(self.c).0
            };
            trace.push(s as u64);
            next
        }
    }

    /// An explicit Euler step of `dt` in Model Exchange, with the event update where a time
    /// event is due; false once a call fails.
    pub fn advance(&mut self, dt: f64, trace: &mut Vec<u64>) -> bool {
        let Some(dx) = self.derivatives(trace) else {
            return false;
        };
        let mut x = [0.0; 12];
        unsafe {
            let s = if self.two() {
                fmi2::api::get_continuous_states::<S>(self.c, x.as_mut_ptr(), 12).0
            } else {
                fmi3::api::get_continuous_states::<S>(self.c, x.as_mut_ptr(), 12).0
            };
            trace.push(s as u64);
            let t = self.time + dt;
            for (x, d) in x.iter_mut().zip(&dx) {
                *x += dt * d;
            }
            let (a, b) = if self.two() {
                (
                    fmi2::api::set_time::<S>(self.c, t).0,
                    fmi2::api::set_continuous_states::<S>(self.c, x.as_ptr(), 12).0,
                )
            } else {
                (
                    fmi3::api::set_time::<S>(self.c, t).0,
                    fmi3::api::set_continuous_states::<S>(self.c, x.as_ptr(), 12).0,
                )
            };
            trace.extend([a as u64, b as u64]);
            if a > WARNING || b > WARNING {
                return false;
            }
            self.time = t;
            let (mut enter, mut terminate) = (0, 0);
            let s = if self.two() {
                fmi2::api::completed_integrator_step::<S>(self.c, 1, &mut enter, &mut terminate).0
            } else {
                let (mut e3, mut t3): (fmi3Boolean, fmi3Boolean) = (0, 0);
                let s = fmi3::api::completed_integrator_step::<S>(self.c, 1, &mut e3, &mut t3).0;
                (enter, terminate) = (i32::from(e3), i32::from(t3));
                s
            };
            trace.extend([s as u64, enter as u64, terminate as u64]);
            if s > WARNING || terminate != 0 {
                return false;
            }
            // A time event due (a sample of the sampled controller), or one the FMU asks for.
            if enter != 0 || self.next <= t {
                let s = if self.two() {
                    fmi2::api::enter_event_mode::<S>(self.c).0
                } else {
                    fmi3::api::enter_event_mode::<S>(self.c).0
                };
                trace.push(s as u64);
                self.next = self.event(trace);
            }
        }
        true
    }

    pub fn step(&mut self, h: f64, trace: &mut Vec<u64>) -> bool {
        let s = unsafe {
            if self.two() {
                fmi2::api::do_step::<S>(self.c, self.time, h, 1).0
            } else {
                let (mut e, mut t, mut r) = (0, 0, 0);
                let mut last = 0.0;
                let s = fmi3::api::do_step::<S>(
                    self.c, self.time, h, 1, &mut e, &mut t, &mut r, &mut last,
                )
                .0;
                trace.extend([u64::from(t), last.to_bits()]);
                s
            }
        };
        trace.push(s as u64);
        if s <= WARNING {
            self.time += h;
        }
        s <= WARNING
    }

    pub fn call(&mut self, call: Call, trace: &mut Vec<u64>) -> bool {
        let going = match call {
            Call::Set(r, v) => {
                trace.push(self.set(r, v) as u64);
                true
            }
            Call::Derivative(r, k, v) => {
                let s =
                    unsafe { fmi2::api::set_real_input_derivatives::<S>(self.c, &r, 1, &k, &v).0 };
                trace.push(s as u64);
                true
            }
            Call::Step(h) => self.step(h, trace),
            Call::Advance(dt) => self.advance(dt, trace),
            Call::Take => true,
        };
        self.outputs(trace);
        if self.me {
            self.derivatives(trace);
        }
        going
    }

    pub fn get_state(&self) -> *mut c_void {
        let mut s: fmi3FMUState = ptr::null_mut();
        let status = unsafe {
            if self.two() {
                fmi2::api::get_fmu_state::<S>(self.c, &mut s).0
            } else {
                fmi3::api::get_fmu_state::<S>(self.c, &mut s).0
            }
        };
        assert_eq!(status, OK, "GetFMUstate");
        s
    }

    pub fn set_state(&self, s: *mut c_void) {
        let status = unsafe {
            if self.two() {
                fmi2::api::set_fmu_state::<S>(self.c, s).0
            } else {
                fmi3::api::set_fmu_state::<S>(self.c, s).0
            }
        };
        assert_eq!(status, OK, "SetFMUstate");
    }

    pub fn free_state(&self, mut s: *mut c_void) {
        let status = unsafe {
            if self.two() {
                fmi2::api::free_fmu_state::<S>(self.c, &mut s).0
            } else {
                fmi3::api::free_fmu_state::<S>(self.c, &mut s).0
            }
        };
        assert_eq!(status, OK, "FreeFMUstate");
    }

    /// The state taken now, serialized, freed and deserialized: the copy a master would keep.
    pub fn take(&self) -> Result<*mut c_void, String> {
        let s = self.get_state();
        let mut size = 0usize;
        unsafe {
            let bytes = if self.two() {
                assert_eq!(
                    fmi2::api::serialized_fmu_state_size::<S>(self.c, s, &mut size).0,
                    OK
                );
                let mut b = vec![0 as c_char; size];
                let st = fmi2::api::serialize_fmu_state::<S>(self.c, s, b.as_mut_ptr(), size).0;
                assert_eq!(st, OK);
                b
            } else {
                let st = fmi3::api::serialized_fmu_state_size::<S>(self.c, s, &mut size);
                assert_eq!(st.0, 0);
                let mut b = vec![0u8; size];
                let st = fmi3::api::serialize_fmu_state::<S>(self.c, s, b.as_mut_ptr(), size);
                assert_eq!(st.0, 0);
                b.into_iter().map(|x| x as c_char).collect()
            };
            self.free_state(s);
            let mut back: *mut c_void = ptr::null_mut();
            let st = if self.two() {
                fmi2::api::deserialize_fmu_state::<S>(self.c, bytes.as_ptr(), size, &mut back).0
            } else {
                let b: Vec<u8> = bytes.iter().map(|&x| x as u8).collect();
                fmi3::api::deserialize_fmu_state::<S>(self.c, b.as_ptr(), size, &mut back).0
            };
            if st != OK {
                return Err(format!("DeSerializeFMUstate answered {st}"));
            }
            Ok(back)
        }
    }
}

impl<S: Slave> Instance<S> {
    /// Integer parameters, before initialization.
    /// fmi2SetInteger, or fmi3SetInt32 (fmi3SetInt64 for an enumeration, as FMI 3.0 maps them).
    pub fn set_int(&self, name: &str, v: i32) -> i32 {
        let r = vr::<S>(name);
        let enumeration = S::variables()[r as usize].enumeration.is_some();
        unsafe {
            if self.two() {
                fmi2::api::set_integer::<S>(self.c, &r, 1, &v).0
            } else if enumeration {
                fmi3::api::set_int64::<S>(self.c, &r, 1, &i64::from(v), 1).0
            } else {
                fmi3::api::set_int32::<S>(self.c, &r, 1, &v, 1).0
            }
        }
    }

    /// fmi2GetReal / fmi3GetFloat64 of the named variables: the status and the values.
    pub fn get(&self, names: &[&str]) -> (i32, Vec<f64>) {
        let r: Vec<u32> = names.iter().map(|n| vr::<S>(n)).collect();
        let mut v = vec![f64::NAN; r.len()];
        let s = unsafe {
            if self.two() {
                fmi2::api::get_real::<S>(self.c, r.as_ptr(), r.len(), v.as_mut_ptr()).0
            } else {
                fmi3::api::get_float64::<S>(self.c, r.as_ptr(), r.len(), v.as_mut_ptr(), r.len()).0
            }
        };
        (s, v)
    }

    /// The messages logged since the last call of this.
    pub fn messages(&self) -> String {
        std::mem::take(&mut *self.log.lock().unwrap()).join("\n")
    }

    /// Initialization mode entered (after fmi2SetupExperiment).
    pub fn enter(&self) {
        unsafe {
            if self.two() {
                assert_eq!(
                    fmi2::api::setup_experiment::<S>(self.c, 0, 0.0, 0.0, 0, 0.0).0,
                    0
                );
                assert_eq!(fmi2::api::enter_initialization_mode::<S>(self.c).0, 0);
            } else {
                let s = fmi3::api::enter_initialization_mode::<S>(self.c, 0, 0.0, 0.0, 0, 0.0);
                assert_eq!(s.0, 0);
            }
        }
    }

    pub fn exit(&mut self) -> i32 {
        let s = unsafe {
            if self.two() {
                fmi2::api::exit_initialization_mode::<S>(self.c).0
            } else {
                fmi3::api::exit_initialization_mode::<S>(self.c).0
            }
        };
        if self.me && s <= WARNING {
            self.next = self.event(&mut Vec::new());
        }
        s
    }

    /// A step of `h` from the master's time: its status.
    pub fn step_status(&mut self, h: f64) -> i32 {
        let mut trace = Vec::new();
        self.step(h, &mut trace);
        *trace.last().unwrap() as i32
    }

    /// fmi2GetDirectionalDerivative / fmi3GetDirectionalDerivative of one unknown by one known.
    pub fn directional(&self, unknown: &str, known: &str) -> (i32, f64) {
        let (u, k, seed) = (vr::<S>(unknown), vr::<S>(known), 1.0);
        let mut d = f64::NAN;
        let s = unsafe {
            if self.two() {
                fmi2::api::get_directional_derivative::<S>(self.c, &u, 1, &k, 1, &seed, &mut d).0
            } else {
                fmi3::api::get_directional_derivative::<S>(
                    self.c, &u, 1, &k, 1, &seed, 1, &mut d, 1,
                )
                .0
            }
        };
        (s, d)
    }

    pub fn set_time(&mut self, t: f64) -> i32 {
        self.time = t;
        unsafe {
            if self.two() {
                fmi2::api::set_time::<S>(self.c, t).0
            } else {
                fmi3::api::set_time::<S>(self.c, t).0
            }
        }
    }

    pub fn free(self) {
        unsafe {
            match self.version {
                Version::Two => fmi2::api::free_instance::<S>(self.c),
                Version::Three => fmi3::api::free_instance::<S>(self.c),
            }
        }
    }
}
