//! FMI 2.0 co-simulation FMUs of the powertrain models of a thesis on electric and hybrid cars.
//!
//! Layers, from the host inward: `fmi2` (the C ABI, the state machine, FMU states; generic over
//! `model::Model`), `description` (modelDescription.xml and documentation from the declarations
//! in `variables`), and `models` (the physics, pure Rust, unit-tested on its own).

pub mod characterize;
pub mod description;
pub mod fmi2;
pub mod model;
pub mod models;
pub mod packaging;
pub mod units;
pub mod variables;
