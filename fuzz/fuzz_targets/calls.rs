//! Sequences of FMI calls, decoded from the fuzzer's bytes, against one FMU's exported functions
//! (each target invokes `export_fmi2!` for its model and calls the symbols it generates, as a host
//! would). Any function, in any order, with any arguments: NULL arrays with non-zero counts, NaN
//! and infinite values, unknown value references, every state. The invariants checked:
//!
//! - nothing panics (a caught panic is fmi2Fatal, so any fmi2Fatal is a defect) and nothing aborts;
//! - the state machine: a shadow of the standard's state, computed from the calls and the
//!   statuses they returned, says which calls are legal; an illegal one must return fmi2Error;
//! - after an fmi2OK step every Real output is finite;
//! - nothing leaks (LeakSanitizer, which cargo fuzz runs by default, checks after each input).

use arbitrary::Arbitrary;
use powertrain::fmi2::state::{self, FmiState};
use powertrain::fmi2::types::*;
use powertrain::model::Model;
use powertrain::variables::{BaseType, Causality};
use std::ffi::CString;
use std::os::raw::c_char;
use std::ptr;

/// A value reference: usually one of the model's (by position), sometimes any number.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Vr {
    Known(u16),
    Any(u32),
}

/// A communication step: a short one the model takes quickly, or any number at all (a finite
/// positive one is capped at 10 s: longer steps are legal but only slower, not more interesting).
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Step {
    Short(u8),
    Any(f64),
}

#[derive(Arbitrary, Debug)]
pub enum Op {
    SetupExperiment {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// From the last communication point (or from `t` when given), by `h`.
    DoStep {
        t: Option<f64>,
        h: Step,
    },
    GetReal(Vec<Vr>),
    GetInteger(Vec<Vr>),
    GetBoolean(Vec<Vr>),
    GetString(Vec<Vr>),
    SetReal(Vec<(Vr, f64)>),
    SetInteger(Vec<(Vr, i32)>),
    SetBoolean(Vec<(Vr, i32)>),
    /// Strings are kept out of the file system (file parameters get a path that does not exist):
    /// the readers have a target of their own.
    SetString(Vec<(Vr, String)>),
    /// A NULL array with a non-zero count, to each array function.
    NullArray {
        function: u8,
        count: u16,
    },
    GetFMUstate(u8),
    SetFMUstate(u8),
    FreeFMUstate(u8),
    /// Serialize the state in a slot and deserialize it into another, with bytes changed.
    SerializeRoundTrip {
        from: u8,
        into: u8,
        changes: Vec<(u16, u8)>,
        cut: Option<u16>,
    },
    DeserializeBytes {
        into: u8,
        bytes: Vec<u8>,
    },
    SetDebugLogging {
        on: bool,
        categories: Vec<String>,
    },
    GetStatus(i32),
    GetRealStatus(i32),
    GetIntegerStatus(i32),
    GetBooleanStatus(i32),
    GetStringStatus(i32),
    CancelStep,
    ModelExchange(u8),
}

#[derive(Arbitrary, Debug)]
pub struct Session {
    pub logging_on: bool,
    pub ops: Vec<Op>,
}

/// The exported functions of one FMU, as `export_fmi2!` generated them in the target.
pub struct Api {
    pub instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    pub free_instance: unsafe extern "C" fn(fmi2Component),
    pub set_debug_logging:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> Status,
    pub setup_experiment:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> Status,
    pub enter_initialization_mode: unsafe extern "C" fn(fmi2Component) -> Status,
    pub exit_initialization_mode: unsafe extern "C" fn(fmi2Component) -> Status,
    pub terminate: unsafe extern "C" fn(fmi2Component) -> Status,
    pub reset: unsafe extern "C" fn(fmi2Component) -> Status,
    pub get_real:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> Status,
    pub get_integer:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> Status,
    pub get_boolean:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> Status,
    pub get_string:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> Status,
    pub set_real:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> Status,
    pub set_integer:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> Status,
    pub set_boolean:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> Status,
    pub set_string:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> Status,
    pub get_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> Status,
    pub set_fmu_state: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> Status,
    pub serialized_fmu_state_size: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> Status,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> Status,
    pub do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> Status,
    pub cancel_step: unsafe extern "C" fn(fmi2Component) -> Status,
    pub get_status: unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut std::os::raw::c_int) -> Status,
    pub get_real_status: unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> Status,
    pub get_integer_status: unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> Status,
    pub get_boolean_status: unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> Status,
    pub get_string_status: unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> Status,
    pub enter_event_mode: unsafe extern "C" fn(fmi2Component) -> Status,
    pub set_time: unsafe extern "C" fn(fmi2Component, fmi2Real) -> Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
        *mut fmi2Real,
    ) -> Status,
}

