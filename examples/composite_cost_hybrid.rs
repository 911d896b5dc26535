//! What the composite simple hybrid (HybridCar4.ssp: HybridChassis, Engine, Motor with the
//! TMK0175-050, Battery) costs per NEDC in its FMUs alone, as `composite_cost` measures the
//! electric car: the four shared libraries driven through their C API by the leanest Jacobi
//! master (value references looked up once, one get and one set per connection).
//! `composite_cost_hybrid [step_s]`.
#[path = "../tests/common/mod.rs"]
mod common;
use common::*;

fn main() {
    let h: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0.01);
    let root = env!("CARGO_MANIFEST_DIR");
    let uri = |dir: &str| format!("file://{root}/{dir}");
    powertrain::tools::packaging::spec("HybridChassis").and_then(|s| s.resource_dir()).unwrap();
    let fmus = [
        (
            "chassis",
            load("hybrid-chassis-fmu", "HybridChassis", "HybridChassis"),
            "target/resources/HybridChassis",
        ),
        ("engine", load("engine-fmu", "Engine", "Engine"), "data/engines"),
        ("EM", load("motor-fmu", "Motor", "Motor"), "data/motors"),
        ("battery", load("battery-fmu", "Battery", "Battery"), "data"),
    ];
    let inst: Vec<Instance> = fmus
        .iter()
        .map(|(n, f, dir)| f.instantiate_with(n, &f.guid, Some(&uri(dir)), false).unwrap())
        .collect();
    let (chassis, engine, motor, battery) = (&inst[0], &inst[1], &inst[2], &inst[3]);
    assert_eq!(motor.set("internalStep", 0.005), OK);
    assert_eq!(motor.set_int("motorType", 1), OK, "TMK0175_050");
    let d = powertrain::physics::pm_motor::TMK0175_050;
    assert_eq!(chassis.set("EM.J", d.j), OK);
    assert_eq!(chassis.set("EM.mass", d.mass), OK);
    assert_eq!(battery.set_int("pack.nParallel", 4), OK);
    assert_eq!(battery.set("SOC0", 0.7), OK);
    for i in &inst {
        i.start();
    }
    // (from, output, to, input): the wiring of build/ssp/HybridCar4.ssp, Reals
    let wires: Vec<(&Instance, u32, &Instance, u32)> = [
        (chassis, "engine.throttle", engine, "throttle"),
        (chassis, "engine.speed", engine, "speed"),
        (engine, "torque", chassis, "engine.torque"),
        (engine, "fullLoadTorque", chassis, "engine.fullLoadTorque"),
        (engine, "overrunTorque", chassis, "engine.overrunTorque"),
        (engine, "bestTorque", chassis, "engine.bestTorque"),
        (chassis, "EM.torqueReference", motor, "torqueReference"),
        (chassis, "EM.speed", motor, "speed"),
        (chassis, "EM.dcVoltage", motor, "dcVoltage"),
        (motor, "torque", chassis, "EM.torque"),
        (motor, "maxTorque", chassis, "EM.maxTorque"),
        (motor, "minTorque", chassis, "EM.minTorque"),
        (motor, "electricPower", chassis, "EM.electricPower"),
        (motor, "temperature", chassis, "EM.temperature"),
        (chassis, "battery.current", battery, "current"),
        (battery, "voltage", chassis, "battery.voltage"),
        (battery, "SOC", chassis, "battery.SOC"),
        (battery, "temperature", chassis, "battery.temperature"),
    ]
    .into_iter()
    .map(|(a, o, b, i)| (a, a.fmu.vr(o), b, b.fmu.vr(i)))
    .collect();
    // and the one Boolean: chassis.engine.engineOn to engine.engineOn
    let (on_out, on_in) = (chassis.fmu.vr("engine.engineOn"), engine.fmu.vr("engineOn"));
    let n = (1180.0 / h).round() as usize;
    let mut values = vec![0.0; wires.len()];
    let mut on = 0;
    let t0 = std::time::Instant::now();
    for k in 0..n {
        for (v, (a, o, _, _)) in values.iter_mut().zip(&wires) {
            unsafe { (a.api().GetReal)(a.c, o, 1, v) };
        }
        unsafe { (chassis.api().GetBoolean)(chassis.c, &on_out, 1, &mut on) };
        for (v, (_, _, b, i)) in values.iter().zip(&wires) {
            unsafe { (b.api().SetReal)(b.c, i, 1, v) };
        }
        unsafe { (engine.api().SetBoolean)(engine.c, &on_in, 1, &on) };
        for i in &inst {
            assert_eq!(i.step(k as f64 * h, h), OK, "{}", i.last_error());
        }
    }
    let el = t0.elapsed();
    println!(
        "NEDC at {h} s: {n} steps in {:.1} ms ({:.2} us a step): fuel {:.2} g, SOC {:.4}, {} engine starts",
        el.as_secs_f64() * 1e3,
        el.as_secs_f64() * 1e6 / n as f64,
        engine.get("fuelMass") * 1e3,
        battery.get("SOC"),
        engine.get_int("restarts")
    );
}
