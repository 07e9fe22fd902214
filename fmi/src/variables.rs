//! What a model provides: the `Slave` trait, its variable table, units and default experiment.

/// A number in a message: shortest round-trip digits, in plain decimal for 1e-4 ≤ |x| < 1e6
/// (and 0) and in exponent form outside (`1e300`, never 301 digits). The thresholds are those
/// of the model crate's formatter, so that a message mixing both reads alike; this layer keeps
/// its own because it knows nothing of any model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e6).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// `causality` of a ScalarVariable.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// `variability` of a ScalarVariable.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
    Discrete,
}

impl Causality {
    /// The XML spelling.
    pub const fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

impl Variability {
    /// The XML spelling.
    pub const fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
            Variability::Discrete => "discrete",
        }
    }
}

/// Direct dependencies of an output on inputs (ModelStructure/Outputs). Ignored for
/// anything but outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dependencies {
    /// Attribute omitted: depends on all knowns.
    All,
    /// `dependencies=""`: depends on no input.
    None,
    /// Names of inputs; resolved to 1-based ScalarVariable indices in the XML.
    On(&'static [&'static str]),
}

/// How the layer reads and writes one value of model `S`: plain functions of the instance and
/// the row's [`Variable::index`], so one accessor serves every element of a vector (a six-element
/// row is six calls of one function with indices 0 … 5). `set: None` = not settable.
pub enum Access<S> {
    Real {
        get: fn(&S, usize) -> f64,
        set: Option<fn(&mut S, usize, f64)>,
    },
    Integer {
        get: fn(&S, usize) -> i32,
        set: Option<fn(&mut S, usize, i32)>,
    },
    Boolean {
        get: fn(&S, usize) -> bool,
        set: Option<fn(&mut S, usize, bool)>,
    },
}

// Manual impls: a derive would demand `S: Clone`/`S: Copy`.
impl<S> Clone for Access<S> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S> Copy for Access<S> {}

impl<S> Access<S> {
    /// The FMI type name (`Real`, `Integer`, `Boolean`), used in messages and XML.
    pub const fn type_name(&self) -> &'static str {
        match self {
            Access::Real { .. } => "Real",
            Access::Integer { .. } => "Integer",
            Access::Boolean { .. } => "Boolean",
        }
    }

    /// True when the table gives a setter.
    pub const fn has_setter(&self) -> bool {
        match self {
            Access::Real { set, .. } => set.is_some(),
            Access::Integer { set, .. } => set.is_some(),
            Access::Boolean { set, .. } => set.is_some(),
        }
    }
}

/// The typed half of an [`Access`]: what `lookup` hands the getters and setters of one FMI type,
/// so that no caller matches on the type again.
pub struct Accessor<S, T> {
    pub get: fn(&S, usize) -> T,
    pub set: Option<fn(&mut S, usize, T)>,
}

/// An FMI value type the table can hold (`f64`, `i32`, `bool`).
pub trait Value: Copy + 'static {
    /// The FMI type name, as in [`Access::type_name`].
    const TYPE: &'static str;
    /// The accessor of `a` if it has this type.
    fn accessor<S>(a: &Access<S>) -> Option<Accessor<S, Self>>;
    /// The value as a number for the range checks; `None` for Booleans.
    fn number(self) -> Option<f64>;
}

impl Value for f64 {
    const TYPE: &'static str = "Real";
    fn accessor<S>(a: &Access<S>) -> Option<Accessor<S, f64>> {
        match *a {
            Access::Real { get, set } => Some(Accessor { get, set }),
            _ => None,
        }
    }
    fn number(self) -> Option<f64> {
        Some(self)
    }
}

impl Value for i32 {
    const TYPE: &'static str = "Integer";
    fn accessor<S>(a: &Access<S>) -> Option<Accessor<S, i32>> {
        match *a {
            Access::Integer { get, set } => Some(Accessor { get, set }),
            _ => None,
        }
    }
    fn number(self) -> Option<f64> {
        Some(f64::from(self))
    }
}

impl Value for bool {
    const TYPE: &'static str = "Boolean";
    fn accessor<S>(a: &Access<S>) -> Option<Accessor<S, bool>> {
        match *a {
            Access::Boolean { get, set } => Some(Accessor { get, set }),
            _ => None,
        }
    }
    fn number(self) -> Option<f64> {
        None
    }
}