/// The `Api` of the `fmi2_exports` module that `export_fmi2!` wrote in the calling target.
#[macro_export]
macro_rules! api {
    () => {
        calls::Api {
            instantiate: fmi2_exports::fmi2Instantiate,
            free_instance: fmi2_exports::fmi2FreeInstance,
            set_debug_logging: fmi2_exports::fmi2SetDebugLogging,
            setup_experiment: fmi2_exports::fmi2SetupExperiment,
            enter_initialization_mode: fmi2_exports::fmi2EnterInitializationMode,
            exit_initialization_mode: fmi2_exports::fmi2ExitInitializationMode,
            terminate: fmi2_exports::fmi2Terminate,
            reset: fmi2_exports::fmi2Reset,
            get_real: fmi2_exports::fmi2GetReal,
            get_integer: fmi2_exports::fmi2GetInteger,
            get_boolean: fmi2_exports::fmi2GetBoolean,
            get_string: fmi2_exports::fmi2GetString,
            set_real: fmi2_exports::fmi2SetReal,
            set_integer: fmi2_exports::fmi2SetInteger,
            set_boolean: fmi2_exports::fmi2SetBoolean,
            set_string: fmi2_exports::fmi2SetString,
            get_fmu_state: fmi2_exports::fmi2GetFMUstate,
            set_fmu_state: fmi2_exports::fmi2SetFMUstate,
            free_fmu_state: fmi2_exports::fmi2FreeFMUstate,
            serialized_fmu_state_size: fmi2_exports::fmi2SerializedFMUstateSize,
            serialize_fmu_state: fmi2_exports::fmi2SerializeFMUstate,
            deserialize_fmu_state: fmi2_exports::fmi2DeSerializeFMUstate,
            do_step: fmi2_exports::fmi2DoStep,
            cancel_step: fmi2_exports::fmi2CancelStep,
            get_status: fmi2_exports::fmi2GetStatus,
            get_real_status: fmi2_exports::fmi2GetRealStatus,
            get_integer_status: fmi2_exports::fmi2GetIntegerStatus,
            get_boolean_status: fmi2_exports::fmi2GetBooleanStatus,
            get_string_status: fmi2_exports::fmi2GetStringStatus,
            enter_event_mode: fmi2_exports::fmi2EnterEventMode,
            set_time: fmi2_exports::fmi2SetTime,
            get_directional_derivative: fmi2_exports::fmi2GetDirectionalDerivative,
        }
    };
}

const SLOTS: usize = 4;
/// Simulated time one input may ask for: enough for every model's dynamics, short enough for
/// thousands of inputs a second.
const TIME_BUDGET: f64 = 200.0;

struct Host<'a, M: Model> {
    api: &'a Api,
    c: fmi2Component,
    /// The standard's state as the calls and their statuses say it must be; None once it cannot
    /// be known (a state deserialized from the fuzzer's own bytes).
    shadow: Option<FmiState>,
    time: f64,
    slots: [fmi2FMUstate; SLOTS],
    slot_shadow: [Option<FmiState>; SLOTS],
    slot_time: [f64; SLOTS],
    budget: f64,
    counts: [usize; 4],
    _model: std::marker::PhantomData<M>,
}

fn count<M: Model>(ty: BaseType) -> usize {
    M::variables().iter().filter(|v| v.base_type() == ty).count()
}

