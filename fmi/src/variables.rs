//! What a model provides: the `Slave` trait, its variable table, units and default experiment.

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

/// How the layer reads and writes one value of model `S`. `set: None` = not settable.
pub enum Access<S> {
    Real {
        get: fn(&S) -> f64,
        set: Option<fn(&mut S, f64)>,
    },
    Integer {
        get: fn(&S) -> i32,
        set: Option<fn(&mut S, i32)>,
    },
    Boolean {
        get: fn(&S) -> bool,
        set: Option<fn(&mut S, bool)>,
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

/// One row of the variable table. Its value reference is its index in `Slave::variables()`.
pub struct Variable<S: 'static> {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// Real only; must be declared in `Slave::UNITS`.
    pub unit: Option<&'static str>,
    /// Checked by the layer on every set (Real and Integer); the error names the variable.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub access: Access<S>,
    /// Ignored unless `causality` is `Output`.
    pub dependencies: Dependencies,
}

impl<S: 'static> Variable<S> {
    /// A row with no unit, no bounds and `Dependencies::All`; refine with the builders below.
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
            access,
            dependencies: Dependencies::All,
        }
    }
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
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
    pub const fn depends_on(mut self, dependencies: Dependencies) -> Self {
        self.dependencies = dependencies;
        self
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

/// Messages from the model to the master's logger. `warning` makes the call return
/// fmi2Warning (unless it fails anyway).
pub trait Log {
    fn warning(&mut self, msg: &str);
    fn info(&mut self, msg: &str);
}

/// A co-simulation slave: the model's equations behind the generic layer.
pub trait Slave: Clone + Send + Sized + 'static {
    /// Also the file name of the shared library inside the FMU (`<id>.so`).
    const MODEL_IDENTIFIER: &'static str;
    /// E.g. `"{8c4e810f-3df3-4a00-8276-176fa3c9f003}"`, checked at fmi2Instantiate.
    const GUID: &'static str;
    const DESCRIPTION: &'static str;
    const DEFAULT_EXPERIMENT: Experiment;
    /// Every unit a variable names must be here.
    const UNITS: &'static [Unit];

    /// Value reference = index in this slice, for every type.
    fn variables() -> &'static [Variable<Self>];
    /// Defaults; start values in the XML are read from the getters on `new()`.
    fn new() -> Self;
    /// Called by fmi2ExitInitializationMode; `Err(msg)` gives fmi2Error (msg names the
    /// parameter). `tolerance` is the one of fmi2SetupExperiment if it was defined.
    fn exit_initialization(
        &mut self,
        start_time: f64,
        tolerance: Option<f64>,
        log: &mut dyn Log,
    ) -> Result<(), String>;
    /// Advance from `t` to `t + h`. On `Err`, the outputs the master may still read are
    /// whatever `self` holds then; a model that can should leave itself at time `t`.
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), StepError>;
    /// Opaque payload of fmi2SerializeFMUstate; `deserialize` must restore a value that
    /// continues bit-identically.
    fn serialize(&self, out: &mut Vec<u8>);
    fn deserialize(bytes: &[u8]) -> Result<Self, String>;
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
                problems.push(format!("{who}: a parameter must be fixed or tunable"))
            }
            (Causality::Input | Causality::Output, Variability::Fixed | Variability::Tunable) => {
                problems.push(format!(
                    "{who}: an input or output cannot be fixed or tunable"
                ))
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
        if settable {
            let start = match v.access {
                Access::Real { get, .. } => get(&defaults),
                Access::Integer { get, .. } => f64::from(get(&defaults)),
                Access::Boolean { .. } => 0.0,
            };
            if !start.is_finite() {
                problems.push(format!("{who}: start value {start} is not finite"));
            } else if v.min.is_some_and(|lo| start < lo) || v.max.is_some_and(|hi| start > hi) {
                problems.push(format!("{who}: start value {start} outside [min, max]"));
            }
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
