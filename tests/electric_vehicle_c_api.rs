//! The ElectricVehicle FMU driven through its C API, as an importer drives it.

mod common;
use common::*;

const OUTPUTS: &[&str] = &[
    "speed",
    "distance",
    "EM1.torque",
    "EM1.temperature",
    "energyBus",
    "energyDrawn",
    "energyDrag",
    "kineticEnergy",
    "traceErrorMax",
    "busPower",
];

/// The NEDC (the default reference) over rolling hills.
fn drive(inst: &Instance, t: f64) {
    assert_eq!(inst.set("grade", 0.02 * (t / 40.0).sin()), OK);
}

static SCENARIO: common::conformance::Scenario = common::conformance::Scenario {
    package: "electric-vehicle-fmu",
    library: "ElectricVehicle",
    model: "ElectricVehicle",
    outputs: OUTPUTS,
    drive,
    fixed: ("transmissionRatio", 5.0, 100.0),
    calculated: "mass",
    inputs: ["grade", "ambientTemperature"],
    step: 1.0,
    resources: "data/cycles",
};

conformance_tests!(SCENARIO);

#[test]
fn consumption_does_not_depend_on_the_communication_step() {
    let run = |h: f64| {
        let i = SCENARIO.instance("steps");
        i.start();
        let n = (1180.0 / h).round() as usize;
        for k in 0..n {
            assert_eq!(i.step(k as f64 * h, h), OK, "{}", i.last_error());
        }
        (i.get("consumption"), i.get("consumptionNoRegeneration"))
    };
    let (a, a0) = run(0.01);
    for h in [0.1, 1.0, 1180.0] {
        let (b, b0) = run(h);
        assert!(((a - b) / a).abs() < 1e-3 && ((a0 - b0) / a0).abs() < 1e-3, "h = {h}: {b} vs {a}");
    }
    // A plausible figure for this car on the NEDC with full regeneration: tens of Wh/km.
    assert!(a / 3.6 > 40.0 && a / 3.6 < 200.0, "{} Wh/km", a / 3.6);
}

#[test]
fn two_motors_and_the_external_reference() {
    let inst = SCENARIO.instance("two");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set_int("EM1", 1), OK);
    assert_eq!(inst.set_int("EM2", 2), OK);
    assert_eq!(inst.set_int("speedSource", 3), OK);
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.get("mass"), 901.0 + 15.0 + 24.0);
    for k in 0..60 {
        assert_eq!(inst.set("speedReference", (k as f64).min(30.0) / 3.6), OK);
        assert_eq!(inst.step(k as f64, 1.0), OK);
    }
    assert!((inst.get("speed") - 30.0 / 3.6).abs() < 0.5 / 3.6, "{}", inst.get("speed") * 3.6);
    assert!(inst.get("EM2.energyCopper") > 0.0, "strategy 1 uses EM2 once EM1 saturates");
}

#[test]
fn a_car_without_motors_or_with_a_bad_cycle_file_is_refused() {
    let inst = SCENARIO.instance("none");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    let st = inst.get_state();
    assert_eq!(inst.set_int("EM1", 0), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(inst.last_error().contains("needs a motor"));
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, st) },
        OK,
        "after the error, back in initialization mode"
    );
    assert_eq!(inst.set_int("EM1", 2), OK);
    assert_eq!(inst.set_int("speedSource", 2), OK);
    assert_eq!(inst.set_string("cycleFile", "/nonexistent/cycle.csv"), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(inst.last_error().contains("/nonexistent/cycle.csv"), "{}", inst.last_error());
}
