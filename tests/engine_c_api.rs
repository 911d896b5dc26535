//! The Engine FMU driven through its C API, as an importer drives it.

mod common;
use common::*;

/// The outputs compared between runs: those of the model's cross-check case (one list for the
/// reference results, the cross-check replays and these tests).
const OUTPUTS: &[&str] =
    <powertrain::models::engine::EngineFmu as powertrain::model::Model>::CASES[0].outputs;

/// Throttle steps with closed-throttle phases, over a speed sweep; a start&stop phase.
fn drive(inst: &dyn Host, t: f64) {
    let phase = (t / 3.7).floor() as usize % 5;
    assert_eq!(inst.set("throttle", [0.3, 0.8, 0.0, 1.0, 0.0][phase]), OK);
    assert_eq!(inst.set("speed", 250.0 + 150.0 * (t / 9.0).sin()), OK);
    assert_eq!(inst.set_bool("engineOn", phase != 4), OK);
}

static SCENARIO: common::conformance::Scenario = common::conformance::Scenario {
    package: "engine-fmu",
    library: "Engine",
    model: "Engine",
    outputs: OUTPUTS,
    drive,
    fixed: ("displacement", 1.2e-3, 1.0),
    calculated: "bestEfficiency",
    inputs: ["throttle", "speed"],
    step: 0.1,
    resources: "data/engines",
};

conformance_tests!(SCENARIO);
conformance3_tests!(SCENARIO);

#[test]
fn throttle_and_speed_outside_their_range_are_refused() {
    let inst = SCENARIO.instance("ranges");
    inst.start();
    let st = inst.get_state();
    for (name, bad) in [("throttle", 1.2), ("throttle", -0.1), ("speed", -5.0), ("speed", f64::NAN)] {
        assert_eq!(inst.set(name, bad), ERROR, "{name} = {bad}");
        assert!(inst.last_error().contains(name));
        assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK);
    }
    assert_eq!(inst.step(0.0, 0.1), OK);
}

#[test]
fn missing_resources_and_bad_maps_fail_initialization_with_the_reason() {
    let f = SCENARIO.fmu();
    let inst = f.instantiate_with("nores", &f.guid, None, false).unwrap();
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    let st = inst.get_state();
    assert_eq!(inst.exit(), ERROR);
    assert!(inst.last_error().contains("fmuResourceLocation"), "{}", inst.last_error());
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, st) },
        OK,
        "after the error, back in initialization mode"
    );
    let dir = common::ScratchDir::new("engine_bad");
    let bsfc = dir.file("bsfc.csv", "speed_rad_s,torque_10_Nm,torque_20_Nm\n100,300,250\n200,280\n");
    let wot = format!("{}/data/engines/fc_si41_max_torque.csv", env!("CARGO_MANIFEST_DIR"));
    assert_eq!(inst.set_string("map.torqueFile", &wot), OK);
    assert_eq!(inst.set_string("map.bsfcFile", bsfc.to_str().unwrap()), OK);
    let st = inst.get_state();
    assert_eq!(inst.exit(), ERROR);
    let e = inst.last_error();
    assert!(e.contains("bsfc.csv, line 3"), "{e}");
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, st) },
        OK,
        "after the error, back in initialization mode"
    );
    std::fs::write(&bsfc, "speed_rad_s,torque_10_Nm,torque_20_Nm\n100,300,250\n200,280,240\n").unwrap();
    assert_eq!(inst.exit(), OK, "{}", inst.last_error());
}

/// A profile that changes every second (load, over-running, idle, off and restarts) run with
/// communication steps that divide the second: the same fuel, energies and restarts, to the
/// rounding of the sums (1e-12). A model that booked a step with the previous step's flow, or
/// idle fuel or restarts per step, would fail.
#[test]
fn the_same_fuel_for_any_communication_step() {
    let run = |h: f64| {
        let i = SCENARIO.instance("steps");
        i.start();
        let n = (60.0 / h).round() as usize;
        for k in 0..n {
            let second = (k as f64 * h + 1e-9) as usize;
            assert_eq!(i.set("throttle", [0.55, 0.0, 0.3, 1.0, 0.0, 0.2][second % 6]), OK);
            assert_eq!(i.set("speed", [380.0, 300.0, 90.0, 450.0, 0.0, 200.0][second % 6]), OK);
            assert_eq!(i.set_bool("engineOn", second % 6 != 4), OK);
            assert_eq!(i.step(k as f64 * h, h), OK, "{}", i.last_error());
        }
        [i.get("fuelMass"), i.get("positiveEnergy"), i.get("overrunEnergy"), i.get_int("restarts") as f64]
    };
    let reference = run(1.0);
    assert_eq!(reference[3], 10.0, "a restart after each of the ten stops");
    for h in [0.01, 0.1, 0.5] {
        for (x, r) in run(h).iter().zip(&reference) {
            assert!((x - r).abs() <= 1e-12 * r.abs(), "h = {h}: {x} vs {r}");
        }
    }
}
