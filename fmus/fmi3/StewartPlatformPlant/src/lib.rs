//! StewartPlatformPlant.fmu's shared library for FMI 3.0: the generic FMI 3.0 functions over the same model
//! type, and so the same variable table, as the FMI 2.0 library.

fmi3::export_fmu3!(srspm_fmus::StewartPlatformPlant);
