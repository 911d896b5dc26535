//! The physics: pure Rust, no FFI and no FMI. Component models are small modules named after
//! what they model; an FMU's model (`battery::BatteryFmu`) composes them and declares its variables.

pub mod battery;
pub mod combustion;
pub mod drive_cycle;
pub mod driver;
pub mod electric_vehicle;
pub mod engine;
pub mod linear2;
pub mod motor;
pub mod motor_map;
pub mod pm_motor;
pub mod road_load;
pub mod table;
pub mod thermal;
pub mod torque_split;
pub mod tremblay;
