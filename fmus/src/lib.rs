//! Binding: one variable table per FMU, the single source of value references, start values, units and modelDescription.xml.
