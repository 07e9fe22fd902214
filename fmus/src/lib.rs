//! The binding between the SRSPM model (`srspm`) and the generic FMI layer (`fmi2`).
//!
//! Each FMU is one type implementing `fmi2::Slave` with one variable table: that table is the single
//! source of value references, start values (read back from the defaults), units and modelDescription.xml.
//!
//! ```
//! use srspm_fmus::{StewartPlatform, StewartPlatformController};
//!
//! let xml = fmi2::model_description::<StewartPlatform>(); // modelDescription/StewartPlatform.xml
//! assert!(xml.contains("<ModelExchange") && xml.contains("<CoSimulation"));
//! assert!(xml.contains(r#"name="control.kp""#));
//! let page = srspm_fmus::documentation::index_html::<StewartPlatformController>("");
//! assert!(page.contains("Co-Simulation only"));
//! ```

pub mod controller;
pub mod coupling;
pub mod documentation;
pub mod exchange;
pub mod interpolation;
pub mod loads;
pub mod names;
pub mod plant;
pub mod rows;
pub mod ssp;
pub mod stewart_platform;

pub use controller::StewartPlatformController;
pub use plant::StewartPlatformPlant;
pub use stewart_platform::StewartPlatform;

use fmi2::{Experiment, Unit};

/// modelDescription.xml's `version`, `author` and `license`: this crate's.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
pub const AUTHOR: &str = env!("CARGO_PKG_AUTHORS");
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");

/// Every FMU's DefaultExperiment: 0 to 1 s in steps of 1 ms.
pub const DEFAULT_EXPERIMENT: Experiment = Experiment {
    start: 0.0,
    stop: 1.0,
    step: 1e-3,
    tolerance: None,
};

/// The SI units the tables use.
pub const UNITS: &[Unit] = &[
    unit("m", 0, 1, 0, 0),
    unit("rad", 0, 0, 0, 1),
    unit("s", 0, 0, 1, 0),
    unit("kg", 1, 0, 0, 0),
    unit("kg.m2", 1, 2, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    unit("N", 1, 1, -2, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("1/s", 0, 0, -1, 0),
    unit("1/s2", 0, 0, -2, 0),
    unit("rad/s", 0, 0, -1, 1),
    unit("rad/s2", 0, 0, -2, 1),
];

const fn unit(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Unit {
    Unit {
        name,
        kg,
        m,
        s,
        rad,
    }
}

/// Plain little-endian f64 records, for `Slave::serialize`.
/// Every input of `s` as "name = value, …", for a message about what the model was given.
pub fn inputs_text<S: 'static>(table: &[fmi2::Variable<S>], s: &S) -> String {
    let inputs: Vec<String> = table
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Input)
        .map(|v| format!("{} = {}", v.name, fmi2::Num(v.value(s))))
        .collect();
    inputs.join(", ")
}

/// `Ok` if every Real output of `s` is finite, else the first that is not, named.
pub fn finite_outputs<S: 'static>(table: &[fmi2::Variable<S>], s: &S) -> Result<(), String> {
    let real = |v: &&fmi2::Variable<S>| {
        v.causality == fmi2::Causality::Output && matches!(v.access, fmi2::Access::Real { .. })
    };
    match table.iter().filter(real).find(|v| !v.value(s).is_finite()) {
        Some(v) => Err(format!(
            "{} is {} at this state: the inputs overflow the model",
            v.name,
            fmi2::Num(v.value(s))
        )),
        None => Ok(()),
    }
}

pub fn put_f64s(out: &mut Vec<u8>, values: impl IntoIterator<Item = f64>) {
    for v in values {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

/// The inverse of `put_f64s`.
pub fn get_f64s(bytes: &[u8]) -> Result<Vec<f64>, String> {
    if !bytes.len().is_multiple_of(8) {
        return Err(format!(
            "a state of {} bytes is not a whole number of f64 records",
            bytes.len()
        ));
    }
    Ok(bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed modelDescription/ (FMI 2.0) and modelDescription/fmi3/ (FMI 3.0) are what
    /// the code generates (refresh: scripts/build-fmu).
    #[test]
    fn committed_model_descriptions_match_the_tables() {
        for (file, committed, generated) in [
            (
                "StewartPlatform.xml",
                include_str!("../../modelDescription/StewartPlatform.xml"),
                fmi2::model_description::<StewartPlatform>(),
            ),
            (
                "StewartPlatformPlant.xml",
                include_str!("../../modelDescription/StewartPlatformPlant.xml"),
                fmi2::model_description::<StewartPlatformPlant>(),
            ),
            (
                "StewartPlatformController.xml",
                include_str!("../../modelDescription/StewartPlatformController.xml"),
                fmi2::model_description::<StewartPlatformController>(),
            ),
            (
                "fmi3/StewartPlatform.xml",
                include_str!("../../modelDescription/fmi3/StewartPlatform.xml"),
                fmi3::model_description::<StewartPlatform>(),
            ),
            (
                "fmi3/StewartPlatformPlant.xml",
                include_str!("../../modelDescription/fmi3/StewartPlatformPlant.xml"),
                fmi3::model_description::<StewartPlatformPlant>(),
            ),
            (
                "fmi3/StewartPlatformController.xml",
                include_str!("../../modelDescription/fmi3/StewartPlatformController.xml"),
                fmi3::model_description::<StewartPlatformController>(),
            ),
        ] {
            assert!(
                committed == generated,
                "modelDescription/{file} is stale: run scripts/build-fmu"
            );
        }
    }

    #[test]
    fn the_tables_are_valid() {
        fmi2::validate::<StewartPlatform>().unwrap();
        fmi2::validate::<StewartPlatformPlant>().unwrap();
        fmi2::validate::<StewartPlatformController>().unwrap();
    }
}
