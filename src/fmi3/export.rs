//! `export_fmi3!`: the exported symbols of `fmi3Functions.h` for one model type, beside the
//! FMI 2.0 ones in the same library. Each is a thin `extern "C"` wrapper that passes the host's
//! arguments to a generic function of `fmi3::abi` or, where FMI 3.0 only renames a function,
//! of `fmi2::abi` with FMI 3.0's name and mask.

/// Exports every function of `fmi3Functions.h` for one model type.
#[macro_export]
macro_rules! export_fmi3 {
    (@values $($get:ident $set:ident $kind:ty, $c:ty;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $get(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *mut $c,
                n_values: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::get_values::<M, $kind>(c, vr, n, v, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn $set(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *const $c,
                n_values: usize,
            ) -> Status {
                // SAFETY: the host's arguments, passed on unchanged under the same contract.
                unsafe { a::set_values::<M, $kind>(c, vr, n, v, n_values) }
            }
        )*
    };
    ($model:ty) => {
        mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            #![deny(unsafe_op_in_unsafe_fn)]
            use super::*;
            use std::os::raw::c_char;
            use $crate::fmi2::abi as a2;
            use $crate::fmi3::abi as a;
            use $crate::fmi3::kinds as k;
            use $crate::fmi3::state as st;
            use $crate::fmi3::types::*;
            type M = $model;
            type Vr = fmi3ValueReference;
            const NO_EVENTS: &str = "this FMU has no event mode (hasEventMode = false)";
            const NO_CLOCKS: &str = "this FMU has no clocks";
            const CS_ONLY: &str = "this FMU implements co-simulation only";

            static TOKEN: a2::GuidCache = a2::GuidCache::new();

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                a::VERSION.as_ptr().cast()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> Status {
                // SAFETY (here and below): the host's arguments, passed on unchanged under the
                // same contract.
                unsafe { a2::set_debug_logging::<M>(c, "fmi3SetDebugLogging", on != 0, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _logging: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                unsafe { a::instantiate_refused::<M>("fmi3InstantiateModelExchange", "ModelExchange", name, env, log) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                res: fmi3String,
                visible: fmi3Boolean,
                logging: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                required: *const Vr,
                n_required: usize,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                unsafe {
                    a::instantiate_co_simulation::<M>(
                        &TOKEN, name, token, res, visible, logging, event_mode_used,
                        early_return_allowed, required, n_required, env, log, update,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _logging: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                unsafe {
                    a::instantiate_refused::<M>("fmi3InstantiateScheduledExecution", "ScheduledExecution", name, env, log)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { a2::free_instance::<M>(c, "fmi3FreeInstance") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tol_defined: fmi3Boolean,
                tol: fmi3Float64,
                start: fmi3Float64,
                stop_defined: fmi3Boolean,
                stop: fmi3Float64,
            ) -> Status {
                unsafe { a::enter_initialization_mode::<M>(c, tol_defined, tol, start, stop_defined, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> Status {
                unsafe {
                    a::transition::<M>(c, "fmi3ExitInitializationMode", st::EXIT_INITIALIZATION_MODE, |i| {
                        i.exit_initialization_mode()
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3EnterEventMode", NO_EVENTS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> Status {
                unsafe { a::transition::<M>(c, "fmi3Terminate", st::TERMINATE, |i| i.terminate()) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> Status {
                unsafe { a2::reset::<M>(c, "fmi3Reset", st::RESET) }
            }

            $crate::export_fmi3!(@values
                fmi3GetFloat32 fmi3SetFloat32 k::Float32, fmi3Float32;
                fmi3GetFloat64 fmi3SetFloat64 k::Float64, fmi3Float64;
                fmi3GetInt8 fmi3SetInt8 k::Int8, fmi3Int8;
                fmi3GetUInt8 fmi3SetUInt8 k::UInt8, fmi3UInt8;
                fmi3GetInt16 fmi3SetInt16 k::Int16, fmi3Int16;
                fmi3GetUInt16 fmi3SetUInt16 k::UInt16, fmi3UInt16;
                fmi3GetInt32 fmi3SetInt32 k::Int32, fmi3Int32;
                fmi3GetUInt32 fmi3SetUInt32 k::UInt32, fmi3UInt32;
                fmi3GetInt64 fmi3SetInt64 k::Int64, fmi3Int64;
                fmi3GetUInt64 fmi3SetUInt64 k::UInt64, fmi3UInt64;
                fmi3GetBoolean fmi3SetBoolean k::Boolean, fmi3Boolean;
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *mut fmi3String,
                n_values: usize,
            ) -> Status {
                unsafe { a::get_string::<M, k::Str>(c, vr, n, v, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *const fmi3String,
                n_values: usize,
            ) -> Status {
                unsafe { a::set_string::<M, k::Str>(c, vr, n, v, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _sizes: *mut usize,
                v: *mut fmi3Binary,
                n_values: usize,
            ) -> Status {
                unsafe { a::get_values::<M, k::Binary>(c, vr, n, v, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _sizes: *const usize,
                v: *const fmi3Binary,
                n_values: usize,
            ) -> Status {
                unsafe { a::set_values::<M, k::Binary>(c, vr, n, v, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(c: fmi3Instance, vr: *const Vr, n: usize, v: *mut fmi3Clock) -> Status {
                unsafe { a::get_values::<M, k::Clock>(c, vr, n, v, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(c: fmi3Instance, vr: *const Vr, n: usize, v: *const fmi3Clock) -> Status {
                unsafe { a::set_values::<M, k::Clock>(c, vr, n, v, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                _vr: Vr,
                _n: *mut usize,
            ) -> Status {
                unsafe {
                    a2::unsupported::<M>(c, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies is false; the dependencies are in modelDescription.xml")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                _dependent: Vr,
                _element_of_dependent: *mut usize,
                _independents: *mut Vr,
                _element_of_independents: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> Status {
                unsafe {
                    a2::unsupported::<M>(c, "fmi3GetVariableDependencies", "providesPerElementDependencies is false; the dependencies are in modelDescription.xml")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> Status {
                unsafe { a2::get_fmu_state::<M>(c, "fmi3GetFMUState", s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> Status {
                unsafe { a2::set_fmu_state::<M>(c, "fmi3SetFMUState", s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> Status {
                unsafe { a2::free_fmu_state::<M>(c, "fmi3FreeFMUState", s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                s: fmi3FMUState,
                size: *mut usize,
            ) -> Status {
                unsafe { a2::serialized_fmu_state_size::<M>(c, "fmi3SerializedFMUStateSize", s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> Status {
                unsafe { a2::serialize_fmu_state::<M>(c, "fmi3SerializeFMUState", s, bytes.cast(), size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                s: *mut fmi3FMUState,
            ) -> Status {
                unsafe { a2::deserialize_fmu_state::<M>(c, "fmi3DeserializeFMUState", bytes.cast(), size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                _unknowns: *const Vr,
                _n_unknowns: usize,
                _knowns: *const Vr,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                _unknowns: *const Vr,
                _n_unknowns: usize,
                _knowns: *const Vr,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3EnterConfigurationMode", "this FMU has no structural parameters") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3ExitConfigurationMode", "this FMU has no structural parameters") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetIntervalDecimal", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetIntervalFraction", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _shifts: *mut fmi3Float64,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetShiftDecimal", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetShiftFraction", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _intervals: *const fmi3Float64,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3SetIntervalDecimal", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3SetIntervalFraction", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _shifts: *const fmi3Float64,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3SetShiftDecimal", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3SetShiftFraction", NO_CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates is false") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                _need_update: *mut fmi3Boolean,
                _terminate: *mut fmi3Boolean,
                _nominals_changed: *mut fmi3Boolean,
                _values_changed: *mut fmi3Boolean,
                _next_defined: *mut fmi3Boolean,
                _next: *mut fmi3Float64,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3UpdateDiscreteStates", NO_EVENTS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3EnterContinuousTimeMode", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                _no_prior: fmi3Boolean,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate: *mut fmi3Boolean,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3CompletedIntegratorStep", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, _t: fmi3Float64) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3SetTime", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(c: fmi3Instance, _x: *const fmi3Float64, _n: usize) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3SetContinuousStates", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance,
                _dx: *mut fmi3Float64,
                _n: usize,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetContinuousStateDerivatives", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(c: fmi3Instance, _z: *mut fmi3Float64, _n: usize) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetEventIndicators", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(c: fmi3Instance, _x: *mut fmi3Float64, _n: usize) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetContinuousStates", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance,
                _nominals: *mut fmi3Float64,
                _n: usize,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetNominalsOfContinuousStates", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, _n: *mut usize) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetNumberOfEventIndicators", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, _n: *mut usize) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetNumberOfContinuousStates", CS_ONLY) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> Status {
                unsafe {
                    a2::unsupported::<M>(c, "fmi3EnterStepMode", "this FMU has no event mode: fmi3ExitInitializationMode enters Step Mode")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                _vr: *const Vr,
                _n: usize,
                _orders: *const fmi3Int32,
                _values: *mut fmi3Float64,
                _n_values: usize,
            ) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                no_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> Status {
                unsafe { a::do_step::<M>(c, t, h, no_prior, event_handling_needed, terminate, early_return, last_successful_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(c: fmi3Instance, _clock: Vr, _t: fmi3Float64) -> Status {
                unsafe { a2::unsupported::<M>(c, "fmi3ActivateModelPartition", CS_ONLY) }
            }
        }
    };
}
