//! A damped harmonic oscillator as an FMU: `x'' = -k x - d x' + u`.
//!
//! Parameters `k` (fixed), `d` (tunable), `x0`, `v0` (fixed); input `u`; outputs `x`, `v`
//! (no direct feedthrough) and `a` (depends on `u`). Integrated by RK4 with sub-steps of at
//! most 1 ms. Built as a cdylib by `cargo build --example oscillator`.

use fmi2::{
    Access, Causality, Dependencies, Experiment, Log, Slave, StepError, Unit, Variability, Variable,
};

#[derive(Clone, Debug, PartialEq)]
pub struct Oscillator {
    k: f64,
    d: f64,
    x0: f64,
    v0: f64,
    u: f64,
    x: f64,
    v: f64,
}

impl Oscillator {
    fn accel(&self, x: f64, v: f64) -> f64 {
        -self.k * x - self.d * v + self.u
    }
    fn rk4(&mut self, h: f64) {
        let (x, v) = (self.x, self.v);
        let (k1x, k1v) = (v, self.accel(x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            self.accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            self.accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, self.accel(x + h * k3x, v + h * k3v));
        self.x = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        self.v = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
}

const fn real(
    name: &'static str,
    description: &'static str,
    causality: Causality,
    variability: Variability,
    unit: &'static str,
    get: fn(&Oscillator, usize) -> f64,
    set: Option<fn(&mut Oscillator, usize, f64)>,
) -> Variable<Oscillator> {
    Variable::new(
        name,
        description,
        causality,
        variability,
        Access::Real { get, set },
    )
    .unit(unit)
}

use Causality::*;
use Variability::*;

static VARIABLES: [Variable<Oscillator>; 8] = [
    real(
        "k",
        "Stiffness per mass",
        Parameter,
        Fixed,
        "1/s2",
        |s, _| s.k,
        Some(|s, _, x| s.k = x),
    )
    .min(0.0),
    real(
        "d",
        "Damping per mass",
        Parameter,
        Tunable,
        "1/s",
        |s, _| s.d,
        Some(|s, _, x| s.d = x),
    )
    .min(0.0),
    real(
        "x0",
        "Initial position",
        Parameter,
        Fixed,
        "m",
        |s, _| s.x0,
        Some(|s, _, x| s.x0 = x),
    ),
    real(
        "v0",
        "Initial velocity",
        Parameter,
        Fixed,
        "m/s",
        |s, _| s.v0,
        Some(|s, _, x| s.v0 = x),
    ),
    real(
        "u",
        "Force per mass",
        Input,
        Continuous,
        "m/s2",
        |s, _| s.u,
        Some(|s, _, x| s.u = x),
    ),
    real("x", "Position", Output, Continuous, "m", |s, _| s.x, None).depends_on(Dependencies::None),
    real("v", "Velocity", Output, Continuous, "m/s", |s, _| s.v, None)
        .depends_on(Dependencies::None),
    real(
        "a",
        "Acceleration",
        Output,
        Continuous,
        "m/s2",
        |s, _| s.accel(s.x, s.v),
        None,
    )
    .depends_on(Dependencies::On(&["u"])),
];

impl Slave for Oscillator {
    const MODEL_IDENTIFIER: &'static str = "oscillator";
    // A fingerprint of the table: it changes by itself when the interface does.
    const GUID: &'static str = fmi2::guid!("oscillator", VARIABLES);
    const DESCRIPTION: &'static str = "Damped harmonic oscillator x'' = -k x - d x' + u";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start: 0.0,
        stop: 10.0,
        step: 0.01,
        tolerance: None,
    };
    const UNITS: &'static [Unit] = &[
        Unit {
            name: "m",
            kg: 0,
            m: 1,
            s: 0,
            rad: 0,
        },
        Unit {
            name: "m/s",
            kg: 0,
            m: 1,
            s: -1,
            rad: 0,
        },
        Unit {
            name: "m/s2",
            kg: 0,
            m: 1,
            s: -2,
            rad: 0,
        },
        Unit {
            name: "1/s",
            kg: 0,
            m: 0,
            s: -1,
            rad: 0,
        },
        Unit {
            name: "1/s2",
            kg: 0,
            m: 0,
            s: -2,
            rad: 0,
        },
    ];

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn new() -> Self {
        Oscillator {
            k: 1.0,
            d: 0.0,
            x0: 1.0,
            v0: 0.0,
            u: 0.0,
            x: 1.0,
            v: 0.0,
        }
    }

    fn exit_initialization(
        &mut self,
        _start_time: f64,
        _tolerance: Option<f64>,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        if self.k <= 0.0 {
            return Err(format!("parameter k = {} must be > 0", self.k));
        }
        self.x = self.x0;
        self.v = self.v0;
        log.info("initialized");
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, _log: &mut dyn Log) -> Result<(), StepError> {
        let n = (h / 1e-3).ceil().max(1.0) as u64;
        for _ in 0..n {
            self.rk4(h / n as f64);
        }
        if self.x.is_finite() && self.v.is_finite() {
            Ok(())
        } else {
            Err(StepError::Discard("the state is no longer finite".into()))
        }
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        for x in [self.k, self.d, self.x0, self.v0, self.u, self.x, self.v] {
            out.extend_from_slice(&x.to_bits().to_le_bytes());
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        if bytes.len() != 7 * 8 {
            return Err(format!(
                "oscillator state has {} bytes, expected 56",
                bytes.len()
            ));
        }
        let f = |i: usize| f64::from_le_bytes(bytes[8 * i..8 * i + 8].try_into().unwrap());
        Ok(Oscillator {
            k: f(0),
            d: f(1),
            x0: f(2),
            v0: f(3),
            u: f(4),
            x: f(5),
            v: f(6),
        })
    }
}

fmi2::export_fmu!(Oscillator);
