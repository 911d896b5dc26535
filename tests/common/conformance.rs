//! What every FMU of this project must do through its C API, written once and run for each FMU
//! with a `Scenario`: `conformance_tests!(SCENARIO)` in an FMU's test file expands to the tests.
#![allow(dead_code)]

use super::*;
use std::ffi::{CStr, CString};

pub struct Scenario {
    pub package: &'static str,
    pub library: &'static str,
    pub model: &'static str,
    /// Real outputs compared between runs.
    pub outputs: &'static [&'static str],
    /// Sets the inputs held over the step that starts at t.
    pub drive: fn(&dyn Host, f64),
    /// A fixed Real parameter, a legal value for it, and a value outside its declared range.
    pub fixed: (&'static str, f64, f64),
    pub calculated: &'static str,
    /// Two Real inputs with a declared range.
    pub inputs: [&'static str; 2],
    pub step: f64,
    /// The folder of this repository that stands for the FMU's resources/ folder.
    pub resources: &'static str,
}

impl Scenario {
    pub fn fmu(&self) -> &'static Fmu {
        load(self.package, self.library, self.model)
    }
    /// An instance with logging on and the FMU's resources where an importer would put them.
    pub fn instance(&self, name: &str) -> Instance {
        // A model whose resources come from several folders reads copies gathered for it.
        let _ = powertrain::tools::packaging::spec(self.model).and_then(|s| s.resource_dir());
        let uri = format!("file://{}/{}", env!("CARGO_MANIFEST_DIR"), self.resources);
        self.fmu().instantiate_with(name, &self.fmu().guid, Some(&uri), true).expect("instantiate")
    }
    pub fn run(&self, inst: &Instance, from: f64, to: f64) {
        let mut t = from;
        while t < to - 1e-9 {
            (self.drive)(inst, t);
            assert_eq!(inst.step(t, self.step), OK, "{}", inst.last_error());
            t += self.step;
        }
    }
    fn bits(&self, inst: &Instance) -> Vec<u64> {
        inst.get_reals(self.outputs).iter().map(|v| v.to_bits()).collect()
    }
}

