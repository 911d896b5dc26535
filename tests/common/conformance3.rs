//! What every FMU of this project must do through its FMI 3.0 C API, written once and run for
//! each FMU with the same `Scenario` as the FMI 2.0 suite: `conformance3_tests!(SCENARIO)`.
//! The state machine is FMI 3.0's (sections 2.3 and 4.2): Instantiated, Initialization Mode,
//! Step Mode, Terminated, with an fmi3Error leaving the instance in Terminated, from which
//! fmi3Reset and fmi3SetFMUState bring it back.
#![allow(dead_code)]

use super::conformance::Scenario;
use super::fmi3::{load3, Fmu3, Instance3, FUNCTIONS};
use super::*;
use std::ffi::{CStr, CString};

pub fn fmu3(s: &Scenario) -> &'static Fmu3 {
    load3(s.package, s.library, s.model)
}

/// An instance with the FMU's resources where an FMI 3.0 importer puts them: a path with a
/// trailing separator.
pub fn instance3(s: &Scenario, name: &str) -> Instance3 {
    let _ = powertrain::tools::packaging::spec(s.model).and_then(|x| x.resource_dir());
    let path = format!("{}/{}/", env!("CARGO_MANIFEST_DIR"), s.resources);
    fmu3(s).instantiate(name, Some(&path))
}

fn run3(s: &Scenario, inst: &Instance3, from: f64, to: f64) {
    let mut t = from;
    while t < to - 1e-9 {
        (s.drive)(inst, t);
        let r = inst.do_step(t, s.step);
        assert_eq!(r.status, OK, "{}", inst.last_error());
        assert!(!r.event && !r.terminate && !r.early, "{r:?}");
        assert_eq!(r.last_successful_time, t + s.step);
        t += s.step;
    }
}

fn bits3(s: &Scenario, inst: &Instance3) -> Vec<u64> {
    inst.get_reals(s.outputs).iter().map(|v| v.to_bits()).collect()
}

pub fn exports_every_function(s: &Scenario) {
    let f = fmu3(s);
    assert_eq!(std::mem::size_of::<super::fmi3::Api3>(), FUNCTIONS * std::mem::size_of::<usize>());
    assert_eq!(unsafe { CStr::from_ptr((f.api.GetVersion)()) }.to_str().unwrap(), "3.0");
}

/// The same model stepped through either face gives the same bits at every communication point,
/// and FMI 3.0's `time` (value reference 0) is the communication point.
pub fn bit_identical_to_fmi2(s: &Scenario) {
    let two = s.instance("fmi2");
    let three = instance3(s, "fmi3");
    two.start();
    three.start();
    let mut t = 0.0;
    for _ in 0..200 {
        (s.drive)(&two, t);
        (s.drive)(&three, t);
        assert_eq!(two.step(t, s.step), OK);
        assert_eq!(three.step(t, s.step), OK, "{}", three.last_error());
        t += s.step;
        let a: Vec<u64> = two.get_reals(s.outputs).iter().map(|v| v.to_bits()).collect();
        assert_eq!(a, bits3(s, &three), "t = {t}");
        assert_eq!(three.get_vr(0), (OK, t));
    }
}

/// The instance is in Terminated: values readable, no step, no terminate, nothing set; fmi3Reset
/// leaves it.
pub fn assert_terminated(s: &Scenario, inst: &Instance3, after: &str) {
    assert_eq!(inst.step(0.0, s.step), ERROR, "after {after}: no step");
    assert!(
        inst.last_error().contains("not allowed in state 'Terminated'"),
        "after {after}: {}",
        inst.last_error()
    );
    assert_eq!(inst.terminate(), ERROR, "after {after}: no terminate");
    assert_eq!(inst.set(s.inputs[0], 0.0), ERROR, "after {after}: nothing set");
    let (st, v) = inst.get_vr(fmu3(s).vr(s.outputs[0]));
    assert_eq!(st, OK, "after {after}: values readable");
    assert!(v.is_finite());
}

