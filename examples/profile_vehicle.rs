//! NEDCs of a car FMU, each in one doStep, for profiling (perf, or valgrind --tool=callgrind):
//! `profile_vehicle [repeats] [hybrid]` (the ElectricVehicle, or the HybridVehicle); the build
//! and the loading stay outside the loop.
#[path = "../tests/common/mod.rs"]
mod common;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let repeats: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let hybrid = args.iter().any(|a| a == "hybrid");
    let (fmu, resources, output) = if hybrid {
        powertrain::tools::packaging::spec("HybridVehicle").and_then(|s| s.resource_dir()).unwrap();
        (
            common::load("hybrid-vehicle-fmu", "HybridVehicle", "HybridVehicle"),
            "target/resources/HybridVehicle",
            "fuelConsumption",
        )
    } else {
        (
            common::load("electric-vehicle-fmu", "ElectricVehicle", "ElectricVehicle"),
            "data/cycles",
            "consumption",
        )
    };
    let uri = format!("file://{}/{resources}", env!("CARGO_MANIFEST_DIR"));
    for _ in 0..repeats {
        let inst = fmu.instantiate_with("profile", &fmu.guid, Some(&uri), false).unwrap();
        inst.start();
        let t0 = std::time::Instant::now();
        assert_eq!(inst.step(0.0, 1180.0), common::OK);
        println!(
            "NEDC in one doStep: {:.1} ms, {output} {}",
            t0.elapsed().as_secs_f64() * 1e3,
            inst.get(output)
        );
    }
}
