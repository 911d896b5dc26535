//! The HybridVehicle FMU driven through its C API, as an importer drives it.

mod common;
use common::*;

/// The outputs of the model's cross-check case.
const OUTPUTS: &[&str] =
    <powertrain::models::hybrid_vehicle::HybridVehicle as powertrain::model::Model>::CASES[0].outputs;

/// The NEDC (the default reference) over rolling hills.
fn drive(inst: &dyn Host, t: f64) {
    assert_eq!(inst.set("grade", 0.02 * (t / 40.0).sin()), OK);
}

static SCENARIO: common::conformance::Scenario = common::conformance::Scenario {
    package: "hybrid-vehicle-fmu",
    library: "HybridVehicle",
    model: "HybridVehicle",
    outputs: OUTPUTS,
    drive,
    fixed: ("belt.ratio", 1.5, 100.0),
    calculated: "mass",
    inputs: ["grade", "ambientTemperature"],
    step: 1.0,
    resources: "target/resources/HybridVehicle",
};

conformance_tests!(SCENARIO);
conformance3_tests!(SCENARIO);

/// Communication steps that are whole multiples of the internal step (5 ms) give internal steps
/// of the same length at the same instants up to the rounding of t0 + j h / n; but the driver's
/// and the strategy's decisions are thresholds (a gear change at 2500 rpm, a shift's end after
/// 0.5 s, an engine start), and a decision that rounding moves by one internal step changes what
/// follows by that step's effect: the fuel then agrees to 3e-5, not to rounding. A step shorter
/// than the internal step shortens the internal step itself. The bound is issue 9's 0.1 %.
#[test]
fn fuel_does_not_depend_on_the_communication_step() {
    let run = |h: f64, strategy: i32| {
        let i = SCENARIO.instance("steps");
        assert_eq!(i.setup(0.0), OK);
        assert_eq!(i.enter(), OK);
        assert_eq!(i.set_int("strategy", strategy), OK);
        assert_eq!(i.exit(), OK, "{}", i.last_error());
        let n = (1180.0 / h).round() as usize;
        for k in 0..n {
            assert_eq!(i.step(k as f64 * h, h), OK, "{}", i.last_error());
        }
        (i.get("engine.fuelMass"), i.get("battery.SOC"))
    };
    for strategy in [1, 3, 4] {
        let (a, soc) = run(0.005, strategy);
        for h in [0.1, 1.0, 1180.0] {
            let (b, soc_b) = run(h, strategy);
            println!(
                "strategy {strategy}, h = {h}: fuel {:.2e} relative, SOC {:.2e}",
                (a - b) / a,
                soc - soc_b
            );
            assert!(
                ((a - b) / a).abs() < 1e-3 && (soc - soc_b).abs() < 1e-3,
                "strategy {strategy}, h = {h}: {b} vs {a}"
            );
        }
        let (c, _) = run(0.0025, strategy);
        println!("strategy {strategy}: fuel {a} kg at 0.005 s, {c} kg at 0.0025 s");
        assert!(((a - c) / a).abs() < 1e-3, "strategy {strategy}, h = 0.0025: {c} vs {a}");
    }
}

#[test]
fn a_car_without_its_belt_motor_or_with_gears_out_of_order_is_refused() {
    let inst = SCENARIO.instance("none");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    let st = inst.get_state();
    assert_eq!(inst.set_int("EM", 0), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(inst.last_error().contains("belt motor"), "{}", inst.last_error());
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, st) },
        OK,
        "after the error, back in initialization mode"
    );
    assert_eq!(inst.set("gearbox.ratio3", 2.0), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(inst.last_error().contains("gearbox.ratio3"), "{}", inst.last_error());
}
