//! FMI 2.0 Co-Simulation FMU of the acsim aircraft models (see `issues show 5`).
#![warn(missing_docs)]
