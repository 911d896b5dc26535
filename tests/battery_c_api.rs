//! The Battery FMU driven through its C API, as an importer drives it.

mod common;
use common::*;
use std::ffi::{CStr, CString};
use std::os::raw::c_int;

fn fmu() -> &'static Fmu {
    load("battery-fmu", "Battery", "Battery")
}

const OUTPUTS: &[&str] = &[
    "voltage",
    "openCircuitVoltage",
    "SOC",
    "chargeDrawn",
    "power",
    "lossPower",
    "energyChemical",
    "energyTerminal",
    "energyLoss",
    "temperature",
];

/// A deterministic current profile: discharge, regenerative pulses, rest.
fn current_at(t: f64) -> f64 {
    let phase = (t / 37.0).floor() as i64 % 4;
    [45.0, -20.0, 80.0, 0.0][phase as usize]
}

fn run(inst: &Instance, from: f64, to: f64, h: f64) {
    let mut t = from;
    while t < to - 1e-9 {
        assert_eq!(inst.set("current", current_at(t)), OK);
        assert_eq!(inst.step(t, h), OK, "{}", inst.last_error());
        t += h;
    }
}

#[test]
fn exports_exactly_the_standard_functions_and_platform() {
    let f = fmu();
    unsafe {
        assert_eq!(CStr::from_ptr((f.api.GetVersion)()).to_str().unwrap(), "2.0");
        assert_eq!(
            CStr::from_ptr((f.api.GetTypesPlatform)()).to_str().unwrap(),
            "default"
        );
    }
}

#[test]
fn full_lifecycle() {
    let inst = fmu().instantiate("life");
    inst.start();
    let v0 = inst.get("voltage");
    assert!(v0 > 300.0 && v0 < 420.0, "{v0}");
    run(&inst, 0.0, 600.0, 1.0);
    let soc = inst.get("SOC");
    assert!(soc < 0.9 && soc > 0.5);
    assert_eq!(unsafe { (inst.api().Terminate)(inst.c) }, OK);
    // Values can still be read after terminate.
    assert_eq!(inst.get("SOC"), soc);
}

#[test]
fn wrong_state_calls_are_refused_and_leave_the_instance_usable() {
    let inst = fmu().instantiate("states");
    let api = inst.api();
    let c = inst.c;
    let vr = fmu().vr("SOC");
    let mut v = 0.0;
    unsafe {
        // Instantiated
        assert_eq!(inst.step(0.0, 1.0), ERROR);
        assert_eq!((api.GetReal)(c, &vr, 1, &mut v), ERROR);
        assert_eq!(inst.exit(), ERROR);
        assert_eq!((api.Terminate)(c), ERROR);
        assert_eq!((api.CancelStep)(c), ERROR);
        assert!(
            inst.last_error().contains("not allowed in state 'instantiated'"),
            "{}",
            inst.last_error()
        );
        assert_eq!(inst.setup(0.0), OK);
        assert_eq!(inst.enter(), OK);
        // Initialization mode
        assert_eq!(inst.setup(0.0), ERROR);
        assert_eq!(inst.enter(), ERROR);
        assert_eq!(inst.step(0.0, 1.0), ERROR);
        assert_eq!((api.Terminate)(c), ERROR);
        assert_eq!(inst.exit(), OK);
        // Step complete
        assert_eq!(inst.setup(0.0), ERROR);
        assert_eq!(inst.enter(), ERROR);
        assert_eq!(inst.exit(), ERROR);
        assert_eq!(
            inst.set("SOC0", 0.5),
            ERROR,
            "a fixed parameter after initialization"
        );
        assert!(
            inst.last_error().contains("fixed parameter"),
            "{}",
            inst.last_error()
        );
        assert_eq!(inst.set("voltage", 1.0), ERROR, "an output");
        assert_eq!(inst.set("pack.capacity", 1.0), ERROR, "a calculated parameter");
        let mut st = 0;
        assert_eq!(
            (api.GetStatus)(c, 0, &mut st),
            DISCARD,
            "no asynchronous step to report on"
        );
        assert_eq!(inst.step(0.0, 1.0), OK);
        assert_eq!((api.Terminate)(c), OK);
        // Terminated
        assert_eq!(inst.step(1.0, 1.0), ERROR);
        assert_eq!(inst.set("current", 1.0), ERROR);
        assert_eq!((api.GetReal)(c, &vr, 1, &mut v), OK);
        // Model-exchange and unsupported functions are refused with a reason.
        assert_eq!((api.EnterEventMode)(c), ERROR);
        assert!(inst.last_error().contains("co-simulation only"));
        assert_eq!(
            (api.GetDirectionalDerivative)(c, &vr, 1, &vr, 1, &v, &mut v),
            ERROR
        );
        assert_eq!((api.Reset)(c), OK);
    }
    inst.start();
    assert_eq!(inst.step(0.0, 1.0), OK);
}

