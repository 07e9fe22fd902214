//! The closed loop through the library, no FMI: the verified half-way path (docs/model.md,
//! "Cases") under the default actuated computed-torque law, sampled every 1 ms.
//!
//! `cargo run --release --example closed_loop` prints the max tracking error and the peak leg force.

use srspm::sim::{ClosedLoop, Params};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let params = Params::default(); // the FMU's defaults: half-way path in 1 s, kp = 2000
    let t_f = params.trajectory.duration;
    let mut lp = ClosedLoop::new(params)?;
    lp.check_path()?; // the planned path's singularity check, as the FMU does at initialization
    let (mut error, mut peak) = (0.0_f64, (0.0_f64, 0, 0.0));
    for k in 0..=1000 {
        let t = f64::from(k) * 1e-3 * t_f;
        lp.advance(t)?;
        error = error.max(lp.top_joint_error());
        let out = lp.outputs();
        let leg = out.leg_force.iamax();
        if out.leg_force[leg].abs() > peak.0.abs() {
            peak = (out.leg_force[leg], leg + 1, t);
        }
    }
    println!("max tracking error (top joints): {error:.1e} m");
    println!(
        "peak leg force: {:.1} N (leg {} at t = {:.3} s)",
        peak.0, peak.1, peak.2
    );
    Ok(())
}