pub fn exports_and_platform(s: &Scenario) {
    let f = s.fmu();
    unsafe {
        assert_eq!(CStr::from_ptr((f.api.GetVersion)()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr((f.api.GetTypesPlatform)()).to_str().unwrap(), "default");
    }
}

pub fn lifecycle(s: &Scenario) {
    let inst = s.instance("life");
    inst.start();
    s.run(&inst, 0.0, 100.0 * s.step);
    let after = inst.get_reals(s.outputs);
    assert_eq!(unsafe { (inst.api().Terminate)(inst.c) }, OK);
    assert_eq!(inst.get_reals(s.outputs), after, "values stay readable after terminate");
}

/// The standard's error state: after any fmi2Error the instance refuses what would continue the
/// simulation (steps, terminate, setting values) with the state named, still gives its values,
/// and accepts the FMU-state functions, fmi2Reset and fmi2FreeInstance.
pub fn assert_in_error_state(s: &Scenario, inst: &Instance, after: &str) {
    let vr = s.fmu().vr(s.outputs[0]);
    let mut v = f64::NAN;
    assert_eq!(inst.step(0.0, s.step), ERROR, "after {after}: no step in the error state");
    assert!(
        inst.last_error().contains("not allowed in state 'error'"),
        "after {after}: {}",
        inst.last_error()
    );
    assert_eq!(unsafe { (inst.api().Terminate)(inst.c) }, ERROR, "after {after}: no terminate");
    assert_eq!(inst.set(s.inputs[0], inst.get(s.inputs[0])), ERROR, "after {after}: no values set");
    assert_eq!(unsafe { (inst.api().GetReal)(inst.c, &vr, 1, &mut v) }, OK, "after {after}: values readable");
    assert!(v.is_finite());
}

/// Each call in a wrong state is refused with the function and the state named, and puts the
/// instance in the error state, from which fmi2Reset brings it back.
pub fn wrong_state_calls(s: &Scenario) {
    let owned = s.instance("states");
    let inst = &owned;
    let api = inst.api();
    let c = inst.c;
    let vr = s.fmu().vr(s.outputs[0]);
    let mut v = 0.0;
    let mut status = 0;
    let instantiated = |inst: &Instance| assert_eq!(unsafe { (inst.api().Reset)(inst.c) }, OK);
    let initializing = |inst: &Instance| {
        instantiated(inst);
        assert_eq!(inst.setup(0.0), OK);
        assert_eq!(inst.enter(), OK);
    };
    let stepping = |inst: &Instance| {
        instantiated(inst);
        inst.start();
    };
    let terminated = |inst: &Instance| {
        stepping(inst);
        assert_eq!(inst.step(0.0, s.step), OK);
        assert_eq!(unsafe { (inst.api().Terminate)(inst.c) }, OK);
    };
    type Call<'a> = (&'a str, Box<dyn Fn() -> c_int + 'a>);
    let (vp, sp) = (&mut v as *mut f64, &mut status as *mut c_int);
    let step = |t: f64| -> Box<dyn Fn() -> c_int + '_> { Box::new(move || inst.step(t, s.step)) };
    type Case<'a> = (&'a str, &'a dyn Fn(&Instance), Vec<Call<'a>>);
    let cases: Vec<Case> = vec![
        (
            "instantiated",
            &instantiated,
            vec![
                ("fmi2DoStep", step(0.0)),
                ("fmi2GetReal", Box::new(|| unsafe { (api.GetReal)(c, &vr, 1, vp) })),
                ("fmi2ExitInitializationMode", Box::new(|| inst.exit())),
                ("fmi2Terminate", Box::new(|| unsafe { (api.Terminate)(c) })),
                ("fmi2CancelStep", Box::new(|| unsafe { (api.CancelStep)(c) })),
            ],
        ),
        (
            "initialization mode",
            &initializing,
            vec![
                ("fmi2SetupExperiment", Box::new(|| inst.setup(0.0))),
                ("fmi2EnterInitializationMode", Box::new(|| inst.enter())),
                ("fmi2DoStep", step(0.0)),
                ("fmi2Terminate", Box::new(|| unsafe { (api.Terminate)(c) })),
            ],
        ),
        (
            "step complete",
            &stepping,
            vec![
                ("fmi2SetupExperiment", Box::new(|| inst.setup(0.0))),
                ("fmi2EnterInitializationMode", Box::new(|| inst.enter())),
                ("fmi2ExitInitializationMode", Box::new(|| inst.exit())),
                ("fmi2CancelStep", Box::new(|| unsafe { (api.CancelStep)(c) })),
            ],
        ),
        (
            "terminated",
            &terminated,
            vec![
                ("fmi2DoStep", step(s.step)),
                ("fmi2SetReal", Box::new(|| inst.set(s.inputs[0], 1.0))),
                ("fmi2Terminate", Box::new(|| unsafe { (api.Terminate)(c) })),
            ],
        ),
    ];
    for (state, reach, calls) in &cases {
        for (name, call) in calls {
            reach(inst);
            assert_eq!(call(), ERROR, "{name} in state '{state}'");
            let e = inst.last_error();
            assert!(e.contains(name) && e.contains(&format!("not allowed in state '{state}'")), "{e}");
            assert_in_error_state(s, inst, &format!("{name} in state '{state}'"));
        }
    }
    // Values a state does not allow, with their reason.
    stepping(inst);
    assert_eq!(inst.set(s.fixed.0, s.fixed.1), ERROR, "a fixed parameter after initialization");
    assert!(inst.last_error().contains("fixed parameter"), "{}", inst.last_error());
    assert_in_error_state(s, inst, "a fixed parameter set after initialization");
    stepping(inst);
    assert_eq!(inst.set(s.outputs[0], 1.0), ERROR, "an output");
    assert!(inst.last_error().contains("an output"), "{}", inst.last_error());
    stepping(inst);
    assert_eq!(inst.set(s.calculated, 1.0), ERROR, "a calculated parameter");
    assert!(inst.last_error().contains("a calculated parameter"), "{}", inst.last_error());
    // fmi2Discard is not an error: the instance goes on.
    stepping(inst);
    assert_eq!(unsafe { (api.GetStatus)(c, 0, sp) }, DISCARD, "no asynchronous step to report on");
    assert_eq!(inst.step(0.0, s.step), OK, "a discarded status query changes nothing");
    // Model-exchange and unsupported functions are refused with a reason, as errors.
    terminated(inst);
    assert_eq!(unsafe { (api.EnterEventMode)(c) }, ERROR);
    assert!(inst.last_error().contains("co-simulation only"));
    terminated(inst);
    assert_eq!(unsafe { (api.GetDirectionalDerivative)(c, &vr, 1, &vr, 1, vp, vp) }, ERROR);
    assert!(inst.last_error().contains("not supported"), "{}", inst.last_error());
    terminated(inst);
    assert_eq!(unsafe { (api.SetRealInputDerivatives)(c, &vr, 1, &1, vp) }, ERROR);
    assert_in_error_state(s, inst, "fmi2SetRealInputDerivatives");
    stepping(inst);
    assert_eq!(inst.step(0.0, s.step), OK, "usable after all of that");
}

