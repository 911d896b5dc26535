//! The FMU models: each implements `crate::model::Model`, declares its variables once, and
//! composes components from `crate::physics`. One file per exported FMU (plus its documentation
//! page, `<model>.html`); nothing here knows about C.

pub mod battery;
pub mod electric_chassis;
pub mod electric_vehicle;
pub mod engine;
pub mod hybrid_chassis;
pub mod hybrid_vehicle;
pub mod motor;
