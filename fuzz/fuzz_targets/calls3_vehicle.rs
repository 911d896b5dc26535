//! FMI 3.0 call sequences against the vehicle FMU's exported functions: see calls3.rs.
#![no_main]
#![allow(non_snake_case)]

#[path = "calls3.rs"]
mod calls3;

use libfuzzer_sys::fuzz_target;
use std::sync::LazyLock;

type M = powertrain::models::electric_vehicle::ElectricVehicle;
powertrain::export_fmi3!(powertrain::models::electric_vehicle::ElectricVehicle);

static TOKEN: LazyLock<String> = LazyLock::new(|| powertrain::description::guid::<M>().unwrap());

fuzz_target!(|session: calls3::Session| {
    calls3::session::<M>(&api3!(), &TOKEN, Some("data/cycles"), session);
});
