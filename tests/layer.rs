//! The FMI layer's rules on a model made to exercise them: a tunable parameter, an enumeration, and
//! a step that panics or fails on request. Driven through the same functions the export macro
//! calls, with a logger that records what the host would see.

mod common;

use common::host_logger::{forward_logger, Forward};
use powertrain::fmi2::abi;
use powertrain::fmi2::instance::{Boolean, Integer, Real};

static GUID: abi::GuidCache = abi::GuidCache::new();
use powertrain::fmi2::types::*;
use powertrain::model::{Env, Model, ModelInfo, StepError};
use powertrain::units::{KELVIN, ONE};
use powertrain::variables::Var;
use powertrain::{boolean, enumeration, fmi_enum, integer, real};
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
        Discard = 5, "discard", "leave the domain half-way through the step";
    }
}

#[derive(Clone, Serialize, Deserialize)]
struct Probe {
    gain: f64,
    mode: Mode,
    u: f64,
    y: f64,
    /// The longest internal step the probe asks for.
    max_step: f64,
    /// y at initialization.
    offset: f64,
    /// Sub-steps taken, and the ends of the last one.
    substeps: f64,
    last_t0: f64,
    last_t1: f64,
    /// The start time the layer told the model at initialization.
    started: f64,
    /// gain * u, recomputed by update_outputs.
    z: f64,
    /// A share with a display unit (%), for the messages of refused values.
    share: f64,
    flag: bool,
    /// A temperature shown in degC: a display unit with an offset.
    heat: f64,
    /// An Integer parameter with a range (last, so the other fields' serialized places hold).
    count: i32,
    #[serde(skip)]
    _live: Live,
}

thread_local! {
    /// Probes alive on this thread (each test runs on its own): what freeing an instance must
    /// bring back down.
    static LIVE: std::cell::Cell<isize> = const { std::cell::Cell::new(0) };
}

/// Counts the Probe it belongs to in LIVE.
struct Live(());

impl Live {
    fn new() -> Self {
        LIVE.with(|n| n.set(n.get() + 1));
        Live(())
    }
}
impl Default for Live {
    fn default() -> Self {
        Live::new()
    }
}
impl Clone for Live {
    fn clone(&self) -> Self {
        Live::new()
    }
}
impl Drop for Live {
    fn drop(&mut self) {
        LIVE.with(|n| n.set(n.get() - 1));
    }
}

