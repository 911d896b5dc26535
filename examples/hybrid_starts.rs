//! The HybridVehicle's engine starts on a cycle, and how many are restarts within a second of a
//! stop: `hybrid_starts STRATEGY STEP [nycc|ftp75|nedc] [overrun=F] [all]` (STEP the uniform
//! internal step in seconds, 0 the strategy's own pieces, stepped by 1 ms communication steps
//! then; F the engine's over-running torque as a fraction of its full load, 0.1 by default; `all`
//! lists every start, else only the restarts).
use powertrain::model::{initialized, step_over, Model, Resources};
use powertrain::models::hybrid_vehicle::HybridVehicle;
use powertrain::tools::packaging::spec;
use powertrain::vehicle::hybrid_strategy::HybridStrategy;
use powertrain::vehicle::machine::Crank;
use powertrain::vehicle::reference::Cycle;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "hybrid_starts STRATEGY(1-5) STEP [nycc|ftp75|nedc] [overrun=F] [all]";
    let overrun: Option<f64> =
        args.iter().find_map(|a| a.strip_prefix("overrun=")).map(|f| f.parse().expect(usage));
    let strategy: usize =
        args.get(1).and_then(|s| s.parse().ok()).filter(|n| (1..=5).contains(n)).expect(usage);
    let h: f64 = args.get(2).and_then(|s| s.parse().ok()).expect(usage);
    let (cycle, duration) = match args.get(3).map(String::as_str) {
        Some("nycc") => (Cycle::Nycc, 598.0),
        Some("nedc") => (Cycle::Nedc, 1180.0),
        _ => (Cycle::Ftp75, 1874.0),
    };
    use HybridStrategy::*;
    let st = [PureIce, StartStop, FullHybrid, SimpleHybrid, FullHybridNoRegeneration][strategy - 1];
    let env = Resources(spec("HybridVehicle").unwrap().resource_dir().unwrap());
    let mut v: HybridVehicle = initialized(&env, |v: &mut HybridVehicle| {
        v.car.split.strategy = st;
        v.car.reference.cycle_choice = cycle;
        v.car.internal_step = h;
        if let Some(f) = overrun {
            v.engine.overrun_fraction = f;
        }
    })
    .unwrap();
    // communication steps of the internal step, or of 1 ms with the car's own pieces
    let dt = if h > 0.0 { h } else { 1e-3 };
    let (mut was, mut stopped_at) = (v.engine.running(), f64::NEG_INFINITY);
    let mut starts = vec![];
    for k in 0..(duration / dt).round() as usize {
        let t = k as f64 * dt;
        step_over(&mut v, t, dt, &env).unwrap();
        let running = v.engine.running();
        if running && !was {
            starts.push((t + dt, t + dt - stopped_at, v.car.driveline.v * 3.6));
        }
        if !running && was {
            stopped_at = t + dt;
        }
        was = running;
    }
    v.update_outputs();
    let restarts = starts.iter().filter(|s| s.1 < 1.0).count();
    println!(
        "{st:?} {cycle:?} at {}: {} starts, {restarts} within 1 s of a stop, fuel {:.3} g",
        if h > 0.0 { format!("{} ms", h * 1e3) } else { "its own pieces".into() },
        starts.len(),
        v.engine.fuel_mass * 1e3
    );
    let all = args.iter().any(|a| a == "all");
    for (t, gap, kmh) in starts.iter().filter(|s| all || s.1 < 1.0) {
        println!("  start at {t:.3} s, {gap:.3} s after a stop, at {kmh:.2} km/h");
    }
}
