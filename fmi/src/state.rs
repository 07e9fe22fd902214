//! The per-instance data: the CS state machine, time keeping, logging, and the byte format
//! of serialized FMU states. Nothing here is global: one `Instance` per fmi2Component.

use std::cell::{Cell, UnsafeCell};
use std::ffi::CString;
use std::os::raw::c_char;
use std::path::PathBuf;
use std::sync::atomic::AtomicU32;

use crate::types::*;
use crate::variables::{Access, Causality, Log, Num, Slave};

/// The states of the FMI 2.0.5 Co-Simulation state machine (§4.2.4) and of the Model Exchange
/// one (§3.2.3: `EventMode`, `ContinuousTimeMode`; the others are shared). An instance only
/// reaches the states of its own type. `StepInProgress` and `StepCanceled` are not reachable:
/// steps are synchronous (canRunAsynchronuously=false). The ME states come last, so the byte
/// of a serialized CS state is what it was.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
    EventMode,
    ContinuousTimeMode,
}

impl State {
    pub const fn bit(self) -> u16 {
        1 << (self as u16)
    }
    pub const fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
            State::EventMode => "eventMode",
            State::ContinuousTimeMode => "continuousTimeMode",
        }
    }
    pub const ALL: [State; 11] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];
    /// The name of the state in FMI 3.0's machine (§2.3): `StepComplete` is its Step Mode,
    /// and `StepFailed` Step Mode after fmi3DoStep asked to terminate (only fmi3Terminate, the
    /// getters and the FMU-state functions are allowed there).
    pub const fn fmi3_name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "Initialization Mode",
            State::StepComplete => "Step Mode",
            State::StepInProgress => "Step Mode (a step in progress)",
            State::StepFailed => "Step Mode (after terminateSimulation)",
            State::StepCanceled => "Step Mode (after a canceled step)",
            State::Terminated => "Terminated",
            State::Error => "Model Error (error)",
            State::Fatal => "Model Error (fatal)",
            State::EventMode => "Event Mode",
            State::ContinuousTimeMode => "Continuous-Time Mode",
        }
    }
    /// The name in the messages of an instance of FMI 3.0 (`fmi3`) or FMI 2.0.
    pub const fn name_in(self, fmi3: bool) -> &'static str {
        if fmi3 {
            self.fmi3_name()
        } else {
            self.name()
        }
    }
    /// Whether this state belongs to the Model Exchange machine only.
    pub const fn is_model_exchange(self) -> bool {
        matches!(self, State::EventMode | State::ContinuousTimeMode)
    }
    /// Whether this state belongs to the Co-Simulation machine only.
    pub const fn is_co_simulation(self) -> bool {
        matches!(
            self,
            State::StepComplete | State::StepInProgress | State::StepFailed | State::StepCanceled
        )
    }
}

