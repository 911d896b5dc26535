//! A minimal FMI 3.0 importer for the integration tests: the same library as the FMI 2.0 one,
//! called through its fmi3* symbols only, with the FMI 3.0 description of modelDescription/fmi3/.
#![allow(dead_code, non_snake_case)]

use super::{open_library, root, Host, LogLine, Sink};
use std::ffi::{c_void, CStr, CString};
use std::os::raw::{c_char, c_int};
use std::sync::{Mutex, OnceLock};

pub type Inst = *mut c_void;
type Vr = u32;
type B = u8;

crate::api! {Api3, "fmi3",
    GetVersion: fn() -> *const c_char;
    SetDebugLogging: fn(Inst, B, usize, *const *const c_char) -> c_int;
    InstantiateModelExchange: fn(*const c_char, *const c_char, *const c_char, B, B, *mut c_void, *mut c_void) -> Inst;
    InstantiateCoSimulation: fn(*const c_char, *const c_char, *const c_char, B, B, B, B, *const Vr, usize, *mut c_void, *mut c_void, *mut c_void) -> Inst;
    InstantiateScheduledExecution: fn(*const c_char, *const c_char, *const c_char, B, B, *mut c_void, *mut c_void, *mut c_void, *mut c_void, *mut c_void) -> Inst;
    FreeInstance: fn(Inst);
    EnterInitializationMode: fn(Inst, B, f64, f64, B, f64) -> c_int;
    ExitInitializationMode: fn(Inst) -> c_int;
    EnterEventMode: fn(Inst) -> c_int;
    Terminate: fn(Inst) -> c_int;
    Reset: fn(Inst) -> c_int;
    GetFloat32: fn(Inst, *const Vr, usize, *mut f32, usize) -> c_int;
    GetFloat64: fn(Inst, *const Vr, usize, *mut f64, usize) -> c_int;
    GetInt8: fn(Inst, *const Vr, usize, *mut i8, usize) -> c_int;
    GetUInt8: fn(Inst, *const Vr, usize, *mut u8, usize) -> c_int;
    GetInt16: fn(Inst, *const Vr, usize, *mut i16, usize) -> c_int;
    GetUInt16: fn(Inst, *const Vr, usize, *mut u16, usize) -> c_int;
    GetInt32: fn(Inst, *const Vr, usize, *mut i32, usize) -> c_int;
    GetUInt32: fn(Inst, *const Vr, usize, *mut u32, usize) -> c_int;
    GetInt64: fn(Inst, *const Vr, usize, *mut i64, usize) -> c_int;
    GetUInt64: fn(Inst, *const Vr, usize, *mut u64, usize) -> c_int;
    GetBoolean: fn(Inst, *const Vr, usize, *mut B, usize) -> c_int;
    GetString: fn(Inst, *const Vr, usize, *mut *const c_char, usize) -> c_int;
    GetBinary: fn(Inst, *const Vr, usize, *mut usize, *mut *const u8, usize) -> c_int;
    GetClock: fn(Inst, *const Vr, usize, *mut B) -> c_int;
    SetFloat32: fn(Inst, *const Vr, usize, *const f32, usize) -> c_int;
    SetFloat64: fn(Inst, *const Vr, usize, *const f64, usize) -> c_int;
    SetInt8: fn(Inst, *const Vr, usize, *const i8, usize) -> c_int;
    SetUInt8: fn(Inst, *const Vr, usize, *const u8, usize) -> c_int;
    SetInt16: fn(Inst, *const Vr, usize, *const i16, usize) -> c_int;
    SetUInt16: fn(Inst, *const Vr, usize, *const u16, usize) -> c_int;
    SetInt32: fn(Inst, *const Vr, usize, *const i32, usize) -> c_int;
    SetUInt32: fn(Inst, *const Vr, usize, *const u32, usize) -> c_int;
    SetInt64: fn(Inst, *const Vr, usize, *const i64, usize) -> c_int;
    SetUInt64: fn(Inst, *const Vr, usize, *const u64, usize) -> c_int;
    SetBoolean: fn(Inst, *const Vr, usize, *const B, usize) -> c_int;
    SetString: fn(Inst, *const Vr, usize, *const *const c_char, usize) -> c_int;
    SetBinary: fn(Inst, *const Vr, usize, *const usize, *const *const u8, usize) -> c_int;
    SetClock: fn(Inst, *const Vr, usize, *const B) -> c_int;
    GetNumberOfVariableDependencies: fn(Inst, Vr, *mut usize) -> c_int;
    GetVariableDependencies: fn(Inst, Vr, *mut usize, *mut Vr, *mut usize, *mut c_int, usize) -> c_int;
    GetFMUState: fn(Inst, *mut *mut c_void) -> c_int;
    SetFMUState: fn(Inst, *mut c_void) -> c_int;
    FreeFMUState: fn(Inst, *mut *mut c_void) -> c_int;
    SerializedFMUStateSize: fn(Inst, *mut c_void, *mut usize) -> c_int;
    SerializeFMUState: fn(Inst, *mut c_void, *mut u8, usize) -> c_int;
    DeserializeFMUState: fn(Inst, *const u8, usize, *mut *mut c_void) -> c_int;
    GetDirectionalDerivative: fn(Inst, *const Vr, usize, *const Vr, usize, *const f64, usize, *mut f64, usize) -> c_int;
    GetAdjointDerivative: fn(Inst, *const Vr, usize, *const Vr, usize, *const f64, usize, *mut f64, usize) -> c_int;
    EnterConfigurationMode: fn(Inst) -> c_int;
    ExitConfigurationMode: fn(Inst) -> c_int;
    GetIntervalDecimal: fn(Inst, *const Vr, usize, *mut f64, *mut c_int) -> c_int;
    GetIntervalFraction: fn(Inst, *const Vr, usize, *mut u64, *mut u64, *mut c_int) -> c_int;
    GetShiftDecimal: fn(Inst, *const Vr, usize, *mut f64) -> c_int;
    GetShiftFraction: fn(Inst, *const Vr, usize, *mut u64, *mut u64) -> c_int;
    SetIntervalDecimal: fn(Inst, *const Vr, usize, *const f64) -> c_int;
    SetIntervalFraction: fn(Inst, *const Vr, usize, *const u64, *const u64) -> c_int;
    SetShiftDecimal: fn(Inst, *const Vr, usize, *const f64) -> c_int;
    SetShiftFraction: fn(Inst, *const Vr, usize, *const u64, *const u64) -> c_int;
    EvaluateDiscreteStates: fn(Inst) -> c_int;
    UpdateDiscreteStates: fn(Inst, *mut B, *mut B, *mut B, *mut B, *mut B, *mut f64) -> c_int;
    EnterContinuousTimeMode: fn(Inst) -> c_int;
    CompletedIntegratorStep: fn(Inst, B, *mut B, *mut B) -> c_int;
    SetTime: fn(Inst, f64) -> c_int;
    SetContinuousStates: fn(Inst, *const f64, usize) -> c_int;
    GetContinuousStateDerivatives: fn(Inst, *mut f64, usize) -> c_int;
    GetEventIndicators: fn(Inst, *mut f64, usize) -> c_int;
    GetContinuousStates: fn(Inst, *mut f64, usize) -> c_int;
    GetNominalsOfContinuousStates: fn(Inst, *mut f64, usize) -> c_int;
    GetNumberOfEventIndicators: fn(Inst, *mut usize) -> c_int;
    GetNumberOfContinuousStates: fn(Inst, *mut usize) -> c_int;
    EnterStepMode: fn(Inst) -> c_int;
    GetOutputDerivatives: fn(Inst, *const Vr, usize, *const i32, *mut f64, usize) -> c_int;
    DoStep: fn(Inst, f64, f64, B, *mut B, *mut B, *mut B, *mut f64) -> c_int;
    ActivateModelPartition: fn(Inst, Vr, f64) -> c_int;
}