#[test]
fn communication_point_must_continue() {
    let inst = fmu().instantiate("continuity");
    inst.start();
    assert_eq!(inst.step(0.0, 10.0), OK);
    assert_eq!(inst.step(5.0, 10.0), ERROR);
    assert!(
        inst.last_error().contains("does not continue"),
        "{}",
        inst.last_error()
    );
    assert_eq!(inst.step(10.0, 0.0), ERROR);
    assert_eq!(inst.step(10.0, -1.0), ERROR);
    assert_eq!(inst.step(f64::NAN, 1.0), ERROR);
    assert_eq!(inst.step(10.0, 10.0), OK, "still usable");
}

#[test]
fn unknown_value_references_are_errors() {
    let inst = fmu().instantiate("vrs");
    inst.start();
    let api = inst.api();
    let bad = 10_000u32;
    let mut r = 0.0;
    let mut i = 0;
    let mut s: *const std::os::raw::c_char = std::ptr::null();
    unsafe {
        assert_eq!((api.GetReal)(inst.c, &bad, 1, &mut r), ERROR);
        assert!(
            inst.last_error().contains("value reference 10000"),
            "{}",
            inst.last_error()
        );
        assert_eq!((api.SetReal)(inst.c, &bad, 1, &1.0), ERROR);
        assert_eq!((api.GetInteger)(inst.c, &bad, 1, &mut i), ERROR);
        assert_eq!((api.GetBoolean)(inst.c, &bad, 1, &mut i), ERROR);
        assert_eq!((api.GetString)(inst.c, &bad, 1, &mut s), ERROR);
        // NULL arrays with a non-zero length, and the empty call.
        assert_eq!((api.GetReal)(inst.c, std::ptr::null(), 1, &mut r), ERROR);
        assert_eq!(
            (api.GetReal)(inst.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
    }
}

#[test]
fn nan_infinite_and_out_of_range_values_are_refused_and_nothing_changes() {
    let inst = fmu().instantiate("ranges");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set("SOC0", 0.7), OK);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1.5, -0.1] {
        assert_eq!(inst.set("SOC0", bad), ERROR, "{bad}");
        let e = inst.last_error();
        assert!(e.contains("SOC0") && e.contains(&format!("{bad}")), "{e}");
    }
    assert_eq!(inst.get("SOC"), 0.7, "the previous value is kept");
    assert_eq!(inst.set_int("pack.nSeries", 0), ERROR);
    assert!(inst.last_error().contains("[1, 10000]"), "{}", inst.last_error());
    // A refused array call changes none of its values.
    let vrs = [fmu().vr("current"), fmu().vr("ambientTemperature")];
    let vals = [12.0, f64::NAN];
    assert_eq!(
        unsafe { (inst.api().SetReal)(inst.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        ERROR
    );
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.get("power"), 0.0, "current stayed 0");
    assert_eq!(inst.set("ambientTemperature", 1000.0), ERROR);
    assert_eq!(inst.set("current", f64::NAN), ERROR);
    assert_eq!(inst.step(0.0, 1.0), OK);
}

#[test]
fn inconsistent_parameters_fail_initialization_but_can_be_fixed() {
    let inst = fmu().instantiate("init");
    assert_eq!(inst.setup(0.0), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set("SOC0", 0.01), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(
        inst.last_error().contains("cell.Ecutoff"),
        "{}",
        inst.last_error()
    );
    assert_eq!(inst.set("SOC0", 0.5), OK);
    assert_eq!(inst.exit(), OK);
}

#[test]
fn guid_mismatch_and_model_exchange_are_refused() {
    let f = fmu();
    let logs = f
        .instantiate_with("g", "{00000000-0000-0000-0000-000000000000}", None, false)
        .err()
        .unwrap();
    assert!(
        logs.iter().any(|l| l.message.contains("does not match")),
        "{logs:?}"
    );
    let sink_name = CString::new("me").unwrap();
    let g = CString::new(f.guid.as_str()).unwrap();
    let c = unsafe {
        (f.api.Instantiate)(
            sink_name.as_ptr(),
            0,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "NULL callbacks");
}

#[test]
fn resource_locations_of_every_legal_form() {
    let f = fmu();
    for uri in [
        "file:///tmp/some%20dir/resources",
        "file:/tmp/x",
        "file://localhost/tmp/x/",
        "file:///tmp/%C3%A9",
    ] {
        let inst = f.instantiate_with("uri", &f.guid, Some(uri), false);
        assert!(inst.is_ok(), "{uri}");
    }
    assert!(
        f.instantiate_with("uri", &f.guid, None, false).is_ok(),
        "NULL location"
    );
    for uri in [
        "http://example.org/r",
        "file://server/share",
        "file:///bad%zz",
        "relative/path",
    ] {
        let logs = f
            .instantiate_with("uri", &f.guid, Some(uri), false)
            .err()
            .unwrap_or_else(|| panic!("{uri} accepted"));
        assert!(
            logs.iter().any(|l| l.message.contains("fmuResourceLocation")),
            "{uri}: {logs:?}"
        );
    }
}

#[test]
fn two_instances_do_not_affect_each_other() {
    let a = fmu().instantiate("a");
    let b = fmu().instantiate("b");
    a.start();
    assert_eq!(b.setup(0.0), OK);
    assert_eq!(b.enter(), OK);
    assert_eq!(b.set("SOC0", 0.6), OK);
    assert_eq!(b.exit(), OK);
    assert_eq!(a.set("current", 30.0), OK);
    assert_eq!(b.set("current", -5.0), OK);
    for k in 0..100 {
        assert_eq!(a.step(k as f64, 1.0), OK);
        assert_eq!(b.step(k as f64, 1.0), OK);
    }
    assert!((a.get("chargeDrawn") - 3000.0).abs() < 1e-9);
    assert!((b.get("chargeDrawn") + 500.0).abs() < 1e-9);
    assert!(a.get("SOC") < 0.9 && b.get("SOC") > 0.6);
}

#[test]
fn eight_threads_give_bit_identical_results() {
    let f = fmu();
    let handles: Vec<_> = (0..8)
        .map(|k| {
            std::thread::spawn(move || {
                let inst = f.instantiate(&format!("thread{k}"));
                inst.start();
                run(&inst, 0.0, 2000.0, 0.5);
                inst.get_reals(OUTPUTS)
                    .iter()
                    .map(|v| v.to_bits())
                    .collect::<Vec<u64>>()
            })
        })
        .collect();
    let results: Vec<Vec<u64>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for r in &results[1..] {
        assert_eq!(r, &results[0]);
    }
}

#[test]
fn fmu_state_round_trip_reproduces_the_run_bit_for_bit() {
    let inst = fmu().instantiate("state");
    inst.start();
    run(&inst, 0.0, 300.0, 1.0);
    let s = inst.get_state();
    run(&inst, 300.0, 900.0, 1.0);
    let first: Vec<u64> = inst.get_reals(OUTPUTS).iter().map(|v| v.to_bits()).collect();
    assert_eq!(unsafe { (inst.api().SetFMUstate)(inst.c, s) }, OK);
    run(&inst, 300.0, 900.0, 1.0);
    let again: Vec<u64> = inst.get_reals(OUTPUTS).iter().map(|v| v.to_bits()).collect();
    assert_eq!(first, again);

    // Serialized, then restored into a fresh instance.
    let bytes = inst.serialize(s);
    let other = fmu().instantiate("other");
    let s2 = other.deserialize(&bytes).expect("deserialize");
    assert_eq!(unsafe { (other.api().SetFMUstate)(other.c, s2) }, OK);
    run(&other, 300.0, 900.0, 1.0);
    let third: Vec<u64> = other.get_reals(OUTPUTS).iter().map(|v| v.to_bits()).collect();
    assert_eq!(first, third);

    // Reusing a state slot, and freeing.
    let mut slot = s;
    assert_eq!(unsafe { (inst.api().GetFMUstate)(inst.c, &mut slot) }, OK);
    assert_eq!(slot, s, "the same allocation is reused");
    assert_eq!(unsafe { (inst.api().FreeFMUstate)(inst.c, &mut slot) }, OK);
    assert!(slot.is_null());
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, s) },
        ERROR,
        "a freed state is refused"
    );
    assert_eq!(
        unsafe { (inst.api().SetFMUstate)(inst.c, s2) },
        ERROR,
        "another instance's state is refused"
    );
}

