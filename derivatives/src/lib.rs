//! The model-exchange FMUs' exact directional derivatives (of ẏ and of every output), one dual-number
//! pass of the reduced right-hand side (`srspm::sim::exchange`). Those functions are `#[inline]`, so
//! their dual-number code is instantiated here, in the crate that calls them, which the release
//! profile compiles at opt-level "z": an importer asks for a derivative far less often than for a
//! step, and the step's code (srspm, srspm-fmus) stays at opt-level 3. Not inlined: code inlined into
//! a caller is optimized as the caller is.

use nalgebra::Vector6;
use srspm::control::Controller;
use srspm::sim::{ClosedLoop, InputChange, OpenLoop, OutputChanges, SimError};

/// [`ClosedLoop::directional`].
#[inline(never)]
pub fn closed_loop(cl: &ClosedLoop, d: &[f64], du: &InputChange) -> Result<Vec<f64>, SimError> {
    cl.directional(d, du)
}

/// [`ClosedLoop::output_changes`].
#[inline(never)]
pub fn closed_loop_outputs(
    cl: &ClosedLoop,
    d: &[f64],
    du: &InputChange,
) -> Result<OutputChanges, SimError> {
    cl.output_changes(d, du)
}

/// [`OpenLoop::directional`].
#[inline(never)]
pub fn open_loop(ol: &OpenLoop, d: &[f64], du: &InputChange) -> Result<Vec<f64>, SimError> {
    ol.directional(d, du)
}

/// [`OpenLoop::output_changes`].
#[inline(never)]
pub fn open_loop_outputs(
    ol: &OpenLoop,
    d: &[f64],
    du: &InputChange,
) -> Result<OutputChanges, SimError> {
    ol.output_changes(d, du)
}

/// [`Controller::forces_rate`].
#[inline(never)]
pub fn forces_rate(
    c: &Controller,
    t: f64,
    x: &Vector6<f64>,
    x_dot: &Vector6<f64>,
    d_x: &Vector6<f64>,
    d_x_dot: &Vector6<f64>,
) -> Result<(Vector6<f64>, Vector6<f64>), SimError> {
    c.forces_rate(t, x, x_dot, d_x, d_x_dot)
}
