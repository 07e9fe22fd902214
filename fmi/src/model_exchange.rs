//! The Model Exchange capability, version-neutral: what a model offers an importer that
//! integrates its continuous states with its own solver and handles its events.
//!
//! The continuous state vector is defined by the variable table: the rows with a
//! [`Variable::derivative`] are the derivatives, in table order, and the rows they name are
//! the states, in the same order. [`ModelExchange::states`] and [`ModelExchange::derivatives`]
//! use that order; the inputs of [`ModelExchange::directional_derivative`] are the Real rows
//! of causality input, in table order.

use crate::variables::{Access, Causality, Log, Slave, Variability, Variable};

/// What an event update asks of the importer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EventUpdate {
    /// The model cannot go on: the importer should stop (the model logged why).
    pub terminate: bool,
    /// The update changed the continuous states: the importer reads them again.
    pub states_changed: bool,
}

/// A model that can be integrated by an importer (FMI Model Exchange). Each method works on
/// the model's current time and continuous states, which the importer sets.
pub trait ModelExchange: Slave {
    /// How many event indicators [`ModelExchange::event_indicators`] writes.
    const EVENT_INDICATORS: usize;

    /// Called once initialization is over (after [`Slave::exit_initialization`]) in an
    /// instance that runs Model Exchange: refuse here what only an internal integrator can
    /// do. `Err(msg)` gives fmi2Error.
    fn start_model_exchange(&mut self) -> Result<(), String> {
        Ok(())
    }
    /// The continuous states in the table's order.
    fn states(&self, x: &mut [f64]) -> Result<(), String>;
    /// The independent variable (the importer's time).
    fn set_time(&mut self, t: f64) -> Result<(), String>;
    /// New continuous states, in the table's order; checked by the model.
    fn set_states(&mut self, x: &[f64]) -> Result<(), String>;
    /// ẋ = f(t, x, u) at the current time, states and inputs.
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), String>;
    /// The event indicators: an event happens where one changes sign.
    fn event_indicators(&self, z: &mut [f64]) -> Result<(), String>;
    /// The next time event after the current time, if any.
    fn next_time_event(&self) -> Option<f64>;
    /// At an event (time event, state event or step event): update the discrete part.
    fn event_update(&mut self, log: &mut dyn Log) -> Result<EventUpdate, String>;
    /// `out` = (∂f/∂x) `dx` + (∂f/∂u) `du`: the derivatives' change along a change `dx` of
    /// the states and `du` of the Real inputs.
    fn directional_derivative(&self, dx: &[f64], du: &[f64], out: &mut [f64])
        -> Result<(), String>;
    /// `out[k]` = (∂y/∂x) `dx` + (∂y/∂u) `du` for y the Real output with value reference
    /// `outputs[k]`: what ModelStructure/Outputs declares. Also before initialization (of the
    /// values set) and after it. None by default.
    fn output_directional(
        &self,
        _outputs: &[usize],
        _dx: &[f64],
        _du: &[f64],
        _out: &mut [f64],
    ) -> Result<(), String> {
        Err("the outputs' directional derivatives are not provided".into())
    }
    /// Nominal magnitudes of the states (the importer's error scaling).
    fn nominals(&self, x: &mut [f64]) {
        x.fill(1.0);
    }
}

/// `out` = (∂f/∂x) `dx` + (∂f/∂u) `du` of model `S`.
pub type DirectionalFn<S> = fn(&S, &[f64], &[f64], &mut [f64]) -> Result<(), String>;

/// `out[k]` = (∂y/∂x) `dx` + (∂y/∂u) `du` for the outputs (value references) of model `S`.
pub type OutputDirectionalFn<S> =
    fn(&S, &[usize], &[f64], &[f64], &mut [f64]) -> Result<(), String>;

