//! What both Model Exchange FMUs share: the refusal of the paper's formulation, and the derivative
//! cache behind the `pose_acc.*` outputs.

use srspm::sim::{Formulation, SimError};
use std::cell::OnceCell;

/// Refuses `model.formulation = 2` in Model Exchange (at fmi2ExitInitializationMode).
pub fn check_formulation(formulation: Formulation) -> Result<(), String> {
    if formulation == Formulation::Paper {
        return Err("model.formulation = 2 (the paper's 18 coordinates with 12 loop closures) cannot run as \
             Model Exchange: the importer's integrator cannot project the state back onto the loop \
             closures after its steps, so the closures would drift; use model.formulation = 1 (the \
             reduced 6-coordinate form, the same dynamics without constraints)"
            .into());
    }
    Ok(())
}

/// ẏ = (ẋ, ẍ) at the current state, computed when first asked for.
pub type Derivative = OnceCell<Result<[f64; 12], String>>;

/// ẏ from `derivative` (the reduced formulation's 12 numbers), cached in `cell`.
pub fn derivative<'a>(
    cell: &'a Derivative,
    derivative: impl FnOnce() -> Option<Result<Vec<f64>, SimError>>,
) -> &'a Result<[f64; 12], String> {
    cell.get_or_init(|| match derivative() {
        None => Err("not initialized".into()),
        Some(Err(e)) => Err(e.to_string()),
        Some(Ok(v)) => v
            .try_into()
            .map_err(|v: Vec<f64>| format!("{} derivatives, expected 12 (model.formulation = 1)", v.len())),
    })
}

/// Copies `src` into `dst`, which must have its length.
pub fn copy(dst: &mut [f64], src: &[f64]) -> Result<(), String> {
    if dst.len() != src.len() {
        return Err(format!("{} values expected, {} given", src.len(), dst.len()));
    }
    dst.copy_from_slice(src);
    Ok(())
}
