//! modelDescription.xml, generated from the same variable table the API serves.
//! Deterministic: no generationDateAndTime, fixed attribute order, XSD element order.

use std::fmt::Write;

use crate::model_exchange::{derivative_rows, state_rows};
use crate::state::CATEGORIES;
use crate::variables::{enumerations, validate, Access, Causality, Dependencies, Slave, Variable};

/// XML attribute/text escaping; control characters other than tab/LF/CR become spaces.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => {
                let _ = write!(out, "&#{};", ch as u32);
            }
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// A Real as xs:double: Rust's `{:?}`, the shortest string that reads back bit-identically.
pub fn real(x: f64) -> String {
    format!("{x:?}")
}

/// The `initial` attribute the XML gives a variable, if any.
pub fn initial(causality: Causality) -> Option<&'static str> {
    match causality {
        Causality::Parameter => Some("exact"),
        Causality::Input => None,
        Causality::Output | Causality::Local => Some("calculated"),
    }
}

/// The attributes every variable element has in both versions: description, causality,
/// variability and initial (returned, since it decides whether a start value follows).
pub fn roles<S>(x: &mut String, v: &Variable<S>) -> Option<&'static str> {
    if !v.description.is_empty() {
        let _ = write!(x, "\n      description=\"{}\"", escape(v.description));
    }
    let _ = write!(
        x,
        "\n      causality=\"{}\"\n      variability=\"{}\"",
        v.causality.as_str(),
        v.variability.as_str()
    );
    let init = initial(v.causality);
    if let Some(i) = init {
        let _ = write!(x, "\n      initial=\"{i}\"");
    }
    init
}

/// UnitDefinitions of `S`, alike in FMI 2.0 and 3.0.
pub fn unit_definitions<S: Slave>(x: &mut String) {
    if !S::UNITS.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in S::UNITS {
            let _ = write!(x, "    <Unit name=\"{}\">\n      <BaseUnit", escape(u.name));
            for (k, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
                if e != 0 {
                    let _ = write!(x, " {k}=\"{e}\"");
                }
            }
            x.push_str("/>\n    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }
}

/// The `min`, `max` and `start` attributes of an Integer row, each prefixed by `sep` (empty when
/// absent): its bounds as integers, rounded inward, and its start value.
pub fn integer_attributes<S>(v: &Variable<S>, start: Option<i32>, sep: &str) -> [String; 3] {
    let opt = |name: &str, x: Option<String>| {
        x.map_or_else(String::new, |x| format!("{sep}{name}=\"{x}\""))
    };
    [
        opt("min", v.min.map(|m| (m.ceil() as i32).to_string())),
        opt("max", v.max.map(|m| (m.floor() as i32).to_string())),
        opt("start", start.map(|s| s.to_string())),
    ]
}

/// TypeDefinitions: one `<outer name=...>` per enumeration of the table, holding its items,
/// inside `<inner>` if there is one (FMI 2.0: SimpleType / Enumeration; FMI 3.0:
/// EnumerationType).
pub fn type_definitions<S: Slave>(x: &mut String, outer: &str, inner: Option<&str>) {
    let types = enumerations(S::variables());
    if types.is_empty() {
        return;
    }
    let indent = if inner.is_some() {
        "        "
    } else {
        "      "
    };
    x.push_str("  <TypeDefinitions>\n");
    for e in types {
        let _ = write!(x, "    <{outer} name=\"{}\"", escape(e.name));
        if !e.description.is_empty() {
            let _ = write!(x, " description=\"{}\"", escape(e.description));
        }
        x.push_str(">\n");
        if let Some(inner) = inner {
            let _ = writeln!(x, "      <{inner}>");
        }
        for item in e.items {
            let _ = write!(
                x,
                "{indent}<Item name=\"{}\" value=\"{}\"",
                escape(item.name),
                item.value
            );
            if !item.description.is_empty() {
                let _ = write!(x, " description=\"{}\"", escape(item.description));
            }
            x.push_str("/>\n");
        }
        if let Some(inner) = inner {
            let _ = writeln!(x, "      </{inner}>");
        }
        let _ = writeln!(x, "    </{outer}>");
    }
    x.push_str("  </TypeDefinitions>\n");
}

/// LogCategories and DefaultExperiment of `S`, alike in FMI 2.0 and 3.0 but for the status names
/// in the categories' descriptions (`version`: "fmi2" or "fmi3").
pub fn categories_experiment<S: Slave>(x: &mut String, version: &str) {
    x.push_str("  <LogCategories>\n");
    for (name, description) in CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(&description.replace("fmi2", version))
        );
    }
    x.push_str("  </LogCategories>\n");
    let e = S::DEFAULT_EXPERIMENT;
    let _ = write!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\"",
        real(e.start),
        real(e.stop)
    );
    if let Some(t) = e.tolerance {
        let _ = write!(x, " tolerance=\"{}\"", real(t));
    }
    let _ = writeln!(x, " stepSize=\"{}\"/>", real(e.step));
}