/// The methods of a [`ModelExchange`] model as plain function pointers, so that the FMI
/// layers, generic over [`Slave`] alone, reach them through [`Slave::MODEL_EXCHANGE`].
pub struct ModelExchangeFns<S> {
    pub event_indicators: usize,
    pub start: fn(&mut S) -> Result<(), String>,
    pub states: fn(&S, &mut [f64]) -> Result<(), String>,
    pub set_time: fn(&mut S, f64) -> Result<(), String>,
    pub set_states: fn(&mut S, &[f64]) -> Result<(), String>,
    pub derivatives: fn(&S, &mut [f64]) -> Result<(), String>,
    pub indicators: fn(&S, &mut [f64]) -> Result<(), String>,
    pub next_time_event: fn(&S) -> Option<f64>,
    pub event_update: fn(&mut S, &mut dyn Log) -> Result<EventUpdate, String>,
    pub directional_derivative: DirectionalFn<S>,
    pub output_directional: OutputDirectionalFn<S>,
    pub nominals: fn(&S, &mut [f64]),
}

impl<S> Clone for ModelExchangeFns<S> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S> Copy for ModelExchangeFns<S> {}

impl<S: ModelExchange> ModelExchangeFns<S> {
    /// The table of `S`'s implementation.
    pub const fn of() -> Self {
        ModelExchangeFns {
            event_indicators: S::EVENT_INDICATORS,
            start: S::start_model_exchange,
            states: S::states,
            set_time: S::set_time,
            set_states: S::set_states,
            derivatives: S::derivatives,
            indicators: S::event_indicators,
            next_time_event: S::next_time_event,
            event_update: S::event_update,
            directional_derivative: S::directional_derivative,
            output_directional: S::output_directional,
            nominals: S::nominals,
        }
    }
}

/// The value references of the derivatives (table order): ModelStructure/Derivatives.
pub fn derivative_rows<S>(vars: &[Variable<S>]) -> impl Iterator<Item = usize> + '_ {
    (0..vars.len()).filter(|&i| vars[i].derivative.is_some())
}

/// The value reference of the state `k` of the vector (what derivative `k` names).
pub fn state_rows<S>(vars: &[Variable<S>]) -> impl Iterator<Item = usize> + '_ {
    derivative_rows(vars).map(|i| {
        let name = vars[i].derivative.unwrap_or_default();
        vars.iter()
            .position(|v| v.name == name)
            .unwrap_or(usize::MAX)
    })
}

/// The value references of the Real inputs (table order): the `du` of a directional derivative.
pub fn input_rows<S>(vars: &[Variable<S>]) -> impl Iterator<Item = usize> + '_ {
    (0..vars.len()).filter(|&i| {
        vars[i].causality == Causality::Input && matches!(vars[i].access, Access::Real { .. })
    })
}

fn continuous_real<S>(v: &Variable<S>) -> bool {
    matches!(v.access, Access::Real { .. })
        && v.variability == Variability::Continuous
        && v.causality != Causality::Input
}

/// [`crate::validate`]'s checks of row `vr`, which says it is der(`state`): both continuous
/// Reals (not inputs), the state a row of its own, named by no other derivative.
pub(crate) fn check_derivative<S>(
    vars: &[Variable<S>],
    vr: usize,
    state: &str,
    problems: &mut Vec<String>,
) {
    let who = format!("variable {:?} (value reference {vr})", vars[vr].name);
    if !continuous_real(&vars[vr]) {
        problems.push(format!(
            "{who}: a derivative must be a continuous Real output or local"
        ));
    }
    match vars.iter().position(|v| v.name == state) {
        None => problems.push(format!(
            "{who}: derivative of {state:?}, which is no variable"
        )),
        Some(j) if !continuous_real(&vars[j]) => problems.push(format!(
            "{who}: the state {state:?} must be a continuous Real output or local"
        )),
        Some(_) => {}
    }
    if vars[..vr].iter().any(|o| o.derivative == Some(state)) {
        problems.push(format!("{who}: {state:?} has two derivatives"));
    }
}
