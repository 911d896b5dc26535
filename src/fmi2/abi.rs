//! The C side of the FMI layer: pointer checks, panic guards and conversions around
//! `Instance`. `export_fmi2!` turns these generic functions into the exported symbols of one FMU.

use super::instance::{log_categories, Instance, Kind, Lookup, MAGIC};
use super::logger::{Callback, Logger};
use super::snapshot::Snapshot;
use super::state::{self, FmiState};
use super::types::*;
use super::uri::file_uri_to_path;
use crate::model::Model;
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::ptr;

pub const TYPES_PLATFORM: &[u8] = b"default\0";
pub const VERSION: &[u8] = b"2.0\0";

fn panic_text(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on the instance behind `c` if `func` may be called in its state; a panic inside
/// becomes fmi2Fatal with its message logged, and never unwinds into the host.
///
/// Whatever returns fmi2Error (a call in the wrong state, a refused value, an unknown value
/// reference, a failed step) leaves the instance in the standard's error state (FMI 2.0,
/// sections 2.1.3 and 4.2.4): after the reason is logged, only reading values, the FMU-state
/// functions, fmi2SetDebugLogging, fmi2Reset and fmi2FreeInstance are accepted, and
/// fmi2SetFMUstate or fmi2Reset bring it back.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `instantiate::<M>` and not yet freed.
pub unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    func: &str,
    mask: u16,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    // SAFETY: the caller promises `c` is NULL (handled above) or a pointer from
    // `instantiate::<M>` not yet freed, so it points to a live Instance<M>; the magic number
    // catches a wrong model type or a freed instance that the allocator has not reused yet.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.magic != MAGIC {
        return Status::Error;
    }
    if inst.logger.calls_on() {
        inst.logger.log(Status::Ok, "logCalls", &format!("{func} in state '{}'", inst.state_name()));
    }
    if !inst.state.is_in(mask) {
        inst.logger.error(&format!("{func} is not allowed in state '{}'", inst.state_name()));
        inst.enter_error_state();
        return Status::Error;
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(Status::Error) => {
            inst.enter_error_state();
            Status::Error
        }
        Ok(s) => s,
        Err(p) => {
            inst.state = FmiState::Fatal;
            inst.logger.log(
                Status::Fatal,
                "logStatusFatal",
                &format!("{func}: internal error: {}", panic_text(p)),
            );
            Status::Fatal
        }
    }
}

pub(crate) unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL, and the standard requires the host's strings to be NUL-terminated.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// The host's arrays as slices; `None` (an error) if a non-empty array is NULL.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL; the standard requires the host's array to hold n elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}
pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL; the standard requires the host's array to hold n writable elements.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub(crate) fn null_array<M: Model>(inst: &Instance<M>, func: &str) -> Status {
    inst.logger.error(&format!("{func}: a NULL array was passed with a non-zero length"));
    Status::Error
}

// ---- instance life cycle -------------------------------------------------------------------

/// The GUID of a model's description, computed once per process: `export_fmi2!` keeps one of
/// these per FMU, since a generic function cannot own a static per model type.
pub type GuidCache = std::sync::OnceLock<Result<String, String>>;

/// # Safety
/// Arguments as in the standard: strings NUL-terminated or NULL, `functions` NULL or valid.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    guid_cache: &GuidCache,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL, and the standard requires a valid callback table.
        let functions = unsafe { *functions };
        // SAFETY: the standard requires the host's strings to be NULL or NUL-terminated.
        let name = unsafe { c_str(instance_name) }.unwrap_or("");
        let logger = Logger::new(
            Callback::Fmi2(functions.logger),
            functions.component_environment,
            name,
            &log_categories::<M>(),
            logging_on != 0,
        );
        if name.is_empty() {
            logger.error("fmi2Instantiate: instanceName must be a non-empty string");
            return ptr::null_mut();
        }
        if fmu_type != FMI2_CO_SIMULATION {
            logger.error(&format!(
                "fmi2Instantiate: {} supports co-simulation only (fmuType {fmu_type} requested)",
                M::INFO.name
            ));
            return ptr::null_mut();
        }
        let expected = match guid_cache.get_or_init(crate::description::guid::<M>) {
            Ok(g) => g.clone(),
            Err(e) => {
                logger.error(&format!("fmi2Instantiate: the model's declarations are inconsistent: {e}"));
                return ptr::null_mut();
            }
        };
        let given = if guid.is_null() {
            None
        } else {
            // SAFETY: non-NULL and, as the standard requires, NUL-terminated.
            Some(unsafe { CStr::from_ptr(guid) }.to_bytes())
        };
        if given != Some(expected.as_bytes()) {
            let shown =
                given.map(|g| String::from_utf8_lossy(g).into_owned()).unwrap_or_else(|| "NULL".into());
            logger.error(&format!(
                "fmi2Instantiate: GUID {shown} does not match this binary's {expected}; the modelDescription.xml was not built with it"
            ));
            return ptr::null_mut();
        }
        // SAFETY: as for the name.
        let resource_dir = match unsafe { c_str(resource_location) } {
            None if resource_location.is_null() => None,
            None => {
                logger.error("fmi2Instantiate: fmuResourceLocation is not valid UTF-8");
                return ptr::null_mut();
            }
            Some(uri) => match file_uri_to_path(uri) {
                Ok(p) => Some(p),
                Err(_) if uri.starts_with('/') => {
                    logger.warning(&format!("fmi2Instantiate: fmuResourceLocation '{uri}' is a path, not a file: URI; read as a path"));
                    Some(PathBuf::from(uri))
                }
                Err(e) => {
                    logger.error(&format!("fmi2Instantiate: fmuResourceLocation {e}"));
                    return ptr::null_mut();
                }
            },
        };
        let inst = Instance::<M>::new(logger, logging_on != 0, resource_dir, expected);
        Box::into_raw(Box::new(inst)) as fmi2Component
    }));
    made.unwrap_or(ptr::null_mut())
}

