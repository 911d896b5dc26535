//! What the composite electric car (configuration 1: ElectricChassis, Motor, Battery) costs per
//! NEDC in its FMUs alone: the three shared libraries driven through their C API by the leanest
//! master there is (dlopen, value references looked up once, one fmi2GetReal and one fmi2SetReal
//! per connection, Jacobi at a fixed step, as libcosim and fmpy run the system files). The time
//! an engine takes beyond this is the engine's own. `composite_cost [step_s]`.
#[path = "../tests/common/mod.rs"]
mod common;
use common::*;

fn main() {
    let h: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0.01);
    let root = env!("CARGO_MANIFEST_DIR");
    let chassis_fmu = load("electric-chassis-fmu", "ElectricChassis", "ElectricChassis");
    let motor_fmu = load("motor-fmu", "Motor", "Motor");
    let battery_fmu = load("battery-fmu", "Battery", "Battery");
    let uri = |dir: &str| format!("file://{root}/{dir}");
    let chassis =
        chassis_fmu.instantiate_with("chassis", &chassis_fmu.guid, Some(&uri("data/cycles")), false).unwrap();
    let motor = motor_fmu.instantiate_with("EM1", &motor_fmu.guid, Some(&uri("data/motors")), false).unwrap();
    let battery =
        battery_fmu.instantiate_with("battery", &battery_fmu.guid, Some(&uri("data")), false).unwrap();
    assert_eq!(motor.set("internalStep", 0.02), OK);
    let pack_resistance: f64 = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(0.0);
    assert_eq!(chassis.set("battery.resistance", pack_resistance), OK);
    for i in [&chassis, &motor, &battery] {
        i.start();
    }
    // (from, output, to, input): the wiring of build/ssp/ElectricCar1.ssp
    let wires: Vec<(&Instance, u32, &Instance, u32)> = [
        (&chassis, "EM1.torqueReference", &motor, "torqueReference"),
        (&chassis, "EM1.speed", &motor, "speed"),
        (&chassis, "EM1.dcVoltage", &motor, "dcVoltage"),
        (&chassis, "EM1.dcResistance", &motor, "dcResistance"),
        (&battery, "openCircuitVoltage", &chassis, "battery.openCircuitVoltage"),
        (&motor, "torque", &chassis, "EM1.torque"),
        (&motor, "maxTorque", &chassis, "EM1.maxTorque"),
        (&motor, "minTorque", &chassis, "EM1.minTorque"),
        (&motor, "electricPower", &chassis, "EM1.electricPower"),
        (&chassis, "battery.current", &battery, "current"),
        (&battery, "voltage", &chassis, "battery.voltage"),
    ]
    .into_iter()
    .map(|(a, o, b, i)| (a, a.fmu.vr(o), b, b.fmu.vr(i)))
    .collect();
    let n = (1180.0 / h).round() as usize;
    let mut values = vec![0.0; wires.len()];
    let t0 = std::time::Instant::now();
    for k in 0..n {
        for (v, (a, o, _, _)) in values.iter_mut().zip(&wires) {
            unsafe { (a.api().GetReal)(a.c, o, 1, v) };
        }
        for (v, (_, _, b, i)) in values.iter().zip(&wires) {
            unsafe { (b.api().SetReal)(b.c, i, 1, v) };
        }
        for inst in [&chassis, &motor, &battery] {
            assert_eq!(inst.step(k as f64 * h, h), OK, "{}", inst.last_error());
        }
    }
    let el = t0.elapsed();
    println!(
        "NEDC at {h} s: {n} steps in {:.1} ms ({:.2} us a step): consumption {:.3} Wh/km, EM1 {:.2} degC",
        el.as_secs_f64() * 1e3,
        el.as_secs_f64() * 1e6 / n as f64,
        chassis.get("consumption") / 3.6,
        motor.get("temperature") - 273.15
    );
}
