//! Packages every FMU of the project and the SSP that wires the plant and the controller:
//! `package-fmus <dir of the built .so files> <out dir> [--update <modelDescription dir>]`.

use fmi2::Slave;
use srspm_fmus::documentation::index_html;
use srspm_fmus::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Writes `<id>.fmu` from `lib<crate>.so`, and refreshes modelDescription/<id>.xml if asked.
fn package<S: Slave>(
    lib_dir: &Path,
    crate_name: &str,
    intro: &str,
    out: &Path,
    update: Option<&Path>,
) -> Result<PathBuf, String> {
    let lib = lib_dir.join(format!("lib{}.so", crate_name.replace('-', "_")));
    let html = index_html::<S>(intro);
    let path = fmi2::write_fmu::<S>(&lib, out, &[("index.html", html.as_bytes())])
        .map_err(|e| format!("{}: {e}", S::MODEL_IDENTIFIER))?;
    println!("wrote {}", path.display());
    if let Some(dir) = update {
        let xml = dir.join(format!("{}.xml", S::MODEL_IDENTIFIER));
        std::fs::write(&xml, fmi2::model_description::<S>())
            .map_err(|e| format!("{}: {e}", xml.display()))?;
        println!("wrote {}", xml.display());
    }
    Ok(path)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(lib_dir), Some(out_dir)) = (args.first(), args.get(1)) else {
        eprintln!("usage: package-fmus <dir of the built .so files> <out dir> [--update <modelDescription dir>]");
        return ExitCode::from(2);
    };
    let update = match args.get(2).map(String::as_str) {
        Some("--update") => args.get(3).map(PathBuf::from),
        _ => None,
    };
    let (lib, out, update) = (Path::new(lib_dir), Path::new(out_dir), update.as_deref());
    let run = || -> Result<(), String> {
        package::<StewartPlatform>(
            lib,
            "stewart-platform-fmu",
            include_str!("../stewart_platform.html"),
            out,
            update,
        )?;
        let plant = package::<StewartPlatformPlant>(
            lib,
            "stewart-platform-plant-fmu",
            include_str!("../plant.html"),
            out,
            update,
        )?;
        let controller = package::<StewartPlatformController>(
            lib,
            "stewart-platform-controller-fmu",
            include_str!("../controller.html"),
            out,
            update,
        )?;
        let ssp = srspm_fmus::ssp::write_ssp(&plant, &controller, out)
            .map_err(|e| format!("ssp: {e}"))?;
        println!("wrote {}", ssp.display());
        Ok(())
    };
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}
