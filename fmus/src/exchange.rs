//! What both Model Exchange FMUs share: the refusal of the paper's formulation, and the derivative
//! cache behind the `pose_acc.*` outputs.

use srspm::sim::Formulation;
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
pub fn derivative(
    cell: &Derivative,
    derivative: impl FnOnce() -> Result<Vec<f64>, String>,
) -> &Result<[f64; 12], String> {
    cell.get_or_init(|| {
        derivative()?.try_into().map_err(|v: Vec<f64>| {
            format!(
                "{} derivatives, expected 12 (model.formulation = 1)",
                v.len()
            )
        })
    })
}

/// The event update's answer: with `error` (a singularity, a leg outside its limits) the run stops,
/// logged with the time.
pub fn stop_if(
    error: Option<srspm::sim::SimError>,
    time: f64,
    log: &mut dyn fmi2::Log,
) -> fmi2::EventUpdate {
    let Some(e) = error else {
        return fmi2::EventUpdate::default();
    };
    log.ending(&format!("terminating at t = {} s: {e}", fmi2::Num(time)));
    fmi2::EventUpdate {
        terminate: true,
        states_changed: false,
    }
}

/// Copies `src` into `dst`, which must have its length; refused unless every value is finite
/// (no answer is a NaN or an infinity with fmi2OK).
pub fn copy(dst: &mut [f64], src: &[f64]) -> Result<(), String> {
    if dst.len() != src.len() {
        return Err(format!(
            "{} values expected, {} given",
            src.len(),
            dst.len()
        ));
    }
    if let Some(i) = src.iter().position(|v| !v.is_finite()) {
        return Err(format!(
            "value {} of {} is {}: the inputs or the state overflow the model",
            i + 1,
            src.len(),
            fmi2::Num(src[i])
        ));
    }
    dst.copy_from_slice(src);
    Ok(())
}

/// Typical magnitudes of the states, the importer's scale for its absolute error: 0.1 for all 12
/// (the paths move the pose by about 0.1 m and 0.1 in the Rodrigues parameters, at rates of about
/// 0.1 per second). With fmpy's CVode at 1e-10 this halves its error against the CS runs.
pub fn nominals(x: &mut [f64]) {
    x.fill(0.1);
}

/// The run-state methods both FMUs share, for a type with `run: Option<$run>`, `out` and
/// `derivative` (the caches) and `$start()` (the loop the parameters and inputs as set start):
/// `out()` (the outputs at the current state, computed when first asked for; in initialization
/// mode those of the loop the values as set start, or of the defaults where those are refused, a
/// `OnceLock` of plain numbers that holds no heap memory), `changed()` (the state changed: the
/// caches no longer hold), `running()` (the loop, or in initialization mode the one the values as
/// set would start), `run_mut()` (the loop after initialization, the caches dropped) and
/// `checked_outputs()` (the body of `Slave::outputs`).
#[macro_export]
macro_rules! run_state {
    ($run:ty, $outputs:ty, $start:ident) => {
        fn out(&self) -> &$outputs {
            static DEFAULT: std::sync::OnceLock<$outputs> = std::sync::OnceLock::new();
            self.out.get_or_init(|| match self.running() {
                Ok(run) => run.outputs(),
                Err(_) => DEFAULT
                    .get_or_init(|| {
                        <$run>::new(Default::default())
                            .expect("the default parameters are valid")
                            .outputs()
                    })
                    .clone(),
            })
        }

        fn changed(&mut self) {
            self.out = std::cell::OnceCell::new();
            self.derivative = std::cell::OnceCell::new();
        }

        fn running(&self) -> Result<std::borrow::Cow<'_, $run>, String> {
            match &self.run {
                Some(run) => Ok(std::borrow::Cow::Borrowed(run)),
                None => self.$start().map(std::borrow::Cow::Owned),
            }
        }

        fn run_mut(&mut self) -> Result<&mut $run, String> {
            self.changed();
            self.run.as_mut().ok_or_else(|| "not initialized".into())
        }

        /// In initialization mode from the values as set now; refused where the values are, or
        /// where ẏ or any output is not finite, naming it.
        fn checked_outputs(&mut self) -> Result<(), String> {
            if self.run.is_none() {
                self.changed();
                self.running()?;
            }
            self.derivative().as_ref().map_err(Clone::clone)?;
            $crate::finite_outputs(Self::variables(), self)
        }
    };
}