impl Default for Probe {
    fn default() -> Self {
        Probe {
            gain: 2.0,
            mode: Mode::Normal,
            u: 0.0,
            y: 0.0,
            max_step: 0.3,
            offset: 0.0,
            substeps: 0.0,
            last_t0: 0.0,
            last_t1: 0.0,
            started: f64::NAN,
            z: 0.0,
            share: 0.5,
            heat: 300.0,
            flag: false,
            count: 1,
            _live: Live::new(),
        }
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
                real!(Probe, "maxStep", max_step)
                    .parameter()
                    .range(1e-12, 10.0)
                    .describe("longest internal step"),
                real!(Probe, "offset", offset).parameter().describe("y at initialization"),
                real!(Probe, "substeps", substeps).output().describe("internal steps taken"),
                real!(Probe, "lastT0", last_t0).output().describe("start of the last internal step"),
                real!(Probe, "lastT1", last_t1).output().describe("end of the last internal step"),
                real!(Probe, "started", started).output().describe("the start time at initialization"),
                real!(Probe, "z", z).output().describe("gain * u"),
                real!(Probe, "share", share).tunable().display(&ONE, "%").range(0.0, 1.0).describe("a share"),
                boolean!(Probe, "flag", flag).tunable().describe("a switch"),
                real!(Probe, "heat", heat)
                    .tunable()
                    .display(&KELVIN, "degC")
                    .range(173.15, 473.15)
                    .describe("a temperature"),
                integer!(Probe, "count", count).parameter().range(0.0, 5.0).describe("a count"),
                // read through a function, not a field: the check for non-finite outputs reads
                // those apart from the fields
                Var::real("recip", |m: &Probe| 1.0 / (m.gain - 7.0), |_, _| {})
                    .output()
                    .describe("1 / (gain - 7)"),
            ]
        });
        &V
    }
    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        if let Some(dir) = env.resource_dir() {
            env.event(&format!("resources in {}", dir.display()));
        }
        self.y = self.offset;
        self.started = env.start_time();
        self.substeps = 0.0;
        Ok(())
    }
    fn update_outputs(&mut self) {
        self.z = self.gain * self.u;
    }
    fn max_internal_step(&self) -> f64 {
        self.max_step
    }
    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.y += self.gain * self.u * h;
        self.substeps += 1.0;
        (self.last_t0, self.last_t1) = (t, t + h);
        if self.u > 5.0 {
            env.event("u is above 5");
        }
        if self.u < -5.0 {
            env.warning("u is below -5");
        }
        match self.mode {
            Mode::Panic => panic!("probe asked to panic with 100% certainty"),
            Mode::Fail => Err(StepError::Error("probe asked to fail".into())),
            Mode::Overflow => {
                self.y = f64::INFINITY;
                Ok(())
            }
            Mode::Discard => {
                Err(StepError::Discard { at: t + 0.5 * h, reason: "probe asked to stop".into() })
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
        Host::with_resources(logging_on, None)
    }
    fn with_resources(logging_on: bool, resource_location: Option<&str>) -> Host {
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
        let resources = resource_location.map(|uri| CString::new(uri).unwrap());
        let c = unsafe {
            abi::instantiate::<Probe>(
                &GUID,
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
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
        self.get(2)
    }
    fn get(&self, vr: u32) -> f64 {
        let mut y = 0.0;
        assert_eq!(unsafe { abi::get_values::<Probe, Real>(self.c, &vr, 1, &mut y) }, Status::Ok);
        y
    }
    fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        let (defined, stop) = (stop.is_some() as c_int, stop.unwrap_or(0.0));
        unsafe { abi::setup_experiment::<Probe>(self.c, 0, 0.0, start, defined, stop) }
    }
    fn enter(&self) -> Status {
        unsafe { abi::enter_initialization_mode::<Probe>(self.c) }
    }
    fn exit(&self) -> Status {
        unsafe { abi::exit_initialization_mode::<Probe>(self.c) }
    }
    fn last_message(&self) -> String {
        self.lines().last().map(|l| l.2.clone()).unwrap_or_default()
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
        unsafe { abi::free_instance::<Probe>(self.c, "fmi2FreeInstance") }
    }
}

// Value references: Real gain 0, u 1, y 2, maxStep 3, offset 4, substeps 5, lastT0 6, lastT1 7,
// started 8, z 9, share 10, heat 11; Integer mode 0, count 1.
const MAX_STEP: u32 = 3;
const OFFSET: u32 = 4;
const SUBSTEPS: u32 = 5;
const LAST_T0: u32 = 6;
const LAST_T1: u32 = 7;
const STARTED: u32 = 8;
const Z: u32 = 9;
const SHARE: u32 = 10;
const HEAT: u32 = 11;

/// Sub-steps: n = ceil(h / max) equal parts, an h that is a whole multiple of max (up to its last
/// bits, as libcosim's nanosecond steps are) adds none, the last ends at t + h exactly, and a
/// step that would need more than 1e9 of them is refused.
#[test]
fn steps_are_split_into_equal_sub_steps_ending_exactly_at_t_plus_h() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.step(0.0, 1.0), Status::Ok);
    assert_eq!((h.get(SUBSTEPS), h.get(LAST_T0), h.get(LAST_T1)), (4.0, 0.75, 1.0));
    // 0.9 / 0.3 is 3.0000000000000004 in floating point: still three sub-steps
    assert_eq!(h.step(1.0, 0.9), Status::Ok);
    assert_eq!(h.get(SUBSTEPS), 7.0);
    assert_eq!(h.get(LAST_T1), 1.9);
    assert!((h.get(LAST_T0) - 1.6).abs() < 1e-15, "{}", h.get(LAST_T0));
    // a step one ulp longer than three sub-steps' worth (as libcosim's can be): three
    let t = 1.9;
    let long = f64::from_bits(0.6f64.to_bits() + 1);
    assert_eq!(h.step(t, long), Status::Ok);
    assert_eq!(h.get(SUBSTEPS), 9.0);
    assert_eq!(h.get(LAST_T1), t + long);

    // the last sub-step ends at t + h itself, not at t + h n / n: 0.1 * 3 / 3 is 0.10000000000000002
    let thirds = Host::new(false);
    assert_eq!(thirds.set_real(MAX_STEP, 0.04), Status::Ok);
    thirds.start();
    assert_ne!(0.1 * 3.0 / 3.0, 0.1);
    assert_eq!(thirds.step(0.0, 0.1), Status::Ok);
    assert_eq!((thirds.get(SUBSTEPS), thirds.get(LAST_T1)), (3.0, 0.1));

    let tiny = Host::new(false);
    assert_eq!(tiny.set_real(MAX_STEP, 1e-12), Status::Ok);
    tiny.start();
    assert_eq!(tiny.step(0.0, 10.0), Status::Error);
    assert!(tiny.last_message().contains("internal steps"), "{}", tiny.last_message());
}