/// One named value of an [`Enumeration`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Item {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// A choice among named values: an Integer row that declares one is an `Enumeration` variable
/// of this type (FMI 2.0: TypeDefinitions/SimpleType; FMI 3.0: TypeDefinitions/EnumerationType),
/// set through fmi2SetInteger or fmi3SetInt64, and only to one of its items.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enumeration {
    /// The type's name: unique among the types, and no variable's name (FMI 2.0.5 §2.2.3).
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [Item],
}

impl Enumeration {
    /// The smallest and the largest item value (`(0, 0)` without items).
    pub const fn bounds(&self) -> (i32, i32) {
        if self.items.is_empty() {
            return (0, 0);
        }
        let (mut lo, mut hi) = (self.items[0].value, self.items[0].value);
        let mut i = 1;
        while i < self.items.len() {
            let v = self.items[i].value;
            if v < lo {
                lo = v;
            }
            if v > hi {
                hi = v;
            }
            i += 1;
        }
        (lo, hi)
    }

    /// The item of value `v`, if there is one.
    pub fn item(&self, v: i32) -> Option<&'static Item> {
        self.items.iter().find(|i| i.value == v)
    }
}

/// One row of the variable table. Its value reference is its index in `Slave::variables()`.
pub struct Variable<S: 'static> {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// Real only; must be declared in `Slave::UNITS`.
    pub unit: Option<&'static str>,
    /// Checked by the layer on every set (Real and Integer) and on every restored state; the
    /// error names the variable.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Integer only: the row is an `Enumeration` of this type, and takes only its items' values.
    pub enumeration: Option<&'static Enumeration>,
    pub access: Access<S>,
    /// The element the accessor reads and writes (0 for a scalar).
    pub index: usize,
    /// Ignored unless `causality` is `Output`.
    pub dependencies: Dependencies,
    /// The state this row is der() of (Model Exchange; see [`crate::model_exchange`]).
    pub derivative: Option<&'static str>,
}

impl<S> Clone for Variable<S> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S> Copy for Variable<S> {}

impl<S: 'static> Variable<S> {
    /// A row with no unit, no bounds, index 0 and `Dependencies::All`; refine with the builders
    /// below.
    pub const fn new(
        name: &'static str,
        description: &'static str,
        causality: Causality,
        variability: Variability,
        access: Access<S>,
    ) -> Self {
        Variable {
            name,
            description,
            causality,
            variability,
            unit: None,
            min: None,
            max: None,
            enumeration: None,
            access,
            index: 0,
            dependencies: Dependencies::All,
            derivative: None,
        }
    }
    /// This row is der(`state`) (Model Exchange).
    pub const fn derivative_of(mut self, state: &'static str) -> Self {
        self.derivative = Some(state);
        self
    }
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    /// The unit if there is one (`None` = dimensionless).
    pub const fn maybe_unit(mut self, unit: Option<&'static str>) -> Self {
        self.unit = unit;
        self
    }
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// The row is an `Enumeration` of type `e`: its min and max are the items' bounds.
    pub const fn enumeration(mut self, e: &'static Enumeration) -> Self {
        let (lo, hi) = e.bounds();
        self.enumeration = Some(e);
        self.min = Some(lo as f64);
        self.max = Some(hi as f64);
        self
    }
    /// The FMI 2.0 type name of the row: `Enumeration` for one, else that of its access.
    pub const fn type_name(&self) -> &'static str {
        match self.enumeration {
            Some(_) => "Enumeration",
            None => self.access.type_name(),
        }
    }
    /// The element of the accessor this row reads.
    pub const fn at(mut self, index: usize) -> Self {
        self.index = index;
        self
    }
    pub const fn depends_on(mut self, dependencies: Dependencies) -> Self {
        self.dependencies = dependencies;
        self
    }

    /// The row's value in `s` as a number (Integers exactly, Booleans as 0/1).
    pub fn value(&self, s: &S) -> f64 {
        match self.access {
            Access::Real { get, .. } => get(s, self.index),
            Access::Integer { get, .. } => f64::from(get(s, self.index)),
            Access::Boolean { get, .. } => f64::from(u8::from(get(s, self.index))),
        }
    }

    /// Whether `x` is a value this row may be set to: finite and within `[min, max]`; the
    /// message names the violated bound.
    pub fn check(&self, x: f64) -> Result<(), String> {
        if !x.is_finite() {
            return Err(format!("value {} is not finite", Num(x)));
        }
        if let Some(lo) = self.min.filter(|&lo| x < lo) {
            return Err(format!("value {} is below min = {}", Num(x), Num(lo)));
        }
        if let Some(hi) = self.max.filter(|&hi| x > hi) {
            return Err(format!("value {} is above max = {}", Num(x), Num(hi)));
        }
        if let Some(e) = self.enumeration {
            if e.items.iter().all(|i| f64::from(i.value) != x) {
                let items: Vec<String> = e
                    .items
                    .iter()
                    .map(|i| format!("{} = {}", i.value, i.name))
                    .collect();
                return Err(format!(
                    "value {} is none of the items of {} ({})",
                    Num(x),
                    e.name,
                    items.join(", ")
                ));
            }
        }
        Ok(())
    }
}