/// fmi2SetFMUstate with a state taken before the error brings the instance back, and the run
/// then goes on bit for bit as if the error had not happened.
pub fn error_state_recovers_through_set_fmu_state(s: &Scenario) {
    let reference = s.instance("no error");
    reference.start();
    // In two pieces as below: a run from 10 steps continues from 10 * step, not from the sum.
    s.run(&reference, 0.0, 10.0 * s.step);
    s.run(&reference, 10.0 * s.step, 20.0 * s.step);
    let owned = s.instance("error");
    let inst = &owned;
    inst.start();
    s.run(inst, 0.0, 10.0 * s.step);
    let st = inst.get_state();
    let t = 10.0 * s.step;
    let bad = 10_000u32;
    let mut r = 0.0;
    type Failure<'a> = (&'a str, Box<dyn Fn() -> c_int + 'a>);
    let failures: Vec<Failure> = vec![
        ("a NaN input", Box::new(|| inst.set(s.inputs[0], f64::NAN))),
        (
            "an unknown value reference",
            Box::new(move || unsafe { (inst.api().SetReal)(inst.c, &bad, 1, &1.0) }),
        ),
        ("a step that does not continue", Box::new(move || inst.step(t + s.step, s.step))),
        ("fmi2EnterInitializationMode now", Box::new(|| inst.enter())),
    ];
    for (what, fail) in &failures {
        assert_eq!(fail(), ERROR, "{what}");
        assert_in_error_state(s, inst, what);
        assert_eq!(
            unsafe { (inst.api().GetReal)(inst.c, &bad, 1, &mut r) },
            ERROR,
            "still no unknown references"
        );
        assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK, "{what}: SetFMUstate recovers");
    }
    s.run(inst, t, 20.0 * s.step);
    assert_eq!(s.bits(inst), s.bits(&reference), "bit for bit as without the errors");
}

pub fn communication_point_continuity(s: &Scenario) {
    let inst = s.instance("continuity");
    inst.start();
    assert_eq!(inst.step(0.0, 10.0 * s.step), OK);
    let st = inst.get_state();
    let t = 10.0 * s.step;
    for (t0, h) in [(5.0 * s.step, s.step), (t, 0.0), (t, -1.0), (f64::NAN, 1.0), (t, f64::INFINITY)] {
        assert_eq!(inst.step(t0, h), ERROR, "from {t0} by {h}");
        let e = inst.last_error();
        assert!(e.contains("does not continue") || e.contains("must be finite"), "{e}");
        assert_in_error_state(s, &inst, "a refused step");
        assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK);
    }
    assert_eq!(inst.step(t, s.step), OK, "usable again");
}

/// A positive step the clock cannot resolve (a host's last step to stopTime can be 1e-17 s) or
/// a subnormal one is legal: accepted, and every output stays finite. (The fuzzer found the
/// first: it handed the models a zero internal step.)
pub fn tiny_steps(s: &Scenario) {
    for h in [1e-12, 1e-17, 1e-300, 5e-312] {
        for t in [0.0, 10.0 * s.step] {
            let inst = s.instance("tiny");
            inst.start();
            s.run(&inst, 0.0, t);
            assert_eq!(inst.step(t, h), OK, "a step of {h} s at {t} s: {}", inst.last_error());
            for (name, x) in s.outputs.iter().zip(inst.get_reals(s.outputs)) {
                assert!(x.is_finite(), "{name} = {x} after a step of {h} s at {t} s");
            }
            assert_eq!(inst.step(t + h, s.step), OK, "and on from there");
        }
    }
}

