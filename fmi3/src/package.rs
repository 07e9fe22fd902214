//! The FMI 3.0 `.fmu`: the same zip as FMI 2.0's (`fmi2::package::write_archive`), with FMI
//! 3.0's modelDescription.xml and platform tuples (§2.5.1).

use std::io;
use std::path::{Path, PathBuf};

use fmi2::variables::{validate, Slave};

/// A `binaries/<tuple>` folder of FMI 3.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    X86_64Linux,
    X86_64Windows,
    Aarch64Linux,
    X86_64Darwin,
    Aarch64Darwin,
}

impl Platform {
    /// The folder name under `binaries/`.
    pub const fn folder(self) -> &'static str {
        match self {
            Platform::X86_64Linux => "x86_64-linux",
            Platform::X86_64Windows => "x86_64-windows",
            Platform::Aarch64Linux => "aarch64-linux",
            Platform::X86_64Darwin => "x86_64-darwin",
            Platform::Aarch64Darwin => "aarch64-darwin",
        }
    }
    /// The shared library's extension on that platform.
    pub const fn extension(self) -> &'static str {
        match self {
            Platform::X86_64Windows => "dll",
            Platform::X86_64Darwin | Platform::Aarch64Darwin => "dylib",
            Platform::X86_64Linux | Platform::Aarch64Linux => "so",
        }
    }
}

/// Writes `out_dir/<MODEL_IDENTIFIER>.fmu` holding the FMI 3.0 modelDescription.xml, for each
/// `(platform, library)` a copy of `library` as `binaries/<tuple>/<MODEL_IDENTIFIER>.<ext>`,
/// and each `(relative path, bytes)` of `files`.
pub fn write_fmu<S: Slave>(
    binaries: &[(Platform, &Path)],
    out_dir: &Path,
    files: &[(String, Vec<u8>)],
) -> io::Result<PathBuf> {
    validate::<S>().map_err(|e| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("variable table of {} is invalid:\n{e}", S::MODEL_IDENTIFIER),
        )
    })?;
    let libraries: Vec<(&str, &str, &Path)> = binaries
        .iter()
        .map(|(p, path)| (p.folder(), p.extension(), *path))
        .collect();
    let xml = crate::model_description::<S>();
    fmi2::package::write_archive(S::MODEL_IDENTIFIER, &xml, &libraries, out_dir, files)
}
