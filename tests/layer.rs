//! The FMI layer's rules on a model made to exercise them: a tunable parameter, an enumeration, and
//! a step that panics or fails on request. Driven through the same functions the export macro
//! calls, with a logger that records what the host would see.

mod common;

use common::host_logger::{forward_logger, Forward};
use powertrain::fmi2::abi;
use powertrain::fmi2::instance::{Integer, Real};

static GUID: abi::GuidCache = abi::GuidCache::new();
use powertrain::fmi2::types::*;
use powertrain::model::{Env, Model, ModelInfo, StepError};
use powertrain::variables::Var;
use powertrain::{enumeration, fmi_enum, real};
use serde::{Deserialize, Serialize};
use std::ffi::{c_void, CStr, CString};
use std::os::raw::{c_char, c_int};
use std::sync::LazyLock;
use std::sync::Mutex;

fmi_enum! {
    enum Mode: MODE = "Mode", "What the next step does" {
        Normal = 1, "normal", "integrate";
        Panic = 2, "panic", "panic inside the step";
        Fail = 3, "fail", "return an error";
        Overflow = 4, "overflow", "make the output infinite";
    }
}

#[derive(Clone, Serialize, Deserialize)]
struct Probe {
    gain: f64,
    mode: Mode,
    u: f64,
    y: f64,
}

impl Default for Probe {
    fn default() -> Self {
        Probe { gain: 2.0, mode: Mode::Normal, u: 0.0, y: 0.0 }
    }
}

impl Model for Probe {
    const INFO: ModelInfo = ModelInfo {
        name: "Probe",
        identifier: "Probe",
        description: "test model",
        version: "0",
        default_start: 0.0,
        default_stop: 1.0,
        default_step: 0.1,
        log_categories: &[],
        documentation: "",
        resources: &[],
    };
    fn variables() -> &'static [Var<Self>] {
        static V: LazyLock<Vec<Var<Probe>>> = LazyLock::new(|| {
            vec![
                real!(Probe, "gain", gain).tunable().range(0.0, 10.0).describe("dy/dt = gain * u"),
                enumeration!(Probe, "mode", mode).tunable().describe("behaviour of the next step"),
                real!(Probe, "u", u).input().describe("input"),
                real!(Probe, "y", y).output().describe("integral of gain * u"),
            ]
        });
        &V
    }
    fn initialize(&mut self, _: &dyn Env) -> Result<(), String> {
        self.y = 0.0;
        Ok(())
    }
    fn update_outputs(&mut self) {}
    fn step(&mut self, _t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.y += self.gain * self.u * h;
        if self.u > 5.0 {
            env.event("u is above 5");
        }
        match self.mode {
            Mode::Panic => panic!("probe asked to panic with 100% certainty"),
            Mode::Fail => Err(StepError::Error("probe asked to fail".into())),
            Mode::Overflow => {
                self.y = f64::INFINITY;
                Ok(())
            }
            Mode::Normal => Ok(()),
        }
    }
}

#[derive(Default)]
struct Lines(Mutex<Vec<(c_int, String, String)>>);

/// Where the C logger delivers each message.
unsafe extern "C" fn record(
    env: *mut c_void,
    status: c_int,
    cat: *const c_char,
    fmt: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: `env` is the `Lines` of the Host that gave it, alive as long as the instance; the
    // strings come from the layer's logger, NUL-terminated.
    let (lines, s) =
        unsafe { (&*(env as *const Lines), |p| CStr::from_ptr(p).to_string_lossy().into_owned()) };
    assert_eq!(s(fmt), "%s");
    lines.0.lock().unwrap().push((status, s(cat), s(msg)));
}

struct Host {
    c: fmi2Component,
    lines: Box<Lines>,
    _forward: Box<Forward>,
}

