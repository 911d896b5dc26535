//! The HybridVehicle's pack: its power window in the motor's limits on packs of every size the
//! ranges allow, and, with the default pack, what the thesis' text says of the SOC on the NEDC.

use super::tests_support::*;
use super::*;
use crate::physics::tremblay::{NCR18650B, NCR18650B_RATINGS};
use crate::vehicle::hybrid_strategy::HybridStrategy;
use crate::vehicle::reference::Cycle;

/// A pack to try: cells in series and in parallel, the NCR18650B (else the default cell), and
/// whether the voltage scale keeps the motor's 850 V at the pack's nominal voltage (else the
/// default scale, as a user who changes only the cell count).
struct Pack {
    series: i32,
    parallel: i32,
    ncr: bool,
    scaled: bool,
}

impl Pack {
    fn apply(&self, v: &mut HybridVehicle) {
        let b = &mut v.dc.battery;
        if self.ncr {
            (b.cell, b.ratings) = (NCR18650B.identify().unwrap(), NCR18650B_RATINGS);
        }
        (b.n_series, b.n_parallel) = (self.series, self.parallel);
        if self.scaled {
            let nominal = if self.ncr { 3.6 } else { 3.3 };
            v.dc.voltage_scale = 850.0 / (nominal * self.series as f64);
        }
    }
}

/// Drives `cycle` with `strategy` on `pack`: Err with the reason when initialization refuses
/// the pack; else the car, and the worst excess of a step's pack power over the window the step
/// started with, in W. The motor's reference is held at the window's edge and a step that
/// leaves it is taken again with one that meets it, from the present current; what is left is
/// the current loop's own transient (its integrator lags a back-EMF that moves from step to
/// step, and a start's current step), a fraction of a percent of the default pack's window.
fn drive(pack: &Pack, strategy: HybridStrategy, cycle: Cycle) -> Result<(HybridVehicle, f64), String> {
    let env = Both::env();
    let mut v = crate::model::initialized(&env, |v: &mut HybridVehicle| {
        pack.apply(v);
        v.car.split.strategy = strategy;
        v.car.reference.cycle_choice = cycle;
    })?;
    let dt = v.car.step_length();
    let stop = v.car.reference.cycle.as_ref().unwrap().duration();
    let mut excess = 0.0f64;
    for k in 0..(stop / dt).round() as usize {
        let w = v.dc.battery.window;
        let t = k as f64 * dt;
        v.step(t, dt, &env).unwrap_or_else(|e| panic!("{strategy:?} {cycle:?} at {t} s: {e:?}"));
        let p = v.dc.battery.power;
        excess = excess.max((p - w.max) / w.max.max(1.0)).max((w.min - p) / (-w.min).max(1.0));
    }
    v.update_outputs();
    Ok((v, excess))
}

#[test]
fn every_pack_in_range_drives_the_cycles_with_every_strategy_or_is_refused_with_its_reason() {
    let packs = [
        // the default, one string of 60 cells
        Pack { series: 60, parallel: 1, ncr: false, scaled: false },
        // the energy cell of the first pack, one string: its 6.5 A rating holds the motor to 2 kW
        Pack { series: 96, parallel: 1, ncr: true, scaled: false },
        // a small one (ten cells, 86 Wh, which the pure-ICE car runs down to the 50 % limit and
        // then stalls at idle and restarts), and the largest the ranges allow
        Pack { series: 10, parallel: 1, ncr: false, scaled: true },
        Pack { series: 10000, parallel: 10000, ncr: false, scaled: true },
        Pack { series: 60, parallel: 10000, ncr: false, scaled: false },
    ];
    for pack in &packs {
        let mut worst = 0.0f64;
        for cycle in [Cycle::Nedc, Cycle::Ftp75, Cycle::Us06] {
            for st in EVERY_STRATEGY {
                let what = format!("{}s{}p {st:?} {cycle:?}", pack.series, pack.parallel);
                let (v, excess) = drive(pack, st, cycle).unwrap_or_else(|e| panic!("{what}: refused: {e}"));
                worst = worst.max(excess);
                println!("{what}: worst excess over the window {:.2} %", 100.0 * excess);
                assert_books_close(&v, &what);
                assert!(
                    v.car.ledger.distance > 0.9 * v.car.reference.cycle.as_ref().unwrap().distance(),
                    "{what}"
                );
            }
        }
        // the default pack to 1 % of its window; a pack whose window is a few kilowatts takes an
        // engine start's or a gear change's current step as a transient of up to a third of it
        // (ten cells, the full hybrids on the NEDC: the charging current's step as the engine
        // takes its best point again at the end of the ECE's decelerations, 31 %)
        let bound = if pack.series == 60 && pack.parallel == 1 { 0.01 } else { 0.35 };
        assert!(worst < bound, "{}s{}p: {worst}", pack.series, pack.parallel);
    }
    // refused at initialization, with what to change
    let refused = [
        (Pack { series: 1, parallel: 1, ncr: false, scaled: true }, "the pack cannot crank the engine"),
        (Pack { series: 2, parallel: 1, ncr: false, scaled: true }, "the pack cannot crank the engine"),
        (Pack { series: 1, parallel: 1, ncr: false, scaled: false }, "the pack cannot hold the motor"),
        (Pack { series: 24, parallel: 4, ncr: true, scaled: false }, "the pack cannot hold the motor"),
    ];
    for (pack, why) in refused {
        let e = drive(&pack, HybridStrategy::FullHybrid, Cycle::Nedc).err().unwrap();
        assert!(e.contains(why), "{}s{}p: {e}", pack.series, pack.parallel);
    }
}

