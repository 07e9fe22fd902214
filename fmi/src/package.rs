//! Packaging: the `.fmu` zip with modelDescription.xml, the shared libraries and extra files.

use std::fs;
use std::io::{self, Write};
use std::path::{Component, Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::model_description::model_description;
use crate::variables::{validate, Slave};

/// A `binaries/<platform>` folder of FMI 2.0 (§2.1.6 of the standard).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Darwin64,
}

impl Platform {
    /// The folder name under `binaries/`.
    pub const fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }
    /// The shared library's extension on that platform.
    pub const fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        }
    }
}

fn invalid(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}

/// Writes `out_dir/<MODEL_IDENTIFIER>.fmu` holding `modelDescription.xml`,
/// `binaries/linux64/<MODEL_IDENTIFIER>.so` (a copy of `so_path`, whatever its name) and
/// `documentation/<name>` for each `(name, bytes)`. See [`write_fmu_with`].
pub fn write_fmu<S: Slave>(
    so_path: &Path,
    out_dir: &Path,
    documentation: &[(&str, &[u8])],
) -> io::Result<PathBuf> {
    let mut files = Vec::with_capacity(documentation.len());
    for (name, bytes) in documentation {
        let mut parts = Path::new(name).components();
        let plain = matches!(parts.next(), Some(Component::Normal(_))) && parts.next().is_none();
        if !plain {
            return Err(invalid(format!(
                "documentation file name {name:?} must be a plain file name"
            )));
        }
        files.push((format!("documentation/{name}"), bytes.to_vec()));
    }
    write_fmu_with::<S>(&[(Platform::Linux64, so_path)], out_dir, &files)
}

/// Writes `out_dir/<MODEL_IDENTIFIER>.fmu` holding `modelDescription.xml`, for each
/// `(platform, library)` a copy of `library` as `binaries/<folder>/<MODEL_IDENTIFIER>.<ext>`,
/// and each `(relative path, bytes)` of `files` (e.g. `documentation/index.html`,
/// `extra/...`). Entries carry a fixed timestamp, so the same inputs give the same bytes.
/// Creates `out_dir` if needed.
pub fn write_fmu_with<S: Slave>(
    binaries: &[(Platform, &Path)],
    out_dir: &Path,
    files: &[(String, Vec<u8>)],
) -> io::Result<PathBuf> {
    validate::<S>().map_err(|e| {
        invalid(format!(
            "variable table of {} is invalid:\n{e}",
            S::MODEL_IDENTIFIER
        ))
    })?;
    let libraries: Vec<(&str, &str, &Path)> = binaries
        .iter()
        .map(|(p, path)| (p.folder(), p.extension(), *path))
        .collect();
    write_archive(
        S::MODEL_IDENTIFIER,
        &model_description::<S>(),
        &libraries,
        out_dir,
        files,
    )
}