/// # Safety
/// `c` NULL or from `instantiate::<M>`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component, func: &str) {
    // SAFETY: `c` is NULL (handled above) or a live instance of M; after the check of its magic
    // number and state it is dropped once, here, and the host may not use it again.
    unsafe {
        if c.is_null() {
            return;
        }
        let p = c as *mut Instance<M>;
        if (*p).magic != MAGIC {
            return;
        }
        if !(*p).state.is_in(state::FREE_INSTANCE) {
            (*p).logger.error(&format!("{func} is not allowed in state '{}'", (*p).state_name()));
            return;
        }
        let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(p))));
    }
}

/// # Safety
/// `categories` holds `n` valid strings when n > 0.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    func: &str,
    logging_on: bool,
    n: usize,
    categories: *const fmi2String,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; `categories` holds n strings, as the standard
    // requires of the host.
    unsafe {
        with_instance::<M>(c, func, state::SET_DEBUG_LOGGING, |inst| {
            if n == 0 {
                inst.logger.set_all(logging_on);
                return Status::Ok;
            }
            let Some(list) = slice(categories, n) else {
                return null_array(inst, func);
            };
            let mut names = Vec::with_capacity(n);
            for p in list {
                match c_str(*p) {
                    Some(s) => names.push(s.to_string()),
                    None => {
                        inst.logger.error(&format!("{func}: a category is NULL or not UTF-8"));
                        return Status::Error;
                    }
                }
            }
            match inst.logger.set_categories(logging_on, &names) {
                Ok(()) => Status::Ok,
                Err(e) => {
                    inst.logger.error(&format!("{func}: {e}"));
                    Status::Error
                }
            }
        })
    }
}

/// # Safety
/// See `with_instance`.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", state::SETUP_EXPERIMENT, |inst| {
            inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start,
                (stop_defined != 0).then_some(stop),
            )
        })
    }
}

/// # Safety
/// See `with_instance`.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe {
        with_instance::<M>(c, "fmi2EnterInitializationMode", state::ENTER_INITIALIZATION_MODE, |i| {
            i.enter_initialization_mode()
        })
    }
}
/// # Safety
/// See `with_instance`.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe {
        with_instance::<M>(c, "fmi2ExitInitializationMode", state::EXIT_INITIALIZATION_MODE, |i| {
            i.exit_initialization_mode()
        })
    }
}
/// # Safety
/// See `with_instance`.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe { with_instance::<M>(c, "fmi2Terminate", state::TERMINATE, |i| i.terminate()) }
}
/// # Safety
/// See `with_instance`.
pub unsafe fn reset<M: Model>(c: fmi2Component, func: &str, mask: u16) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe { with_instance::<M>(c, func, mask, |i| i.reset()) }
}

// ---- values ------------------------------------------------------------------------------------

