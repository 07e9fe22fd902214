//! Generic FMI 2.0 Co-Simulation layer. Knows nothing of any particular model.