impl Host {
    fn new(logging_on: bool) -> Host {
        let lines = Box::new(Lines::default());
        let forward = Box::new(Forward { sink: record, env: &*lines as *const Lines as *mut c_void });
        // SAFETY: forward_logger is a C function with the signature of fmi2CallbackLogger.
        let logger: fmi2CallbackLogger = Some(unsafe {
            std::mem::transmute::<
                *mut c_void,
                unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...),
            >(forward_logger())
        });
        let f = fmi2CallbackFunctions {
            logger,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*forward as *const Forward as *mut c_void,
        };
        let name = CString::new("probe").unwrap();
        let guid = CString::new(powertrain::description::guid::<Probe>().unwrap()).unwrap();
        let c = unsafe {
            abi::instantiate::<Probe>(
                &GUID,
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &f,
                0,
                logging_on as c_int,
            )
        };
        assert!(!c.is_null());
        Host { c, lines, _forward: forward }
    }
    fn start(&self) {
        unsafe {
            assert_eq!(abi::setup_experiment::<Probe>(self.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(abi::enter_initialization_mode::<Probe>(self.c), Status::Ok);
            assert_eq!(abi::exit_initialization_mode::<Probe>(self.c), Status::Ok);
        }
    }
    fn set_real(&self, vr: u32, v: f64) -> Status {
        unsafe { abi::set_values::<Probe, Real>(self.c, &vr, 1, &v) }
    }
    fn set_int(&self, vr: u32, v: i32) -> Status {
        unsafe { abi::set_values::<Probe, Integer>(self.c, &vr, 1, &v) }
    }
    fn y(&self) -> f64 {
        let mut y = 0.0;
        assert_eq!(unsafe { abi::get_values::<Probe, Real>(self.c, &2, 1, &mut y) }, Status::Ok);
        y
    }
    fn step(&self, t: f64, h: f64) -> Status {
        unsafe { abi::do_step::<Probe>(self.c, t, h, 0) }
    }
    fn lines(&self) -> Vec<(c_int, String, String)> {
        self.lines.0.lock().unwrap().clone()
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { abi::free_instance::<Probe>(self.c) }
    }
}

// Value references: Real gain 0, u 1, y 2; Integer mode 0.

#[test]
fn a_panic_becomes_fatal_and_never_unwinds_into_the_host() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_int(0, 2), Status::Ok);
    assert_eq!(h.step(0.0, 0.1), Status::Fatal);
    let lines = h.lines();
    let last = lines.last().unwrap();
    assert_eq!(last.0, Status::Fatal as c_int);
    assert!(last.2.contains("probe asked to panic with 100% certainty"), "{}", last.2);
    // After a fatal error only freeing is accepted.
    assert_eq!(h.step(0.0, 0.1), Status::Error);
    let mut y = 0.0;
    assert_eq!(unsafe { abi::get_values::<Probe, Real>(h.c, &2, 1, &mut y) }, Status::Error);
}

#[test]
fn a_failed_step_keeps_the_last_good_state() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_real(1, 1.0), Status::Ok);
    assert_eq!(h.step(0.0, 1.0), Status::Ok);
    assert_eq!(h.set_int(0, 3), Status::Ok);
    assert_eq!(h.step(1.0, 1.0), Status::Error);
    assert_eq!(h.y(), 2.0, "the state before the failed step");
    assert!(h.lines().last().unwrap().2.contains("probe asked to fail"));
    assert_eq!(h.step(1.0, 1.0), Status::Error, "error state: no more steps");
    assert_eq!(unsafe { abi::reset::<Probe>(h.c) }, Status::Ok);
}

