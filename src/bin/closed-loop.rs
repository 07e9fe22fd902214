//! Runs one closed loop and prints its summary; the target of the callgrind count in `scripts/bench`.
//! `closed-loop --help` prints the usage.

use srspm::control::Mode;
use srspm::kinematics::paper_end;
use srspm::sim::{ClosedLoop, Formulation, Params};
use std::process::ExitCode;

const USAGE: &str = "\
usage: closed-loop [CASE] [FORMULATION] [MODE] [STEP] [TOLERANCE]

Runs one closed loop of the semi-regular Stewart platform through the library (no FMI) and
prints the time reached, the integrator's work and the max top-joint error, or why it stopped.

  CASE         halfway (default; the verified half-way path, 1 s), fast (the paper's path, 1 s),
               slow (the paper's path, 2 s)
  FORMULATION  reduced (default; 6 pose coordinates), paper (the paper's 18 coordinates)
  MODE         actuated (default), eq17 (eq 17 as printed), min-norm (the minimum-norm F);
               docs/model.md, \"Control modes\"
  STEP         communication step in s, checked at each (default 0: the whole run in one call)
  TOLERANCE    the integrator's relative tolerance (default 1e-10)

Exit status: 0 when the run ran (completed or stopped by the model), 2 for bad arguments.";

/// Each positional argument's name and its choices (the first is the default).
const CHOICES: [(&str, &[&str]); 3] = [
    ("case", &["halfway", "fast", "slow"]),
    ("formulation", &["reduced", "paper"]),
    ("mode", &["actuated", "eq17", "min-norm"]),
];

struct Args {
    case: &'static str,
    formulation: Formulation,
    mode: Mode,
    step: f64,
    tolerance: Option<f64>,
}

/// `Err` names the argument that is wrong and what is allowed.
fn parse(args: &[String]) -> Result<Args, String> {
    if let Some(flag) = args
        .iter()
        .find(|a| a.starts_with('-') && a.parse::<f64>().is_err())
    {
        return Err(format!("unknown option {flag}: only --help"));
    }
    if args.len() > 5 {
        return Err(format!(
            "{} arguments, at most 5: CASE FORMULATION MODE STEP TOLERANCE",
            args.len()
        ));
    }
    let mut picked = [0; 3];
    for (i, (what, choices)) in CHOICES.iter().enumerate() {
        if let Some(a) = args.get(i) {
            picked[i] = (choices.iter().position(|c| c == a))
                .ok_or_else(|| format!("unknown {what} {a}: {}", choices.join(", ")))?;
        }
    }
    let number = |i: usize, what: &str| -> Result<Option<f64>, String> {
        args.get(i)
            .map(|a| match a.parse::<f64>() {
                Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
                _ => Err(format!("{what} {a}: a number of seconds >= 0 expected")),
            })
            .transpose()
    };
    let step = number(3, "step")?.unwrap_or(0.0);
    let tolerance = match number(4, "tolerance")? {
        Some(0.0) => return Err("tolerance 0: a tolerance > 0 expected".into()),
        t => t,
    };
    Ok(Args {
        case: CHOICES[0].1[picked[0]],
        formulation: [Formulation::Reduced, Formulation::Paper][picked[1]],
        mode: [Mode::Actuated, Mode::Eq17, Mode::MinNorm][picked[2]],
        step,
        tolerance,
    })
}

fn main() -> ExitCode {
    let a = match srspm::cli::arguments("closed-loop", USAGE, parse) {
        Ok(a) => a,
        Err(exit) => return exit,
    };
    let mut params = Params::default();
    if a.case != "halfway" {
        params.trajectory.end = paper_end();
    }
    if a.case == "slow" {
        params.trajectory.duration = 2.0;
    }
    params.formulation = a.formulation;
    params.control.mode = a.mode;
    params.tolerance = a.tolerance.unwrap_or(params.tolerance);
    let t_end = params.trajectory.duration;
    let mut lp = match ClosedLoop::new(params) {
        Ok(lp) => lp,
        Err(e) => {
            eprintln!("closed-loop: {e}");
            return ExitCode::from(2);
        }
    };
    // As the FMU starts it: the planned path's check too.
    std::hint::black_box(lp.check_path().expect("a path inside the workspace"));
    let mut worst: f64 = 0.0;
    let result = if a.step > 0.0 {
        let n = (t_end / a.step).round() as usize;
        (1..=n).try_for_each(|k| {
            lp.advance(k as f64 * a.step)?;
            worst = worst.max(lp.top_joint_error());
            Ok(())
        })
    } else {
        let r = lp.advance(t_end);
        worst = lp.top_joint_error();
        r
    };
    let s = lp.stats();
    match result {
        Ok(()) => println!(
            "t = {:.3} s, {} evaluations ({} steps, {} rejected), max top-joint error {:.3e} m",
            lp.time(),
            s.evaluations,
            s.accepted,
            s.rejected,
            worst
        ),
        Err(e) => println!("stopped at t = {:.4} s: {e}", lp.time()),
    }
    ExitCode::SUCCESS
}
