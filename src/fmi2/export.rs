//! `export_fmi2!`: the exported symbols of one FMU. Each is a thin `extern "C"` wrapper that
//! passes the host's arguments unchanged to the generic function of `abi` for the model type;
//! every check, guard and conversion lives there.

/// Exports every function of `fmi2Functions.h` for one model type.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            #![deny(unsafe_op_in_unsafe_fn)]
            use super::*;
            use std::os::raw::{c_char, c_int};
            use $crate::fmi2::abi as a;
            use $crate::fmi2::types::*;
            type M = $model;
            const ME: &str = "this FMU implements co-simulation only";

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                a::TYPES_PLATFORM.as_ptr().cast()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                a::VERSION.as_ptr().cast()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::set_debug_logging::<M>(c, "fmi2SetDebugLogging", on != 0, n, cats) }
            }
            static GUID: a::GuidCache = a::GuidCache::new();

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::instantiate::<M>(&GUID, name, ty, guid, res, f, visible, logging) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::free_instance::<M>(c, "fmi2FreeInstance") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::reset::<M>(c, "fmi2Reset", $crate::fmi2::state::RESET) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_values::<M, $crate::fmi2::instance::Real>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_values::<M, $crate::fmi2::instance::Integer>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_values::<M, $crate::fmi2::instance::Boolean>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_string::<M, $crate::fmi2::instance::String2>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::set_values::<M, $crate::fmi2::instance::Real>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::set_values::<M, $crate::fmi2::instance::Integer>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::set_values::<M, $crate::fmi2::instance::Boolean>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::set_string::<M, $crate::fmi2::instance::String2>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_fmu_state::<M>(c, "fmi2GetFMUstate", s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::set_fmu_state::<M>(c, "fmi2SetFMUstate", s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::free_fmu_state::<M>(c, "fmi2FreeFMUstate", s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::serialized_fmu_state_size::<M>(c, "fmi2SerializedFMUstateSize", s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::serialize_fmu_state::<M>(c, "fmi2SerializeFMUstate", s, bytes, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::deserialize_fmu_state::<M>(c, "fmi2DeSerializeFMUstate", bytes, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _z: *const fmi2ValueReference,
                _nz: usize,
                _dv: *const fmi2Real,
                _dz: *mut fmi2Real,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe {
                    a::unsupported::<M>(
                        c,
                        "fmi2GetDirectionalDerivative",
                        "providesDirectionalDerivative is false",
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2EnterEventMode", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                _e: *mut fmi2EventInfo,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2NewDiscreteStates", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2EnterContinuousTimeMode", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _n: fmi2Boolean,
                _e: *mut fmi2Boolean,
                _t: *mut fmi2Boolean,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2CompletedIntegratorStep", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _t: fmi2Real) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2SetTime", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                _x: *const fmi2Real,
                _n: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2SetContinuousStates", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2GetDerivatives", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2GetEventIndicators", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2GetContinuousStates", ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported::<M>(c, "fmi2GetNominalsOfContinuousStates", ME) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe {
                    a::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        "canInterpolateInputs is false: inputs are held constant over a step",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe {
                    a::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::do_step::<M>(c, t, h, no_prior) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::unsupported_in_state::<M>(c, "fmi2CancelStep") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut c_int,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_status_kind::<M, c_int>(c, "fmi2GetStatus", k, v, |_, _| None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe {
                    a::get_status_kind::<M, fmi2Real>(c, "fmi2GetRealStatus", k, v, |i, k| {
                        (k == FMI2_LAST_SUCCESSFUL_TIME).then(|| i.last_successful_time())
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_status_kind::<M, fmi2Integer>(c, "fmi2GetIntegerStatus", k, v, |_, _| None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe {
                    a::get_status_kind::<M, fmi2Boolean>(c, "fmi2GetBooleanStatus", k, v, |i, k| {
                        (k == FMI2_TERMINATED).then(|| i.terminate_requested() as fmi2Boolean)
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_status_kind::<M, fmi2String>(c, "fmi2GetStringStatus", k, v, |_, _| None) }
            }
        }
    };
}