/// One `Unit` of UnitDefinitions with its `BaseUnit` exponents (zero exponents are omitted).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

/// `DefaultExperiment` of modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub tolerance: Option<f64>,
}

/// Why `do_step` failed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StepError {
    /// The model cannot go on (fmi2Discard, state stepFailed, `fmi2Terminated` = true, last
    /// successful time = the step's start). The master may stop gracefully.
    Discard(String),
    /// The instance is unusable (fmi2Error, state error).
    Error(String),
}

/// Messages from the model to the master's logger. `warning` is a message only (status
/// fmi2Warning, category logStatusWarning): the call still answers fmi2OK, since strict masters
/// stop on fmi2Warning. `degraded` also makes the call answer fmi2Warning (unless it fails
/// anyway): for an answer that really is degraded. `ending` says why the run ends where the
/// call answers OK with a request to stop; it reaches the logger whatever its settings.
pub trait Log {
    fn warning(&mut self, msg: &str);
    fn info(&mut self, msg: &str);
    fn degraded(&mut self, msg: &str) {
        self.warning(msg);
    }
    fn ending(&mut self, msg: &str) {
        self.warning(msg);
    }
}

/// A co-simulation slave: the model's equations behind the generic layer.
pub trait Slave: Clone + Send + Sized + 'static {
    /// Also the file name of the shared library inside the FMU (`<id>.so`).
    const MODEL_IDENTIFIER: &'static str;
    /// Checked at fmi2Instantiate; best a fingerprint of the table: `fmi2::guid!(ID, TABLE)`.
    const GUID: &'static str;
    const DESCRIPTION: &'static str;
    /// modelDescription.xml's `version`, `author` and `license` (omitted when empty); a model
    /// crate passes its own `env!("CARGO_PKG_VERSION")` etc.
    const VERSION: &'static str = "";
    const AUTHOR: &'static str = "";
    const LICENSE: &'static str = "";
    const DEFAULT_EXPERIMENT: Experiment;
    /// Every unit a variable names must be here.
    const UNITS: &'static [Unit];
    /// `Some(ModelExchangeFns::of())` if `Self: ModelExchange`: the FMU also offers ME.
    const MODEL_EXCHANGE: Option<crate::model_exchange::ModelExchangeFns<Self>> = None;

    /// Value reference = index in this slice, for every type.
    fn variables() -> &'static [Variable<Self>];
    /// Defaults; start values in the XML are read from the getters on `new()`. Called by
    /// every fmi2Instantiate and fmi2Reset: keep it cheap (no model run).
    fn new() -> Self;
    /// Called by fmi2ExitInitializationMode; `Err(msg)` gives fmi2Error (msg names the
    /// parameter). `tolerance` is the one of fmi2SetupExperiment if it was defined.
    fn exit_initialization(
        &mut self,
        start_time: f64,
        tolerance: Option<f64>,
        log: &mut dyn Log,
    ) -> Result<(), String>;
    /// Advance from the model's own time to exactly `t + h` (as f64 arithmetic rounds it):
    /// `t` is the master's communication point, which may differ from the time the model is at
    /// by rounding. On `Err`, the outputs the master may still read are whatever `self` holds
    /// then; a model that can should leave itself at its start time.
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), StepError>;
    /// Opaque payload of fmi2SerializeFMUstate; `deserialize` must restore a value that
    /// continues bit-identically.
    fn serialize(&self, out: &mut Vec<u8>);
    fn deserialize(bytes: &[u8]) -> Result<Self, String>;
    /// Called after a deserialized state passed the layer's checks (every parameter and input
    /// finite and within its row's `[min, max]`): the model's own invariants. `Err(msg)` makes
    /// fmi2DeSerializeFMUstate answer fmi2Error with `msg`.
    fn restored(&mut self) -> Result<(), String> {
        Ok(())
    }
    /// Called by fmi2GetReal, fmi2GetInteger and fmi2GetBoolean before they read any output
    /// (a getter itself cannot fail): compute what the outputs depend on, for the inputs and the
    /// time as they are now. `Err(msg)` makes the getter answer fmi2Error with `msg` and write
    /// no value, so a master never reads a number the model refused. `msg` should name the
    /// inputs, their values and the time.
    fn outputs(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// The highest order of fmi2SetRealInputDerivatives the model honours (0: none, and then
    /// `canInterpolateInputs="false"`; FMI 2.0 has no attribute for the order itself).
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 0;
    /// `maxOutputDerivativeOrder`: the highest order of fmi2GetRealOutputDerivatives.
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 0;
    /// fmi2SetRealInputDerivatives: over the next steps the continuous Real input `vr` follows
    /// u + u̇ (t − t_c) + ü (t − t_c)² / 2, its `order`-th coefficient now `value`, with t_c the
    /// FMU's time at this call ("set with respect to the beginning of a communication step",
    /// FMI 2.0.5 §4.2.1). The layer has checked that `vr` is a continuous Real input, `order`
    /// in 1 ..= `MAX_INPUT_DERIVATIVE_ORDER` and `value` finite. The model must reset the
    /// input's derivatives to 0 when fmi2SetReal sets its value (the standard is silent; a value
    /// set alone is then held, as without interpolation).
    fn set_input_derivative(&mut self, _vr: usize, _order: i32, _value: f64) {}
    /// Why the continuous Real input `vr` takes no derivative of `order`, if it does not (an
    /// input the model holds over a step): fmi2SetRealInputDerivatives then refuses the whole
    /// call with this reason before it sets anything.
    fn input_derivative_refused(_vr: usize, _order: i32) -> Option<String> {
        None
    }
    /// The input whose value a derivative of `order` of the input `vr` is, if it is one (a rate
    /// that is an input of its own): fmi2SetRealInputDerivatives checks the value against that
    /// row's range, as fmi2SetReal of it would.
    fn input_derivative_row(_vr: usize, _order: i32) -> Option<usize> {
        None
    }
    /// fmi2GetRealOutputDerivatives: the `order`-th time derivative of the Real output `vr` at
    /// the FMU's time. Called after [`Slave::outputs`] succeeded; the layer has checked that `vr`
    /// is an output and `order` in 1 ..= `MAX_OUTPUT_DERIVATIVE_ORDER`. `Err(msg)` (an order
    /// the model cannot give for this variable, a refusal) answers fmi2Error with `msg`; a
    /// non-finite answer is refused by the layer.
    fn output_derivative(&self, vr: usize, order: i32) -> Result<f64, String> {
        Err(format!(
            "no derivative of order {order} for value reference {vr}"
        ))
    }
}

