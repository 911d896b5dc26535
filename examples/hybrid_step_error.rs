//! How the HybridVehicle's fuel moves with its internal step: every strategy on the NEDC, FTP-75,
//! NYCC and US06 against a 1 ms run (fuel, charge-corrected fuel, engine starts, trace error).
//! `hybrid_step_error [step ...]` (default 0, the strategy's own): one line per run and the worst
//! relative error per step. STRATEGY=N runs one strategy; ENGINE=FC_INSIGHT the other engine map
//! and OVERRUN=F its over-running torque as a fraction of full load (the section 3.7 variants).
use powertrain::model::{initialized, step_over, Model, Resources};
use powertrain::models::engine::EngineMap;
use powertrain::models::hybrid_vehicle::HybridVehicle;
use powertrain::tools::packaging::spec;
use powertrain::vehicle::hybrid_strategy::HybridStrategy;
use powertrain::vehicle::reference::Cycle;

fn main() {
    let steps: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let steps = if steps.is_empty() { vec![0.0] } else { steps };
    let env = Resources(spec("HybridVehicle").unwrap().resource_dir().unwrap());
    use HybridStrategy::*;
    let strategies = [PureIce, StartStop, FullHybrid, SimpleHybrid, FullHybridNoRegeneration];
    let cycles = [(Cycle::Nedc, 1180.0), (Cycle::Ftp75, 1874.0), (Cycle::Nycc, 598.0), (Cycle::Us06, 600.0)];
    let only: Option<i32> = std::env::var("STRATEGY").ok().and_then(|s| s.parse().ok());
    let run = |st: HybridStrategy, cycle: (Cycle, f64), h: f64| {
        let mut v: HybridVehicle = initialized(&env, |v: &mut HybridVehicle| {
            v.car.split.strategy = st;
            v.car.reference.cycle_choice = cycle.0;
            v.car.internal_step = h;
            if std::env::var("ENGINE").is_ok_and(|e| e == "FC_INSIGHT") {
                v.engine.map_choice = EngineMap::Insight;
            }
            if let Some(f) = std::env::var("OVERRUN").ok().and_then(|f| f.parse().ok()) {
                v.engine.overrun_fraction = f;
            }
        })
        .unwrap();
        let t0 = std::time::Instant::now();
        step_over(&mut v, 0.0, cycle.1, &env).unwrap();
        let el = t0.elapsed().as_secs_f64();
        v.update_outputs();
        (
            v.engine.fuel_mass,
            v.out.corrected_fuel,
            v.engine.restarts,
            v.car.out.error_rms,
            v.car.step_length(),
            el,
        )
    };
    let mut worst = vec![(0.0f64, String::new()); steps.len()];
    for st in strategies {
        if only.is_some_and(|s| s != st as i32) {
            continue;
        }
        for cycle in cycles {
            let (f, c, n, e, _, _) = run(st, cycle, 1e-3);
            let mut line = format!("{:?} {:?} (1 ms: {:.2} g, {n} starts):", st, cycle.0, f * 1e3);
            for (k, &h) in steps.iter().enumerate() {
                let (a, b, m, r, used, el) = run(st, cycle, h);
                let (ef, ec) = ((a - f) / f, (b - c) / c);
                line += &format!(
                    "  {:.1} ms: {ef:+.1e} / {ec:+.1e}, {m} starts, rms {:+.3} km/h, {:.0} ms",
                    used * 1e3,
                    (r - e) * 3.6,
                    el * 1e3
                );
                let w = ef.abs().max(ec.abs());
                if w > worst[k].0 {
                    worst[k] = (w, format!("{st:?} {:?}", cycle.0));
                }
            }
            println!("{line}");
        }
    }
    for (h, (e, w)) in steps.iter().zip(worst) {
        println!("internal step {h}: worst {e:.2e} at {w}");
    }
}