/// The whole modelDescription.xml of `S`.
///
/// # Panics
/// If the variable table is inconsistent ([`validate`] fails); the message lists every
/// problem. [`crate::write_fmu`] reports the same as an `io::Error` instead.
pub fn model_description<S: Slave>() -> String {
    if let Err(e) = validate::<S>() {
        panic!("variable table of {} is invalid:\n{e}", S::MODEL_IDENTIFIER);
    }
    let vars = S::variables();
    let defaults = S::new();
    let mut x = String::new();
    let id = escape(S::MODEL_IDENTIFIER);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{id}\"\n  guid=\"{}\"",
        escape(S::GUID)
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
    let _ = write!(
        x,
        "\n  generationTool=\"srspm fmi2 {}\"\n  variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"{}\">\n",
        env!("CARGO_PKG_VERSION"),
        S::MODEL_EXCHANGE.map_or(0, |me| me.event_indicators)
    );
    if S::MODEL_EXCHANGE.is_some() {
        let _ = writeln!(
            x,
            "  <ModelExchange\n    modelIdentifier=\"{id}\"\n    needsExecutionTool=\"false\"\n    completedIntegratorStepNotNeeded=\"true\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"true\"/>"
        );
    }
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{id}\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"{}\"\n    maxOutputDerivativeOrder=\"{}\"\n    canRunAsynchronuously=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>",
        S::MAX_INPUT_DERIVATIVE_ORDER > 0,
        S::MAX_OUTPUT_DERIVATIVE_ORDER.max(0)
    );
    unit_definitions::<S>(&mut x);
    type_definitions::<S>(&mut x, "SimpleType", Some("Enumeration"));
    categories_experiment::<S>(&mut x, "fmi2");

    x.push_str("  <ModelVariables>\n");
    for (vr, v) in vars.iter().enumerate() {
        let _ = write!(
            x,
            "    <!-- index {} -->\n    <ScalarVariable\n      name=\"{}\"\n      valueReference=\"{vr}\"",
            vr + 1,
            escape(v.name)
        );
        let init = roles(&mut x, v);
        x.push_str(">\n      <");
        x.push_str(v.type_name());
        if let Some(e) = v.enumeration {
            let _ = write!(x, " declaredType=\"{}\"", escape(e.name));
        }
        let with_start = init != Some("calculated");
        match v.access {
            Access::Real { get, .. } => {
                if with_start {
                    let _ = write!(x, " start=\"{}\"", real(get(&defaults, v.index)));
                }
                if let Some(u) = v.unit {
                    let _ = write!(x, " unit=\"{}\"", escape(u));
                }
                if let Some(m) = v.min {
                    let _ = write!(x, " min=\"{}\"", real(m));
                }
                if let Some(m) = v.max {
                    let _ = write!(x, " max=\"{}\"", real(m));
                }
                if let Some(j) = v
                    .derivative
                    .and_then(|n| vars.iter().position(|o| o.name == n))
                {
                    let _ = write!(x, " derivative=\"{}\"", j + 1);
                }
            }
            Access::Integer { get, .. } => {
                let start = with_start.then(|| get(&defaults, v.index));
                let [min, max, start] = integer_attributes(v, start, " ");
                x.push_str(&(start + &min + &max));
            }
            Access::Boolean { get, .. } => {
                if with_start {
                    let _ = write!(x, " start=\"{}\"", get(&defaults, v.index));
                }
            }
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let states: Vec<usize> = if S::MODEL_EXCHANGE.is_some() {
        state_rows(vars).collect()
    } else {
        Vec::new()
    };
    let outputs: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for &i in &outputs {
            let _ = write!(x, "      <Unknown index=\"{}\"", i + 1);
            match vars[i].dependencies {
                Dependencies::All => {}
                Dependencies::None if states.is_empty() => x.push_str(" dependencies=\"\""),
                Dependencies::None | Dependencies::On(_) => {
                    let names = match vars[i].dependencies {
                        Dependencies::On(names) => names,
                        _ => &[],
                    };
                    // With Model Exchange the continuous states are knowns too: an output
                    // may depend on any of them.
                    let mut idx: Vec<usize> = names
                        .iter()
                        .filter_map(|n| vars.iter().position(|v| v.name == *n))
                        .chain(states.iter().copied())
                        .map(|j| j + 1)
                        .collect();
                    idx.sort_unstable();
                    idx.dedup();
                    let list: Vec<String> =
                        idx.iter().map(std::string::ToString::to_string).collect();
                    let kinds = vec!["dependent"; idx.len()];
                    let _ = write!(
                        x,
                        " dependencies=\"{}\" dependenciesKind=\"{}\"",
                        list.join(" "),
                        kinds.join(" ")
                    );
                }
            }
            x.push_str("/>\n");
        }
        x.push_str("    </Outputs>\n");
    }
    if S::MODEL_EXCHANGE.is_some() {
        x.push_str("    <Derivatives>\n");
        for i in derivative_rows(vars) {
            let _ = writeln!(x, "      <Unknown index=\"{}\"/>", i + 1);
        }
        x.push_str("    </Derivatives>\n");
    }
    // Exactly the outputs with initial="calculated" (all outputs here), in index order;
    // no dependencies attribute = depends on all knowns.
    let initial_unknowns: Vec<usize> = outputs
        .iter()
        .copied()
        .filter(|&i| initial(vars[i].causality) == Some("calculated"))
        .collect();
    if !initial_unknowns.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for i in initial_unknowns {
            let _ = writeln!(x, "      <Unknown index=\"{}\"/>", i + 1);
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}