/// fmi2DoStep's arguments: finite, a positive step, the communication point where the last step
/// ended (within 1e-9 of the time, relative above 1 s), and not past stopTime (the same tolerance).
#[test]
fn do_step_checks_its_arguments_against_the_clock_and_the_stop_time() {
    for (t, step) in [(f64::NAN, 0.1), (0.0, f64::INFINITY), (0.0, 0.0), (0.0, -0.1)] {
        let h = Host::new(false);
        h.start();
        assert_eq!(h.step(t, step), Status::Error, "t = {t}, h = {step}");
        assert!(h.last_message().contains("must be finite"), "{}", h.last_message());
    }
    let h = Host::new(false);
    h.start();
    assert_eq!(h.step(0.5, 0.1), Status::Error, "a gap of 0.5 s");
    assert!(h.last_message().contains("does not continue"), "{}", h.last_message());

    let late = Host::new(false);
    assert_eq!(late.setup(1e6, Some(1e6 + 10.0)), Status::Ok);
    assert_eq!(late.enter(), Status::Ok);
    assert_eq!(late.exit(), Status::Ok);
    assert_eq!(late.get(STARTED), 1e6, "the model is told the start time");
    // at 1e6 s the clock's tolerance is 1e-3 s: a host's rounding of 1e-5 is accepted
    assert_eq!(late.step(1e6 + 1e-5, 1.0), Status::Ok);
    assert_eq!(late.step(1e6 + 1.0 + 0.01, 1.0), Status::Error, "a gap of 10 ms");
    let late = Host::new(false);
    assert_eq!(late.setup(1e6, Some(1e6 + 1.0)), Status::Ok);
    assert_eq!(late.enter(), Status::Ok);
    assert_eq!(late.exit(), Status::Ok);
    // to stopTime and a rounding past it are fine, 10 ms past it is not
    assert_eq!(late.step(1e6, 1.0 + 1e-6), Status::Ok);
    let stop = Host::new(false);
    assert_eq!(stop.setup(0.0, Some(1.0)), Status::Ok);
    assert_eq!(stop.enter(), Status::Ok);
    assert_eq!(stop.exit(), Status::Ok);
    assert_eq!(stop.step(0.0, 1.0 + 1e-7), Status::Error, "past stopTime 1 s by 1e-7 s");
    assert!(stop.last_message().contains("goes past stopTime"), "{}", stop.last_message());
    assert_eq!(stop.step(0.0, 1.0), Status::Error, "the error state until reset");
    assert_eq!(
        unsafe { abi::reset::<Probe>(stop.c, "fmi2Reset", powertrain::fmi2::state::RESET) },
        Status::Ok
    );
    assert_eq!(stop.setup(0.0, Some(1.0)), Status::Ok);
    assert_eq!(stop.enter(), Status::Ok);
    assert_eq!(stop.exit(), Status::Ok);
    assert_eq!(stop.step(0.0, 1.0), Status::Ok, "exactly to stopTime");
    // both tolerances are inclusive: a communication point off by exactly 1e-9 s, and a step
    // ending exactly 1e-9 s past stopTime (the same float the layer computes), are accepted
    let edge = Host::new(false);
    edge.start();
    assert_eq!(edge.step(1e-9, 0.1), Status::Ok, "{}", edge.last_message());
    let edge = Host::new(false);
    assert_eq!(edge.setup(0.0, Some(1.0)), Status::Ok);
    assert_eq!(edge.enter(), Status::Ok);
    assert_eq!(edge.exit(), Status::Ok);
    assert_eq!(edge.step(0.0, 1.0 + 1e-9 * 1.0), Status::Ok, "{}", edge.last_message());
}

