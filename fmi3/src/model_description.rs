//! modelDescription.xml per the FMI 3.0 schema (fmi3ModelDescription.xsd), from the same
//! variable table as FMI 2.0's. Deterministic: no generationDateAndTime, fixed attribute order,
//! the schema's element order. Value references are the table's (row index), then `time` and
//! the event indicators ([`crate::api::Extra`]).

use std::fmt::Write;

use fmi2::model_description::{
    categories_experiment, escape, initial, integer_attributes, real, roles, type_definitions,
    unit_definitions,
};
use fmi2::model_exchange::{derivative_rows, state_rows};
use fmi2::variables::{validate, Access, Causality, Dependencies, Slave, Variable};

use crate::api::{indicator_count, time_vr, token};

/// The FMI 3.0 element of a row: Int32 for an Integer, Enumeration for one that declares a type
/// (accessed through fmi3Get/SetInt64).
pub fn element<S>(v: &Variable<S>) -> &'static str {
    match (&v.access, v.enumeration) {
        (Access::Real { .. }, _) => "Float64",
        (Access::Integer { .. }, None) => "Int32",
        (Access::Integer { .. }, Some(_)) => "Enumeration",
        (Access::Boolean { .. }, _) => "Boolean",
    }
}

fn join(vrs: &[usize]) -> String {
    let list: Vec<String> = vrs.iter().map(ToString::to_string).collect();
    list.join(" ")
}

/// The `<ModelExchange>` and `<CoSimulation>` elements.
fn interfaces<S: Slave>(x: &mut String) {
    let id = escape(S::MODEL_IDENTIFIER);
    let common = "needsExecutionTool=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    canSerializeFMUState=\"true\"";
    if S::MODEL_EXCHANGE.is_some() {
        let _ = writeln!(
            x,
            "  <ModelExchange\n    modelIdentifier=\"{id}\"\n    {common}\n    providesDirectionalDerivatives=\"true\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    needsCompletedIntegratorStep=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>"
        );
    }
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{id}\"\n    {common}\n    providesDirectionalDerivatives=\"false\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"{}\"\n    providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>",
        S::MAX_OUTPUT_DERIVATIVE_ORDER.max(0)
    );
}

/// ModelVariables: one element per row, then `time` and the event indicators.
fn variables<S: Slave>(x: &mut String) {
    let vars = S::variables();
    let defaults = S::new();
    x.push_str("  <ModelVariables>\n");
    for (vr, v) in vars.iter().enumerate() {
        let ty = element(v);
        let _ = write!(
            x,
            "    <{ty}\n      name=\"{}\"\n      valueReference=\"{vr}\"",
            escape(v.name)
        );
        if let Some(e) = v.enumeration {
            let _ = write!(x, "\n      declaredType=\"{}\"", escape(e.name));
        }
        let init = roles(x, v);
        let with_start = init != Some("calculated");
        match v.access {
            Access::Real { get, .. } => {
                if let Some(u) = v.unit {
                    let _ = write!(x, "\n      unit=\"{}\"", escape(u));
                }
                if let Some(m) = v.min {
                    let _ = write!(x, "\n      min=\"{}\"", real(m));
                }
                if let Some(m) = v.max {
                    let _ = write!(x, "\n      max=\"{}\"", real(m));
                }
                if with_start {
                    let _ = write!(x, "\n      start=\"{}\"", real(get(&defaults, v.index)));
                }
                if let Some(j) = v
                    .derivative
                    .filter(|_| S::MODEL_EXCHANGE.is_some())
                    .and_then(|n| vars.iter().position(|o| o.name == n))
                {
                    let _ = write!(x, "\n      derivative=\"{j}\"");
                }
            }
            Access::Integer { get, .. } => {
                let start = with_start.then(|| get(&defaults, v.index));
                let [min, max, start] = integer_attributes(v, start, "\n      ");
                x.push_str(&(min + &max + &start));
            }
            Access::Boolean { get, .. } => {
                if with_start {
                    let _ = write!(x, "\n      start=\"{}\"", get(&defaults, v.index));
                }
            }
        }
        x.push_str("/>\n");
    }
    let t = time_vr::<S>();
    let _ = writeln!(
        x,
        "    <Float64\n      name=\"time\"\n      valueReference=\"{t}\"\n      description=\"Simulation time\"\n      causality=\"independent\"\n      variability=\"continuous\"\n      unit=\"s\"/>"
    );
    for k in 0..indicator_count::<S>() {
        let _ = writeln!(
            x,
            "    <Float64\n      name=\"eventIndicator[{}]\"\n      valueReference=\"{}\"\n      description=\"Event indicator {}: a state event where it changes sign (Model Exchange)\"\n      causality=\"local\"\n      variability=\"continuous\"\n      initial=\"calculated\"/>",
            k + 1,
            t as usize + 1 + k,
            k + 1
        );
    }
    x.push_str("  </ModelVariables>\n");
}