impl<M: Model> Host<'_, M> {
    fn vr(&self, v: Vr, ty: BaseType) -> u32 {
        match v {
            Vr::Known(k) => (k as usize % self.counts[ty as usize].max(1)) as u32,
            Vr::Any(x) => x,
        }
    }

    /// Checks a call's status against the shadow state, then moves the shadow as the standard
    /// says the call and its status move the instance.
    fn check(&mut self, name: &str, mask: u16, status: Status, next: Option<FmiState>) {
        assert_ne!(status, Status::Fatal, "{name}: fmi2Fatal means a panic was caught: a defect");
        if let Some(s) = self.shadow {
            if !s.is_in(mask) {
                assert_eq!(status, Status::Error, "{name} in state '{}' must be refused", s.name());
            }
        }
        if status == Status::Error {
            if self.shadow != Some(FmiState::Fatal) {
                self.shadow = Some(FmiState::Error);
            }
        } else if let Some(n) = next {
            if status == Status::Ok {
                self.shadow = Some(n);
            }
        }
    }

    fn all_reals(&self) -> Vec<u32> {
        (0..self.counts[BaseType::Real as usize] as u32).collect()
    }

    fn outputs_are_finite(&self) {
        let vrs = self.all_reals();
        let mut values = vec![0.0; vrs.len()];
        let s = unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        assert_eq!(s, Status::Ok, "every Real is readable after an OK step");
        let reals: Vec<_> = M::variables().iter().filter(|v| v.base_type() == BaseType::Real).collect();
        for (v, x) in reals.iter().zip(&values) {
            if v.causality == Causality::Output {
                assert!(x.is_finite(), "output '{}' = {x} after an OK step", v.name);
            }
        }
    }

    fn run(&mut self, op: &Op) {
        let api = self.api;
        let c = self.c;
        // SAFETY (for every call below): `c` is the live instance, and every array passed is as
        // long as the count given with it, or NULL where the harness means to pass NULL.
        unsafe {
            match op {
                Op::SetupExperiment { tolerance, start, stop } => {
                    let s = (api.setup_experiment)(
                        c,
                        tolerance.is_some() as i32,
                        tolerance.unwrap_or(0.0),
                        *start,
                        stop.is_some() as i32,
                        stop.unwrap_or(0.0),
                    );
                    if s == Status::Ok {
                        self.time = *start;
                    }
                    self.check("fmi2SetupExperiment", state::SETUP_EXPERIMENT, s, None);
                }
                Op::EnterInitializationMode => {
                    let s = (api.enter_initialization_mode)(c);
                    self.check(
                        "fmi2EnterInitializationMode",
                        state::ENTER_INITIALIZATION_MODE,
                        s,
                        Some(FmiState::InitializationMode),
                    );
                }
                Op::ExitInitializationMode => {
                    let s = (api.exit_initialization_mode)(c);
                    self.check(
                        "fmi2ExitInitializationMode",
                        state::EXIT_INITIALIZATION_MODE,
                        s,
                        Some(FmiState::StepComplete),
                    );
                }
                Op::Terminate => {
                    let s = (api.terminate)(c);
                    self.check("fmi2Terminate", state::TERMINATE, s, Some(FmiState::Terminated));
                }
                Op::Reset => {
                    let s = (api.reset)(c);
                    if s == Status::Ok {
                        self.time = 0.0;
                    }
                    self.check("fmi2Reset", state::RESET, s, Some(FmiState::Instantiated));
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
                    let s = (api.do_step)(c, t0, h, FMI2_TRUE);
                    self.check("fmi2DoStep", state::DO_STEP, s, Some(FmiState::StepComplete));
                    if s == Status::Ok {
                        self.time = t0 + h;
                        self.outputs_are_finite();
                    } else if s == Status::Discard {
                        let mut at = 0.0;
                        assert_eq!((api.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, &mut at), Status::Ok);
                        self.time = at;
                        self.shadow = self.shadow.map(|_| FmiState::StepFailed);
                    }
                }
                Op::GetReal(v) => {
                    let vrs: Vec<u32> = v.iter().map(|v| self.vr(*v, BaseType::Real)).collect();
                    let mut out = vec![0.0; vrs.len()];
                    let s = (api.get_real)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    self.check("fmi2GetReal", state::GET_VALUES, s, None);
                }
                Op::GetInteger(v) => {
                    let vrs: Vec<u32> = v.iter().map(|v| self.vr(*v, BaseType::Integer)).collect();
                    let mut out = vec![0; vrs.len()];
                    let s = (api.get_integer)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    self.check("fmi2GetInteger", state::GET_VALUES, s, None);
                }
                Op::GetBoolean(v) => {
                    let vrs: Vec<u32> = v.iter().map(|v| self.vr(*v, BaseType::Boolean)).collect();
                    let mut out = vec![0; vrs.len()];
                    let s = (api.get_boolean)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    self.check("fmi2GetBoolean", state::GET_VALUES, s, None);
                }
                Op::GetString(v) => {
                    let vrs: Vec<u32> = v.iter().map(|v| self.vr(*v, BaseType::String)).collect();
                    let mut out = vec![ptr::null(); vrs.len()];
                    let s = (api.get_string)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if s == Status::Ok {
                        for p in &out {
                            assert!(!p.is_null(), "fmi2GetString returned NULL");
                            std::ffi::CStr::from_ptr(*p).to_str().expect("UTF-8");
                        }
                    }
                    self.check("fmi2GetString", state::GET_VALUES, s, None);
                }
                Op::SetReal(pairs) => {
                    let vrs: Vec<u32> = pairs.iter().map(|p| self.vr(p.0, BaseType::Real)).collect();
                    let vals: Vec<f64> = pairs.iter().map(|p| p.1).collect();
                    let s = (api.set_real)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                    self.check("fmi2SetReal", state::SET_VALUES, s, None);
                }
                Op::SetInteger(pairs) => {
                    let vrs: Vec<u32> = pairs.iter().map(|p| self.vr(p.0, BaseType::Integer)).collect();
                    let vals: Vec<i32> = pairs.iter().map(|p| p.1 % 16).collect();
                    let s = (api.set_integer)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                    self.check("fmi2SetInteger", state::SET_VALUES, s, None);
                }
                Op::SetBoolean(pairs) => {
                    let vrs: Vec<u32> = pairs.iter().map(|p| self.vr(p.0, BaseType::Boolean)).collect();
                    let vals: Vec<i32> = pairs.iter().map(|p| p.1).collect();
                    let s = (api.set_boolean)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                    self.check("fmi2SetBoolean", state::SET_VALUES, s, None);
                }
                Op::SetString(pairs) => {
                    let vrs: Vec<u32> = pairs.iter().map(|p| self.vr(p.0, BaseType::String)).collect();
                    let texts: Vec<CString> = pairs
                        .iter()
                        .map(|p| {
                            let t: String = p.1.chars().filter(|ch| *ch != '\0').collect();
                            let t = if t.is_empty() { t } else { format!("/nonexistent-fuzz/{t}") };
                            CString::new(t).unwrap()
                        })
                        .collect();
                    let ptrs: Vec<*const c_char> = texts.iter().map(|t| t.as_ptr()).collect();
                    let s = (api.set_string)(c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr());
                    self.check("fmi2SetString", state::SET_VALUES, s, None);
                }
                Op::NullArray { function, count } => {
                    let n = *count as usize + 1;
                    let vr = 0u32;
                    let (s, name, mask) = match function % 9 {
                        0 => (
                            (api.get_real)(c, ptr::null(), n, ptr::null_mut()),
                            "fmi2GetReal",
                            state::GET_VALUES,
                        ),
                        1 => {
                            ((api.set_real)(c, &vr, n.min(1), ptr::null()), "fmi2SetReal", state::SET_VALUES)
                        }
                        2 => (
                            (api.get_integer)(c, ptr::null(), n, ptr::null_mut()),
                            "fmi2GetInteger",
                            state::GET_VALUES,
                        ),
                        3 => (
                            (api.set_integer)(c, ptr::null(), n, ptr::null()),
                            "fmi2SetInteger",
                            state::SET_VALUES,
                        ),
                        4 => (
                            (api.set_boolean)(c, ptr::null(), n, ptr::null()),
                            "fmi2SetBoolean",
                            state::SET_VALUES,
                        ),
                        5 => (
                            (api.set_string)(c, &vr, n.min(1), ptr::null()),
                            "fmi2SetString",
                            state::SET_VALUES,
                        ),
                        6 => (
                            (api.set_debug_logging)(c, FMI2_TRUE, n, ptr::null()),
                            "fmi2SetDebugLogging",
                            state::SET_DEBUG_LOGGING,
                        ),
                        7 => ((api.get_fmu_state)(c, ptr::null_mut()), "fmi2GetFMUstate", state::FMU_STATE),
                        _ => (
                            (api.deserialize_fmu_state)(c, ptr::null(), n, ptr::null_mut()),
                            "fmi2DeSerializeFMUstate",
                            state::FMU_STATE,
                        ),
                    };
                    assert_eq!(s, Status::Error, "{name} with a NULL array of {n}");
                    self.check(name, mask, s, None);
                }
                Op::GetFMUstate(k) => {
                    let k = *k as usize % SLOTS;
                    let s = (api.get_fmu_state)(c, &mut self.slots[k]);
                    if s == Status::Ok {
                        self.slot_shadow[k] = self.shadow;
                        self.slot_time[k] = self.time;
                    }
                    self.check("fmi2GetFMUstate", state::FMU_STATE, s, None);
                }
                Op::SetFMUstate(k) => {
                    let k = *k as usize % SLOTS;
                    let s = (api.set_fmu_state)(c, self.slots[k]);
                    let known = self.shadow.is_some_and(|s| s.is_in(state::FMU_STATE));
                    if self.slots[k].is_null() {
                        assert_eq!(s, Status::Error, "fmi2SetFMUstate with NULL");
                    }
                    self.check("fmi2SetFMUstate", state::FMU_STATE, s, None);
                    if s == Status::Ok && known {
                        self.shadow = self.slot_shadow[k];
                        self.time = self.slot_time[k];
                    }
                }
                Op::FreeFMUstate(k) => {
                    let k = *k as usize % SLOTS;
                    let s = (api.free_fmu_state)(c, &mut self.slots[k]);
                    self.check("fmi2FreeFMUstate", state::FMU_STATE, s, None);
                }
                Op::SerializeRoundTrip { from, into, changes, cut } => {
                    let (from, into) = (*from as usize % SLOTS, *into as usize % SLOTS);
                    let mut size = 0usize;
                    let s = (api.serialized_fmu_state_size)(c, self.slots[from], &mut size);
                    self.check("fmi2SerializedFMUstateSize", state::FMU_STATE, s, None);
                    if s != Status::Ok {
                        return;
                    }
                    let mut bytes = vec![0 as c_char; size];
                    let s = (api.serialize_fmu_state)(c, self.slots[from], bytes.as_mut_ptr(), size);
                    self.check("fmi2SerializeFMUstate", state::FMU_STATE, s, None);
                    if s != Status::Ok {
                        return;
                    }
                    for (at, x) in changes {
                        if !bytes.is_empty() {
                            let i = *at as usize % bytes.len();
                            bytes[i] ^= *x as c_char;
                        }
                    }
                    let n = cut.map_or(bytes.len(), |k| (k as usize).min(bytes.len()));
                    let unchanged = n == bytes.len() && changes.iter().all(|(_, x)| *x == 0);
                    let s = (api.deserialize_fmu_state)(c, bytes.as_ptr(), n, &mut self.slots[into]);
                    if unchanged && self.shadow.is_some_and(|st| st.is_in(state::FMU_STATE)) {
                        assert_eq!(s, Status::Ok, "an unchanged serialization is accepted");
                    }
                    self.check("fmi2DeSerializeFMUstate", state::FMU_STATE, s, None);
                    if s == Status::Ok {
                        self.slot_shadow[into] = if unchanged { self.slot_shadow[from] } else { None };
                        self.slot_time[into] = self.slot_time[from];
                    }
                }
                Op::DeserializeBytes { into, bytes } => {
                    let into = *into as usize % SLOTS;
                    let s = (api.deserialize_fmu_state)(
                        c,
                        bytes.as_ptr() as *const c_char,
                        bytes.len(),
                        &mut self.slots[into],
                    );
                    self.check("fmi2DeSerializeFMUstate", state::FMU_STATE, s, None);
                    if s == Status::Ok {
                        self.slot_shadow[into] = None;
                    }
                }
                Op::SetDebugLogging { on, categories } => {
                    let texts: Vec<CString> = categories
                        .iter()
                        .map(|t| {
                            CString::new(t.chars().filter(|ch| *ch != '\0').collect::<String>()).unwrap()
                        })
                        .collect();
                    let ptrs: Vec<*const c_char> = texts.iter().map(|t| t.as_ptr()).collect();
                    let s = (api.set_debug_logging)(c, *on as i32, ptrs.len(), ptrs.as_ptr());
                    self.check("fmi2SetDebugLogging", state::SET_DEBUG_LOGGING, s, None);
                }
                Op::GetStatus(kind) => {
                    let mut v = 0;
                    let s = (api.get_status)(c, *kind, &mut v);
                    self.check("fmi2GetStatus", state::GET_STATUS, s, None);
                }
                Op::GetRealStatus(kind) => {
                    let mut v = 0.0;
                    let s = (api.get_real_status)(c, *kind, &mut v);
                    self.check("fmi2GetRealStatus", state::GET_STATUS, s, None);
                }
                Op::GetIntegerStatus(kind) => {
                    let mut v = 0;
                    let s = (api.get_integer_status)(c, *kind, &mut v);
                    self.check("fmi2GetIntegerStatus", state::GET_STATUS, s, None);
                }
                Op::GetBooleanStatus(kind) => {
                    let mut v = 0;
                    let s = (api.get_boolean_status)(c, *kind, &mut v);
                    self.check("fmi2GetBooleanStatus", state::GET_STATUS, s, None);
                }
                Op::GetStringStatus(kind) => {
                    let mut v = ptr::null();
                    let s = (api.get_string_status)(c, *kind, &mut v);
                    self.check("fmi2GetStringStatus", state::GET_STATUS, s, None);
                }
                Op::CancelStep => {
                    let s = (api.cancel_step)(c);
                    self.check("fmi2CancelStep", state::CANCEL_STEP, s, None);
                }
                Op::ModelExchange(which) => {
                    let vr = 0u32;
                    let mut dz = 0.0;
                    let s = match which % 3 {
                        0 => (api.enter_event_mode)(c),
                        1 => (api.set_time)(c, 0.0),
                        _ => (api.get_directional_derivative)(c, &vr, 1, &vr, 1, &1.0, &mut dz),
                    };
                    assert_eq!(s, Status::Error, "model exchange and unsupported functions are refused");
                    self.check("model exchange", state::MODEL_EXCHANGE_ONLY, s, None);
                }
            }
        }
    }
}