#[test]
fn corrupted_serialized_states_are_errors_not_crashes() {
    let inst = fmu().instantiate("corrupt");
    inst.start();
    run(&inst, 0.0, 100.0, 1.0);
    let s = inst.get_state();
    let bytes = inst.serialize(s);
    let before: Vec<u64> = inst.get_reals(OUTPUTS).iter().map(|v| v.to_bits()).collect();
    for cut in [0, 1, 8, 20, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(
            inst.deserialize(&bytes[..cut]).err(),
            Some(ERROR),
            "truncated to {cut}"
        );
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
    let after: Vec<u64> = inst.get_reals(OUTPUTS).iter().map(|v| v.to_bits()).collect();
    assert_eq!(before, after, "nothing changed");
    assert_eq!(inst.step(100.0, 1.0), OK);
}

#[test]
fn reset_returns_to_start_values() {
    let inst = fmu().instantiate("reset");
    inst.start();
    run(&inst, 0.0, 500.0, 1.0);
    let first = inst.get_reals(OUTPUTS);
    assert_eq!(unsafe { (inst.api().Reset)(inst.c) }, OK);
    inst.start();
    assert_eq!(inst.get("chargeDrawn"), 0.0);
    assert_eq!(inst.get("SOC"), 0.9);
    run(&inst, 0.0, 500.0, 1.0);
    assert_eq!(first, inst.get_reals(OUTPUTS));
}

#[test]
fn logger_gets_percent_signs_as_text() {
    let inst = fmu().instantiate("%s%n%d logger");
    let cat = CString::new("log%s%n%x").unwrap();
    let p = cat.as_ptr();
    assert_eq!(unsafe { (inst.api().SetDebugLogging)(inst.c, 1, 1, &p) }, ERROR);
    let logs = inst.logs();
    let line = logs.last().unwrap();
    assert_eq!(line.format, "%s");
    assert!(line.message.contains("'log%s%n%x'"), "{}", line.message);
    assert_eq!(line.category, "logStatusError");
    // Known categories switch on and off.
    let ev = CString::new("logEvents").unwrap();
    let p = ev.as_ptr();
    assert_eq!(unsafe { (inst.api().SetDebugLogging)(inst.c, 1, 1, &p) }, OK);
    assert_eq!(
        unsafe { (inst.api().SetDebugLogging)(inst.c, 0, 0, std::ptr::null()) },
        OK
    );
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
    assert_eq!(
        unsafe { (inst.api().GetBooleanStatus)(inst.c, 3, &mut terminated) },
        OK
    );
    assert_eq!(terminated, 1);
    assert!(inst.get_bool("empty"));
    assert!((inst.get("openCircuitVoltage") - 96.0 * 2.5).abs() < 1e-6);
    assert_eq!(inst.step(at, 1.0), ERROR, "step failed: no further step");
    assert_eq!(unsafe { (inst.api().Terminate)(inst.c) }, OK);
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
    assert_eq!(
        inst.get("temperature"),
        300.0,
        "follows the ambient with the node off"
    );
    assert_eq!(
        inst.set_string("cellName", "x"),
        ERROR,
        "fixed after initialization"
    );
}

#[test]
fn ten_thousand_instances_leak_nothing() {
    // glibc's per-thread cache keeps freed chunks counted as in use, which would read as a leak;
    // the count is exact with it off, and that can only be set at process start: re-run this
    // test binary for the inner test alone, with the cache disabled.
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--ignored",
            "--exact",
            "leak_count_inner",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("GLIBC_TUNABLES", "glibc.malloc.tcache_count=0")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && text.contains("1 passed"), "{text}");
}