/// fmi2GetReal, fmi2GetInteger and fmi2GetBoolean, `K` saying which.
///
/// # Safety
/// Arrays of length `n` or NULL with n = 0.
pub unsafe fn get_values<M: Model, K: Kind>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *mut K::C,
) -> Status {
    // SAFETY: `c` as the caller promises; the arrays are the host's, of length n.
    unsafe {
        with_instance::<M>(c, K::GET, state::GET_VALUES, |inst| match (slice(vr, n), slice_mut(v, n)) {
            (Some(vr), Some(v)) => inst.get_values::<K>(vr, v),
            _ => null_array(inst, K::GET),
        })
    }
}
/// # Safety
/// Arrays of length `n` or NULL with n = 0.
pub unsafe fn get_string<M: Model, K: Lookup>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *mut fmi2String,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; the arrays are the host's, of length n.
    unsafe {
        with_instance::<M>(c, K::GET, state::GET_VALUES, |inst| match (slice(vr, n), slice_mut(v, n)) {
            (Some(vr), Some(v)) => inst.get_string::<K>(vr, v),
            _ => null_array(inst, K::GET),
        })
    }
}
/// fmi2SetReal, fmi2SetInteger and fmi2SetBoolean, `K` saying which.
///
/// # Safety
/// Arrays of length `n` or NULL with n = 0.
pub unsafe fn set_values<M: Model, K: Kind>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *const K::C,
) -> Status {
    // SAFETY: `c` as the caller promises; the arrays are the host's, of length n.
    unsafe {
        with_instance::<M>(c, K::SET, state::SET_VALUES, |inst| match (slice(vr, n), slice(v, n)) {
            (Some(vr), Some(v)) => inst.set_values::<K>(vr, v),
            _ => null_array(inst, K::SET),
        })
    }
}
/// # Safety
/// Arrays of length `n` or NULL with n = 0; each string NUL-terminated.
pub unsafe fn set_string<M: Model, K: Lookup>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *const fmi2String,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; the arrays are the host's, of length n, each string
    // NUL-terminated.
    unsafe {
        with_instance::<M>(c, K::SET, state::SET_VALUES, |inst| match (slice(vr, n), slice(v, n)) {
            (Some(vr), Some(v)) => {
                let mut texts = Vec::with_capacity(n);
                for (k, p) in v.iter().enumerate() {
                    match c_str(*p) {
                        Some(s) => texts.push(s),
                        None => {
                            inst.logger.error(&format!(
                                "{}: value {k} (value reference {}) is NULL or not UTF-8",
                                K::SET,
                                vr[k]
                            ));
                            return Status::Error;
                        }
                    }
                }
                inst.set_string::<K>(vr, &texts)
            }
            _ => null_array(inst, K::SET),
        })
    }
}

// ---- FMU states ------------------------------------------------------------------------------

fn store<M: Model>(inst: &mut Instance<M>, slot: *mut fmi2FMUstate, snap: Snapshot<M>) {
    // SAFETY: `slot` was checked non-NULL by the caller; a pointer we own is reused in place.
    unsafe {
        let old = *slot as *mut Snapshot<M>;
        if inst.owns(old) {
            *old = snap;
        } else {
            let p = Box::into_raw(Box::new(snap));
            inst.snapshots.push(p);
            *slot = p as fmi2FMUstate;
        }
    }
}

fn owned<M: Model>(inst: &Instance<M>, s: fmi2FMUstate, func: &str) -> Option<*mut Snapshot<M>> {
    let p = s as *mut Snapshot<M>;
    if inst.owns(p) {
        Some(p)
    } else {
        inst.logger.error(&format!(
            "{func}: {s:p} is not an FMU state of this instance (NULL, freed, or another instance's)"
        ));
        None
    }
}

/// # Safety
/// `state` points to a writable fmi2FMUstate.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, func: &str, state: *mut fmi2FMUstate) -> Status {
    // SAFETY: `c` as `with_instance` requires; `state` is checked for NULL and then points to the
    // host's writable fmi2FMUstate.
    unsafe {
        with_instance::<M>(c, func, state::FMU_STATE, |inst| {
            if state.is_null() {
                return null_array(inst, func);
            }
            let snap = inst.snapshot();
            store(inst, state, snap);
            Status::Ok
        })
    }
}

/// # Safety
/// See `with_instance`.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, func: &str, state: fmi2FMUstate) -> Status {
    // SAFETY: `c` as `with_instance` requires; `state` is dereferenced only after `owned` found it
    // in this instance's list of live states.
    unsafe {
        with_instance::<M>(c, func, state::FMU_STATE, |inst| match owned(inst, state, func) {
            Some(p) => {
                let snap = (*p).clone();
                inst.restore(&snap);
                Status::Ok
            }
            None => Status::Error,
        })
    }
}

