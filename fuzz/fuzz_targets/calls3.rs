//! Sequences of FMI 3.0 calls, decoded from the fuzzer's bytes, against one FMU's exported fmi3*
//! functions (each target invokes `export_fmi3!` for its model and calls what it generates, as a
//! host would): any function in any order with any arguments, the typed get and set of every
//! type with matching and mismatching `nValues`, NULL arrays, unknown and mistyped value
//! references, every state. The invariants checked:
//!
//! - nothing panics (a caught panic is fmi3Fatal, so any fmi3Fatal is a defect) and nothing aborts;
//! - the state machine: a shadow of FMI 3.0's state (Instantiated, Initialization Mode, Step
//!   Mode, Terminated, an error leading to Terminated), computed from the calls and the statuses
//!   they returned, says which calls are legal; an illegal one must return fmi3Error;
//! - after a step that asked to terminate (fmi3Discard with terminateSimulation) no step is taken;
//! - after an fmi3OK step every Float64 output is finite, and lastSuccessfulTime is the step's end;
//! - nothing leaks (LeakSanitizer checks after each input).

use arbitrary::Arbitrary;
use powertrain::fmi2::state::FmiState::{self, *};
use powertrain::fmi3::types::*;
use powertrain::model::Model;
use powertrain::variables::{Access, Causality};
use std::ffi::{c_void, CString};
use std::os::raw::c_char;
use std::ptr;

/// A value reference: usually one of the model's (0 is time), sometimes any number.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Vr {
    Known(u16),
    Any(u32),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Step {
    Short(u8),
    Any(f64),
}

#[derive(Arbitrary, Debug)]
pub enum Op {
    EnterInitializationMode { tolerance: Option<f64>, start: f64, stop: Option<f64> },
    ExitInitializationMode,
    Terminate,
    Reset,
    DoStep { t: Option<f64>, h: Step },
    /// A get of type `ty` (Float64, Int32, Int64, Boolean, String, or one we have none of), with
    /// `extra` added to nValues.
    Get { ty: u8, vrs: Vec<Vr>, extra: u8 },
    SetFloat64(Vec<(Vr, f64)>),
    SetInt32(Vec<(Vr, i32)>),
    SetInt64(Vec<(Vr, i64)>),
    SetBoolean(Vec<(Vr, u8)>),
    SetString(Vec<(Vr, String)>),
    NullArray { function: u8, count: u16 },
    GetFMUState(u8),
    SetFMUState(u8),
    FreeFMUState(u8),
    SerializeRoundTrip { from: u8, into: u8, changes: Vec<(u16, u8)>, cut: Option<u16> },
    DeserializeBytes { into: u8, bytes: Vec<u8> },
    SetDebugLogging { on: bool, categories: Vec<String> },
    Unsupported(u8),
}

#[derive(Arbitrary, Debug)]
pub struct Session {
    pub logging_on: bool,
    pub ops: Vec<Op>,
}

type Get<T> = unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut T, usize) -> Status;
type Set<T> = unsafe extern "C" fn(fmi3Instance, *const u32, usize, *const T, usize) -> Status;
type Nullary = unsafe extern "C" fn(fmi3Instance) -> Status;

/// The exported functions of one FMU, as `export_fmi3!` generated them in the target.
pub struct Api {
    pub instantiate: unsafe extern "C" fn(
        fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean,
        *const u32, usize, fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3IntermediateUpdateCallback,
    ) -> fmi3Instance,
    pub free_instance: unsafe extern "C" fn(fmi3Instance),
    pub set_debug_logging: unsafe extern "C" fn(fmi3Instance, fmi3Boolean, usize, *const fmi3String) -> Status,
    pub enter_initialization_mode:
        unsafe extern "C" fn(fmi3Instance, fmi3Boolean, f64, f64, fmi3Boolean, f64) -> Status,
    pub exit_initialization_mode: Nullary,
    pub terminate: Nullary,
    pub reset: Nullary,
    pub get_float64: Get<f64>,
    pub get_int32: Get<i32>,
    pub get_int64: Get<i64>,
    pub get_boolean: Get<u8>,
    pub get_string: Get<fmi3String>,
    pub get_uint16: Get<u16>,
    pub set_float64: Set<f64>,
    pub set_int32: Set<i32>,
    pub set_int64: Set<i64>,
    pub set_boolean: Set<u8>,
    pub set_string: Set<fmi3String>,
    pub get_fmu_state: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> Status,
    pub set_fmu_state: unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> Status,
    pub serialized_fmu_state_size: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> Status,
    pub serialize_fmu_state: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut u8, usize) -> Status,
    pub deserialize_fmu_state: unsafe extern "C" fn(fmi3Instance, *const u8, usize, *mut fmi3FMUState) -> Status,
    pub do_step: unsafe extern "C" fn(fmi3Instance, f64, f64, fmi3Boolean, *mut u8, *mut u8, *mut u8, *mut f64) -> Status,
    pub enter_event_mode: Nullary,
    pub enter_step_mode: Nullary,
    pub enter_configuration_mode: Nullary,
    pub evaluate_discrete_states: Nullary,
}

