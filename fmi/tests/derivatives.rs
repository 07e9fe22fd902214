//! fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives on a model that claims them: an
//! integrator y = k ∫ u dt whose input u follows the polynomial the master sets. Every value is
//! checked against the closed-form integral of that polynomial; every bad argument against its
//! message. (The states in which the two functions are allowed: tests/state_table.rs.)
// The unsafe blocks here are calls of the FMI functions with the arguments the test means to
// pass (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use std::ptr;
use std::sync::Mutex;

use common::{instantiate_logged, Journal};
use fmi2::api;
use fmi2::types::*;
use fmi2::{Access, Causality, Experiment, Log, Slave, StepError, Unit, Variability, Variable};

/// u(t) = u + du (t − t_c) + ddu (t − t_c)² / 2; x = ∫ u dt.
#[derive(Clone, Debug, PartialEq)]
struct Ramp {
    k: f64,
    u: f64,
    du: f64,
    ddu: f64,
    t_c: f64,
    d: f64,
    x: f64,
    time: f64,
}

impl Ramp {
    fn u_at(&self, t: f64) -> f64 {
        let s = t - self.t_c;
        self.u + self.du * s + 0.5 * self.ddu * s * s
    }
    /// The same polynomial anchored at the current time (exact for a quadratic).
    fn anchor(&mut self) {
        let s = self.time - self.t_c;
        self.u = self.u_at(self.time);
        self.du += self.ddu * s;
        self.t_c = self.time;
    }
}

const K: u32 = 0;
const U: u32 = 1;
const D: u32 = 2;
const Y: u32 = 3;
const U_NOW: u32 = 4;
const Z: u32 = 5;

use Causality::*;
use Variability::*;

const fn real(
    get: fn(&Ramp, usize) -> f64,
    set: Option<fn(&mut Ramp, usize, f64)>,
) -> Access<Ramp> {
    Access::Real { get, set }
}

static VARIABLES: [Variable<Ramp>; 6] = [
    Variable::new(
        "k",
        "gain",
        Parameter,
        Fixed,
        real(|s, _| s.k, Some(|s, _, v| s.k = v)),
    ),
    Variable::new(
        "u",
        "interpolated input",
        Input,
        Continuous,
        real(
            |s, _| s.u_at(s.time),
            Some(|s, _, v| {
                // A value set alone is held: its derivatives are reset.
                (s.u, s.du, s.ddu, s.t_c) = (v, 0.0, 0.0, s.time);
            }),
        ),
    )
    .min(-5.0)
    .max(5.0),
    Variable::new(
        "d",
        "a discrete input",
        Input,
        Discrete,
        real(|s, _| s.d, Some(|s, _, v| s.d = v)),
    ),
    Variable::new("y", "k x", Output, Continuous, real(|s, _| s.k * s.x, None)),
    Variable::new(
        "u_now",
        "u(t)",
        Output,
        Continuous,
        real(|s, _| s.u_at(s.time), None),
    ),
    Variable::new(
        "z",
        "no derivative (NaN for u = 4)",
        Output,
        Continuous,
        real(|s, _| s.d, None),
    ),
];