/// # Safety
/// `state` points to a writable fmi2FMUstate.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, func: &str, state: *mut fmi2FMUstate) -> Status {
    // SAFETY: `c` as `with_instance` requires; `*state` is read after the NULL check, and freed
    // only when `owned` found it in this instance's list (it is then removed from the list, so
    // never freed twice).
    unsafe {
        with_instance::<M>(c, func, state::FMU_STATE, |inst| {
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            match owned(inst, *state, func) {
                Some(p) => {
                    inst.snapshots.retain(|q| *q != p);
                    drop(Box::from_raw(p));
                    *state = ptr::null_mut();
                    Status::Ok
                }
                None => Status::Error,
            }
        })
    }
}

/// # Safety
/// `size` points to a writable size_t.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    func: &str,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; the state is one of this instance's (`owned`),
    // `size` is checked for NULL.
    unsafe {
        with_instance::<M>(c, func, state::FMU_STATE, |inst| {
            let Some(p) = owned(inst, state, func) else {
                return Status::Error;
            };
            if size.is_null() {
                return null_array(inst, func);
            }
            match (*p).serialize(&inst.guid) {
                Ok(b) => {
                    *size = b.len();
                    Status::Ok
                }
                Err(e) => {
                    inst.logger.error(&format!("{func}: {e}"));
                    Status::Error
                }
            }
        })
    }
}

/// # Safety
/// `bytes` holds `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    func: &str,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; the state is one of this instance's (`owned`), and
    // `bytes` holds `size` bytes, as the standard requires of the host.
    unsafe {
        with_instance::<M>(c, func, state::FMU_STATE, |inst| {
            let Some(p) = owned(inst, state, func) else {
                return Status::Error;
            };
            let data = match (*p).serialize(&inst.guid) {
                Ok(b) => b,
                Err(e) => {
                    inst.logger.error(&format!("{func}: {e}"));
                    return Status::Error;
                }
            };
            if size < data.len() {
                inst.logger.error(&format!("{func}: buffer of {size} bytes, the state needs {}", data.len()));
                return Status::Error;
            }
            let Some(out) = slice_mut(bytes as *mut u8, data.len()) else {
                return null_array(inst, func);
            };
            out.copy_from_slice(&data);
            Status::Ok
        })
    }
}

/// # Safety
/// `bytes` holds `size` readable bytes; `state` points to a writable fmi2FMUstate.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    func: &str,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; `bytes` holds `size` readable bytes, `state` is
    // checked for NULL.
    unsafe {
        with_instance::<M>(c, func, state::FMU_STATE, |inst| {
            if state.is_null() {
                return null_array(inst, func);
            }
            let Some(data) = slice(bytes as *const u8, size) else {
                return null_array(inst, func);
            };
            match Snapshot::<M>::deserialize(data, &inst.guid) {
                Ok(snap) => {
                    store(inst, state, snap);
                    Status::Ok
                }
                Err(e) => {
                    inst.logger.error(&format!("{func}: {e}"));
                    Status::Error
                }
            }
        })
    }
}

// ---- co-simulation -----------------------------------------------------------------------------

/// # Safety
/// See `with_instance`.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_prior: fmi2Boolean,
) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe { with_instance::<M>(c, "fmi2DoStep", state::DO_STEP, |inst| inst.do_step(t, h)) }
}

/// # Safety
/// `value` points to writable memory of the kind's type.
pub unsafe fn get_status_kind<M: Model, T>(
    c: fmi2Component,
    func: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; `value` is checked for NULL and then points to the
    // host's writable value.
    unsafe {
        with_instance::<M>(c, func, state::GET_STATUS, |inst| {
            if value.is_null() {
                return null_array(inst, func);
            }
            match answer(inst, kind) {
                Some(v) => {
                    *value = v;
                    Status::Ok
                }
                None => {
                    inst.logger.log(
                        Status::Discard,
                        "logStatusDiscard",
                        &format!("{func}: status kind {kind} is not available"),
                    );
                    Status::Discard
                }
            }
        })
    }
}

/// A function this FMU does not provide, with the capability flag that says so.
///
/// # Safety
/// See `with_instance`.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, func: &str, why: &str) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe {
        with_instance::<M>(c, func, state::ANY_BUT_FATAL, |inst| {
            inst.logger.error(&format!("{func} is not supported: {why}"));
            Status::Error
        })
    }
}

/// fmi2CancelStep: steps are synchronous, so there is never a step in progress to cancel; the
/// state machine refuses the call with its reason.
///
/// # Safety
/// See `with_instance`.
pub unsafe fn unsupported_in_state<M: Model>(c: fmi2Component, func: &str) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe { with_instance::<M>(c, func, state::CANCEL_STEP, |_| Status::Ok) }
}
