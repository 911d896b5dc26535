//! FMI call sequences against the engine FMU's exported functions: see calls.rs.
#![no_main]
#![allow(non_snake_case)]

#[path = "calls.rs"]
mod calls;

use libfuzzer_sys::fuzz_target;
use std::sync::LazyLock;

powertrain::export_fmi2!(powertrain::models::engine::EngineFmu);

static GUID: LazyLock<String> =
    LazyLock::new(|| powertrain::description::guid::<powertrain::models::engine::EngineFmu>().unwrap());

fuzz_target!(|session: calls::Session| {
    calls::session::<powertrain::models::engine::EngineFmu>(&api!(), &GUID, Some("data/engines"), session);
});
