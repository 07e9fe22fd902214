//! What the README and docs/ quote still holds where that is cheap to check: every relative link and
//! its anchor resolves, every repository path and `scripts/` command quoted exists, the README stays a
//! user's page (short, the picture and the Python example first, no CI timing), and the version is
//! the same everywhere. Figures: tests/examples.rs (the Rust example's output) and
//! tests/python/test_docs.py (the README's fmpy example, the reference results).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// README.md, CHANGELOG.md and every page of docs/.
fn pages() -> Vec<PathBuf> {
    let mut pages = vec![repo().join("README.md"), repo().join("CHANGELOG.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(repo().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The text outside fenced code blocks.
fn prose(text: &str) -> String {
    let mut fenced = false;
    let mut out = String::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if !fenced {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// GitHub's anchor of a heading: lower case, spaces to '-', punctuation but '-' and '_' dropped.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn anchors(text: &str) -> BTreeSet<String> {
    (prose(text).lines())
        .filter_map(|l| l.strip_prefix('#'))
        .map(|l| slug(l.trim_start_matches('#')))
        .collect()
}

/// The targets of `[text](target)` links and `![alt](target)` images.
fn links(text: &str) -> Vec<String> {
    let prose = prose(text);
    let mut out = Vec::new();
    let mut rest = prose.as_str();
    while let Some(i) = rest.find("](") {
        rest = &rest[i + 2..];
        if let Some(j) = rest.find(')') {
            out.push(rest[..j].to_string());
        }
    }
    out
}

#[test]
fn every_relative_link_and_anchor_resolves() {
    let mut bad = Vec::new();
    for page in pages() {
        let text = read(&page);
        for target in links(&text) {
            if target.starts_with("http://") || target.starts_with("https://") {
                continue;
            }
            let (file, anchor) = target.split_once('#').unwrap_or((&target, ""));
            let file = if file.is_empty() {
                page.clone()
            } else {
                page.parent().unwrap().join(file)
            };
            if !file.exists() {
                bad.push(format!("{}: {target}: no such file", page.display()));
            } else if !anchor.is_empty() && !anchors(&read(&file)).contains(anchor) {
                bad.push(format!(
                    "{}: {target}: no heading with that anchor",
                    page.display()
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The folders of the repository a quoted path can start with (target/ and results/ are outputs).
const TOP: [&str; 12] = [
    "scripts/",
    "src/",
    "tests/",
    "fmi/",
    "fmi3/",
    "fmus/",
    "examples/",
    "sweeps/",
    "benches/",
    "docs/",
    "python/",
    "modelDescription/",
];

/// Repository paths in `code spans`, in prose and in ```sh blocks: the first word of each span or
/// line that starts with a folder of TOP (patterns with `*`, `<`, `…` or `...` left out).
fn quoted_paths(text: &str) -> BTreeSet<String> {
    let mut words = Vec::new();
    let mut fenced = None::<String>;
    for line in text.lines() {
        if let Some(info) = line.trim_start().strip_prefix("```") {
            fenced = match fenced {
                None => Some(info.to_string()),
                Some(_) => None,
            };
            continue;
        }
        match fenced.as_deref() {
            Some("sh") => words.extend(line.split_whitespace().next().map(String::from)),
            Some(_) => {}
            None => {
                for (i, span) in line.split('`').enumerate() {
                    if i % 2 == 1 {
                        words.extend(span.split_whitespace().next().map(String::from));
                    }
                }
            }
        }
    }
    (words.into_iter())
        // A word ending in ':' starts a quoted message ("sweeps/x.toml: grid...: unknown ...").
        .filter(|w| !w.ends_with(':'))
        .map(|w| w.trim_end_matches([',', ';', '.', ')']).to_string())
        .filter(|w| TOP.iter().any(|t| w.starts_with(t)))
        .filter(|w| !w.contains(['*', '<', '…', '{']) && !w.contains("..."))
        .collect()
}

#[test]
fn every_quoted_path_and_command_exists() {
    let mut bad = Vec::new();
    let mut seen = 0;
    for page in pages() {
        for path in quoted_paths(&read(&page)) {
            seen += 1;
            let file = repo().join(path.trim_end_matches('/'));
            if !file.exists() {
                bad.push(format!("{}: {path}", page.display()));
            } else if path.starts_with("scripts/") && file.is_file() {
                use std::os::unix::fs::PermissionsExt;
                let mode = file.metadata().unwrap().permissions().mode();
                if mode & 0o111 == 0 && !path.ends_with(".py") && !path.ends_with(".sh") {
                    bad.push(format!("{}: {path} is not executable", page.display()));
                }
            }
        }
    }
    assert!(
        seen > 50,
        "only {seen} quoted paths found: is the parser still right?"
    );
    assert!(bad.is_empty(), "quoted but missing:\n{}", bad.join("\n"));
}

#[test]
fn the_readme_is_a_users_page() {
    let text = read(&repo().join("README.md"));
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines.len() <= 300, "README.md has {} lines", lines.len());
    let first = lines[..60.min(lines.len())].join("\n");
    let image = links(&first)
        .into_iter()
        .find(|l| l.ends_with(".png"))
        .expect("a picture in the first 60 lines");
    let png = std::fs::read(repo().join(&image)).unwrap();
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "{image} is no PNG");
    let python = first
        .find("```python")
        .expect("the fmpy example in the first 60 lines");
    let output = first[python..].find("```text").map(|i| python + i);
    let closed = output.and_then(|i| first[i + 7..].find("```"));
    assert!(
        closed.is_some(),
        "the example's printed output in the first 60 lines"
    );
    // The CI's timings belong to docs/development.md.
    for ci in [".ci/run", "CPU-second", "wall time", "test-logs"] {
        assert!(!text.contains(ci), "README.md mentions {ci}");
    }
}

#[test]
fn the_version_is_the_same_everywhere() {
    let version = env!("CARGO_PKG_VERSION");
    let cff = read(&repo().join("CITATION.cff"));
    assert!(
        cff.lines().any(|l| l == format!("version: {version}")),
        "CITATION.cff's version is not {version}"
    );
    let changelog = read(&repo().join("CHANGELOG.md"));
    let latest = (changelog.lines())
        .find_map(|l| l.strip_prefix("## "))
        .expect("a version in CHANGELOG.md");
    assert_eq!(latest, version, "CHANGELOG.md's latest version");
    for xml in ["StewartPlatform.xml", "fmi3/StewartPlatformPlant.xml"] {
        let md = read(&repo().join("modelDescription").join(xml));
        assert!(md.contains(&format!("version=\"{version}\"")), "{xml}");
    }
}

#[test]
fn the_parsers_of_this_file_find_what_they_should() {
    let text = "# A title, with `code`\n\nSee [x](docs/x.md#a-title-with-code) and `scripts/test --help`, \
                `scripts/*`, `target/fmu/`, `src/x.rs: a message`.\n```sh\nscripts/reproduce   # a comment\n```\n```python\n\
                # not a heading\nscripts/not-this\n```\n";
    assert_eq!(links(text), ["docs/x.md#a-title-with-code"]);
    assert!(anchors(text).contains("a-title-with-code"));
    assert_eq!(anchors(text).len(), 1);
    let paths: Vec<String> = quoted_paths(text).into_iter().collect();
    assert_eq!(paths, ["scripts/reproduce", "scripts/test"]);
}
