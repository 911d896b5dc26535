//! The Battery FMU driven through its C API, as an importer drives it.

mod common;
use common::*;
use std::os::raw::c_int;

fn fmu() -> &'static Fmu {
    load("battery-fmu", "Battery", "Battery")
}

/// The outputs compared between runs: those of the model's cross-check case (one list for the
/// reference results, the cross-check replays and these tests).
const OUTPUTS: &[&str] =
    <powertrain::models::battery::BatteryFmu as powertrain::model::Model>::CASES[0].outputs;

/// A deterministic current profile: discharge, regenerative pulses, rest.
fn current_at(t: f64) -> f64 {
    let phase = (t / 37.0).floor() as i64 % 4;
    [45.0, -20.0, 80.0, 0.0][phase as usize]
}

fn drive(inst: &dyn Host, t: f64) {
    assert_eq!(inst.set("current", current_at(t)), OK);
}

static SCENARIO: common::conformance::Scenario = common::conformance::Scenario {
    package: "battery-fmu",
    library: "Battery",
    model: "Battery",
    outputs: OUTPUTS,
    drive,
    fixed: ("SOC0", 0.7, 1.5),
    calculated: "pack.capacity",
    inputs: ["current", "ambientTemperature"],
    step: 1.0,
    resources: "data",
};

conformance_tests!(SCENARIO);
conformance3_tests!(SCENARIO);

#[test]
fn inconsistent_parameters_fail_initialization_and_a_restored_state_can_fix_them() {
    let inst = fmu().instantiate("init");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    let st = inst.get_state();
    assert_eq!(inst.set("SOC0", 0.01), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(inst.last_error().contains("cell.Ecutoff"), "{}", inst.last_error());
    assert_eq!(inst.set("SOC0", 0.5), ERROR, "the error state takes no values");
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK, "back in initialization mode");
    assert_eq!(inst.set("SOC0", 0.5), OK);
    assert_eq!(inst.exit(), OK);
}

#[test]
fn empty_battery_ends_the_step_with_discard() {
    let inst = fmu().instantiate("empty");
    inst.start();
    assert_eq!(inst.set("current", 335.0), OK); // 10 C
    let mut t = 0.0;
    let status = loop {
        let s = inst.step(t, 10.0);
        if s != OK {
            break s;
        }
        t += 10.0;
    };
    assert_eq!(status, DISCARD);
    let at = inst.last_successful_time();
    assert!(at > t && at < t + 10.0, "{at} within the last step from {t}");
    let mut terminated: c_int = 0;
    assert_eq!(unsafe { (inst.api().GetBooleanStatus)(inst.c, 3, &mut terminated) }, OK);
    assert_eq!(terminated, 1);
    assert!(inst.get_bool("empty"));
    assert!((inst.get("openCircuitVoltage") - 96.0 * 2.5).abs() < 1e-6);
    let failed = inst.get_state();
    assert_eq!(inst.step(at, 1.0), ERROR, "step failed: no further step");
    assert_eq!(unsafe { (inst.api().Terminate)(inst.c) }, ERROR, "and that error is the error state");
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, failed) }, OK);
    assert_eq!(unsafe { (inst.api().Terminate)(inst.c) }, OK, "from step failed, terminate");
}