/// [`validate`], run once per process and model type: a table that passed is not checked
/// again. Keeps no heap memory (the record is a fixed array of atomics), so a library that
/// is loaded and unloaded leaves nothing behind.
pub fn validate_once<S: Slave>() -> Result<(), String> {
    use std::hash::{Hash, Hasher};
    use std::sync::atomic::{AtomicU64, Ordering};
    static PASSED: [AtomicU64; 8] = [const { AtomicU64::new(0) }; 8];
    let mut hasher = std::hash::DefaultHasher::new();
    std::any::TypeId::of::<S>().hash(&mut hasher);
    let key = hasher.finish() | 1;
    if PASSED.iter().any(|k| k.load(Ordering::Acquire) == key) {
        return Ok(());
    }
    validate::<S>()?;
    // Record it in a free slot; with none free, the next call just validates again.
    for slot in &PASSED {
        match slot.compare_exchange(0, key, Ordering::AcqRel, Ordering::Acquire) {
            Ok(_) => break,
            Err(k) if k == key => break,
            Err(_) => {}
        }
    }
    Ok(())
}

/// The problems of row `vr`'s enumeration `e`: only on an Integer, items with unique names and
/// values, a type name no variable has and that no other type of that name differs from.
fn check_enumeration<S>(
    vars: &[Variable<S>],
    vr: usize,
    e: &Enumeration,
    problems: &mut Vec<String>,
) {
    let who = format!("variable {:?} (value reference {vr})", vars[vr].name);
    if !matches!(vars[vr].access, Access::Integer { .. }) {
        problems.push(format!("{who}: only an Integer can be an enumeration"));
    }
    if e.items.is_empty() {
        problems.push(format!("{who}: enumeration {:?} has no items", e.name));
    }
    for (k, item) in e.items.iter().enumerate() {
        let earlier = &e.items[..k];
        if earlier
            .iter()
            .any(|o| o.name == item.name || o.value == item.value)
        {
            problems.push(format!(
                "{who}: enumeration {:?} repeats the name or value of item {:?}",
                e.name, item.name
            ));
        }
    }
    if vars.iter().any(|o| o.name == e.name) {
        problems.push(format!(
            "{who}: enumeration {:?} has the name of a variable",
            e.name
        ));
    }
    let clash = vars[..vr]
        .iter()
        .filter_map(|o| o.enumeration)
        .any(|o| o.name == e.name && o != e);
    if clash {
        problems.push(format!(
            "{who}: two different enumerations are named {:?}",
            e.name
        ));
    }
}