#[test]
fn setup_experiment_refuses_a_stop_before_the_start_or_not_finite() {
    for (start, stop) in [(1.0, 0.5), (0.0, f64::INFINITY), (0.0, f64::NAN)] {
        let h = Host::new(false);
        assert_eq!(h.setup(start, Some(stop)), Status::Error, "{start} .. {stop}");
        assert!(h.last_message().contains("stopTime"), "{}", h.last_message());
    }
    assert_eq!(Host::new(false).setup(1.0, Some(1.0)), Status::Ok, "an empty experiment is legal");
}

/// Values read back follow what was set: in initialization mode the model initializes again
/// (y follows the offset parameter), after it the outputs are recomputed (z follows the input).
#[test]
fn outputs_follow_the_values_set_before_they_are_read() {
    let h = Host::new(false);
    // inputs and tunable parameters are settable from instantiation on
    assert_eq!(h.set_real(1, 0.5), Status::Ok, "an input, instantiated");
    assert_eq!(h.set_real(0, 3.0), Status::Ok, "a tunable parameter, instantiated");
    assert_eq!(h.setup(0.0, None), Status::Ok);
    assert_eq!(h.enter(), Status::Ok);
    assert_eq!(h.set_real(1, 0.0), Status::Ok, "an input, in initialization mode");
    assert_eq!(h.set_real(0, 2.0), Status::Ok, "a tunable parameter, in initialization mode");
    assert_eq!(h.set_real(OFFSET, 3.0), Status::Ok);
    assert_eq!(h.y(), 3.0);
    assert_eq!(h.set_real(OFFSET, 4.0), Status::Ok);
    assert_eq!(h.y(), 4.0);
    assert_eq!(h.exit(), Status::Ok);
    assert_eq!(h.set_real(1, 1.5), Status::Ok);
    assert_eq!(h.get(Z), 3.0, "z = gain * u after the input is set");
    assert_eq!(h.set_real(0, 4.0), Status::Ok);
    assert_eq!(h.get(Z), 6.0, "and after a tunable parameter is");
    assert_eq!(h.set_real(OFFSET, 1.0), Status::Error, "a fixed parameter, once running");
    assert!(h.last_message().contains("offset"), "{}", h.last_message());
    assert_eq!(h.set_real(2, 1.0), Status::Error, "an output, never");
}

/// The resource location (a file: URI) reaches the model as a directory.
#[test]
fn the_model_finds_its_resources_where_the_host_put_them() {
    let h = Host::with_resources(true, Some("file:///opt/probe%20fmu/resources/"));
    h.start();
    assert!(
        h.lines().iter().any(|l| l.2.contains("resources in /opt/probe fmu/resources")),
        "{:?}",
        h.lines()
    );
}

