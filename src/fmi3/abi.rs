//! The C side of the FMI 3.0 layer: the functions whose signatures differ from FMI 2.0's
//! (instantiation, initialization, the typed get and set with their `nValues`, the step with its
//! out-arguments). Everything else, and every check behind these, is the shared instance's and
//! `fmi2::abi`'s: `export_fmi3!` passes them FMI 3.0's names and masks.

use super::state;
use super::types::*;
use crate::fmi2::abi::{c_str, null_array, slice, slice_mut, with_instance, GuidCache};
use crate::fmi2::instance::{log_categories, Instance, Kind, Lookup, Standard};
use crate::fmi2::logger::{Callback, Logger};
use crate::fmi2::uri::file_uri_to_path;
use crate::model::Model;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::ptr;

pub const VERSION: &[u8] = b"3.0\0";

/// # Safety
/// Arguments as in the standard: strings NUL-terminated or NULL, arrays of their stated length.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    token_cache: &GuidCache,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the standard requires the host's strings to be NULL or NUL-terminated.
        let name = unsafe { c_str(instance_name) }.unwrap_or("");
        let categories = log_categories::<M>();
        let logger =
            Logger::new(Callback::Fmi3(log_message), environment, name, &categories, logging_on != 0);
        // "If a null pointer is returned ... logMessage is called with detailed information about
        // the reason", whatever loggingOn says.
        let refuse = |why: String| {
            Logger::new(Callback::Fmi3(log_message), environment, name, &categories, true)
                .error(&format!("fmi3InstantiateCoSimulation: {why}"));
            ptr::null_mut()
        };
        if name.trim().is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if event_mode_used != 0 {
            return refuse(format!(
                "{} has no event mode (hasEventMode = false): eventModeUsed must be false",
                M::INFO.name
            ));
        }
        if n_required_intermediate_variables > 0 {
            return refuse(format!(
                "{} provides no intermediate update (providesIntermediateUpdate = false): {} required intermediate variables asked",
                M::INFO.name, n_required_intermediate_variables
            ));
        }
        // Early return is the importer's permission, not a request: this FMU never returns early.
        let expected = match token_cache.get_or_init(crate::description::guid::<M>) {
            Ok(g) => g.clone(),
            Err(e) => return refuse(format!("the model's declarations are inconsistent: {e}")),
        };
        let given = if instantiation_token.is_null() {
            None
        } else {
            // SAFETY: non-NULL and, as the standard requires, NUL-terminated.
            Some(unsafe { CStr::from_ptr(instantiation_token) }.to_bytes())
        };
        if given != Some(expected.as_bytes()) {
            let shown =
                given.map(|g| String::from_utf8_lossy(g).into_owned()).unwrap_or_else(|| "NULL".into());
            return refuse(format!(
                "instantiationToken {shown} does not match this binary's {expected}; the modelDescription.xml was not built with it"
            ));
        }
        // SAFETY: as for the name.
        let resource_dir = match unsafe { c_str(resource_path) } {
            None if resource_path.is_null() => None,
            None => return refuse("resourcePath is not valid UTF-8".into()),
            // FMI 3.0 passes a path; some importers still pass FMI 2.0's file: URI.
            Some(uri) if uri.starts_with("file:") => match file_uri_to_path(uri) {
                Ok(p) => {
                    logger.warning(&format!(
                        "fmi3InstantiateCoSimulation: resourcePath '{uri}' is a file: URI, not a path; read as a URI"
                    ));
                    Some(p)
                }
                Err(e) => return refuse(format!("resourcePath {e}")),
            },
            Some(path) => Some(PathBuf::from(path)),
        };
        let inst =
            Instance::<M>::of_standard(Standard::Fmi3, logger, logging_on != 0, resource_dir, expected);
        Box::into_raw(Box::new(inst)) as fmi3Instance
    }));
    made.unwrap_or(ptr::null_mut())
}

/// fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution: this FMU has neither
/// interface; the host's logger hears why.
///
/// # Safety
/// `instance_name` NULL or NUL-terminated.
pub unsafe fn instantiate_refused<M: Model>(
    func: &str,
    interface: &str,
    instance_name: fmi3String,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the standard requires the host's strings to be NULL or NUL-terminated.
        let name = unsafe { c_str(instance_name) }.unwrap_or("");
        let logger =
            Logger::new(Callback::Fmi3(log_message), environment, name, &log_categories::<M>(), true);
        logger.error(&format!(
            "{func}: {} is a co-simulation FMU only; its modelDescription.xml has no <{interface}> element",
            M::INFO.name
        ));
    }));
    ptr::null_mut()
}

/// # Safety
/// See `with_instance`.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start: fmi3Float64,
    stop_defined: fmi3Boolean,
    stop: fmi3Float64,
) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe {
        with_instance::<M>(c, "fmi3EnterInitializationMode", state::ENTER_INITIALIZATION_MODE, |inst| {
            let set = inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start,
                (stop_defined != 0).then_some(stop),
            );
            if set != Status::Ok {
                return set;
            }
            inst.enter_initialization_mode()
        })
    }
}

/// fmi3ExitInitializationMode, fmi3Terminate: a call with no argument but the instance.
///
/// # Safety
/// See `with_instance`.
pub unsafe fn transition<M: Model>(
    c: fmi3Instance,
    func: &str,
    mask: u16,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: `c` is NULL or a live instance of M, as `with_instance` requires and the caller
    // promises.
    unsafe { with_instance::<M>(c, func, mask, f) }
}