/// The enumeration types of a table, each once, in the order of their first row.
pub fn enumerations<S>(vars: &[Variable<S>]) -> Vec<&'static Enumeration> {
    let mut out: Vec<&'static Enumeration> = Vec::new();
    for e in vars.iter().filter_map(|v| v.enumeration) {
        if !out.iter().any(|o| o.name == e.name) {
            out.push(e);
        }
    }
    out
}

/// Checks a variable table for what the layer and the XML rely on: unique names, declared
/// units, legal causality/variability pairs, finite start values within `[min, max]`,
/// dependencies naming inputs. Returns every problem found, one per line.
pub fn validate<S: Slave>() -> Result<(), String> {
    let vars = S::variables();
    let defaults = S::new();
    let mut problems = Vec::new();
    if S::MODEL_IDENTIFIER.is_empty()
        || !S::MODEL_IDENTIFIER
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_')
    {
        problems.push(format!(
            "MODEL_IDENTIFIER {:?} must be a non-empty C identifier",
            S::MODEL_IDENTIFIER
        ));
    }
    for (i, u) in S::UNITS.iter().enumerate() {
        if S::UNITS[..i].iter().any(|o| o.name == u.name) {
            problems.push(format!("unit {:?} declared twice", u.name));
        }
    }
    let e = S::DEFAULT_EXPERIMENT;
    if !(e.start.is_finite() && e.stop.is_finite() && e.step.is_finite() && e.step > 0.0)
        || e.stop < e.start
        || e.tolerance.is_some_and(|t| !(t.is_finite() && t > 0.0))
    {
        problems.push(format!("DEFAULT_EXPERIMENT {e:?} is not valid"));
    }
    for (vr, v) in vars.iter().enumerate() {
        let who = format!("variable {:?} (value reference {vr})", v.name);
        if v.name.is_empty() {
            problems.push(format!("{who}: empty name"));
        }
        if vars[..vr].iter().any(|o| o.name == v.name) {
            problems.push(format!("{who}: name used twice"));
        }
        match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed | Variability::Tunable) => {}
            (Causality::Parameter, _) => {
                problems.push(format!("{who}: a parameter must be fixed or tunable"));
            }
            (Causality::Input | Causality::Output, Variability::Fixed | Variability::Tunable) => {
                problems.push(format!(
                    "{who}: an input or output cannot be fixed or tunable"
                ));
            }
            _ => {}
        }
        let settable = matches!(v.causality, Causality::Parameter | Causality::Input);
        if settable && !v.access.has_setter() {
            problems.push(format!("{who}: parameters and inputs need a setter"));
        }
        if let Some(unit) = v.unit {
            if !matches!(v.access, Access::Real { .. }) {
                problems.push(format!("{who}: only Real variables have a unit"));
            }
            if !S::UNITS.iter().any(|u| u.name == unit) {
                problems.push(format!("{who}: unit {unit:?} is not declared in UNITS"));
            }
        }
        if let Some(e) = v.enumeration {
            check_enumeration(vars, vr, e, &mut problems);
        }
        if matches!(v.access, Access::Boolean { .. }) && (v.min.is_some() || v.max.is_some()) {
            problems.push(format!("{who}: a Boolean has no min/max"));
        }
        if v.min.is_some_and(f64::is_nan) || v.max.is_some_and(f64::is_nan) {
            problems.push(format!("{who}: min/max is NaN"));
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                problems.push(format!("{who}: min > max"));
            }
        }
        if settable && !matches!(v.access, Access::Boolean { .. }) {
            let start = v.value(&defaults);
            if !start.is_finite() {
                problems.push(format!("{who}: start value {} is not finite", Num(start)));
            } else if v.min.is_some_and(|lo| start < lo) || v.max.is_some_and(|hi| start > hi) {
                problems.push(format!(
                    "{who}: start value {} outside [min, max]",
                    Num(start)
                ));
            }
        }
        if let Some(state) = v.derivative {
            crate::model_exchange::check_derivative(vars, vr, state, &mut problems);
        }
        if v.causality == Causality::Output {
            if let Dependencies::On(names) = v.dependencies {
                if names.is_empty() {
                    problems.push(format!(
                        "{who}: Dependencies::On(&[]); use Dependencies::None"
                    ));
                }
                for n in names {
                    if !vars
                        .iter()
                        .any(|o| o.name == *n && o.causality == Causality::Input)
                    {
                        problems.push(format!("{who}: dependency {n:?} is not an input"));
                    }
                }
            }
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn get(_: &(), _: usize) -> i32 {
        1
    }
    fn set(_: &mut (), _: usize, _: i32) {}

    const ITEMS: &[Item] = &[
        Item {
            name: "one",
            value: 1,
            description: "",
        },
        Item {
            name: "three",
            value: 3,
            description: "",
        },
    ];
    static CHOICE: Enumeration = Enumeration {
        name: "Choice",
        description: "",
        items: ITEMS,
    };

    fn row(name: &'static str, e: &'static Enumeration) -> Variable<()> {
        let access = Access::Integer {
            get,
            set: Some(set),
        };
        Variable::new(name, "", Causality::Parameter, Variability::Fixed, access).enumeration(e)
    }

    /// The bounds are the items' and a value between them that is no item is refused.
    #[test]
    fn an_enumeration_takes_only_its_items() {
        let v = row("choice", &CHOICE);
        assert_eq!((v.min, v.max), (Some(1.0), Some(3.0)));
        assert_eq!(v.type_name(), "Enumeration");
        assert!(v.check(1.0).is_ok() && v.check(3.0).is_ok());
        let e = v.check(2.0).unwrap_err();
        assert!(
            e.contains("none of the items of Choice (1 = one, 3 = three)"),
            "{e}"
        );
        assert!(v.check(4.0).unwrap_err().contains("above max = 3"));
    }

    #[test]
    fn a_bad_enumeration_is_reported() {
        static TWICE: Enumeration = Enumeration {
            name: "Choice",
            description: "",
            items: &[
                Item {
                    name: "a",
                    value: 1,
                    description: "",
                },
                Item {
                    name: "a",
                    value: 2,
                    description: "",
                },
            ],
        };
        let vars = [row("choice", &CHOICE), row("Choice", &TWICE)];
        let mut problems = Vec::new();
        check_enumeration(&vars, 0, &CHOICE, &mut problems);
        check_enumeration(&vars, 1, &TWICE, &mut problems);
        let text = problems.join("\n");
        assert!(
            text.contains("repeats the name or value of item \"a\""),
            "{text}"
        );
        assert!(text.contains("has the name of a variable"), "{text}");
        assert!(
            text.contains("two different enumerations are named"),
            "{text}"
        );
        assert_eq!(enumerations(&vars).len(), 1);
    }
}