/// An experiment that starts later and has a stop time: the clock starts at startTime, a step
/// must continue from there, and no step may end past stopTime.
pub fn start_and_stop_time(s: &Scenario) {
    let (start, stop) = (100.0, 100.0 + 10.0 * s.step);
    let inst = s.instance("start and stop");
    assert_eq!(unsafe { (inst.api().SetupExperiment)(inst.c, 0, 0.0, start, 1, stop) }, OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), OK, "{}", inst.last_error());
    assert_eq!(inst.last_successful_time(), start, "the clock starts at startTime");
    let st = inst.get_state();
    assert_eq!(inst.step(0.0, s.step), ERROR, "a step from 0 does not continue from startTime");
    assert!(inst.last_error().contains("does not continue"), "{}", inst.last_error());
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK);
    let mut t = start;
    for _ in 0..10 {
        (s.drive)(&inst, t);
        assert_eq!(inst.step(t, s.step), OK, "{}", inst.last_error());
        t += s.step;
    }
    assert!((inst.last_successful_time() - stop).abs() < 1e-9 * stop, "{}", inst.last_successful_time());
    assert_eq!(inst.step(t, s.step), ERROR, "a step past stopTime");
    assert!(inst.last_error().contains("stopTime"), "{}", inst.last_error());
    // A stop before the start is refused when the experiment is set up.
    let other = s.instance("stop before start");
    assert_eq!(unsafe { (other.api().SetupExperiment)(other.c, 0, 0.0, start, 1, start - 1.0) }, ERROR);
}

pub fn unknown_value_references(s: &Scenario) {
    let inst = s.instance("vrs");
    inst.start();
    let api = inst.api();
    let bad = 10_000u32;
    let (mut r, mut i) = (0.0, 0);
    let mut p: *const std::os::raw::c_char = std::ptr::null();
    let (r, i, p) = (&mut r as *mut f64, &mut i as *mut c_int, &mut p as *mut *const std::os::raw::c_char);
    let st = inst.get_state();
    unsafe {
        let calls: [(&str, &dyn Fn() -> c_int); 6] = [
            ("fmi2GetReal", &|| (api.GetReal)(inst.c, &bad, 1, r)),
            ("fmi2SetReal", &|| (api.SetReal)(inst.c, &bad, 1, &1.0)),
            ("fmi2GetInteger", &|| (api.GetInteger)(inst.c, &bad, 1, i)),
            ("fmi2GetBoolean", &|| (api.GetBoolean)(inst.c, &bad, 1, i)),
            ("fmi2GetString", &|| (api.GetString)(inst.c, &bad, 1, p)),
            ("fmi2GetReal with NULL", &|| (api.GetReal)(inst.c, std::ptr::null(), 1, r)),
        ];
        for (name, call) in calls {
            assert_eq!(call(), ERROR, "{name}");
            let e = inst.last_error();
            assert!(e.contains("value reference 10000") || e.contains("NULL array"), "{name}: {e}");
            assert_in_error_state(s, &inst, name);
            assert_eq!((api.SetFMUstate)(inst.c, st), OK);
        }
        assert_eq!((api.GetReal)(inst.c, std::ptr::null(), 0, std::ptr::null_mut()), OK);
    }
}

pub fn bad_values_are_refused_and_change_nothing(s: &Scenario) {
    let inst = s.instance("ranges");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    let (name, legal, outside) = s.fixed;
    assert_eq!(inst.set(name, legal), OK);
    let st = inst.get_state();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, outside] {
        assert_eq!(inst.set(name, bad), ERROR, "{bad}");
        let e = inst.last_error();
        assert!(e.contains(name) && e.contains(&format!("{bad}")), "{e}");
        assert_eq!(inst.get(name), legal, "the previous value is kept, and readable in the error state");
        assert_in_error_state(s, &inst, &format!("{name} = {bad}"));
        assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK, "back in initialization mode");
    }
    // A refused array call changes none of its values.
    let [a, b] = s.inputs;
    let (a0, b0) = (inst.get(a), inst.get(b));
    let vrs = [s.fmu().vr(a), s.fmu().vr(b)];
    let vals = [a0 + 1.0, f64::NAN];
    assert_eq!(unsafe { (inst.api().SetReal)(inst.c, vrs.as_ptr(), 2, vals.as_ptr()) }, ERROR);
    assert_eq!((inst.get(a), inst.get(b)), (a0, b0));
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK);
    assert_eq!(inst.exit(), OK);
    let running = inst.get_state();
    assert_eq!(inst.set(a, f64::NAN), ERROR);
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, running) }, OK);
    assert_eq!(inst.set(b, 1e300), ERROR);
    assert!(inst.last_error().contains("outside its range"), "{}", inst.last_error());
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, running) }, OK);
    assert_eq!(inst.step(0.0, s.step), OK);
}