/// The `ModelExchange` methods both FMUs share, for a type with `params`, `start_time`, `running()`
/// (the loop, or the one the parameters would start), `run_mut()` (the loop, caches dropped) and
/// `derivative()` (the cached ẏ): the formulation check, the states, the time, the derivatives, the
/// event indicators (det J, the stroke margin, the velocity margin) and the nominals.
#[macro_export]
macro_rules! model_exchange_states {
    () => {
        fn start_model_exchange(&mut self) -> Result<(), String> {
            $crate::exchange::check_formulation(self.params.formulation)
        }

        fn states(&self, x: &mut [f64]) -> Result<(), String> {
            $crate::exchange::copy(x, self.running()?.motion().state())
        }

        fn set_time(&mut self, t: f64) -> Result<(), String> {
            let t = t - self.start_time;
            let run = self.run_mut()?;
            let y = run.motion().state().to_vec();
            run.set_state(t, &y).map_err(|e| e.to_string())
        }

        fn set_states(&mut self, x: &[f64]) -> Result<(), String> {
            let run = self.run_mut()?;
            run.set_state(run.time(), x).map_err(|e| e.to_string())
        }

        /// In Initialization Mode (FMI 3.0 allows it there) of the values set.
        fn derivatives(&self, dx: &mut [f64]) -> Result<(), String> {
            $crate::exchange::copy(dx, self.derivative().as_ref()?)
        }

        fn event_indicators(&self, z: &mut [f64]) -> Result<(), String> {
            $crate::exchange::copy(z, &self.running()?.indicators())
        }

        fn nominals(&self, x: &mut [f64]) {
            $crate::exchange::nominals(x);
        }
    };
}

/// The directional derivative of the output row `name`, element `index`, in `changes`: the rows of
/// both FMUs' tables that are outputs (a table test takes every Real output of both).
pub fn output_change(
    changes: &srspm::sim::OutputChanges,
    name: &str,
    index: usize,
) -> Result<f64, String> {
    let c = changes;
    let i = index;
    let field = |v: &nalgebra::Vector6<f64>| v.get(i).copied();
    let value = match name.split('.').next().unwrap_or_default() {
        "pose" => field(&c.pose),
        "pose_rate" => field(&c.pose_rate),
        "pose_acc" => field(&c.pose_acc),
        "reference" => field(&c.reference),
        "mrp" | "platform" => c.cues.get(i).copied(),
        leg if leg.starts_with("leg[") => match name.rsplit('.').next() {
            Some("length") => field(&c.leg_length),
            Some("velocity") => field(&c.leg_velocity),
            Some("force") => field(&c.leg_force),
            _ => None,
        },
        _ => match name {
            "error.position" => Some(c.error_position),
            "error.orientation" => Some(c.error_orientation),
            "error.p1_x" => Some(c.error_p1_x),
            "effort.passive" => Some(c.effort_passive),
            "jacobian.condition" => Some(c.jacobian_condition),
            "constraint.residual" => Some(c.constraint_residual),
            "stroke.margin" => Some(c.stroke_margin),
            _ => None,
        },
    };
    value.ok_or_else(|| format!("{name} has no directional derivative"))
}

/// `out[k]`: the directional derivative of the output row `outputs[k]` of `rows`.
pub fn output_changes<S>(
    rows: &[fmi2::Variable<S>],
    changes: &srspm::sim::OutputChanges,
    outputs: &[usize],
    out: &mut [f64],
) -> Result<(), String> {
    for (slot, &vr) in out.iter_mut().zip(outputs) {
        let v = rows.get(vr).ok_or_else(|| format!("no row {vr}"))?;
        *slot = output_change(changes, v.name, v.index)?;
    }
    Ok(())
}