#[test]
fn model_warnings_reach_the_host_with_the_time() {
    let h = Host::new(true);
    h.start();
    assert_eq!(h.set_real(1, -6.0), Status::Ok);
    assert_eq!(h.step(0.0, 0.1), Status::Ok);
    let lines = h.lines();
    let w = lines.iter().find(|l| l.2.contains("u is below -5")).expect("the warning");
    assert_eq!(w.0, Status::Warning as c_int);
    assert!(w.2.starts_with("t = 0"), "{}", w.2);
}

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
    assert_eq!(unsafe { abi::reset::<Probe>(h.c, "fmi2Reset", powertrain::fmi2::state::RESET) }, Status::Ok);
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
    assert_eq!(unsafe { abi::reset::<Probe>(h.c, "fmi2Reset", powertrain::fmi2::state::RESET) }, Status::Ok);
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
    assert_eq!(
        unsafe { abi::set_debug_logging::<Probe>(chatty.c, "fmi2SetDebugLogging", false, 1, &p) },
        Status::Ok
    );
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
    assert_eq!(
        unsafe { abi::set_debug_logging::<Probe>(h.c, "fmi2SetDebugLogging", true, 1, &p) },
        Status::Ok
    );
    assert_eq!(h.set_real(1, 6.0), Status::Ok);
    assert_eq!(h.step(0.0, 0.1), Status::Ok);
    let lines = h.lines();
    assert!(
        lines.iter().any(|l| l.1 == "logEvents" && l.2.contains("u is above 5")),
        "the model's event arrives in logEvents: {lines:?}"
    );
    assert!(lines.iter().all(|l| l.1 == "logEvents"), "nothing but the category switched on: {lines:?}");
}

/// logAll switches every category on, and one named after it can still be switched off alone.
#[test]
fn log_all_stands_for_every_category() {
    let h = Host::new(false);
    h.start();
    let set = |on: c_int, names: &[&str]| {
        let names: Vec<CString> = names.iter().map(|n| CString::new(*n).unwrap()).collect();
        let ptrs: Vec<*const c_char> = names.iter().map(|n| n.as_ptr()).collect();
        unsafe {
            abi::set_debug_logging::<Probe>(h.c, "fmi2SetDebugLogging", on != 0, ptrs.len(), ptrs.as_ptr())
        }
    };
    assert_eq!(set(1, &["logAll"]), Status::Ok);
    assert_eq!(h.set_real(1, 6.0), Status::Ok);
    assert_eq!(h.step(0.0, 0.1), Status::Ok);
    let lines = h.lines();
    for category in ["logCalls", "logEvents"] {
        assert!(lines.iter().any(|l| l.1 == category), "{category} on after logAll: {lines:?}");
    }
    assert_eq!(set(0, &["logCalls"]), Status::Ok);
    let before = h.lines().len();
    assert_eq!(h.step(0.1, 0.1), Status::Ok);
    let new = &h.lines()[before..];
    assert!(new.iter().any(|l| l.1 == "logEvents"), "events still on: {new:?}");
    assert!(new.iter().all(|l| l.1 != "logCalls"), "calls off: {new:?}");
}

#[test]
fn reset_restores_the_logging_of_instantiation() {
    let h = Host::new(false);
    assert_eq!(
        unsafe { abi::set_debug_logging::<Probe>(h.c, "fmi2SetDebugLogging", true, 0, std::ptr::null()) },
        Status::Ok
    );
    h.start();
    assert!(h.lines().iter().any(|l| l.1 == "logCalls"), "all categories on");
    assert_eq!(unsafe { abi::reset::<Probe>(h.c, "fmi2Reset", powertrain::fmi2::state::RESET) }, Status::Ok);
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

    // an output read through a function, not a field
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_real(0, 7.0), Status::Ok);
    assert_eq!(h.step(0.0, 1.0), Status::Error);
    assert!(h.last_message().contains("output 'recip' became inf"), "{}", h.last_message());
}

#[test]
fn enumerations_appear_in_the_model_description() {
    let xml = powertrain::description::model_description::<Probe>().unwrap();
    assert!(xml.contains("<SimpleType name=\"Mode\""));
    assert!(xml.contains("<Item name=\"panic\" value=\"2\""));
    assert!(xml.contains("<Enumeration declaredType=\"Mode\" start=\"1\"/>"));
    assert!(xml.contains("variability=\"tunable\""));
}

