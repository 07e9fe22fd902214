//! A test slave that can be told to warn, discard, fail or panic, and a harness that
//! drives it through the generic `fmi2::api` functions with a recording logger.
// The unsafe blocks here are calls of the FMI functions with the arguments the test means to
// pass (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]
#![allow(dead_code)]

use std::ffi::{c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

use fmi2::api;
use fmi2::types::*;
use fmi2::{
    Access, Causality, Dependencies, Experiment, Log, Slave, StepError, Unit, Variability, Variable,
};

#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    pub p_fixed: f64,
    pub p_tun: f64,
    pub u: f64,
    /// 0 normal, 1 discard, 2 error, 3 panic (in do_step).
    pub mode: i32,
    pub flag: bool,
    pub acc: f64,
    pub count: i32,
    pub t_seen: f64,
    pub ipar: i32,
    pub bpar: bool,
}

pub const P_FIXED: u32 = 0;
pub const P_TUN: u32 = 1;
pub const U: u32 = 2;
pub const MODE: u32 = 3;
pub const FLAG: u32 = 4;
pub const Y: u32 = 5;
pub const ACC: u32 = 6;
pub const COUNT: u32 = 7;
pub const T_SEEN: u32 = 8;
pub const IPAR: u32 = 9;
pub const BPAR: u32 = 10;
/// The input value for which `Probe::outputs` refuses.
pub const REFUSED_U: f64 = -4.25;

use Causality::*;
use Variability::*;

static VARIABLES: [Variable<Probe>; 11] = [
    Variable::new(
        "p_fixed",
        "A fixed parameter in [0, 10]",
        Parameter,
        Fixed,
        Access::Real {
            get: |s: &Probe, _| s.p_fixed,
            set: Some(|s: &mut Probe, _, x| s.p_fixed = x),
        },
    )
    .unit("m")
    .min(0.0)
    .max(10.0),
    Variable::new(
        "p_tun",
        "A tunable parameter",
        Parameter,
        Tunable,
        Access::Real {
            get: |s: &Probe, _| s.p_tun,
            set: Some(|s: &mut Probe, _, x| s.p_tun = x),
        },
    ),
    Variable::new(
        "u",
        "An input in [-5, 5] <&>",
        Input,
        Continuous,
        Access::Real {
            get: |s: &Probe, _| s.u,
            set: Some(|s: &mut Probe, _, x| s.u = x),
        },
    )
    .min(-5.0)
    .max(5.0),
    Variable::new(
        "mode",
        "0 normal, 1 discard, 2 error, 3 panic, 4 warn (a message only)",
        Input,
        Discrete,
        Access::Integer {
            get: |s: &Probe, _| s.mode,
            set: Some(|s: &mut Probe, _, x| s.mode = x),
        },
    )
    .min(0.0)
    .max(4.0),
    Variable::new(
        "flag",
        "Warn with a % in the message",
        Input,
        Discrete,
        Access::Boolean {
            get: |s: &Probe, _| s.flag,
            set: Some(|s: &mut Probe, _, x| s.flag = x),
        },
    ),
    Variable::new(
        "y",
        "p_fixed * u + acc",
        Output,
        Continuous,
        Access::Real {
            get: |s: &Probe, _| s.p_fixed * s.u + s.acc,
            set: None,
        },
    )
    .unit("m")
    .depends_on(Dependencies::On(&["u"])),
    Variable::new(
        "acc",
        "Integral of p_tun * u",
        Output,
        Continuous,
        Access::Real {
            get: |s: &Probe, _| s.acc,
            set: None,
        },
    )
    .depends_on(Dependencies::None),
    Variable::new(
        "count",
        "Steps done",
        Output,
        Discrete,
        Access::Integer {
            get: |s: &Probe, _| s.count,
            set: None,
        },
    ),
    Variable::new(
        "t_seen",
        "The t of the last do_step",
        Local,
        Continuous,
        Access::Real {
            get: |s: &Probe, _| s.t_seen,
            set: None,
        },
    ),
    Variable::new(
        "ipar",
        "13 fails initialization",
        Parameter,
        Fixed,
        Access::Integer {
            get: |s: &Probe, _| s.ipar,
            set: Some(|s: &mut Probe, _, x| s.ipar = x),
        },
    ),
    Variable::new(
        "bpar",
        "A tunable Boolean parameter",
        Parameter,
        Tunable,
        Access::Boolean {
            get: |s: &Probe, _| s.bpar,
            set: Some(|s: &mut Probe, _, x| s.bpar = x),
        },
    ),
];

pub const GUID: &str = "{00000000-1111-2222-3333-444444444444}";