pub fn guid_and_fmu_type(s: &Scenario) {
    let f = s.fmu();
    let logs = f.instantiate_with("g", "{00000000-0000-0000-0000-000000000000}", None, false).err().unwrap();
    assert!(logs.iter().any(|l| l.message.contains("does not match")), "{logs:?}");
    let name = CString::new("me").unwrap();
    let g = CString::new(f.guid.as_str()).unwrap();
    let c = unsafe {
        (f.api.Instantiate)(name.as_ptr(), 0, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0)
    };
    assert!(c.is_null(), "NULL callbacks");
}

pub fn resource_locations(s: &Scenario) {
    let f = s.fmu();
    for uri in
        ["file:///tmp/some%20dir/resources", "file:/tmp/x", "file://localhost/tmp/x/", "file:///tmp/%C3%A9"]
    {
        assert!(f.instantiate_with("uri", &f.guid, Some(uri), false).is_ok(), "{uri}");
    }
    assert!(f.instantiate_with("uri", &f.guid, None, false).is_ok(), "NULL location");
    for uri in ["http://example.org/r", "file://server/share", "file:///bad%zz", "relative/path"] {
        let logs = f
            .instantiate_with("uri", &f.guid, Some(uri), false)
            .err()
            .unwrap_or_else(|| panic!("{uri} accepted"));
        assert!(logs.iter().any(|l| l.message.contains("fmuResourceLocation")), "{uri}: {logs:?}");
    }
}

pub fn instances_are_independent(s: &Scenario) {
    let fresh = s.instance("fresh");
    fresh.start();
    let a = s.instance("a");
    let b = s.instance("b");
    a.start();
    b.start();
    s.run(&a, 0.0, 50.0 * s.step);
    assert_eq!(s.bits(&b), s.bits(&fresh), "b is untouched by a's run");
    assert_ne!(s.bits(&a), s.bits(&fresh));
}

pub fn threads_are_bit_identical(s: &'static Scenario) {
    let handles: Vec<_> = (0..8)
        .map(|k| {
            std::thread::spawn(move || {
                let inst = s.instance(&format!("thread{k}"));
                inst.start();
                s.run(&inst, 0.0, 400.0 * s.step);
                s.bits(&inst)
            })
        })
        .collect();
    let results: Vec<Vec<u64>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for r in &results[1..] {
        assert_eq!(r, &results[0]);
    }
}

pub fn fmu_state_round_trip(s: &Scenario) {
    let inst = s.instance("state");
    inst.start();
    s.run(&inst, 0.0, 100.0 * s.step);
    let st = inst.get_state();
    s.run(&inst, 100.0 * s.step, 300.0 * s.step);
    let first = s.bits(&inst);
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK);
    s.run(&inst, 100.0 * s.step, 300.0 * s.step);
    assert_eq!(first, s.bits(&inst), "restored and stepped again: bit for bit");

    let bytes = inst.serialize(st);
    let other = s.instance("other");
    let s2 = other.deserialize(&bytes).expect("deserialize");
    assert_eq!(unsafe { (other.api().SetFMUstate)(other.c, s2) }, OK);
    s.run(&other, 100.0 * s.step, 300.0 * s.step);
    assert_eq!(first, s.bits(&other), "serialized into another instance: bit for bit");

    let mut slot = st;
    assert_eq!(unsafe { (inst.api().GetFMUstate)(inst.c, &mut slot) }, OK);
    assert_eq!(slot, st, "the same allocation is reused");
    assert_eq!(unsafe { (inst.api().FreeFMUstate)(inst.c, &mut slot) }, OK);
    assert!(slot.is_null());
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, ERROR, "a freed state is refused");
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, s2) }, ERROR, "another instance's state is refused");
}

