//! FMI 3.0 call sequences against the battery FMU's exported functions: see calls3.rs.
#![no_main]
#![allow(non_snake_case)]

#[path = "calls3.rs"]
mod calls3;

use libfuzzer_sys::fuzz_target;
use std::sync::LazyLock;

type M = powertrain::models::battery::BatteryFmu;
powertrain::export_fmi3!(powertrain::models::battery::BatteryFmu);

static TOKEN: LazyLock<String> = LazyLock::new(|| powertrain::description::guid::<M>().unwrap());

fuzz_target!(|session: calls3::Session| {
    calls3::session::<M>(&api3!(), &TOKEN, None, session);
});
