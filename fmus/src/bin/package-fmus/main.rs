//! Packages every FMU of the project and the SSP that wires the plant and the controller:
//!
//! `package-fmus --out <dir> --linux64 <dir> [--win64 <dir>] [--update <modelDescription dir>]
//! [--c-header <file>]`
//!
//! `--linux64` / `--win64` name the folders holding the built `lib<crate>.so` / `<crate>.dll`.
//! Every FMU also gets `documentation/licenses/` and the reference results of its
//! DefaultExperiment (`extra/org.fmi-standard.fmi-ls-ref/`); `--c-header` writes the C harness's
//! header of StewartPlatform's names, value references and GUID.

mod extras;
mod licenses;

use fmi2::package::{write_fmu_with, Platform};
use fmi2::Slave;
use srspm_fmus::documentation::index_html;
use srspm_fmus::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const LS_REF: &str = "extra/org.fmi-standard.fmi-ls-ref";

struct Args {
    out: PathBuf,
    /// `(platform, folder of the built libraries, Rust target triple)`
    binaries: Vec<(Platform, PathBuf, &'static str)>,
    update: Option<PathBuf>,
    c_header: Option<PathBuf>,
}

fn parse(mut args: impl Iterator<Item = String>) -> Result<Args, String> {
    let mut a = Args {
        out: PathBuf::new(),
        binaries: Vec::new(),
        update: None,
        c_header: None,
    };
    while let Some(flag) = args.next() {
        let value = args
            .next()
            .map(PathBuf::from)
            .ok_or_else(|| format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--out" => a.out = value,
            "--linux64" => a
                .binaries
                .push((Platform::Linux64, value, "x86_64-unknown-linux-gnu")),
            "--win64" => a
                .binaries
                .push((Platform::Win64, value, "x86_64-pc-windows-gnu")),
            "--update" => a.update = Some(value),
            "--c-header" => a.c_header = Some(value),
            _ => return Err(format!("unknown argument {flag:?}")),
        }
    }
    if a.out.as_os_str().is_empty() || a.binaries.is_empty() {
        return Err("--out and at least one of --linux64, --win64 are required".into());
    }
    Ok(a)
}

/// Writes `<id>.fmu` from the crate's libraries, and refreshes modelDescription/<id>.xml if asked.
fn package<S: Slave>(a: &Args, crate_name: &str, intro: &str) -> Result<PathBuf, String> {
    let id = S::MODEL_IDENTIFIER;
    let stem = crate_name.replace('-', "_");
    let libs: Vec<(Platform, PathBuf)> = (a.binaries.iter())
        .map(|(p, dir, _)| {
            let file = match p {
                Platform::Win64 => format!("{stem}.dll"),
                _ => format!("lib{stem}.{}", p.extension()),
            };
            (*p, dir.join(file))
        })
        .collect();
    let libs: Vec<(Platform, &Path)> = libs.iter().map(|(p, f)| (*p, f.as_path())).collect();
    let targets: Vec<&str> = a.binaries.iter().map(|(_, _, t)| *t).collect();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = vec![(
        "documentation/index.html".to_string(),
        index_html::<S>(intro).into_bytes(),
    )];
    for (name, text) in licenses::license_files_for(crate_name, &targets, &repo)? {
        files.push((format!("documentation/licenses/{name}"), text));
    }
    let csv = extras::reference_csv::<S>().map_err(|e| format!("{id}: reference run: {e}"))?;
    files.push((
        format!("{LS_REF}/fmi-ls-manifest.xml"),
        extras::ls_ref_manifest::<S>().into_bytes(),
    ));
    files.push((
        format!("{LS_REF}/{}", extras::reference_csv_name::<S>()),
        csv.into_bytes(),
    ));
    let path = write_fmu_with::<S>(&libs, &a.out, &files).map_err(|e| format!("{id}: {e}"))?;
    println!("wrote {}", path.display());
    if let Some(dir) = &a.update {
        let xml = dir.join(format!("{id}.xml"));
        std::fs::write(&xml, fmi2::model_description::<S>())
            .map_err(|e| format!("{}: {e}", xml.display()))?;
        println!("wrote {}", xml.display());
    }
    Ok(path)
}

fn run(a: &Args) -> Result<(), String> {
    package::<StewartPlatform>(
        a,
        "stewart-platform-fmu",
        include_str!("../../stewart_platform.html"),
    )?;
    let plant = package::<StewartPlatformPlant>(
        a,
        "stewart-platform-plant-fmu",
        include_str!("../../plant.html"),
    )?;
    let controller = package::<StewartPlatformController>(
        a,
        "stewart-platform-controller-fmu",
        include_str!("../../controller.html"),
    )?;
    let ssp =
        srspm_fmus::ssp::write_ssp(&plant, &controller, &a.out).map_err(|e| format!("ssp: {e}"))?;
    println!("wrote {}", ssp.display());
    if let Some(h) = &a.c_header {
        if let Some(dir) = h.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(h, extras::c_header::<StewartPlatform>("SP"))
            .map_err(|e| format!("{}: {e}", h.display()))?;
        println!("wrote {}", h.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let result = parse(std::env::args().skip(1)).and_then(|a| run(&a));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-fmus: {e}");
            ExitCode::FAILURE
        }
    }
}
