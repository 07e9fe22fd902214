//! StewartPlatformLoop.ssp (SSP 1.0): the plant and the controller FMUs wired into the closed loop.
//! The OSP annotation gives libcosim its base step (1 ms); other masters ignore it.

use std::io::{self, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// The two components and the connections: the measured pose and rate to the controller, its forces back.
pub fn system_structure() -> String {
    let pose = ["x", "y", "z", "c1", "c2", "c3"];
    let connector = |name: String, kind: &str| {
        format!("          <ssd:Connector name=\"{name}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>\n")
    };
    let mut plant = String::new();
    let mut controller = String::new();
    let mut connections = String::new();
    for i in 1..=6 {
        plant += &connector(format!("force[{i}]"), "input");
        controller += &connector(format!("force[{i}]"), "output");
        connections += &format!(
            "      <ssd:Connection startElement=\"controller\" startConnector=\"force[{i}]\" endElement=\"plant\" endConnector=\"force[{i}]\"/>\n"
        );
    }
    for prefix in ["pose", "pose_rate"] {
        for c in pose {
            plant += &connector(format!("{prefix}.{c}"), "output");
            controller += &connector(format!("{prefix}.{c}"), "input");
            connections += &format!(
                "      <ssd:Connection startElement=\"plant\" startConnector=\"{prefix}.{c}\" endElement=\"controller\" endConnector=\"{prefix}.{c}\"/>\n"
            );
        }
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="StewartPlatformLoop"
  generationTool="srspm package-fmus">
  <ssd:System name="StewartPlatformLoop" description="StewartPlatformPlant driven by StewartPlatformController on the half-way path">
    <ssd:Elements>
      <ssd:Component name="plant" type="application/x-fmu-sharedlibrary" source="resources/StewartPlatformPlant.fmu">
        <ssd:Connectors>
{plant}        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="controller" type="application/x-fmu-sharedlibrary" source="resources/StewartPlatformController.fmu">
        <ssd:Connectors>
{controller}        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.001"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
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
