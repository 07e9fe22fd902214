//! The exported FMI 2.0 CS functions of StewartPlatform.fmu.