/// A state holds everything that determines the future, inputs and the clock's
/// lastSuccessfulTime included, and a state of another FMU is refused by its GUID even when its
/// checksum is right.
pub fn fmu_state_holds_inputs_and_time_and_belongs_to_its_fmu(s: &Scenario) {
    let inst = s.instance("holds");
    inst.start();
    s.run(&inst, 0.0, 20.0 * s.step);
    let [a, _] = s.inputs;
    let mine = inst.get(a) * 0.5 + 0.25;
    assert_eq!(inst.set(a, mine), OK);
    let st = inst.get_state();
    let t = inst.last_successful_time();
    s.run(&inst, 20.0 * s.step, 30.0 * s.step);
    assert_eq!(inst.set(a, mine * 0.5), OK);
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK);
    assert_eq!(inst.get(a), mine, "the input as it was when the state was taken");
    assert_eq!(inst.last_successful_time(), t, "lastSuccessfulTime as it was");
    // Another FMU's GUID, resealed with a valid checksum: refused by the GUID, before decoding.
    let mut bytes = inst.serialize(st);
    let guid_at = 8 + 2;
    bytes[guid_at + 1] = if bytes[guid_at + 1] == b'0' { b'1' } else { b'0' };
    let n = bytes.len();
    let crc = crc32fast::hash(&bytes[..n - 4]);
    bytes[n - 4..].copy_from_slice(&crc.to_le_bytes());
    assert_eq!(inst.deserialize(&bytes).err(), Some(ERROR));
    assert!(inst.last_error().contains("belongs to FMU"), "{}", inst.last_error());
}

pub fn corrupted_states(s: &Scenario) {
    let inst = s.instance("corrupt");
    inst.start();
    s.run(&inst, 0.0, 50.0 * s.step);
    let st = inst.get_state();
    let bytes = inst.serialize(st);
    let before = s.bits(&inst);
    for cut in [0, 1, 8, 20, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(inst.deserialize(&bytes[..cut]).err(), Some(ERROR), "truncated to {cut}");
    }
    for i in (0..bytes.len()).step_by(7) {
        let mut b = bytes.clone();
        b[i] ^= 0x5a;
        assert_eq!(inst.deserialize(&b).err(), Some(ERROR), "byte {i} flipped");
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(inst.deserialize(&longer).err(), Some(ERROR));
    assert!(inst.last_error().contains("fmi2DeSerializeFMUstate"));
    assert_eq!(before, s.bits(&inst), "nothing changed");
    assert_in_error_state(s, &inst, "a corrupted state");
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, st) }, OK, "the good state recovers");
    assert_eq!(inst.step(50.0 * s.step, s.step), OK);
}

pub fn reset(s: &Scenario) {
    let inst = s.instance("reset");
    inst.start();
    let initial = s.bits(&inst);
    s.run(&inst, 0.0, 200.0 * s.step);
    let first = s.bits(&inst);
    assert_eq!(unsafe { (inst.api().Reset)(inst.c) }, OK);
    inst.start();
    assert_eq!(initial, s.bits(&inst), "start values again");
    s.run(&inst, 0.0, 200.0 * s.step);
    assert_eq!(first, s.bits(&inst));
}

pub fn logger_gets_percent_as_text(s: &Scenario) {
    let inst = s.instance("%s%n%d logger");
    let cat = CString::new("log%s%n%x").unwrap();
    let p = cat.as_ptr();
    assert_eq!(unsafe { (inst.api().SetDebugLogging)(inst.c, 1, 1, &p) }, ERROR);
    let line = inst.logs().last().cloned().unwrap();
    assert_eq!(line.format, "%s");
    assert!(line.message.contains("'log%s%n%x'"), "{}", line.message);
    assert_eq!(line.category, "logStatusError");
    assert_eq!(unsafe { (inst.api().Reset)(inst.c) }, OK, "an unknown category is an error: reset");
    let ev = CString::new("logEvents").unwrap();
    let p = ev.as_ptr();
    assert_eq!(unsafe { (inst.api().SetDebugLogging)(inst.c, 1, 1, &p) }, OK);
    assert_eq!(unsafe { (inst.api().SetDebugLogging)(inst.c, 0, 0, std::ptr::null()) }, OK);
}