/// The `Api` of the `fmi3_exports` module that `export_fmi3!` wrote in the calling target.
#[macro_export]
macro_rules! api3 {
    () => {
        calls3::Api {
            instantiate: fmi3_exports::fmi3InstantiateCoSimulation,
            free_instance: fmi3_exports::fmi3FreeInstance,
            set_debug_logging: fmi3_exports::fmi3SetDebugLogging,
            enter_initialization_mode: fmi3_exports::fmi3EnterInitializationMode,
            exit_initialization_mode: fmi3_exports::fmi3ExitInitializationMode,
            terminate: fmi3_exports::fmi3Terminate,
            reset: fmi3_exports::fmi3Reset,
            get_float64: fmi3_exports::fmi3GetFloat64,
            get_int32: fmi3_exports::fmi3GetInt32,
            get_int64: fmi3_exports::fmi3GetInt64,
            get_boolean: fmi3_exports::fmi3GetBoolean,
            get_string: fmi3_exports::fmi3GetString,
            get_uint16: fmi3_exports::fmi3GetUInt16,
            set_float64: fmi3_exports::fmi3SetFloat64,
            set_int32: fmi3_exports::fmi3SetInt32,
            set_int64: fmi3_exports::fmi3SetInt64,
            set_boolean: fmi3_exports::fmi3SetBoolean,
            set_string: fmi3_exports::fmi3SetString,
            get_fmu_state: fmi3_exports::fmi3GetFMUState,
            set_fmu_state: fmi3_exports::fmi3SetFMUState,
            free_fmu_state: fmi3_exports::fmi3FreeFMUState,
            serialized_fmu_state_size: fmi3_exports::fmi3SerializedFMUStateSize,
            serialize_fmu_state: fmi3_exports::fmi3SerializeFMUState,
            deserialize_fmu_state: fmi3_exports::fmi3DeserializeFMUState,
            do_step: fmi3_exports::fmi3DoStep,
            enter_event_mode: fmi3_exports::fmi3EnterEventMode,
            enter_step_mode: fmi3_exports::fmi3EnterStepMode,
            enter_configuration_mode: fmi3_exports::fmi3EnterConfigurationMode,
            evaluate_discrete_states: fmi3_exports::fmi3EvaluateDiscreteStates,
        }
    };
}

/// The oracle: FMI 3.0's table of which call is legal in which state (sections 2.3 and 4.2),
/// written here from the standard, not taken from the layer, so that a slip in the layer's masks
/// shows as a disagreement.
mod state {
    use super::FmiState::{self, *};
    const fn bits(states: &[FmiState]) -> u16 {
        let mut m = 0;
        let mut i = 0;
        while i < states.len() {
            m |= states[i].bit();
            i += 1;
        }
        m
    }
    /// Everything from instantiation on: the super state FMU State Setable.
    pub const ANY: u16 = bits(&[Instantiated, InitializationMode, StepComplete, Terminated]);
    pub const SET_DEBUG_LOGGING: u16 = ANY;
    pub const RESET: u16 = ANY;
    pub const FMU_STATE: u16 = ANY;
    pub const ENTER_INITIALIZATION_MODE: u16 = bits(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u16 = bits(&[InitializationMode]);
    pub const TERMINATE: u16 = bits(&[StepComplete]);
    pub const GET_VALUES: u16 = bits(&[InitializationMode, StepComplete, Terminated]);
    pub const SET_VALUES: u16 = bits(&[Instantiated, InitializationMode, StepComplete]);
    pub const DO_STEP: u16 = bits(&[StepComplete]);
    pub fn name(s: FmiState) -> &'static str {
        powertrain::fmi3::state::name(s)
    }
}

