//! Packages every FMU of the project: `package-fmus <dir of the built .so files> <out dir> [--update <modelDescription dir>]`.

use srspm_fmus::documentation::index_html;
use srspm_fmus::StewartPlatform;
use std::path::PathBuf;
use std::process::ExitCode;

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
    let lib = PathBuf::from(lib_dir).join("libstewart_platform_fmu.so");
    let html = index_html::<StewartPlatform>(include_str!("../stewart_platform.html"));
    match fmi2::write_fmu::<StewartPlatform>(
        &lib,
        out_dir.as_ref(),
        &[("index.html", html.as_bytes())],
    ) {
        Ok(path) => println!("wrote {}", path.display()),
        Err(e) => {
            eprintln!("StewartPlatform: {e}");
            return ExitCode::FAILURE;
        }
    }
    if let Some(dir) = update {
        let path = dir.join("StewartPlatform.xml");
        if let Err(e) = std::fs::write(&path, fmi2::model_description::<StewartPlatform>()) {
            eprintln!("{}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        println!("wrote {}", path.display());
    }
    ExitCode::SUCCESS
}