/// Every life-cycle function from every state: allowed where the standard allows it, refused
/// elsewhere with the function and the state named, into Terminated, which fmi3Reset leaves.
pub fn every_call_from_every_state(s: &Scenario) {
    let inst = instance3(s, "states");
    let out = fmu3(s).vr(s.outputs[0]);
    let input = fmu3(s).vr(s.inputs[0]);
    let instantiated = |i: &Instance3| assert_eq!(i.reset(), OK);
    let initializing = |i: &Instance3| {
        instantiated(i);
        assert_eq!(i.enter(0.0), OK);
    };
    let stepping = |i: &Instance3| {
        instantiated(i);
        i.start();
    };
    let terminated = |i: &Instance3| {
        stepping(i);
        assert_eq!(i.step(0.0, s.step), OK);
        assert_eq!(i.terminate(), OK);
    };
    type Call<'a> = (&'a str, Box<dyn Fn(&Instance3) -> c_int + 'a>);
    let calls: Vec<Call> = vec![
        ("fmi3EnterInitializationMode", Box::new(|i: &Instance3| i.enter(0.0))),
        ("fmi3ExitInitializationMode", Box::new(|i: &Instance3| i.exit())),
        ("fmi3DoStep", Box::new(|i: &Instance3| i.step(0.0, s.step))),
        ("fmi3Terminate", Box::new(|i: &Instance3| i.terminate())),
        ("fmi3GetFloat64", Box::new(move |i: &Instance3| i.get_vr(out).0)),
        ("fmi3SetFloat64", Box::new(move |i: &Instance3| i.set_vr(input, i.get_vr(input).1))),
    ];
    // (state, how to get there, the calls it allows)
    type State<'a> = (&'a str, &'a dyn Fn(&Instance3), &'a [&'a str]);
    let states: [State; 4] = [
        ("Instantiated", &instantiated, &["fmi3EnterInitializationMode", "fmi3SetFloat64"]),
        (
            "Initialization Mode",
            &initializing,
            &["fmi3ExitInitializationMode", "fmi3GetFloat64", "fmi3SetFloat64"],
        ),
        ("Step Mode", &stepping, &["fmi3DoStep", "fmi3Terminate", "fmi3GetFloat64", "fmi3SetFloat64"]),
        ("Terminated", &terminated, &["fmi3GetFloat64"]),
    ];
    for (state, reach, allowed) in states {
        for (name, call) in &calls {
            reach(&inst);
            if state == "Instantiated" && *name == "fmi3SetFloat64" {
                // An input's start value may be set before initialization; the value read back is
                // not available yet (no get in Instantiated), so set a legal one.
                assert_eq!(inst.set_vr(input, 0.0), OK);
                continue;
            }
            let st = call(&inst);
            if allowed.contains(name) {
                assert_eq!(st, OK, "{name} in {state}: {}", inst.last_error());
            } else {
                assert_eq!(st, ERROR, "{name} in {state} must be refused");
                let e = inst.last_error();
                assert!(
                    e.contains(name) && e.contains(&format!("state '{state}'")),
                    "{name} in {state}: {e}"
                );
                if state != "Terminated" {
                    assert_terminated(s, &inst, &format!("{name} in {state}"));
                }
            }
        }
        // The FMU-state functions, fmi3SetDebugLogging and fmi3Reset are allowed everywhere.
        reach(&inst);
        let st = inst.get_state();
        assert_eq!(inst.set_state(st), OK, "fmi3SetFMUState in {state}");
        assert_eq!(unsafe { (inst.api().SetDebugLogging)(inst.c, 1, 0, std::ptr::null()) }, OK);
        assert_eq!(inst.reset(), OK, "fmi3Reset in {state}");
        assert_eq!(inst.enter(0.0), OK, "Instantiated after fmi3Reset from {state}");
    }
}

/// The functions of what this FMU does not have refuse with the reason named, from Step Mode,
/// into Terminated; fmi3Reset brings the instance back.
pub fn unsupported_functions_say_why(s: &Scenario) {
    let inst = instance3(s, "unsupported");
    let api = inst.api();
    let c = inst.c;
    let vr = fmu3(s).vr(s.outputs[0]);
    let (mut x, mut b, mut n, mut q) = (0.0f64, 0u8, 0usize, 0 as c_int);
    let (mut u1, mut u2) = (0u64, 0u64);
    // Out-arguments the calls may write, as pointers each closure copies.
    let (x, b, n, q) = (&mut x as *mut f64, &mut b as *mut u8, &mut n as *mut usize, &mut q as *mut c_int);
    let (u1, u2) = (&mut u1 as *mut u64, &mut u2 as *mut u64);
    type Call<'a> = (&'a str, &'a str, Box<dyn FnMut() -> c_int + 'a>);
    let calls: Vec<Call> = vec![
        ("fmi3EnterEventMode", "no event mode", Box::new(|| unsafe { (api.EnterEventMode)(c) })),
        ("fmi3EnterStepMode", "no event mode", Box::new(|| unsafe { (api.EnterStepMode)(c) })),
        (
            "fmi3UpdateDiscreteStates",
            "no event mode",
            Box::new(|| unsafe { (api.UpdateDiscreteStates)(c, b, b, b, b, b, x) }),
        ),
        (
            "fmi3EvaluateDiscreteStates",
            "providesEvaluateDiscreteStates",
            Box::new(|| unsafe { (api.EvaluateDiscreteStates)(c) }),
        ),
        (
            "fmi3GetDirectionalDerivative",
            "providesDirectionalDerivatives",
            Box::new(|| unsafe { (api.GetDirectionalDerivative)(c, &vr, 1, &vr, 1, &1.0, 1, x, 1) }),
        ),
        (
            "fmi3GetAdjointDerivative",
            "providesAdjointDerivatives",
            Box::new(|| unsafe { (api.GetAdjointDerivative)(c, &vr, 1, &vr, 1, &1.0, 1, x, 1) }),
        ),
        (
            "fmi3GetOutputDerivatives",
            "maxOutputDerivativeOrder",
            Box::new(|| unsafe { (api.GetOutputDerivatives)(c, &vr, 1, &1, x, 1) }),
        ),
        (
            "fmi3GetNumberOfVariableDependencies",
            "providesPerElementDependencies",
            Box::new(|| unsafe { (api.GetNumberOfVariableDependencies)(c, vr, n) }),
        ),
        (
            "fmi3EnterConfigurationMode",
            "structural parameters",
            Box::new(|| unsafe { (api.EnterConfigurationMode)(c) }),
        ),
        (
            "fmi3GetIntervalDecimal",
            "no clocks",
            Box::new(|| unsafe { (api.GetIntervalDecimal)(c, &vr, 1, x, q) }),
        ),
        (
            "fmi3GetShiftFraction",
            "no clocks",
            Box::new(|| unsafe { (api.GetShiftFraction)(c, &vr, 1, u1, u2) }),
        ),
        ("fmi3GetClock", "a Clock", Box::new(|| unsafe { (api.GetClock)(c, &vr, 1, b) })),
        ("fmi3SetTime", "co-simulation only", Box::new(|| unsafe { (api.SetTime)(c, 1.0) })),
        (
            "fmi3GetContinuousStates",
            "co-simulation only",
            Box::new(|| unsafe { (api.GetContinuousStates)(c, x, 1) }),
        ),
        (
            "fmi3ActivateModelPartition",
            "co-simulation only",
            Box::new(|| unsafe { (api.ActivateModelPartition)(c, vr, 0.0) }),
        ),
    ];
    for (name, why, mut call) in calls {
        inst.start();
        assert_eq!(call(), ERROR, "{name}");
        let e = inst.last_error();
        assert!(e.contains(name) && e.contains(why), "{name}: {e}");
        assert_terminated(s, &inst, name);
        assert_eq!(inst.reset(), OK);
    }
}