/// FMU states through the layer's own functions: taken, restored after more steps, taken again
/// into the same slot (updated in place), refused when not this instance's, freed.
/// fmi2FreeInstance frees the FMU states the host never freed (fmi2FreeFMUstate is optional
/// before it): nothing of the instance outlives it.
#[test]
fn freeing_an_instance_frees_the_fmu_states_it_still_holds() {
    let before = LIVE.with(|n| n.get());
    {
        let h = Host::new(false);
        h.start();
        for _ in 0..3 {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(unsafe { abi::get_fmu_state::<Probe>(h.c, "fmi2GetFMUstate", &mut s) }, Status::Ok);
        }
        assert_eq!(LIVE.with(|n| n.get()), before + 4, "the model and its three states");
    }
    assert_eq!(LIVE.with(|n| n.get()), before, "all freed with the instance");
}

#[test]
fn fmu_states_restore_and_only_this_instances_are_accepted() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_real(1, 1.0), Status::Ok);
    assert_eq!(h.step(0.0, 0.5), Status::Ok);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { abi::get_fmu_state::<Probe>(h.c, "fmi2GetFMUstate", &mut s) }, Status::Ok);
    assert!(!s.is_null());
    let (y1, first) = (h.y(), s);
    assert_eq!(h.step(0.5, 0.5), Status::Ok);
    assert_ne!(h.y(), y1);
    assert_eq!(unsafe { abi::set_fmu_state::<Probe>(h.c, "fmi2SetFMUstate", s) }, Status::Ok);
    assert_eq!(h.y(), y1, "restored");
    // the same slot again: the state is updated where it is
    assert_eq!(h.step(0.5, 0.5), Status::Ok);
    let y2 = h.y();
    assert_eq!(unsafe { abi::get_fmu_state::<Probe>(h.c, "fmi2GetFMUstate", &mut s) }, Status::Ok);
    assert_eq!(s, first, "updated in place");
    assert_eq!(h.step(1.0, 0.5), Status::Ok);
    assert_eq!(unsafe { abi::set_fmu_state::<Probe>(h.c, "fmi2SetFMUstate", s) }, Status::Ok);
    assert_eq!(h.y(), y2);
    // another instance's state is refused, naming why
    let other = Host::new(false);
    other.start();
    assert_eq!(unsafe { abi::set_fmu_state::<Probe>(other.c, "fmi2SetFMUstate", s) }, Status::Error);
    assert!(
        other.last_message().contains("is not an FMU state of this instance"),
        "{}",
        other.last_message()
    );
    assert_eq!(unsafe { abi::free_fmu_state::<Probe>(h.c, "fmi2FreeFMUstate", &mut s) }, Status::Ok);
    assert!(s.is_null());
}

/// A refused value's message in the variable's units and its display unit; the values on the
/// bounds are accepted.
#[test]
fn refused_values_are_explained_in_their_display_units() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_real(SHARE, 1.5), Status::Error);
    assert_eq!(
        h.last_message(),
        "fmi2SetReal: 'share' = 1.5 (150 %) rejected: outside its range [0, 1] ([0, 100] %)"
    );
    assert_eq!(unsafe { abi::reset::<Probe>(h.c, "fmi2Reset", powertrain::fmi2::state::RESET) }, Status::Ok);
    h.start();
    assert_eq!(h.set_real(SHARE, -0.25), Status::Error);
    assert!(h.last_message().contains("'share' = -0.25 (-25 %)"), "{}", h.last_message());
    assert_eq!(unsafe { abi::reset::<Probe>(h.c, "fmi2Reset", powertrain::fmi2::state::RESET) }, Status::Ok);
    h.start();
    assert_eq!(h.set_real(SHARE, 1.0), Status::Ok, "on the upper bound");
    assert_eq!(h.set_real(SHARE, 0.0), Status::Ok, "on the lower bound");
    assert_eq!(h.set_real(0, 11.0), Status::Error);
    assert_eq!(h.last_message(), "fmi2SetReal: 'gain' = 11 rejected: outside its range [0, 10]");
    // A display unit with an offset: kelvin shown in degC.
    assert_eq!(unsafe { abi::reset::<Probe>(h.c, "fmi2Reset", powertrain::fmi2::state::RESET) }, Status::Ok);
    h.start();
    assert_eq!(h.set_real(HEAT, 500.0), Status::Error);
    assert_eq!(
        h.last_message(),
        "fmi2SetReal: 'heat' = 500 K (226.85 degC) rejected: outside its range [173.15, 473.15] K ([-100, 200] degC)"
    );
}

