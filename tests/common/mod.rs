//! A minimal FMI 2.0 importer for the integration tests: it loads a built FMU library with
//! dlopen and calls it exactly as a host would, through the exported C symbols only.
#![allow(dead_code, non_camel_case_types, non_snake_case)]

use std::ffi::{c_void, CStr, CString};
use std::os::raw::{c_char, c_int, c_uint};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

pub type Component = *mut c_void;
pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

pub mod host_logger;

// The library's own test support (a scratch folder, the repository's folder), one file for both.
#[path = "../../src/test_support.rs"]
mod test_support;
#[allow(unused_imports)]
pub use test_support::ScratchDir;

#[repr(C)]
pub struct Callbacks {
    /// The variadic fmi2CallbackLogger: `host_logger::forward_logger`, written in C.
    logger: *mut c_void,
    allocate: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    env: *mut c_void,
}

#[derive(Debug, Clone)]
pub struct LogLine {
    pub status: c_int,
    pub category: String,
    pub format: String,
    pub message: String,
}

/// Messages of one instance; the environment pointer given to the FMU points to one of these.
#[derive(Default)]
pub struct Sink {
    pub lines: Mutex<Vec<LogLine>>,
}

/// Where `forward_logger` delivers each message of an instance.
unsafe extern "C" fn sink_logger(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    let sink = &*(env as *const Sink);
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    let format = s(format);
    // Only "%s" is ever expected; anything else would mean the FMU passed a message as a format.
    let message = if format == "%s" { s(arg) } else { format.clone() };
    sink.lines.lock().unwrap().push(LogLine { status, category: s(category), format, message });
}

