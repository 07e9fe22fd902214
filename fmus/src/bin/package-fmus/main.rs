//! Packages every FMU of the project and the SSP that wires the plant and the controller
//! (`package-fmus --help` prints the usage). `scripts/build-fmu` runs it.
//!
//! The FMI 3.0 folders (`--x86_64-linux` …) hold the `*-fmi3` crates' libraries: with any of
//! them, the same FMUs are also written as FMI 3.0 to `<out>/fmi3/` (and `--update` refreshes
//! `<modelDescription dir>/fmi3/<id>.xml`).
//! Every FMU also gets `documentation/licenses/` and the reference results of its
//! DefaultExperiment (`extra/org.fmi-standard.fmi-ls-ref/`); `--c-header` writes the C harness's
//! header of StewartPlatform's names, value references and GUID.

mod extras;
mod licenses;

use fmi2::package::{write_fmu_with, Platform};
use fmi2::Slave;
use fmi3::package::Platform as Platform3;
use srspm_fmus::documentation::index_html;
use srspm_fmus::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const LS_REF: &str = "extra/org.fmi-standard.fmi-ls-ref";

const USAGE: &str = "\
usage: package-fmus --out DIR (--linux64 DIR | --win64 DIR)... [OPTIONS]

Writes StewartPlatform.fmu, StewartPlatformPlant.fmu, StewartPlatformController.fmu and
StewartPlatformLoop.ssp to --out from the libraries already built (scripts/build-fmu builds
them and runs this).

  --out DIR             where the .fmu and .ssp files go (FMI 3.0's in DIR/fmi3/)
  --linux64 DIR         the folder of the FMI 2.0 crates' lib<crate>.so (x86_64-unknown-linux-gnu)
  --win64 DIR           the folder of their <crate>.dll (x86_64-pc-windows-gnu)
  --x86_64-linux DIR    the FMI 3.0 crates' libraries, per platform; with any of these the
  --x86_64-windows DIR  FMUs are also written as FMI 3.0
  --aarch64-linux DIR
  --x86_64-darwin DIR
  --aarch64-darwin DIR
  --darwin64-x86_64 DIR the FMI 2.0 crates' lib<crate>.dylib of one architecture: the slices of
  --darwin64-aarch64 DIR  the one universal binaries/darwin64/<id>.dylib
  --update DIR          refresh DIR/<id>.xml (and DIR/fmi3/<id>.xml) from the tables
  --c-header FILE       write the C harness's header of StewartPlatform's names and GUID
  -h, --help            print this and exit

Exit status: 0 written, 1 packaging failed, 2 bad arguments.";

struct Args {
    out: PathBuf,
    /// `(platform, folder of the built libraries, Rust target triple)`
    binaries: Vec<(Platform, PathBuf, &'static str)>,
    /// The same for the FMI 3.0 libraries.
    binaries3: Vec<(Platform3, PathBuf, &'static str)>,
    update: Option<PathBuf>,
    c_header: Option<PathBuf>,
}

/// What an option does with its value.
type Set = fn(&mut Args, PathBuf);

/// Every option (each takes a value) and what it sets.
const OPTIONS: [(&str, Set); 12] = [
    ("--out", |a, v| a.out = v),
    ("--linux64", |a, v| {
        a.binaries
            .push((Platform::Linux64, v, "x86_64-unknown-linux-gnu"));
    }),
    ("--win64", |a, v| {
        a.binaries
            .push((Platform::Win64, v, "x86_64-pc-windows-gnu"));
    }),
    ("--x86_64-linux", |a, v| {
        a.binaries3
            .push((Platform3::X86_64Linux, v, "x86_64-unknown-linux-gnu"));
    }),
    ("--x86_64-windows", |a, v| {
        a.binaries3
            .push((Platform3::X86_64Windows, v, "x86_64-pc-windows-gnu"));
    }),
    ("--aarch64-linux", |a, v| {
        a.binaries3
            .push((Platform3::Aarch64Linux, v, "aarch64-unknown-linux-gnu"));
    }),
    ("--darwin64-x86_64", |a, v| {
        a.binaries
            .push((Platform::Darwin64, v, "x86_64-apple-darwin"));
    }),
    ("--darwin64-aarch64", |a, v| {
        a.binaries
            .push((Platform::Darwin64, v, "aarch64-apple-darwin"));
    }),
    ("--x86_64-darwin", |a, v| {
        a.binaries3
            .push((Platform3::X86_64Darwin, v, "x86_64-apple-darwin"));
    }),
    ("--aarch64-darwin", |a, v| {
        a.binaries3
            .push((Platform3::Aarch64Darwin, v, "aarch64-apple-darwin"));
    }),
    ("--update", |a, v| a.update = Some(v)),
    ("--c-header", |a, v| a.c_header = Some(v)),
];

/// `Err` names the argument that is wrong.
fn parse(args: &[String]) -> Result<Args, String> {
    let mut args = args.iter();
    let mut a = Args {
        out: PathBuf::new(),
        binaries: Vec::new(),
        binaries3: Vec::new(),
        update: None,
        c_header: None,
    };
    while let Some(flag) = args.next() {
        let Some((_, set)) = OPTIONS.iter().find(|(name, _)| name == flag) else {
            let names: Vec<&str> = OPTIONS.iter().map(|(name, _)| *name).collect();
            return Err(format!(
                "unknown argument {flag}: {}, --help",
                names.join(", ")
            ));
        };
        let value = (args.next())
            .filter(|v| !v.starts_with("--"))
            .ok_or_else(|| format!("{flag} needs a value"))?;
        set(&mut a, PathBuf::from(value));
    }
    if a.out.as_os_str().is_empty() || a.binaries.is_empty() {
        return Err("--out and at least one of --linux64, --win64 are required".into());
    }
    Ok(a)
}

/// The file of crate `stem`'s library in `dir` on a platform with this extension.
fn library(dir: &Path, stem: &str, extension: &str) -> PathBuf {
    match extension {
        "dll" => dir.join(format!("{stem}.dll")),
        _ => dir.join(format!("lib{stem}.{extension}")),
    }
}

/// What every FMU of model `S` holds beside modelDescription.xml and the binaries, for crate
/// `crate_name` built for `targets`: documentation, licences, the reference results.
fn extra_files<S: Slave>(
    crate_name: &str,
    targets: &[&str],
    intro: &str,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let id = S::MODEL_IDENTIFIER;
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = vec![(
        "documentation/index.html".to_string(),
        index_html::<S>(intro).into_bytes(),
    )];
    for (name, text) in licenses::license_files_for(crate_name, targets, &repo)? {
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
    Ok(files)
}

/// The library of crate `crate_name` in each folder of `binaries`, and the Rust targets.
fn libraries<P: Copy>(
    binaries: &[(P, PathBuf, &'static str)],
    crate_name: &str,
    extension: fn(P) -> &'static str,
) -> (Vec<(P, PathBuf)>, Vec<&'static str>) {
    let stem = crate_name.replace('-', "_");
    let libs = (binaries.iter())
        .map(|(p, dir, _)| (*p, library(dir, &stem, extension(*p))))
        .collect();
    (libs, binaries.iter().map(|(_, _, t)| *t).collect())
}

/// Writes `dir/<id>.xml`.
fn refresh(dir: &Path, id: &str, xml: &str) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let file = dir.join(format!("{id}.xml"));
    std::fs::write(&file, xml).map_err(|e| format!("{}: {e}", file.display()))?;
    println!("wrote {}", file.display());
    Ok(())
}

/// Writes `<id>.fmu` from the crate's libraries, and refreshes `modelDescription/<id>.xml` if
/// asked; with FMI 3.0 folders, also `fmi3/<id>.fmu` from the `<crate_name>`'s `-fmi3` twin.
fn package<S: Slave>(a: &Args, crate_name: &str, intro: &str) -> Result<PathBuf, String> {
    let id = S::MODEL_IDENTIFIER;
    let (libs, targets) = libraries(&a.binaries, crate_name, Platform::extension);
    let libs: Vec<(Platform, &Path)> = libs.iter().map(|(p, f)| (*p, f.as_path())).collect();
    let files = extra_files::<S>(crate_name, &targets, intro)?;
    let path = write_fmu_with::<S>(&libs, &a.out, &files).map_err(|e| format!("{id}: {e}"))?;
    println!("wrote {}", path.display());
    if let Some(dir) = &a.update {
        refresh(dir, id, &fmi2::model_description::<S>())?;
    }
    if !a.binaries3.is_empty() {
        package3::<S>(a, &crate_name.replace("-fmu", "-fmi3"), intro)?;
    }
    Ok(path)
}

/// The FMI 3.0 `fmi3/<id>.fmu` of crate `crate_name`.
fn package3<S: Slave>(a: &Args, crate_name: &str, intro: &str) -> Result<PathBuf, String> {
    let id = S::MODEL_IDENTIFIER;
    let (libs, targets) = libraries(&a.binaries3, crate_name, Platform3::extension);
    let libs: Vec<(Platform3, &Path)> = libs.iter().map(|(p, f)| (*p, f.as_path())).collect();
    let files = extra_files::<S>(crate_name, &targets, intro)?;
    let path = fmi3::package::write_fmu::<S>(&libs, &a.out.join("fmi3"), &files)
        .map_err(|e| format!("{id} (FMI 3.0): {e}"))?;
    println!("wrote {}", path.display());
    if let Some(dir) = &a.update {
        refresh(&dir.join("fmi3"), id, &fmi3::model_description::<S>())?;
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
    let a = match srspm::cli::arguments("package-fmus", USAGE, parse) {
        Ok(a) => a,
        Err(exit) => return exit,
    };
    match run(&a) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-fmus: {e}");
            ExitCode::FAILURE
        }
    }
}