/// Callbacks without a logger: the messages are still formatted (they must never fail to be),
/// only not printed.
pub const QUIET: fmi2CallbackFunctions = fmi2CallbackFunctions {
    logger: None,
    allocate_memory: None,
    free_memory: None,
    step_finished: None,
    component_environment: ptr::null_mut(),
};

/// The resource location of a folder of this repository, as an importer would pass it.
pub fn resource_uri(folder: Option<&str>) -> Option<CString> {
    folder.map(|r| CString::new(format!("file://{}/../{r}", env!("CARGO_MANIFEST_DIR"))).unwrap())
}

/// Runs one session against the FMU of `api`, whose resources are `resources` (a folder of this
/// repository), and frees everything it made.
pub fn session<M: Model>(api: &Api, guid: &str, resources: Option<&str>, session: Session) {
    let name = CString::new("fuzz").unwrap();
    let guid = CString::new(guid).unwrap();
    let uri = resource_uri(resources);
    let callbacks = QUIET;
    // SAFETY: valid strings and callbacks that outlive the instance.
    let c = unsafe {
        (api.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ref().map_or(ptr::null(), |u| u.as_ptr()),
            &callbacks,
            FMI2_FALSE,
            session.logging_on as i32,
        )
    };
    assert!(!c.is_null(), "instantiate with the right GUID");
    let counts = [
        count::<M>(BaseType::Real),
        count::<M>(BaseType::Integer),
        count::<M>(BaseType::Boolean),
        count::<M>(BaseType::String),
    ];
    let mut host = Host::<M> {
        api,
        c,
        shadow: Some(FmiState::Instantiated),
        time: 0.0,
        slots: [ptr::null_mut(); SLOTS],
        slot_shadow: [None; SLOTS],
        slot_time: [0.0; SLOTS],
        budget: TIME_BUDGET,
        counts,
        _model: std::marker::PhantomData,
    };
    for op in session.ops.iter().take(64) {
        host.run(op);
    }
    // SAFETY: the instance is live; fmi2FreeInstance frees the FMU states it still owns.
    unsafe { (api.free_instance)(c) };
}