/// glibc's per-thread cache keeps freed chunks counted as in use, which would read as a leak;
/// the count is exact with it off, which can only be set at process start: this re-runs the
/// test binary for the inner test alone.
pub fn leaks_nothing_outer() {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", "leak_count_inner", "--nocapture", "--test-threads=1"])
        .env("GLIBC_TUNABLES", "glibc.malloc.tcache_count=0")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && text.contains("1 passed"), "{text}");
}

pub fn leaks_nothing_inner(s: &Scenario) {
    // The process heap, shared by the test and the library (both allocate with libc malloc).
    let allocated = || unsafe { libc::mallinfo2().uordblks };
    let cycle = |k: usize| {
        let i = s.instance("cycle");
        i.start();
        (s.drive)(&i, 0.0);
        assert_eq!(i.step(0.0, s.step), OK);
        let mut st = i.get_state();
        let bytes = i.serialize(st);
        let _restored = i.deserialize(&bytes).unwrap(); // freed with the instance
        if k.is_multiple_of(2) {
            assert_eq!(unsafe { (i.api().FreeFMUstate)(i.c, &mut st) }, OK);
        }
    };
    // Warm-up: one-time allocations of the test harness and the C runtime are not leaks.
    (0..200).for_each(cycle);
    let before = allocated();
    let cycles: usize = std::env::var("LEAK_CYCLES").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000);
    (0..cycles).for_each(cycle);
    let after = allocated();
    println!("heap in use: {before} bytes before, {after} after {cycles} cycles");
    assert!(after <= before + 1024, "heap grew from {before} to {after} bytes over {cycles} cycles");
}

/// What replaying a reference case needs of an instance, whichever standard made it.
pub trait CaseHost {
    /// Before the parameters are set (FMI 2.0's fmi2SetupExperiment).
    fn prepare(&self, start: f64) -> c_int;
    fn enter_at(&self, start: f64) -> c_int;
    fn exit_init(&self) -> c_int;
    /// A parameter or input by the type its declaration has, given as a number.
    fn set_number(&self, name: &str, x: f64) -> c_int;
    fn step_by(&self, t: f64, h: f64) -> c_int;
    fn reals(&self, names: &[&str]) -> Vec<f64>;
    fn error(&self) -> String;
}