/// The number of functions fmi3Functions.h declares; `Api3` looks up every one.
pub const FUNCTIONS: usize = 75;

pub struct Fmu3 {
    pub api: Api3,
    pub token: String,
    pub xml: String,
}

unsafe impl Sync for Fmu3 {}
unsafe impl Send for Fmu3 {}

/// The FMI 3.0 face of an FMU crate's library.
pub fn load3(package: &str, library: &str, model: &str) -> &'static Fmu3 {
    static LOADED: OnceLock<Mutex<Vec<(String, &'static Fmu3)>>> = OnceLock::new();
    let all = LOADED.get_or_init(|| Mutex::new(Vec::new()));
    let mut all = all.lock().unwrap();
    if let Some((_, f)) = all.iter().find(|(n, _)| n == library) {
        return f;
    }
    let lib = open_library(package, library);
    let xml =
        std::fs::read_to_string(root().join("modelDescription/fmi3").join(format!("{model}.xml"))).unwrap();
    let token = xml.split("instantiationToken=\"").nth(1).unwrap().split('"').next().unwrap().to_string();
    let fmu: &'static Fmu3 = Box::leak(Box::new(Fmu3 { api: unsafe { Api3::load(lib) }, token, xml }));
    all.push((library.to_string(), fmu));
    fmu
}