pub fn instantiation_checks_its_arguments(s: &Scenario) {
    let f = fmu3(s);
    let path = format!("{}/{}/", env!("CARGO_MANIFEST_DIR"), s.resources);
    let refused = |r: Result<Instance3, Vec<LogLine>>, what: &str, says: &str| {
        let lines = r.err().unwrap_or_else(|| panic!("{what} must be refused"));
        assert!(lines.iter().any(|l| l.status == ERROR && l.message.contains(says)), "{what}: {lines:?}");
    };
    // The token of another FMU (the Battery's is not the Motor's, and so on) and a made-up one.
    let other = if s.model == "Battery" { "Motor" } else { "Battery" };
    let xml =
        std::fs::read_to_string(format!("{}/modelDescription/fmi3/{other}.xml", env!("CARGO_MANIFEST_DIR")))
            .unwrap();
    let other_token =
        xml.split("instantiationToken=\"").nth(1).unwrap().split('"').next().unwrap().to_string();
    refused(
        f.instantiate_with("x", &other_token, Some(&path), false, 0),
        "another FMU's token",
        "does not match",
    );
    refused(
        f.instantiate_with("x", "{00000000-0000-0000-0000-000000000000}", Some(&path), false, 0),
        "a made-up token",
        "does not match",
    );
    refused(f.instantiate_with("x", &f.token, Some(&path), true, 0), "eventModeUsed", "hasEventMode = false");
    refused(
        f.instantiate_with("x", &f.token, Some(&path), false, 2),
        "intermediate variables",
        "providesIntermediateUpdate",
    );
    refused(f.instantiate_with(" ", &f.token, Some(&path), false, 0), "a blank name", "instanceName");
    // Model Exchange and Scheduled Execution: NULL, with the reason told to the host's logger.
    let sink = Sink::default();
    let name = CString::new("me").unwrap();
    let env = &sink as *const Sink as *mut std::ffi::c_void;
    let me = unsafe {
        (f.api.InstantiateModelExchange)(
            name.as_ptr(),
            name.as_ptr(),
            std::ptr::null(),
            0,
            1,
            env,
            super::fmi3::logger(),
        )
    };
    let se = unsafe {
        (f.api.InstantiateScheduledExecution)(
            name.as_ptr(),
            name.as_ptr(),
            std::ptr::null(),
            0,
            1,
            env,
            super::fmi3::logger(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        )
    };
    assert!(me.is_null() && se.is_null());
    let lines = sink.lines.lock().unwrap().clone();
    assert!(lines.iter().any(|l| l.message.contains("<ModelExchange>")), "{lines:?}");
    assert!(lines.iter().any(|l| l.message.contains("<ScheduledExecution>")), "{lines:?}");
    // Resource paths: FMI 3.0's path with and without its trailing separator, and FMI 2.0's URI.
    let uri = format!("file://{}/{}", env!("CARGO_MANIFEST_DIR"), s.resources);
    for res in [path.clone(), path.trim_end_matches('/').to_string(), uri] {
        let inst = f.instantiate("res", Some(&res));
        inst.start();
        run3(s, &inst, 0.0, 5.0 * s.step);
    }
}

/// One value reference per variable: 0 is time (read-only), a reference read through another
/// type's function is refused naming the variable and its type, an unknown one naming the range,
/// a count of values unlike the count of references is refused; none of it changes a value.
pub fn value_references_and_types(s: &Scenario) {
    let f = fmu3(s);
    let inst = instance3(s, "vrs");
    inst.start();
    run3(s, &inst, 0.0, 3.0 * s.step);
    let api = inst.api();
    let out = f.vr(s.outputs[0]);
    let before = bits3(s, &inst);
    let st = inst.get_state();
    let declared = f.xml.split("<ModelVariables>").nth(1).unwrap().split("</ModelVariables>").next().unwrap();
    let n = declared.matches(" valueReference=\"").count() as u32;
    let (mut x, mut i32v, mut i64v, mut f32v) = (0.0f64, 0i32, 0i64, 0f32);
    let (x, i32v, i64v, f32v) =
        (&mut x as *mut f64, &mut i32v as *mut i32, &mut i64v as *mut i64, &mut f32v as *mut f32);
    type Check<'a> = (&'a str, Box<dyn Fn() -> c_int + 'a>, String);
    let checks: Vec<Check> = vec![
        ("set time", Box::new(|| inst.set_vr(0, 1.0)), "'time', the independent variable".into()),
        (
            "an Int32 read of a Float64",
            Box::new(|| unsafe { (api.GetInt32)(inst.c, &out, 1, i32v, 1) }),
            format!("'{}', a Float64, not an Int32", s.outputs[0]),
        ),
        (
            "an Int64 read of a Float64",
            Box::new(|| unsafe { (api.GetInt64)(inst.c, &out, 1, i64v, 1) }),
            "not an Int64".into(),
        ),
        (
            "an unknown reference",
            Box::new(move || unsafe { (api.GetFloat64)(inst.c, &n, 1, x, 1) }),
            format!("is not a variable of {} (its references run from 0 to {})", s.model, n - 1),
        ),
        (
            "nValues unlike nValueReferences",
            Box::new(|| unsafe { (api.GetFloat64)(inst.c, &out, 1, x, 2) }),
            "nValues = 2 but 1 value references".into(),
        ),
        ("a NaN input", Box::new(|| inst.set(s.inputs[0], f64::NAN)), "not a finite number".into()),
        (
            "a Float32 of a Float64",
            Box::new(|| unsafe { (api.GetFloat32)(inst.c, &out, 1, f32v, 1) }),
            "not a Float32".into(),
        ),
    ];
    for (what, call, says) in &checks {
        assert_eq!(call(), ERROR, "{what}");
        assert!(inst.last_error().contains(says.as_str()), "{what}: {}", inst.last_error());
        assert_eq!(bits3(s, &inst), before, "{what} changed nothing");
        assert_eq!(inst.set_state(st), OK);
    }
    // Empty calls of every type are legal, and an enumeration reads as an Int64.
    assert_eq!(unsafe { (api.GetUInt16)(inst.c, std::ptr::null(), 0, std::ptr::null_mut(), 0) }, OK);
    assert_eq!(
        unsafe { (api.SetBinary)(inst.c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null(), 0) },
        OK
    );
    if let Some(name) = enumeration_parameter(f) {
        let fresh = instance3(s, "enum");
        let v = fresh.get_int64_before_init(&name);
        assert_eq!(fresh.set_int64(&name, 9999), ERROR);
        assert!(fresh.last_error().contains("not an item of enumeration"), "{}", fresh.last_error());
        assert_eq!(fresh.reset(), OK);
        assert_eq!(fresh.set_int64(&name, v), OK, "{}", fresh.last_error());
    }
    // A fixed parameter outside its range is refused in its units.
    let (name, ok, bad) = s.fixed;
    let fresh = instance3(s, "range");
    assert_eq!(fresh.set(name, bad), ERROR);
    assert!(fresh.last_error().contains("outside its range"), "{}", fresh.last_error());
    assert_eq!(fresh.reset(), OK);
    assert_eq!(fresh.set(name, ok), OK);
    fresh.start();
    assert_eq!(fresh.set(name, ok), ERROR, "a fixed parameter cannot change in Step Mode");
    assert!(fresh.last_error().contains("state 'Step Mode'"), "{}", fresh.last_error());
}

fn enumeration_parameter(f: &Fmu3) -> Option<String> {
    f.xml
        .split("<Enumeration name=\"")
        .skip(1)
        .find(|d| d.contains("causality=\"parameter\""))
        .map(|d| d.split('"').next().unwrap().to_string())
}

impl Instance3 {
    /// An enumeration's start value, read in Initialization Mode and then reset.
    fn get_int64_before_init(&self, name: &str) -> i64 {
        assert_eq!(self.enter(0.0), OK);
        let v = self.get_int64(name);
        assert_eq!(self.reset(), OK);
        v
    }
}

/// FMU states: a round trip gives the same bits, a serialized state deserializes into another
/// instance (and one serialized through the FMI 2.0 face into an FMI 3.0 one: the format and the
/// token are the same), a corrupted one is refused, and fmi3SetFMUState leaves Terminated.
pub fn fmu_states(s: &Scenario) {
    let a = instance3(s, "a");
    a.start();
    run3(s, &a, 0.0, 10.0 * s.step);
    let st = a.get_state();
    run3(s, &a, 10.0 * s.step, 20.0 * s.step);
    let expected = bits3(s, &a);
    assert_eq!(a.set_state(st), OK);
    run3(s, &a, 10.0 * s.step, 20.0 * s.step);
    assert_eq!(bits3(s, &a), expected, "round trip");
    // Serialized into a fresh instance.
    let bytes = a.serialize(st);
    let b = instance3(s, "b");
    let restored = b.deserialize(&bytes).expect("deserialize");
    assert_eq!(b.set_state(restored), OK);
    run3(s, &b, 10.0 * s.step, 20.0 * s.step);
    assert_eq!(bits3(s, &b), expected, "serialized round trip");
    // Through the FMI 2.0 face: the same run, serialized there, restored here.
    let two = s.instance("fmi2");
    two.start();
    s.run(&two, 0.0, 10.0 * s.step);
    let st2 = two.get_state();
    let bytes2 = two.serialize(st2);
    let c = instance3(s, "c");
    let from2 = c.deserialize(&bytes2).expect("an FMI 2.0 state");
    assert_eq!(c.set_state(from2), OK);
    run3(s, &c, 10.0 * s.step, 20.0 * s.step);
    assert_eq!(bits3(s, &c), expected, "an FMI 2.0 state continues bit for bit in FMI 3.0");
    // Corrupted: one byte flipped, truncated.
    let mut flipped = bytes.clone();
    let k = flipped.len() / 2;
    flipped[k] ^= 0x40;
    for (what, data) in [("flipped", flipped), ("truncated", bytes[..bytes.len() - 3].to_vec())] {
        let d = instance3(s, "d");
        assert_eq!(d.deserialize(&data).err(), Some(ERROR), "{what}");
        assert!(d.last_error().contains("fmi3DeserializeFMUState"), "{what}: {}", d.last_error());
    }
    // Terminated by an error, then back to where the state was taken.
    assert_eq!(a.step(123.0, s.step), ERROR);
    assert_terminated(s, &a, "a step that does not continue");
    assert_eq!(a.set_state(st), OK, "fmi3SetFMUState leaves Terminated");
    run3(s, &a, 10.0 * s.step, 20.0 * s.step);
    assert_eq!(bits3(s, &a), expected, "and continues bit for bit");
}

/// FMI 3.0's logging rules: with loggingOn false the callback is never called, not even for an
/// error; with it true the statuses' categories are on (a refusal is explained) and the per-call
/// trace is not, until fmi3SetDebugLogging asks for it.
pub fn logging_follows_the_settings(s: &Scenario) {
    let f = fmu3(s);
    let quiet = f.instantiate_quiet("quiet");
    assert_eq!(quiet.exit(), ERROR);
    assert!(quiet.logs().is_empty(), "loggingOn = false: {:?}", quiet.logs());
    let told = instance3(s, "told");
    assert_eq!(told.exit(), ERROR);
    let logs = told.logs();
    assert!(logs.iter().any(|l| l.status == ERROR && l.category == "logStatusError"), "{logs:?}");
    assert!(logs.iter().all(|l| l.category != "logCalls"), "{logs:?}");
    assert_eq!(told.reset(), OK);
    let calls = CString::new("logCalls").unwrap();
    let p = calls.as_ptr();
    assert_eq!(unsafe { (told.api().SetDebugLogging)(told.c, 1, 1, &p) }, OK);
    told.start();
    assert!(told
        .logs()
        .iter()
        .any(|l| l.category == "logCalls" && l.message.contains("fmi3ExitInitializationMode")));
}

/// fmi3Reset returns every variable to its start value.
pub fn reset_returns_to_start(s: &Scenario) {
    let inst = instance3(s, "reset");
    inst.start();
    let start = bits3(s, &inst);
    run3(s, &inst, 0.0, 20.0 * s.step);
    assert_eq!(inst.reset(), OK);
    inst.start();
    assert_eq!(bits3(s, &inst), start);
}

impl super::conformance::CaseHost for Instance3 {
    fn prepare(&self, _: f64) -> c_int {
        OK
    }
    fn enter_at(&self, start: f64) -> c_int {
        self.enter(start)
    }
    fn exit_init(&self) -> c_int {
        self.exit()
    }
    fn set_number(&self, name: &str, x: f64) -> c_int {
        Instance3::set_number(self, name, x)
    }
    fn step_by(&self, t: f64, h: f64) -> c_int {
        self.step(t, h)
    }
    fn reals(&self, names: &[&str]) -> Vec<f64> {
        self.get_reals(names)
    }
    fn error(&self) -> String {
        self.last_error()
    }
}

/// Every reference case replayed through the FMI 3.0 functions: the committed results to 1e-12
/// of each output's largest magnitude, as the FMI 2.0 suite checks them.
pub fn reproduces_its_reference_cases(s: &Scenario) {
    super::conformance::replay_reference_cases(s, |name| instance3(s, name));
}

#[macro_export]
macro_rules! conformance3_tests {
    ($s:expr) => {
        mod conformance3_suite {
            use super::common::conformance3 as c;
            use super::*;
            #[test]
            fn exports_every_function_of_fmi3_functions_h() {
                c::exports_every_function(&$s)
            }
            #[test]
            fn bit_identical_to_the_fmi2_face() {
                c::bit_identical_to_fmi2(&$s)
            }
            #[test]
            fn every_call_from_every_state() {
                c::every_call_from_every_state(&$s)
            }
            #[test]
            fn unsupported_functions_say_why() {
                c::unsupported_functions_say_why(&$s)
            }
            #[test]
            fn instantiation_checks_its_arguments() {
                c::instantiation_checks_its_arguments(&$s)
            }
            #[test]
            fn value_references_and_types() {
                c::value_references_and_types(&$s)
            }
            #[test]
            fn fmu_states() {
                c::fmu_states(&$s)
            }
            #[test]
            fn logging_follows_the_settings() {
                c::logging_follows_the_settings(&$s)
            }
            #[test]
            fn reset_returns_to_start() {
                c::reset_returns_to_start(&$s)
            }
            #[test]
            fn reproduces_its_reference_cases() {
                c::reproduces_its_reference_cases(&$s)
            }
        }
    };
}