const SLOTS: usize = 4;
const TIME_BUDGET: f64 = 200.0;

/// The shadow of one instance: its FMI 3.0 state and whether its last step asked to terminate.
#[derive(Clone, Copy, PartialEq, Debug)]
struct Shadow {
    state: FmiState,
    terminate: bool,
}

struct Host<'a, M: Model> {
    api: &'a Api,
    c: fmi3Instance,
    /// None once it cannot be known (a state deserialized from the fuzzer's own bytes).
    shadow: Option<Shadow>,
    time: f64,
    slots: [fmi3FMUState; SLOTS],
    slot_shadow: [Option<Shadow>; SLOTS],
    slot_time: [f64; SLOTS],
    budget: f64,
    _model: std::marker::PhantomData<M>,
}

fn name(s: FmiState) -> &'static str {
    state::name(s)
}

impl<M: Model> Host<'_, M> {
    fn vr(&self, v: Vr) -> u32 {
        match v {
            Vr::Known(k) => (k as usize % (M::variables().len() + 1)) as u32,
            Vr::Any(x) => x,
        }
    }

    /// Checks a call's status against the shadow, then moves the shadow as FMI 3.0 says.
    fn check(&mut self, func: &str, mask: u16, status: Status, next: Option<FmiState>) {
        assert_ne!(status, Status::Fatal, "{func}: fmi3Fatal means a panic was caught: a defect");
        assert_ne!(status, Status::Pending, "{func}: FMI 3.0 has no fmi2Pending");
        if let Some(s) = self.shadow {
            if !s.state.is_in(mask) {
                assert_eq!(status, Status::Error, "{func} in state '{}' must be refused", name(s.state));
            }
        }
        if status == Status::Error {
            self.shadow = self.shadow.map(|s| Shadow { state: Terminated, ..s });
        } else if let (Some(n), Status::Ok) = (next, status) {
            self.shadow = self.shadow.map(|_| Shadow { state: n, terminate: false });
        }
    }

    fn outputs_are_finite(&self) {
        let outs: Vec<u32> = M::variables()
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output && matches!(v.access, Access::Real { .. }))
            .map(|(k, _)| k as u32 + 1)
            .collect();
        let mut values = vec![0.0; outs.len()];
        let s = unsafe { (self.api.get_float64)(self.c, outs.as_ptr(), outs.len(), values.as_mut_ptr(), outs.len()) };
        assert_eq!(s, Status::Ok, "every Float64 output is readable after an OK step");
        for (k, x) in outs.iter().zip(&values) {
            assert!(x.is_finite(), "output '{}' = {x} after an OK step", M::variables()[*k as usize - 1].name);
        }
    }

    fn get<T: Default + Clone>(&mut self, f: Get<T>, func: &str, vrs: &[u32], extra: u8) {
        let n = vrs.len() + extra as usize % 3;
        let mut out = vec![T::default(); n];
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        if n != vrs.len() {
            assert_eq!(s, Status::Error, "{func}: nValues {n} for {} references", vrs.len());
        }
        self.check(func, state::GET_VALUES, s, None);
    }

    fn set<T>(&mut self, f: Set<T>, func: &str, vrs: &[u32], vals: &[T]) {
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len()) };
        self.check(func, state::SET_VALUES, s, None);
    }

    fn run(&mut self, op: &Op) {
        let api = self.api;
        let c = self.c;
        // SAFETY (for every call below): `c` is the live instance, and every array passed is as
        // long as the count given with it, or NULL where the harness means to pass NULL.
        unsafe {
            match op {
                Op::EnterInitializationMode { tolerance, start, stop } => {
                    let s = (api.enter_initialization_mode)(
                        c,
                        tolerance.is_some() as u8,
                        tolerance.unwrap_or(0.0),
                        *start,
                        stop.is_some() as u8,
                        stop.unwrap_or(0.0),
                    );
                    if s == Status::Ok {
                        self.time = *start;
                    }
                    let next = Some(InitializationMode);
                    self.check("fmi3EnterInitializationMode", state::ENTER_INITIALIZATION_MODE, s, next);
                }
                Op::ExitInitializationMode => {
                    let s = (api.exit_initialization_mode)(c);
                    self.check("fmi3ExitInitializationMode", state::EXIT_INITIALIZATION_MODE, s, Some(StepComplete));
                }
                Op::Terminate => {
                    let s = (api.terminate)(c);
                    self.check("fmi3Terminate", state::TERMINATE, s, Some(Terminated));
                }
                Op::Reset => {
                    let s = (api.reset)(c);
                    if s == Status::Ok {
                        self.time = 0.0;
                    }
                    self.check("fmi3Reset", state::RESET, s, Some(Instantiated));
                }
                Op::DoStep { t, h } => {
                    let h = match *h {
                        Step::Short(k) => 0.01 * (1 + k as u32 % 50) as f64,
                        Step::Any(x) if x.is_finite() && x > 0.0 => x.min(10.0),
                        Step::Any(x) => x,
                    };
                    if h.is_finite() && h > 0.0 {
                        if h > self.budget {
                            return;
                        }
                        self.budget -= h;
                    }
                    let t0 = t.unwrap_or(self.time);
                    let (mut event, mut term, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
                    let s = (api.do_step)(c, t0, h, 1, &mut event, &mut term, &mut early, &mut last);
                    if self.shadow.is_some_and(|s| s.terminate) {
                        assert_eq!(s, Status::Error, "a step after terminateSimulation must be refused");
                    }
                    self.check("fmi3DoStep", state::DO_STEP, s, Some(StepComplete));
                    if s == Status::Ok {
                        assert!(event == 0 && early == 0 && term == 0, "no events, no early return");
                        assert_eq!(last, t0 + h, "lastSuccessfulTime of an OK step");
                        self.time = t0 + h;
                        self.outputs_are_finite();
                    } else if s == Status::Discard {
                        assert!(term == 1 && last >= t0 && last <= t0 + h, "a discard asks to terminate, in the step");
                        self.time = last;
                        self.shadow = self.shadow.map(|s| Shadow { terminate: true, ..s });
                    }
                }
                Op::Get { ty, vrs, extra } => {
                    let vrs: Vec<u32> = vrs.iter().map(|v| self.vr(*v)).collect();
                    match ty % 6 {
                        0 => self.get(api.get_float64, "fmi3GetFloat64", &vrs, *extra),
                        1 => self.get(api.get_int32, "fmi3GetInt32", &vrs, *extra),
                        2 => self.get(api.get_int64, "fmi3GetInt64", &vrs, *extra),
                        3 => self.get(api.get_boolean, "fmi3GetBoolean", &vrs, *extra),
                        4 => {
                            let n = vrs.len();
                            let mut out = vec![ptr::null(); n];
                            let s = (api.get_string)(c, vrs.as_ptr(), n, out.as_mut_ptr(), n);
                            if s == Status::Ok {
                                for p in &out {
                                    assert!(!p.is_null(), "fmi3GetString returned NULL");
                                    std::ffi::CStr::from_ptr(*p).to_str().expect("UTF-8");
                                }
                            }
                            self.check("fmi3GetString", state::GET_VALUES, s, None);
                        }
                        _ => {
                            let n = vrs.len();
                            let mut out = vec![0u16; n];
                            let s = (api.get_uint16)(c, vrs.as_ptr(), n, out.as_mut_ptr(), n);
                            if n > 0 {
                                assert_eq!(s, Status::Error, "no variable is a UInt16");
                            }
                            self.check("fmi3GetUInt16", state::GET_VALUES, s, None);
                        }
                    }
                }
                Op::SetFloat64(p) => {
                    let (vrs, vals): (Vec<u32>, Vec<f64>) = p.iter().map(|(v, x)| (self.vr(*v), *x)).unzip();
                    self.set(api.set_float64, "fmi3SetFloat64", &vrs, &vals);
                }
                Op::SetInt32(p) => {
                    let (vrs, vals): (Vec<u32>, Vec<i32>) = p.iter().map(|(v, x)| (self.vr(*v), *x % 16)).unzip();
                    self.set(api.set_int32, "fmi3SetInt32", &vrs, &vals);
                }
                Op::SetInt64(p) => {
                    let (vrs, vals): (Vec<u32>, Vec<i64>) = p.iter().map(|(v, x)| (self.vr(*v), *x % 16)).unzip();
                    self.set(api.set_int64, "fmi3SetInt64", &vrs, &vals);
                }
                Op::SetBoolean(p) => {
                    let (vrs, vals): (Vec<u32>, Vec<u8>) = p.iter().map(|(v, x)| (self.vr(*v), *x)).unzip();
                    self.set(api.set_boolean, "fmi3SetBoolean", &vrs, &vals);
                }
                Op::SetString(p) => {
                    let vrs: Vec<u32> = p.iter().map(|(v, _)| self.vr(*v)).collect();
                    let texts: Vec<CString> = p
                        .iter()
                        .map(|(_, t)| {
                            let t: String = t.chars().filter(|ch| *ch != '\0').collect();
                            let t = if t.is_empty() { t } else { format!("/nonexistent-fuzz/{t}") };
                            CString::new(t).unwrap()
                        })
                        .collect();
                    let ptrs: Vec<*const c_char> = texts.iter().map(|t| t.as_ptr()).collect();
                    self.set(api.set_string, "fmi3SetString", &vrs, &ptrs);
                }
                Op::NullArray { function, count } => {
                    let n = *count as usize + 1;
                    let vr = 1u32;
                    let (s, func, mask) = match function % 6 {
                        0 => ((api.get_float64)(c, ptr::null(), n, ptr::null_mut(), n), "fmi3GetFloat64", state::GET_VALUES),
                        1 => ((api.set_float64)(c, &vr, 1, ptr::null(), 1), "fmi3SetFloat64", state::SET_VALUES),
                        2 => ((api.set_int64)(c, ptr::null(), n, ptr::null(), n), "fmi3SetInt64", state::SET_VALUES),
                        3 => ((api.set_string)(c, &vr, 1, ptr::null(), 1), "fmi3SetString", state::SET_VALUES),
                        4 => ((api.get_fmu_state)(c, ptr::null_mut()), "fmi3GetFMUState", state::FMU_STATE),
                        _ => {
                            let (mut e, mut t, mut r) = (0u8, 0u8, 0u8);
                            let s = (api.do_step)(c, self.time, 0.01, 1, &mut e, &mut t, &mut r, ptr::null_mut());
                            (s, "fmi3DoStep", state::DO_STEP)
                        }
                    };
                    assert_eq!(s, Status::Error, "{func} with a NULL array");
                    self.check(func, mask, s, None);
                }
                Op::GetFMUState(k) => {
                    let k = *k as usize % SLOTS;
                    let s = (api.get_fmu_state)(c, &mut self.slots[k]);
                    if s == Status::Ok {
                        self.slot_shadow[k] = self.shadow;
                        self.slot_time[k] = self.time;
                    }
                    self.check("fmi3GetFMUState", state::FMU_STATE, s, None);
                }
                Op::SetFMUState(k) => {
                    let k = *k as usize % SLOTS;
                    let s = (api.set_fmu_state)(c, self.slots[k]);
                    if self.slots[k].is_null() {
                        assert_eq!(s, Status::Error, "fmi3SetFMUState with NULL");
                    }
                    let known = self.shadow.is_some_and(|s| s.state.is_in(state::FMU_STATE));
                    self.check("fmi3SetFMUState", state::FMU_STATE, s, None);
                    if s == Status::Ok && known {
                        self.shadow = self.slot_shadow[k];
                        self.time = self.slot_time[k];
                    }
                }
                Op::FreeFMUState(k) => {
                    let k = *k as usize % SLOTS;
                    let s = (api.free_fmu_state)(c, &mut self.slots[k]);
                    self.check("fmi3FreeFMUState", state::FMU_STATE, s, None);
                }
                Op::SerializeRoundTrip { from, into, changes, cut } => {
                    let (from, into) = (*from as usize % SLOTS, *into as usize % SLOTS);
                    let mut size = 0usize;
                    let s = (api.serialized_fmu_state_size)(c, self.slots[from], &mut size);
                    self.check("fmi3SerializedFMUStateSize", state::FMU_STATE, s, None);
                    if s != Status::Ok {
                        return;
                    }
                    let mut bytes = vec![0u8; size];
                    let s = (api.serialize_fmu_state)(c, self.slots[from], bytes.as_mut_ptr(), size);
                    self.check("fmi3SerializeFMUState", state::FMU_STATE, s, None);
                    if s != Status::Ok {
                        return;
                    }
                    for (at, x) in changes {
                        if !bytes.is_empty() {
                            let i = *at as usize % bytes.len();
                            bytes[i] ^= *x;
                        }
                    }
                    let n = cut.map_or(bytes.len(), |k| (k as usize).min(bytes.len()));
                    let unchanged = n == bytes.len() && changes.iter().all(|(_, x)| *x == 0);
                    let s = (api.deserialize_fmu_state)(c, bytes.as_ptr(), n, &mut self.slots[into]);
                    if unchanged && self.shadow.is_some_and(|st| st.state.is_in(state::FMU_STATE)) {
                        assert_eq!(s, Status::Ok, "an unchanged serialization is accepted");
                    }
                    self.check("fmi3DeserializeFMUState", state::FMU_STATE, s, None);
                    if s == Status::Ok {
                        self.slot_shadow[into] = if unchanged { self.slot_shadow[from] } else { None };
                        self.slot_time[into] = self.slot_time[from];
                    }
                }
                Op::DeserializeBytes { into, bytes } => {
                    let into = *into as usize % SLOTS;
                    let s = (api.deserialize_fmu_state)(c, bytes.as_ptr(), bytes.len(), &mut self.slots[into]);
                    self.check("fmi3DeserializeFMUState", state::FMU_STATE, s, None);
                    if s == Status::Ok {
                        self.slot_shadow[into] = None;
                    }
                }
                Op::SetDebugLogging { on, categories } => {
                    let texts: Vec<CString> = categories
                        .iter()
                        .map(|t| CString::new(t.chars().filter(|ch| *ch != '\0').collect::<String>()).unwrap())
                        .collect();
                    let ptrs: Vec<*const c_char> = texts.iter().map(|t| t.as_ptr()).collect();
                    let s = (api.set_debug_logging)(c, *on as u8, ptrs.len(), ptrs.as_ptr());
                    self.check("fmi3SetDebugLogging", state::SET_DEBUG_LOGGING, s, None);
                }
                Op::Unsupported(which) => {
                    let s = match which % 4 {
                        0 => (api.enter_event_mode)(c),
                        1 => (api.enter_step_mode)(c),
                        2 => (api.enter_configuration_mode)(c),
                        _ => (api.evaluate_discrete_states)(c),
                    };
                    assert_eq!(s, Status::Error, "what this FMU does not have is refused");
                    self.check("unsupported", state::ANY, s, None);
                }
            }
        }
    }
}

