//! The cost of one fmi2DoStep's model work at h = 1 ms, alone and with a read of every output (they
//! are computed when first read), and of the whole 1 s run, through the binding as the FMI layer calls
//! it (`cargo bench -p srspm-fmus`).

use fmi2::{Access, Causality, Log, Slave};
use srspm_fmus::StewartPlatform;
use std::time::Instant;

struct Quiet;
impl Log for Quiet {
    fn warning(&mut self, _: &str) {}
    fn info(&mut self, _: &str) {}
}

fn main() {
    let outputs: Vec<fn(&StewartPlatform) -> f64> = StewartPlatform::variables()
        .iter()
        .filter_map(|v| match (&v.causality, &v.access) {
            (Causality::Output, Access::Real { get, .. }) => Some(*get),
            _ => None,
        })
        .collect();
    let (mut per_step, mut with_outputs, mut whole) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..21 {
        let t0 = Instant::now();
        let mut s = StewartPlatform::new();
        s.exit_initialization(0.0, None, &mut Quiet).unwrap();
        let t1 = Instant::now();
        for k in 0..1000 {
            s.do_step(k as f64 * 1e-3, 1e-3, &mut Quiet).unwrap();
        }
        let t2 = Instant::now();
        per_step.push((t2 - t1).as_secs_f64() / 1000.0);
        let mut sum = 0.0;
        for k in 1000..2000 {
            s.do_step(k as f64 * 1e-3, 1e-3, &mut Quiet).unwrap();
            sum += outputs.iter().map(|get| get(&s)).sum::<f64>();
        }
        std::hint::black_box(sum);
        let t3 = Instant::now();
        with_outputs.push((t3 - t2).as_secs_f64() / 1000.0);
        whole.push((t2 - t0).as_secs_f64());
    }
    for v in [&mut per_step, &mut with_outputs, &mut whole] {
        v.sort_by(f64::total_cmp);
    }
    println!("StewartPlatform, default half-way path (median of 21 runs):");
    println!(
        "  one fmi2DoStep at h = 1 ms:                         {:6.2} µs",
        per_step[10] * 1e6
    );
    println!(
        "  one fmi2DoStep and a read of all 30 outputs:        {:6.2} µs",
        with_outputs[10] * 1e6
    );
    println!(
        "  whole 1 s run incl. instantiation and initialization: {:6.2} ms",
        whole[10] * 1e3
    );
}
