//! The physics: pure Rust components named after what they model, with no FFI and no FMI types.
//! The FMU models in `crate::models` compose them; tests check them on their own.

pub mod clutch_driveline;
pub mod combustion;
pub mod dc_source;
pub mod drive_cycle;
pub mod driveline;
pub mod driver;
pub mod fuzzy;
pub mod gearbox;
pub mod motor_map;
pub mod pack_power;
pub mod pm_motor;
pub mod road_load;
pub mod thermal;
pub mod tremblay;
pub mod tyre;
