//! The functions of capabilities these FMUs do not claim in modelDescription.xml: each checks
//! the instance (NULL, state) and answers fmi3Error with a message naming the attribute, since
//! importers resolve every symbol whether they use it or not.

use fmi2::boundary::Error;
use fmi2::variables::Slave;

use super::allowed;
use crate::types::*;

/// fmi3Error with `msg`, after the instance's checks (NULL, re-entry, state in `mask`).
pub unsafe fn refuse<S: Slave>(
    c: fmi3Instance,
    func: &'static str,
    mask: u16,
    msg: String,
) -> fmi3Status {
    on_instance!(c, func, mask, |_inst| { Err(Error(msg)) })
}

/// Declares functions that are refused with "not supported (<why>)".
macro_rules! not_supported {
    ($($f:ident = $name:literal, $why:literal ($($a:ident: $t:ty),*);)*) => {$(
        pub unsafe fn $f<S: Slave>(c: fmi3Instance, $(_: $t),*) -> fmi3Status {
            let msg = concat!($name, ": not supported (", $why, ")").to_string();
            // SAFETY: forwarded contract.
            unsafe { refuse::<S>(c, $name, allowed::ANY, msg) }
        }
    )*};
}

not_supported! {
    get_adjoint_derivative = "fmi3GetAdjointDerivative", "providesAdjointDerivatives=\"false\""
        (a: *const fmi3ValueReference, b: usize, d: *const fmi3ValueReference, e: usize,
         f: *const fmi3Float64, g: usize, h: *mut fmi3Float64, i: usize);
    get_number_of_variable_dependencies = "fmi3GetNumberOfVariableDependencies",
        "providesPerElementDependencies=\"false\"; see ModelStructure"
        (a: fmi3ValueReference, b: *mut usize);
    get_variable_dependencies = "fmi3GetVariableDependencies",
        "providesPerElementDependencies=\"false\"; see ModelStructure"
        (a: fmi3ValueReference, b: *mut usize, d: *mut fmi3ValueReference, e: *mut usize,
         f: *mut fmi3DependencyKind, g: usize);
    enter_configuration_mode = "fmi3EnterConfigurationMode", "the FMU has no structural parameters" ();
    exit_configuration_mode = "fmi3ExitConfigurationMode", "the FMU has no structural parameters" ();
    get_interval_decimal = "fmi3GetIntervalDecimal", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *mut fmi3Float64, e: *mut fmi3IntervalQualifier);
    get_interval_fraction = "fmi3GetIntervalFraction", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *mut fmi3UInt64, e: *mut fmi3UInt64,
         f: *mut fmi3IntervalQualifier);
    get_shift_decimal = "fmi3GetShiftDecimal", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *mut fmi3Float64);
    get_shift_fraction = "fmi3GetShiftFraction", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *mut fmi3UInt64, e: *mut fmi3UInt64);
    set_interval_decimal = "fmi3SetIntervalDecimal", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *const fmi3Float64);
    set_interval_fraction = "fmi3SetIntervalFraction", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *const fmi3UInt64, e: *const fmi3UInt64);
    set_shift_decimal = "fmi3SetShiftDecimal", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *const fmi3Float64);
    set_shift_fraction = "fmi3SetShiftFraction", "the FMU has no clocks"
        (a: *const fmi3ValueReference, b: usize, d: *const fmi3UInt64, e: *const fmi3UInt64);
    evaluate_discrete_states = "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates=\"false\"" ();
    activate_model_partition = "fmi3ActivateModelPartition", "the FMU offers no Scheduled Execution"
        (a: fmi3ValueReference, b: fmi3Float64);
}
