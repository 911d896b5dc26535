//! How the ElectricVehicle's cycle consumption moves with its internal step: every configuration
//! of the section 2.6 study at three transmission ratios, each cycle against a 1 ms run.
//! `ev_step_error [step ...]` (default 0 (automatic) 0.02 0.05 0.1; EV_RATIOS="2.5 4.5 7"):
//! prints the worst relative error per step.
use powertrain::model::{initialized, step_over, Model, Resources};
use powertrain::models::electric_vehicle::ElectricVehicle;
use powertrain::tools::packaging::repository_root;
use powertrain::vehicle::electric_car::TorqueSplit;
use powertrain::vehicle::motors::MotorChoice;
use powertrain::vehicle::reference::Cycle;

fn main() {
    let steps: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let steps = if steps.is_empty() { vec![0.0, 0.02, 0.05, 0.1] } else { steps };
    let env = Resources(repository_root().join("data/cycles"));
    // EV_RATIOS="2.5 4.5 7" (the default) or others
    let ratios: Vec<f64> = std::env::var("EV_RATIOS")
        .unwrap_or("2.5 4.5 7".into())
        .split_whitespace()
        .filter_map(|s| s.parse().ok())
        .collect();
    use MotorChoice::{None as No, Tmk0175_050 as A, Tmk0175_100 as B};
    use TorqueSplit::{Em1First as S1, Proportional as S2};
    let configurations = [(B, No, S1), (A, B, S1), (B, A, S1), (B, B, S1), (B, A, S2), (B, B, S2)];
    let cycles = [(Cycle::Nedc, 1180.0), (Cycle::Nycc, 598.0), (Cycle::Ftp75, 1874.0), (Cycle::Jpn15, 231.0)];
    let run = |c: (MotorChoice, MotorChoice, TorqueSplit), ratio: f64, cycle: (Cycle, f64), h: f64| {
        let mut v: ElectricVehicle = initialized(&env, |v: &mut ElectricVehicle| {
            v.motors[0].choice = c.0;
            v.motors[1].choice = c.1;
            v.car.strategy = c.2;
            v.car.driveline.ratio = ratio;
            v.car.reference.cycle_choice = cycle.0;
            v.car.internal_step = h;
        })
        .unwrap();
        step_over(&mut v, 0.0, cycle.1, &env).unwrap();
        v.update_outputs();
        (v.car.out.wh_per_km_net, v.car.out.wh_per_km_drawn, v.car.step)
    };
    let mut worst = vec![(0.0f64, String::new()); steps.len()];
    for c in configurations {
        for &ratio in &ratios {
            for cycle in cycles {
                let (r, r0, _) = run(c, ratio, cycle, 1e-3);
                let mut line = format!("{:?} {ratio} {:?}:", (c.0 as i32, c.1 as i32, c.2 as i32), cycle.0);
                for (k, &h) in steps.iter().enumerate() {
                    let (a, a0, used) = run(c, ratio, cycle, h);
                    let e = ((a - r) / r).abs().max(((a0 - r0) / r0).abs());
                    line += &format!(" {used:.3}: {e:.1e}");
                    if e > worst[k].0 {
                        worst[k] = (e, format!("{:?} {ratio} {:?}", (c.0 as i32, c.1 as i32), cycle.0));
                    }
                }
                println!("{line}");
            }
        }
    }
    for (h, (e, w)) in steps.iter().zip(worst) {
        println!("internal step {h}: worst {e:.2e} at {w}");
    }
}