/// The resource path of a folder of this repository, as an FMI 3.0 importer passes it.
pub fn resource_path(folder: Option<&str>) -> Option<CString> {
    folder.map(|r| CString::new(format!("{}/../{r}/", env!("CARGO_MANIFEST_DIR"))).unwrap())
}

/// Runs one session against the FMU of `api` and frees everything it made.
pub fn session<M: Model>(api: &Api, token: &str, resources: Option<&str>, session: Session) {
    let name = CString::new("fuzz").unwrap();
    let token = CString::new(token).unwrap();
    let path = resource_path(resources);
    // SAFETY: valid strings; no callbacks (the messages are still formatted, only not printed).
    let c = unsafe {
        (api.instantiate)(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ref().map_or(ptr::null(), |p| p.as_ptr()),
            0,
            session.logging_on as u8,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut::<c_void>(),
            None,
            None,
        )
    };
    assert!(!c.is_null(), "instantiate with the right token");
    let mut host = Host::<M> {
        api,
        c,
        shadow: Some(Shadow { state: Instantiated, terminate: false }),
        time: 0.0,
        slots: [ptr::null_mut(); SLOTS],
        slot_shadow: [None; SLOTS],
        slot_time: [0.0; SLOTS],
        budget: TIME_BUDGET,
        _model: std::marker::PhantomData,
    };
    for op in session.ops.iter().take(64) {
        host.run(op);
    }
    // SAFETY: the instance is live; fmi3FreeInstance frees the FMU states it still owns.
    unsafe { (api.free_instance)(c) };
}
