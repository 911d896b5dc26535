//! A loop of fmi2DoStep calls for profiling (valgrind --tool=callgrind).
#[path = "../tests/common/mod.rs"]
mod common;
fn main() {
    let fmu = common::load("battery-fmu", "Battery", "Battery");
    let inst = fmu.instantiate_with("profile", &fmu.guid, None, false).unwrap();
    inst.start();
    inst.set("current", 1e-3);
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let t0 = std::time::Instant::now();
    for k in 0..n {
        assert_eq!(inst.step(k as f64, 1.0), common::OK);
    }
    println!("{:.1} ns per doStep", t0.elapsed().as_nanos() as f64 / n as f64);
}