impl Slave for Ramp {
    const MODEL_IDENTIFIER: &'static str = "Ramp";
    const GUID: &'static str = "{ramp}";
    const DESCRIPTION: &'static str = "y = k * integral of an interpolated input";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start: 0.0,
        stop: 10.0,
        step: 0.5,
        tolerance: None,
    };
    const UNITS: &'static [Unit] = &[];
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 2;
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 1;

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }
    fn new() -> Self {
        Ramp {
            k: 3.0,
            u: 0.0,
            du: 0.0,
            ddu: 0.0,
            t_c: 0.0,
            d: 0.0,
            x: 0.0,
            time: 0.0,
        }
    }
    fn exit_initialization(
        &mut self,
        t: f64,
        _: Option<f64>,
        _: &mut dyn Log,
    ) -> Result<(), String> {
        self.time = t;
        self.t_c = t;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, _: &mut dyn Log) -> Result<(), StepError> {
        let (a, b) = (t - self.t_c, t + h - self.t_c);
        let antiderivative =
            |s: f64| self.u * s + self.du * s * s / 2.0 + self.ddu * s * s * s / 6.0;
        self.x += antiderivative(b) - antiderivative(a);
        self.time = t + h;
        Ok(())
    }
    fn set_input_derivative(&mut self, vr: usize, order: i32, value: f64) {
        assert_eq!(vr, U as usize, "the layer passes only continuous inputs");
        self.anchor();
        match order {
            1 => self.du = value,
            2 => self.ddu = value,
            _ => unreachable!("the layer checks the order"),
        }
    }
    fn output_derivative(&self, vr: usize, order: i32) -> Result<f64, String> {
        assert_eq!(order, 1);
        let s = self.time - self.t_c;
        match vr as u32 {
            Y => Ok(self.k * self.u_at(self.time)),
            U_NOW => Ok(self.du + self.ddu * s),
            _ if self.u_at(self.time) == 4.0 => Ok(f64::NAN),
            _ => Err("z has no time derivative".into()),
        }
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        for v in [
            self.k, self.u, self.du, self.ddu, self.t_c, self.d, self.x, self.time,
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    fn deserialize(b: &[u8]) -> Result<Self, String> {
        let f: Vec<f64> = b
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        let [k, u, du, ddu, t_c, d, x, time] = f[..] else {
            return Err("8 numbers".into());
        };
        Ok(Ramp {
            k,
            u,
            du,
            ddu,
            t_c,
            d,
            x,
            time,
        })
    }
}

struct Fmu {
    c: fmi2Component,
    journal: Box<Journal>,
}

impl Fmu {
    /// Instantiated; initialized at t = 1 unless `instantiated_only`.
    fn new(instantiated_only: bool) -> Fmu {
        let journal = Box::new(Mutex::new(Vec::new()));
        let c = instantiate_logged::<Ramp>(&journal, "r", fmi2CoSimulation);
        let f = Fmu { c, journal };
        if !instantiated_only {
            unsafe {
                assert_eq!(
                    api::setup_experiment::<Ramp>(c, 0, 0.0, 1.0, 0, 0.0),
                    fmi2OK
                );
                assert_eq!(api::enter_initialization_mode::<Ramp>(c), fmi2OK);
                assert_eq!(api::exit_initialization_mode::<Ramp>(c), fmi2OK);
            }
        }
        f
    }
    fn set(&self, vr: &[u32], order: &[i32], v: &[f64]) -> fmi2Status {
        unsafe {
            api::set_real_input_derivatives::<Ramp>(
                self.c,
                vr.as_ptr(),
                vr.len(),
                order.as_ptr(),
                v.as_ptr(),
            )
        }
    }
    fn get(&self, vr: &[u32], order: &[i32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![-7.0; vr.len()];
        let s = unsafe {
            api::get_real_output_derivatives::<Ramp>(
                self.c,
                vr.as_ptr(),
                vr.len(),
                order.as_ptr(),
                v.as_mut_ptr(),
            )
        };
        (s, v)
    }
    fn set_real(&self, vr: u32, v: f64) {
        assert_eq!(unsafe { api::set_real::<Ramp>(self.c, &vr, 1, &v) }, fmi2OK);
    }
    fn real(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { api::get_real::<Ramp>(self.c, &vr, 1, &mut v) },
            fmi2OK
        );
        v
    }
    fn step(&self, t: f64, h: f64) {
        assert_eq!(unsafe { api::do_step::<Ramp>(self.c, t, h, 1) }, fmi2OK);
    }
    /// The last message, which must be an fmi2Error.
    fn error(&self) -> String {
        let j = self.journal.lock().unwrap();
        let m = j.last().expect("a message");
        assert_eq!(m.status, fmi2Error, "{}", m.text);
        m.text.clone()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { api::free_instance::<Ramp>(self.c) };
    }
}

#[test]
fn the_description_claims_the_capabilities_from_the_constants() {
    let xml = fmi2::model_description::<Ramp>();
    assert!(xml.contains("canInterpolateInputs=\"true\""), "{xml}");
    assert!(xml.contains("maxOutputDerivativeOrder=\"1\""), "{xml}");
}

#[test]
fn over_a_step_the_input_follows_its_polynomial() {
    let f = Fmu::new(false);
    let (u, du, ddu, h) = (0.5, 2.0, -3.0, 0.5);
    f.set_real(U, u);
    assert_eq!(f.set(&[U, U], &[1, 2], &[du, ddu]), fmi2OK);
    // At the communication point: the derivatives of y = k x and of u itself.
    let (s, d) = f.get(&[Y, U_NOW], &[1, 1]);
    assert_eq!(s, fmi2OK);
    assert_eq!(d, [3.0 * u, du]);
    f.step(1.0, h);
    // x = ∫_0^h u + du s + ddu s²/2 ds, and u(t) at the step's end.
    let x = u * h + du * h * h / 2.0 + ddu * h * h * h / 6.0;
    assert!((f.real(Y) - 3.0 * x).abs() < 1e-15);
    let end = u + du * h + ddu * h * h / 2.0;
    assert!((f.real(U_NOW) - end).abs() < 1e-15);
    assert!(
        (f.real(U) - end).abs() < 1e-15,
        "the input reads as its value now"
    );
    let (_, d) = f.get(&[U_NOW], &[1]);
    assert!((d[0] - (du + ddu * h)).abs() < 1e-15);
    // fmi2SetReal sets a new value and resets its derivatives: it is held over the next step.
    f.set_real(U, 1.0);
    f.step(1.5, h);
    assert_eq!(f.real(U_NOW), 1.0);
    assert!((f.real(Y) - 3.0 * (x + h)).abs() < 1e-14);
    assert_eq!(f.get(&[U_NOW], &[1]).1, [0.0]);
}

#[test]
fn derivatives_set_before_initialization_apply_to_the_first_step() {
    let f = Fmu::new(true);
    assert_eq!(f.set(&[U], &[1], &[2.0]), fmi2OK);
    unsafe {
        assert_eq!(
            api::setup_experiment::<Ramp>(f.c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(api::enter_initialization_mode::<Ramp>(f.c), fmi2OK);
        assert_eq!(api::exit_initialization_mode::<Ramp>(f.c), fmi2OK);
    }
    f.step(0.0, 0.5);
    assert_eq!(f.real(U_NOW), 1.0);
    assert_eq!(f.real(Y), 3.0 * 0.25);
}

/// Value references, orders, values and the message they must give.
type Bad<'a> = (&'a [u32], &'a [i32], &'a [f64], &'a str);

#[test]
fn bad_arguments_of_the_setter_are_refused_and_nothing_is_applied() {
    let f = Fmu::new(false);
    let one = [1];
    let bad: [Bad; 9] = [
        (
            &[99],
            &one,
            &[1.0],
            "unknown value reference 99 (no Real variable has it)",
        ),
        (
            &[Y],
            &one,
            &[1.0],
            "variable \"y\" (value reference 3) has causality output, not input",
        ),
        (
            &[K],
            &one,
            &[1.0],
            "variable \"k\" (value reference 0) has causality parameter, not input",
        ),
        (
            &[D],
            &one,
            &[1.0],
            "variable \"d\" (value reference 2) has variability discrete",
        ),
        (
            &[U],
            &[0],
            &[1.0],
            "variable \"u\" (value reference 1): order 0 is not in 1 ..= 2",
        ),
        (&[U], &[3], &[1.0], "order 3 is not in 1 ..= 2"),
        (
            &[U],
            &one,
            &[f64::NAN],
            "derivative of order 1 = NaN is not finite",
        ),
        (
            &[U],
            &one,
            &[f64::INFINITY],
            "derivative of order 1 = inf is not finite",
        ),
        // One good, one bad: refused as a whole.
        (
            &[U, U],
            &[1, 2],
            &[5.0, f64::NEG_INFINITY],
            "order 2 = -inf is not finite",
        ),
    ];
    for (vr, order, v, msg) in bad {
        assert_eq!(f.set(vr, order, v), fmi2Error, "{msg}");
        let text = f.error();
        assert!(
            text.starts_with("fmi2SetRealInputDerivatives: ") && text.contains(msg),
            "{text}"
        );
    }
    unsafe {
        let (vr, order, v) = ([U], [1], [1.0]);
        for (a, b, c, arg) in [
            (ptr::null(), order.as_ptr(), v.as_ptr(), "vr"),
            (vr.as_ptr(), ptr::null(), v.as_ptr(), "order"),
            (vr.as_ptr(), order.as_ptr(), ptr::null(), "value"),
        ] {
            assert_eq!(
                api::set_real_input_derivatives::<Ramp>(f.c, a, 1, b, c),
                fmi2Error
            );
            assert!(f.error().contains(&format!("argument {arg} is NULL")));
        }
        // n = 0 with NULL arrays: nothing to do.
        let n = ptr::null();
        assert_eq!(
            api::set_real_input_derivatives::<Ramp>(f.c, n, 0, n.cast(), n.cast()),
            fmi2OK
        );
    }
    f.step(1.0, 0.5);
    assert_eq!(f.real(U_NOW), 0.0, "no refused derivative was applied");
}

#[test]
fn bad_arguments_of_the_getter_are_refused_and_nothing_is_written() {
    let f = Fmu::new(false);
    for (vr, order, msg) in [
        (
            99,
            1,
            "unknown value reference 99 (no Real variable has it)",
        ),
        (
            U,
            1,
            "variable \"u\" (value reference 1) has causality input, not output",
        ),
        (
            Y,
            0,
            "variable \"y\" (value reference 3): order 0 is not in 1 ..= 1",
        ),
        (Y, 2, "order 2 is not in 1 ..= 1"),
        (
            Z,
            1,
            "variable \"z\" (value reference 5), order 1: z has no time derivative",
        ),
    ] {
        let (s, v) = f.get(&[Y, vr], &[1, order]);
        assert_eq!(s, fmi2Error, "{msg}");
        assert_eq!(v, [-7.0, -7.0], "nothing written");
        let text = f.error();
        assert!(
            text.starts_with("fmi2GetRealOutputDerivatives: ") && text.contains(msg),
            "{text}"
        );
    }
    // A non-finite answer of the model is refused, never passed on.
    f.set_real(U, 4.0);
    assert_eq!(f.get(&[Z], &[1]).0, fmi2Error);
    assert!(f.error().contains(
        "variable \"z\" (value reference 5): the derivative of order 1 is NaN (not finite)"
    ));
    unsafe {
        let mut v = [0.0];
        assert_eq!(
            api::get_real_output_derivatives::<Ramp>(
                f.c,
                ptr::null(),
                1,
                [1].as_ptr(),
                v.as_mut_ptr()
            ),
            fmi2Error
        );
        assert!(f.error().contains("argument vr is NULL"));
        assert_eq!(
            api::get_real_output_derivatives::<Ramp>(
                f.c,
                [Y].as_ptr(),
                1,
                ptr::null(),
                v.as_mut_ptr()
            ),
            fmi2Error
        );
        assert!(f.error().contains("argument order is NULL"));
        assert_eq!(
            api::get_real_output_derivatives::<Ramp>(
                f.c,
                [Y].as_ptr(),
                1,
                [1].as_ptr(),
                ptr::null_mut()
            ),
            fmi2Error
        );
        assert!(f.error().contains("argument value is NULL"));
    }
}

#[test]
fn outside_their_states_both_are_refused_by_the_table() {
    let f = Fmu::new(true);
    assert_eq!(f.get(&[Y], &[1]).0, fmi2Error);
    assert_eq!(
        f.error(),
        "fmi2GetRealOutputDerivatives: not allowed in state instantiated"
    );
    let g = Fmu::new(false);
    unsafe { assert_eq!(api::terminate::<Ramp>(g.c), fmi2OK) };
    assert_eq!(g.set(&[U], &[1], &[1.0]), fmi2Error);
    assert_eq!(
        g.error(),
        "fmi2SetRealInputDerivatives: not allowed in state terminated"
    );
    // Terminated still answers the output derivatives (§4.2.4).
    assert_eq!(g.get(&[Y], &[1]).0, fmi2OK);
}