/// Integer and Boolean values read back what was set.
#[test]
fn integers_and_booleans_read_back() {
    let h = Host::new(false);
    h.start();
    assert_eq!(h.set_int(0, 4), Status::Ok);
    let mut i = 0;
    assert_eq!(unsafe { abi::get_values::<Probe, Integer>(h.c, &0, 1, &mut i) }, Status::Ok);
    assert_eq!(i, 4);
    for b in [1, 0, 1] {
        assert_eq!(unsafe { abi::set_values::<Probe, Boolean>(h.c, &0, 1, &b) }, Status::Ok);
        let mut r = -1;
        assert_eq!(unsafe { abi::get_values::<Probe, Boolean>(h.c, &0, 1, &mut r) }, Status::Ok);
        assert_eq!(r, b);
    }
}

/// A model that leaves its domain mid-step: fmi2Discard, the time it reached as
/// fmi2LastSuccessfulTime, fmi2Terminated true; before that, false.
#[test]
fn a_discarded_step_reports_where_it_stopped() {
    let h = Host::new(false);
    h.start();
    let terminated = |h: &Host| {
        let mut b = -1;
        let s = unsafe {
            abi::get_status_kind::<Probe, fmi2Boolean>(
                h.c,
                "fmi2GetBooleanStatus",
                FMI2_TERMINATED,
                &mut b,
                |i, _| Some(i.terminate_requested() as fmi2Boolean),
            )
        };
        assert_eq!(s, Status::Ok);
        b
    };
    let last = |h: &Host| {
        let mut t = f64::NAN;
        let s = unsafe {
            abi::get_status_kind::<Probe, fmi2Real>(
                h.c,
                "fmi2GetRealStatus",
                FMI2_LAST_SUCCESSFUL_TIME,
                &mut t,
                |i, _| Some(i.last_successful_time()),
            )
        };
        assert_eq!(s, Status::Ok);
        t
    };
    assert_eq!(h.step(0.0, 0.1), Status::Ok);
    assert_eq!((terminated(&h), last(&h)), (0, 0.1));
    assert_eq!(h.set_int(0, 5), Status::Ok);
    assert_eq!(h.step(0.1, 0.1), Status::Discard);
    assert_eq!(terminated(&h), 1);
    assert!((last(&h) - 0.15).abs() < 1e-15, "half-way through the step from 0.1: {}", last(&h));
}

