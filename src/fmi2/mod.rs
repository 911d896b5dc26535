//! The generic FMI 2.0 co-simulation layer. It knows the standard and nothing about vehicles:
//! any type implementing `crate::model::Model` becomes an FMU through `export_fmi2!`.

pub mod abi;
#[macro_use]
pub mod export;
pub mod instance;
pub mod logger;
pub mod snapshot;
pub mod state;
pub mod tables;
pub mod types;
pub mod uri;