/// Which states allow which function: the columns of the tables in §4.2.4 (CS) and §3.2.3
/// (ME), one mask per row. The two machines share instantiated, initializationMode,
/// terminated and error, where both tables agree, so one mask serves both.
/// (fmi2GetTypesPlatform/fmi2GetVersion take no instance; fmi2Instantiate creates one.)
pub mod allowed {
    use super::State::*;
    const fn m(states: &[super::State]) -> u16 {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        bits
    }
    pub const SET_DEBUG_LOGGING: u16 = m(&[
        EventMode,
        ContinuousTimeMode,
        Instantiated,
        InitializationMode,
        StepComplete,
        StepInProgress,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    /// The table excludes `fatal`, but after fmi2Fatal the master can only free the
    /// instance, so the layer allows it to release the memory.
    pub const FREE_INSTANCE: u16 = m(&[
        EventMode,
        ContinuousTimeMode,
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
        Fatal,
    ]);
    pub const SETUP_EXPERIMENT: u16 = m(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: u16 = m(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u16 = m(&[InitializationMode]);
    pub const TERMINATE: u16 = m(&[StepComplete, StepFailed, EventMode, ContinuousTimeMode]);
    /// Also fmi2Get/Set/FreeFMUstate and the three (de)serialization functions.
    pub const RESET: u16 = m(&[
        EventMode,
        ContinuousTimeMode,
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const FMU_STATE: u16 = RESET;
    /// fmi2GetReal/Integer/Boolean/String; also fmi2GetDirectionalDerivative.
    pub const GET: u16 = m(&[
        EventMode,
        ContinuousTimeMode,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    /// fmi2SetReal/...; which variable may be set in which of them is checked per variable.
    pub const SET: u16 = m(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        EventMode,
        ContinuousTimeMode,
    ]);
    pub const SET_REAL_INPUT_DERIVATIVES: u16 =
        m(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_REAL_OUTPUT_DERIVATIVES: u16 =
        m(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const DO_STEP: u16 = m(&[StepComplete]);
    pub const CANCEL_STEP: u16 = m(&[StepInProgress]);
    /// fmi2GetStatus and the four typed variants.
    pub const GET_STATUS: u16 = m(&[StepComplete, StepInProgress, StepFailed, Terminated]);
    // Model Exchange only (§3.2.3).
    pub const ENTER_EVENT_MODE: u16 = m(&[EventMode, ContinuousTimeMode]);
    pub const NEW_DISCRETE_STATES: u16 = m(&[EventMode]);
    pub const ENTER_CONTINUOUS_TIME_MODE: u16 = m(&[EventMode]);
    pub const COMPLETED_INTEGRATOR_STEP: u16 = m(&[ContinuousTimeMode]);
    pub const SET_TIME: u16 = m(&[EventMode, ContinuousTimeMode]);
    pub const SET_CONTINUOUS_STATES: u16 = m(&[ContinuousTimeMode]);
    /// fmi2GetEventIndicators and fmi2GetContinuousStates.
    pub const GET_EVENT_INDICATORS: u16 = m(&[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ]);
    pub const GET_DERIVATIVES: u16 = m(&[EventMode, ContinuousTimeMode, Terminated, Error]);
    pub const GET_NOMINALS: u16 = m(&[
        Instantiated,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ]);
}

/// Everything of an instance that an FMU state captures: the slave, the machine state and
/// the time keeping. Not the callbacks, the logging settings or the resource path.
#[derive(Clone, Debug, PartialEq)]
pub struct Data<S> {
    pub slave: S,
    pub state: State,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// The current communication point: where the last step ended, exactly the master's
    /// `currentCommunicationPoint + communicationStepSize` (§4.2.2).
    pub time: f64,
    pub terminated: bool,
    pub last_successful_time: f64,
}

impl<S: Slave> Data<S> {
    pub fn fresh() -> Self {
        Data {
            slave: S::new(),
            state: State::Instantiated,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            time: 0.0,
            terminated: false,
            last_successful_time: 0.0,
        }
    }
}

/// Log categories, in the order of modelDescription.xml `LogCategories`.
pub const CATEGORIES: [(&str, &str); 4] = [
    (
        "logStatusError",
        "Messages with status fmi2Error or fmi2Fatal (always sent)",
    ),
    (
        "logStatusWarning",
        "Messages with status fmi2Warning (always sent when a run ends)",
    ),
    (
        "logStatusDiscard",
        "Messages with status fmi2Discard (always sent)",
    ),
    ("logAll", "All messages, including information"),
];
const LOG_ERROR: usize = 0;
const LOG_WARNING: usize = 1;
const LOG_DISCARD: usize = 2;
pub const LOG_ALL: usize = 3;

fn category_of(status: fmi2Status) -> usize {
    match status {
        s if s == fmi2Error || s == fmi2Fatal => LOG_ERROR,
        s if s == fmi2Warning => LOG_WARNING,
        s if s == fmi2Discard => LOG_DISCARD,
        _ => LOG_ALL,
    }
}

/// FMI 3.0's `fmi3LogMessageCallback(instanceEnvironment, status, category, message)`: no
/// instance name, and the message is plain text, not a printf format.
pub type PlainLogger = unsafe extern "C" fn(
    *mut std::os::raw::c_void,
    std::os::raw::c_int,
    *const c_char,
    *const c_char,
);

/// Where an instance's messages go: FMI 2.0's callback struct (a printf-format logger with the
/// instance name), or FMI 3.0's one function and its environment pointer.
#[derive(Clone, Copy, Debug)]
pub enum Sink {
    Fmi2(fmi2CallbackFunctions),
    Plain {
        log: Option<PlainLogger>,
        environment: *mut std::os::raw::c_void,
    },
}

/// The master's logger and the instance's logging settings.
pub struct Logger {
    sink: Sink,
    name: CString,
    /// A `Cell`: fmi2SetDebugLogging changes it while a nested call may read it.
    pub enabled: Cell<[bool; CATEGORIES.len()]>,
}

/// Turns `msg` into a C string the logger can use as a printf format: `%` → `%%`, NUL → `?`.
pub fn format_escape(msg: &str) -> CString {
    let escaped = msg.replace('%', "%%").replace('\0', "?");
    CString::new(escaped).unwrap_or_default()
}

impl Logger {
    pub fn new(callbacks: fmi2CallbackFunctions, name: &str, logging_on: bool) -> Self {
        Self::with_sink(Sink::Fmi2(callbacks), name, logging_on)
    }

    pub fn with_sink(sink: Sink, name: &str, logging_on: bool) -> Self {
        Logger {
            sink,
            name: CString::new(name.replace('\0', "?")).unwrap_or_default(),
            enabled: Cell::new([logging_on; CATEGORIES.len()]),
        }
    }

    /// Errors and discards always reach the logger (FMI 2.0.5 §2.1.5 leaves it to the FMU: a
    /// master that turned logging off has no other way to learn why a run ended); warnings and
    /// infos only if their category (or logAll) is enabled.
    pub fn log(&self, status: fmi2Status, msg: &str) {
        let category = category_of(status);
        let enabled = self.enabled.get();
        let always = matches!(category, LOG_ERROR | LOG_DISCARD);
        if always || enabled[category] || enabled[LOG_ALL] {
            self.send(status, category, msg);
        }
    }

    /// `msg` with `status` whatever the settings: why the run ends where the call itself answers
    /// OK with a request to stop (ME's terminateSimulation, FMI 3.0's fmi3DoStep).
    pub fn ending(&self, status: fmi2Status, msg: &str) {
        self.send(status, category_of(status), msg);
    }

    fn send(&self, status: fmi2Status, category: usize, msg: &str) {
        let cat = CString::new(CATEGORIES[category].0).unwrap_or_default();
        match self.sink {
            Sink::Fmi2(callbacks) => {
                let Some(logger) = callbacks.logger else {
                    return;
                };
                let text = format_escape(msg);
                // SAFETY: the master promised a valid logger; all strings are NUL-terminated
                // and live for the call; no variadic argument is passed because `%` is escaped.
                unsafe {
                    logger(
                        callbacks.componentEnvironment,
                        self.name.as_ptr() as *const c_char,
                        status,
                        cat.as_ptr(),
                        text.as_ptr(),
                    );
                };
            }
            Sink::Plain { log, environment } => {
                let Some(log) = log else {
                    return;
                };
                let text = CString::new(msg.replace('\0', "?")).unwrap_or_default();
                // SAFETY: the master promised a valid callback; the strings are NUL-terminated
                // and live for the call.
                unsafe { log(environment, status.0, cat.as_ptr(), text.as_ptr()) };
            }
        }
    }

    pub fn error(&self, msg: &str) {
        self.log(fmi2Error, msg);
    }
}

/// The `Log` handed to the model: forwards to the master and remembers a degraded answer.
pub struct ModelLog<'a> {
    pub logger: &'a Logger,
    pub warned: bool,
}

impl Log for ModelLog<'_> {
    fn warning(&mut self, msg: &str) {
        self.logger.log(fmi2Warning, msg);
    }
    fn degraded(&mut self, msg: &str) {
        self.warned = true;
        self.logger.log(fmi2Warning, msg);
    }
    fn ending(&mut self, msg: &str) {
        self.logger.ending(fmi2Warning, msg);
    }
    fn info(&mut self, msg: &str) {
        self.logger.log(fmi2OK, msg);
    }
}

pub const INSTANCE_MAGIC: u64 = 0x5352_464d_4932_494e; // "SRFMI2IN"

/// What an fmi2Component points to. The header (`magic`, `depth`, `logger`, `resource_dir`)
/// is only read through shared references, so a nested call from the logger can look at it;
/// the mutable part sits in an `UnsafeCell` that only the one call holding `depth` opens.
pub struct Instance<S> {
    pub magic: u64,
    /// How many calls on this instance are in progress: 0 idle, 1 a call, more a nested call
    /// (from the logger, or another thread), which is refused.
    pub depth: AtomicU32,
    pub logger: Logger,
    /// The path of `fmuResourceLocation`, if the master gave a usable one.
    pub resource_dir: Option<PathBuf>,
    /// Instantiated as fmi2ModelExchange (else fmi2CoSimulation): which state machine it runs.
    pub model_exchange: bool,
    /// Made by the FMI 3.0 layer: messages name its states ([`State::fmi3_name`]).
    pub fmi3: bool,
    pub body: UnsafeCell<Body<S>>,
}

impl<S: Slave> Instance<S> {
    pub fn new(logger: Logger, resource_dir: Option<PathBuf>, model_exchange: bool) -> Self {
        Instance {
            magic: INSTANCE_MAGIC,
            depth: AtomicU32::new(0),
            logger,
            resource_dir,
            model_exchange,
            fmi3: false,
            body: UnsafeCell::new(Body {
                data: Data::fresh(),
                states: Vec::new(),
            }),
        }
    }
}

/// The mutable part of an instance.
pub struct Body<S> {
    pub data: Data<S>,
    /// The FMU states this instance made and has not freed: the only pointers that
    /// fmi2SetFMUstate & co. dereference. They are freed with the instance.
    pub states: Vec<*mut Snapshot<S>>,
}

impl<S> Body<S> {
    /// Whether `p` is a live state of this instance.
    pub fn owns(&self, p: *mut Snapshot<S>) -> bool {
        self.states.contains(&p)
    }
}

impl<S> Drop for Body<S> {
    fn drop(&mut self) {
        for p in self.states.drain(..) {
            // SAFETY: every registered pointer came from `Box::into_raw` in this instance and
            // was removed from the registry when it was freed, so each is live and freed once.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

/// What an fmi2FMUstate points to (a copy of the instance's data).
pub struct Snapshot<S> {
    pub data: Data<S>,
}

/// FNV-1a, 64 bit: the checksum at the end of a serialized state.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

const SERIAL_MAGIC: &[u8; 8] = b"SRFMI2ST";
const SERIAL_VERSION: u32 = 2;

fn put_f64(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(&x.to_bits().to_le_bytes());
}
fn put_opt(out: &mut Vec<u8>, x: Option<f64>) {
    out.push(u8::from(x.is_some()));
    put_f64(out, x.unwrap_or(0.0));
}

/// Byte format: magic (8) | version u32 | GUID length u32 + bytes | state u8 | start,
/// stop?, tolerance?, time (f64 bits; `?` = flag byte first) | terminated u8 | last
/// successful time | slave length u64 + `Slave::serialize` bytes |
/// FNV-1a 64 of all bytes before it. All little-endian.
pub fn encode<S: Slave>(d: &Data<S>) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(SERIAL_MAGIC);
    out.extend_from_slice(&SERIAL_VERSION.to_le_bytes());
    out.extend_from_slice(&(S::GUID.len() as u32).to_le_bytes());
    out.extend_from_slice(S::GUID.as_bytes());
    out.push(d.state as u8);
    put_f64(&mut out, d.start_time);
    put_opt(&mut out, d.stop_time);
    put_opt(&mut out, d.tolerance);
    put_f64(&mut out, d.time);
    out.push(u8::from(d.terminated));
    put_f64(&mut out, d.last_successful_time);
    let mut payload = Vec::new();
    d.slave.serialize(&mut payload);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = fnv1a64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| format!("serialized state truncated in {what}"))?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.take(1, what)?[0])
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().unwrap()))
    }
    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().unwrap()))
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64(what)?))
    }
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("serialized state: bad flag {b} in {what}")),
        }
    }
    fn opt(&mut self, what: &str) -> Result<Option<f64>, String> {
        let some = self.flag(what)?;
        let x = self.f64(what)?;
        Ok(some.then_some(x))
    }
}

