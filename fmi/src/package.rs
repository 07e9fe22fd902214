//! Packaging: the `.fmu` zip with modelDescription.xml, the shared library and documentation.

use std::fs;
use std::io::{self, Write};
use std::path::{Component, Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::model_description::model_description;
use crate::variables::{validate, Slave};

/// Writes `out_dir/<MODEL_IDENTIFIER>.fmu` holding `modelDescription.xml`,
/// `binaries/linux64/<MODEL_IDENTIFIER>.so` (a copy of `so_path`, whatever its name) and
/// `documentation/<name>` for each `(name, bytes)`. Entries carry a fixed timestamp, so
/// the same inputs give the same bytes. Creates `out_dir` if needed.
pub fn write_fmu<S: Slave>(
    so_path: &Path,
    out_dir: &Path,
    documentation: &[(&str, &[u8])],
) -> io::Result<PathBuf> {
    validate::<S>().map_err(|e| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("variable table of {} is invalid:\n{e}", S::MODEL_IDENTIFIER),
        )
    })?;
    for (name, _) in documentation {
        let mut parts = Path::new(name).components();
        let plain = matches!(parts.next(), Some(Component::Normal(_))) && parts.next().is_none();
        if !plain {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("documentation file name {name:?} must be a plain file name"),
            ));
        }
    }
    let library = fs::read(so_path)
        .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", so_path.display())))?;
    fs::create_dir_all(out_dir)?;
    let path = out_dir.join(format!("{}.fmu", S::MODEL_IDENTIFIER));
    let file = fs::File::create(&path)?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let xml = model_description::<S>();
    zip.start_file("modelDescription.xml", options)
        .map_err(io::Error::other)?;
    zip.write_all(xml.as_bytes())?;
    let so_name = format!("binaries/linux64/{}.so", S::MODEL_IDENTIFIER);
    zip.start_file(so_name, options.unix_permissions(0o755))
        .map_err(io::Error::other)?;
    zip.write_all(&library)?;
    for (name, bytes) in documentation {
        zip.start_file(format!("documentation/{name}"), options)
            .map_err(io::Error::other)?;
        zip.write_all(bytes)?;
    }
    zip.finish().map_err(io::Error::other)?;
    Ok(path)
}
