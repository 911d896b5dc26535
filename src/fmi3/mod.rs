//! The generic FMI 3.0 co-simulation layer: a second C face on the same instance as FMI 2.0
//! (`crate::fmi2::instance`, which holds the state machine, the value checks, the stepping and
//! the FMU states for both). It knows the standard and nothing about vehicles: any type
//! implementing `crate::model::Model` becomes an FMI 3.0 FMU through `export_fmi3!`, from the
//! same declarations, in the same shared library as its FMI 2.0 symbols.
//!
//! What FMI 3.0 adds and this layer does: one value reference per variable across all types
//! (0 is `time`, the independent variable), enumerations read and written as Int64, a
//! `lastSuccessfulTime` and a `terminateSimulation` flag out of every step, and an error that
//! leaves the instance in Terminated. What it does not (event mode, early return, intermediate
//! update, clocks, configuration mode, derivatives) is refused with the capability flag named.

pub mod abi;
#[macro_use]
pub mod export;
pub mod kinds;
pub mod state;
pub mod types;
