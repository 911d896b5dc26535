//! The ElectricVehicle FMU driven through its C API, as an importer drives it.

mod common;
use common::*;

/// The outputs compared between runs: those of the model's cross-check case (one list for the
/// reference results, the cross-check replays and these tests).
const OUTPUTS: &[&str] =
    <powertrain::models::electric_vehicle::ElectricVehicle as powertrain::model::Model>::CASES[0].outputs;

/// The NEDC (the default reference) over rolling hills.
fn drive(inst: &dyn Host, t: f64) {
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
conformance3_tests!(SCENARIO);

/// Communication steps that are whole multiples of the internal step (chosen from the dynamics:
/// 0.1 s for configuration 1 at tau_T 5) give the same internal steps at the same instants (up
/// to the rounding of t0 + j h / n: 1e-15 of the result after a cycle, so 1e-12 is the bound); a
/// step shorter than the internal step shortens the internal step itself, and then the result
/// moves by the internal step's error only (0.05 %, the tolerance of issue 13 against a 1 ms run).
#[test]
fn consumption_does_not_depend_on_the_communication_step() {
    let run = |h: f64| {
        let i = SCENARIO.instance("steps");
        i.start();
        assert_eq!(i.get("internalStepInUse"), 0.1);
        let n = (1180.0 / h).round() as usize;
        for k in 0..n {
            assert_eq!(i.step(k as f64 * h, h), OK, "{}", i.last_error());
        }
        (i.get("consumption"), i.get("consumptionNoRegeneration"))
    };
    let (a, a0) = run(0.1);
    for h in [0.5, 1.0, 1180.0] {
        let (b, b0) = run(h);
        assert!(((a - b) / a).abs() < 1e-12 && ((a0 - b0) / a0).abs() < 1e-12, "h = {h}: {b} vs {a}");
    }
    for h in [0.05, 0.02] {
        let (c, c0) = run(h);
        assert!(((a - c) / a).abs() < 5e-4 && ((a0 - c0) / a0).abs() < 5e-4, "h = {h}: {c} vs {a}");
    }
}

/// An experiment that starts at 100 s drives the cycle (and a mission) from its start: what the
/// car does at 100 + t is what it does at t when the experiment starts at 0. The sub-steps fall
/// at 100 + t instead of t, which moves the cycle's interpolation by rounding only (1e-14), so
/// 1e-9 of each value is far above the numerics and far below a cycle placed at absolute time.
#[test]
fn the_cycle_and_the_missions_start_with_the_experiment() {
    let trace = |start: f64, mission: i32| {
        let i = SCENARIO.instance("start");
        assert_eq!(i.setup(start), OK);
        assert_eq!(i.set_int("mission", mission), OK);
        assert_eq!(i.enter(), OK);
        assert_eq!(i.exit(), OK, "{}", i.last_error());
        let names = ["speed", "referenceSpeed", "distance", "energyBus", "mission.time0to60"];
        let mut rows = vec![i.get_reals(&names)];
        for k in 0..200 {
            assert_eq!(i.step(start + k as f64, 1.0), OK, "{}", i.last_error());
            rows.push(i.get_reals(&names));
        }
        rows
    };
    for mission in [0, 4] {
        let (a, b) = (trace(0.0, mission), trace(100.0, mission));
        assert!(a.iter().any(|r| r[0] > 10.0), "the car moves");
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            for (u, v) in x.iter().zip(y) {
                assert!(
                    (u - v).abs() <= 1e-9 * u.abs().max(1.0),
                    "mission {mission}, t = {k} s: {y:?} vs {x:?}"
                );
            }
        }
    }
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

/// An instance keeps the tables it has read across fmi2Reset (`fmi2::tables`): a cycle file
/// edited between two runs must still be read again, and one left alone gives the same run.
#[test]
fn a_cycle_file_edited_between_runs_of_one_instance_is_read_again() {
    let dir = common::ScratchDir::new("ev_cycle_edited");
    let file = dir.file("cycle.csv", "time_s,speed_kmh\n0,0\n10,36\n20,36\n");
    let inst = SCENARIO.instance("edited");
    let run = |inst: &Instance| {
        assert_eq!(inst.setup(0.0), OK);
        assert_eq!(inst.enter(), OK);
        assert_eq!(inst.set_int("speedSource", 2), OK);
        assert_eq!(inst.set_string("cycleFile", file.to_str().unwrap()), OK);
        assert_eq!(inst.exit(), OK);
        assert_eq!(inst.step(0.0, 20.0), OK);
        let d = inst.get("distance");
        assert_eq!(unsafe { (inst.api().Reset)(inst.c) }, OK);
        d
    };
    let first = run(&inst);
    assert_eq!(run(&inst), first, "the same file, the same run");
    // twice the speed, the same length of file (the modification time tells it apart)
    std::fs::write(&file, "time_s,speed_kmh\n0,0\n10,72\n20,72\n").unwrap();
    let later = std::time::SystemTime::now() + std::time::Duration::from_secs(2);
    std::fs::File::options().write(true).open(&file).unwrap().set_modified(later).unwrap();
    let second = run(&inst);
    // 0 -> 10 m/s in 10 s then 10 s at 10 m/s is 150 m; twice the speeds, 300 m (the driver's lag
    // takes a few metres off both)
    assert!((140.0..150.0).contains(&first) && (280.0..300.0).contains(&second), "{first} m, {second} m");
}
