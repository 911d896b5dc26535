//! Build-time tooling, not linked into the FMU binaries: the list of FMUs and the packager, the
//! reference results of the cross-check cases and their plots, the SSP system files of the composite cars, and the motor's steady-state
//! characterization (the default maps). Behind the `tools` feature,
//! which the `fmus/` crates turn off.

pub mod characterize;
pub mod cross_check;
pub mod packaging;
pub mod plot;
pub mod ssp;
pub mod terminals;
