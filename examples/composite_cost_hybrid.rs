//! What the composite simple hybrid (HybridCar4.ssp: HybridChassis, Engine, Motor with the
//! TMK0175-050, Battery) costs per NEDC in its FMUs alone, as `composite_cost` measures the
//! electric car: the four shared libraries driven through their C API by the leanest Jacobi
//! master (value references looked up once, one get and one set per connection), with the
//! parameters and the wiring of the system file itself (`tools::ssp::hybrid_car`).
//! `composite_cost_hybrid [step_s]`.
#[path = "../tests/common/mod.rs"]
mod common;
use common::*;
use powertrain::models::motor::MotorType;
use powertrain::tools::ssp::{hybrid_car, Param};
use powertrain::vehicle::hybrid_strategy::HybridStrategy;

fn main() {
    let h: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0.01);
    let root = env!("CARGO_MANIFEST_DIR");
    let uri = |dir: &str| format!("file://{root}/{dir}");
    powertrain::tools::packaging::spec("HybridChassis").and_then(|s| s.resource_dir()).unwrap();
    let system = hybrid_car(HybridStrategy::SimpleHybrid, MotorType::Tmk0175_050);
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
    let by_name =
        |name: &str| &inst[fmus.iter().position(|f| f.0 == name).expect("a component of the system")];
    for c in &system.components {
        let i = by_name(c.name);
        for (p, v) in &c.parameters {
            let status = match v {
                Param::Real(x) => i.set(p, *x),
                Param::Integer(n) => i.set_int(p, *n),
                Param::Boolean(b) => i.set_bool(p, *b),
                Param::Enumeration(item) => panic!("{}.{p} = {item}: the hybrids' files set numbers", c.name),
            };
            assert_eq!(status, OK, "{}.{p}", c.name);
        }
    }
    let (chassis, engine, battery) = (by_name("chassis"), by_name("engine"), by_name("battery"));
    for i in &inst {
        i.start();
    }
    // (from, output, to, input): the system's connections, Reals; and its one Boolean,
    // chassis.engine.engineOn to engine.engineOn
    let boolean = ("engine.engineOn", "engineOn");
    let wires: Vec<(&Instance, u32, &Instance, u32)> = system
        .connections
        .iter()
        .filter(|c| (c.from.1.as_str(), c.to.1.as_str()) != boolean)
        .map(|c| {
            let (a, b) = (by_name(c.from.0), by_name(c.to.0));
            (a, a.fmu.vr(&c.from.1), b, b.fmu.vr(&c.to.1))
        })
        .collect();
    let (on_out, on_in) = (chassis.fmu.vr(boolean.0), engine.fmu.vr(boolean.1));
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
