//! NEDCs of a car FMU, each in one doStep, for profiling (perf, or valgrind --tool=callgrind):
//! `profile_vehicle [repeats] [hybrid] [strategy=N] [per-second] [ftp75]` (the ElectricVehicle,
//! or the HybridVehicle, with strategy N; one doStep, or one a second as a host's communication;
//! the NEDC or the FTP-75);
//! the build and the loading stay outside the loop.
#[path = "../tests/common/mod.rs"]
mod common;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let repeats: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let hybrid = args.iter().any(|a| a == "hybrid");
    let per_second = args.iter().any(|a| a == "per-second");
    let (cycle, duration, name) =
        if args.iter().any(|a| a == "ftp75") { (5, 1874.0, "FTP-75") } else { (1, 1180.0, "NEDC") };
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
        assert_eq!(inst.setup(0.0), common::OK);
        assert_eq!(inst.enter(), common::OK);
        assert_eq!(inst.set_int("cycle", cycle), common::OK);
        if let Some(n) = args.iter().find_map(|a| a.strip_prefix("strategy=")) {
            assert_eq!(inst.set_int("strategy", n.parse().unwrap()), common::OK);
        }
        assert_eq!(inst.exit(), common::OK);
        let h = if per_second { 1.0 } else { duration };
        let t0 = std::time::Instant::now();
        for k in 0..(duration / h) as usize {
            assert_eq!(inst.step(k as f64 * h, h), common::OK);
        }
        println!(
            "{name}, {}: {:.2} ms, {output} {}",
            if per_second { "a doStep per second" } else { "one doStep" },
            t0.elapsed().as_secs_f64() * 1e3,
            inst.get(output)
        );
    }
}
