//! The HybridChassis FMU driven through its C API, as an importer drives it, its engine, motor
//! and pack played by the test.

mod common;
use common::*;

const OUTPUTS: &[&str] =
    <powertrain::models::hybrid_chassis::HybridChassis as powertrain::model::Model>::CASES[0].outputs;

/// An engine of 100 N m full load that over-runs at a tenth of it, a motor that gives what it
/// is asked within 41 N m at 90 % efficiency and draws 50 W standing by, a pack at 350 V.
fn drive(inst: &dyn Host, t: f64) {
    let on = inst.get_bool("engine.engineOn");
    let turning = inst.get("engine.speed") > 0.0;
    let overrun = if turning { -10.0 } else { 0.0 };
    let throttle = inst.get("engine.throttle");
    let engine = if on && throttle > 0.0 { 100.0 * throttle } else { overrun };
    for (name, value) in [
        ("engine.torque", engine),
        ("engine.fullLoadTorque", 100.0),
        ("engine.overrunTorque", overrun),
        ("engine.bestTorque", 70.0),
    ] {
        assert_eq!(inst.set(name, value), OK, "{name}");
    }
    let asked = inst.get("EM.torqueReference").clamp(-41.0, 41.0);
    let p_mech = asked * inst.get("EM.speed");
    let p_elec = 50.0 + if p_mech > 0.0 { p_mech / 0.9 } else { p_mech * 0.9 };
    for (name, value) in [
        ("EM.torque", asked),
        ("EM.maxTorque", 41.0),
        ("EM.minTorque", -41.0),
        ("EM.electricPower", p_elec),
        ("battery.voltage", 350.0 - 0.001 * t),
        ("battery.SOC", 0.7),
    ] {
        assert_eq!(inst.set(name, value), OK, "{name}");
    }
}

static SCENARIO: common::conformance::Scenario = common::conformance::Scenario {
    package: "hybrid-chassis-fmu",
    library: "HybridChassis",
    model: "HybridChassis",
    outputs: OUTPUTS,
    drive,
    fixed: ("belt.ratio", 1.5, 100.0),
    calculated: "mass",
    inputs: ["grade", "EM.electricPower"],
    step: 0.1,
    resources: "target/resources/HybridChassis",
};

conformance_tests!(SCENARIO);
conformance3_tests!(SCENARIO);

/// With machines played by the test, the chassis drives the NEDC with its strategy, starts and
/// stops the engine, and its books say where the machines' work went; the pack was asked for
/// the motor's electric energy, up to the pack's voltage moving within a step.
#[test]
fn the_chassis_follows_the_cycle_and_books_the_machines_work() {
    let inst = SCENARIO.instance("cycle");
    inst.start();
    SCENARIO.run(&inst, 0.0, 1180.0);
    let (battery, em) = (inst.get("energyBattery"), inst.get("EM.electricEnergy"));
    assert!(((battery - em) / em.abs()).abs() < 1e-5, "pack {battery} J, motor {em} J");
    let distance = inst.get("distance");
    assert!((distance - 11_013.0).abs() < 100.0, "{distance} m");
    let engine = inst.get("energyEngineShaft");
    assert!(engine > 1e6, "{engine} J");
    assert!(inst.get("shaftBalanceResidual").abs() < 1e-6 * engine);
    assert!(inst.get("traceErrorMax") < 3.0, "{} m/s", inst.get("traceErrorMax"));
}