/// The inverse of `encode`; checks length, magic, version, GUID and checksum before it
/// hands the payload to `Slave::deserialize`.
pub fn decode<S: Slave>(bytes: &[u8]) -> Result<Data<S>, String> {
    if bytes.len() < SERIAL_MAGIC.len() + 8 {
        return Err(format!(
            "serialized state too short ({} bytes)",
            bytes.len()
        ));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader {
        bytes: body,
        pos: 0,
    };
    if r.take(8, "magic")? != SERIAL_MAGIC {
        return Err("serialized state: wrong magic bytes (not made by this FMU)".into());
    }
    let version = r.u32("version")?;
    if version != SERIAL_VERSION {
        return Err(format!("serialized state: unsupported version {version}"));
    }
    if u64::from_le_bytes(sum.try_into().unwrap()) != fnv1a64(body) {
        return Err("serialized state: checksum mismatch (corrupted or truncated)".into());
    }
    let n = r.u32("GUID length")? as usize;
    if r.take(n, "GUID")? != S::GUID.as_bytes() {
        return Err(format!("serialized state: GUID differs from {}", S::GUID));
    }
    let state = r.u8("state")?;
    let state = *State::ALL
        .get(state as usize)
        .filter(|s| s.bit() & allowed::FMU_STATE != 0)
        .ok_or_else(|| format!("serialized state: bad state {state}"))?;
    let start_time = r.f64("start time")?;
    let stop_time = r.opt("stop time")?;
    let tolerance = r.opt("tolerance")?;
    let time = r.f64("time")?;
    let terminated = r.flag("terminated")?;
    let last_successful_time = r.f64("last successful time")?;
    let n = r.u64("payload length")?;
    let n = usize::try_from(n).map_err(|_| "serialized state: payload too long".to_string())?;
    let payload = r.take(n, "payload")?;
    if r.pos != body.len() {
        return Err(format!(
            "serialized state: {} trailing bytes",
            body.len() - r.pos
        ));
    }
    let times = [
        ("start time", Some(start_time)),
        ("stop time", stop_time),
        ("tolerance", tolerance),
        ("time", Some(time)),
        ("last successful time", Some(last_successful_time)),
    ];
    for (what, x) in times {
        if let Some(x) = x.filter(|x| !x.is_finite()) {
            return Err(format!(
                "serialized state: the {what} {} is not finite",
                Num(x)
            ));
        }
    }
    let mut slave = S::deserialize(payload).map_err(|e| format!("serialized state: {e}"))?;
    check_restored(&slave)?;
    slave
        .restored()
        .map_err(|e| format!("serialized state: {e}"))?;
    Ok(Data {
        slave,
        state,
        start_time,
        stop_time,
        tolerance,
        time,
        terminated,
        last_successful_time,
    })
}

/// The checks of fmi2SetReal/fmi2SetInteger on every restored parameter and input: finite and
/// within the row's `[min, max]`; the message names the variable.
pub fn check_restored<S: Slave>(slave: &S) -> Result<(), String> {
    for (vr, v) in S::variables().iter().enumerate() {
        let settable = matches!(v.causality, Causality::Parameter | Causality::Input);
        if settable && !matches!(v.access, Access::Boolean { .. }) {
            v.check(v.value(slave)).map_err(|e| {
                format!(
                    "serialized state: variable {:?} (value reference {vr}): {e}",
                    v.name
                )
            })?;
        }
    }
    Ok(())
}