#[test]
fn tunable_parameters_change_between_steps_and_enumerations_are_checked() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_real(1, 1.0), Status::Ok);
    assert_eq!(h.step(0.0, 1.0), Status::Ok);
    assert_eq!(h.set_real(0, 5.0), Status::Ok, "tunable after initialization");
    assert_eq!(h.step(1.0, 1.0), Status::Ok);
    assert_eq!(h.y(), 7.0);
    assert_eq!(h.set_int(0, 9), Status::Error);
    assert!(h.lines().last().unwrap().2.contains("not an item of enumeration Mode"));
    assert_eq!(h.step(2.0, 1.0), Status::Error, "a refused value is the error state");
    assert!(h.lines().last().unwrap().2.contains("not allowed in state 'error'"));
    assert_eq!(unsafe { abi::reset::<Probe>(h.c) }, Status::Ok);
    h.start();
    assert_eq!(h.set_real(2, 1.0), Status::Error, "an output");
    assert!(h.lines().last().unwrap().2.contains("'y' is an output"), "{:?}", h.lines().last());
}

#[test]
fn logging_follows_logging_on_and_categories_but_errors_always_arrive() {
    let quiet = Host::new(false);
    quiet.start();
    assert!(quiet.lines().is_empty());
    assert_eq!(quiet.set_real(0, 11.0), Status::Error);
    assert_eq!(quiet.lines().len(), 1, "the error is logged with logging off");

    let chatty = Host::new(true);
    chatty.start();
    assert!(chatty.lines().iter().any(|l| l.1 == "logCalls"), "every call with logging on");
    let calls = CString::new("logCalls").unwrap();
    let p = calls.as_ptr();
    assert_eq!(unsafe { abi::set_debug_logging::<Probe>(chatty.c, 0, 1, &p) }, Status::Ok);
    let before = chatty.lines().len();
    assert_eq!(chatty.step(0.0, 0.1), Status::Ok);
    assert_eq!(chatty.lines().len(), before, "logCalls switched off");
}

#[test]
fn one_category_switches_on_that_category_only_and_events_arrive_in_theirs() {
    let h = Host::new(false);
    h.start();
    let events = CString::new("logEvents").unwrap();
    let p = events.as_ptr();
    assert_eq!(unsafe { abi::set_debug_logging::<Probe>(h.c, 1, 1, &p) }, Status::Ok);
    assert_eq!(h.set_real(1, 6.0), Status::Ok);
    assert_eq!(h.step(0.0, 0.1), Status::Ok);
    let lines = h.lines();
    assert!(
        lines.iter().any(|l| l.1 == "logEvents" && l.2.contains("u is above 5")),
        "the model's event arrives in logEvents: {lines:?}"
    );
    assert!(lines.iter().all(|l| l.1 == "logEvents"), "nothing but the category switched on: {lines:?}");
}

#[test]
fn reset_restores_the_logging_of_instantiation() {
    let h = Host::new(false);
    assert_eq!(unsafe { abi::set_debug_logging::<Probe>(h.c, 1, 0, std::ptr::null()) }, Status::Ok);
    h.start();
    assert!(h.lines().iter().any(|l| l.1 == "logCalls"), "all categories on");
    assert_eq!(unsafe { abi::reset::<Probe>(h.c) }, Status::Ok);
    let before = h.lines().len();
    h.start();
    assert_eq!(h.lines().len(), before, "after fmi2Reset, logging is off again as at instantiation");
}

#[test]
fn an_output_that_becomes_infinite_is_an_error_and_the_step_is_undone() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_real(1, 1.0), Status::Ok);
    assert_eq!(h.step(0.0, 1.0), Status::Ok);
    assert_eq!(h.set_int(0, 4), Status::Ok);
    assert_eq!(h.step(1.0, 1.0), Status::Error);
    assert!(h.lines().last().unwrap().2.contains("output 'y' became inf"), "{:?}", h.lines().last());
    assert_eq!(h.y(), 2.0, "the state before the step, never the infinity");
}

#[test]
fn enumerations_appear_in_the_model_description() {
    let xml = powertrain::description::model_description::<Probe>().unwrap();
    assert!(xml.contains("<SimpleType name=\"Mode\""));
    assert!(xml.contains("<Item name=\"panic\" value=\"2\""));
    assert!(xml.contains("<Enumeration declaredType=\"Mode\" start=\"1\"/>"));
    assert!(xml.contains("variability=\"tunable\""));
}
