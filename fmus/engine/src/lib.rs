//! The Engine FMU: this crate only names its model; everything else is the shared FMI layer.
#![allow(non_snake_case)]
powertrain::export_fmi2!(powertrain::models::engine::EngineFmu);
powertrain::export_fmi3!(powertrain::models::engine::EngineFmu);
