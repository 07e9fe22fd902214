//! `package-fmus`'s command line: `--help` prints the usage and writes nothing; a bad argument
//! exits 2 naming it (and the valid ones); a packaging failure exits 1 naming the file.

use std::path::PathBuf;
use std::process::{Command, Output};

fn package_fmus(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_package-fmus"))
        .args(args)
        .output()
        .expect("package-fmus runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("package-fmus-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn help_prints_the_usage_and_writes_nothing() {
    let out = scratch("help");
    let out_s = out.to_str().unwrap();
    for args in [
        vec!["--help"],
        vec!["-h"],
        vec!["--out", out_s, "--linux64", out_s, "--help"],
        vec!["--bogus", "--help"],
    ] {
        let o = package_fmus(&args);
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert_eq!(o.status.code(), Some(0), "{args:?}");
        assert!(
            stdout.starts_with("usage: package-fmus --out DIR"),
            "{stdout}"
        );
        for option in [
            "--linux64",
            "--win64",
            "--aarch64-linux",
            "--darwin64-x86_64",
            "--darwin64-aarch64",
            "--x86_64-darwin",
            "--aarch64-darwin",
            "--update",
            "--c-header",
        ] {
            assert!(stdout.contains(option), "{option} missing from the usage");
        }
        assert!(!out.exists(), "--help wrote {}", out.display());
    }
}

#[test]
fn a_bad_argument_exits_2_naming_it() {
    for (args, message) in [
        (
            vec!["--frob", "x"],
            "unknown argument --frob: --out, --linux64, --win64, --x86_64-linux, --x86_64-windows, --aarch64-linux, --darwin64-x86_64, --darwin64-aarch64, --x86_64-darwin, --aarch64-darwin, --update, --c-header, --help",
        ),
        (vec!["--out"], "--out needs a value"),
        (vec!["--out", "--linux64", "x"], "--out needs a value"),
        (
            vec!["--out", "x"],
            "--out and at least one of --linux64, --win64 are required",
        ),
        (vec![], "--out and at least one of --linux64, --win64 are required"),
    ] {
        let o = package_fmus(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.starts_with(&format!("package-fmus: {message}\n")), "{stderr}");
        assert!(stderr.contains("usage: package-fmus"), "{stderr}");
    }
}

#[test]
fn a_missing_library_exits_1_naming_the_file() {
    let out = scratch("missing");
    let libs = scratch("no-libraries");
    let o = package_fmus(&[
        "--out",
        out.to_str().unwrap(),
        "--linux64",
        libs.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    let file = libs.join("libstewart_platform_fmu.so");
    assert!(
        stderr.starts_with(&format!(
            "package-fmus: StewartPlatform: {}",
            file.display()
        )),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&out);
}
