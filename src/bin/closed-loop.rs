//! Runs one closed loop and prints its summary; the target of the callgrind count in `scripts/bench`.
//!
//! `closed-loop [halfway|fast|slow] [reduced|paper] [actuated|eq17|min-norm] [step] [tolerance]`:
//! the control mode (docs/model.md, "Control modes"); step = communication step in s (0 = the whole run
//! in one call).

use srspm::control::Mode;
use srspm::kinematics::paper_end;
use srspm::sim::{ClosedLoop, Formulation, Params};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, default: &str| args.get(i).cloned().unwrap_or_else(|| default.into());
    let mut params = Params::default();
    match arg(0, "halfway").as_str() {
        "fast" => params.trajectory.end = paper_end(),
        "slow" => {
            params.trajectory.end = paper_end();
            params.trajectory.duration = 2.0;
        }
        _ => {}
    }
    if arg(1, "reduced") == "paper" {
        params.formulation = Formulation::Paper;
    }
    params.control.mode = match arg(2, "actuated").as_str() {
        "eq17" => Mode::Eq17,
        "min-norm" => Mode::MinNorm,
        _ => Mode::Actuated,
    };
    let step: f64 = arg(3, "0").parse().expect("step in s");
    params.tolerance = arg(4, &params.tolerance.to_string())
        .parse()
        .expect("tolerance");
    let t_end = params.trajectory.duration;
    let mut lp = ClosedLoop::new(params).expect("valid parameters");
    // As the FMU starts it: the planned path's check too.
    std::hint::black_box(lp.check_path().expect("a path inside the workspace"));
    let mut worst: f64 = 0.0;
    let result = if step > 0.0 {
        let n = (t_end / step).round() as usize;
        (1..=n).try_for_each(|k| {
            lp.advance(k as f64 * step)?;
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
}