impl Slave for Probe {
    const MODEL_IDENTIFIER: &'static str = "Probe";
    const GUID: &'static str = GUID;
    const DESCRIPTION: &'static str = "Test slave \"probe\" & <co>";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start: 0.0,
        stop: 1.0,
        step: 0.1,
        tolerance: Some(1e-6),
    };
    const UNITS: &'static [Unit] = &[Unit {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
    }];

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }
    fn new() -> Self {
        Probe {
            p_fixed: 1.0,
            p_tun: 2.0,
            u: 0.0,
            mode: 0,
            flag: false,
            acc: 0.0,
            count: 0,
            t_seen: f64::NAN,
            ipar: 5,
            bpar: true,
        }
    }
    fn exit_initialization(
        &mut self,
        _start: f64,
        _tol: Option<f64>,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        if self.ipar == 13 {
            return Err("parameter ipar = 13 is unlucky".into());
        }
        log.info("exit_initialization done");
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), StepError> {
        self.t_seen = t;
        match self.mode {
            1 => return Err(StepError::Discard("cannot go on".into())),
            2 => return Err(StepError::Error("broken".into())),
            3 => panic!("probe panics at t = {t}"),
            4 => log.warning("a warning, and the step is fine"),
            _ => {}
        }
        if self.flag {
            log.degraded("100% sure: %d %s");
        }
        // Something whose bits depend on the whole history.
        self.acc = (self.acc + self.p_tun * self.u * h).sin() * 1.000001 + 1e-3 * t.cos();
        self.count += 1;
        Ok(())
    }
    /// Outputs refused for one input value, as a model outside its domain would.
    fn outputs(&mut self) -> Result<(), String> {
        if self.u == REFUSED_U {
            return Err(format!("no y for the input u = {}", self.u));
        }
        Ok(())
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        for x in [self.p_fixed, self.p_tun, self.u, self.acc, self.t_seen] {
            out.extend_from_slice(&x.to_bits().to_le_bytes());
        }
        for i in [self.mode, self.count, self.ipar] {
            out.extend_from_slice(&i.to_le_bytes());
        }
        out.push(u8::from(self.flag));
        out.push(u8::from(self.bpar));
    }
    fn deserialize(b: &[u8]) -> Result<Self, String> {
        if b.len() != 5 * 8 + 3 * 4 + 2 {
            return Err(format!("probe payload has {} bytes", b.len()));
        }
        let f = |i: usize| f64::from_le_bytes(b[8 * i..8 * i + 8].try_into().unwrap());
        let n = |i: usize| i32::from_le_bytes(b[40 + 4 * i..44 + 4 * i].try_into().unwrap());
        Ok(Probe {
            p_fixed: f(0),
            p_tun: f(1),
            u: f(2),
            acc: f(3),
            t_seen: f(4),
            mode: n(0),
            count: n(1),
            ipar: n(2),
            flag: b[52] != 0,
            bpar: b[53] != 0,
        })
    }
}

#[derive(Clone, Debug)]
pub struct Msg {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

pub type Journal = Mutex<Vec<Msg>>;

unsafe fn cstr(p: *const i8) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Records every call; `env` is a `*const Journal`.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let journal = unsafe { &*(env as *const Journal) };
    let msg = unsafe {
        Msg {
            instance: cstr(instance),
            status,
            category: cstr(category),
            text: cstr(message),
        }
    };
    journal.lock().unwrap().push(msg);
}

