//! How a host's communication step moves the HybridVehicle's fuel: the FTP-75 and the NYCC
//! stepped at 1 s, 0.1 s and 20 ms against the same car in one doStep, relative fuel and engine
//! starts. `hybrid_host_steps [STRATEGY]` (1 to 5, default 5).
use powertrain::model::{initialized, step_over, Resources};
use powertrain::models::hybrid_vehicle::HybridVehicle;
use powertrain::tools::packaging::spec;
use powertrain::vehicle::hybrid_strategy::HybridStrategy;
use powertrain::vehicle::reference::Cycle;

fn main() {
    let env = Resources(spec("HybridVehicle").unwrap().resource_dir().unwrap());
    use HybridStrategy::*;
    let n: usize =
        std::env::args().nth(1).and_then(|s| s.parse().ok()).filter(|n| (1..=5).contains(n)).unwrap_or(5);
    let st = [PureIce, StartStop, FullHybrid, SimpleHybrid, FullHybridNoRegeneration][n - 1];
    for (cycle, duration) in [(Cycle::Ftp75, 1874.0), (Cycle::Nycc, 598.0)] {
        let run = |h: f64| {
            let mut v: HybridVehicle = initialized(&env, |v: &mut HybridVehicle| {
                v.car.split.strategy = st;
                v.car.reference.cycle_choice = cycle;
            })
            .unwrap();
            for k in 0..(duration / h).round() as usize {
                step_over(&mut v, k as f64 * h, h, &env).unwrap();
            }
            (v.engine.fuel_mass, v.engine.restarts)
        };
        let (f0, n0) = run(duration);
        let mut line = format!("{st:?} {cycle:?}: one doStep {:.2} g, {n0} starts;", f0 * 1e3);
        for h in [1.0, 0.1, 0.02] {
            let (f, n) = run(h);
            line += &format!("  {h} s: {:+.1e} ({n} starts)", (f - f0) / f0);
        }
        println!("{line}");
    }
}
