//! The Rust examples run (cargo test builds them beside the tests) and print what their docs
//! say: `examples/closed_loop.rs` tracks to the integrator's tolerance, and its output is the
//! one docs/development.md quotes (the oscillator example: fmi/tests/oscillator.rs).

use std::path::PathBuf;
use std::process::Command;

/// target/<profile>/examples/<name>, built by `cargo test` with the other examples.
fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let path = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples")
        .join(name);
    assert!(
        path.exists(),
        "{} missing: run `cargo test -p srspm` (it builds the examples)",
        path.display()
    );
    path
}

/// The first ```text block after `marker` in `file`.
fn quoted_output(file: &str, marker: &str) -> String {
    let text =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(file)).unwrap();
    let after = &text[text
        .find(marker)
        .unwrap_or_else(|| panic!("{marker} not in {file}"))..];
    let block = &after[after.find("```text\n").expect("a ```text block") + 8..];
    block[..block.find("```").unwrap()].to_string()
}

#[test]
fn closed_loop_prints_the_tracking_error_and_the_peak_leg_force() {
    let run = Command::new(example("closed_loop")).output().unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let out = String::from_utf8(run.stdout).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2, "{out}");
    let error: f64 = (lines[0].strip_prefix("max tracking error (top joints): "))
        .and_then(|s| s.strip_suffix(" m"))
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("{out}"));
    // tests/closed_loop.rs: the half-way path tracks to <= 1e-9 m at the top joints.
    assert!(error < 1e-9, "{out}");
    // The peak force line as docs/development.md quotes it (the figure scripts/reproduce's table
    // gives through the FMU and fmpy for "half-way, actuated").
    let quoted = quoted_output(
        "docs/development.md",
        "cargo run --release --example closed_loop",
    );
    let quoted: Vec<&str> = quoted.lines().map(str::trim).collect();
    assert_eq!(lines[1], quoted[1]);
    assert!(quoted[0].starts_with("max tracking error (top joints): "));
}