/// The zip of any FMI version: `out_dir/<id>.fmu` holding `xml` as modelDescription.xml, for
/// each `(folder, extension, library)` a copy of `library` as
/// `binaries/<folder>/<id>.<extension>`, and `files` (relative paths outside `binaries/`). Entries
/// carry a fixed timestamp, so the same inputs give the same bytes.
pub fn write_archive(
    id: &str,
    xml: &str,
    binaries: &[(&str, &str, &Path)],
    out_dir: &Path,
    files: &[(String, Vec<u8>)],
) -> io::Result<PathBuf> {
    for (name, _) in files {
        let relative = !name.is_empty()
            && Path::new(name)
                .components()
                .all(|c| matches!(c, Component::Normal(_)));
        if !relative || name == "modelDescription.xml" || name.starts_with("binaries/") {
            return Err(invalid(format!(
                "file name {name:?} must be a relative path outside binaries/"
            )));
        }
    }
    let mut libraries: Vec<(String, Vec<Vec<u8>>)> = Vec::with_capacity(binaries.len());
    for (folder, extension, path) in binaries {
        let bytes = fs::read(path)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display())))?;
        let name = format!("binaries/{folder}/{id}.{extension}");
        match libraries.iter_mut().find(|(n, _)| *n == name) {
            // FMI 2.0's darwin64 is one file for every architecture
            Some((_, slices)) if *extension == "dylib" => slices.push(bytes),
            Some(_) => return Err(invalid(format!("two libraries for {folder}"))),
            None => libraries.push((name, vec![bytes])),
        }
    }
    let libraries = (libraries.into_iter())
        .map(|(name, mut slices)| match slices.len() {
            1 => Ok((name, slices.pop().unwrap_or_default())),
            _ => universal(&slices).map(|fat| (name, fat)),
        })
        .collect::<io::Result<Vec<_>>>()?;
    fs::create_dir_all(out_dir)?;
    let path = out_dir.join(format!("{id}.fmu"));
    let file = fs::File::create(&path)?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)
        .map_err(io::Error::other)?;
    zip.write_all(xml.as_bytes())?;
    for (name, bytes) in &libraries {
        zip.start_file(name.as_str(), options.unix_permissions(0o755))
            .map_err(io::Error::other)?;
        zip.write_all(bytes)?;
    }
    for (name, bytes) in files {
        zip.start_file(name.as_str(), options)
            .map_err(io::Error::other)?;
        zip.write_all(bytes)?;
    }
    zip.finish().map_err(io::Error::other)?;
    Ok(path)
}

/// A universal ("fat") Mach-O file of 64-bit little-endian Mach-O `slices`, one per CPU type, as
/// `lipo -create` writes it: the big-endian `fat_header` and a `fat_arch` per slice
/// (`<mach-o/fat.h>`), each slice at a 16 KiB boundary (arm64's page, a multiple of x86_64's).
pub fn universal(slices: &[Vec<u8>]) -> io::Result<Vec<u8>> {
    const FAT_MAGIC: u32 = 0xcafe_babe;
    const MH_MAGIC_64: u32 = 0xfeed_facf;
    const ALIGN: u32 = 14;
    let word = |b: &[u8], at: usize| -> Option<u32> {
        Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?))
    };
    let mut cpus = Vec::with_capacity(slices.len());
    for s in slices {
        match (word(s, 0), word(s, 4), word(s, 8)) {
            (Some(MH_MAGIC_64), Some(cpu), Some(sub)) if !cpus.iter().any(|(c, _)| *c == cpu) => {
                cpus.push((cpu, sub));
            }
            (Some(MH_MAGIC_64), ..) => {
                return Err(invalid("two Mach-O slices of one CPU type".into()))
            }
            _ => {
                return Err(invalid(
                    "a library of a universal file is no 64-bit Mach-O".into(),
                ))
            }
        }
    }
    let too_big = || invalid("a universal file over 4 GiB".into());
    let count = u32::try_from(slices.len()).map_err(|_| too_big())?;
    let mut fat = Vec::new();
    fat.extend(FAT_MAGIC.to_be_bytes());
    fat.extend(count.to_be_bytes());
    let mut offset = 8 + 20 * slices.len();
    let mut placed = Vec::with_capacity(slices.len());
    for (s, (cpu, sub)) in slices.iter().zip(&cpus) {
        offset = offset.next_multiple_of(1 << ALIGN);
        for v in [*cpu, *sub, u32::try_from(offset).map_err(|_| too_big())?] {
            fat.extend(v.to_be_bytes());
        }
        fat.extend(u32::try_from(s.len()).map_err(|_| too_big())?.to_be_bytes());
        fat.extend(ALIGN.to_be_bytes());
        placed.push(offset);
        offset += s.len();
    }
    for (s, at) in slices.iter().zip(placed) {
        fat.resize(at, 0);
        fat.extend_from_slice(s);
    }
    Ok(fat)
}
