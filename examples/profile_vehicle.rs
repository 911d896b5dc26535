//! NEDCs of the ElectricVehicle, each in one doStep, for profiling (perf, or valgrind
//! --tool=callgrind): `profile_vehicle [repeats]`; the build and the loading stay outside the loop.
#[path = "../tests/common/mod.rs"]
mod common;
fn main() {
    let fmu = common::load("electric-vehicle-fmu", "ElectricVehicle", "ElectricVehicle");
    let uri = format!("file://{}/data/cycles", env!("CARGO_MANIFEST_DIR"));
    let repeats: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    for _ in 0..repeats {
        let inst = fmu.instantiate_with("profile", &fmu.guid, Some(&uri), false).unwrap();
        inst.start();
        let t0 = std::time::Instant::now();
        assert_eq!(inst.step(0.0, 1180.0), common::OK);
        println!(
            "NEDC in one doStep: {:.1} ms, {} Wh/km",
            t0.elapsed().as_secs_f64() * 1e3,
            inst.get("consumption") / 3.6
        );
    }
}
