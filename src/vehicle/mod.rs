//! The parts the car FMUs share, between the FMU models and the physics: where the reference
//! speed comes from, the missions, the motor places, the DC link, and the energy ledger. They
//! compose physics components and component FMU models (Motor, Battery) unchanged, and know
//! nothing about C.

pub mod clutch_mode;
pub mod dc_link;
pub mod declarations;
pub mod electric_car;
pub mod engine_shaft;
pub mod gear_shift;
pub mod hybrid_car;
pub mod hybrid_strategy;
pub mod ledger;
pub mod machine;
pub mod mission;
pub mod motors;
pub mod ports;
pub mod reference;
pub mod torque_split;