/// FMI 3.0's logger is not variadic: a plain Rust function serves.
unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let sink = &*(env as *const Sink);
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    let message = s(message);
    sink.lines.lock().unwrap().push(LogLine {
        status,
        category: s(category),
        format: String::new(),
        message,
    });
}

pub fn logger() -> *mut c_void {
    log_message as *mut c_void
}

impl Fmu3 {
    pub fn vr(&self, name: &str) -> Vr {
        let key = format!(" name=\"{name}\" valueReference=\"");
        let rest = self.xml.split(&key).nth(1).unwrap_or_else(|| panic!("no variable {name}"));
        rest.split('"').next().unwrap().parse().unwrap()
    }

    /// The element a variable is declared with: Float64, Int32, Enumeration, Boolean, String.
    pub fn kind(&self, name: &str) -> &str {
        let key = format!(" name=\"{name}\" ");
        let before = self.xml.split(&key).next().unwrap();
        before.rsplit('<').next().unwrap()
    }

    pub fn instantiate(&'static self, name: &str, resources: Option<&str>) -> Instance3 {
        self.instantiate_with(name, &self.token, resources, false, 0).expect("instantiate")
    }

    /// fmi3InstantiateCoSimulation with the given token, resource path, eventModeUsed and number
    /// of required intermediate variables; the log lines when it returns NULL.
    pub fn instantiate_with(
        &'static self,
        name: &str,
        token: &str,
        resources: Option<&str>,
        event_mode: bool,
        n_intermediate: usize,
    ) -> Result<Instance3, Vec<LogLine>> {
        self.instantiate_logging(name, token, resources, event_mode, n_intermediate, true)
    }

    /// An instance with logging off, as importers run by default (the benchmarks).
    pub fn instantiate_quiet(&'static self, name: &str) -> Instance3 {
        self.instantiate_logging(name, &self.token, None, false, 0, false).expect("instantiate")
    }

    fn instantiate_logging(
        &'static self,
        name: &str,
        token: &str,
        resources: Option<&str>,
        event_mode: bool,
        n_intermediate: usize,
        logging: bool,
    ) -> Result<Instance3, Vec<LogLine>> {
        let sink = Box::new(Sink::default());
        let n = CString::new(name).unwrap();
        let t = CString::new(token).unwrap();
        let r = resources.map(|r| CString::new(r).unwrap());
        let required = [1u32; 4];
        let c = unsafe {
            (self.api.InstantiateCoSimulation)(
                n.as_ptr(),
                t.as_ptr(),
                r.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                0,
                logging as B,
                event_mode as B,
                0,
                required.as_ptr(),
                n_intermediate,
                &*sink as *const Sink as *mut c_void,
                logger(),
                std::ptr::null_mut(),
            )
        };
        if c.is_null() {
            return Err(sink.lines.lock().unwrap().clone());
        }
        Ok(Instance3 { fmu: self, c, sink })
    }
}

pub struct Instance3 {
    pub fmu: &'static Fmu3,
    pub c: Inst,
    pub sink: Box<Sink>,
}

unsafe impl Send for Instance3 {}

impl Drop for Instance3 {
    fn drop(&mut self) {
        unsafe { (self.fmu.api.FreeInstance)(self.c) }
    }
}

/// What fmi3DoStep gave back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepped {
    pub status: c_int,
    pub event: bool,
    pub terminate: bool,
    pub early: bool,
    pub last_successful_time: f64,
}

