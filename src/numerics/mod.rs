//! Numerical building blocks shared by the physics: lookup tables with checked CSV reading, and
//! exact solutions of two-state linear systems.

pub mod linear2;
pub mod table;