pub fn callbacks(journal: &Journal) -> fmi2CallbackFunctions {
    // The C type is variadic, which stable Rust cannot define. A non-variadic function is
    // called correctly through it on the SysV x86-64 / AArch64 ABIs as long as no variadic
    // arguments are passed, which the layer never does.
    let logger: fmi2CallbackLoggerFixed = record;
    fmi2CallbackFunctions {
        logger: unsafe { fixed_logger(logger) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: journal as *const Journal as *mut c_void,
    }
}

/// A fresh instance of any `S`, of type `ty`, logging (all categories on) to `journal`.
pub fn instantiate_logged<S: Slave>(journal: &Journal, name: &str, ty: fmi2Type) -> fmi2Component {
    let cb = callbacks(journal);
    let (name, guid) = (CString::new(name).unwrap(), CString::new(S::GUID).unwrap());
    let c =
        unsafe { api::instantiate::<S>(name.as_ptr(), ty, guid.as_ptr(), ptr::null(), &cb, 0, 1) };
    assert!(!c.is_null());
    c
}

/// One instance of `Probe` and its journal.
pub struct Fmu {
    pub c: fmi2Component,
    pub journal: Box<Journal>,
}

impl Fmu {
    pub fn new() -> Self {
        Self::with(GUID, fmi2CoSimulation, None, true).expect("instantiate")
    }

    /// `Err(journal)` when fmi2Instantiate answers NULL.
    pub fn with(
        guid: &str,
        ty: fmi2Type,
        resources: Option<&str>,
        logging_on: bool,
    ) -> Result<Self, Vec<Msg>> {
        let journal = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&journal);
        let name = CString::new("probe1").unwrap();
        let guid = CString::new(guid).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            api::instantiate::<Probe>(
                name.as_ptr(),
                ty,
                guid.as_ptr(),
                res.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &cb,
                fmi2False,
                fmi2Boolean::from(logging_on),
            )
        };
        if c.is_null() {
            Err(journal.lock().unwrap().clone())
        } else {
            Ok(Fmu { c, journal })
        }
    }

    pub fn messages(&self) -> Vec<Msg> {
        self.journal.lock().unwrap().clone()
    }
    pub fn texts(&self) -> Vec<String> {
        self.messages().into_iter().map(|m| m.text).collect()
    }
    pub fn last(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }
    pub fn clear(&self) {
        self.journal.lock().unwrap().clear();
    }

    pub fn setup(&self, start: f64) -> fmi2Status {
        unsafe { api::setup_experiment::<Probe>(self.c, fmi2False, 0.0, start, fmi2False, 0.0) }
    }
    pub fn enter(&self) -> fmi2Status {
        unsafe { api::enter_initialization_mode::<Probe>(self.c) }
    }
    pub fn exit(&self) -> fmi2Status {
        unsafe { api::exit_initialization_mode::<Probe>(self.c) }
    }
    /// setup(start) + enter + exit, all OK.
    pub fn init(&self, start: f64) {
        assert_eq!(self.setup(start), fmi2OK);
        assert_eq!(self.enter(), fmi2OK);
        assert_eq!(self.exit(), fmi2OK, "{:?}", self.texts());
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { api::do_step::<Probe>(self.c, t, h, fmi2True) }
    }
    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        unsafe { api::set_real::<Probe>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { api::set_integer::<Probe>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn set_boolean(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { api::set_boolean::<Probe>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_real(&self, vr: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vr.len()];
        let s = unsafe { api::get_real::<Probe>(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, fmi2OK, "{:?}", self.texts());
        v[0]
    }
    pub fn get_integer(&self, vr: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut v = vec![-1; vr.len()];
        let s = unsafe { api::get_integer::<Probe>(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_boolean(&self, vr: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut v = vec![-1; vr.len()];
        let s = unsafe { api::get_boolean::<Probe>(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn terminated(&self) -> (fmi2Status, i32) {
        let mut v = -1;
        let s = unsafe { api::get_boolean_status::<Probe>(self.c, fmi2Terminated, &mut v) };
        (s, v)
    }
    pub fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut v = f64::NAN;
        let s = unsafe { api::get_real_status::<Probe>(self.c, fmi2LastSuccessfulTime, &mut v) };
        (s, v)
    }
    pub fn get_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { api::get_fmu_state::<Probe>(self.c, s) }
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { api::set_fmu_state::<Probe>(self.c, s) }
    }
    pub fn free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { api::free_fmu_state::<Probe>(self.c, s) }
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        let st = unsafe { api::serialized_fmu_state_size::<Probe>(self.c, s, &mut n) };
        assert_eq!(st, fmi2OK, "{:?}", self.texts());
        let mut bytes = vec![0u8; n];
        let st = unsafe {
            api::serialize_fmu_state::<Probe>(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, n)
        };
        assert_eq!(st, fmi2OK, "{:?}", self.texts());
        bytes
    }
    pub fn deserialize(&self, bytes: &[u8], s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe {
            api::deserialize_fmu_state::<Probe>(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                s,
            )
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { api::free_instance::<Probe>(self.c) };
    }
}

/// The states a test can drive an instance into, by name as in the layer's messages.
pub const STATES: [&str; 7] = [
    "instantiated",
    "initializationMode",
    "stepComplete",
    "stepFailed",
    "terminated",
    "error",
    "fatal",
];

impl Fmu {
    /// A fresh instance in state `name` (one of `STATES`); the journal is cleared.
    pub fn in_state(name: &str) -> Fmu {
        let f = Fmu::new();
        match name {
            "instantiated" => {}
            "initializationMode" => assert_eq!(f.enter(), fmi2OK),
            "stepComplete" => f.init(0.0),
            "stepFailed" => {
                f.init(0.0);
                assert_eq!(f.set_integer(&[MODE], &[1]), fmi2OK);
                assert_eq!(f.step(0.0, 0.1), fmi2Discard);
            }
            "terminated" => {
                f.init(0.0);
                assert_eq!(unsafe { api::terminate::<Probe>(f.c) }, fmi2OK);
            }
            "error" => {
                f.init(0.0);
                assert_eq!(f.set_integer(&[MODE], &[2]), fmi2OK);
                assert_eq!(f.step(0.0, 0.1), fmi2Error);
            }
            "fatal" => {
                f.init(0.0);
                assert_eq!(f.set_integer(&[MODE], &[3]), fmi2OK);
                assert_eq!(f.step(0.0, 0.1), fmi2Fatal);
            }
            other => panic!("no state {other}"),
        }
        f.clear();
        f
    }
}