/// A table of an FMU's exported functions, each looked up once by its name with `prefix`.
#[macro_export]
macro_rules! api {
    ($api:ident, $prefix:literal, $($name:ident : fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        pub struct $api { $(pub $name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)* }
        impl $api {
            pub unsafe fn load(lib: *mut std::ffi::c_void) -> $api {
                $api { $($name: {
                    let sym = std::ffi::CString::new(concat!($prefix, stringify!($name))).unwrap();
                    let p = libc::dlsym(lib, sym.as_ptr());
                    assert!(!p.is_null(), "symbol {}{} is not exported", $prefix, stringify!($name));
                    std::mem::transmute::<*mut std::ffi::c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(p)
                },)* }
            }
        }
    };
}

/// What a scenario's inputs need of an instance, whichever standard it was made through.
pub trait Host {
    fn get(&self, name: &str) -> f64;
    fn set(&self, name: &str, v: f64) -> c_int;
    fn get_bool(&self, name: &str) -> bool;
    fn set_bool(&self, name: &str, v: bool) -> c_int;
}

impl Host for Instance {
    fn get(&self, name: &str) -> f64 {
        Instance::get(self, name)
    }
    fn set(&self, name: &str, v: f64) -> c_int {
        Instance::set(self, name, v)
    }
    fn get_bool(&self, name: &str) -> bool {
        Instance::get_bool(self, name)
    }
    fn set_bool(&self, name: &str, v: bool) -> c_int {
        Instance::set_bool(self, name, v)
    }
}

type Vr = c_uint;
api! {Api, "fmi2",
    GetTypesPlatform: fn() -> *const c_char;
    GetVersion: fn() -> *const c_char;
    SetDebugLogging: fn(Component, c_int, usize, *const *const c_char) -> c_int;
    Instantiate: fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component;
    FreeInstance: fn(Component);
    SetupExperiment: fn(Component, c_int, f64, f64, c_int, f64) -> c_int;
    EnterInitializationMode: fn(Component) -> c_int;
    ExitInitializationMode: fn(Component) -> c_int;
    Terminate: fn(Component) -> c_int;
    Reset: fn(Component) -> c_int;
    GetReal: fn(Component, *const Vr, usize, *mut f64) -> c_int;
    GetInteger: fn(Component, *const Vr, usize, *mut c_int) -> c_int;
    GetBoolean: fn(Component, *const Vr, usize, *mut c_int) -> c_int;
    GetString: fn(Component, *const Vr, usize, *mut *const c_char) -> c_int;
    SetReal: fn(Component, *const Vr, usize, *const f64) -> c_int;
    SetInteger: fn(Component, *const Vr, usize, *const c_int) -> c_int;
    SetBoolean: fn(Component, *const Vr, usize, *const c_int) -> c_int;
    SetString: fn(Component, *const Vr, usize, *const *const c_char) -> c_int;
    GetFMUstate: fn(Component, *mut *mut c_void) -> c_int;
    SetFMUstate: fn(Component, *mut c_void) -> c_int;
    FreeFMUstate: fn(Component, *mut *mut c_void) -> c_int;
    SerializedFMUstateSize: fn(Component, *mut c_void, *mut usize) -> c_int;
    SerializeFMUstate: fn(Component, *mut c_void, *mut c_char, usize) -> c_int;
    DeSerializeFMUstate: fn(Component, *const c_char, usize, *mut *mut c_void) -> c_int;
    GetDirectionalDerivative: fn(Component, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> c_int;
    EnterEventMode: fn(Component) -> c_int;
    NewDiscreteStates: fn(Component, *mut c_void) -> c_int;
    EnterContinuousTimeMode: fn(Component) -> c_int;
    CompletedIntegratorStep: fn(Component, c_int, *mut c_int, *mut c_int) -> c_int;
    SetTime: fn(Component, f64) -> c_int;
    SetContinuousStates: fn(Component, *const f64, usize) -> c_int;
    GetDerivatives: fn(Component, *mut f64, usize) -> c_int;
    GetEventIndicators: fn(Component, *mut f64, usize) -> c_int;
    GetContinuousStates: fn(Component, *mut f64, usize) -> c_int;
    GetNominalsOfContinuousStates: fn(Component, *mut f64, usize) -> c_int;
    SetRealInputDerivatives: fn(Component, *const Vr, usize, *const c_int, *const f64) -> c_int;
    GetRealOutputDerivatives: fn(Component, *const Vr, usize, *const c_int, *mut f64) -> c_int;
    DoStep: fn(Component, f64, f64, c_int) -> c_int;
    CancelStep: fn(Component) -> c_int;
    GetStatus: fn(Component, c_int, *mut c_int) -> c_int;
    GetRealStatus: fn(Component, c_int, *mut f64) -> c_int;
    GetIntegerStatus: fn(Component, c_int, *mut c_int) -> c_int;
    GetBooleanStatus: fn(Component, c_int, *mut c_int) -> c_int;
    GetStringStatus: fn(Component, c_int, *mut *const c_char) -> c_int;
}

pub struct Fmu {
    pub api: Api,
    pub guid: String,
    pub xml: String,
}

unsafe impl Sync for Fmu {}
unsafe impl Send for Fmu {}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Builds (once per test process) and opens the release library of an FMU crate.
pub fn open_library(package: &str, library: &str) -> *mut c_void {
    static OPENED: OnceLock<Mutex<Vec<(String, usize)>>> = OnceLock::new();
    let all = OPENED.get_or_init(|| Mutex::new(Vec::new()));
    let mut all = all.lock().unwrap();
    if let Some((_, lib)) = all.iter().find(|(n, _)| n == library) {
        return *lib as *mut c_void;
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let ok = std::process::Command::new(cargo)
        .args(["build", "--release", "--quiet", "-p", package])
        .current_dir(root())
        .status()
        .expect("run cargo")
        .success();
    assert!(ok, "building {package} failed");
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"));
    let path = target.join("release").join(format!("lib{library}.so"));
    let cpath = CString::new(path.to_str().unwrap()).unwrap();
    let lib = unsafe { libc::dlopen(cpath.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    assert!(!lib.is_null(), "dlopen {}", path.display());
    all.push((library.to_string(), lib as usize));
    lib
}

/// Builds (once per test process) and loads the release library of an FMU crate.
pub fn load(package: &str, library: &str, model: &str) -> &'static Fmu {
    static LOADED: OnceLock<Mutex<Vec<(String, &'static Fmu)>>> = OnceLock::new();
    let all = LOADED.get_or_init(|| Mutex::new(Vec::new()));
    let mut all = all.lock().unwrap();
    if let Some((_, f)) = all.iter().find(|(n, _)| n == library) {
        return f;
    }
    let lib = open_library(package, library);
    let xml = std::fs::read_to_string(root().join("modelDescription").join(format!("{model}.xml"))).unwrap();
    let guid = xml.split("guid=\"").nth(1).unwrap().split('"').next().unwrap().to_string();
    let fmu: &'static Fmu = Box::leak(Box::new(Fmu { api: unsafe { Api::load(lib) }, guid, xml }));
    all.push((library.to_string(), fmu));
    fmu
}

impl Fmu {
    /// The value reference of a variable, read from the committed modelDescription.xml, as an
    /// importer would.
    pub fn vr(&self, name: &str) -> Vr {
        let key = format!("name=\"{name}\" valueReference=\"");
        let rest = self.xml.split(&key).nth(1).unwrap_or_else(|| panic!("no variable {name}"));
        rest.split('"').next().unwrap().parse().unwrap()
    }

    /// The base type of a variable as the description declares it: Real, Integer, Boolean,
    /// String or Enumeration.
    pub fn kind(&self, name: &str) -> &'static str {
        let key = format!("name=\"{name}\" ");
        let rest = self.xml.split(&key).nth(1).unwrap_or_else(|| panic!("no variable {name}"));
        let body = rest.split("</ScalarVariable>").next().unwrap();
        ["Real", "Integer", "Boolean", "String", "Enumeration"]
            .into_iter()
            .find(|k| body.contains(&format!("<{k}")))
            .unwrap_or_else(|| panic!("{name}: no type"))
    }

    pub fn instantiate(&'static self, name: &str) -> Instance {
        self.instantiate_with(name, &self.guid, Some("file:///tmp"), true).expect("instantiate")
    }

    pub fn instantiate_with(
        &'static self,
        name: &str,
        guid: &str,
        resources: Option<&str>,
        logging: bool,
    ) -> Result<Instance, Vec<LogLine>> {
        let sink = Box::new(Sink::default());
        let forward =
            Box::new(host_logger::Forward { sink: sink_logger, env: &*sink as *const Sink as *mut c_void });
        let callbacks = Box::new(Callbacks {
            logger: host_logger::forward_logger(),
            allocate: Some(calloc_cb),
            free: Some(free_cb),
            step_finished: None,
            env: &*forward as *const host_logger::Forward as *mut c_void,
        });
        let n = CString::new(name).unwrap();
        let g = CString::new(guid).unwrap();
        let r = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            (self.api.Instantiate)(
                n.as_ptr(),
                1,
                g.as_ptr(),
                r.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                0,
                logging as c_int,
            )
        };
        if c.is_null() {
            return Err(sink.lines.lock().unwrap().clone());
        }
        Ok(Instance { fmu: self, c, sink, _forward: forward, _callbacks: callbacks })
    }
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    libc::calloc(n, size)
}
unsafe extern "C" fn free_cb(p: *mut c_void) {
    libc::free(p)
}

pub struct Instance {
    pub fmu: &'static Fmu,
    pub c: Component,
    pub sink: Box<Sink>,
    _forward: Box<host_logger::Forward>,
    _callbacks: Box<Callbacks>,
}

unsafe impl Send for Instance {}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { (self.fmu.api.FreeInstance)(self.c) }
    }
}

impl Instance {
    pub fn api(&self) -> &Api {
        &self.fmu.api
    }
    pub fn logs(&self) -> Vec<LogLine> {
        self.sink.lines.lock().unwrap().clone()
    }
    pub fn clear_logs(&self) {
        self.sink.lines.lock().unwrap().clear()
    }
    pub fn last_error(&self) -> String {
        self.logs().iter().rev().find(|l| l.status >= ERROR).map(|l| l.message.clone()).unwrap_or_default()
    }
    pub fn setup(&self, start: f64) -> c_int {
        unsafe { (self.api().SetupExperiment)(self.c, 0, 0.0, start, 0, 0.0) }
    }
    pub fn enter(&self) -> c_int {
        unsafe { (self.api().EnterInitializationMode)(self.c) }
    }
    pub fn exit(&self) -> c_int {
        unsafe { (self.api().ExitInitializationMode)(self.c) }
    }
    /// Set-up, enter and exit initialization with default parameters.
    pub fn start(&self) {
        assert_eq!(self.setup(0.0), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{}", self.last_error());
    }
    pub fn step(&self, t: f64, h: f64) -> c_int {
        unsafe { (self.api().DoStep)(self.c, t, h, 1) }
    }
    pub fn get(&self, name: &str) -> f64 {
        let vr = self.fmu.vr(name);
        let mut v = f64::NAN;
        let s = unsafe { (self.api().GetReal)(self.c, &vr, 1, &mut v) };
        assert_eq!(s, OK, "get {name}: {}", self.last_error());
        v
    }
    pub fn get_reals(&self, names: &[&str]) -> Vec<f64> {
        names.iter().map(|n| self.get(n)).collect()
    }
    pub fn set(&self, name: &str, v: f64) -> c_int {
        let vr = self.fmu.vr(name);
        unsafe { (self.api().SetReal)(self.c, &vr, 1, &v) }
    }
    pub fn set_int(&self, name: &str, v: c_int) -> c_int {
        let vr = self.fmu.vr(name);
        unsafe { (self.api().SetInteger)(self.c, &vr, 1, &v) }
    }
    pub fn get_int(&self, name: &str) -> c_int {
        let vr = self.fmu.vr(name);
        let mut v = 0;
        assert_eq!(unsafe { (self.api().GetInteger)(self.c, &vr, 1, &mut v) }, OK);
        v
    }
    pub fn get_bool(&self, name: &str) -> bool {
        let vr = self.fmu.vr(name);
        let mut v = 0;
        assert_eq!(unsafe { (self.api().GetBoolean)(self.c, &vr, 1, &mut v) }, OK);
        v != 0
    }
    pub fn set_bool(&self, name: &str, v: bool) -> c_int {
        let vr = self.fmu.vr(name);
        let v = v as c_int;
        unsafe { (self.api().SetBoolean)(self.c, &vr, 1, &v) }
    }
    pub fn get_string(&self, name: &str) -> String {
        let vr = self.fmu.vr(name);
        let mut p: *const c_char = std::ptr::null();
        assert_eq!(unsafe { (self.api().GetString)(self.c, &vr, 1, &mut p) }, OK);
        unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
    }
    pub fn set_string(&self, name: &str, v: &str) -> c_int {
        let vr = self.fmu.vr(name);
        let s = CString::new(v).unwrap();
        let p = s.as_ptr();
        unsafe { (self.api().SetString)(self.c, &vr, 1, &p) }
    }
    pub fn get_state(&self) -> *mut c_void {
        let mut s: *mut c_void = std::ptr::null_mut();
        assert_eq!(unsafe { (self.api().GetFMUstate)(self.c, &mut s) }, OK);
        s
    }
    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(unsafe { (self.api().SerializedFMUstateSize)(self.c, s, &mut n) }, OK);
        let mut buf = vec![0u8; n];
        assert_eq!(unsafe { (self.api().SerializeFMUstate)(self.c, s, buf.as_mut_ptr().cast(), n) }, OK);
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> Result<*mut c_void, c_int> {
        let mut s: *mut c_void = std::ptr::null_mut();
        let st =
            unsafe { (self.api().DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) };
        if st == OK {
            Ok(s)
        } else {
            Err(st)
        }
    }
    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { (self.api().GetRealStatus)(self.c, 2, &mut t) }, OK);
        t
    }
}
pub mod conformance;
pub mod conformance3;
pub mod fmi3;