impl CaseHost for Instance {
    fn prepare(&self, start: f64) -> c_int {
        self.setup(start)
    }
    fn enter_at(&self, _: f64) -> c_int {
        self.enter()
    }
    fn exit_init(&self) -> c_int {
        self.exit()
    }
    fn set_number(&self, name: &str, x: f64) -> c_int {
        match self.fmu.kind(name) {
            "Real" => self.set(name, x),
            "Boolean" => self.set_bool(name, x != 0.0),
            _ => self.set_int(name, x as i32),
        }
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

/// Every reference case of the FMU (data/reference/, as `package --references` made them from
/// the model through the layer in-process) replayed through the exported C functions of an
/// instance `make` gives, as scripts/cross_check.py does in fmpy: the same numbers to the
/// rounding of the CSV's shortest round-trip decimals, so 1e-12 of each output's largest
/// magnitude.
pub fn replay_reference_cases<H: CaseHost>(s: &Scenario, make: impl Fn(&str) -> H) {
    use powertrain::tools::cross_check::Table;
    let spec = powertrain::tools::packaging::all().into_iter().find(|x| x.name == s.model).unwrap();
    assert!(!spec.cases.is_empty());
    for case in spec.cases {
        let files = spec.committed_case(case).unwrap();
        let text = |suffix: &str| {
            files.iter().find(|f| f.0.ends_with(suffix)).map(|f| String::from_utf8_lossy(&f.1).into_owned())
        };
        let reference = Table::from_csv(&text("_ref.csv").unwrap()).unwrap();
        let inst = make(case.name);
        assert_eq!(inst.prepare(case.start), OK);
        for (name, value) in case.parameters {
            assert_eq!(inst.set_number(name, value.as_f64()), OK, "{}", inst.error());
        }
        assert_eq!(inst.enter_at(case.start), OK);
        let inputs = |t: f64| {
            for sig in case.inputs {
                assert_eq!(inst.set_number(sig.name, sig.at(t)), OK, "{}: {}", sig.name, inst.error());
            }
        };
        inputs(case.start);
        assert_eq!(inst.exit_init(), OK, "{}", inst.error());
        let scale: Vec<f64> = (0..reference.names.len())
            .map(|k| reference.column(k).fold(0.0, |m: f64, x| m.max(x.abs())))
            .collect();
        let names: Vec<&str> = reference.names[1..].iter().map(String::as_str).collect();
        for (k, row) in reference.rows.iter().enumerate() {
            if k > 0 {
                let t = case.time(k - 1);
                inputs(t);
                assert_eq!(inst.step_by(t, case.step), OK, "{} at {t}: {}", case.name, inst.error());
            }
            for (j, y) in inst.reals(&names).iter().enumerate() {
                let (r, tol) = (row[j + 1], 1e-12 * scale[j + 1]);
                assert!((y - r).abs() <= tol, "{} {}, t = {}: {y} vs {r}", case.name, names[j], row[0]);
            }
        }
    }
}

pub fn reproduces_its_reference_cases(s: &Scenario) {
    replay_reference_cases(s, |name| s.instance(name));
}

#[macro_export]
macro_rules! conformance_tests {
    ($s:expr) => {
        mod conformance_suite {
            use super::common::conformance as c;
            use super::*;
            #[test]
            fn reproduces_its_reference_cases() {
                c::reproduces_its_reference_cases(&$s)
            }
            #[test]
            fn exports_and_platform() {
                c::exports_and_platform(&$s)
            }
            #[test]
            fn lifecycle() {
                c::lifecycle(&$s)
            }
            #[test]
            fn wrong_state_calls_are_refused_into_the_error_state_which_reset_leaves() {
                c::wrong_state_calls(&$s)
            }
            #[test]
            fn an_fmu_state_holds_inputs_and_time_and_belongs_to_its_fmu() {
                c::fmu_state_holds_inputs_and_time_and_belongs_to_its_fmu(&$s)
            }
            #[test]
            fn start_time_and_stop_time_are_kept() {
                c::start_and_stop_time(&$s)
            }
            #[test]
            fn steps_shorter_than_the_clock_resolves_are_accepted() {
                c::tiny_steps(&$s)
            }
            #[test]
            fn set_fmu_state_recovers_from_the_error_state_bit_for_bit() {
                c::error_state_recovers_through_set_fmu_state(&$s)
            }
            #[test]
            fn communication_point_must_continue() {
                c::communication_point_continuity(&$s)
            }
            #[test]
            fn unknown_value_references_are_errors() {
                c::unknown_value_references(&$s)
            }
            #[test]
            fn nan_infinite_and_out_of_range_values_are_refused() {
                c::bad_values_are_refused_and_change_nothing(&$s)
            }
            #[test]
            fn guid_mismatch_and_missing_callbacks_are_refused() {
                c::guid_and_fmu_type(&$s)
            }
            #[test]
            fn resource_locations_of_every_legal_form() {
                c::resource_locations(&$s)
            }
            #[test]
            fn two_instances_do_not_affect_each_other() {
                c::instances_are_independent(&$s)
            }
            #[test]
            fn eight_threads_give_bit_identical_results() {
                c::threads_are_bit_identical(&$s)
            }
            #[test]
            fn fmu_state_round_trip_is_bit_for_bit() {
                c::fmu_state_round_trip(&$s)
            }
            #[test]
            fn corrupted_serialized_states_are_errors() {
                c::corrupted_states(&$s)
            }
            #[test]
            fn reset_returns_to_start_values() {
                c::reset(&$s)
            }
            #[test]
            fn logger_gets_percent_signs_as_text() {
                c::logger_gets_percent_as_text(&$s)
            }
            #[test]
            fn ten_thousand_instances_leak_nothing() {
                c::leaks_nothing_outer()
            }
        }
        #[test]
        #[ignore = "run by ten_thousand_instances_leak_nothing in a process of its own"]
        fn leak_count_inner() {
            common::conformance::leaks_nothing_inner(&$s)
        }
    };
}
