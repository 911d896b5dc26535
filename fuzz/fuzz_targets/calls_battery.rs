//! FMI call sequences against the battery FMU's exported functions: see calls.rs.
#![no_main]
#![allow(non_snake_case)]

#[path = "calls.rs"]
mod calls;

use libfuzzer_sys::fuzz_target;
use std::sync::LazyLock;

powertrain::export_fmi2!(powertrain::models::battery::BatteryFmu);

static GUID: LazyLock<String> =
    LazyLock::new(|| powertrain::description::guid::<powertrain::models::battery::BatteryFmu>().unwrap());

fuzz_target!(|session: calls::Session| {
    calls::session::<powertrain::models::battery::BatteryFmu>(&api!(), &GUID, None, session);
});
