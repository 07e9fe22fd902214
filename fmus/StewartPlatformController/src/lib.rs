//! StewartPlatformController.fmu's shared library: the generic FMI 2.0 CS functions over the binding.

fmi2::export_fmu!(srspm_fmus::StewartPlatformController);
