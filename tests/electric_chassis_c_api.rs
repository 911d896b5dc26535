//! The ElectricChassis FMU driven through its C API, as an importer drives it, its motor and pack
//! played by the test.

mod common;
use common::*;

const OUTPUTS: &[&str] =
    <powertrain::models::electric_chassis::ElectricChassis as powertrain::model::Model>::CASES[0].outputs;

/// A motor that gives what it is asked within 164 N m, at 90 % efficiency, on a 350 V pack.
fn drive(inst: &dyn Host, t: f64) {
    let asked = inst.get("EM1.torqueReference").clamp(-164.0, 164.0);
    let omega = inst.get("EM1.speed");
    let p_mech = asked * omega;
    let p_elec = if p_mech > 0.0 { p_mech / 0.9 } else { p_mech * 0.9 };
    assert_eq!(inst.set("EM1.torque", asked), OK);
    assert_eq!(inst.set("EM1.maxTorque", 164.0), OK);
    assert_eq!(inst.set("EM1.minTorque", -164.0), OK);
    assert_eq!(inst.set("EM1.electricPower", p_elec), OK);
    assert_eq!(inst.set("battery.voltage", 350.0 - 0.001 * t), OK);
}

static SCENARIO: common::conformance::Scenario = common::conformance::Scenario {
    package: "electric-chassis-fmu",
    library: "ElectricChassis",
    model: "ElectricChassis",
    outputs: OUTPUTS,
    drive,
    fixed: ("transmissionRatio", 5.0, 100.0),
    calculated: "mass",
    inputs: ["grade", "EM1.electricPower"],
    step: 0.1,
    resources: "data/cycles",
};

conformance_tests!(SCENARIO);
conformance3_tests!(SCENARIO);

/// With an ideal motor played by the test, the chassis follows the NEDC as the monolithic car's
/// driver does, and its books say where the motor's work went: the pack was asked for the motor's
/// electric energy, up to the pack's voltage moving within a step (here 1e-4 V per 0.1 s).
#[test]
fn the_chassis_follows_the_cycle_and_asks_the_pack_for_what_the_motor_draws() {
    let inst = SCENARIO.instance("cycle");
    inst.start();
    SCENARIO.run(&inst, 0.0, 1180.0);
    let (bus, battery, em1) =
        (inst.get("energyBus"), inst.get("energyBattery"), inst.get("EM1.electricEnergy"));
    assert!(((battery - bus) / bus).abs() < 1e-6, "pack {battery} J, bus {bus} J");
    assert_eq!(bus, em1, "one motor: the bus energy is its energy");
    let distance = inst.get("distance");
    assert!((distance - 11_013.0).abs() < 50.0, "{distance} m");
    assert!(inst.get("traceErrorMax") < 2.0, "{} m/s", inst.get("traceErrorMax"));
}