#[test]
fn the_motor_is_held_to_what_the_pack_gives_not_to_e2_over_4r() {
    // The first pack's energy cell in one string of 96: about 2.3 kW by its rating, against the
    // motor's 15.9 kW: the full hybrid on the FTP-75 asks for more, and gets the window.
    let pack = Pack { series: 96, parallel: 1, ncr: true, scaled: false };
    let mut at_edge = 0usize;
    let v = crate::model::initialized(&Both::env(), |v: &mut HybridVehicle| {
        pack.apply(v);
        v.car.split.strategy = HybridStrategy::FullHybrid;
        v.car.reference.cycle_choice = Cycle::Ftp75;
    })
    .unwrap();
    let b = &v.dc.battery;
    // the window by hand: 6.5 A x (E - R 6.5 A), E = 96 E(x0) and R = 96 R_cell
    let (e, r) = (96.0 * b.cell.ocv((1.0 - b.soc0) * b.cell.q), 96.0 * b.cell.r);
    assert!((b.window.max - 6.5 * (e - r * 6.5)).abs() < 1e-9 * b.window.max, "{:?}", b.window);
    assert!(b.window.max < 0.3 * (0.9 * e * e / (4.0 * r)));
    let mut v = v;
    let (env, dt) = (Both::env(), v.car.step_length());
    for k in 0..(1874.0 / dt) as usize {
        let w = v.dc.battery.window;
        v.step(k as f64 * dt, dt, &env).unwrap();
        if v.dc.battery.power > 0.98 * w.max {
            at_edge += 1;
        }
    }
    assert!(at_edge > 100, "the window binds ({at_edge} steps at its edge)");
}

/// The NEDC with full-electric mode off (the thesis' Figures 3.7.9 and 3.7.10): the SOC after
/// each internal step, and the motor's electric power.
fn nedc_without_electric_mode(strategy: HybridStrategy) -> (HybridVehicle, Vec<(f64, f64, f64)>) {
    let mut trace = Vec::new();
    let env = Both::env();
    let mut v = car(|v| {
        v.car.split.strategy = strategy;
        v.car.split.electric_speed.zero = 0.0;
    });
    let dt = v.car.step_length();
    for k in 0..(1180.0 / dt).round() as usize {
        let e0 = v.motor().total.electric;
        v.step(k as f64 * dt, dt, &env).unwrap();
        trace.push(((k + 1) as f64 * dt, v.battery().soc, (v.motor().total.electric - e0) / dt));
    }
    v.update_outputs();
    (v, trace)
}

#[test]
fn with_the_default_pack_the_nedc_fills_it_as_the_thesis_text_says() {
    // Simple hybrid: the regenerated energy charges the pack close to the 90 % the fuzzy limits
    // allow within the cycle (here to within 5 %); it is then used for boosts.
    let (v, trace) = nedc_without_electric_mode(HybridStrategy::SimpleHybrid);
    let top = trace.iter().fold(0.0f64, |m, p| m.max(p.1));
    println!("simple hybrid: SOC {} -> top {top:.3} -> {:.3}", v.battery().soc0, v.battery().soc);
    assert!(top > 0.85 && top <= 0.9, "{top}");
    assert_books_close(&v, "simple hybrid");
    // Full hybrid: recharged faster, up to the highest SOC the limits allow; there neither the
    // engine's best point nor regeneration can be used: engine-only torque with start&stop, the
    // motor neither charging nor driving (its power no more than its no-load losses).
    let (v, trace) = nedc_without_electric_mode(HybridStrategy::FullHybrid);
    let top = trace.iter().fold(0.0f64, |m, p| m.max(p.1));
    let reached = trace.iter().find(|p| p.1 > top - 0.01).unwrap().0;
    let at_top: Vec<_> = trace.iter().filter(|p| p.0 > reached && p.0 < 780.0 && p.1 > top - 0.01).collect();
    let charging: f64 = at_top.iter().map(|p| (-p.2).max(0.0)).sum::<f64>() / at_top.len() as f64;
    println!(
        "full hybrid: top {top:.3} reached at {reached:.0} s, then {} s of the urban part within 1 %, mean charging power {charging:.0} W",
        at_top.len() as f64 * v.car.step_length()
    );
    assert!(top > 0.87 && reached < 400.0, "{top} at {reached} s");
    assert!(at_top.len() as f64 * v.car.step_length() > 300.0);
    assert!(charging < 300.0, "{charging} W");
    assert!(v.engine.restarts > 5, "start&stop");
    assert_books_close(&v, "full hybrid");
}