/// The serialized form: a state comes back as it went; every check of the format refuses what it
/// must, each reached with a valid checksum so the checks after the checksum are exercised too.
#[test]
fn serialized_states_round_trip_and_every_check_refuses_its_corruption() {
    use powertrain::fmi2::snapshot::Snapshot;
    use powertrain::fmi2::state::FmiState;
    const HEADER: usize = 8 + 2 + 38 + 8;
    let guid = powertrain::description::guid::<Probe>().unwrap();
    let snap = Snapshot::<Probe> {
        model: Probe { gain: 3.0, y: 1.25, started: 0.5, ..Probe::default() },
        state: FmiState::StepComplete,
        time: 2.0,
        start_time: 0.5,
        stop_time: Some(9.0),
        last_successful_time: 2.0,
        terminate_requested: false,
    };
    let bytes = snap.serialize(&guid).unwrap();
    let back = Snapshot::<Probe>::deserialize(&bytes, &guid).unwrap();
    assert_eq!((back.model.gain, back.model.y, back.time, back.start_time), (3.0, 1.25, 2.0, 0.5));
    assert_eq!(
        (back.stop_time, back.last_successful_time, back.state),
        (Some(9.0), 2.0, FmiState::StepComplete)
    );
    // a change anywhere, the checksum made right again, so that the later checks are reached
    let resealed = |f: &dyn Fn(&mut Vec<u8>)| {
        let mut b = bytes.clone();
        b.truncate(b.len() - 4);
        f(&mut b);
        let crc = crc32fast::hash(&b);
        b.extend_from_slice(&crc.to_le_bytes());
        b
    };
    let refused = |b: &[u8], why: &str| {
        let e = Snapshot::<Probe>::deserialize(b, &guid)
            .err()
            .unwrap_or_else(|| panic!("accepted, expected: {why}"));
        assert!(e.contains(why), "{e} (expected: {why})");
    };
    refused(&bytes[..HEADER + 3], "shorter than its header");
    refused(&resealed(&|b| b[0] = b'X'), "not a serialized state");
    refused(&resealed(&|b| b[8] = 2), "format version 2");
    let mut flipped = bytes.clone();
    flipped[HEADER + 1] ^= 1;
    refused(&flipped, "checksum mismatch");
    refused(&resealed(&|b| b[12] ^= 1), "belongs to FMU");
    refused(&resealed(&|b| b.push(0)), "declares");
    refused(&resealed(&|b| b[HEADER - 8] += 1), "declares");
    let gain_is = |g: f64| resealed(&|b| b[HEADER..HEADER + 8].copy_from_slice(&g.to_le_bytes()));
    refused(&gain_is(11.0), "'gain' = 11");
    refused(&gain_is(-1.0), "'gain' = -1");
    refused(&gain_is(f64::NAN), "'gain' = NaN");
    for g in [0.0, 10.0] {
        assert_eq!(Snapshot::<Probe>::deserialize(&gain_is(g), &guid).unwrap().model.gain, g, "on its bound");
    }
    // the Integer parameter against its range 0..5, after gain, mode, ten Reals, flag and heat
    let count_at = HEADER + 8 + 4 + 10 * 8 + 1 + 8;
    let count_is = |n: i32| resealed(&|b| b[count_at..count_at + 4].copy_from_slice(&n.to_le_bytes()));
    refused(&count_is(6), "'count' = 6");
    refused(&count_is(-1), "'count' = -1");
    assert_eq!(Snapshot::<Probe>::deserialize(&count_is(5), &guid).unwrap().model.count, 5, "on its bound");
    // a header and a checksum with no body: long enough to be read, refused for its length
    let mut empty = bytes[..HEADER].to_vec();
    empty[HEADER - 8..].copy_from_slice(&0u64.to_le_bytes());
    empty.extend_from_slice(&crc32fast::hash(&empty).to_le_bytes());
    let e = Snapshot::<Probe>::deserialize(&empty, &guid).err().expect("an empty body is refused");
    assert!(!e.contains("shorter than its header"), "{e}");
    // a state made by another FMU (another GUID), untouched, is refused as not this FMU's
    let other = snap.serialize("{00000000-0000-0000-0000-000000000000}").unwrap();
    refused(&other, "belongs to FMU");
    // an output has no range: any finite value is a value the model can hold
    let y_at = HEADER + 8 + 4 + 8;
    let big_y = resealed(&|b| b[y_at..y_at + 8].copy_from_slice(&1e300f64.to_le_bytes()));
    assert_eq!(Snapshot::<Probe>::deserialize(&big_y, &guid).unwrap().model.y, 1e300);
}

/// fmi2FreeInstance is accepted in every state, the fatal one included (releasing memory is
/// always safe), with nothing logged against it.
#[test]
fn free_instance_is_accepted_in_every_state_even_fatal() {
    for fatal in [false, true] {
        let mut h = Host::new(true);
        h.start();
        if fatal {
            assert_eq!(h.set_int(0, 2), Status::Ok);
            assert_eq!(h.step(0.0, 0.1), Status::Fatal);
        }
        unsafe { abi::free_instance::<Probe>(h.c, "fmi2FreeInstance") };
        let refused = h.lines().iter().any(|l| l.2.contains("fmi2FreeInstance is not allowed"));
        assert!(!refused, "fatal = {fatal}: {:?}", h.lines());
        h.c = std::ptr::null_mut(); // freed: the Host must not free it again
    }
}