#[test]
#[ignore = "run by ten_thousand_instances_leak_nothing in a process of its own"]
fn leak_count_inner() {
    let f = fmu();
    // The process heap, shared by the test and the library (both allocate with libc malloc).
    let allocated = || unsafe { libc::mallinfo2().uordblks };
    let cycle = |k: usize| {
        let i = f.instantiate("cycle");
        i.start();
        assert_eq!(i.step(0.0, 1.0), OK);
        let mut s = i.get_state();
        let bytes = i.serialize(s);
        let _restored = i.deserialize(&bytes).unwrap(); // freed with the instance
        if k % 2 == 0 {
            assert_eq!(unsafe { (i.api().FreeFMUstate)(i.c, &mut s) }, OK);
        }
    };
    // Warm-up: one-time allocations of the test harness and the C runtime are not leaks.
    (0..200).for_each(cycle);
    let before = allocated();
    let cycles: usize = std::env::var("LEAK_CYCLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    (0..cycles).for_each(cycle);
    let after = allocated();
    println!("heap in use: {before} bytes before, {after} after {cycles} cycles");
    // A cycle allocates several kB; a leak of one byte per cycle would exceed this bound.
    assert!(
        after <= before + 1024,
        "heap grew from {before} to {after} bytes over {cycles} cycles"
    );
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
