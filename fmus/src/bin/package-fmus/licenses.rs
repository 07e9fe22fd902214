//! `documentation/licenses/` of every FMU: the project's licence and those of every crate linked
//! into the binary, found by `cargo tree` (normal edges, no proc macros, the shipped targets) from
//! Cargo.lock, with the licence files from the crates' unpacked sources in the cargo registry.

use std::path::{Path, PathBuf};
use std::process::Command;

/// One crate of the dependency graph.
struct Crate {
    name: String,
    version: String,
    license: String,
    /// Path dependencies: the workspace's own crates.
    local: bool,
}

/// `(file name, text)` pairs for `documentation/licenses/`.
pub type Files = Vec<(String, Vec<u8>)>;

/// The crates `package` links on `targets` (Rust target triples), from `cargo tree`.
fn crates(package: &str, targets: &[&str]) -> Result<Vec<Crate>, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.args(["tree", "--locked", "--offline", "-p", package])
        .args(["-e", "normal,no-proc-macro", "--prefix", "none"])
        .args(["--format", "{p}|{l}"]);
    for t in targets {
        cmd.args(["--target", t]);
    }
    let out = cmd.output().map_err(|e| format!("cargo tree: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo tree -p {package}: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let mut found: Vec<Crate> = Vec::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        // "name v1.2.3 (/path)|MIT OR Apache-2.0", " (*)" after a repeated one
        let line = line.trim_end_matches(" (*)");
        let Some((id, license)) = line.split_once('|') else {
            continue;
        };
        let mut words = id.split_whitespace();
        let (Some(name), Some(version)) = (words.next(), words.next()) else {
            continue;
        };
        let c = Crate {
            name: name.into(),
            version: version.trim_start_matches('v').into(),
            license: license.trim().into(),
            local: words.next().is_some_and(|w| w.starts_with('(')),
        };
        if !found
            .iter()
            .any(|o| o.name == c.name && o.version == c.version)
        {
            found.push(c);
        }
    }
    found.sort_by(|a, b| (&a.name, &a.version).cmp(&(&b.name, &b.version)));
    Ok(found)
}

/// The unpacked source of a registry crate: `$CARGO_HOME/registry/src/<any registry>/<name>-<ver>`.
fn source_dir(name: &str, version: &str) -> Option<PathBuf> {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| Path::new(&h).join(".cargo")))?;
    let registries = std::fs::read_dir(home.join("registry").join("src")).ok()?;
    registries
        .flatten()
        .map(|r| r.path().join(format!("{name}-{version}")))
        .find(|p| p.is_dir())
}

/// The licence files of a crate's source: LICENSE*, LICENCE*, COPYING*, UNLICENSE*, NOTICE*.
fn license_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_file())
        .filter(|p| {
            let n = p
                .file_name()
                .map(|n| n.to_string_lossy().to_ascii_lowercase())
                .unwrap_or_default();
            ["license", "licence", "copying", "unlicense", "notice"]
                .iter()
                .any(|k| n.starts_with(k))
        })
        .collect();
    files.sort();
    files
}

/// `documentation/licenses/`: `README.txt` (crate, version, licence expression, file), the
/// project's LICENSE-MIT and LICENSE-APACHE, and `<crate>-<version>.txt` with each registry
/// crate's licence texts. Fails when a crate ships no licence file.
pub fn license_files_for(package: &str, targets: &[&str], repo: &Path) -> Result<Files, String> {
    let mut files: Files = Vec::new();
    for own in ["LICENSE-MIT", "LICENSE-APACHE"] {
        let text = std::fs::read(repo.join(own)).map_err(|e| format!("{own}: {e}"))?;
        files.push((own.into(), text));
    }
    let mut index = String::from(
        "Crates linked into this FMU's binaries (from Cargo.lock), their licence expressions\n\
         (SPDX) and the file here holding their licence texts.\n\n",
    );
    index += &format!("{:<28} {:<10} {:<36} file\n", "crate", "version", "licence");
    for c in crates(package, targets)? {
        let file = if c.local {
            "LICENSE-MIT, LICENSE-APACHE (this project)".to_string()
        } else {
            let dir = source_dir(&c.name, &c.version).ok_or_else(|| {
                format!("{} {}: source not in the cargo registry", c.name, c.version)
            })?;
            let found = license_files(&dir);
            if found.is_empty() {
                return Err(format!(
                    "{} {}: no licence file in {}",
                    c.name,
                    c.version,
                    dir.display()
                ));
            }
            let mut text = String::new();
            for f in &found {
                let body =
                    std::fs::read_to_string(f).map_err(|e| format!("{}: {e}", f.display()))?;
                let name = f.file_name().unwrap_or_default().to_string_lossy();
                text += &format!("==== {} {}: {name}\n\n{body}\n\n", c.name, c.version);
            }
            let name = format!("{}-{}.txt", c.name, c.version);
            files.push((name.clone(), text.into_bytes()));
            name
        };
        index += &format!(
            "{:<28} {:<10} {:<36} {file}\n",
            c.name, c.version, c.license
        );
    }
    files.push(("README.txt".into(), index.into_bytes()));
    Ok(files)
}
