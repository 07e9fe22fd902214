//! `closed-loop`'s command line: `--help` prints the usage and runs nothing; a bad case, mode or
//! number exits 2 with the valid ones; a good one runs the loop.

use std::process::{Command, Output};

fn closed_loop(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_closed-loop"))
        .args(args)
        .output()
        .expect("closed-loop runs")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn help_prints_the_usage_and_runs_nothing() {
    for flag in ["--help", "-h"] {
        for args in [vec![flag], vec!["fast", flag], vec!["fats", flag]] {
            let o = closed_loop(&args);
            let (out, err) = text(&o);
            assert_eq!(o.status.code(), Some(0), "{args:?}: {err}");
            assert!(out.starts_with("usage: closed-loop [CASE]"), "{out}");
            for word in [
                "halfway", "fast", "slow", "reduced", "paper", "eq17", "min-norm",
            ] {
                assert!(out.contains(word), "{word} missing from the usage");
            }
            // No run: a run prints "t = ..." or "stopped at ...".
            assert!(
                !out.contains("t = ") && !out.contains("stopped at"),
                "{out}"
            );
        }
    }
}

#[test]
fn a_bad_argument_exits_2_naming_it_and_the_valid_ones() {
    for (args, message) in [
        (vec!["fats"], "unknown case fats: halfway, fast, slow"),
        (
            vec!["fast", "reduce"],
            "unknown formulation reduce: reduced, paper",
        ),
        (
            vec!["fast", "reduced", "eq18"],
            "unknown mode eq18: actuated, eq17, min-norm",
        ),
        (
            vec!["fast", "reduced", "eq17", "1ms"],
            "step 1ms: a number of seconds >= 0 expected",
        ),
        (
            vec!["fast", "reduced", "eq17", "-0.01"],
            "step -0.01: a number of seconds >= 0 expected",
        ),
        (
            vec!["fast", "reduced", "eq17", "0", "0"],
            "tolerance 0: a tolerance > 0 expected",
        ),
        (vec!["--verbose"], "unknown option --verbose: only --help"),
        (
            vec!["fast", "reduced", "eq17", "0", "1e-8", "x"],
            "6 arguments, at most 5",
        ),
    ] {
        let o = closed_loop(&args);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {out}{err}");
        assert!(err.starts_with(&format!("closed-loop: {message}")), "{err}");
        assert!(err.contains("usage: closed-loop"), "{err}");
        assert!(out.is_empty(), "{out}");
    }
}

#[test]
fn good_arguments_run_the_loop() {
    let o = closed_loop(&["halfway", "reduced", "actuated", "0.01"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.starts_with("t = 1.000 s, "), "{out}");
    // The half-way path tracks to the integrator's tolerance (tests/closed_loop.rs: <= 1e-9).
    let error: f64 = out
        .split("max top-joint error ")
        .nth(1)
        .and_then(|s| s.trim().strip_suffix(" m"))
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no error in {out}"));
    assert!(error < 1e-9, "{out}");
    // The paper's path in actuated mode stops at the singularity (docs/model.md, "Findings").
    let (out, _) = text(&closed_loop(&["fast", "reduced", "actuated", "0.001"]));
    assert!(out.starts_with("stopped at t = 0.766"), "{out}");
    assert!(out.contains("platform singularity at t = 0.7662"), "{out}");
}