/// ModelStructure: Output, ContinuousStateDerivative, InitialUnknown, EventIndicator.
fn structure<S: Slave>(x: &mut String) {
    let vars = S::variables();
    let me = S::MODEL_EXCHANGE.is_some();
    let states: Vec<usize> = if me {
        state_rows(vars).collect()
    } else {
        Vec::new()
    };
    let derivatives: Vec<usize> = if me {
        derivative_rows(vars).collect()
    } else {
        Vec::new()
    };
    let outputs: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .collect();
    x.push_str("  <ModelStructure>\n");
    for &i in &outputs {
        let _ = write!(x, "    <Output valueReference=\"{i}\"");
        match vars[i].dependencies {
            Dependencies::All => {}
            Dependencies::None if states.is_empty() => x.push_str(" dependencies=\"\""),
            Dependencies::None | Dependencies::On(_) => {
                let names = match vars[i].dependencies {
                    Dependencies::On(names) => names,
                    _ => &[],
                };
                // With Model Exchange the continuous states are knowns too.
                let mut vrs: Vec<usize> = names
                    .iter()
                    .filter_map(|n| vars.iter().position(|v| v.name == *n))
                    .chain(states.iter().copied())
                    .collect();
                vrs.sort_unstable();
                vrs.dedup();
                let kinds = vec!["dependent"; vrs.len()];
                let _ = write!(
                    x,
                    " dependencies=\"{}\" dependenciesKind=\"{}\"",
                    join(&vrs),
                    kinds.join(" ")
                );
            }
        }
        x.push_str("/>\n");
    }
    for &i in &derivatives {
        let _ = writeln!(x, "    <ContinuousStateDerivative valueReference=\"{i}\"/>");
    }
    // The outputs with initial="calculated", and with Model Exchange the states and their
    // derivatives that are calculated, in value-reference order.
    let mut initial_unknowns: Vec<usize> = outputs
        .iter()
        .chain(&states)
        .chain(&derivatives)
        .copied()
        .filter(|&i| initial(vars[i].causality) == Some("calculated"))
        .collect();
    initial_unknowns.sort_unstable();
    initial_unknowns.dedup();
    for i in initial_unknowns {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{i}\"/>");
    }
    let t = time_vr::<S>() as usize;
    for k in 0..indicator_count::<S>() {
        let _ = writeln!(x, "    <EventIndicator valueReference=\"{}\"/>", t + 1 + k);
    }
    x.push_str("  </ModelStructure>\n");
}

/// The whole FMI 3.0 modelDescription.xml of `S`.
///
/// # Panics
/// If the variable table is inconsistent (`fmi2::validate` fails).
pub fn model_description<S: Slave>() -> String {
    if let Err(e) = validate::<S>() {
        panic!("variable table of {} is invalid:\n{e}", S::MODEL_IDENTIFIER);
    }
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{}\"\n  instantiationToken=\"{}\"",
        escape(S::MODEL_IDENTIFIER),
        escape(token::<S>())
    );
    for (attribute, value) in [
        ("description", S::DESCRIPTION),
        ("author", S::AUTHOR),
        ("version", S::VERSION),
        ("license", S::LICENSE),
    ] {
        if !value.is_empty() {
            let _ = write!(x, "\n  {attribute}=\"{}\"", escape(value));
        }
    }
    let _ = writeln!(
        x,
        "\n  generationTool=\"srspm fmi3 {}\"\n  variableNamingConvention=\"structured\">",
        env!("CARGO_PKG_VERSION")
    );
    interfaces::<S>(&mut x);
    unit_definitions::<S>(&mut x);
    type_definitions::<S>(&mut x, "EnumerationType", None);
    categories_experiment::<S>(&mut x, "fmi3");
    variables::<S>(&mut x);
    structure::<S>(&mut x);
    x.push_str("</fmiModelDescription>\n");
    x
}
