//! StewartPlatformLoop.ssp (SSP 1.0): the plant and the controller FMUs wired into the closed loop.
//! Its connectors, connections and experiment come from the two FMUs' tables and
//! DefaultExperiment. The OSP annotation gives libcosim its base step; other masters ignore it.
//! SSP 1.0 has no way to say that a connection interpolates or passes time derivatives (nor has the
//! OSP annotation: libcosim passes none); a master finds `canInterpolateInputs` and
//! `maxOutputDerivativeOrder` in the modelDescription.xml of each FMU under resources/.

use crate::{StewartPlatformController, StewartPlatformPlant};
use fmi2::model_description::{escape, real};
use fmi2::{Causality, Slave};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// The names that `from`'s outputs and `to`'s inputs share, in `from`'s table order: the wires
/// from `from` to `to`.
fn wires<A: Slave, B: Slave>() -> Vec<&'static str> {
    let inputs: Vec<_> = B::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name)
        .collect();
    A::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && inputs.contains(&v.name))
        .map(|v| v.name)
        .collect()
}

/// The two components and the connections, from the FMUs' tables: every plant output that is
/// a controller input (the measured pose and rate) and every controller output that is a plant
/// input (the forces). The experiment is the FMUs' DefaultExperiment.
pub fn system_structure() -> String {
    type Plant = StewartPlatformPlant;
    type Controller = StewartPlatformController;
    let connector = |name: &str, kind: &str| {
        format!(
            "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>\n",
            escape(name)
        )
    };
    let connection = |from: &str, to: &str, name: &str| {
        format!(
            "      <ssd:Connection startElement=\"{from}\" startConnector=\"{n}\" endElement=\"{to}\" endConnector=\"{n}\"/>\n",
            n = escape(name)
        )
    };
    let (forces, measured) = (wires::<Controller, Plant>(), wires::<Plant, Controller>());
    let mut plant = String::new();
    let mut controller = String::new();
    let mut connections = String::new();
    for name in &forces {
        plant += &connector(name, "input");
        controller += &connector(name, "output");
        connections += &connection("controller", "plant", name);
    }
    for name in &measured {
        plant += &connector(name, "output");
        controller += &connector(name, "input");
        connections += &connection("plant", "controller", name);
    }
    let e = Plant::DEFAULT_EXPERIMENT;
    assert_eq!(
        e,
        Controller::DEFAULT_EXPERIMENT,
        "the two FMUs share one DefaultExperiment"
    );
    let (start, stop, step) = (real(e.start), real(e.stop), real(e.step));
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="StewartPlatformLoop"
  generationTool="srspm package-fmus">
  <ssd:System name="StewartPlatformLoop" description="StewartPlatformPlant driven by StewartPlatformController on the half-way path">
    <ssd:Elements>
      <ssd:Component name="plant" type="application/x-fmu-sharedlibrary" source="resources/{plant_id}.fmu">
        <ssd:Connectors>
{plant}        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="controller" type="application/x-fmu-sharedlibrary" source="resources/{controller_id}.fmu">
        <ssd:Connectors>
{controller}        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="{start}" stopTime="{stop}">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step}"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#,
        plant_id = Plant::MODEL_IDENTIFIER,
        controller_id = Controller::MODEL_IDENTIFIER,
    )
}

/// Writes `out_dir/StewartPlatformLoop.ssp` holding SystemStructure.ssd and the two FMUs under resources/.
pub fn write_ssp(plant_fmu: &Path, controller_fmu: &Path, out_dir: &Path) -> io::Result<PathBuf> {
    let path = out_dir.join("StewartPlatformLoop.ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path)?);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    zip.start_file("SystemStructure.ssd", options)
        .map_err(io::Error::other)?;
    zip.write_all(system_structure().as_bytes())?;
    for fmu in [plant_fmu, controller_fmu] {
        let name = fmu
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("component.fmu");
        zip.start_file(
            format!("resources/{name}"),
            options.compression_method(zip::CompressionMethod::Stored),
        )
        .map_err(io::Error::other)?;
        zip.write_all(&std::fs::read(fmu)?)?;
    }
    zip.finish().map_err(io::Error::other)?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every input of both FMUs but the external target and wrench (left at their defaults: a
    /// model of the user's own feeds them) is fed by an output of the other of the same name, and
    /// every connection joins a declared output to a declared input.
    #[test]
    fn every_input_is_wired_from_the_other_fmus_table() {
        let ssd = system_structure();
        for (element, inputs) in [
            ("plant", inputs::<StewartPlatformPlant>()),
            ("controller", inputs::<StewartPlatformController>()),
        ] {
            assert!(!inputs.is_empty());
            for name in inputs {
                let end = format!("endElement=\"{element}\" endConnector=\"{}\"", escape(name));
                assert_eq!(
                    ssd.matches(&end).count(),
                    1,
                    "{element}.{name} is not wired once"
                );
            }
        }
        let e = StewartPlatformPlant::DEFAULT_EXPERIMENT;
        assert!(ssd.contains(&format!("stopTime=\"{}\"", real(e.stop))));
        assert!(ssd.contains(&format!("baseStepSize=\"{}\"", real(e.step))));
    }

    fn inputs<S: Slave>() -> Vec<&'static str> {
        S::variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name)
            .filter(|n| !n.starts_with("target") && !n.starts_with("payload."))
            .collect()
    }
}
