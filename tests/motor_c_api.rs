//! The Motor FMU driven through its C API, as an importer drives it.

mod common;
use common::*;

/// The outputs compared between runs: those of the model's cross-check case (one list for the
/// reference results, the cross-check replays and these tests).
const OUTPUTS: &[&str] = <powertrain::models::motor::MotorFmu as powertrain::model::Model>::CASES[0].outputs;

/// Torque steps, braking included, over a speed that rises and falls.
fn drive(inst: &dyn Host, t: f64) {
    let phase = (t / 0.37).floor() as usize % 4;
    assert_eq!(inst.set("torqueReference", [50.0, -30.0, 120.0, 0.0][phase]), OK);
    assert_eq!(inst.set("speed", 150.0 + 100.0 * (t / 3.0).sin()), OK);
}

static SCENARIO: common::conformance::Scenario = common::conformance::Scenario {
    package: "motor-fmu",
    library: "Motor",
    model: "Motor",
    outputs: OUTPUTS,
    drive,
    fixed: ("theta0", 300.0, 1000.0),
    calculated: "Km",
    inputs: ["torqueReference", "speed"],
    step: 0.01,
    resources: "data/motors",
};

conformance_tests!(SCENARIO);
conformance3_tests!(SCENARIO);

fn fmu() -> &'static Fmu {
    SCENARIO.fmu()
}

fn data_uri() -> String {
    format!("file://{}/data/motors", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn communication_steps_of_10_ms_100_ms_and_1_s_agree() {
    let run = |h: f64| {
        let i = fmu().instantiate("steps");
        i.start();
        assert_eq!(i.set("torqueReference", 90.0), OK);
        assert_eq!(i.set("speed", 250.0), OK);
        let n = (20.0 / h).round() as usize;
        for k in 0..n {
            assert_eq!(i.step(k as f64 * h, h), OK);
        }
        i.get_reals(OUTPUTS)
    };
    let (a, b, c) = (run(0.01), run(0.1), run(1.0));
    for ((name, x), (y, z)) in OUTPUTS.iter().zip(&a).zip(b.iter().zip(&c)) {
        let tol = 1e-9 * x.abs().max(1.0);
        assert!((x - y).abs() < tol && (x - z).abs() < tol, "{name}: {x} {y} {z}");
    }
}

#[test]
fn the_map_model_reads_the_shipped_maps() {
    let inst = fmu().instantiate_with("map", &fmu().guid, Some(&data_uri()), false).unwrap();
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set_int("modelType", 2), OK);
    assert_eq!(inst.exit(), OK, "{}", inst.last_error());
    assert_eq!(inst.set("torqueReference", 74.0), OK);
    assert_eq!(inst.set("speed", 2150.0 * std::f64::consts::PI / 30.0), OK);
    assert_eq!(inst.step(0.0, 1.0), OK);
    assert!((inst.get("torque") - 74.0).abs() < 1e-12);
    // Driving, the efficiency output is the map's, bilinear between the shipped grid's nodes:
    // worked out here from the CSV itself.
    let csv = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/motors/TMK0175-100_efficiency.csv"
    ))
    .unwrap();
    let mut lines = csv.lines();
    let speeds: Vec<f64> = lines.next().unwrap().split(',').skip(1).map(|x| x.parse().unwrap()).collect();
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    let (t, w) = (74.0, 2150.0 * std::f64::consts::PI / 30.0);
    let i = rows.windows(2).position(|r| r[0][0] <= t && t <= r[1][0]).unwrap();
    let j = speeds.windows(2).position(|s| s[0] <= w && w <= s[1]).unwrap();
    let (ft, fw) =
        ((t - rows[i][0]) / (rows[i + 1][0] - rows[i][0]), (w - speeds[j]) / (speeds[j + 1] - speeds[j]));
    let at = |r: usize, c: usize| rows[r][c + 1];
    let expected = (1.0 - ft) * ((1.0 - fw) * at(i, j) + fw * at(i, j + 1))
        + ft * ((1.0 - fw) * at(i + 1, j) + fw * at(i + 1, j + 1));
    assert!((inst.get("efficiency") - expected).abs() < 1e-12, "{} vs {expected}", inst.get("efficiency"));
}

#[test]
fn a_map_model_without_its_files_fails_initialization_with_the_reason() {
    // No resource location: the default maps cannot be found.
    let inst = fmu().instantiate_with("nomap", &fmu().guid, None, false).unwrap();
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set_int("modelType", 2), OK);
    let st = inst.get_state();
    assert_eq!(inst.exit(), ERROR);
    assert!(inst.last_error().contains("fmuResourceLocation"), "{}", inst.last_error());
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, st) },
        OK,
        "after the error, back in initialization mode"
    );
    // A malformed user file: the message names the file and the line.
    let dir = common::ScratchDir::new("motor_bad_map");
    let bad = dir.file("torque.csv", "speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n50,1e999,-90\n");
    let eff = format!("{}/data/motors/TMK0175-100_efficiency.csv", env!("CARGO_MANIFEST_DIR"));
    assert_eq!(inst.set_string("map.efficiencyFile", &eff), OK);
    assert_eq!(inst.set_string("map.torqueFile", bad.to_str().unwrap()), OK);
    let st = inst.get_state();
    assert_eq!(inst.exit(), ERROR);
    let e = inst.last_error();
    assert!(e.contains("torque.csv, line 3") && e.contains("1e999"), "{e}");
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, st) },
        OK,
        "after the error, back in initialization mode"
    );
    // Fixed, it initializes.
    std::fs::write(&bad, "speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n600,100,-100\n").unwrap();
    assert_eq!(inst.exit(), OK, "{}", inst.last_error());
}

#[test]
fn enumerations_refuse_values_that_are_not_items() {
    let inst = fmu().instantiate("enums");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    let st = inst.get_state();
    assert_eq!(inst.set_int("motorType", 4), ERROR);
    assert!(inst.last_error().contains("MotorType"), "{}", inst.last_error());
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, st) },
        OK,
        "after the error, back in initialization mode"
    );
    assert_eq!(inst.set_int("motorType", 1), OK);
    assert_eq!(inst.exit(), OK);
    assert!((inst.get("Km") - 1.93).abs() < 1e-12, "the TMK0175-050 preset");
}

/// motorTypeNumber is motorType as a number, for importers that set no Enumeration: setting it
/// sets motorType (and the motor), a number that is no item is refused in its range.
#[test]
fn the_motor_type_number_sets_the_motor_type() {
    let inst = fmu().instantiate("twin");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set_int("motorTypeNumber", 4), ERROR);
    assert!(inst.last_error().contains("outside its range [1, 3]"), "{}", inst.last_error());
    assert_eq!(unsafe { (inst.api().Reset)(inst.c) }, OK);
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set_int("motorTypeNumber", 1), OK);
    assert_eq!(inst.get_int("motorType"), 1);
    assert_eq!(inst.exit(), OK);
    assert!((inst.get("mass") - 15.0).abs() < 1e-12, "the TMK0175-050's 15 kg");
    assert_eq!(inst.get_int("motorTypeNumber"), 1);
}
