//! FMI call sequences against the vehicle FMU's exported functions: see calls.rs.
#![no_main]
#![allow(non_snake_case)]

#[path = "calls.rs"]
mod calls;

use libfuzzer_sys::fuzz_target;
use std::sync::LazyLock;

powertrain::export_fmi2!(powertrain::models::electric_vehicle::ElectricVehicle);

static GUID: LazyLock<String> = LazyLock::new(|| {
    powertrain::description::guid::<powertrain::models::electric_vehicle::ElectricVehicle>().unwrap()
});

fuzz_target!(|session: calls::Session| {
    calls::session::<powertrain::models::electric_vehicle::ElectricVehicle>(
        &api!(),
        &GUID,
        Some("data/cycles"),
        session,
    );
});