/// Each value reference of a scalar variable is one value: `nValues` must equal it.
fn count_matches<M: Model>(inst: &Instance<M>, func: &str, n_vr: usize, n_values: usize) -> bool {
    if n_vr != n_values {
        inst.logger.error(&format!(
            "{func}: nValues = {n_values} but {n_vr} value references given; every variable of this FMU is a scalar"
        ));
    }
    n_vr == n_values
}

/// The checks every FMI 3.0 value function shares (the state, `nValues`, a NULL array of
/// references), then `f` with the references; `f` gives None when the values' array is NULL.
///
/// # Safety
/// See `with_instance`; `vr` holds `n_vr` references, or is NULL with 0.
unsafe fn with_values<M: Model>(
    c: fmi3Instance,
    func: &str,
    mask: u16,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    n_values: usize,
    f: impl FnOnce(&mut Instance<M>, &[fmi3ValueReference]) -> Option<Status>,
) -> Status {
    // SAFETY: `c` as the caller promises; `vr` is the host's array of `n_vr` references.
    unsafe {
        with_instance::<M>(c, func, mask, |inst| {
            if !count_matches(inst, func, n_vr, n_values) {
                return Status::Error;
            }
            match slice(vr, n_vr) {
                Some(vr) => f(inst, vr).unwrap_or_else(|| null_array(inst, func)),
                None => null_array(inst, func),
            }
        })
    }
}

/// fmi3GetFloat64, fmi3GetInt32, ... : `K` says which.
///
/// # Safety
/// `vr` holds `n_vr` references and `values` `n_values` writable values, or NULL with 0.
pub unsafe fn get_values<M: Model, K: Kind>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut K::C,
    n_values: usize,
) -> Status {
    // SAFETY: `c` as the caller promises; `values` is the host's array of `n_values`.
    unsafe {
        with_values::<M>(c, K::GET, state::GET_VALUES, vr, n_vr, n_values, |inst, vr| {
            slice_mut(values, n_values).map(|v| inst.get_values::<K>(vr, v))
        })
    }
}

/// fmi3SetFloat64, fmi3SetInt32, ... : `K` says which.
///
/// # Safety
/// `vr` holds `n_vr` references and `values` `n_values` values, or NULL with 0.
pub unsafe fn set_values<M: Model, K: Kind>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const K::C,
    n_values: usize,
) -> Status {
    // SAFETY: `c` as the caller promises; `values` is the host's array of `n_values`.
    unsafe {
        with_values::<M>(c, K::SET, state::SET_VALUES, vr, n_vr, n_values, |inst, vr| {
            slice(values, n_values).map(|v| inst.set_values::<K>(vr, v))
        })
    }
}

/// # Safety
/// As `get_values`; the returned strings live until the next fmi3GetString on this instance.
pub unsafe fn get_string<M: Model, K: Lookup>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> Status {
    // SAFETY: `c` as the caller promises; `values` is the host's array of `n_values`.
    unsafe {
        with_values::<M>(c, K::GET, state::GET_VALUES, vr, n_vr, n_values, |inst, vr| {
            slice_mut(values, n_values).map(|v| inst.get_string::<K>(vr, v))
        })
    }
}

/// # Safety
/// As `set_values`; each string NUL-terminated.
pub unsafe fn set_string<M: Model, K: Lookup>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> Status {
    // SAFETY: `c` is NULL or a live instance of M (checked by `with_instance` in both calls); the
    // arrays are the host's, of their stated lengths.
    unsafe {
        let counted = with_instance::<M>(c, K::SET, state::SET_VALUES, |inst| {
            if count_matches(inst, K::SET, n_vr, n_values) {
                Status::Ok
            } else {
                Status::Error
            }
        });
        if counted != Status::Ok {
            return counted;
        }
        crate::fmi2::abi::set_string::<M, K>(c, vr, n_vr, values)
    }
}

/// fmi3DoStep: the shared step, then its out-arguments. This FMU has no events and never
/// returns early; `terminateSimulation` is set when a step stopped where the model left its
/// domain (fmi3Discard), and then no further step is taken.
///
/// # Safety
/// See `with_instance`; the four out-pointers point to writable values.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> Status {
    // SAFETY: `c` as `with_instance` requires; each out-pointer is checked for NULL before it is
    // written.
    unsafe {
        with_instance::<M>(c, "fmi3DoStep", state::DO_STEP, |inst| {
            if event_handling_needed.is_null()
                || terminate_simulation.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                inst.logger.error(
                    "fmi3DoStep: eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be NULL",
                );
                return Status::Error;
            }
            if inst.terminate_requested() {
                inst.logger.error(&format!(
                    "fmi3DoStep: the step to {} stopped at t = {} s with terminateSimulation; call fmi3Terminate (or fmi3SetFMUState to an earlier state)",
                    t + h,
                    inst.last_successful_time()
                ));
                return Status::Error;
            }
            let status = inst.do_step(t, h);
            *event_handling_needed = 0;
            *early_return = 0;
            *terminate_simulation = inst.terminate_requested() as fmi3Boolean;
            *last_successful_time = inst.last_successful_time();
            status
        })
    }
}