impl Instance3 {
    pub fn api(&self) -> &Api3 {
        &self.fmu.api
    }
    pub fn logs(&self) -> Vec<LogLine> {
        self.sink.lines.lock().unwrap().clone()
    }
    pub fn last_error(&self) -> String {
        self.logs()
            .iter()
            .rev()
            .find(|l| l.status >= super::ERROR)
            .map(|l| l.message.clone())
            .unwrap_or_default()
    }
    pub fn enter(&self, start: f64) -> c_int {
        unsafe { (self.api().EnterInitializationMode)(self.c, 0, 0.0, start, 0, 0.0) }
    }
    pub fn exit(&self) -> c_int {
        unsafe { (self.api().ExitInitializationMode)(self.c) }
    }
    pub fn start(&self) {
        assert_eq!(self.enter(0.0), super::OK, "{}", self.last_error());
        assert_eq!(self.exit(), super::OK, "{}", self.last_error());
    }
    pub fn reset(&self) -> c_int {
        unsafe { (self.api().Reset)(self.c) }
    }
    pub fn terminate(&self) -> c_int {
        unsafe { (self.api().Terminate)(self.c) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> Stepped {
        let (mut e, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let status =
            unsafe { (self.api().DoStep)(self.c, t, h, 1, &mut e, &mut term, &mut early, &mut last) };
        Stepped { status, event: e != 0, terminate: term != 0, early: early != 0, last_successful_time: last }
    }
    pub fn step(&self, t: f64, h: f64) -> c_int {
        self.do_step(t, h).status
    }
    pub fn get_vr(&self, vr: Vr) -> (c_int, f64) {
        let mut v = f64::NAN;
        let s = unsafe { (self.api().GetFloat64)(self.c, &vr, 1, &mut v, 1) };
        (s, v)
    }
    pub fn set_vr(&self, vr: Vr, v: f64) -> c_int {
        unsafe { (self.api().SetFloat64)(self.c, &vr, 1, &v, 1) }
    }
    pub fn get_int64(&self, name: &str) -> i64 {
        let vr = self.fmu.vr(name);
        let mut v = 0i64;
        assert_eq!(
            unsafe { (self.api().GetInt64)(self.c, &vr, 1, &mut v, 1) },
            super::OK,
            "{}",
            self.last_error()
        );
        v
    }
    pub fn set_int64(&self, name: &str, v: i64) -> c_int {
        let vr = self.fmu.vr(name);
        unsafe { (self.api().SetInt64)(self.c, &vr, 1, &v, 1) }
    }
    pub fn set_int32(&self, name: &str, v: i32) -> c_int {
        let vr = self.fmu.vr(name);
        unsafe { (self.api().SetInt32)(self.c, &vr, 1, &v, 1) }
    }
    pub fn get_string(&self, name: &str) -> String {
        let vr = self.fmu.vr(name);
        let mut p: *const c_char = std::ptr::null();
        assert_eq!(unsafe { (self.api().GetString)(self.c, &vr, 1, &mut p, 1) }, super::OK);
        unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
    }
    /// A parameter or input by the type its declaration has, given as a number.
    pub fn set_number(&self, name: &str, x: f64) -> c_int {
        match self.fmu.kind(name) {
            "Float64" => self.set(name, x),
            "Boolean" => self.set_bool(name, x != 0.0),
            "Enumeration" => self.set_int64(name, x as i64),
            _ => self.set_int32(name, x as i32),
        }
    }
    pub fn get_reals(&self, names: &[&str]) -> Vec<f64> {
        names.iter().map(|n| self.get(n)).collect()
    }
    pub fn get_state(&self) -> *mut c_void {
        let mut s: *mut c_void = std::ptr::null_mut();
        assert_eq!(unsafe { (self.api().GetFMUState)(self.c, &mut s) }, super::OK, "{}", self.last_error());
        s
    }
    pub fn set_state(&self, s: *mut c_void) -> c_int {
        unsafe { (self.api().SetFMUState)(self.c, s) }
    }
    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(unsafe { (self.api().SerializedFMUStateSize)(self.c, s, &mut n) }, super::OK);
        let mut buf = vec![0u8; n];
        assert_eq!(unsafe { (self.api().SerializeFMUState)(self.c, s, buf.as_mut_ptr(), n) }, super::OK);
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> Result<*mut c_void, c_int> {
        let mut s: *mut c_void = std::ptr::null_mut();
        let st = unsafe { (self.api().DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut s) };
        if st == super::OK {
            Ok(s)
        } else {
            Err(st)
        }
    }
}

impl Host for Instance3 {
    fn get(&self, name: &str) -> f64 {
        let (s, v) = self.get_vr(self.fmu.vr(name));
        assert_eq!(s, super::OK, "get {name}: {}", self.last_error());
        v
    }
    fn set(&self, name: &str, v: f64) -> c_int {
        self.set_vr(self.fmu.vr(name), v)
    }
    fn get_bool(&self, name: &str) -> bool {
        let vr = self.fmu.vr(name);
        let mut v = 0u8;
        assert_eq!(unsafe { (self.api().GetBoolean)(self.c, &vr, 1, &mut v, 1) }, super::OK);
        v != 0
    }
    fn set_bool(&self, name: &str, v: bool) -> c_int {
        let vr = self.fmu.vr(name);
        let v = v as u8;
        unsafe { (self.api().SetBoolean)(self.c, &vr, 1, &v, 1) }
    }
}