/// FMI 3.0: the same empty battery returns fmi3Discard from fmi3DoStep with terminateSimulation
/// and the time it reached; the instance stays in Step Mode, refuses a further step and
/// terminates.
#[test]
fn empty_battery_ends_the_fmi3_step_with_discard_and_terminate_simulation() {
    use common::conformance3::instance3;
    let inst = instance3(&SCENARIO, "empty3");
    inst.start();
    assert_eq!(inst.set("current", 335.0), OK);
    let mut t = 0.0;
    let r = loop {
        let r = inst.do_step(t, 10.0);
        if r.status != OK {
            break r;
        }
        assert!(!r.terminate && r.last_successful_time == t + 10.0);
        t += 10.0;
    };
    assert_eq!(r.status, DISCARD);
    assert!(r.terminate && !r.event && !r.early, "{r:?}");
    let at = r.last_successful_time;
    assert!(at > t && at < t + 10.0, "{at} within the last step from {t}");
    assert_eq!(inst.get_vr(0), (OK, at), "time is where the step stopped");
    assert!(inst.get_bool("empty"));
    assert_eq!(inst.step(at, 1.0), ERROR, "terminateSimulation: no further step");
    assert!(inst.last_error().contains("call fmi3Terminate"), "{}", inst.last_error());
    let again = instance3(&SCENARIO, "empty3b");
    again.start();
    assert_eq!(again.set("current", 335.0), OK);
    let mut t = 0.0;
    while again.do_step(t, 10.0).status == OK {
        t += 10.0;
    }
    assert_eq!(again.terminate(), OK, "from Step Mode after the discard, terminate");
}

#[test]
fn a_refused_value_is_shown_in_its_units_and_display_units() {
    let inst = fmu().instantiate("units");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    let st = inst.get_state();
    // SOC0 is in unit 1, shown in %: no stray "1" after the numbers.
    assert_eq!(inst.set("SOC0", 2.0), ERROR);
    assert_eq!(
        inst.last_error(),
        "fmi2SetReal: 'SOC0' = 2 (200 %) rejected: outside its range [0, 1] ([0, 100] %)"
    );
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK);
    // A temperature in K, shown in degC, without the conversion's last-bit noise.
    assert_eq!(inst.set("thermal.T0", 600.0), ERROR);
    assert_eq!(
        inst.last_error(),
        "fmi2SetReal: 'thermal.T0' = 600 K (326.85 degC) rejected: outside its range [173.15, 473.15] K ([-100, 200] degC)"
    );
}

#[test]
fn outputs_follow_the_parameters_in_initialization_mode() {
    // An importer reads initial outputs before the first step: in initialization mode they are
    // those of the parameters as set, not of the start values.
    let inst = fmu().instantiate("init outputs");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.get("SOC"), 0.9, "the start value of SOC0");
    assert_eq!(inst.set("SOC0", 0.5), OK);
    assert_eq!(inst.get("SOC"), 0.5, "SOC follows SOC0 at once");
    let ocv_half = inst.get("openCircuitVoltage");
    assert_eq!(inst.set("SOC0", 0.9), OK);
    assert!(inst.get("openCircuitVoltage") > ocv_half, "and so does the open-circuit voltage");
    assert_eq!(inst.exit(), OK);
}

#[test]
fn strings_and_booleans() {
    let inst = fmu().instantiate("strings");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.get_string("cellName"), "Panasonic NCR18650B");
    assert_eq!(inst.set_string("cellName", "my cell, 5% off"), OK);
    assert_eq!(inst.get_string("cellName"), "my cell, 5% off");
    assert_eq!(inst.set_bool("thermal.enabled", false), OK);
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.set("ambientTemperature", 300.0), OK);
    assert_eq!(inst.get("temperature"), 300.0, "follows the ambient with the node off");
    assert_eq!(inst.set_string("cellName", "x"), ERROR, "fixed after initialization");
}

#[test]
fn one_millisecond_and_ten_second_steps_agree_for_a_constant_input() {
    let fine = fmu().instantiate("fine");
    let coarse = fmu().instantiate("coarse");
    for i in [&fine, &coarse] {
        i.start();
        assert_eq!(i.set("current", 42.0), OK);
    }
    for k in 0..100_000 {
        assert_eq!(fine.step(k as f64 * 1e-3, 1e-3), OK);
    }
    for k in 0..10 {
        assert_eq!(coarse.step(k as f64 * 10.0, 10.0), OK);
    }
    for (name, a, b) in OUTPUTS.iter().map(|n| (n, fine.get(n), coarse.get(n))) {
        assert!((a - b).abs() <= 1e-10 * a.abs().max(1.0), "{name}: {a} vs {b}");
    }
}
