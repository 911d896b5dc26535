//! FMI call sequences against the motor FMU's exported functions: see calls.rs.
#![no_main]
#![allow(non_snake_case)]

#[path = "calls.rs"]
mod calls;

use libfuzzer_sys::fuzz_target;
use std::sync::LazyLock;

powertrain::export_fmi2!(powertrain::models::motor::MotorFmu);

static GUID: LazyLock<String> =
    LazyLock::new(|| powertrain::description::guid::<powertrain::models::motor::MotorFmu>().unwrap());

fuzz_target!(|session: calls::Session| {
    calls::session::<powertrain::models::motor::MotorFmu>(&api!(), &GUID, Some("data/motors"), session);
});
