//! FMI 2.0 co-simulation FMUs of the powertrain models of a thesis on electric and hybrid cars.
//!
//! Layers, from the host inward: `fmi2` (the C ABI, the state machine, FMU states; generic over
//! `model::Model`), `description` (modelDescription.xml and documentation from the declarations
//! in `variables`), `models` (one FMU model per file), `physics` and `numerics` (pure Rust,
//! unit-tested on their own). `tools` (packager, characterization) is build-time only.
//! ARCHITECTURE.md at the repository root is the map.

#![deny(unsafe_op_in_unsafe_fn)]
// `!(x > 0.0)` is how the parameter checks refuse NaN as well as the values out of range.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod cases;
pub mod description;
pub mod fmi2;
pub mod fmi3;
pub mod model;
pub mod models;
pub mod numerics;
pub mod physics;
#[cfg(test)]
pub mod test_support;
#[cfg(feature = "tools")]
pub mod tools;
pub mod units;
pub mod variables;
pub mod vehicle;
#[doc(hidden)]
pub use serde as __serde;
